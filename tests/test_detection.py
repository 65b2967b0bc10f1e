"""The classical detector and target track (cosim.detection), and `perception.type: lidar` in a real episode."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.detection import (Box, DetectorConfig, LidarConfig, TargetTracker, detect_vehicles, fit_ground,
                             prune_by_distance, select_target)
from cosim.errors import FieldError, ScenarioError
from cosim.world import VehicleState, WorldSnapshot

CFG = DetectorConfig()


def _yaw_error(a: float, b: float, period: float = math.pi) -> float:
    """|a - b| modulo the box's symmetry (a box looks the same turned by pi)."""
    d = (a - b + period / 2) % period - period / 2
    return abs(d)


def _box_surface(x, y, yaw, length, width, height, sensor=(0.0, 0.0), spacing=0.06, rng=None):
    """Points on the faces of a box that the sensor can see (outward normal towards it), plus its roof."""
    rng = rng or np.random.default_rng(0)
    c, s = math.cos(yaw), math.sin(yaw)
    centre = np.array([x, y])
    pts = []
    for axis, half, other in ((0, length / 2, width / 2), (1, width / 2, length / 2)):
        for sign in (-1.0, 1.0):
            normal_local = np.array([sign, 0.0]) if axis == 0 else np.array([0.0, sign])
            normal = np.array([c * normal_local[0] - s * normal_local[1], s * normal_local[0] + c * normal_local[1]])
            face_centre = centre + normal * half
            if normal @ (np.asarray(sensor) - face_centre) <= 0:
                continue
            along = np.arange(-other, other + 1e-9, spacing)
            up = np.arange(0.1, height, spacing)
            a, u = np.meshgrid(along, up)
            tangent = np.array([-normal[1], normal[0]])
            xy = face_centre + a.ravel()[:, None] * tangent
            pts.append(np.column_stack([xy, u.ravel()]))
    cloud = np.concatenate(pts)
    return cloud + rng.normal(0.0, 0.01, cloud.shape)


def _ground(rng, n=4000, extent=40.0):
    xy = rng.uniform(-extent, extent, (n, 2))
    return np.column_stack([xy, rng.normal(0.0, 0.01, n)])


@pytest.mark.parametrize("x, y, yaw", [(15.0, 0.0, 0.0), (12.0, 3.0, 0.6), (22.0, -4.0, -0.35), (8.0, 1.0, 1.2),
                                       (25.0, 2.0, 0.05)])
def test_box_at_known_pose_is_recovered(x, y, yaw):
    rng = np.random.default_rng(1)
    cloud = np.concatenate([_box_surface(x, y, yaw, CFG.prior_length_m, CFG.prior_width_m, 1.5, rng=rng),
                            _ground(rng)])
    boxes = detect_vehicles(cloud, CFG)
    assert len(boxes) == 1
    b = boxes[0]
    assert math.hypot(b.x - x, b.y - y) < 0.2
    assert math.degrees(_yaw_error(b.yaw, yaw)) < 3.0
    assert math.degrees(_yaw_error(b.yaw, yaw, 2 * math.pi)) < 3.0  # driving away: the heading too


def test_a_longer_car_seen_along_two_sides_keeps_its_observed_size():
    rng = np.random.default_rng(2)
    x, y, yaw = 10.0, 4.0, 0.9
    cloud = np.concatenate([_box_surface(x, y, yaw, 6.0, 2.2, 1.8, rng=rng), _ground(rng)])
    (b,) = detect_vehicles(cloud, CFG)
    assert b.length_m == pytest.approx(6.0, abs=0.15) and b.width_m == pytest.approx(2.2, abs=0.15)
    assert math.hypot(b.x - x, b.y - y) < 0.2 and math.degrees(_yaw_error(b.yaw, yaw)) < 3.0


def test_real_lidar_on_a_car_mesh_recovers_its_pose():
    """The Embree LiDAR on render.meshes' car body: the detector's box within 0.2 m and 3 degrees."""
    from cosim.render.lidar import Lidar

    floor = np.array([[[-200, -200, 0], [200, -200, 0], [200, 200, 0]],
                      [[-200, -200, 0], [200, 200, 0], [-200, 200, 0]]], float)
    lidar = Lidar(LidarConfig(enabled=True), triangles=floor, seed=4)
    ego = VehicleState("ego", 0.0, 0.0, 0.0, 0.0, 4.7, 1.9, role="ego")
    for x, y, yaw in ((9.0, 0.5, 0.1), (18.0, -3.0, -0.5), (27.0, 2.0, 0.3)):
        target = VehicleState("t", x, y, yaw, 0.0, 4.7, 1.9, 1.5, role="target")
        cloud = lidar.sweep(WorldSnapshot(0, 0.0, ego, target))
        boxes = prune_by_distance(detect_vehicles(cloud, CFG), CFG)
        assert len(boxes) == 1, (x, y, boxes)
        b = boxes[0]
        assert math.hypot(b.x - x, b.y - y) < 0.2, (x, y, b)
        assert math.degrees(_yaw_error(b.yaw, yaw)) < 3.0, (yaw, b)


def test_trees_and_poles_are_not_cars():
    rng = np.random.default_rng(3)
    parts = [_ground(rng)]
    # a trunk 0.35 m wide up to 2 m with the tip of a crown above it (all a LiDAR sees of a tree nearby)
    trunk = np.column_stack([rng.uniform(-0.17, 0.17, (400, 2)) + [6.0, -5.0], rng.uniform(0.0, 2.0, 400)])
    crown = np.column_stack([rng.uniform(-0.6, 0.6, (200, 2)) + [6.0, -5.0], rng.uniform(1.7, 2.0, 200)])
    pole = np.column_stack([rng.uniform(-0.09, 0.09, (300, 2)) + [12.0, 4.0], rng.uniform(0.0, 7.0, 300)])
    wall = np.column_stack([rng.uniform(20, 32, 3000), np.full(3000, -9.0), rng.uniform(0, 6, 3000)])  # a building
    cloud = np.concatenate(parts + [trunk, crown, pole, wall])
    assert detect_vehicles(cloud, CFG) == []
    car = _box_surface(14.0, 0.0, 0.0, 4.7, 1.9, 1.5, rng=rng)
    (b,) = detect_vehicles(np.concatenate([cloud, car]), CFG)
    assert b.x == pytest.approx(14.0, abs=0.2)


def test_ground_plane_is_fitted_on_a_slope():
    rng = np.random.default_rng(5)
    xy = rng.uniform(-30, 30, (5000, 2))
    z = 0.02 * xy[:, 0] - 0.01 * xy[:, 1] + 0.3 + rng.normal(0, 0.01, 5000)
    plane = fit_ground(np.column_stack([xy, z]), CFG)
    np.testing.assert_allclose(plane, [0.02, -0.01, 0.3], atol=0.005)


def test_distance_heuristic_prunes_and_selects():
    near = Box(12.0, 0.5, 0.0, 4.7, 1.9, 1.5, 100)
    far = Box(45.0, 0.0, 0.0, 4.7, 1.9, 1.5, 100)  # beyond max_distance_m
    behind = Box(-8.0, 0.0, 0.0, 4.7, 1.9, 1.5, 100)
    side = Box(16.0, -6.0, 0.0, 4.7, 1.9, 1.5, 100)
    assert prune_by_distance([far, behind, side, near], CFG) == [side, near]
    assert select_target([far, behind, side, near], CFG) is near  # nearest the ego
    assert select_target([near, side], CFG, predicted=(15.5, -5.0)) is side  # nearest the prediction
    assert select_target([near], CFG, predicted=(30.0, 10.0)) is None  # outside the gate
    assert select_target([behind, side], CFG, predicted=(-7.0, 1.0)) is behind  # a tracked car may pass the ego


def test_tracker_estimates_speed_heading_and_coasts():
    dt, v, yaw = 0.1, 8.0, 0.4
    tracker = TargetTracker(CFG, dt)
    rng = np.random.default_rng(6)
    for k in range(30):
        tracker.predict()
        t = k * dt
        x, y = 20.0 + v * t * math.cos(yaw), 5.0 + v * t * math.sin(yaw)
        # the ego sits still at the origin, turned by 0.3 rad: the box is given in its frame
        c, s = math.cos(0.3), math.sin(0.3)
        bx, by = c * x + s * y + rng.normal(0, 0.03), -s * x + c * y + rng.normal(0, 0.03)
        box_yaw = yaw - 0.3 + math.pi * (k == 0)  # the first box faces the wrong way
        tracker.update(Box(bx, by, box_yaw, 4.7, 1.9, 1.5, 100), 0.0, 0.0, 0.3)
    assert tracker.speed == pytest.approx(v, abs=0.3)
    assert abs(math.remainder(tracker.yaw - yaw, 2 * math.pi)) < 0.05  # motion fixed the flipped heading
    for miss in range(CFG.coast_frames):
        tracker.predict()
        tracker.update(None, 0.0, 0.0, 0.3)
        assert tracker.active
    tracker.predict()
    tracker.update(None, 0.0, 0.0, 0.3)
    assert not tracker.active


def test_config_errors_name_their_field():
    with pytest.raises(FieldError, match="min_top_m"):
        DetectorConfig(min_top_m=3.0)
    with pytest.raises(FieldError, match="body_band_m"):
        DetectorConfig(body_band_m=(1.0, 0.5))
    from cosim.scenario import scenario_from_dict

    with pytest.raises(ScenarioError, match="sensors.lidar.enabled"):
        scenario_from_dict({"name": "t", "network": "roundabout", "perception": {"type": "lidar"}})
    with pytest.raises(ScenarioError, match="perception.lidar.gate_mm"):
        scenario_from_dict({"name": "t", "network": "roundabout", "perception": {"type": "lidar",
                                                                                   "lidar": {"gate_mm": 2}},
                            "sensors": {"lidar": {"enabled": True}}})


def test_lidar_perception_in_a_real_episode(scenario_dict):
    """`perception.type: lidar` drives the MPC on the detector's track; the estimate stays on the target."""
    from cosim.loop import run_episode
    from cosim.scenario import scenario_from_dict

    scenario = scenario_from_dict(scenario_dict(duration_s=4.0, perception={"type": "lidar"},
                                                sensors={"lidar": {"enabled": True}}))
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as tmp:
        result = run_episode(scenario, Path(tmp))
    log = result.log
    assert result.status == "completed" and result.summary["collisions"] == 0
    assert np.all(log["lidar_detected"])  # the target was found in every sweep
    err = np.hypot(log["lidar_est_x"] - log["target_x"], log["lidar_est_y"] - log["target_y"])
    assert err.max() < 0.3
    assert result.timings["lidar_detect_ms_median"] is not None
    assert log["ego_v"][-1] > 2.0  # it pursued
