"""The ego car's own dynamics (not SUMO's): the paper's model and a kinematic bicycle with brake.

State convention: (x, y) is the car's centre in network metres, yaw is counter-clockwise from east,
v is the speed along the heading. Both models expose `step`, a Jacobian for the LTV-MPC and an
inverse that recovers the controls that explain a trajectory (used for the CD metric).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .errors import FieldError
from .interfaces import DynamicsModel

# Lateral slip left by a perturbation impulse decays with this time constant (tyre grip).
SLIP_DECAY_S = 0.5


@dataclass(frozen=True)
class Control:
    throttle: float  # paper model: [0, 1]; bicycle: [-1, 1], negative brakes
    steer: float  # [-1, 1], fraction of full lock


@dataclass(frozen=True)
class EgoState:
    x: float  # m
    y: float  # m
    yaw: float  # rad, kept continuous (not wrapped) so controllers see no jumps
    v: float  # m/s along heading
    steer_rad: float = 0.0  # bicycle only: actual road-wheel angle
    slip_vx: float = 0.0  # m/s, world-frame velocity from perturbations, decays
    slip_vy: float = 0.0

    def as_array(self) -> np.ndarray:
        return np.array([self.x, self.y, self.yaw, self.v])


@dataclass(frozen=True)
class PaperModelParams:
    """Sec. III-A of the paper with the released code's constants.

    v' = v + accel_per_throttle * throttle * dt - drag_per_s * v * dt; yaw' = yaw + v*steer_gain*steer/L*dt.
    drag_per_s = 0.50505 equals the code's v/19.8 per 0.1 s step (the paper's w3 = 0.05 per step).
    """

    length_m: float = 3.705369
    accel_per_throttle_mps2: float = 7.1
    steer_gain_rad: float = 3.0
    drag_per_s: float = 1.0 / 19.8 / 0.1
    mass_kg: float = 1845.0

    def __post_init__(self):
        for name in ("length_m", "accel_per_throttle_mps2", "steer_gain_rad", "mass_kg"):
            if getattr(self, name) <= 0:
                raise FieldError(name, f"must be > 0, got {getattr(self, name)}")
        if self.drag_per_s < 0:
            raise FieldError("drag_per_s", f"must be >= 0, got {self.drag_per_s}")


@dataclass(frozen=True)
class BicycleParams:
    """Kinematic bicycle with brake, steering-rate and acceleration limits."""

    length_m: float = 4.7
    wheelbase_m: float = 2.9
    max_accel_mps2: float = 3.5
    max_brake_mps2: float = 8.0
    max_steer_rad: float = 0.6
    max_steer_rate_radps: float = 1.2
    drag_per_s: float = 0.02
    mass_kg: float = 1845.0

    def __post_init__(self):
        for name in ("length_m", "wheelbase_m", "max_accel_mps2", "max_brake_mps2", "max_steer_rad",
                     "max_steer_rate_radps", "mass_kg"):
            if getattr(self, name) <= 0:
                raise FieldError(name, f"must be > 0, got {getattr(self, name)}")
        if self.wheelbase_m > self.length_m:
            raise FieldError("wheelbase_m", f"{self.wheelbase_m} exceeds length_m {self.length_m}")


def _advance_slip(state: EgoState, dt: float) -> tuple[float, float, float, float]:
    decay = math.exp(-dt / SLIP_DECAY_S)
    return state.slip_vx * dt, state.slip_vy * dt, state.slip_vx * decay, state.slip_vy * decay


def paper_kinematics(x: float, y: float, yaw: float, v: float, throttle: float, steer: float, dt: float,
                     p: PaperModelParams) -> tuple[float, float, float, float]:
    """The paper's equations (Sec. III-A), the one place they are written: no clipping, no slip."""
    return (x + v * math.cos(yaw) * dt,
            y + v * math.sin(yaw) * dt,
            yaw + v * p.steer_gain_rad * steer / p.length_m * dt,
            v + p.accel_per_throttle_mps2 * throttle * dt - p.drag_per_s * v * dt)


class PaperModel(DynamicsModel):
    name = "paper"
    throttle_bounds = (0.0, 1.0)

    def __init__(self, params: PaperModelParams = PaperModelParams()):
        self.p = params

    @property
    def length_m(self) -> float:
        return self.p.length_m

    def step(self, s: EgoState, u: Control, dt: float) -> EgoState:
        p = self.p
        thr = float(np.clip(u.throttle, 0.0, 1.0))
        steer = float(np.clip(u.steer, -1.0, 1.0))
        dx, dy, svx, svy = _advance_slip(s, dt)
        x, y, yaw, v = paper_kinematics(s.x, s.y, s.yaw, s.v, thr, steer, dt, p)
        return EgoState(x=x + dx, y=y + dy, yaw=yaw, v=max(0.0, v), steer_rad=steer * p.steer_gain_rad,
                        slip_vx=svx, slip_vy=svy)

    def linearize(self, x: np.ndarray, u: np.ndarray, dt: float):
        """Jacobians of the discrete step at (x=[x,y,yaw,v], u=[throttle,steer]): x' ≈ A x + B u + c."""
        p = self.p
        _, _, yaw, v = x
        thr, steer = u
        c, s = math.cos(yaw), math.sin(yaw)
        k = p.steer_gain_rad / p.length_m * dt
        A = np.array([
            [1.0, 0.0, -v * s * dt, c * dt],
            [0.0, 1.0, v * c * dt, s * dt],
            [0.0, 0.0, 1.0, k * steer],
            [0.0, 0.0, 0.0, 1.0 - p.drag_per_s * dt],
        ])
        B = np.array([
            [0.0, 0.0],
            [0.0, 0.0],
            [0.0, k * v],
            [p.accel_per_throttle_mps2 * dt, 0.0],
        ])
        f = self._f(x, u, dt)
        return A, B, f - A @ x - B @ u

    def _f(self, x: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
        return np.array(paper_kinematics(x[0], x[1], x[2], x[3], u[0], u[1], dt, self.p))

    def inverse(self, xs: np.ndarray, ys: np.ndarray, yaws: np.ndarray, vs: np.ndarray, dt: float) -> np.ndarray:
        """Controls (N-1, 2) that make this model reproduce the given trajectory, clipped to bounds."""
        p = self.p
        yaws = np.unwrap(np.asarray(yaws, dtype=float))
        vs = np.asarray(vs, dtype=float)
        thr = (vs[1:] - vs[:-1] + p.drag_per_s * vs[:-1] * dt) / (p.accel_per_throttle_mps2 * dt)
        with np.errstate(divide="ignore", invalid="ignore"):
            steer = np.where(vs[:-1] > 0.5,
                             (yaws[1:] - yaws[:-1]) * p.length_m / (np.maximum(vs[:-1], 1e-9) * p.steer_gain_rad * dt),
                             0.0)
        return np.stack([np.clip(thr, 0.0, 1.0), np.clip(steer, -1.0, 1.0)], axis=1)


class BicycleModel(DynamicsModel):
    name = "bicycle"
    throttle_bounds = (-1.0, 1.0)

    def __init__(self, params: BicycleParams = BicycleParams()):
        self.p = params

    @property
    def length_m(self) -> float:
        return self.p.length_m

    def step(self, s: EgoState, u: Control, dt: float) -> EgoState:
        p = self.p
        thr = float(np.clip(u.throttle, -1.0, 1.0))
        target_delta = float(np.clip(u.steer, -1.0, 1.0)) * p.max_steer_rad
        max_change = p.max_steer_rate_radps * dt
        delta = s.steer_rad + float(np.clip(target_delta - s.steer_rad, -max_change, max_change))
        accel = thr * (p.max_accel_mps2 if thr >= 0 else p.max_brake_mps2) - p.drag_per_s * s.v
        dx, dy, svx, svy = _advance_slip(s, dt)
        return EgoState(
            x=s.x + s.v * math.cos(s.yaw) * dt + dx,
            y=s.y + s.v * math.sin(s.yaw) * dt + dy,
            yaw=s.yaw + s.v * math.tan(delta) / p.wheelbase_m * dt,
            v=max(0.0, s.v + accel * dt), steer_rad=delta, slip_vx=svx, slip_vy=svy)

    def linearize(self, x: np.ndarray, u: np.ndarray, dt: float):
        """Jacobians ignoring the steering-rate lag (the MPC bounds steer rate itself)."""
        p = self.p
        _, _, yaw, v = x
        thr, steer = u
        c, s = math.cos(yaw), math.sin(yaw)
        delta = steer * p.max_steer_rad
        sec2 = 1.0 / math.cos(delta) ** 2
        accel_gain = p.max_accel_mps2 if thr >= 0 else p.max_brake_mps2
        A = np.array([
            [1.0, 0.0, -v * s * dt, c * dt],
            [0.0, 1.0, v * c * dt, s * dt],
            [0.0, 0.0, 1.0, math.tan(delta) / p.wheelbase_m * dt],
            [0.0, 0.0, 0.0, 1.0 - p.drag_per_s * dt],
        ])
        B = np.array([
            [0.0, 0.0],
            [0.0, 0.0],
            [0.0, v * sec2 * p.max_steer_rad / p.wheelbase_m * dt],
            [accel_gain * dt, 0.0],
        ])
        f = np.array([
            x[0] + v * c * dt, x[1] + v * s * dt, yaw + v * math.tan(delta) / p.wheelbase_m * dt,
            v + (thr * accel_gain - p.drag_per_s * v) * dt,
        ])
        return A, B, f - A @ x - B @ u

    def inverse(self, xs, ys, yaws, vs, dt) -> np.ndarray:
        p = self.p
        yaws = np.unwrap(np.asarray(yaws, dtype=float))
        vs = np.asarray(vs, dtype=float)
        accel = (vs[1:] - vs[:-1]) / dt + p.drag_per_s * vs[:-1]
        thr = np.where(accel >= 0, accel / p.max_accel_mps2, accel / p.max_brake_mps2)
        with np.errstate(divide="ignore", invalid="ignore"):
            delta = np.where(vs[:-1] > 0.5,
                             np.arctan((yaws[1:] - yaws[:-1]) * p.wheelbase_m / (np.maximum(vs[:-1], 1e-9) * dt)),
                             0.0)
        return np.stack([np.clip(thr, -1.0, 1.0), np.clip(delta / p.max_steer_rad, -1.0, 1.0)], axis=1)


def apply_impulse(state: EgoState, impulse_x_ns: float, impulse_y_ns: float, mass_kg: float) -> EgoState:
    """A world-frame impulse: the part along the heading changes speed, the rest becomes decaying slip."""
    dvx, dvy = impulse_x_ns / mass_kg, impulse_y_ns / mass_kg
    c, s = math.cos(state.yaw), math.sin(state.yaw)
    along = dvx * c + dvy * s
    lat_x, lat_y = dvx - along * c, dvy - along * s
    return replace(state, v=max(0.0, state.v + along), slip_vx=state.slip_vx + lat_x, slip_vy=state.slip_vy + lat_y)


def make_paper_model(params: PaperModelParams, _context=None) -> "PaperModel":
    return PaperModel(params)


def make_bicycle_model(params: BicycleParams, _context=None) -> "BicycleModel":
    return BicycleModel(params)


def make_model(kind: str, params):
    """The ego model registered as `kind` (cosim.registry, kind 'dynamics')."""
    from .registry import get

    return get("dynamics", kind, field="ego.model").create(params, None)
