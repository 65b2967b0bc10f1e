"""Training of the PoseCNN ("pose") and the ControlMLP ("control") on a dataset folder.

    from cosim.learning.train import TrainConfig, train, load_checkpoint
    result = train("pose", "data/aug", "runs/pose", TrainConfig(backbone="compact", epochs=30))
    ckpt = load_checkpoint("runs/pose/best.pt", "pose")      # ckpt.model is ready (eval mode)

out_dir receives checkpoint.pt (latest, atomic, every epoch and every `checkpoint_minutes`),
best.pt (lowest validation loss), curves.png and metrics.json. Rerunning the same call after a
crash or kill -9 continues from checkpoint.pt; with a larger `epochs` it extends a finished run.
On a CPU the result is deterministic for a seed and a thread count (docs/learning.md).
"""

from __future__ import annotations

import io
import math
import sys
import time
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path
from typing import Callable, Optional

import numpy as np

import cosim
from cosim.errors import FieldError, UserError

from .dataset import (DatasetError, atomic_write_bytes, load_arrays, manifest_sha256, read_manifest,
                      split_by_episode, write_json_atomic)
from .models import BACKBONES, CONTROL_NAMES, POSE_NAMES

KINDS = ("pose", "control")  # what `cosim train` trains
LOADABLE_KINDS = KINDS + ("visibility",)  # learning/visibility.py writes the third
CHECKPOINT_FORMAT = "cosim-checkpoint"
CHECKPOINT_VERSION = 1
CHECKPOINT_NAME = "checkpoint.pt"
BEST_NAME = "best.pt"
# Fields that may differ when a run is resumed: they change how long or how fast, not what is learned.
RESUMABLE_FIELDS = ("epochs", "max_minutes", "num_threads", "checkpoint_minutes", "device")
_EVAL_BATCH = 512
_PROGRESS_LINE_S = 5.0
# Called after every training batch (and its checkpoint, if one was due) with (epoch, batches done in
# that epoch). Tests use it to interrupt a run at a known point.
_BATCH_HOOK: Optional[Callable[[int, int], None]] = None


class CheckpointError(UserError):
    """A checkpoint is missing, unreadable, of the wrong kind or does not fit this run (one line)."""


# ------------------------------------------------------------------------------------------ config


@dataclass(frozen=True)
class TrainConfig:
    """How to train. The defaults are the released schedule (120 epochs, lr 1e-3 / 1e-4 / 1e-6)."""

    epochs: int = 120
    batch_size: int = 256
    lr: float = 1e-3
    # From each milestone epoch (0-based: 20 means the 21st epoch) on, lr is multiplied by its factor:
    # 1e-3, then 1e-3 * 0.1 = 1e-4 from epoch 20, then 1e-3 * 0.001 = 1e-6 from epoch 75.
    lr_milestones_epochs: tuple[int, ...] = (20, 75)
    lr_factors: tuple[float, ...] = (0.1, 0.001)
    backbone: str = "alexnet"  # pose only: "alexnet" (as released) | "compact" (CPU presets)
    val_fraction: float = 0.15  # of the samples, whole episodes moved to validation
    seed: int = 0
    max_minutes: Optional[float] = None  # wall-time budget of one train() call; stops cleanly, resumable
    # Train on augmented (off-trajectory) views too. None: pose yes, control no (the paper).
    use_augmented: Optional[bool] = None
    num_threads: int = 0  # torch CPU threads while training; 0 leaves torch's setting
    checkpoint_minutes: float = 5.0  # also checkpoint inside an epoch this often (0: every batch)
    # "auto": a GPU when torch sees one, else the CPU (where training is deterministic for a seed).
    device: str = "auto"
    # Start from these weights (a checkpoint file or training folder of the same kind and shape), with
    # their input/output normalisation: fine-tuning, e.g. a DAgger round on aggregated data.
    init_from: Optional[str] = None
    # Draw each epoch's training samples with replacement, weighted against how common their target
    # yaw is (|yaw| in YAW_BINS bins over [0, pi]; a bin's weight is count(commonest) / count(bin), at
    # most YAW_MAX_WEIGHT): rare large relative yaws (U-turns, sharp turns) count for more. Not in the paper.
    balance_yaw: bool = False
    # Pose only: square the yaw residual wrapped into [-pi, pi) (the released loss squares the plain
    # difference, so a target facing the ego, yaw near +-pi, is pulled towards 0). Not in the paper.
    wrap_yaw: bool = False

    def __post_init__(self):
        for name in ("lr_milestones_epochs", "lr_factors"):
            value = getattr(self, name)
            if isinstance(value, (list, tuple)):
                object.__setattr__(self, name, tuple(value))
            else:
                raise FieldError(name, f"must be a list, got {value!r}")
        _check_int(self, "epochs", 1)
        _check_int(self, "batch_size", 2)
        _check_int(self, "seed", 0)
        _check_int(self, "num_threads", 0)
        if self.device not in ("auto", "cpu", "cuda"):
            raise FieldError("device", f"must be auto, cpu or cuda, got {self.device!r}")
        if not (isinstance(self.lr, (int, float)) and math.isfinite(self.lr) and self.lr > 0):
            raise FieldError("lr", f"must be a positive number, got {self.lr!r}")
        ms = self.lr_milestones_epochs
        if not all(isinstance(m, int) and not isinstance(m, bool) and m > 0 for m in ms):
            raise FieldError("lr_milestones_epochs", f"must be positive integers, got {list(ms)}")
        if list(ms) != sorted(set(ms)):
            raise FieldError("lr_milestones_epochs", f"must be strictly increasing, got {list(ms)}")
        if len(self.lr_factors) != len(ms):
            raise FieldError("lr_factors", f"needs one factor per milestone ({len(ms)}), got {len(self.lr_factors)}")
        if not all(isinstance(f, (int, float)) and not isinstance(f, bool) and 0 < f for f in self.lr_factors):
            raise FieldError("lr_factors", f"must be positive numbers, got {list(self.lr_factors)}")
        if self.backbone not in BACKBONES:
            raise FieldError("backbone", f"must be one of {', '.join(BACKBONES)}, got {self.backbone!r}")
        if not (isinstance(self.val_fraction, (int, float)) and 0.0 <= self.val_fraction < 1.0):
            raise FieldError("val_fraction", f"must be in [0, 1), got {self.val_fraction!r}")
        if self.max_minutes is not None and not (isinstance(self.max_minutes, (int, float)) and self.max_minutes > 0):
            raise FieldError("max_minutes", f"must be > 0 or null, got {self.max_minutes!r}")
        if self.use_augmented not in (None, True, False):
            raise FieldError("use_augmented", f"must be true, false or null, got {self.use_augmented!r}")
        if not (isinstance(self.checkpoint_minutes, (int, float)) and self.checkpoint_minutes >= 0):
            raise FieldError("checkpoint_minutes", f"must be >= 0, got {self.checkpoint_minutes!r}")
        for name in ("balance_yaw", "wrap_yaw"):
            if not isinstance(getattr(self, name), bool):
                raise FieldError(name, f"must be true or false, got {getattr(self, name)!r}")
        if self.init_from is not None:
            if isinstance(self.init_from, Path):
                object.__setattr__(self, "init_from", str(self.init_from))
            if not isinstance(self.init_from, str) or not self.init_from:
                raise FieldError("init_from", f"must be a checkpoint path or null, got {self.init_from!r}")

    def lr_at(self, epoch: int) -> float:
        """Learning rate of a 0-based epoch."""
        lr = float(self.lr)
        for milestone, factor in zip(self.lr_milestones_epochs, self.lr_factors):
            if epoch >= milestone:
                lr = float(self.lr) * float(factor)
        return lr

    def augmented_for(self, kind: str) -> bool:
        return (kind == "pose") if self.use_augmented is None else bool(self.use_augmented)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["lr_milestones_epochs"] = list(self.lr_milestones_epochs)
        d["lr_factors"] = list(self.lr_factors)
        return d

    @classmethod
    def from_dict(cls, data: dict) -> "TrainConfig":
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise FieldError(unknown[0], f"unknown training option (known: {', '.join(sorted(names))})")
        return cls(**data)

    @classmethod
    def preset(cls, name: str, **overrides) -> "TrainConfig":
        if name not in PRESETS:
            raise FieldError("preset", f"unknown preset {name!r} (known: {', '.join(PRESETS)})")
        return replace(PRESETS[name], **overrides)


def _check_int(cfg, name: str, lo: int) -> None:
    value = getattr(cfg, name)
    if not isinstance(value, int) or isinstance(value, bool) or value < lo:
        raise FieldError(name, f"must be an integer >= {lo}, got {value!r}")


PRESETS: dict[str, TrainConfig] = {
    # The released code, both networks: 120 epochs, 1e-3, 1e-4 from 20, 1e-6 from 75, batch 256, 85/15.
    "released": TrainConfig(),
    # The paper's text for the CNN: 100 epochs, 1e-3 for 20, 1e-4 for 60, 1e-6 for 20.
    "paper-cnn": TrainConfig(epochs=100, lr_milestones_epochs=(20, 80), lr_factors=(0.1, 0.001)),
    # The paper's text for the MLP: 350 epochs, 1e-4 then 1e-6 (the switch epoch is not given: 300 is ours).
    "paper-mlp": TrainConfig(epochs=350, lr=1e-4, lr_milestones_epochs=(300,), lr_factors=(0.01,)),
}


# ------------------------------------------------------------------------------------------ result


@dataclass(frozen=True)
class TrainResult:
    kind: str
    out_dir: Path
    checkpoint: Path  # out_dir/checkpoint.pt (latest)
    best: Path  # out_dir/best.pt
    epochs_done: int
    complete: bool  # reached config.epochs
    stopped: str  # "complete" | "time_budget"
    best_epoch: int  # 1-based epoch whose weights are in best.pt
    best_val_loss: Optional[float]  # standardised MSE; None without a validation split
    history: list = field(default_factory=list)  # per epoch: epoch, lr, train_loss, val_loss, seconds, samples_per_s
    metrics: dict = field(default_factory=dict)  # what metrics.json holds
    samples_per_s: float = float("nan")  # training throughput of this call
    n_train: int = 0
    n_val: int = 0


# --------------------------------------------------------------------------------------- checkpoints


@dataclass
class Checkpoint:
    """A loaded checkpoint: `model` is built, loaded and in eval mode; `payload` is the raw dict."""

    path: Path
    kind: str
    model: object
    payload: dict

    @property
    def epoch(self) -> int:
        return int(self.payload.get("epoch", 0))

    @property
    def train_config(self) -> TrainConfig:
        return TrainConfig.from_dict(self.payload["train_config"])


def resolve_checkpoint_path(path) -> Path:
    """A checkpoint file, or a training folder (its best.pt, else its checkpoint.pt)."""
    path = Path(path)
    if path.is_dir():
        for name in (BEST_NAME, CHECKPOINT_NAME):
            if (path / name).is_file():
                return path / name
        raise CheckpointError(f"{path}: folder holds no {BEST_NAME} or {CHECKPOINT_NAME}")
    return path


def _read_payload(path: Path) -> dict:
    import torch

    if not path.is_file():
        raise CheckpointError(f"{path}: checkpoint not found")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:
        raise CheckpointError(f"{path}: not a readable checkpoint ({type(exc).__name__}: {_one_line(exc)})") from None
    if not isinstance(payload, dict) or payload.get("format") != CHECKPOINT_FORMAT:
        raise CheckpointError(f"{path}: not a cosim checkpoint")
    if payload.get("format_version") != CHECKPOINT_VERSION:
        raise CheckpointError(f"{path}: checkpoint format_version {payload.get('format_version')!r} is not supported "
                              f"(this code reads {CHECKPOINT_VERSION})")
    return payload


def load_checkpoint(path, expected_kind: Optional[str] = None) -> Checkpoint:
    """Load a checkpoint (file or training folder). Any problem is a one-line CheckpointError naming it."""
    from .models import build_model

    path = resolve_checkpoint_path(path)
    payload = _read_payload(path)
    kind = payload.get("kind")
    if kind not in LOADABLE_KINDS:
        raise CheckpointError(f"{path}: unknown checkpoint kind {kind!r}")
    if expected_kind is not None and kind != expected_kind:
        raise CheckpointError(f"{path}: is a {kind} checkpoint, expected a {expected_kind} checkpoint")
    try:
        model = build_model(dict(payload["model"]))
        model.load_state_dict(payload["model_state"])
    except Exception as exc:
        raise CheckpointError(f"{path}: model weights do not load ({type(exc).__name__}: {_one_line(exc)})") from None
    model.eval()
    return Checkpoint(path=path, kind=kind, model=model, payload=payload)


def _save(path: Path, payload: dict) -> None:
    import torch

    buf = io.BytesIO()
    torch.save(payload, buf)
    atomic_write_bytes(path, buf.getvalue())


# -------------------------------------------------------------------------------------------- train


YAW_BINS = 12  # 15 degrees each
YAW_MAX_WEIGHT = 20.0


def yaw_balance_weights(yaw: np.ndarray, bins: int = YAW_BINS, max_weight: float = YAW_MAX_WEIGHT) -> np.ndarray:
    """Per-sample weights for `balance_yaw`: count(commonest bin) / count(own bin), at most max_weight."""
    idx = np.minimum((np.abs(np.asarray(yaw, dtype=np.float64)) / math.pi * bins).astype(np.int64), bins - 1)
    counts = np.bincount(idx, minlength=bins).astype(np.float64)
    per_bin = np.minimum(counts.max() / np.maximum(counts, 1.0), max_weight)
    return per_bin[idx]


class _Task:
    """What differs between the two kinds: which arrays, which model, which tensors go in and out."""

    def __init__(self, kind: str, config: TrainConfig):
        from .models import ControlMLP, PoseCNN

        self.kind = kind
        self.wrap_yaw = kind == "pose" and config.wrap_yaw
        if kind == "pose":
            self.keys = ["image", "speeds", "pose", "episode", "identity"]
            self.target_key, self.names = "pose", POSE_NAMES
            self.make = lambda: PoseCNN(backbone=config.backbone)
        else:
            self.keys = ["speeds", "pose", "control", "episode", "identity"]
            self.target_key, self.names = "control", CONTROL_NAMES
            self.make = lambda: ControlMLP()

    def normalization(self, arrays: dict, idx: np.ndarray) -> tuple:
        def stats(a):
            a = np.asarray(a[idx], dtype=np.float64)
            mean, std = a.mean(axis=0), a.std(axis=0)
            return mean.tolist(), np.where(std > 1e-8, std, 1.0).tolist()

        if self.kind == "pose":
            return stats(arrays["speeds"]) + stats(arrays["pose"])
        inputs = np.concatenate([arrays["pose"], arrays["speeds"]], axis=1)
        return stats(inputs) + stats(arrays["control"])

    def inputs(self, batch: dict) -> tuple:
        if self.kind == "pose":
            return batch["image"], batch["speeds"]
        return batch["pose"], batch["speeds"]

    def residual(self, model, batch: dict):
        """Standardised prediction minus standardised target, the yaw's wrapped with `wrap_yaw`."""
        import torch

        from .models import wrap_angle

        residual = model.forward_standardized(*self.inputs(batch)) - model.target_norm(batch[self.target_key])
        if not self.wrap_yaw:
            return residual
        std = model.target_norm.std[2]
        return torch.cat([residual[:, :2], (wrap_angle(residual[:, 2] * std) / std)[:, None]], dim=1)


def train(kind: str, data_dir, out_dir, config: TrainConfig = TrainConfig(), progress: bool = True) -> TrainResult:
    """Train `kind` ("pose" | "control") on the dataset folder `data_dir` into `out_dir`.

    Resumes from out_dir/checkpoint.pt when it exists (same data, same config but for
    RESUMABLE_FIELDS); a finished run is returned as it is unless `epochs` grew.
    """
    import torch

    if kind not in KINDS:
        raise UserError(f"train: kind must be 'pose' or 'control', got {kind!r}")
    if not isinstance(config, TrainConfig):
        raise UserError(f"train: config must be a TrainConfig, got {type(config).__name__}")
    call_start = time.monotonic()
    data_dir, out_dir = Path(data_dir), Path(out_dir)
    manifest = read_manifest(data_dir)
    data_sha = manifest_sha256(data_dir)
    task = _Task(kind, config)
    init = None
    if config.init_from is not None:  # checked before anything is written or the (slow) data loads
        init = load_checkpoint(config.init_from, kind)
        made = task.make().config()
        if init.model.config() != made:
            raise CheckpointError(f"{init.path}: --init is a {init.model.config()} model; this run trains {made}")
    from cosim.outputs import open_folder

    open_folder(out_dir, "train")  # new, empty or an earlier training run (cosim.outputs)
    ckpt_path, best_path = out_dir / CHECKPOINT_NAME, out_dir / BEST_NAME
    resume = _read_payload(ckpt_path) if ckpt_path.exists() else None
    if resume is not None:
        _check_resumable(ckpt_path, resume, kind, config, data_sha)
        done = int(resume["epoch"]) >= config.epochs and int(resume.get("batch_in_epoch", 0)) == 0
        if done and (out_dir / "metrics.json").is_file() and best_path.is_file():
            return _result_from_payload(kind, out_dir, resume, config)

    arrays = load_arrays(data_dir, keys=task.keys, identity_only=not config.augmented_for(kind), manifest=manifest)
    n_all = len(arrays["episode"])
    if n_all < 2:
        raise DatasetError(f"{data_dir}: {n_all} usable samples; training needs at least 2")
    train_idx, val_idx = split_by_episode(arrays["episode"], config.val_fraction, config.seed)
    if train_idx.size < 2:
        raise DatasetError(f"{data_dir}: the training split has {train_idx.size} samples; need at least 2")
    norm = task.normalization(arrays, train_idx)

    prev_threads = torch.get_num_threads()
    prev_det = torch.are_deterministic_algorithms_enabled()
    prev_det_warn = torch.is_deterministic_algorithms_warn_only_enabled()
    if config.num_threads:
        torch.set_num_threads(config.num_threads)
    torch.use_deterministic_algorithms(True)
    try:
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(config.seed)
            return _run(task, config, arrays, train_idx, val_idx, norm, resume, data_dir, out_dir, data_sha,
                        manifest, progress, call_start, init)
    finally:
        torch.use_deterministic_algorithms(prev_det, warn_only=prev_det_warn)
        torch.set_num_threads(prev_threads)


def _run(task: _Task, config: TrainConfig, arrays, train_idx, val_idx, norm, resume, data_dir: Path, out_dir: Path,
         data_sha: str, manifest, progress: bool, call_start: float, init=None) -> TrainResult:
    import torch
    from torch.utils.data import BatchSampler, DataLoader, RandomSampler

    from . import dataset as ds_mod

    kind = task.kind
    model = task.make()
    model.set_normalization(*norm)
    device = _device(config.device)
    model.to(device)
    # fused: one kernel per tensor; unlike the foreach/for-loop versions it gave bit-identical results
    # across processes with 2 CPU threads (docs/learning.md, determinism).
    optimizer = torch.optim.Adam(model.parameters(), lr=config.lr, fused=True)
    dataset = ds_mod.PursuitDataset(arrays)
    train_ds, val_ds = dataset.subset(train_idx), dataset.subset(val_idx)
    n_train, bs = len(train_ds), config.batch_size
    drop_last = n_train % bs == 1  # a batch of one breaks BatchNorm
    n_batches = n_train // bs if drop_last else math.ceil(n_train / bs)
    weights = None
    if config.balance_yaw:
        weights = torch.as_tensor(yaw_balance_weights(np.asarray(arrays["pose"])[train_idx, 2]), dtype=torch.float64)

    history: list[dict] = []
    best_val, best_epoch = math.inf, 0
    start_epoch, start_batch, partial = 0, 0, (0.0, 0)
    if resume is None and init is not None:  # a resumed run continues from its own checkpoint instead
        model.load_state_dict(init.model.state_dict())  # weights and the normalisation they were trained with
    if resume is not None:
        model.load_state_dict(resume["model_state"])
        optimizer.load_state_dict(resume["optimizer_state"])  # follows the parameters' device
        torch.set_rng_state(resume["rng"]["torch"])
        history = [dict(h) for h in resume["history"]]
        best_val = math.inf if resume["best_val_loss"] is None else float(resume["best_val_loss"])
        best_epoch = int(resume["best_epoch"])
        start_epoch, start_batch = int(resume["epoch"]), int(resume.get("batch_in_epoch", 0))
        partial = (float(resume.get("epoch_loss_sum", 0.0)), int(resume.get("epoch_samples", 0)))

    base = {
        "format": CHECKPOINT_FORMAT, "format_version": CHECKPOINT_VERSION, "kind": kind,
        "model": model.config(), "normalization": model.normalization(), "train_config": config.to_dict(),
        "data": {"dir": str(data_dir), "manifest_sha256": data_sha, "manifest_kind": manifest.kind,
                 "n_train": int(n_train), "n_val": int(len(val_ds)),
                 "val_episodes": sorted({int(e) for e in arrays["episode"][val_idx]}),
                 "use_augmented": config.augmented_for(kind)},
        "code_version": cosim.__version__, "torch_version": str(torch.__version__),
        "num_threads": torch.get_num_threads(),
    }

    def payload(epoch: int, batch_in_epoch: int, loss_sum: float, samples: int, with_optimizer: bool = True) -> dict:
        p = dict(base)
        p.update({"epoch": epoch, "batch_in_epoch": batch_in_epoch, "epoch_loss_sum": loss_sum,
                  "epoch_samples": samples, "model_state": model.state_dict(), "history": history,
                  "best_val_loss": None if not math.isfinite(best_val) else best_val, "best_epoch": best_epoch,
                  "rng": {"torch": torch.get_rng_state()}, "saved_unix": time.time()})
        if with_optimizer:
            p["optimizer_state"] = optimizer.state_dict()
        return p

    reporter = _Progress(progress, kind, config.epochs, n_batches)
    stopped = "complete"
    samples_this_call, train_seconds = 0, 0.0
    last_ckpt = time.monotonic()
    budget_s = None if config.max_minutes is None else config.max_minutes * 60.0
    try:
        for epoch in range(start_epoch, config.epochs):
            if budget_s is not None and history and epoch > start_epoch:
                mean_epoch_s = float(np.mean([h["seconds"] for h in history[-3:]]))
                if time.monotonic() - call_start + mean_epoch_s > budget_s:
                    stopped = "time_budget"
                    break
            lr = config.lr_at(epoch)
            for group in optimizer.param_groups:
                group["lr"] = lr
            gen = torch.Generator().manual_seed(config.seed * 1_000_003 + epoch)
            if weights is None:
                batches = list(BatchSampler(RandomSampler(train_ds, generator=gen), bs, drop_last=drop_last))
            else:
                order = torch.multinomial(weights, n_train, replacement=True, generator=gen).tolist()
                batches = [order[i:i + bs] for i in range(0, n_batches * bs, bs)]
            first = start_batch if epoch == start_epoch else 0
            loss_sum, seen = partial if epoch == start_epoch else (0.0, 0)
            loader = DataLoader(train_ds, batch_sampler=batches[first:], collate_fn=ds_mod.collate_batch,
                                num_workers=0)
            model.train()
            reporter.start_epoch(epoch, first)
            t0 = time.monotonic()
            b = first
            for batch in loader:
                batch = _on(batch, device)
                residual = task.residual(model, batch)
                loss = torch.mean(residual ** 2)
                optimizer.zero_grad(set_to_none=True)
                loss.backward()
                optimizer.step()
                n = int(residual.shape[0])
                loss_sum += float(loss.detach()) * n
                seen += n
                samples_this_call += n
                b += 1
                reporter.update(b, loss_sum / seen, lr)
                over_budget = budget_s is not None and time.monotonic() - call_start > budget_s
                if b < len(batches) and (over_budget or time.monotonic() - last_ckpt >= config.checkpoint_minutes * 60):
                    _save(out_dir / CHECKPOINT_NAME, payload(epoch, b, loss_sum, seen))
                    last_ckpt = time.monotonic()
                if _BATCH_HOOK is not None:
                    _BATCH_HOOK(epoch, b)
                if over_budget and b < len(batches):
                    stopped = "time_budget"
                    break
            train_seconds += time.monotonic() - t0
            if stopped == "time_budget":
                break
            val_loss = _val_loss(model, task, val_ds) if len(val_ds) else None
            seconds = time.monotonic() - t0
            history.append({"epoch": epoch + 1, "lr": lr, "train_loss": loss_sum / max(seen, 1), "val_loss": val_loss,
                            "seconds": seconds, "samples_per_s": (seen - partial[1] if epoch == start_epoch else seen)
                            / max(seconds, 1e-9)})
            improved = val_loss is None or val_loss < best_val
            if improved:
                best_val = math.inf if val_loss is None else val_loss
                best_epoch = epoch + 1
            _save(out_dir / CHECKPOINT_NAME, payload(epoch + 1, 0, 0.0, 0))
            last_ckpt = time.monotonic()
            if improved:
                _save(out_dir / BEST_NAME, payload(epoch + 1, 0, 0.0, 0, with_optimizer=False))
            reporter.end_epoch(history[-1])
            _write_curves(out_dir / "curves.png", history, kind, config)
    finally:
        reporter.close()

    epochs_done = len(history)
    metrics = {}
    if (out_dir / BEST_NAME).is_file():
        best_model = load_checkpoint(out_dir / BEST_NAME, kind).model
        eval_ds, split = (val_ds, "val") if len(val_ds) else (train_ds, "train")
        metrics = _metrics(best_model, task, eval_ds, split)
        metrics.update({"kind": kind, "best_epoch": best_epoch, "epochs_done": epochs_done,
                        "best_val_loss": None if not math.isfinite(best_val) else best_val,
                        "n_train": int(n_train), "n_val": int(len(val_ds)), "complete": epochs_done >= config.epochs,
                        "stopped": stopped, "manifest_sha256": data_sha, "history": history,
                        "train_config": config.to_dict()})
        write_json_atomic(out_dir / "metrics.json", metrics)
    if history and not (out_dir / "curves.png").is_file():
        _write_curves(out_dir / "curves.png", history, kind, config)
    return TrainResult(kind=kind, out_dir=out_dir, checkpoint=out_dir / CHECKPOINT_NAME, best=out_dir / BEST_NAME,
                       epochs_done=epochs_done, complete=epochs_done >= config.epochs, stopped=stopped,
                       best_epoch=best_epoch, best_val_loss=None if not math.isfinite(best_val) else best_val,
                       history=history, metrics=metrics,
                       samples_per_s=samples_this_call / train_seconds if train_seconds > 0 else float("nan"),
                       n_train=int(n_train), n_val=int(len(val_ds)))


def _check_resumable(path: Path, payload: dict, kind: str, config: TrainConfig, data_sha: str) -> None:
    if payload.get("kind") != kind:
        raise CheckpointError(f"{path}: holds a {payload.get('kind')} run, not {kind}; choose another out_dir")
    old_sha = payload.get("data", {}).get("manifest_sha256")
    if old_sha != data_sha:
        raise CheckpointError(f"{path}: was trained on other data (manifest sha256 {str(old_sha)[:12]}, now "
                              f"{data_sha[:12]}); choose another out_dir")
    try:
        old = TrainConfig.from_dict(dict(payload["train_config"])).to_dict()
    except (KeyError, UserError) as exc:
        raise CheckpointError(f"{path}: unreadable train_config ({_one_line(exc)})") from None
    new = config.to_dict()
    diff = [f"{k}: {old[k]!r} -> {new[k]!r}" for k in new if k not in RESUMABLE_FIELDS and old.get(k) != new[k]]
    if diff:
        raise CheckpointError(f"{path}: was trained with another config ({'; '.join(diff)}); "
                              "choose another out_dir or the same options")
    if "optimizer_state" not in payload:
        raise CheckpointError(f"{path}: has no optimizer state, cannot resume")


def _result_from_payload(kind: str, out_dir: Path, payload: dict, config: TrainConfig) -> TrainResult:
    import json

    metrics = json.loads((out_dir / "metrics.json").read_text())
    history = [dict(h) for h in payload["history"]]
    data = payload["data"]
    return TrainResult(kind=kind, out_dir=out_dir, checkpoint=out_dir / CHECKPOINT_NAME, best=out_dir / BEST_NAME,
                       epochs_done=len(history), complete=True, stopped="complete",
                       best_epoch=int(payload["best_epoch"]), best_val_loss=payload["best_val_loss"],
                       history=history, metrics=metrics, samples_per_s=float("nan"),
                       n_train=int(data["n_train"]), n_val=int(data["n_val"]))


def _batches(ds, size: int, device=None):
    for start in range(0, len(ds), size):
        batch = ds.__getitems__(list(range(start, min(start + size, len(ds)))))
        yield batch if device is None else _on(batch, device)


def _device(name: str):
    import torch

    if name == "cuda" and not torch.cuda.is_available():
        raise UserError("train: device cuda asked for, but torch sees no GPU (use auto or cpu)")
    return torch.device("cuda" if name in ("auto", "cuda") and torch.cuda.is_available() else "cpu")


def _param_device(model):
    return next(model.parameters()).device


def _on(batch: dict, device) -> dict:
    if device.type == "cpu":
        return batch
    return {k: (v.to(device, non_blocking=True) if hasattr(v, "to") else v) for k, v in batch.items()}


def _val_loss(model, task: _Task, ds) -> float:
    import torch

    model.eval()
    total, n = 0.0, 0
    with torch.inference_mode():
        for batch in _batches(ds, _EVAL_BATCH, _param_device(model)):
            residual = task.residual(model, batch)
            total += float(torch.sum(residual ** 2)) / residual.shape[1]
            n += int(residual.shape[0])
    model.train()
    return total / max(n, 1)


def _metrics(model, task: _Task, ds, split: str) -> dict:
    """Mean absolute errors in physical units on `ds` (all rows and on-trajectory rows only)."""
    import torch

    model.eval()
    preds, targets, identity = [], [], []
    with torch.inference_mode():
        for batch in _batches(ds, _EVAL_BATCH):
            preds.append(model(*task.inputs(batch)).numpy())  # the best model, loaded on the CPU
            targets.append(batch[task.target_key].numpy())
            identity.append(batch["identity"].numpy())
    pred, target, ident = np.concatenate(preds), np.concatenate(targets), np.concatenate(identity)
    err = np.abs(pred - target).astype(np.float64)

    def summary(mask) -> dict:
        if not mask.any():
            return {"n": 0}
        e = err[mask]
        out = {"n": int(mask.sum())}
        if task.kind == "pose":
            yaw = np.abs((pred[mask, 2] - target[mask, 2] + np.pi) % (2 * np.pi) - np.pi)
            out.update({"mae_x_m": float(e[:, 0].mean()), "mae_y_m": float(e[:, 1].mean()),
                        "mae_yaw_deg": float(np.degrees(yaw).mean()),
                        "rmse_x_m": float(np.sqrt((e[:, 0] ** 2).mean())),
                        "rmse_y_m": float(np.sqrt((e[:, 1] ** 2).mean())),
                        "rmse_yaw_deg": float(np.degrees(np.sqrt((yaw ** 2).mean())))})
        else:
            out.update({"mae_throttle": float(e[:, 0].mean()), "mae_steer": float(e[:, 1].mean()),
                        "rmse_throttle": float(np.sqrt((e[:, 0] ** 2).mean())),
                        "rmse_steer": float(np.sqrt((e[:, 1] ** 2).mean()))})
        return out

    result = {"split": split, **summary(np.ones(len(err), dtype=bool))}
    result["on_trajectory"] = summary(ident)
    return result


def _write_curves(path: Path, history: list, kind: str, config: TrainConfig) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 4.0), dpi=100)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    epochs = [h["epoch"] for h in history]
    ax.plot(epochs, [max(h["train_loss"], 1e-12) for h in history], marker=".", label="train")
    val = [(h["epoch"], h["val_loss"]) for h in history if h["val_loss"] is not None]
    if val:
        ax.plot([e for e, _ in val], [max(v, 1e-12) for _, v in val], marker=".", label="validation")
    for m in config.lr_milestones_epochs:
        if m < max(epochs, default=0):
            ax.axvline(m + 0.5, color="0.7", linestyle=":", linewidth=1)
    ax.set_yscale("log")
    from matplotlib.ticker import MaxNLocator

    ax.xaxis.set_major_locator(MaxNLocator(integer=True))  # epochs are whole numbers
    ax.set_xlabel("epoch")
    ax.set_ylabel("MSE (standardised targets)")
    name = f"PoseCNN ({config.backbone})" if kind == "pose" else "ControlMLP"
    ax.set_title(f"{name}: loss per epoch")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    atomic_write_bytes(path, buf.getvalue())


# ----------------------------------------------------------------------------------------- progress


class _Progress:
    """A tqdm bar on a terminal; otherwise a line on stderr every few seconds (epoch, batch, loss, ETA)."""

    def __init__(self, enabled: bool, kind: str, epochs: int, n_batches: int, stream=None):
        self.enabled = enabled
        self.kind, self.epochs, self.n_batches = kind, epochs, max(n_batches, 1)
        self.stream = stream or sys.stderr
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.bar = None
        self.t_start = time.monotonic()
        self.batches_done = 0
        self.last_line = 0.0
        self.epoch = 0
        self.batch = 0

    def start_epoch(self, epoch: int, first_batch: int) -> None:
        self.epoch, self.batch = epoch, first_batch
        if not self.enabled:
            return
        if self.tty:
            from tqdm import tqdm

            if self.bar is not None:
                self.bar.close()
            self.bar = tqdm(total=self.n_batches, initial=first_batch, desc=f"{self.kind} {epoch + 1}/{self.epochs}",
                            unit="batch", file=self.stream, leave=False, dynamic_ncols=True)

    def update(self, batch: int, loss: float, lr: float) -> None:
        self.batches_done += batch - self.batch
        self.batch = batch
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.update(1)
            self.bar.set_postfix(loss=f"{loss:.4g}", lr=f"{lr:.0e}", refresh=False)
            return
        now = time.monotonic()
        if now - self.last_line >= _PROGRESS_LINE_S:
            self.last_line = now
            print(f"train {self.kind}: epoch {self.epoch + 1}/{self.epochs} batch {batch}/{self.n_batches} "
                  f"loss {loss:.4g} lr {lr:.0e} ETA {self._eta()}", file=self.stream, flush=True)

    def end_epoch(self, h: dict) -> None:
        if not self.enabled:
            return
        val = "n/a" if h["val_loss"] is None else f"{h['val_loss']:.4g}"
        line = (f"train {self.kind}: epoch {h['epoch']}/{self.epochs} train {h['train_loss']:.4g} val {val} "
                f"({h['seconds']:.1f} s, {h['samples_per_s']:.0f} samples/s) ETA {self._eta()}")
        if self.bar is not None:
            self.bar.write(line, file=self.stream)
        else:
            print(line, file=self.stream, flush=True)

    def _eta(self) -> str:
        elapsed = time.monotonic() - self.t_start
        if self.batches_done == 0:
            return "?"
        remaining = (self.n_batches - self.batch) + (self.epochs - self.epoch - 1) * self.n_batches
        s = int(round(elapsed / self.batches_done * max(remaining, 0)))
        return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def _one_line(exc: BaseException, limit: int = 160) -> str:
    text = " ".join(str(exc).split())
    if "WeightsUnpickler error:" in text:  # torch's long weights_only message: keep the cause
        text = text.split("WeightsUnpickler error:", 1)[1].split(". Please use", 1)[0].strip()
    return text if len(text) <= limit else text[: limit - 3] + "..."
