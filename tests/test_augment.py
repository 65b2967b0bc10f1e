"""Depth-based novel views (learning/augment.py) and their evaluation (learning/eval_augment.py)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from cosim.errors import FieldError
from cosim.render.camera import (Intrinsics, Mount, camera_pose_world, centre_crop_box, crop_resize, policy_intrinsics,
                                 world_to_camera_cv)
from cosim.world import VehicleState
from cosim.learning.augment import (
    AugmentConfig,
    WarpConfig,
    bench_warp,
    gaze_offset,
    offset_camera_transforms,
    offset_vehicle,
    paper_crop_px,
    relabel,
    rotated_crop,
    sample_offsets,
    synthetic_street,
    unrelabel,
    warp,
)
from cosim.learning.eval_augment import psnr, ssim

K_MAIN = Intrinsics.from_fov(1200, 352, 130.0)
K_POLICY = policy_intrinsics(K_MAIN)
MOUNT = Mount(height_m=2.3)
SKY = (172, 203, 236)


def _plane(z_m: float, stripe_cols=(596, 604), rows=None):
    """A fronto-parallel plane at z-depth z_m, grey, with a bright vertical stripe (and sky rows)."""
    rgb = np.full((K_MAIN.height_px, K_MAIN.width_px, 3), 60, np.uint8)
    rgb[:, stripe_cols[0]:stripe_cols[1]] = 250
    depth = np.full((K_MAIN.height_px, K_MAIN.width_px), z_m, np.float32)
    if rows is not None:  # rows above `rows` are sky: no hit
        rgb[:rows] = SKY
        depth[:rows] = np.inf
    return rgb, depth


def _stripe_column(img: np.ndarray, rows=slice(None)) -> float:
    """Centroid column (pixel-centre coordinates) of the bright stripe in the output."""
    profile = img[rows, :, 0].astype(float).mean(axis=0) - 60.0
    profile[profile < 5] = 0.0
    cols = np.arange(img.shape[1]) + 0.5
    return float((profile * cols).sum() / profile.sum())


# ---------------------------------------------------------------------- (a) analytic geometry
@pytest.mark.parametrize("z_m, b_m", [(10.0, 1.0), (5.0, -2.0), (20.0, 3.0)])
def test_lateral_move_shifts_a_plane_by_f_b_over_z(z_m, b_m):
    rgb, depth = _plane(z_m)
    images, holes = warp(rgb, depth, K_MAIN, MOUNT, [(0.0, 0.0, 0.0), (0.0, b_m, 0.0)])
    shift = _stripe_column(images[1]) - _stripe_column(images[0])
    # the camera moves left by b: the plane moves right by f b / z (policy pixels)
    assert shift == pytest.approx(K_POLICY.fx * b_m / z_m, abs=0.1)
    assert not holes[1].any()


def test_forward_move_magnifies_a_plane_about_the_principal_point():
    z_m, d_m = 10.0, 2.0
    rgb, depth = _plane(z_m, stripe_cols=(746, 754))  # 150 px right of the centre
    images, _ = warp(rgb, depth, K_MAIN, MOUNT, [(0.0, 0.0, 0.0), (d_m, 0.0, 0.0)])
    c0, c1 = _stripe_column(images[0]), _stripe_column(images[1])
    assert c1 - K_POLICY.cx == pytest.approx((c0 - K_POLICY.cx) * z_m / (z_m - d_m), abs=0.15)


def test_sky_stays_sky_under_translation():
    rgb, depth = _plane(8.0, rows=120)
    images, holes = warp(rgb, depth, K_MAIN, MOUNT, [(0.0, 2.0, 0.0), (1.0, -1.0, 0.0)])
    sky_rows = images[:, :30]  # well above the plane's top edge in every view
    assert (sky_rows == np.array(SKY, np.uint8)).all()
    assert not holes[:, :30].any()


def test_offset_camera_transforms_match_the_renderers_world_route():
    """An independent route: camera_pose_world of the ego and of the moved ego (render/camera.py)."""
    mount = Mount(forward_m=1.5, left_m=0.2, height_m=2.3, pitch_rad=0.08)
    ego = VehicleState("ego", 30.0, -4.0, 0.7, 5.0, 4.5, 1.8, role="ego")
    offsets = np.array([(0.0, 0.0, 0.2), (1.2, -0.7, -0.05), (0.0, 2.0, 0.0)])
    a, b = offset_camera_transforms(mount, offsets)
    src_pose = camera_pose_world(ego, mount)
    pts_cam = np.array([[1.0, 0.5, 8.0], [-3.0, 1.2, 20.0], [0.2, -1.0, 4.0]])
    pts_world = (src_pose[:3, :3] @ (pts_cam * [1, -1, -1]).T).T + src_pose[:3, 3]  # CV -> GL -> world
    for k, o in enumerate(offsets):
        dst_pose = camera_pose_world(offset_vehicle(ego, o), mount)
        expected = world_to_camera_cv(dst_pose, pts_world)
        np.testing.assert_allclose(pts_cam @ a[k].T + b[k], expected, atol=1e-9)


def test_yaw_about_the_ego_centre_moves_a_forward_mounted_camera():
    """Pure yaw with the camera on the ego's centre: a plane at infinity shifts by f tan(yaw);
    mounted 2 m forward the camera also slides sideways, so a near plane shifts differently."""
    rgb, depth = _plane(1e5)
    yaw = 0.05
    centre = warp(rgb, depth, K_MAIN, Mount(height_m=2.3), [(0, 0, 0), (0, 0, yaw)]).images
    assert _stripe_column(centre[1]) - _stripe_column(centre[0]) == pytest.approx(
        K_POLICY.fx * math.tan(yaw), abs=0.1)
    rgb, depth = _plane(4.0)
    ahead = warp(rgb, depth, K_MAIN, Mount(forward_m=2.0, height_m=2.3), [(0, 0, 0), (0, 0, yaw)]).images
    # the camera moves left by 2 sin(yaw) and turns left: the near plane shifts right by more
    x_cam = np.array([0.0, 0.0, 4.0])  # the stripe's point, source camera
    a, b = offset_camera_transforms(Mount(forward_m=2.0, height_m=2.3), [(0, 0, yaw)])
    p = a[0] @ x_cam + b[0]
    expected = K_POLICY.fx * p[0] / p[2]
    assert _stripe_column(ahead[1]) - _stripe_column(ahead[0]) == pytest.approx(expected, abs=0.15)
    assert expected > K_POLICY.fx * math.tan(yaw) + 1.0


# ---------------------------------------------------------------------- (b) labels
def test_relabel_hand_computed_cases():
    np.testing.assert_allclose(relabel([10.0, 0.0, 0.0], [0.0, 1.0, 0.0]), [10.0, -1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(relabel([10.0, 0.0, 0.0], [0.0, 0.0, math.pi / 2]), [0.0, -10.0, -math.pi / 2],
                               atol=1e-12)
    # ego' 2 m ahead, turned 0.3 rad left; target 12 m ahead, 1 m left, heading 0.1
    x, y = 10.0, 1.0
    c, s = math.cos(0.3), math.sin(0.3)
    np.testing.assert_allclose(relabel([12.0, 1.0, 0.1], [2.0, 0.0, 0.3]), [c * x + s * y, -s * x + c * y, -0.2],
                               atol=1e-12)


def test_relabel_round_trips_and_broadcasts():
    rng = np.random.default_rng(3)
    poses = np.column_stack([rng.uniform(-30, 30, 50), rng.uniform(-30, 30, 50), rng.uniform(-3.1, 3.1, 50)])
    offsets = sample_offsets(rng, 8.0)[:, None, :]  # (32, 1, 3) against (50, 3)
    moved = relabel(poses, offsets)
    assert moved.shape == (32, 50, 3)
    back = unrelabel(moved, offsets)
    np.testing.assert_allclose(back[..., :2], np.broadcast_to(poses[..., :2], back[..., :2].shape), atol=1e-12)
    dyaw = (back[..., 2] - poses[..., 2] + np.pi) % (2 * np.pi) - np.pi
    np.testing.assert_allclose(dyaw, 0.0, atol=1e-12)
    assert relabel(poses[0], np.zeros(3)) == pytest.approx(poses[0])


def test_relabel_agrees_with_moving_the_ego_in_the_world():
    ego = VehicleState("ego", 100.0, 50.0, 2.0, 5.0, 4.5, 1.8, role="ego")
    target = VehicleState("target", 108.0, 57.0, 2.4, 5.0, 4.5, 1.8, role="target")

    def relative(a, b):
        c, s = math.cos(a.yaw), math.sin(a.yaw)
        dx, dy = b.x - a.x, b.y - a.y
        return np.array([c * dx + s * dy, -s * dx + c * dy, (b.yaw - a.yaw + math.pi) % (2 * math.pi) - math.pi])

    offset = np.array([0.7, -1.9, 0.12])
    np.testing.assert_allclose(relabel(relative(ego, target), offset),
                               relative(offset_vehicle(ego, offset), target), atol=1e-9)


# ---------------------------------------------------------------------- (c) identity
def test_identity_offset_reproduces_crop_resize_exactly():
    rgb, depth = synthetic_street(K_MAIN, MOUNT)
    images, holes = warp(rgb, depth, K_MAIN, MOUNT, np.zeros((2, 3)))
    assert (images == crop_resize(rgb)[None]).all() and not holes.any()
    # the warp path itself (a negligible offset) reproduces it within rounding
    near, near_holes = warp(rgb, depth, K_MAIN, MOUNT, [(1e-9, 0.0, 0.0)])
    assert psnr(near[0], crop_resize(rgb)) > 40.0
    assert near_holes.mean() < 0.005


@pytest.mark.parametrize("bearing_deg, yaw_deg", [(40.0, 17.0), (-55.0, -30.0), (10.0, 0.0), (62.0, 30.0),
                                                    (20.0, 30.0)])
def test_a_turned_crop_shows_a_far_stripe_at_bearing_minus_yaw(bearing_deg, yaw_deg):
    """A vertical stripe at infinity, `bearing_deg` left of the axis in the main image, lies at
    bearing - yaw in the crop of a camera turned left by yaw."""
    u = round(K_MAIN.cx - K_MAIN.fx * math.tan(math.radians(bearing_deg)))  # + left: columns to the left
    rgb, _ = _plane(1e5, stripe_cols=(u - 4, u + 4))  # columns u-4 .. u+3: centred on u (pixel centres)
    image, offset = rotated_crop(rgb, K_MAIN, MOUNT, math.radians(yaw_deg), (600, 350), (128, 128))
    expected = K_POLICY.cx - K_POLICY.fx * math.tan(math.atan((K_MAIN.cx - u) / K_MAIN.fx) - math.radians(yaw_deg))
    assert _stripe_column(image, rows=slice(40, 88)) == pytest.approx(expected, abs=0.15)
    assert offset.tolist() == pytest.approx([0.0, 0.0, math.radians(yaw_deg)])


@pytest.mark.parametrize("yaw_deg", [30.0, -12.0])
def test_a_turned_crop_samples_the_main_image_along_each_pixels_ray(yaw_deg):
    """On a linear ramp (each main pixel holds its own centre's coordinates) bilinear sampling is exact: every
    pixel of the turned crop, kept at full size, holds the main-image point its ray hits, to 0.05 px."""
    h, w = K_MAIN.height_px, K_MAIN.width_px
    u, v = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
    ramp = np.dstack([u, v, np.zeros_like(u)]).astype(np.float32)
    out, _ = rotated_crop(ramp, K_MAIN, MOUNT, math.radians(yaw_deg), (600, 350), (600, 350))
    view = K_MAIN.crop(*centre_crop_box(w, h, 600, 350))
    x, y = np.meshgrid(np.arange(600) + 0.5, np.arange(350) + 0.5)
    ray = np.stack([(x - view.cx) / view.fx, (y - view.cy) / view.fy, np.ones_like(x)])
    c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
    # the turned camera's ray in the main camera (x right, y down, z ahead): turning left by yaw
    main = np.stack([c * ray[0] - s * ray[2], ray[1], s * ray[0] + c * ray[2]])
    mu, mv = K_MAIN.fx * main[0] / main[2] + K_MAIN.cx, K_MAIN.fy * main[1] / main[2] + K_MAIN.cy
    inside = (mu > 1) & (mu < w - 1) & (mv > 1) & (mv < h - 1)
    assert inside.mean() > 0.7
    assert np.abs(out[..., 0] - mu)[inside].max() < 0.05 and np.abs(out[..., 1] - mv)[inside].max() < 0.05


def test_a_turned_crop_is_the_depth_warp_of_a_turn_about_the_camera():
    """No depth needed: the homography agrees with the paper's warp of the same offset, on a camera
    mounted ahead of the ego's centre (where a turn about the camera moves the ego, not the camera)."""
    mount = Mount(forward_m=1.5, left_m=0.3, height_m=2.3)
    rgb, depth = synthetic_street(K_MAIN, mount)
    yaw = math.radians(12.0)
    offset = gaze_offset(mount, yaw)
    _, b = offset_camera_transforms(mount, offset[None])
    assert np.abs(b).max() < 1e-12  # the camera stays where it is
    turned, got = rotated_crop(rgb, K_MAIN, mount, yaw, (600, 350), (128, 128))
    assert got.tolist() == pytest.approx(offset.tolist())
    warped = warp(rgb, depth, K_MAIN, mount, offset[None])
    seen = ~warped.holes[0]
    assert seen.mean() > 0.9  # the corners nearest the turn reach above and below the main image
    diff = np.abs(turned.astype(float) - warped.images[0].astype(float))[seen]
    assert diff.mean() < 2.0
    assert (rotated_crop(rgb, K_MAIN, mount, 0.0, (600, 350), (128, 128))[0] == crop_resize(rgb)).all()


def test_identity_with_other_crop_and_size():
    k = Intrinsics.from_fov(320, 240, 90.0)
    rgb, depth = synthetic_street(k, MOUNT)
    crop = paper_crop_px(320, 240)
    images, _ = warp(rgb, depth, k, MOUNT, [(0, 0, 0), (0, 0.5, 0)], out_size=(64, 48))
    assert images.shape == (2, 48, 64, 3)
    assert (images[0] == crop_resize(rgb, *crop, (64, 48))).all()


# ---------------------------------------------------------------------- (d) sampling
def test_sampling_counts_by_target_speed_and_identity_last():
    rng = np.random.default_rng(0)
    assert sample_offsets(rng, 6.0).shape == (22, 3)  # not faster than 6 m/s
    assert sample_offsets(rng, 6.01).shape == (32, 3)
    for speed in (2.0, 9.0):
        offs = sample_offsets(np.random.default_rng(1), speed)
        assert (offs[-1] == 0.0).all()
        assert not (offs[:-1] == 0.0).all(axis=1).any()


def test_sampling_is_a_centred_lateral_sweep_with_the_released_spreads():
    cfg = AugmentConfig()
    offs = sample_offsets(np.random.default_rng(5), 10.0, cfg)[:-1]
    lateral = offs[:, 1]
    grid = 0.2 * (np.arange(31) - 15)  # -3.0 .. 3.0 m
    assert np.abs(lateral - grid).max() <= 0.05 + 1e-12
    many = np.concatenate([sample_offsets(np.random.default_rng(s), 10.0)[:-1] for s in range(200)])
    assert many[:, 0].std() == pytest.approx(2.0 / 3.0, rel=0.05)
    assert many[:, 2].std() == pytest.approx(0.05, rel=0.05)
    released = sample_offsets(np.random.default_rng(5), 10.0, AugmentConfig(lateral_layout="released"))
    assert np.abs(released[:-1, 1] - (-3.2 + 0.2 * np.arange(31))).max() <= 0.05 + 1e-12


def test_sampling_is_deterministic_per_seed():
    a = sample_offsets(np.random.default_rng(42), 8.0)
    b = sample_offsets(np.random.default_rng(42), 8.0)
    c = sample_offsets(np.random.default_rng(43), 8.0)
    assert (a == b).all() and not (a == c).all()


def test_edge_views_put_the_target_at_the_drawn_bearing_and_leave_the_rest_unchanged():
    from cosim.learning.augment import relabel

    cfg = AugmentConfig(views_fast=10, views_slow=10, lateral_step_m=0.5, yaw_std_rad=0.1)
    edge = dataclasses.replace(cfg, edge_views=4, edge_bearing_deg=(35.0, 45.0), edge_max_yaw_rad=1.0)
    for pose in ([12.0, 5.0, 0.3], [9.0, -4.0, -1.0]):
        plain = sample_offsets(np.random.default_rng(7), 8.0, cfg)
        offs = sample_offsets(np.random.default_rng(7), 8.0, edge, pose)
        changed = np.flatnonzero(offs[:, 2] != plain[:, 2])
        assert len(changed) == 4 and 9 not in changed  # four non-identity views; the identity stays last
        assert (offs[:, :2] == plain[:, :2]).all() and (offs[-1] == 0.0).all()
        label = relabel(np.repeat(np.array(pose)[None], 10, 0), offs)
        bearing = np.degrees(np.arctan2(label[changed, 1], label[changed, 0]))
        assert (np.sign(bearing) == np.sign(pose[1])).all()  # on the side the target already is
        assert (np.abs(bearing) >= 35.0 - 1e-9).all() and (np.abs(bearing) <= 45.0 + 1e-9).all()
    capped = dataclasses.replace(edge, edge_max_yaw_rad=0.2)  # target dead ahead: the turn is the cap
    offs = sample_offsets(np.random.default_rng(3), 8.0, capped, [15.0, 0.0, 0.0])
    turned = offs[offs[:, 2] != sample_offsets(np.random.default_rng(3), 8.0, cfg)[:, 2]]
    assert np.allclose(np.abs(turned[:, 2]), 0.2)


def test_edge_views_need_the_pose_and_fit_the_view_count():
    with pytest.raises(FieldError, match="pose"):
        sample_offsets(np.random.default_rng(0), 8.0, AugmentConfig(edge_views=2))
    with pytest.raises(FieldError) as err:
        AugmentConfig(views_fast=10, views_slow=4, edge_views=4)  # 3 non-identity views when slow
    assert err.value.field == "edge_views"


# ---------------------------------------------------------------------- (e) errors
@pytest.mark.parametrize("field, value", [
    ("views_fast", 0), ("views_slow", 2.5), ("lateral_step_m", -0.2), ("yaw_std_rad", float("nan")),
    ("longitudinal_std_m", float("inf")), ("lateral_layout", "sideways"), ("identity_last", 1),
    ("edge_views", -1), ("edge_views", True), ("edge_bearing_deg", (50.0, 30.0)), ("edge_bearing_deg", 40.0),
    ("edge_max_yaw_rad", 0.0),
])
def test_augment_config_rejects_bad_values(field, value):
    with pytest.raises(FieldError) as err:
        AugmentConfig(**{field: value})
    assert err.value.field == field


@pytest.mark.parametrize("flag, value", [("--yaw-std", "-0.1"), ("--longitudinal-std", "nan"),
                                         ("--lateral-step", "-1"), ("--edge-views", "-2"), ("--edge-max-yaw", "0")])
def test_augment_cli_names_the_bad_sampling_flag(tmp_path, capsys, flag, value):
    from cosim.cli import main

    assert main(["augment", str(tmp_path), "--out", str(tmp_path / "aug"), flag, value]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"cosim: error: {flag}:")
    assert not (tmp_path / "aug").exists()


@pytest.mark.parametrize("field, value", [
    ("source_stride_px", (0, 2)), ("source_stride_px", 2), ("supersample", 0), ("refine_iterations", -1),
    ("occlusion_tolerance", 1.5), ("near_m", 0.0), ("fill_holes", "yes"), ("background_fill_px", -1),
])
def test_warp_config_rejects_bad_values(field, value):
    with pytest.raises(FieldError) as err:
        WarpConfig(**{field: value})
    assert err.value.field == field


def test_warp_rejects_bad_inputs():
    rgb, depth = _plane(10.0)
    with pytest.raises(FieldError, match="offsets"):
        warp(rgb, depth, K_MAIN, MOUNT, np.zeros((3, 2)))
    with pytest.raises(FieldError, match="depth"):
        warp(rgb, depth[:-1], K_MAIN, MOUNT, np.zeros((1, 3)))
    with pytest.raises(FieldError, match="depth"):
        warp(rgb, (depth * 1000).astype(np.uint16), K_MAIN, MOUNT, np.zeros((1, 3)))
    with pytest.raises(FieldError, match="rgb"):
        warp(rgb.astype(np.float32), depth, K_MAIN, MOUNT, np.zeros((1, 3)))
    with pytest.raises(FieldError, match="intrinsics"):
        warp(rgb, depth, Intrinsics.from_fov(640, 352, 130.0), MOUNT, np.zeros((1, 3)))
    with pytest.raises(FieldError):
        sample_offsets(np.random.default_rng(0), float("nan"))
    with pytest.raises(FieldError, match="rng"):
        sample_offsets(0, 5.0)


# ---------------------------------------------------------------------- holes, speed, metrics
def test_backing_up_reports_and_fills_the_unseen_ground():
    rgb, depth = synthetic_street(K_MAIN, MOUNT)
    images, holes = warp(rgb, depth, K_MAIN, MOUNT, [(-1.5, 0.0, 0.0)])
    assert holes[0, -3:].mean() > 0.9  # the source never saw the ground that close
    assert holes[0, :60].mean() < 0.02
    assert images[0, -3:].min() > 0  # filled, not left black
    bare, bare_holes = warp(rgb, depth, K_MAIN, MOUNT, [(-1.5, 0.0, 0.0)], config=WarpConfig(fill_holes=False))
    assert (bare[0][bare_holes[0]] == 0).all()


def test_bench_warp_reports_views_per_second():
    out = bench_warp(n_views=4, repeats=1)
    assert out["views_per_s"] > 0 and out["size_px"] == [1200, 352] and out["source"] == "synthetic_street"


def test_psnr_and_ssim():
    rng = np.random.default_rng(0)
    a = rng.integers(0, 256, (64, 64, 3)).astype(np.uint8)
    assert psnr(a, a) == 100.0 and ssim(a, a) == pytest.approx(1.0)
    b = np.clip(a.astype(int) + 10, 0, 255).astype(np.uint8)
    assert psnr(a, b) == pytest.approx(10 * math.log10(255 ** 2 / np.mean((a.astype(float) - b) ** 2)))
    assert 0.0 < ssim(a, rng.integers(0, 256, (64, 64, 3)).astype(np.uint8)) < 0.2
    assert ssim(a, b) > ssim(a, np.roll(a, 3, axis=1))


# ---------------------------------------------------------------------- (f) a real rendered scene
@pytest.fixture(scope="module")
def roundabout_session(tmp_path_factory):
    from cosim.errors import RenderError
    from cosim.render.bench import resolve_net_path
    from cosim.scenario import CameraConfig

    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("COSIM_CACHE_DIR", str(tmp_path_factory.mktemp("cosim_cache")))
        from cosim.render.session import RenderSession

        try:
            session = RenderSession(resolve_net_path("roundabout"), CameraConfig(), seed=0)
        except RenderError as exc:
            pytest.skip(str(exc))
        yield session
        session.close()


@pytest.mark.gl
def test_warp_beats_doing_nothing_on_a_rendered_scene(roundabout_session, tmp_path):
    from cosim.render.examples import roundabout_snapshot
    from cosim.learning.augment import rerender
    from cosim.learning.eval_augment import evaluate, moments, save_figure

    session = roundabout_session
    snapshot = roundabout_snapshot()
    frame = session.render(snapshot, "main")
    spec = session.rig["main"]
    offsets = np.array([(0.0, 1.0, 0.0), (0.0, -1.0, 0.0)])
    warped = warp(frame.rgb, frame.depth, spec.intrinsics, spec.mount, offsets)
    exact = rerender(session, snapshot, offsets)  # the policy camera, 128 x 128
    assert exact.shape == (2, 128, 128, 3)
    original = crop_resize(frame.rgb)
    for k in range(2):
        assert psnr(warped.images[k], exact[k]) > psnr(original, exact[k]) + 3.0
        assert ssim(warped.images[k], exact[k]) > ssim(original, exact[k]) + 0.1
    # the main reference is the data's own operation: the identity is exact against it
    assert (rerender(session, snapshot, np.zeros((1, 3)), camera="main")[0] == original).all()

    result = evaluate(moments(session, [snapshot]), lateral_m=(1.0,), yaw_rad=(0.05,), session=session)
    assert result["warp_beats_original"] and len(result["rows"]) == 2
    assert result["identity_original_vs_reference"]["main"]["psnr"] == 100.0
    path = save_figure(tmp_path / "fig.png", session, snapshot, frame.rgb, frame.depth, offsets[:1])
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in tmp_path.iterdir()] == ["fig.png"]  # no temporary left behind
