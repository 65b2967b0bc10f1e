"""A pool of car nodes in a pyrender scene, reused across steps (no GL at import)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from cosim.world import VehicleState, WorldSnapshot

from .meshes import MeshData, car_meshes

TARGET_COLOR = (230, 24, 24)
# traffic colours too close to the target's are muted so the target stays unmistakable
_TARGET_LOOKALIKE_DISTANCE = 90.0


def display_color(vehicle: VehicleState) -> tuple[int, int, int]:
    if vehicle.role == "target":
        return TARGET_COLOR
    rgb = np.asarray(vehicle.color, float)
    if np.linalg.norm(rgb - TARGET_COLOR) < _TARGET_LOOKALIKE_DISTANCE:
        rgb = 0.45 * rgb + 0.55 * np.array([120.0, 110.0, 110.0])
    return tuple(int(v) for v in rgb)


def vehicle_pose(vehicle: VehicleState) -> np.ndarray:
    c, s = math.cos(vehicle.yaw), math.sin(vehicle.yaw)
    pose = np.eye(4)
    pose[:2, :2] = [[c, -s], [s, c]]
    pose[0, 3], pose[1, 3] = vehicle.x, vehicle.y
    return pose


def to_pyrender_mesh(pyrender, mesh: MeshData):
    """One flat-coloured primitive (vertex colours carry the baked lighting)."""
    positions, colors, indices = mesh.indexed()
    primitive = pyrender.Primitive(
        positions=positions, color_0=colors, indices=indices, mode=pyrender.GLTF.TRIANGLES,
        material=pyrender.MetallicRoughnessMaterial(baseColorFactor=[1.0, 1.0, 1.0, 1.0], doubleSided=False),
    )
    return pyrender.Mesh([primitive])


@dataclass(eq=False)
class _Slot:
    key: tuple
    body: object  # pyrender Node
    lights: object  # pyrender Node, bright rear lights
    radius_m: float
    triangles: tuple[int, int]  # (body, brake lights)
    vehicle_id: Optional[str] = None


@dataclass(eq=False)
class VehiclePool:
    """Nodes for every car in a snapshot; a car that leaves frees its slot for a look-alike."""

    pyrender: object
    scene: object
    slots: dict[str, _Slot] = field(default_factory=dict)
    free: dict[tuple, list[_Slot]] = field(default_factory=dict)
    created: int = 0

    def update(self, snapshot: WorldSnapshot, draw_ego: bool = False) -> list[tuple[_Slot, VehicleState]]:
        vehicles = [] if snapshot.target is None else [snapshot.target]
        vehicles += list(snapshot.others)
        present = {v.id for v in vehicles}
        for vid in [k for k in self.slots if k not in present]:
            slot = self.slots.pop(vid)
            slot.vehicle_id = None
            slot.body.mesh.is_visible = False
            slot.lights.mesh.is_visible = False
            self.free.setdefault(slot.key, []).append(slot)
        placed = []
        for v in vehicles:
            key = (round(v.length_m, 2), round(v.width_m, 2), round(v.height_m, 2), display_color(v))
            slot = self.slots.get(v.id)
            if slot is not None and slot.key != key:  # its look changed: give it a matching slot
                self.slots.pop(v.id)
                slot.body.mesh.is_visible = slot.lights.mesh.is_visible = False
                self.free.setdefault(slot.key, []).append(slot)
                slot = None
            if slot is None:
                stack = self.free.get(key)
                slot = stack.pop() if stack else self.new_slot(key)
                slot.vehicle_id = v.id
                self.slots[v.id] = slot
            pose = vehicle_pose(v)
            self.scene.set_pose(slot.body, pose)
            self.scene.set_pose(slot.lights, pose)
            placed.append((slot, v))
        return placed

    def new_slot(self, key) -> _Slot:
        """Two nodes (body, brake lights) for a car of this look: (length, width, height, colour)."""
        length, width, height, colour = key
        meshes = car_meshes(length, width, height, colour)
        body = self.scene.add(to_pyrender_mesh(self.pyrender, meshes.body))
        lights = self.scene.add(to_pyrender_mesh(self.pyrender, meshes.brake_lights))
        body.mesh.is_visible = lights.mesh.is_visible = False
        self.created += 1
        radius = 0.5 * math.hypot(length, width) + 0.1
        return _Slot(key, body, lights, radius, (meshes.body.n_triangles, meshes.brake_lights.n_triangles))
