"""Rendering with a real OpenGL context (EGL or OSMesa): depth, projection, stereo, determinism."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from cosim.errors import RenderError
from cosim.scenario import CameraConfig
from cosim.world import VehicleState, WorldSnapshot

pytestmark = pytest.mark.gl

SMALL = CameraConfig(width_px=320, height_px=240, fov_deg=90.0)


@pytest.fixture(scope="module", autouse=True)
def _private_scene_cache(tmp_path_factory):
    """Keep the tests' scene caches out of ~/.cache."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("COSIM_CACHE_DIR", str(tmp_path_factory.mktemp("cosim_cache")))
        yield


def _session(net, camera, seed=0):
    from cosim.render.session import RenderSession

    try:
        return RenderSession(net, camera, seed)
    except RenderError as exc:  # no OpenGL on this machine: the message says what to install
        pytest.skip(str(exc))


@pytest.fixture(scope="module")
def empty_world():
    """No network: sky above, a flat far field below; only the cars we place."""
    s = _session(None, CameraConfig())
    yield s
    s.close()


@pytest.fixture(scope="module")
def road_session(straight_net):  # noqa: F811
    s = _session(straight_net, CameraConfig(), seed=0)
    yield s
    s.close()


def _ego(x=100.0, y=-1.6, yaw=0.0):
    return VehicleState("ego", x, y, yaw, 5.0, 4.5, 1.8, role="ego")


def _background_mask(rgb):
    from cosim.render.scene import FAR_GRASS, SKY

    return np.all(rgb == SKY, axis=2) | np.all(rgb == FAR_GRASS, axis=2)


def _convex_fill(points_uv, shape):
    """Pixels whose centres lie inside the convex hull of points (the polygon test OpenGL uses)."""
    import cv2

    hull = cv2.convexHull(points_uv.astype(np.float32)).reshape(-1, 2).astype(float)
    h, w = shape
    yy, xx = np.mgrid[0:h, 0:w]
    px, py = xx + 0.5, yy + 0.5
    cross = np.stack([(b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0])
                      for a, b in zip(hull, np.roll(hull, -1, axis=0))])
    return (cross >= 0).all(0) | (cross <= 0).all(0)


# ---------------------------------------------------------------------- depth
def test_road_depth_equals_the_plane_analytic_within_1_percent(straight_net):  # noqa: F811
    from cosim.render.camera import Intrinsics, Mount, camera_pose_world
    from cosim.render.scene import ASPHALT

    k = Intrinsics.from_fov(320, 240, 90.0)
    pitch = math.radians(25.0)
    with _session(straight_net, SMALL) as s:
        pose = camera_pose_world(_ego(), Mount(height_m=2.3, pitch_rad=pitch))
        frame = s.render_view(pose, k)
    v = np.arange(240) + 0.5
    # ray (0, (v - cy)/fy, 1) in the camera frame pitched down by `pitch` meets z = -2.3 at this z-depth
    down = (v - k.cy) / k.fy
    analytic = 2.3 / (math.sin(pitch) + down * math.cos(pitch))
    road = np.all(frame.rgb == ASPHALT, axis=2)
    assert road.sum() > 5000  # most of the lower image is asphalt
    rows, cols = np.nonzero(road)
    rel = np.abs(frame.depth[rows, cols] - analytic[rows]) / analytic[rows]
    assert rel.max() < 0.01
    assert frame.depth.dtype == np.float32 and frame.depth.shape == (240, 320)


def test_nothing_hit_is_inf_and_rgb_is_uint8(empty_world):
    from cosim.render.camera import Intrinsics, Mount, camera_pose_world

    k = Intrinsics.from_fov(160, 120, 60.0)
    pose = camera_pose_world(_ego(), Mount(height_m=2.3, pitch_rad=math.radians(-40.0)))  # looking up
    frame = empty_world.render_view(pose, k)
    assert frame.rgb.dtype == np.uint8 and frame.rgb.shape == (120, 160, 3)
    assert np.isinf(frame.depth).all()


# ---------------------------------------------------------------------- projection
@pytest.mark.parametrize("ahead_m, lateral_m, yaw", [(6.0, 0.0, 0.0), (10.0, 0.5, 0.1), (12.0, 1.5, 0.4)])
def test_target_pixels_fill_its_projected_box(empty_world, ahead_m, lateral_m, yaw):
    from cosim.render.camera import world_to_camera_cv

    target = VehicleState("t", 100.0 + ahead_m, -1.6 + lateral_m, yaw, 5.0, 4.5, 1.8, 1.5, role="target")
    frame = empty_world.render(WorldSnapshot(0, 0.0, _ego(), target, ()))
    mask = ~_background_mask(frame.rgb)
    corners = target.box().corners()
    box3 = np.vstack([np.column_stack([corners, np.zeros(4)]), np.column_stack([corners, np.full(4, 1.5)])])
    uv = frame.intrinsics.project(world_to_camera_cv(frame.pose_world, box3))
    hull = _convex_fill(uv, mask.shape)
    assert (mask & ~hull).sum() == 0  # every target pixel lies inside the projected box
    iou = (mask & hull).sum() / (mask | hull).sum()
    assert iou >= 0.9


def test_side_view_of_a_car_stays_inside_its_box(empty_world):
    from cosim.render.camera import world_to_camera_cv

    car = VehicleState("c", 108.0, 1.0, 1.57, 0.0, 4.3, 1.7, 1.4, color=(30, 60, 200))
    frame = empty_world.render(WorldSnapshot(0, 0.0, _ego(), None, (car,)))
    mask = ~_background_mask(frame.rgb)
    corners = car.box().corners()
    box3 = np.vstack([np.column_stack([corners, np.zeros(4)]), np.column_stack([corners, np.full(4, 1.4)])])
    uv = frame.intrinsics.project(world_to_camera_cv(frame.pose_world, box3))
    assert mask.sum() > 2000 and (mask & ~_convex_fill(uv, mask.shape)).sum() == 0


def test_stereo_disparity_of_a_thin_object_is_f_b_over_z():
    # a 5 cm thin "car" facing the cameras: all its pixels are at z = 5.0 .. 5.05 m
    camera = CameraConfig(width_px=600, height_px=176, stereo_baseline_m=0.5)
    with _session(None, camera) as s:
        plate = VehicleState("p", 100.0 + 5.025, -1.6, 0.0, 0.0, 0.05, 0.6, 0.8, role="target")
        frames = s.render_rig(WorldSnapshot(0, 0.0, _ego(), plate, ()), ("stereo_left", "stereo_right"))
    fx = frames["stereo_left"].intrinsics.fx
    masks = [~_background_mask(frames[n].rgb) for n in ("stereo_left", "stereo_right")]
    cols = [np.nonzero(m)[1].mean() for m in masks]
    assert masks[0].sum() > 300 and masks[1].sum() == pytest.approx(masks[0].sum(), rel=0.05)
    z = frames["stereo_left"].depth[masks[0]]
    assert z.min() >= 5.0 - 1e-3 and z.max() <= 5.05 + 1e-3
    # the right camera is 0.5 m to the right: the object appears further left in its image
    assert cols[0] - cols[1] == pytest.approx(fx * 0.5 / 5.0, abs=0.25)


# ---------------------------------------------------------------------- the paper's policy input
def test_policy_camera_agrees_with_crop_resize_of_main(road_session):
    import cv2

    from cosim.render.camera import camera_pose_world, crop_resize

    target = VehicleState("t", 115.0, -1.6, 0.0, 5.0, 4.5, 1.8, role="target")
    snap = WorldSnapshot(0, 0.0, _ego(), target, ())
    main = road_session.render(snap, "main")
    policy = road_session.render(snap, "policy")
    assert policy.rgb.shape == (128, 128, 3)

    def gray(rgb):
        return cv2.GaussianBlur(cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY).astype(np.float32), (0, 0), 1.5)

    crop = crop_resize(main.rgb)
    mad = float(np.abs(gray(crop) - gray(policy.rgb)).mean())
    assert mad < 2.0  # grey levels, after a 1.5 px Gaussian blur of both
    crop_depth = crop_resize(main.depth)
    hit = np.isfinite(policy.depth) & (crop_depth > 0)
    assert hit.mean() > 0.5
    assert np.median(np.abs(crop_depth[hit] - policy.depth[hit]) / policy.depth[hit]) < 0.01
    # the comparison is sensitive: a 1 degree yaw error of the policy camera is clearly worse
    spec = road_session.rig["policy"]
    turned = road_session.render_view(camera_pose_world(snap.ego, replace(spec.mount, yaw_rad=math.radians(1.0))),
                                      spec.intrinsics)
    assert float(np.abs(gray(crop) - gray(turned.rgb)).mean()) > 2 * mad + 1.0


# ---------------------------------------------------------------------- scene behaviour
def test_rendering_is_deterministic_for_a_seed(straight_net):  # noqa: F811
    target = VehicleState("t", 112.0, -1.6, 0.0, 5.0, 4.5, 1.8, role="target", braking=True)
    other = VehicleState("o", 130.0, 1.6, math.pi, 5.0, 4.5, 1.8, color=(40, 90, 200))
    snap = WorldSnapshot(3, 0.3, _ego(), target, (other,))
    images = []
    for _ in range(2):
        with _session(straight_net, SMALL, seed=7) as s:
            f = s.render(snap)
            images.append((f.rgb.tobytes(), f.depth.tobytes()))
    assert images[0] == images[1]


def test_culling_draws_fewer_triangles_and_changes_no_pixel(road_session):
    snap = WorldSnapshot(0, 0.0, _ego(x=30.0), None, ())
    culled = road_session.render(snap)
    stats = dict(road_session.last_stats)
    road_session.culling = False
    try:
        full = road_session.render(snap)
        all_stats = dict(road_session.last_stats)
    finally:
        road_session.culling = True
    assert stats["triangles_drawn"] < 0.7 * all_stats["triangles_drawn"]
    assert np.array_equal(culled.rgb, full.rgb) and np.array_equal(culled.depth, full.depth)


def test_brake_lights_and_reused_car_nodes(empty_world):
    from cosim.render.meshes import BRAKE_LIGHT

    def shot(braking, others=()):
        target = VehicleState("t", 108.0, -1.6, 0.0, 5.0, 4.5, 1.8, role="target", braking=braking)
        return empty_world.render(WorldSnapshot(0, 0.0, _ego(), target, tuple(others)))

    def bright(frame):
        return int(np.all(frame.rgb == BRAKE_LIGHT, axis=2).sum())

    assert bright(shot(False)) == 0 and bright(shot(True)) > 50
    created = empty_world._vehicles.created
    cars = [VehicleState(f"a{i}", 120.0 + 8 * i, 1.6, math.pi, 5.0, 4.5, 1.8, color=(200, 200, 200)) for i in range(3)]
    shot(False, cars)
    assert empty_world._vehicles.created == created + 3
    renamed = [replace(c, id=f"b{i}") for i, c in enumerate(cars)]  # three leave, three look-alikes arrive
    shot(False, renamed)
    assert empty_world._vehicles.created == created + 3


def test_rig_renders_the_same_instant_and_rejects_unknown_cameras(road_session):
    snap = WorldSnapshot(0, 0.0, _ego(), None, ())
    rig = road_session.render_rig(snap, ("main", "left", "right"))
    assert set(rig) == {"main", "left", "right"}
    assert np.array_equal(rig["main"].rgb, road_session.render(snap, "main").rgb)
    assert not np.array_equal(rig["left"].rgb, rig["right"].rgb)
    assert rig["left"].pose_world[1, 3] - rig["right"].pose_world[1, 3] == pytest.approx(1.0)
    with pytest.raises(RenderError, match="unknown camera"):
        road_session.render(snap, "roof")


def test_bonnet_shows_only_when_asked(straight_net):  # noqa: F811
    snap = WorldSnapshot(0, 0.0, _ego(), None, ())
    looking_down = CameraConfig(width_px=320, height_px=240, fov_deg=90.0, pitch_deg=40.0)
    frames = {}
    for bonnet in (False, True):
        with _session(straight_net, replace(looking_down, bonnet=bonnet)) as s:
            frames[bonnet] = s.render(snap)
    bottom = (slice(200, 240), slice(140, 180))
    assert np.median(frames[True].depth[bottom]) < 0.8 * np.median(frames[False].depth[bottom])
    assert np.array_equal(frames[True].rgb[:100], frames[False].rgb[:100])  # only the lower image changes


def test_sessions_share_one_context_and_survive_each_other(straight_net):  # noqa: F811
    snap = WorldSnapshot(0, 0.0, _ego(), None, ())
    first = _session(straight_net, SMALL)
    before = first.render(snap).rgb
    second = _session(None, SMALL)
    assert not np.array_equal(second.render(snap).rgb, before)
    second.close()
    assert np.array_equal(first.render(snap).rgb, before)  # closing one session freed only its meshes
    first.close()
    with pytest.raises(RenderError, match="closed"):
        first.render(snap)
