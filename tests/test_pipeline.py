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


def _red(images):
    """Pixels of the target's red body (render/vehicles.py TARGET_COLOR, shaded): per image."""
    im = images.astype(int)
    return ((im[..., 0] > 120) & (im[..., 1] < 70) & (im[..., 2] < 70)).sum(axis=(1, 2))


def test_visibility_data_train_and_checks(collected):
    """`cosim visibility data`: each sampled frame as collected (visible) and without the target (not
    visible), checked against the target's red pixels; `train` on a frozen PoseCNN is deterministic and
    the head is tied to that PoseCNN."""
    from cosim.learning.dataset import read_manifest, read_shard
    from cosim.learning.models import PoseCNN
    from cosim.learning.train import CHECKPOINT_FORMAT, CHECKPOINT_VERSION, CheckpointError, _save
    from cosim.learning.visibility import load_visibility

    proc = cosim("visibility", "data", "data", "--out", "vis", "--every", "3", "--no-progress", cwd=collected)
    assert proc.returncode == 0, proc.stderr
    m = read_manifest(collected / "vis")
    assert m.kind == "cosim-visibility" and len(m.shards) == 2
    shard = read_shard(collected / "vis" / m.shards[0]["path"])
    vis = shard["visible"].astype(bool)
    assert (~vis).sum() == 5 and vis.sum() == 5  # 15 frames, every 3rd; the target ahead in all
    assert (_red(shard["image"][vis]) > 20).all() and (_red(shard["image"][~vis]) == 0).all()
    assert np.array_equal(shard["frame"][vis], shard["frame"][~vis])  # the same moments, twice
    again = cosim("visibility", "data", "data", "--out", "vis", "--every", "3", "--no-progress", cwd=collected)
    assert again.returncode == 0 and json.loads(again.stdout)["images"] == m.n  # resumed: kept as it was

    import torch

    torch.manual_seed(0)
    pose = PoseCNN(backbone="compact")
    _save(collected / "pose.pt", {"format": CHECKPOINT_FORMAT, "format_version": CHECKPOINT_VERSION, "kind": "pose",
                                   "model": pose.config(), "model_state": pose.state_dict()})
    runs = []
    for out in ("head_a", "head_b"):
        proc = cosim("visibility", "train", "vis", "--pose", "pose.pt", "--out", out, "--steps", "150",
                     "--no-progress", cwd=collected)
        assert proc.returncode == 0, proc.stderr
        runs.append(load_visibility(collected / out / "best.pt", collected / "pose.pt"))
    a, b = (r.state_dict() for r in runs)
    assert all(torch.equal(a[k], b[k]) for k in a)  # same seed, same head
    metrics = json.loads((collected / "head_a" / "metrics.json").read_text())
    assert metrics["images"] == m.n and metrics["train_accuracy"] >= 0.9  # even random features separate 10 + 10
    torch.manual_seed(1)
    other = PoseCNN(backbone="compact")
    _save(collected / "other.pt", {"format": CHECKPOINT_FORMAT, "format_version": CHECKPOINT_VERSION, "kind": "pose",
                                    "model": other.config(), "model_state": other.state_dict()})
    with pytest.raises(CheckpointError, match="another PoseCNN"):
        load_visibility(collected / "head_a" / "best.pt", collected / "other.pt")
    # bad input: one line, exit 2
    for args, needle in ((("visibility", "train", "data", "--pose", "pose.pt", "--out", "x"), "not a visibility dataset"),
                         (("visibility", "data", "vis", "--out", "y"), "not a collected dataset"),
                         (("visibility", "data", "data", "--out", "z", "--every", "0"), "--every"),
                         (("visibility",), "give an action")):
        proc = cosim(*args, cwd=collected)
        assert proc.returncode == 2 and needle in proc.stderr and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
