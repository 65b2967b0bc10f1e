"""The camera in the loop: frames in the episode log, the MP4, and `cosim render`."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import cosim
from cosim.scenario import scenario_from_dict

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.gl


def test_camera_frames_and_video_in_the_episode(tmp_path, scenario_dict):
    s = scenario_from_dict(scenario_dict(duration_s=3.0, sensors={"camera": {"enabled": True, "log_every_frames": 10}},
                                         output={"video": True}))
    result = cosim.run(s, tmp_path / "out")
    frames = np.load(tmp_path / "out" / "frames.npz")
    assert frames["frame"].tolist() == [0, 10, 20]
    assert frames["rgb"].shape == (3, 352, 1200, 3) and frames["rgb"].dtype == np.uint8
    assert frames["rgb"].std() > 10  # an image, not a blank
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(tmp_path / "out" / "video.mp4"))
    meta = next(reader)
    n = sum(1 for _ in reader)
    from cosim.render.video import MAP_MIN_PANEL_PX

    # camera beside the map panel: as tall as the taller of the two (the panel is at least MAP_MIN_PANEL_PX)
    assert n == len(result.log["frame"]) and meta["size"][1] == max(352, MAP_MIN_PANEL_PX)
    assert result.timings["render_ms_median"] > 0


def test_render_command_writes_rgb_and_depth(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "cosim", "render", str(REPO / "scenarios" / "roundabout.yaml"),
                           "--at", "4.0", "--out", str(tmp_path)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["cosim-output.json", "roundabout_t004.00s_depth_colormap.png",  # + the folder's marker
                     "roundabout_t004.00s_depth_m.npy", "roundabout_t004.00s_rgb.png"]
    depth = np.load(tmp_path / "roundabout_t004.00s_depth_m.npy")
    assert depth.shape == (352, 1200) and depth.dtype == np.float32
    # the bottom row sees the flat road 2.3 m below the camera: z = h * fy / (v + 0.5 - cy)
    fy = 600.0 / np.tan(np.radians(65.0))
    expected = 2.3 * fy / (351.5 - 176.0)
    assert np.median(depth[-1]) == pytest.approx(expected, rel=0.03)
    assert np.isinf(depth).any()  # and somewhere the sky


def test_render_at_outside_duration_is_a_user_error(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "cosim", "render", str(REPO / "scenarios" / "roundabout.yaml"),
                           "--at", "1000", "--out", str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "--at" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
