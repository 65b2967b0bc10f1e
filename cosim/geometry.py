"""Planar poses, angle wrapping and oriented boxes. Pure numpy; no SUMO, no GL."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def wrap_angle(angle):
    """Wrap radians to [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % (2.0 * np.pi) - np.pi


def unwrap_near(angle: float, reference: float) -> float:
    """Return angle + 2*pi*k closest to reference (keeps yaw continuous)."""
    return reference + float(wrap_angle(angle - reference))


def sumo_angle_to_yaw(angle_deg: float) -> float:
    """SUMO: degrees clockwise from north. cosim: radians counter-clockwise from east."""
    return float(wrap_angle(math.radians(90.0 - angle_deg)))


def yaw_to_sumo_angle(yaw_rad: float) -> float:
    return (90.0 - math.degrees(yaw_rad)) % 360.0


@dataclass(frozen=True)
class Pose2:
    x: float
    y: float
    yaw: float

    def matrix(self) -> np.ndarray:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return np.array([[c, -s, self.x], [s, c, self.y], [0.0, 0.0, 1.0]])

    def inverse(self) -> "Pose2":
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Pose2(-c * self.x - s * self.y, s * self.x - c * self.y, -self.yaw)

    def compose(self, other: "Pose2") -> "Pose2":
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Pose2(self.x + c * other.x - s * other.y, self.y + s * other.x + c * other.y,
                     float(wrap_angle(self.yaw + other.yaw)))

    def relative_to(self, frame: "Pose2") -> "Pose2":
        """This pose expressed in `frame`'s coordinates."""
        return frame.inverse().compose(self)


@dataclass(frozen=True)
class OrientedBox:
    """A rectangle centred at (x, y), `length_m` along yaw, `width_m` across."""

    x: float
    y: float
    yaw: float
    length_m: float
    width_m: float

    def corners(self) -> np.ndarray:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hl, hw = self.length_m / 2.0, self.width_m / 2.0
        local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]])
        rot = np.array([[c, -s], [s, c]])
        return local @ rot.T + np.array([self.x, self.y])

    def overlaps(self, other: "OrientedBox") -> bool:
        """Separating-axis test for two rectangles."""
        a, b = self.corners(), other.corners()
        for box in (self, other):
            c, s = math.cos(box.yaw), math.sin(box.yaw)
            for axis in (np.array([c, s]), np.array([-s, c])):
                pa, pb = a @ axis, b @ axis
                if pa.max() < pb.min() or pb.max() < pa.min():
                    return False
        return True
