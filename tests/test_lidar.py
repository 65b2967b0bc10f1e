"""The simulated LiDAR (render.lidar): ranges against analytic geometry, ray counts, labels, rate, seeding."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from cosim.detection import LidarConfig
from cosim.errors import FieldError
from cosim.world import VehicleState, WorldSnapshot

EGO = VehicleState("ego", 0.0, 0.0, 0.0, 0.0, 4.7, 1.9, role="ego")


def _quad(a, b, c, d):
    return [[a, b, c], [a, c, d]]


def _room(wall_x: float = 10.0, half: float = 30.0, height: float = 8.0) -> np.ndarray:
    """A closed box around the sensor: floor z=0, ceiling, a wall at x = wall_x, the others far."""
    h, z = half, height
    tris = []
    tris += _quad([-h, -h, 0], [h, -h, 0], [h, h, 0], [-h, h, 0])  # floor
    tris += _quad([-h, -h, z], [-h, h, z], [h, h, z], [h, -h, z])  # ceiling
    tris += _quad([wall_x, -h, 0], [wall_x, h, 0], [wall_x, h, z], [wall_x, -h, z])  # the wall ahead
    tris += _quad([-h, -h, 0], [-h, -h, z], [-h, h, z], [-h, h, 0])
    tris += _quad([-h, h, 0], [-h, h, z], [h, h, z], [h, h, 0])
    tris += _quad([-h, -h, 0], [h, -h, 0], [h, -h, z], [-h, -h, z])
    return np.array(tris, float)


def _lidar(config=None, triangles=None, seed=0):
    from cosim.render.lidar import Lidar

    return Lidar(config or LidarConfig(enabled=True), triangles=_room() if triangles is None else triangles, seed=seed)


def _snap(frame=0, ego=EGO, target=None, others=()):
    return WorldSnapshot(frame, 0.1 * frame, ego, target, tuple(others))


def test_every_ray_of_a_closed_room_returns_and_the_wall_is_at_its_distance():
    noise = 0.02
    lidar = _lidar(LidarConfig(enabled=True, range_noise_m=noise))
    cloud = lidar.sweep(_snap())
    assert lidar.n_rays == 64 * 2048
    assert cloud.shape == (64 * 2048, 4) and cloud.dtype == np.float32  # nothing escapes a closed room
    # rays that hit the wall: their true range is known from their direction alone
    d = lidar.directions
    t_wall = (10.0 - 0.0) / np.where(d[:, 0] > 1e-6, d[:, 0], np.nan)
    hits_wall = np.isfinite(t_wall) & (1.73 + t_wall * d[:, 2] > 0.05) & (np.abs(t_wall * d[:, 1]) < 29)
    measured = np.linalg.norm(cloud[:, :3] - [0.0, 0.0, 1.73], axis=1)
    error = measured[hits_wall] - t_wall[hits_wall]
    assert hits_wall.sum() > 10000
    assert abs(float(np.mean(error))) < 0.002  # unbiased
    assert 0.9 * noise < float(np.std(error)) < 1.1 * noise  # the configured 1-sigma noise
    assert np.all(np.abs(error) < 6 * noise)
    near_ahead = hits_wall & (np.abs(d[:, 1]) < 0.05)
    np.testing.assert_allclose(cloud[near_ahead, 0], 10.0, atol=6 * noise)


def test_noise_free_floor_points_lie_on_the_floor_and_rays_fan_as_configured():
    floor = np.array(_quad([-500, -500, 0], [500, -500, 0], [500, 500, 0], [-500, 500, 0]), float)
    cfg = LidarConfig(enabled=True, range_noise_m=0.0, channels=16, azimuth_steps=360, upper_fov_deg=-2.0)
    lidar = _lidar(cfg, floor)
    cloud = lidar.sweep(_snap())
    assert len(cloud) == 16 * 360  # every channel looks down: all reach the floor within 120 m
    np.testing.assert_allclose(cloud[:, 2], 0.0, atol=1e-4)
    # range of channel k: 1.73 / sin(-elevation_k), at every azimuth
    expected = 1.73 / np.sin(-cfg.elevations_rad())
    np.testing.assert_allclose(lidar.last_ranges, np.repeat(expected[:, None], 360, 1), rtol=1e-4)
    azimuth = np.arctan2(cloud[:, 1], cloud[:, 0]).reshape(16, 360)
    np.testing.assert_allclose(np.cos(azimuth - cfg.azimuths_rad()[None]), 1.0, atol=1e-6)


def test_ray_count_range_limit_and_dropout():
    open_floor = np.array(_quad([-500, -500, 0], [500, -500, 0], [500, 500, 0], [-500, 500, 0]), float)
    cfg = LidarConfig(enabled=True, range_noise_m=0.0, range_m=50.0)
    cloud = _lidar(cfg, open_floor).sweep(_snap())
    # channels at or above the horizon and those reaching the floor beyond 50 m return nothing
    el = cfg.elevations_rad()
    expected = sum(2048 for e in el if e < 0 and 1.73 / math.sin(-e) < 50.0)
    assert len(cloud) == expected
    assert np.linalg.norm(cloud[:, :3] - [0, 0, 1.73], axis=1).max() < 50.0
    dropped = _lidar(replace(cfg, dropout=0.2), open_floor).sweep(_snap())
    assert 0.78 * expected < len(dropped) < 0.82 * expected


def test_cars_are_hit_labelled_and_the_ego_is_not_drawn():
    lidar = _lidar(LidarConfig(enabled=True, range_noise_m=0.0))
    target = VehicleState("t", 8.0, 0.0, 0.0, 0.0, 4.7, 1.9, role="target")
    other = VehicleState("o", 3.0, -4.0, math.pi / 2, 0.0, 4.0, 1.8)
    cloud = lidar.sweep(_snap(target=target, others=(other,)))
    labels = cloud[:, 3].astype(int)
    on_target, on_other = cloud[labels == 1], cloud[labels == 2]
    assert len(on_target) > 200 and len(on_other) > 100
    # the target's rear face is at x = 8 - 4.7/2 (the body is 4 cm short of the box, lights 1 cm proud)
    assert on_target[:, 0].min() == pytest.approx(8.0 - 4.7 / 2, abs=0.04)
    assert np.all(np.abs(on_target[:, 1]) <= 0.95 + 1e-3) and on_target[:, 2].max() <= 1.5 + 1e-3
    # nothing inside the ego's own footprint: it is not in the scene
    inside = (np.abs(cloud[:, 0]) < 2.3) & (np.abs(cloud[:, 1]) < 0.9) & (cloud[:, 2] > 0.05)
    assert not inside.any()
    # the windowed car cast equals casting every ray at the cars
    full = lidar._car_scene

    def every_ray(snapshot, position):
        scene, ids, _ = full(snapshot, position)
        return scene, ids, np.arange(lidar.n_rays)

    lidar._car_scene = every_ray
    np.testing.assert_array_equal(lidar.sweep(_snap(target=target, others=(other,))), cloud)


def test_rotation_rate_seed_and_restart():
    lidar = _lidar(LidarConfig(enabled=True, rate_hz=5.0))
    first, new0 = lidar.scan(_snap(0))
    second, new1 = lidar.scan(_snap(1))
    third, new2 = lidar.scan(_snap(2))
    assert (new0, new1, new2) == (True, False, True)  # 5 Hz at a 10 Hz control rate: every other step
    assert second is first and not np.array_equal(third, first)  # fresh noise in a fresh sweep
    again, _ = lidar.scan(_snap(0))  # a new episode restarts the noise stream
    np.testing.assert_array_equal(again, first)
    other_seed, _ = _lidar(LidarConfig(enabled=True, rate_hz=5.0), seed=1).scan(_snap(0))
    assert not np.array_equal(other_seed, first)


def test_points_follow_the_ego_pose():
    """The same room seen from a moved and turned ego gives the same points in the ego frame."""
    cfg = LidarConfig(enabled=True, range_noise_m=0.0, azimuth_steps=512)
    here = _lidar(cfg).sweep(_snap())
    yaw, shift = 0.7, np.array([3.0, -2.0])
    rot = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
    room = _room()
    moved = room.copy()
    moved[..., :2] = room[..., :2] @ rot.T + shift
    ego = replace(EGO, x=float(shift[0]), y=float(shift[1]), yaw=yaw)
    there = _lidar(cfg, moved).sweep(_snap(ego=ego))
    np.testing.assert_allclose(there, here, atol=2e-3)


def test_config_validation_names_the_field():
    with pytest.raises(FieldError, match="lower_fov_deg"):
        LidarConfig(upper_fov_deg=-30.0, lower_fov_deg=-10.0)
    with pytest.raises(FieldError, match="dropout"):
        LidarConfig(dropout=1.0)
    with pytest.raises(FieldError, match="rate_hz"):
        LidarConfig(rate_hz=0.0)


def test_sensor_plugin_on_a_real_network(straight_net):
    """`sensors.lidar` built from the registry over a netconvert network: road points at z = 0."""
    from cosim.interfaces import BuildContext
    from cosim.registry import get

    entry = get("sensor", "lidar")
    ctx = BuildContext(model=None, step_s=0.1, seed=3, net_path=straight_net)
    sensor = entry.create(LidarConfig(enabled=True, range_noise_m=0.0), ctx)
    try:
        ego = VehicleState("ego", 100.0, -4.8, 0.0, 0.0, 4.7, 1.9, role="ego")
        data = sensor.capture(_snap(ego=ego))
        assert set(data) == set(sensor.names) == {"lidar", "lidar_info"}
        cloud = data["lidar"]
        # over the carriageway (world y in (-6.4, 0)) the first surface down is asphalt (0) or a marking (0.02)
        on_road = (ego.y + cloud[:, 1] > -6.2) & (ego.y + cloud[:, 1] < -0.2) & (cloud[:, 2] < 0.5)
        assert on_road.sum() > 1000
        assert np.all((cloud[on_road, 2] > -1e-3) & (cloud[on_road, 2] < 0.021))
        assert data["lidar_info"][4] == 1.0
    finally:
        sensor.close()
        sensor.close()  # idempotent


def test_video_map_shows_the_sweep(straight_net, tmp_path):
    """`--video` with the LiDAR on: returns above the ground are dotted on the map panel."""
    from cosim.render.video import _LIDAR, EpisodeVideo

    ego = VehicleState("ego", 100.0, -4.8, 0.0, 0.0, 4.7, 1.9, role="ego")
    snap = _snap(ego=ego)
    video = EpisodeVideo(tmp_path / "v.mp4", 10.0, straight_net)
    wall = np.array([[x, y, 1.0, 0.0] for x in np.arange(20.0, 30.0, 0.2) for y in (20.0,)], np.float32)
    plain = video.compose(snap)
    dotted = video.compose(snap, lidar=wall)
    changed = np.any(dotted != plain, axis=2)
    assert changed.any() and np.all(dotted[changed] == _LIDAR)
    ground = np.array([[25.0, 20.0, 0.0, 0.0]], np.float32)
    np.testing.assert_array_equal(video.compose(snap, lidar=ground), plain)  # ground returns are not drawn
