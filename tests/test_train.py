"""learning/train.py on a tiny synthetic augmented folder: loss falls, determinism, resume, checkpoints."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from cosim.errors import FieldError, UserError
from cosim.learning.dataset import Manifest, write_shard

torch = pytest.importorskip("torch")

from cosim.learning import train as T  # noqa: E402
from cosim.learning.policy import PolicyController  # noqa: E402
from cosim.learning.train import CheckpointError, TrainConfig, load_checkpoint, train  # noqa: E402

from test_models import _obs  # noqa: E402


def make_synthetic_folder(folder: Path, episodes: int = 5, frames: int = 16, views: int = 2, seed: int = 0) -> Path:
    """Images whose content encodes the pose: a bright square, its column gives y, its row and size x,
    its green channel yaw. Controls are a smooth function of pose and speeds. The last view of each
    frame is the identity view."""
    rng = np.random.default_rng(seed)
    manifest = Manifest(kind="cosim-augmented", extra={"label_source": "synthetic", "depth_source": "none",
                                                       "code_version": "test"})
    for ep in range(episodes):
        n = frames * views
        x = rng.uniform(6, 20, n).astype(np.float32)
        y = rng.uniform(-3, 3, n).astype(np.float32)
        yaw = rng.uniform(-0.3, 0.3, n).astype(np.float32)
        speeds = rng.uniform(2, 12, (n, 2)).astype(np.float32)
        image = np.full((n, 128, 128, 3), 60, np.uint8)
        for i in range(n):
            col, row, half = int(64 - y[i] * 15), int(100 - (x[i] - 6) * 4), max(2, int(120 / x[i]))
            image[i, max(0, row - half):row + half, max(0, col - half):col + half] = (220, int(128 + yaw[i] * 300), 220)
        throttle = np.clip(0.4 + 0.04 * (x - 12) + 0.03 * (speeds[:, 0] - speeds[:, 1]), 0, 1)
        steer = np.clip(0.2 * y + 0.8 * yaw, -1, 1)
        rel = f"shards/ep{ep:03d}.npz"
        write_shard(folder / rel, image=image, speeds=speeds, pose=np.stack([x, y, yaw], 1),
                    control=np.stack([throttle, steer], 1).astype(np.float32), episode=np.full(n, ep, np.int32),
                    frame=np.repeat(np.arange(frames, dtype=np.int32), views),
                    identity=np.tile(np.arange(views) == views - 1, frames))
        manifest.add_shard(rel, n, [ep])
        manifest.add_episode(ep, "synthetic", "none", seed, frames)
    manifest.write(folder)
    return folder


@pytest.fixture(scope="module")
def data(tmp_path_factory) -> Path:
    return make_synthetic_folder(tmp_path_factory.mktemp("synthetic") / "aug")


FAST = dict(batch_size=16, backbone="compact", num_threads=1, lr_milestones_epochs=(), lr_factors=(), val_fraction=0.2)


def _states_equal(a: Path, b: Path) -> bool:
    sa = torch.load(a, weights_only=True)["model_state"]
    sb = torch.load(b, weights_only=True)["model_state"]
    return sa.keys() == sb.keys() and all(torch.equal(sa[k], sb[k]) for k in sa)


@pytest.fixture(scope="module")
def pose_run(data, tmp_path_factory):
    """The reference run: pose, compact, 2 epochs, seed 0."""
    out = tmp_path_factory.mktemp("pose") / "run"
    return train("pose", data, out, TrainConfig(epochs=2, **FAST), progress=False)


# ------------------------------------------------------------------------------------------ config


def test_config_validates_and_follows_the_released_schedule():
    cfg = TrainConfig()
    assert (cfg.epochs, cfg.batch_size, cfg.val_fraction) == (120, 256, 0.15)
    assert [cfg.lr_at(e) for e in (0, 19, 20, 74, 75, 119)] == pytest.approx([1e-3, 1e-3, 1e-4, 1e-4, 1e-6, 1e-6])
    paper = TrainConfig.preset("paper-cnn")
    assert paper.epochs == 100 and paper.lr_at(79) == pytest.approx(1e-4) and paper.lr_at(80) == pytest.approx(1e-6)
    assert TrainConfig.from_dict(cfg.to_dict()) == cfg
    for bad in (dict(epochs=0), dict(batch_size=1), dict(lr=-1.0), dict(lr_milestones_epochs=(30, 20)),
                dict(lr_factors=(0.1,)), dict(backbone="vgg"), dict(val_fraction=1.0), dict(max_minutes=0),
                dict(use_augmented="yes"), dict(seed=-1)):
        with pytest.raises(FieldError):
            TrainConfig(**bad)
    with pytest.raises(FieldError):
        TrainConfig.from_dict({"epochs_n": 3})
    assert TrainConfig().augmented_for("pose") and not TrainConfig().augmented_for("control")


# ------------------------------------------------------------------------------------------ training


def test_pose_cnn_learns_and_writes_its_outputs(data, tmp_path):
    result = train("pose", data, tmp_path / "pose", TrainConfig(epochs=5, **FAST), progress=False)
    losses = [h["train_loss"] for h in result.history]
    assert result.complete and result.epochs_done == 5 and len(losses) == 5
    assert losses[-1] < 0.6 * losses[0], losses
    assert result.history[-1]["val_loss"] < result.history[0]["val_loss"]
    for name in ("checkpoint.pt", "best.pt", "curves.png", "metrics.json"):
        assert (tmp_path / "pose" / name).is_file(), name
    assert (tmp_path / "pose" / "curves.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    metrics = json.loads((tmp_path / "pose" / "metrics.json").read_text())
    assert metrics["split"] == "val" and metrics["n"] == result.n_val > 0
    for key in ("mae_x_m", "mae_y_m", "mae_yaw_deg"):
        assert math.isfinite(metrics[key])
    assert metrics["on_trajectory"]["n"] == result.n_val // 2
    ckpt = load_checkpoint(tmp_path / "pose", "pose")  # a folder resolves to its best.pt
    assert ckpt.path.name == "best.pt" and ckpt.epoch == result.best_epoch
    p = ckpt.payload
    assert p["kind"] == "pose" and p["model"]["backbone"] == "compact"
    assert p["train_config"]["epochs"] == 5 and len(p["data"]["manifest_sha256"]) == 64
    assert set(p["normalization"]) >= {"image_mean", "image_std", "speeds", "target"}
    full = torch.load(tmp_path / "pose" / "checkpoint.pt", weights_only=True)
    assert {"optimizer_state", "rng", "epoch", "history"} <= set(full)
    assert not ckpt.model.training


def test_control_mlp_learns_on_identity_views_by_default(data, tmp_path):
    cfg = TrainConfig(epochs=12, **FAST)
    result = train("control", data, tmp_path / "ctl", cfg, progress=False)
    losses = [h["train_loss"] for h in result.history]
    assert losses[-1] < 0.5 * losses[0], losses
    assert result.n_train + result.n_val == 5 * 16  # on-trajectory rows only
    assert {"mae_throttle", "mae_steer"} <= set(result.metrics)
    aug = train("control", data, tmp_path / "ctl_aug", TrainConfig(epochs=1, use_augmented=True, **FAST),
                progress=False)
    assert aug.n_train + aug.n_val == 5 * 16 * 2


def test_same_seed_gives_identical_weights(data, tmp_path, pose_run):
    again = train("pose", data, tmp_path / "again", TrainConfig(epochs=2, **FAST), progress=False)
    assert _states_equal(pose_run.checkpoint, again.checkpoint)
    assert [h["train_loss"] for h in again.history] == [h["train_loss"] for h in pose_run.history]
    other = train("control", data, tmp_path / "seed1", TrainConfig(epochs=1, **dict(FAST, seed=1)), progress=False)
    same = train("control", data, tmp_path / "seed0", TrainConfig(epochs=1, **FAST), progress=False)
    assert not _states_equal(other.checkpoint, same.checkpoint)


def test_resume_after_an_interrupted_run_equals_the_uninterrupted_run(data, tmp_path, pose_run):
    out = tmp_path / "resumed"
    first = train("pose", data, out, TrainConfig(epochs=1, **FAST), progress=False)
    assert first.epochs_done == 1
    second = train("pose", data, out, TrainConfig(epochs=2, **FAST), progress=False)
    assert second.epochs_done == 2 and second.complete
    assert _states_equal(pose_run.checkpoint, second.checkpoint)
    assert [h["train_loss"] for h in second.history] == [h["train_loss"] for h in pose_run.history]
    # a finished run called again is returned as it is
    again = train("pose", data, out, TrainConfig(epochs=2, **FAST), progress=False)
    assert again.epochs_done == 2 and again.metrics == second.metrics


def test_init_from_starts_at_the_given_weights_and_refuses_another_shape(data, tmp_path, pose_run):
    tuned = train("pose", data, tmp_path / "tuned", TrainConfig(epochs=1, init_from=str(pose_run.checkpoint), **FAST),
                  progress=False)
    scratch_first = pose_run.history[0]["train_loss"]
    # one epoch from 2 trained epochs starts where those ended: below a first epoch from scratch
    assert tuned.history[0]["train_loss"] < 0.8 * scratch_first
    assert torch.load(tuned.checkpoint, weights_only=True)["train_config"]["init_from"] == str(pose_run.checkpoint)
    with pytest.raises(CheckpointError, match="control checkpoint, expected a pose"):
        control = train("control", data, tmp_path / "ctl", TrainConfig(epochs=1, **FAST), progress=False)
        train("pose", data, tmp_path / "bad", TrainConfig(epochs=1, init_from=str(control.checkpoint), **FAST),
              progress=False)
    assert not (tmp_path / "bad").exists()  # refused before anything is written
    with pytest.raises(CheckpointError, match="this run trains"):
        train("pose", data, tmp_path / "bad2", TrainConfig(epochs=1, init_from=str(pose_run.checkpoint),
                                                            **dict(FAST, backbone="alexnet")), progress=False)
    with pytest.raises(FieldError):
        TrainConfig(init_from="")


def test_resume_inside_an_epoch_after_a_kill(data, tmp_path, monkeypatch):
    cfg = TrainConfig(epochs=2, checkpoint_minutes=0, **dict(FAST, batch_size=8))
    reference = train("control", data, tmp_path / "ref", cfg, progress=False)

    class Killed(Exception):
        pass

    def kill(epoch, batch):  # runs after that batch's checkpoint, like a kill -9 right after it
        if (epoch, batch) == (1, 3):
            raise Killed

    monkeypatch.setattr(T, "_BATCH_HOOK", kill)
    with pytest.raises(Killed):
        train("control", data, tmp_path / "killed", cfg, progress=False)
    ckpt = torch.load(tmp_path / "killed" / "checkpoint.pt", weights_only=True)
    assert (ckpt["epoch"], ckpt["batch_in_epoch"]) == (1, 3)
    monkeypatch.setattr(T, "_BATCH_HOOK", None)
    resumed = train("control", data, tmp_path / "killed", cfg, progress=False)
    assert _states_equal(reference.checkpoint, resumed.checkpoint)
    assert [h["train_loss"] for h in resumed.history] == pytest.approx([h["train_loss"] for h in reference.history])


def test_time_budget_stops_cleanly_and_the_rerun_finishes(data, tmp_path):
    cfg = TrainConfig(epochs=2, max_minutes=1e-6, **dict(FAST, batch_size=8))
    stopped = train("control", data, tmp_path / "budget", cfg, progress=False)
    assert stopped.stopped == "time_budget" and not stopped.complete
    done = train("control", data, tmp_path / "budget", TrainConfig(epochs=2, **dict(FAST, batch_size=8)),
                 progress=False)
    reference = train("control", data, tmp_path / "ref", TrainConfig(epochs=2, **dict(FAST, batch_size=8)),
                      progress=False)
    assert done.complete and _states_equal(done.checkpoint, reference.checkpoint)


def test_resume_refuses_other_options_or_other_data(data, tmp_path, pose_run):
    with pytest.raises(CheckpointError) as exc:
        train("pose", data, pose_run.out_dir, TrainConfig(epochs=3, **dict(FAST, lr=1e-2)), progress=False)
    assert "lr" in str(exc.value) and "\n" not in str(exc.value)
    with pytest.raises(CheckpointError):
        train("control", data, pose_run.out_dir, TrainConfig(epochs=2, **FAST), progress=False)
    other = make_synthetic_folder(tmp_path / "other", episodes=3, frames=4, seed=5)
    with pytest.raises(CheckpointError) as exc:
        train("pose", other, pose_run.out_dir, TrainConfig(epochs=2, **FAST), progress=False)
    assert "other data" in str(exc.value)


def test_progress_prints_lines_when_stderr_is_not_a_terminal(data, tmp_path, capsys):
    train("control", data, tmp_path / "p", TrainConfig(epochs=1, **FAST), progress=True)
    err = capsys.readouterr().err
    assert "train control: epoch 1/1" in err and "ETA" in err


# ----------------------------------------------------------------------------------------- checkpoints


def test_a_bad_checkpoint_is_a_one_line_error_naming_the_file(tmp_path, pose_run):
    cases = {}
    garbage = tmp_path / "garbage.pt"
    garbage.write_bytes(b"this is not a checkpoint")
    cases[garbage] = "pose"
    truncated = tmp_path / "truncated.pt"
    truncated.write_bytes(pose_run.best.read_bytes()[:5000])
    cases[truncated] = "pose"
    foreign = tmp_path / "foreign.pt"
    torch.save({"state_dict": {}}, foreign)
    cases[foreign] = "pose"
    cases[tmp_path / "missing.pt"] = "pose"
    cases[pose_run.best] = "control"  # wrong kind
    for path, kind in cases.items():
        with pytest.raises(CheckpointError) as exc:
            load_checkpoint(path, kind)
        text = str(exc.value)
        assert "\n" not in text and str(path) in text and len(text) < 400, text
        assert isinstance(exc.value, UserError)
    with pytest.raises(CheckpointError):
        PolicyController(garbage, garbage)


def test_policy_runs_from_trained_checkpoints(data, tmp_path, pose_run):
    control = train("control", data, tmp_path / "policy" / "control", TrainConfig(epochs=2, **FAST), progress=False)
    (tmp_path / "policy" / "pose").symlink_to(pose_run.out_dir, target_is_directory=True)

    class Model:
        throttle_bounds = (-1.0, 1.0)

    ctrl = PolicyController.from_checkpoint(tmp_path / "policy", Model())
    assert ctrl.throttle_bounds == (-1.0, 1.0)
    u = ctrl.act(_obs())
    assert -1.0 <= u.throttle <= 1.0 and -1.0 <= u.steer <= 1.0
    spec = tmp_path / "policy.json"
    spec.write_text(json.dumps({"pose": str(pose_run.best), "control": "policy/control/best.pt"}))
    assert PolicyController.from_checkpoint(spec).act(_obs()) is not None
    assert control.best.is_file()


def test_yaw_balance_weights_favour_rare_yaws_up_to_the_cap():
    yaw = np.array([0.0] * 90 + [math.pi / 2] * 10 + [-3.0])  # bins 0, 6 and 11
    w = T.yaw_balance_weights(yaw)
    assert w[:90].tolist() == [1.0] * 90 and w[90:100].tolist() == [9.0] * 10
    assert w[100] == T.YAW_MAX_WEIGHT  # 90 / 1, capped
    assert T.yaw_balance_weights(np.array([math.pi, -math.pi]), bins=4).tolist() == [1.0, 1.0]  # the last bin


def test_balanced_training_is_deterministic_and_draws_another_order(data, tmp_path):
    cfg = TrainConfig(epochs=3, balance_yaw=True, **FAST)
    a = train("control", data, tmp_path / "a", cfg, progress=False)
    b = train("control", data, tmp_path / "b", cfg, progress=False)
    assert _states_equal(tmp_path / "a" / "best.pt", tmp_path / "b" / "best.pt")
    assert a.history[-1]["train_loss"] < a.history[0]["train_loss"]
    plain = train("control", data, tmp_path / "c", TrainConfig(epochs=3, **FAST), progress=False)
    assert not _states_equal(tmp_path / "a" / "best.pt", tmp_path / "c" / "best.pt")
    assert load_checkpoint(tmp_path / "a" / "best.pt", "control").payload["train_config"]["balance_yaw"] is True
    with pytest.raises(FieldError, match="balance_yaw"):
        TrainConfig(balance_yaw="yes")


def _constant_pose_cnn(yaw_standardised: float, yaw_std: float):
    """A PoseCNN whose head always gives (0, 0, yaw_standardised), standardised with yaw std `yaw_std`."""
    import torch

    from cosim.learning.models import PoseCNN

    model = PoseCNN(backbone="compact")
    model.set_normalization([0.0, 0.0], [1.0, 1.0], [0.0, 0.0, 0.0], [1.0, 1.0, yaw_std])
    with torch.no_grad():
        last = model.head[-1]
        last.weight.zero_()
        last.bias.copy_(torch.tensor([0.0, 0.0, yaw_standardised]))
    return model.eval()


def test_wrapped_yaw_loss_sees_a_heading_across_pi_as_a_small_error():
    import torch

    std = 0.5
    model = _constant_pose_cnn(3.1 / std, std)  # predicts yaw 3.1 rad
    batch = {"image": torch.zeros(2, 128, 128, 3, dtype=torch.uint8), "speeds": torch.zeros(2, 2),
             "pose": torch.tensor([[0.0, 0.0, -3.1], [0.0, 0.0, 3.0]])}
    plain = T._Task("pose", TrainConfig()).residual(model, batch)
    wrapped = T._Task("pose", TrainConfig(wrap_yaw=True)).residual(model, batch)
    assert plain[:, 2].tolist() == pytest.approx([6.2 / std, 0.1 / std], abs=1e-5)
    assert wrapped[:, 2].tolist() == pytest.approx([(6.2 - 2 * math.pi) / std, 0.1 / std], abs=1e-5)
    assert torch.equal(plain[:, :2], wrapped[:, :2])
    control = T._Task("control", TrainConfig(wrap_yaw=True))  # the MLP's outputs are no angles
    assert control.wrap_yaw is False
    with pytest.raises(FieldError, match="wrap_yaw"):
        TrainConfig(wrap_yaw=1)


def test_pose_cnn_reports_its_yaw_as_a_heading_in_minus_pi_to_pi():
    import torch

    image, speeds = torch.zeros(1, 128, 128, 3, dtype=torch.uint8), torch.zeros(1, 2)
    for raw, expected in ((4.0, 4.0 - 2 * math.pi), (-3.5, -3.5 + 2 * math.pi), (2.5, 2.5)):
        with torch.no_grad():
            pose = _constant_pose_cnn(raw, 1.0)(image, speeds)
        assert float(pose[0, 2]) == pytest.approx(expected, abs=1e-6)
    with torch.no_grad():  # inside the range the yaw is the network's, bit for bit
        model = _constant_pose_cnn(2.5, 1.0)
        assert torch.equal(model(image, speeds)[:, 2], model.target_norm.inverse(model.forward_standardized(image, speeds))[:, 2])
