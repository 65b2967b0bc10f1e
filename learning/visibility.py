"""Is the target in the policy image at all? A head on a frozen PoseCNN's features (not in the paper).

The PoseCNN was only ever shown the target, so where the target has left the crop (U-turns, a target
beside or behind the ego) it still returns a confident pose: a phantom, which the pose track
(learning/pose_track.py) cannot tell from the target when it lies near a prediction. This module
teaches "not visible" without changing the PoseCNN:

    cosim visibility data COLLECTED --out VIS [--every 2] [--workers 2]
        each sampled frame twice: as collected (visible, when the target's centre is inside the crop's
        half-angle) and re-rendered without the target (not visible); one shard per episode, atomic,
        resumable
    cosim visibility train VIS [VIS ...] --pose POSE.pt --out DIR
        the PoseCNN's pooled features (frozen) -> standardised -> Linear(1), binary cross-entropy,
        full-batch Adam, deterministic for a seed; episodes held out for the reported accuracy;
        DIR/best.pt (a `visibility` checkpoint tied to the PoseCNN by its sha256) and DIR/metrics.json

In the loop (`controller.policy.visibility`), a PoseCNN pose whose p(visible) is below
`track_min_visibility` is no measurement: the track coasts on its prediction.
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
import time
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from cosim.errors import UserError
from cosim.render.scene import file_sha256  # numpy only: no GL at import

KIND = "cosim-visibility"


# ------------------------------------------------------------------------------------------- data


def make_visibility_data(data_dir, out_dir, every: int = 2, workers: int = 1, progress: bool = True) -> dict:
    """VIS/shards/ep-XXXXX-<key>.npz (image, visible, speeds, episode, frame) and VIS/manifest.json."""
    from cosim.outputs import open_folder

    from .dataset import Manifest, manifest_sha256, read_manifest, write_manifest

    if every < 1:
        raise UserError(f"--every must be >= 1, got {every}")
    if workers < 1:
        raise UserError(f"--workers must be >= 1, got {workers}")
    data_dir, out_dir = Path(data_dir), Path(out_dir)
    source = read_manifest(data_dir)
    if source.kind != "cosim-collected":
        raise UserError(f"{data_dir}: not a collected dataset (manifest kind {source.kind!r}); run cosim collect")
    settings = {"every": int(every), "source_manifest_sha256": manifest_sha256(data_dir)}
    key = hashlib.sha1(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:12]
    open_folder(out_dir, "visibility")
    (out_dir / "shards").mkdir(parents=True, exist_ok=True)
    by_id = {int(e["id"]): e for e in source.episodes}
    camera = source.extra.get("camera") or {}
    jobs = []
    for shard_info in source.shards:
        ep_id = int(shard_info["episodes"][0])
        target = out_dir / "shards" / f"ep-{ep_id:05d}-{key}.npz"
        jobs.append((str(data_dir / shard_info["path"]), str(target), by_id[ep_id], ep_id, int(every), camera))
    todo = [j for j in jobs if not Path(j[1]).is_file()]
    t0, done_images = time.monotonic(), 0
    if todo:
        from .pipeline import map_shard_jobs

        for done, n in enumerate(map_shard_jobs(_visibility_shard, todo, workers), 1):
            done_images += n
            if progress:
                elapsed = time.monotonic() - t0
                print(f"cosim visibility data: {done}/{len(todo)} episodes, {done_images} images, "
                      f"about {elapsed / done * (len(todo) - done) / 60:.1f} min left", file=sys.stderr, flush=True)
    manifest = Manifest(kind=KIND)
    from .dataset import read_shard

    for _src, target, ep, ep_id, *_ in jobs:
        n = len(read_shard(target, ["visible"])["visible"])
        manifest.add_shard(str(Path(target).relative_to(out_dir)), n, [ep_id])
        manifest.add_episode(ep_id, ep["scenario"], ep["network"], int(ep["seed"]), int(ep["frames"]))
    manifest.extra.update(settings, camera=camera, source=str(data_dir.resolve()))
    write_manifest(out_dir, manifest)
    return {"out": str(out_dir), "images": manifest.n, "episodes": len(manifest.episodes)}


def _visibility_shard(source_path: str, target: str, ep: dict, ep_id: int, every: int, camera_dict: dict) -> int:
    """One collected episode -> one shard: per sampled frame the frame itself (visible when its target's
    centre is inside the crop) and the frame re-rendered without the target (not visible)."""
    from dataclasses import replace

    from cosim.networks import resolve_network
    from cosim.render.camera import crop_resize
    from cosim.render.session import RenderSession

    from .collect import read_frames
    from .dataset import read_shard, write_shard
    from .pipeline import _camera_from

    camera = _camera_from(camera_dict)
    crop, size = camera.policy_crop_px, (camera.policy_width_px, camera.policy_height_px)
    half_angle = math.radians(crop_half_angle_deg(camera))
    shard = read_shard(source_path)
    images, visible, speeds, frames = [], [], [], []
    with RenderSession(resolve_network(ep["network"]).path, camera, int(ep["seed"])) as session:
        for i in range(0, len(shard["frame"]), every):
            f = read_frames(shard, i)
            x, y = float(shard["pose"][i][0]), float(shard["pose"][i][1])
            if x > 0.0 and abs(math.atan2(y, x)) <= half_angle:  # beyond it the frame is neither
                images.append(crop_resize(f["main"], *crop, size_px=size))
                visible.append(1)
                speeds.append(shard["speeds"][i])
                frames.append(int(shard["frame"][i]))
            hidden = session.render(replace(f["world"], target=None), "main")
            images.append(crop_resize(hidden.rgb, *crop, size_px=size))
            visible.append(0)
            speeds.append(shard["speeds"][i])
            frames.append(int(shard["frame"][i]))
    n = len(visible)
    write_shard(Path(target), image=np.stack(images).astype(np.uint8), visible=np.asarray(visible, np.uint8),
                speeds=np.stack(speeds).astype(np.float32), episode=np.full(n, ep_id, np.int32),
                frame=np.asarray(frames, np.int32))
    return n


def crop_half_angle_deg(camera) -> float:
    """Half the horizontal angle the policy crop spans (47° for 600 of 1200 px at 130°)."""
    from cosim.render.camera import camera_rig

    intr = camera_rig(camera)["main"].intrinsics
    w, _h = camera.policy_crop_px  # centred in the main image
    x0 = (intr.width_px - w) / 2.0
    left, right = (x0 - intr.cx) / intr.fx, (x0 + w - intr.cx) / intr.fx
    return math.degrees(max(abs(math.atan(left)), abs(math.atan(right))))


# ------------------------------------------------------------------------------------------ train


def train_visibility(data_dirs: Sequence, pose_checkpoint, out_dir, steps: int = 300, lr: float = 1e-2,
                     weight_decay: float = 1e-3, val_fraction: float = 0.1, seed: int = 0,
                     progress: bool = True) -> dict:
    """Fit the VisibilityHead on the frozen PoseCNN's features; write OUT/best.pt and OUT/metrics.json."""
    import torch

    from cosim.outputs import open_folder

    from .dataset import read_manifest, read_shard, split_by_episode, write_json_atomic
    from .models import VisibilityHead
    from .train import CHECKPOINT_FORMAT, CHECKPOINT_VERSION, _save, load_checkpoint, resolve_checkpoint_path

    if steps < 1:
        raise UserError(f"--steps must be >= 1, got {steps}")
    if not lr > 0.0:
        raise UserError(f"--lr must be > 0, got {lr}")
    if not data_dirs:
        raise UserError("give at least one visibility dataset (cosim visibility data)")
    pose_path = resolve_checkpoint_path(pose_checkpoint)
    pose = load_checkpoint(pose_path, "pose").model
    images, labels, episodes = [], [], []
    for k, d in enumerate(data_dirs):
        d = Path(d)
        m = read_manifest(d)
        if m.kind != KIND:
            raise UserError(f"{d}: not a visibility dataset (manifest kind {m.kind!r}); run cosim visibility data")
        for sh in m.shards:
            arr = read_shard(d / sh["path"], ["image", "visible", "episode"])
            images.append(arr["image"])
            labels.append(arr["visible"])
            episodes.append(arr["episode"].astype(np.int64) + 100000 * k)  # datasets' ids apart
    images_np, labels_np, ep_np = np.concatenate(images), np.concatenate(labels), np.concatenate(episodes)
    if labels_np.min() == labels_np.max():
        raise UserError("the visibility data hold one class only")
    out_dir = Path(out_dir)
    open_folder(out_dir, "visibility-train")
    torch.manual_seed(seed)
    t0 = time.monotonic()
    with torch.inference_mode():
        feats = torch.cat([pose.pooled_features(torch.from_numpy(images_np[i:i + 256]))
                           for i in range(0, len(images_np), 256)])
    if progress:
        print(f"cosim visibility train: features of {len(feats)} images in {time.monotonic() - t0:.0f} s",
              file=sys.stderr, flush=True)
    train_idx, val_idx = split_by_episode(ep_np, val_fraction, seed)
    y = torch.from_numpy(labels_np.astype(np.float32))
    head = VisibilityHead(pose_sha256=file_sha256(pose_path), n_features=int(feats.shape[1]))
    ft = feats[train_idx]
    head.feature_norm.set(ft.mean(0), ft.std(0))
    gen = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        head.linear.weight.copy_(torch.randn(head.linear.weight.shape, generator=gen) * 0.01)
        head.linear.bias.zero_()
    opt = torch.optim.Adam(head.parameters(), lr=lr, weight_decay=weight_decay)
    for step in range(steps):
        opt.zero_grad()
        loss = torch.nn.functional.binary_cross_entropy_with_logits(head(ft), y[train_idx])
        loss.backward()
        opt.step()
        if progress and (step + 1) % 100 == 0:
            print(f"cosim visibility train: step {step + 1}/{steps}, loss {float(loss.detach()):.4f}", file=sys.stderr, flush=True)
    head.eval()
    metrics = {"images": int(len(y)), "visible": int(labels_np.sum()), "train_images": int(len(train_idx)),
               "val_images": int(len(val_idx)), "train_loss": float(loss.detach()), "steps": int(steps), "lr": lr,
               "weight_decay": weight_decay, "seed": int(seed), "pose": str(pose_path),
               "pose_sha256": head.pose_sha256, "data": [str(Path(d)) for d in data_dirs]}
    with torch.inference_mode():
        for name, idx in (("train", train_idx), ("val", val_idx)):
            if len(idx):
                p = torch.sigmoid(head(feats[idx])).numpy()
                t = labels_np[idx].astype(bool)
                metrics[f"{name}_accuracy"] = float(((p >= 0.5) == t).mean())
                metrics[f"{name}_missed_visible"] = float((p[t] < 0.5).mean()) if t.any() else None
                metrics[f"{name}_false_visible"] = float((p[~t] >= 0.5).mean()) if (~t).any() else None
    payload = {"format": CHECKPOINT_FORMAT, "format_version": CHECKPOINT_VERSION, "kind": "visibility",
               "model": head.config(), "model_state": head.state_dict(), "metrics": metrics}
    _save(out_dir / "best.pt", payload)
    write_json_atomic(out_dir / "metrics.json", metrics)
    return {"out": str(out_dir), **{k: metrics[k] for k in metrics if k.endswith("accuracy")}}


def load_visibility(path, pose_checkpoint):
    """The VisibilityHead at `path`, checked to belong to the PoseCNN at `pose_checkpoint`."""
    from .train import CheckpointError, load_checkpoint, resolve_checkpoint_path

    ckpt = load_checkpoint(path, "visibility")
    pose_path = resolve_checkpoint_path(pose_checkpoint)
    if ckpt.model.pose_sha256 != file_sha256(pose_path):
        raise CheckpointError(f"{ckpt.path}: was trained on another PoseCNN's features than {pose_path} "
                              f"(sha256 {ckpt.model.pose_sha256[:12]}…); retrain it: cosim visibility train")
    return ckpt.model
