"""SGBM stereo depth (render.stereo), back-projection, and the label/depth sources of `cosim collect`."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from cosim.errors import FieldError, RenderError
from cosim.render.camera import Intrinsics, Mount, camera_pose_world
from cosim.render.stereo import StereoConfig, depth_to_ego_points, sgbm_depth
from cosim.scenario import CameraConfig
from cosim.world import VehicleState, WorldSnapshot

REPO = Path(__file__).resolve().parents[1]


def test_sgbm_on_a_shifted_texture_gives_f_b_over_d():
    import cv2

    rng = np.random.default_rng(0)
    texture = cv2.GaussianBlur((rng.uniform(0, 255, (200, 700))).astype(np.uint8), (3, 3), 0)
    d = 14  # px
    left = np.ascontiguousarray(texture[:, :600])
    right = np.ascontiguousarray(texture[:, d:d + 600])  # what the left sees at column u, the right sees at u - d
    fx, b = 280.0, 0.5
    depth = sgbm_depth(left, right, fx, b)
    inner = depth[20:-20, 80:-20]
    valid = np.isfinite(inner)
    assert valid.mean() > 0.95
    assert np.median(inner[valid]) == pytest.approx(fx * b / d, rel=0.05)
    assert np.isinf(depth[:, :8]).all()  # no match possible at the left border: marked invalid
    with pytest.raises(FieldError):
        sgbm_depth(left, right[:, :500], fx, b)


def test_back_projection_of_the_road_plane_is_flat_and_in_the_ego_frame():
    k = Intrinsics.from_fov(400, 200, 100.0)
    mount = Mount(forward_m=1.0, height_m=2.3)
    ego = VehicleState("ego", 5.0, 3.0, 0.4, 0.0, 4.7, 1.9, role="ego")
    pose = camera_pose_world(ego, mount)
    rows = np.arange(200)[:, None] + 0.5
    below = rows > k.cy + 2
    depth = np.where(below, 2.3 * k.fy / np.maximum(rows - k.cy, 1e-6), np.inf) * np.ones((1, 400))
    pts = depth_to_ego_points(depth.astype(np.float32), k, pose, ego)
    assert len(pts) == int(below.sum()) * 400
    np.testing.assert_allclose(pts[:, 2], 0.0, atol=1e-3)
    np.testing.assert_allclose(pts[:, 0], depth[np.isfinite(depth)] + 1.0, rtol=1e-4)  # x = z-depth + mount
    assert pts[:, 1].max() > 0 > pts[:, 1].min()  # both sides of the centre line
    # a depth step (a car's edge against the background): the pixels astride it are dropped
    step = np.full((200, 400), 20.0, np.float32)
    step[:, 200:] = 10.0
    kept = depth_to_ego_points(step, k, pose, ego, max_edge_ratio=0.03)
    assert len(kept) == 200 * (400 - 2)


def _wall_geometry(distance_m: float, cell_m: float = 0.1, half_width_m: float = 8.0, height_m: float = 5.0):
    """A fronto-parallel wall of random grey cells at x = distance, facing -x, as one scene tile."""
    from cosim.render.meshes import MeshData
    from cosim.render.scene import SceneGeometry, Tile

    rng = np.random.default_rng(3)
    ys = np.arange(half_width_m, -half_width_m, -cell_m)
    zs = np.arange(0.0, height_m, cell_m)
    gy, gz = np.meshgrid(ys, zs, indexing="ij")
    y, z = gy.ravel(), gz.ravel()
    x = np.full_like(y, distance_m)
    a = np.stack([x, y, z], 1)
    b = np.stack([x, y - cell_m, z], 1)
    c = np.stack([x, y - cell_m, z + cell_m], 1)
    d = np.stack([x, y, z + cell_m], 1)
    tri = np.stack([np.stack([a, b, c], 1), np.stack([a, c, d], 1)], 1).reshape(-1, 3)  # normals towards -x
    grey = np.repeat(rng.integers(20, 235, len(y)), 6)
    colors = np.column_stack([grey, grey, grey, np.full_like(grey, 255)]).astype(np.uint8)
    mesh = MeshData(tri.astype(np.float32), colors)
    lo, hi = tri.min(0).astype(float), tri.max(0).astype(float)
    return SceneGeometry((Tile((0, 0), mesh, lo, hi),), (0.0, -10.0, 20.0, 10.0))


@pytest.mark.gl
def test_sgbm_depth_of_a_rendered_textured_wall_at_10_m_is_within_5_percent():
    from cosim.render.session import RenderSession

    camera = CameraConfig(width_px=600, height_px=200, fov_deg=90.0, views=("stereo_left", "stereo_right"))
    try:
        session = RenderSession(None, camera, geometry=_wall_geometry(10.0))
    except RenderError as exc:
        pytest.skip(str(exc))
    with session:
        ego = VehicleState("ego", 0.0, 0.0, 0.0, 0.0, 4.7, 1.9, role="ego")
        pair = session.render_rig(WorldSnapshot(0, 0.0, ego, None), ("stereo_left", "stereo_right"))
    left, right = pair["stereo_left"], pair["stereo_right"]
    wall = np.abs(left.depth - 10.0) < 1e-3
    assert wall.mean() > 0.3  # the wall fills much of the view, at z-depth exactly 10 m
    depth = sgbm_depth(left.rgb, right.rgb, left.intrinsics.fx, camera.stereo_baseline_m)
    region = wall.copy()
    region[:, :StereoConfig().num_disparities + 8] = False  # SGBM has no match left of the search range
    valid = region & np.isfinite(depth)
    assert valid.sum() > 0.9 * region.sum()
    assert np.median(depth[valid]) == pytest.approx(10.0, rel=0.05)
    assert np.percentile(np.abs(depth[valid] - 10.0), 90) < 0.5


def test_collect_scenario_sets_the_label_and_depth_sources():
    from cosim.learning.collect import collect_scenario
    from cosim.scenario import scenario_from_dict

    base = scenario_from_dict({"name": "c", "network": "roundabout", "duration_s": 2.0})
    s = collect_scenario(base, 5, label_source="lidar", depth_source="sgbm")
    assert s.perception.type == "lidar" and s.sensors.lidar.enabled
    assert s.output.dataset_depth_source == "sgbm" and s.output.dataset
    assert s.controller.type == "mpc"  # the expert MPC drives on the detector's target
    plain = collect_scenario(base, 5)
    assert plain.perception.type == "ground_truth" and not plain.sensors.lidar.enabled
    assert plain.output.dataset_depth_source == "ground_truth"


def test_collect_scenario_with_a_learned_driver_and_its_track():
    from cosim.errors import UserError
    from cosim.learning.collect import collect_scenario
    from cosim.scenario import scenario_from_dict

    base = scenario_from_dict({"name": "c", "network": "roundabout", "duration_s": 2.0})
    models = REPO / "models" / "policy_warp"
    for track in (False, True):
        s = collect_scenario(base, 5, driver=str(models), driver_track=track)
        assert s.controller.type == "policy" and s.controller.params.track is track
        assert s.expert.type == "mpc" and "policy" in s.sensors.camera.views
    with pytest.raises(UserError, match="--driver-track needs --driver"):
        collect_scenario(base, 5, driver_track=True)


@pytest.mark.gl
def test_collect_with_lidar_labels_and_sgbm_depth(tmp_path):
    """A 1.5 s collection: SGBM depth stored with GT beside it; pose labels from the LiDAR track."""
    from cosim.learning.collect import collect, read_frames
    from cosim.learning.dataset import read_manifest, read_shard

    suite = tmp_path / "s.yaml"
    suite.write_text("name: s\nbase: {}\nset:\n  name: s\n  duration_s: 1.0\nmatrix:\n  seed: [0]\n".format(
        json.dumps(str(REPO / "scenarios" / "roundabout.yaml"))))
    try:
        result = collect(suite, tmp_path / "data", every_frames=5, progress=False, label_source="lidar",
                         depth_source="sgbm")
    except RenderError as exc:
        pytest.skip(str(exc))
    assert result["failed"] == 0 and result["frames"] == 2
    extra = read_manifest(tmp_path / "data").extra
    assert extra["depth_source"] == "sgbm" and extra["label_source"] == "mpc(lidar)"
    shard = read_shard(next((tmp_path / "data").rglob("dataset.npz")))
    np.testing.assert_allclose(shard["pose"][:, :2], shard["pose_gt"][:, :2], atol=0.3)
    f = read_frames(shard, 1)
    both = np.isfinite(f["depth"]) & np.isfinite(f["depth_gt"]) & (f["depth_gt"] < 20)
    assert both.mean() > 0.3
    assert np.median(np.abs(f["depth"][both] - f["depth_gt"][both]) / f["depth_gt"][both]) < 0.1


def test_stereo_config_validation():
    with pytest.raises(FieldError, match="num_disparities"):
        StereoConfig(num_disparities=40)
    with pytest.raises(FieldError, match="block_size"):
        StereoConfig(block_size=4)
    assert replace(StereoConfig(), mode="hh").mode == "hh"
    assert math.isfinite(StereoConfig().max_depth_m)
