"""`cosim augment DATA --out AUG --method warp|rerender`: collected frames → 128×128 training views.

One augmented shard per collected episode, written atomically, so a killed run resumes where it
stopped (finished shards are kept when the configuration is the same). The manifest, written last,
records the method, the sampling, the source manifest's sha256 and the depth source.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import sys
import time
from pathlib import Path
from typing import Optional

import numpy as np

from cosim.errors import UserError

METHODS = ("warp", "rerender", "none", "three_camera")


def _camera(manifest) -> "object":
    return _camera_from(manifest.extra.get("camera") or {})


def _camera_from(camera_dict: dict):
    from cosim.scenario import CameraConfig

    cam = dict(camera_dict)
    if "views" in cam:
        cam["views"] = tuple(cam["views"])
    return CameraConfig(**cam)


def augment_dataset(data_dir, out_dir, method: str = "warp", config=None, seed: int = 0,
                    progress: bool = True, workers: int = 1, depth_source: str = "stored") -> dict:
    """Write AUG/shards/ep-XXXXX-<settings>.npz (learning.dataset's augmented format) and AUG/manifest.json.

    One shard per collected episode, `workers` processes in parallel; finished shards are kept.
    depth_source (the warp's depth): 'stored' (the collected depth_png), 'sgbm' (SGBM on the stored
    stereo pair), 'ground_truth' (the renderer's, also when the collection stored SGBM beside it)."""
    from .augment import AugmentConfig
    from .dataset import Manifest, manifest_sha256, read_manifest, write_manifest

    if method not in METHODS:
        raise UserError(f"--method: expected one of {', '.join(METHODS)}, got {method!r}")
    if workers < 1:
        raise UserError(f"--workers must be >= 1, got {workers}")
    data_dir, out_dir = Path(data_dir), Path(out_dir)
    source = read_manifest(data_dir)
    if source.kind != "cosim-collected":
        raise UserError(f"{data_dir}: not a collected dataset (manifest kind {source.kind!r}); run cosim collect")
    cfg = config or AugmentConfig()
    stored = source.extra.get("depth_source", "ground_truth")
    if depth_source not in ("stored", "sgbm", "ground_truth"):
        raise UserError(f"--depth-source: expected stored, sgbm or ground_truth, got {depth_source!r}")
    effective = stored if depth_source == "stored" else depth_source
    augment = dataclasses.asdict(cfg)
    if not cfg.edge_views:  # keeps the keys (and so the finished shards) of runs before edge views
        for name in ("edge_views", "edge_bearing_deg", "edge_max_yaw_rad"):
            augment.pop(name)
    settings = {"method": method, "seed": seed, "augment": augment,
                "source_manifest_sha256": manifest_sha256(data_dir)}
    if effective != stored:  # the default keeps the keys (and so the finished shards) of earlier runs
        settings["depth_source"] = effective
    key = hashlib.sha1(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:12]
    from cosim.outputs import open_folder

    open_folder(out_dir, "augment")  # new, empty or an earlier augment output (cosim.outputs)
    (out_dir / "shards").mkdir(parents=True, exist_ok=True)
    by_id = {int(e["id"]): e for e in source.episodes}
    jobs = []
    for shard_info in source.shards:
        ep_id = int(shard_info["episodes"][0])
        target = out_dir / "shards" / f"ep-{ep_id:05d}-{key}.npz"
        jobs.append((str(data_dir / shard_info["path"]), str(target), by_id[ep_id], ep_id, method, cfg, seed,
                     source.extra.get("camera") or {}, "stored" if effective == stored else effective))
    todo = [j for j in jobs if not Path(j[1]).is_file()]
    t0 = time.monotonic()
    views_done = 0
    if todo:
        for done, n in enumerate(map_shard_jobs(_augment_shard, todo, workers), 1):
            views_done += n
            if progress:
                elapsed = time.monotonic() - t0
                left = elapsed / done * (len(todo) - done)
                print(f"cosim augment: {done}/{len(todo)} episodes, {views_done} views, "
                      f"{views_done / max(elapsed, 1e-9):.0f} views/s, about {left / 60:.1f} min left",
                      file=sys.stderr, flush=True)
    manifest = Manifest(kind="cosim-augmented")
    import zipfile

    for _src, target, ep, ep_id, *_ in jobs:
        with zipfile.ZipFile(target) as zf:
            n = int(np.load(zf.open("frame.npy")).shape[0])
        manifest.add_shard(str(Path(target).relative_to(out_dir)), n, [ep_id])
        manifest.add_episode(ep_id, ep["scenario"], ep["network"], int(ep["seed"]), int(ep["frames"]))
    manifest.extra.update(settings, depth_source=effective,
                          label_source=source.extra.get("label_source", ""), source=str(data_dir.resolve()))
    write_manifest(out_dir, manifest)
    wall = time.monotonic() - t0
    return {"out": str(out_dir), "method": method, "views": manifest.n, "episodes": len(manifest.episodes),
            "views_per_s_this_run": round(views_done / wall, 1) if views_done and wall > 0 else None}


def map_shard_jobs(func, jobs, workers: int):
    """func(*job) for each job, in order: here, or in `workers` forked processes (one renderer each)."""
    if workers == 1 or len(jobs) <= 1:
        return (func(*job) for job in jobs)
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    pool = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("fork"))
    return pool.map(_call_job, [(func, job) for job in jobs])


def _call_job(func_job):
    func, job = func_job
    return func(*job)


def _augment_shard(source_path: str, target: str, ep: dict, ep_id: int, method: str, cfg, seed: int,
                   camera_dict: dict, depth_source: str = "stored") -> int:
    """Augment one collected episode into one shard (written atomically); returns its view count."""
    from cosim.render.camera import camera_rig, crop_resize

    from .augment import relabel, rerender, sample_offsets, warp
    from .collect import read_frames
    from .dataset import read_shard, write_shard

    camera = _camera_from(camera_dict)
    main = camera_rig(camera)["main"]
    crop, size = camera.policy_crop_px, (camera.policy_width_px, camera.policy_height_px)
    shard = read_shard(source_path)
    session = None
    if method == "rerender":
        from cosim.networks import resolve_network
        from cosim.render.session import RenderSession

        session = RenderSession(resolve_network(ep["network"]).path, camera, int(ep["seed"]))
    images, poses, speeds, controls, identity, frames = [], [], [], [], [], []
    try:
        for i in range(len(shard["frame"])):
            rng = np.random.default_rng([seed, ep_id, int(shard["frame"][i])])
            pose, speed = shard["pose"][i].astype(float), shard["speeds"][i]
            if method == "three_camera":  # Bojarski et al.: the rig's side cameras, labels moved with them
                lat = float(camera.rig_lateral_m)
                offsets = np.array([[0.0, lat, 0.0], [0.0, -lat, 0.0], [0.0, 0.0, 0.0]])
            else:
                offsets = sample_offsets(rng, float(speed[0]), cfg, pose) if method != "none" else np.zeros((1, 3))
            f = read_frames(shard, i)
            if method == "warp" and depth_source != "stored":
                f["depth"] = _depth_of(f, depth_source, main.intrinsics.fx, camera.stereo_baseline_m, source_path)
            if method == "three_camera":
                views = np.stack([shard["rig_left"][i], shard["rig_right"][i],
                                  crop_resize(f["main"], *crop, size_px=size)])
            elif method == "warp":
                views = warp(f["main"], f["depth"], main.intrinsics, main.mount, offsets, out_size=size,
                             crop=crop).images
            elif method == "rerender":
                views = rerender(session, f["world"], offsets, camera="main")  # the look of warp and none
            else:
                views = crop_resize(f["main"], *crop, size_px=size)[None]
            images.append(views)
            poses.append(relabel(np.repeat(pose[None], len(offsets), 0), offsets))
            speeds.append(np.repeat(speed[None], len(offsets), 0))
            controls.append(np.repeat(shard["control"][i][None], len(offsets), 0))
            identity.append(np.all(offsets == 0.0, axis=1))
            frames.append(np.full(len(offsets), int(shard["frame"][i]), np.int32))
    finally:
        if session is not None:
            session.close()
    n = sum(len(p) for p in poses)
    write_shard(Path(target), image=np.concatenate(images).astype(np.uint8),
                pose=np.concatenate(poses).astype(np.float32), speeds=np.concatenate(speeds).astype(np.float32),
                control=np.concatenate(controls).astype(np.float32), episode=np.full(n, ep_id, np.int32),
                frame=np.concatenate(frames), identity=np.concatenate(identity))
    return n


def _depth_of(frame: dict, source: str, fx_px: float, baseline_m: float, shard_path: str):
    """The warp's depth when it is not the stored one: SGBM of the stored pair, or the stored GT."""
    if source == "sgbm":
        from cosim.render.stereo import sgbm_depth

        return sgbm_depth(frame["main"], frame["stereo_right"], fx_px, baseline_m)
    if "depth_gt" in frame:
        return frame["depth_gt"]
    raise UserError(f"{shard_path}: --depth-source ground_truth, but this dataset stored SGBM depth only")


def eval_augment(data_dir, frames: int = 6, seed: int = 0, figure: Optional[str] = None, episode: int = 0) -> dict:
    """PSNR/SSIM of warp vs rerender on `frames` moments of one collected episode (its network and
    seed give the scene to re-render); learning.eval_augment does the scoring."""
    from cosim.networks import resolve_network
    from cosim.render.session import RenderSession

    from . import eval_augment as ev
    from .collect import read_frames
    from .dataset import read_manifest, read_shard

    data_dir = Path(data_dir)
    source = read_manifest(data_dir)
    if not 0 <= episode < len(source.shards):
        raise UserError(f"--episode: {episode} is not in [0, {len(source.shards)})")
    camera = _camera(source)
    by_id = {int(e["id"]): e for e in source.episodes}
    shard_info = source.shards[episode]
    ep = by_id[int(shard_info["episodes"][0])]
    shard = read_shard(data_dir / shard_info["path"])
    n = len(shard["frame"])
    if n == 0:
        raise UserError(f"{data_dir}: episode {episode} has no frames")
    picks = np.unique(np.linspace(0, n - 1, min(n, frames)).round().astype(int))
    decoded = [read_frames(shard, int(i)) for i in picks]
    with RenderSession(resolve_network(ep["network"]).path, camera, int(ep["seed"])) as session:
        samples = [(f["world"], f["main"], f["depth"]) for f in decoded]
        result = ev.evaluate(samples, session=session)
        if figure:
            world, rgb, depth = samples[len(samples) // 2]
            ev.save_figure(figure, session, world, rgb, depth)
    result.update(frames=len(samples), network=ep["network"], seed=ep["seed"], episode=episode)
    return result
