"""collect → augment → train → the policy driving, end to end on a tiny real collected set."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.gl


def cosim(*args, cwd):
    proc = subprocess.run([sys.executable, "-m", "cosim", *map(str, args)], cwd=cwd, capture_output=True, text=True,
                          timeout=600)
    return proc


@pytest.fixture(scope="module")
def collected(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("pipeline")
    (tmp / "suite.yaml").write_text(f"name: tiny\nbase: {REPO / 'scenarios' / 'roundabout.yaml'}\n"
                                    "set: {duration_s: 3.0}\nmatrix: {seed: [1, 2]}\n")
    proc = cosim("collect", "suite.yaml", "--out", "data", "--every", "2", "--no-progress", cwd=tmp)
    assert proc.returncode == 0, proc.stderr
    return tmp


def test_collected_shards_hold_frames_depth_world_and_expert_labels(collected):
    from cosim.learning.collect import read_frames, target_in_ego
    from cosim.learning.dataset import read_manifest, read_shard

    m = read_manifest(collected / "data")
    assert m.kind == "cosim-collected" and len(m.episodes) == 2 and m.n == 30
    assert m.extra["label_source"] == "mpc(ground_truth)" and m.extra["depth_source"] == "ground_truth"
    shard = read_shard(collected / "data" / m.shards[0]["path"])
    assert shard["frame"].tolist() == list(range(0, 30, 2))
    f = read_frames(shard, 5)
    assert f["main"].shape == (352, 1200, 3) and f["stereo_right"].shape == (352, 1200, 3)
    assert f["depth"].dtype == np.float32 and np.isfinite(f["depth"]).mean() > 0.5
    w = f["world"]
    x, y, yaw = target_in_ego(w.ego.x, w.ego.y, w.ego.yaw, w.target.x, w.target.y, w.target.yaw)
    assert np.allclose([x, y, yaw], shard["pose"][5], atol=1e-4)  # the label is the world's relative pose
    assert shard["rig_left"].shape == (15, 128, 128, 3)
    info = json.loads(cosim("data", "info", "data", cwd=collected).stdout)
    assert info["frames"] == 30 and info["networks"] == {"roundabout": 30} and info["bytes_per_frame"] > 1000


def test_augment_train_and_drive(collected):
    proc = cosim("augment", "data", "--out", "aug", "--views-fast", "6", "--views-slow", "5", cwd=collected)
    assert proc.returncode == 0, proc.stderr
    from cosim.learning.dataset import load_arrays, read_manifest

    aug = read_manifest(collected / "aug")
    assert aug.kind == "cosim-augmented" and aug.n == 30 * 5  # the target is slower than 6 m/s early on
    arrays = load_arrays(collected / "aug")
    assert arrays["image"].shape[1:] == (128, 128, 3) and arrays["identity"].sum() == 30
    for kind, extra in (("pose", ["--backbone", "compact", "--epochs", "3"]), ("control", ["--epochs", "6"])):
        proc = cosim("train", kind, "--data", "aug", "--out", f"runs/{kind}", "--batch-size", "16",
                     *extra, "--no-progress", cwd=collected)
        assert proc.returncode == 0, proc.stderr
        assert (collected / "runs" / kind / "curves.png").is_file()
        history = json.loads((collected / "runs" / kind / "metrics.json").read_text())["history"]
        losses = [h["train_loss"] for h in history]
        assert min(losses[1:]) < losses[0], (kind, losses)  # it learns from the real collected frames
    proc = cosim("run", REPO / "scenarios" / "roundabout.yaml", "--set", "controller.type=policy",
                 "--set", "controller.policy.pose=runs/pose", "--set", "controller.policy.control=runs/control",
                 "--set", "duration_s=2", "--set", "sensors.camera.enabled=true", "--set", "sensors.camera.views=[policy]",
                 "--out", "drive", "--no-progress", cwd=collected)
    assert proc.returncode == 0, proc.stderr
    log = np.load(collected / "drive" / "log.npz")
    assert len(log["frame"]) == 20 and "pose_x_m" in log.files  # the PoseCNN's estimate is logged
    bad = cosim("run", REPO / "scenarios" / "roundabout.yaml", "--set", "controller.type=policy",
                "--set", "controller.policy.control=runs/pose", "--out", "bad", cwd=collected)
    assert bad.returncode == 2 and "expected a control checkpoint" in bad.stderr
    assert len(bad.stderr.strip().splitlines()) == 1


def test_eval_augment_scores_warp_against_rerender(collected):
    proc = cosim("eval-augment", "data", "--frames", "2", "--figure", "fig.png", cwd=collected)
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout)
    assert result["frames"] == 2 and result["network"] == "roundabout"
    assert result["warp_beats_original"] is True
    lateral = [r for r in result["rows"] if r["offset"] == "lateral_m"]
    assert [r["value"] for r in lateral] == [0.5, 1.0, 2.0, 3.0]
    assert all(r["warp"]["main"]["psnr"] > r["original"]["main"]["psnr"] for r in lateral)
    assert (collected / "fig.png").stat().st_size > 10_000
    bad = cosim("eval-augment", "data", "--episode", "7", cwd=collected)
    assert bad.returncode == 2 and "--episode: 7 is not in [0, 2)" in bad.stderr


def test_edge_views_through_the_cli_land_the_target_near_the_crop_edge(collected):
    """Edge views on real collected frames: the label says where the target went, and its bearing is
    on the crop's edge whenever the allowed turn can get it there."""
    proc = cosim("augment", "data", "--out", "aug_edge", "--views-fast", "6", "--views-slow", "6",
                 "--edge-views", "3", "--edge-bearing", "40", "45", "--edge-max-yaw", "1.5", "--no-progress",
                 cwd=collected)
    assert proc.returncode == 0, proc.stderr
    from cosim.learning.dataset import load_arrays, read_manifest

    assert read_manifest(collected / "aug_edge").extra["augment"]["edge_views"] == 3
    a = load_arrays(collected / "aug_edge", ["pose", "identity", "frame"])
    bearing = np.degrees(np.abs(np.arctan2(a["pose"][:, 1], a["pose"][:, 0])))
    on_edge = (bearing >= 40 - 1e-3) & (bearing <= 45 + 1e-3)
    assert on_edge.sum() == 3 * 30  # a 1.5 rad turn always reaches: 3 edge views of each of the 30 frames
    assert not on_edge[a["identity"]].any()
    proc = cosim("train", "pose", "--data", "aug_edge", "--out", "runs/pose_wrap", "--backbone", "compact",
                 "--epochs", "2", "--batch-size", "16", "--wrap-yaw", "--no-progress", cwd=collected)
    assert proc.returncode == 0, proc.stderr
    metrics = json.loads((collected / "runs" / "pose_wrap" / "metrics.json").read_text())
    assert metrics["train_config"]["wrap_yaw"] is True
