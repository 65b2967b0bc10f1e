"""render/ without OpenGL: intrinsics, poses, geometry builders, scene building and caching, IO, video."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from cosim.errors import FieldError
import pytest

from cosim.errors import RenderError
from cosim.scenario import CameraConfig
from cosim.world import VehicleState, WorldSnapshot
from render import camera as cam
from render import meshes
from cosim.render.frame import Frame

REPO = Path(__file__).resolve().parents[1]


# ---------------------------------------------------------------------- intrinsics and poses
def test_intrinsics_from_fov_match_the_pinhole_formula():
    k = cam.Intrinsics.from_fov(1200, 352, 130.0)
    assert k.fx == pytest.approx(600.0 / math.tan(math.radians(65.0)))
    assert k.fx == pytest.approx(279.78, abs=0.01)
    assert (k.fy, k.cx, k.cy) == (k.fx, 600.0, 176.0)
    assert k.horizontal_fov_deg == pytest.approx(130.0)
    # the released augmentation code's fx = 175 would mean a ~147.4 deg horizontal FOV at 1200 px
    assert math.degrees(2 * math.atan(600 / 175)) == pytest.approx(147.4, abs=0.1)


def test_policy_intrinsics_are_the_crop_then_resize_of_main():
    main = cam.Intrinsics.from_fov(1200, 352, 130.0)
    pol = cam.policy_intrinsics(main)
    assert (pol.width_px, pol.height_px) == (128, 128)
    assert pol.fx == pytest.approx(main.fx * 128 / 600)
    assert pol.fy == pytest.approx(main.fx * 128 / 350)  # non-square pixels
    assert (pol.cx, pol.cy) == pytest.approx((64.0, 64.0))
    # a point seen by both lands at the same place after crop (offset 300, 1) and scaling
    p = np.array([[1.3, -0.4, 9.0]])
    u_main = main.project(p)[0]
    u_pol = pol.project(p)[0]
    assert u_pol == pytest.approx([(u_main[0] - 300) * 128 / 600, (u_main[1] - 1) * 128 / 350])


def test_camera_rig_places_cameras_on_the_ego():
    rig = cam.camera_rig(CameraConfig(stereo_baseline_m=0.5, rig_lateral_m=0.5, mount_forward_m=1.0))
    assert set(rig) == set(cam.CAMERA_NAMES)
    ego = VehicleState("ego", 10.0, 20.0, math.pi / 2, 0.0, 4.5, 1.8)  # facing north
    main = cam.camera_pose_world(ego, rig["main"].mount)
    right = cam.camera_pose_world(ego, rig["stereo_right"].mount)
    left3 = cam.camera_pose_world(ego, rig["left"].mount)
    assert main[:3, 3] == pytest.approx([10.0, 21.0, 2.3])
    assert right[:3, 3] == pytest.approx([10.5, 21.0, 2.3])  # right of a north-facing car is east
    assert left3[:3, 3] == pytest.approx([9.5, 21.0, 2.3])
    assert -main[:3, 2] == pytest.approx([0.0, 1.0, 0.0])  # OpenGL cameras look along -z


def test_world_points_project_where_expected():
    k = cam.Intrinsics.from_fov(400, 200, 90.0)
    ego = VehicleState("ego", 0.0, 0.0, 0.3, 0.0, 4.5, 1.8)
    pose = cam.camera_pose_world(ego, cam.Mount(height_m=2.0))
    ahead = np.array([[10 * math.cos(0.3), 10 * math.sin(0.3), 2.0]])
    p = cam.world_to_camera_cv(pose, ahead)
    assert p[0] == pytest.approx([0.0, 0.0, 10.0], abs=1e-9)
    assert k.project(p)[0] == pytest.approx([200.0, 100.0])
    left_low = ahead + np.array([[-math.sin(0.3), math.cos(0.3), -1.0]])  # 1 m left, 1 m lower
    u, v = k.project(cam.world_to_camera_cv(pose, left_low))[0]
    assert u == pytest.approx(200 - k.fx / 10) and v == pytest.approx(100 + k.fy / 10)


def test_crop_resize_is_the_paper_crop_with_area_interpolation():
    img = np.zeros((352, 1200, 3), np.uint8)
    img[:, 600:] = 200  # right half bright: the crop (cols 300..900) is half bright
    img[0] = 255  # row 0 and 351 are outside the 350-row crop
    img[351] = 255
    out = cam.crop_resize(img)
    assert out.shape == (128, 128, 3)
    assert out[:, :63].max() == 0 and out[:, 65:].min() == 200
    depth = np.full((352, 1200), np.inf, np.float32)
    depth[:, 300:600] = 4.0
    d = cam.crop_resize(depth)
    assert d.dtype == np.float32 and np.isfinite(d).all()
    assert d[:, :63] == pytest.approx(4.0) and (d[:, 65:] == 0).all()  # no hit -> 0 after resizing
    with pytest.raises(FieldError, match="larger than the image"):
        cam.crop_resize(np.zeros((100, 100, 3), np.uint8))


# ---------------------------------------------------------------------- mesh builders
def _outward_ok(mesh: meshes.MeshData, centre) -> bool:
    tri = mesh.positions.reshape(-1, 3, 3).astype(float)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    return bool((np.einsum("ij,ij->i", n, tri.mean(axis=1) - centre) > 0).all())


def test_boxes_bipyramids_and_prisms_face_outward():
    box = meshes.boxes([[1.0, 2.0]], 0.5, [[4.0, 2.0, 1.0]], 0.7, [100, 100, 100], bottom=True)
    assert box.n_triangles == 12 and _outward_ok(box, [1.0, 2.0, 1.0])
    crown = meshes.bipyramids([[0.0, 0.0]], 2.0, 1.5, 4.0, [0, 128, 0])
    assert crown.n_triangles == 10 and _outward_ok(crown, [0.0, 0.0, 3.6])  # 5-sided
    prism = meshes.prism_xz(np.array([[-1, 0], [1, 0], [0.5, 1], [-0.5, 1]], float), 0.5, [1, 2, 3])
    assert _outward_ok(prism, [0.0, 0.0, 0.5])
    car = meshes.car_meshes(4.5, 1.8, 1.5, (200, 0, 0))
    both = np.concatenate([car.body.positions, car.brake_lights.positions])
    lo, hi = both.min(0), both.max(0)  # the car fills its L x W x H box and never leaves it
    assert lo == pytest.approx([-2.25, -0.9, 0.0], abs=1e-6) and hi == pytest.approx([2.24, 0.9, 1.5], abs=1e-6)
    assert car.brake_lights.positions[:, 0].min() < car.body.positions[:, 0].min()  # they cover the dim ones


def test_triangulation_covers_polygons_with_holes_counter_clockwise():
    import shapely

    ring = shapely.Point(0, 0).buffer(10).difference(shapely.Point(0, 0).buffer(4))
    tri = meshes.triangulate(ring)
    e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    cross = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    assert (cross > 0).all()
    assert (0.5 * cross).sum() == pytest.approx(ring.area, rel=1e-9)
    assert not shapely.Point(0, 0).within(shapely.MultiPolygon([shapely.Polygon(t) for t in tri]))


def test_ring_walls_face_away_from_the_polygon():
    import shapely

    square = shapely.box(0, 0, 10, 10).difference(shapely.box(4, 4, 6, 6))
    walls = meshes.ring_walls(square, 0.0, 0.2, [50, 50, 50])
    tri = walls.positions.reshape(-1, 3, 3).astype(float)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])[:, :2]
    probe = tri.mean(axis=1)[:, :2] + 0.01 * n / np.linalg.norm(n, axis=1, keepdims=True)
    assert walls.n_triangles == 2 * 8
    assert not any(square.contains(shapely.Point(p)) for p in probe)


def test_dashes_are_three_on_six_off_along_arc_length():
    line = np.array([[0.0, 0.0], [50.0, 0.0], [50.0, 50.0]])  # 100 m with a corner at 50 m
    pieces = meshes.polyline_pieces(line, 3.0, 6.0)
    lengths = [np.linalg.norm(np.diff(p, axis=0), axis=1).sum() for p in pieces]
    assert len(pieces) == 12
    assert lengths[:11] == pytest.approx([3.0] * 11) and lengths[11] == pytest.approx(1.0)
    assert pieces[1][0] == pytest.approx([9.0, 0.0])
    corner = pieces[5]  # 45..48 m: straight;  54..57 m: after the corner
    assert corner[0] == pytest.approx([45.0, 0.0])
    assert pieces[6][0] == pytest.approx([50.0, 4.0])


def test_indexed_mesh_shares_identical_vertices_and_keeps_triangles():
    box = meshes.boxes([[0.0, 0.0]], 0.0, [[1.0, 1.0, 1.0]], 0.0, [10, 20, 30])
    pos, col, idx = box.indexed()
    assert len(pos) < len(box.positions)
    assert np.array_equal(pos[idx], box.positions) and np.array_equal(col[idx], box.colors)


# ---------------------------------------------------------------------- scene geometry
@pytest.fixture(scope="module")
def straight_scene(straight_net, tmp_path_factory):
    from cosim.render.scene import load_scene_geometry

    cache = tmp_path_factory.mktemp("scene_cache")
    return load_scene_geometry(straight_net, seed=3, directory=cache), cache


def test_scene_objects_never_stand_on_the_drivable_area(straight_net, straight_scene):
    import shapely

    from cosim.roadmap import RoadMap
    from cosim.render.scene import Z_PAVEMENT

    geometry, _ = straight_scene
    drivable = RoadMap.from_net(straight_net).drivable
    tri = np.concatenate([t.mesh.positions for t in geometry.tiles]).reshape(-1, 3, 3)
    tall = tri[:, :, 2].max(axis=1) > 1.0  # buildings, trees, poles (kerbs are 0.12 m)
    assert tall.sum() > 100  # there is scenery at all
    base = tri[tall][tri[tall][:, :, 2] <= Z_PAVEMENT + 1e-3]  # where objects touch the ground
    assert len(base) > 0
    assert not shapely.intersects(drivable, shapely.points(base[:, :2])).any()
    # the road itself is there: some triangles at z = 0 inside the drivable area
    road = tri[np.all(np.abs(tri[:, :, 2]) < 1e-6, axis=1)]
    assert shapely.contains(drivable.buffer(0.01), shapely.points(road.mean(axis=1)[:, :2])).all()


def test_scene_tiles_bound_their_triangles(straight_scene):
    geometry, _ = straight_scene
    for t in geometry.tiles:
        assert (t.mesh.positions >= t.lo - 1e-4).all() and (t.mesh.positions <= t.hi + 1e-4).all()
    assert len({t.key for t in geometry.tiles}) == len(geometry.tiles)


def test_scene_cache_round_trip_and_keys(straight_net, straight_scene):
    from cosim.render.scene import SCENE_VERSION, build_scene_geometry, cache_path, load_scene_geometry

    geometry, cache = straight_scene
    path = cache_path(straight_net, 3, directory=cache)
    assert path.is_file() and f"_v{SCENE_VERSION}_s3_" in path.name
    assert not list(cache.glob("*.tmp"))
    again = load_scene_geometry(straight_net, seed=3, directory=cache)
    assert again.n_triangles == geometry.n_triangles
    assert all(np.array_equal(a.mesh.positions, b.mesh.positions) for a, b in zip(geometry.tiles, again.tiles))
    rebuilt = build_scene_geometry(straight_net, seed=3)  # deterministic for a seed
    assert all(np.array_equal(a.mesh.colors, b.mesh.colors) for a, b in zip(geometry.tiles, rebuilt.tiles))
    other = cache_path(straight_net, 4, directory=cache)
    assert other != path
    other_seed = build_scene_geometry(straight_net, seed=4)
    assert other_seed.n_triangles != geometry.n_triangles or not all(
        np.array_equal(a.mesh.positions, b.mesh.positions) for a, b in zip(geometry.tiles, other_seed.tiles))


def test_corrupt_cache_file_is_rebuilt(straight_net, tmp_path):
    from cosim.render.scene import cache_path, load_scene_geometry

    path = cache_path(straight_net, 5, directory=tmp_path)
    path.write_bytes(b"not an npz")
    geometry = load_scene_geometry(straight_net, seed=5, directory=tmp_path)
    assert geometry.n_triangles > 0 and path.stat().st_size > 1000


def test_cache_dir_follows_the_environment(monkeypatch, tmp_path):
    from cosim.render.scene import cache_dir

    monkeypatch.setenv("COSIM_CACHE_DIR", str(tmp_path))
    assert cache_dir() == tmp_path / "scenes"
    monkeypatch.delenv("COSIM_CACHE_DIR")
    assert cache_dir() == Path.home() / ".cache" / "cosim" / "scenes"


# ---------------------------------------------------------------------- outputs
def test_write_frame_images_round_trips_depth(tmp_path):
    import cv2

    from cosim.render.io import write_frame_images

    rgb = np.zeros((20, 30, 3), np.uint8)
    rgb[:, :, 0] = 255
    depth = np.full((20, 30), 12.5, np.float32)
    depth[:5] = np.inf
    paths = write_frame_images(Frame(rgb, depth), tmp_path, "f0")
    assert [p.name for p in paths] == ["f0_rgb.png", "f0_depth_colormap.png", "f0_depth_m.npy"]
    assert np.array_equal(cv2.imread(str(paths[0]))[..., ::-1], rgb)
    cmap = cv2.imread(str(paths[1]))
    assert (cmap[:5] == 0).all() and (cmap[5:] > 0).any()
    back = np.load(paths[2])
    assert back.dtype == np.float32 and np.array_equal(back, depth)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_episode_video_writes_an_mp4_atomically(straight_net, tmp_path):
    import imageio_ffmpeg

    from cosim.render.video import MAP_MIN_PANEL_PX, MAP_WINDOW_M, EpisodeVideo

    out = tmp_path / "ep.mp4"
    rgb = np.full((64, 96, 3), 120, np.uint8)
    with EpisodeVideo(out, 10.0, straight_net) as video:
        for i in range(12):
            ego = VehicleState("ego", 50 + i, -1.6, 0.0, 5.0, 4.5, 1.8, role="ego")
            target = VehicleState("t", 65 + i, -1.6, 0.0, 5.0, 4.5, 1.8, role="target")
            video.add(WorldSnapshot(i, 0.1 * i, ego, target, ()), Frame(rgb, np.ones((64, 96), np.float32)))
        assert not out.exists()  # only the temporary file exists until close
    fresh = EpisodeVideo(tmp_path / "unused.mp4", 10.0, straight_net)  # no trails yet
    composed = fresh.compose(WorldSnapshot(0, 0.0, ego, target, ()), Frame(rgb, np.ones((64, 96), np.float32)))
    side = MAP_MIN_PANEL_PX  # the map is at least this tall; the camera sits on top of a caption band
    assert composed.shape == (side, 96 + side, 3)
    assert (composed[:64, :96] == 120).all()
    # the map panel follows the ego (blue, at the centre); the target (red) is 15 m east
    panel = composed[:, 96:].astype(int)
    blue = (panel[..., 2] > 200) & (panel[..., 0] < 100)
    red = (panel[..., 0] > 200) & (panel[..., 2] < 100)
    by, bx = np.argwhere(blue).mean(axis=0)
    ry, rx = np.argwhere(red).mean(axis=0)
    assert abs(bx - side / 2) < 2 and abs(by - side / 2) < 2
    assert rx - bx == pytest.approx(15 * side / MAP_WINDOW_M, abs=1.5) and abs(ry - by) < 1.5
    assert out.is_file() and out.stat().st_size > 500
    reader = imageio_ffmpeg.read_frames(str(out))
    meta = next(reader)
    assert tuple(meta["size"]) == (96 + side, side)
    assert sum(1 for _ in reader) == 12
    assert [p.name for p in tmp_path.iterdir()] == ["ep.mp4"]


def _ink_columns(image: np.ndarray) -> np.ndarray:
    """Columns holding light text pixels."""
    return np.flatnonzero((image.min(axis=2) > 128).any(axis=0))


def _single_pass(shape, text, origin, box=(24, 24, 24)):
    """The text written once, thickness 1, on its box: what a readable caption looks like."""
    import cv2

    ref = np.zeros(shape, np.uint8)
    (w, h), baseline = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, 0.42, 1)
    x, y = origin
    cv2.rectangle(ref, (x - 3, y - h - 3), (x + w + 3, y + baseline), box, thickness=-1)
    cv2.putText(ref, text, origin, cv2.FONT_HERSHEY_SIMPLEX, 0.42, (255, 255, 255), 1, cv2.LINE_AA)
    return ref, (slice(y - h - 3, y + baseline + 1), slice(x - 3, x + w + 4))


def test_video_caption_is_one_pass_of_text(straight_net, tmp_path):
    """The caption was drawn twice (a wide black pass under a thin white one) and the passes did
    not line up; it must equal one thin pass on its box, ink column for ink column."""
    from cosim.render.video import EpisodeVideo, caption

    ego = VehicleState("ego", 50, -1.6, 0.0, 8.3, 4.5, 1.8, role="ego")
    target = VehicleState("t", 59.5, -1.6, 0.0, 8.0, 4.5, 1.8, role="target")
    snap = WorldSnapshot(600, 60.0, ego, target, ())
    rgb = np.full((64, 400, 3), 200, np.uint8)
    composed = EpisodeVideo(tmp_path / "v.mp4", 10.0, straight_net).compose(snap, Frame(rgb, np.ones((64, 400), np.float32)))
    text = caption(snap)
    assert text == "t   60.0 s  ego  8.3 m/s  gap   9.5 m"
    ref, (rows, cols) = _single_pass(composed.shape, text, (8, 64 + 20))
    np.testing.assert_array_equal(composed[rows, cols], ref[rows, cols])
    assert np.array_equal(_ink_columns(composed[rows, cols]), _ink_columns(ref[rows, cols]))
    assert len(_ink_columns(ref[rows, cols])) > 100  # it is text, not an empty box


def test_depth_legend_is_one_pass_of_text():
    from cosim.render.io import depth_colormap

    depth = np.full((100, 400), np.inf, np.float32)  # black everywhere: only the legend has ink
    legend = depth_colormap(depth)
    ref, (rows, cols) = _single_pass(legend.shape, "z-depth 0-80 m, black: no hit", (6, 92))
    np.testing.assert_array_equal(legend[rows, cols], ref[rows, cols])
    outside = np.ones(legend.shape[:2], bool)
    outside[rows, cols] = False
    assert not legend[outside].any()  # nothing drawn beyond the label's box


def test_video_map_shows_the_route_ahead_and_both_trails(straight_net, tmp_path):
    from cosim.render.video import MAP_MIN_PANEL_PX, MAP_WINDOW_M, EpisodeVideo

    video = EpisodeVideo(tmp_path / "v.mp4", 10.0, straight_net)
    for i in range(40):  # both cars drive east on lane E_0 (y = -4.8), the target 15 m ahead
        ego = VehicleState("ego", 100 + i, -4.8, 0.0, 10.0, 4.5, 1.8, role="ego")
        target = VehicleState("t", 115 + i, -4.8, 0.0, 10.0, 4.5, 1.8, role="target")
        video._trails["ego"].append((ego.x, ego.y))
        video._trails["target"].append((target.x, target.y))
    line = video.route_polyline(["E"], target)
    assert line[0] == pytest.approx([target.x, -4.8], abs=1e-6) and line[-1][0] == pytest.approx(400.0)
    panel = video.compose(WorldSnapshot(40, 4.0, ego, target, ()), None, ["E"]).astype(int)
    side = MAP_MIN_PANEL_PX
    assert panel.shape == (side, side, 3)
    px_per_m = side / MAP_WINDOW_M
    row = int(round(side / 2))  # the ego is at the centre, on the lane's centre line

    def colour_cols(mask):
        return np.flatnonzero(mask[row - 3:row + 4].any(axis=0))

    yellow = colour_cols((panel[..., 0] > 200) & (panel[..., 1] > 170) & (panel[..., 2] < 120))
    blue = colour_cols((panel[..., 2] > 200) & (panel[..., 0] < 100))
    red = colour_cols((panel[..., 0] > 150) & (panel[..., 1] < 100) & (panel[..., 2] < 120))  # anti-aliased
    centre = side / 2
    target_col = centre + 15 * px_per_m
    assert yellow.min() >= target_col - 3 and yellow.max() > target_col + 100 * px_per_m  # ahead only
    assert blue.min() < centre - 30 * px_per_m  # the ego's trail behind it
    assert red.max() > target_col - 2 and red.min() < centre - 20 * px_per_m  # the target's trail


def test_episode_video_map_only_and_bad_fps(straight_net, tmp_path):
    from cosim.render.video import EpisodeVideo

    with pytest.raises(RenderError):
        EpisodeVideo(tmp_path / "x.mp4", 0.0, straight_net)
    video = EpisodeVideo(tmp_path / "m.mp4", 5.0, straight_net, size=(200, 120))
    ego = VehicleState("ego", 50, -1.6, 0.0, 5.0, 4.5, 1.8, role="ego")
    video.add(WorldSnapshot(0, 0.0, ego, None, ()))
    assert video.close() == tmp_path / "m.mp4" and (tmp_path / "m.mp4").stat().st_size > 0


# ---------------------------------------------------------------------- no GL at import
def test_importing_render_starts_no_opengl():
    code = ("import sys, cosim.render, cosim.render.session, cosim.render.video, cosim.render.io, cosim.render.bench, cosim.render.scene, cosim.render.gl;"
            "import cosim; bad = [m for m in ('pyrender', 'OpenGL', 'torch') if m in sys.modules];"
            "assert not bad, bad")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=REPO)


def test_missing_gl_raises_render_error_naming_the_fix():
    code = ("import os; os.environ.pop('PYOPENGL_PLATFORM', None)\n"
            "import cosim.render.gl as g\n"
            "g._load_library = lambda names: None\n"
            "from cosim.errors import RenderError\n"
            "try:\n    g.select_platform()\nexcept RenderError as e:\n    print(e)\nelse:\n    raise SystemExit('no error')\n")
    env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
    out = subprocess.run([sys.executable, "-c", code], check=True, cwd=REPO, capture_output=True, text=True, env=env)
    assert "apt-get install libegl1" in out.stdout and "libosmesa6" in out.stdout
