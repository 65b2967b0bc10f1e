"""`cosim reproduce`: the stage plan, the aggregation and orderings, DAgger's merge, and a real tiny run."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from cosim.learning import reproduce as rp
from cosim.learning.reproduce_report import acceptance


def _rec(method, group, level, rc):
    return {"method": method, "group": group, "level": level, "n": 2, "route_completion_mean": rc}


def test_acceptance_orderings_hold_and_fail_with_their_numbers():
    good = [_rec("baseline", "held_out_routes", 0.0, 0.40), _rec("three_camera", "held_out_routes", 0.0, 0.50),
            _rec("ours_sgbm", "held_out_routes", 0.0, 0.90), _rec("oracle", "held_out_routes", 0.0, 0.88),
            _rec("rerender", "held_out_routes", 0.0, 0.86), _rec("baseline", "unseen_networks", 0.0, 0.30),
            _rec("ours_sgbm", "unseen_networks", 0.0, 0.60), _rec("ours_sgbm", "held_out_routes", 0.5, 0.80),
            _rec("baseline", "held_out_routes", 0.5, 0.10)]
    checks = {c["check"]: c for c in acceptance(good)}
    assert all(c["holds"] for c in checks.values()), checks
    assert checks["held-out: Ours >= Baseline + 30 RC points"]["numbers"] == pytest.approx(
        {"ours": 90.0, "baseline": 40.0})
    bad = [dict(r) for r in good]
    bad[4]["route_completion_mean"] = 0.80  # re-render 10 points below Ours
    bad[7]["route_completion_mean"] = 0.60  # Ours keeps 67 % under perturbation
    checks = {c["check"]: c["holds"] for c in acceptance(bad)}
    assert checks["held-out: Re-render >= Ours - 5"] is False
    assert checks["held-out, level 0.5: Ours keeps >= 80 % of its unperturbed RC"] is False
    assert checks["held-out: Ours >= Baseline + 30 RC points"] is True
    missing = {c["check"]: c["holds"] for c in acceptance(good[:1])}
    assert missing["held-out: Ours >= Baseline + 30 RC points"] is None  # not measured, never "holds"


def test_methods_without_perception_say_so():
    none = {"lidar": False, "sgbm": False}
    assert rp.method_missing(rp.METHOD_BY_KEY["baseline"], none) is None
    assert "LiDAR detector" in rp.method_missing(rp.METHOD_BY_KEY["ours_sgbm"], none)
    assert "SGBM" in rp.method_missing(rp.METHOD_BY_KEY["sgbm_gt_labels"], none)
    assert "SGBM" in rp.method_missing(rp.METHOD_BY_KEY["gt_pose_mlp"], {"lidar": True, "sgbm": False})
    assert rp.method_missing(rp.METHOD_BY_KEY["cnn_mpc"], {"lidar": True, "sgbm": True}) is None


def test_schedule_keeps_the_released_shape():
    assert rp._milestones(120) == (20, 75)  # the released epochs
    a, b = rp._milestones(3)
    assert 1 <= a < b


def test_merge_gives_unique_episodes(tmp_path):
    from cosim.learning.dataset import Manifest, load_arrays, merge_datasets, split_by_episode, write_shard

    def make(folder, n_eps, offset):
        m = Manifest(kind="cosim-augmented")
        for e in range(n_eps):
            n = 3
            write_shard(folder / "shards" / f"ep-{e}.npz", image=np.full((n, 128, 128, 3), offset + e, np.uint8),
                        pose=np.zeros((n, 3), np.float32), speeds=np.zeros((n, 2), np.float32),
                        control=np.zeros((n, 2), np.float32), episode=np.full(n, e, np.int32),
                        frame=np.arange(n, dtype=np.int32), identity=np.ones(n, bool))
            m.add_shard(f"shards/ep-{e}.npz", n, [e])
            m.add_episode(e, "s", "roundabout", e, n)
        m.write(folder)

    make(tmp_path / "a", 2, 0)
    make(tmp_path / "b", 3, 100)
    merged = merge_datasets([tmp_path / "a", tmp_path / "b"], tmp_path / "m")
    assert merged.n == 15 and sorted(e["id"] for e in merged.episodes) == [0, 1, 2, 3, 4]
    arrays = load_arrays(tmp_path / "m")
    # each merged episode holds the images of exactly one source episode
    for ep in range(5):
        assert len(set(arrays["image"][arrays["episode"] == ep, 0, 0, 0].tolist())) == 1
    assert set(arrays["image"][arrays["episode"] == 2, 0, 0, 0].tolist()) == {100}
    tr, va = split_by_episode(arrays["episode"], 0.2, 0)
    assert not set(arrays["episode"][tr]) & set(arrays["episode"][va])

    # the same through the CLI (cosim data merge), and its bad input
    from cosim.cli import main

    assert main(["data", "merge", str(tmp_path / "a"), str(tmp_path / "b"), "--out", str(tmp_path / "m2")]) == 0
    again = load_arrays(tmp_path / "m2")
    assert (again["episode"] == arrays["episode"]).all() and (again["image"] == arrays["image"]).all()
    assert main(["data", "merge", str(tmp_path / "a"), "--out", str(tmp_path / "m3")]) == 2
    assert main(["data", "merge", str(tmp_path / "a"), str(tmp_path / "b"), "--out", str(tmp_path / "a")]) == 2
    assert main(["data", "info", str(tmp_path / "a"), str(tmp_path / "b")]) == 2
    assert not (tmp_path / "m3").exists()


def test_bad_input_is_one_line_exit_2(tmp_path):
    from cosim.cli import main

    assert main(["reproduce", "--preset", "tiny", "--out", str(tmp_path / "r"), "--methods", "nosuch"]) == 2
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("mine")
    assert main(["reproduce", "--preset", "tiny", "--out", str(tmp_path / "mine")]) == 2
    assert (tmp_path / "mine" / "notes.txt").read_text() == "mine"  # never touched
    r = subprocess.run([sys.executable, "-m", "cosim", "reproduce", "--preset", "huge", "--out", str(tmp_path)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr


@pytest.mark.gl
@pytest.mark.slow
def test_tiny_reproduction_end_to_end_and_resume(tmp_path, capsys):
    from cosim.learning.dataset import read_manifest, read_shard

    out = tmp_path / "rep"
    res = rp.reproduce("tiny", out, progress=False, methods=["baseline", "three_camera"])
    tables = json.loads((out / "tables.json").read_text())
    recs = {(r["method"], r["group"], r["level"]): r for r in tables["records"]}
    p = rp.PRESETS["tiny"]
    for m in ("baseline", "three_camera"):
        for lv in p.levels:
            r = recs[(m, "held_out_routes", lv)]
            assert r["status"] == "ok" and r["n"] == len(p.train_networks) * len(p.eval_seeds)
            assert 0.0 <= r["route_completion_mean"] <= 1.0
        assert recs[(m, "unseen_networks", 0.0)]["n"] == len(p.unseen_networks) * len(p.eval_seeds)
    # the three-camera views: two side cameras and the centre one, labels moved by exactly the rig offset
    aug = out / "aug" / "three_camera_gt"
    shard = read_shard(aug / read_manifest(aug).shards[0]["path"])
    assert shard["identity"].reshape(-1, 3).tolist()[0] == [False, False, True]
    pose = shard["pose"].reshape(-1, 3, 3)
    lat = 0.5
    np.testing.assert_allclose(pose[:, 0, 1], pose[:, 2, 1] - lat, atol=1e-5)  # left camera: target more right
    np.testing.assert_allclose(pose[:, 1, 1], pose[:, 2, 1] + lat, atol=1e-5)
    np.testing.assert_allclose(pose[:, :, 0], np.repeat(pose[:, 2:, 0], 3, 1), atol=1e-5)
    img = shard["image"].reshape(-1, 3, 128, 128, 3).astype(int)
    assert np.abs(img[:, 0] - img[:, 2]).mean() > 1.0  # the side view really is another camera
    report = (out / "report.md").read_text()
    assert "Table I" in report and "Baseline" in report and "Three-camera" in report
    assert (out / "figures" / "rc_vs_perturbation.png").is_file()
    assert (out / "report.html").read_text().startswith("<!DOCTYPE html>")
    # resume: every stage is found done, nothing recomputed, same tables
    before = (out / "tables.json").read_text()
    again = rp.reproduce("tiny", out, progress=False, methods=["baseline", "three_camera"])
    assert again["stages"] == res["stages"]
    assert (out / "tables.json").read_text() == before


def test_offset_recovered_from_the_two_labels():
    from cosim.learning.augment import relabel
    from cosim.learning.reproduce_report import _offset_from

    rng = np.random.default_rng(0)
    base = np.column_stack([rng.uniform(5, 20, 50), rng.uniform(-3, 3, 50), rng.uniform(-0.5, 0.5, 50)])
    off = np.column_stack([rng.normal(0, 0.7, 50), rng.uniform(-3, 3, 50), rng.normal(0, 0.05, 50)])
    np.testing.assert_allclose(_offset_from(base, relabel(base, off)), off, atol=1e-9)
