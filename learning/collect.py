"""`cosim collect SUITE --out DATA`: MPC-labelled driving data on the batch machinery.

Each episode of the suite runs with the collection cameras and (when the driver is not the MPC) an
MPC expert beside the driver; `cosim.runner.run` writes the episode folder atomically with a
`dataset.npz` shard in it, so parallel workers, resume after kill -9 and failure isolation come
from `cosim batch`. The dataset folder is the batch folder plus `manifest.json` (written last,
atomically) that lists the shards.

A shard holds, per recorded control step (every `output.dataset_every_frames` frames):
- `main_png`: the main camera's full 1200×352 RGB frame, PNG (lossless);
- `depth_png`: its metric z-depth as 16-bit PNG in centimetres (0 = no hit): ground truth, or SGBM
  stereo on the main/stereo_right pair with `output.dataset_depth_source: sgbm` (`--depth-source sgbm`;
  0 = no match), the ground truth then kept beside as `depth_gt_png`;
- `stereo_right_png`: the stereo right camera's RGB frame, PNG;
- `rig_left` / `rig_right`: the three-camera rig's ±rig_lateral_m side views as 128×128 policy crops;
- `world_json`: the full world snapshot (every vehicle's pose, size, colour; lights), JSON;
- `speeds` (v_target, v_ego), `pose` = T_ref^ego (x, y, yaw of the target in the ego frame),
  `control` = the expert's (throttle, steer), `applied` = the driver's, `frame`, `ego` (world x, y, yaw).
  With `perception.type: lidar` (`--label-source lidar`) the expert MPC drives on the LiDAR detector's
  track and `pose` is that track's estimate; frames where it had none are not recorded.
PNG streams are stored as one uint8 buffer plus offsets (`<name>` and `<name>_offsets`).
"""

from __future__ import annotations

import json
import sys
from dataclasses import replace
from pathlib import Path
from typing import Optional

import numpy as np

from cosim.errors import UserError
from cosim.world import VehicleState, WorldSnapshot

COLLECT_VIEWS = ("main", "stereo_right", "left", "right")
SHARD_NAME = "dataset.npz"
PNG_KEYS = ("main_png", "depth_png", "stereo_right_png")


# ------------------------------------------------------------------------------------- recording

class DatasetRecorder:
    """A frame hook for `run_episode`: encodes what the cameras saw; `write` adds the labels."""

    def __init__(self, scenario):
        self.scenario = scenario
        self.every = max(1, int(scenario.output.dataset_every_frames))
        self.frames: list[int] = []
        self.streams: dict[str, list[bytes]] = {k: [] for k in PNG_KEYS}
        self.rig: dict[str, list[np.ndarray]] = {"rig_left": [], "rig_right": []}
        self.worlds: list[str] = []
        cam = scenario.sensors.camera
        self.crop = cam.policy_crop_px
        self.policy_size = (cam.policy_width_px, cam.policy_height_px)
        self.depth_source = scenario.output.dataset_depth_source
        if self.depth_source == "sgbm":
            self.streams["depth_gt_png"] = []
            from cosim.render.camera import camera_rig

            self.fx, self.baseline = camera_rig(cam)["main"].intrinsics.fx, cam.stereo_baseline_m
        self.label_source = "lidar" if scenario.perception.type == "lidar" else "world"

    def __call__(self, world: WorldSnapshot, data) -> None:
        import cv2

        from cosim.render.camera import crop_resize

        if world.frame % self.every:
            return
        for view in ("main", "stereo_right"):
            if view not in data:
                raise UserError(f"collect: the camera view {view!r} is not rendered (sensors.camera.views)")
        self.frames.append(world.frame)
        self.streams["main_png"].append(_png(cv2, data["main"][..., ::-1]))
        depth = data["main_depth"]
        if self.depth_source == "sgbm":
            from cosim.render.stereo import sgbm_depth

            self.streams["depth_gt_png"].append(_png(cv2, _depth_cm(depth)))
            depth = sgbm_depth(data["main"], data["stereo_right"], self.fx, self.baseline)
        self.streams["depth_png"].append(_png(cv2, _depth_cm(depth)))
        self.streams["stereo_right_png"].append(_png(cv2, data["stereo_right"][..., ::-1]))
        for view, key in (("left", "rig_left"), ("right", "rig_right")):
            self.rig[key].append(crop_resize(data[view], *self.crop, size_px=self.policy_size) if view in data
                                 else np.zeros((self.policy_size[1], self.policy_size[0], 3), np.uint8))
        self.worlds.append(json.dumps(world_to_dict(world), separators=(",", ":")))

    def arrays(self, log: dict) -> dict[str, np.ndarray]:
        """The shard's arrays: the encoded frames joined with the per-step log by frame number."""
        frames = np.asarray(self.frames, dtype=np.int32)
        row_of = {int(f): i for i, f in enumerate(np.asarray(log["frame"]))}
        keep = [k for k, f in enumerate(frames) if int(f) in row_of]  # the last hooked frame may be unlogged
        if self.label_source == "lidar":  # frames without a LiDAR estimate have no pose label
            est = np.asarray(log["lidar_est_x"], float)
            keep = [k for k in keep if np.isfinite(est[row_of[int(frames[k])]])]
        rows = np.array([row_of[int(frames[k])] for k in keep], dtype=np.int64)
        out: dict[str, np.ndarray] = {"frame": frames[keep]}
        for key, blobs in self.streams.items():
            out[key], out[f"{key}_offsets"] = _pack([blobs[k] for k in keep])
        for key, images in self.rig.items():
            out[key] = np.stack([images[k] for k in keep]) if keep else np.zeros((0, 128, 128, 3), np.uint8)
        world_blobs = [self.worlds[k].encode() for k in keep]
        out["world_json"], out["world_json_offsets"] = _pack(world_blobs)
        ex, ey, eyaw = (np.asarray(log[k], float)[rows] for k in ("ego_x", "ego_y", "ego_yaw"))
        pose_keys = (("lidar_est_x", "lidar_est_y", "lidar_est_yaw") if self.label_source == "lidar"
                     else ("target_x", "target_y", "target_yaw"))
        tx, ty, tyaw = (np.asarray(log[k], float)[rows] for k in pose_keys)
        out["pose"] = np.stack(target_in_ego(ex, ey, eyaw, tx, ty, tyaw), axis=1).astype(np.float32)
        out["ego"] = np.stack([ex, ey, eyaw], axis=1)
        if self.label_source == "lidar":
            out["pose_gt"] = np.stack(target_in_ego(ex, ey, eyaw, *(np.asarray(log[k], float)[rows] for k in (
                "target_x", "target_y", "target_yaw"))), axis=1).astype(np.float32)  # for evaluation only
        out["speeds"] = np.stack([np.asarray(log["target_v"], float)[rows],
                                  np.asarray(log["ego_v"], float)[rows]], axis=1).astype(np.float32)
        out["control"] = np.stack([np.asarray(log["label_throttle"], float)[rows],
                                   np.asarray(log["label_steer"], float)[rows]], axis=1).astype(np.float32)
        out["applied"] = np.stack([np.asarray(log["throttle"], float)[rows],
                                   np.asarray(log["steer"], float)[rows]], axis=1).astype(np.float32)
        return out

    def write(self, path: Path, log: dict) -> int:
        from .dataset import write_shard

        arrays = self.arrays(log)
        write_shard(path, **arrays)
        return int(len(arrays["frame"]))


def _png(cv2, image: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", np.ascontiguousarray(image), [cv2.IMWRITE_PNG_COMPRESSION, 3])
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def _depth_cm(depth: np.ndarray) -> np.ndarray:
    """Metric z-depth as uint16 centimetres, 0 where not finite (sky, or no stereo match)."""
    return np.where(np.isfinite(depth), np.clip(np.round(depth * 100.0), 0, 65535), 0).astype(np.uint16)


def _pack(blobs: list[bytes]) -> tuple[np.ndarray, np.ndarray]:
    offsets = np.zeros(len(blobs) + 1, dtype=np.int64)
    offsets[1:] = np.cumsum([len(b) for b in blobs]) if blobs else []
    return np.frombuffer(b"".join(blobs), dtype=np.uint8).copy(), offsets


def unpack(buffer: np.ndarray, offsets: np.ndarray, i: int) -> bytes:
    return buffer[int(offsets[i]):int(offsets[i + 1])].tobytes()


def target_in_ego(ex, ey, eyaw, tx, ty, tyaw):
    """T_ref^ego: the target's (x, y, yaw) in the ego frame (x forward, y left), yaw wrapped."""
    c, s = np.cos(eyaw), np.sin(eyaw)
    dx, dy = tx - ex, ty - ey
    yaw = np.arctan2(np.sin(tyaw - eyaw), np.cos(tyaw - eyaw))
    return c * dx + s * dy, -s * dx + c * dy, yaw


# ----------------------------------------------------------------------------- world (de)serialising

_VEHICLE_KEYS = ("id", "x", "y", "yaw", "v", "length_m", "width_m", "height_m", "role", "accel_mps2", "lane_id",
                 "color", "braking")


def world_to_dict(world: WorldSnapshot) -> dict:
    def vehicle(v: Optional[VehicleState]):
        return None if v is None else {k: (list(getattr(v, k)) if k == "color" else getattr(v, k))
                                       for k in _VEHICLE_KEYS}

    return {"frame": world.frame, "time_s": world.time_s, "ego": vehicle(world.ego), "target": vehicle(world.target),
            "others": [vehicle(v) for v in world.others], "tls_states": dict(world.tls_states)}


def world_from_dict(d: dict) -> WorldSnapshot:
    def vehicle(v):
        return None if v is None else VehicleState(**{**v, "color": tuple(v["color"])})

    return WorldSnapshot(frame=d["frame"], time_s=d["time_s"], ego=vehicle(d["ego"]), target=vehicle(d["target"]),
                         others=tuple(vehicle(v) for v in d["others"]), tls_states=d["tls_states"])


def read_frames(shard: dict, i: int) -> dict:
    """Decode frame i of a loaded shard: main RGB, metric depth (inf: no hit), stereo right, world."""
    import cv2

    main = cv2.imdecode(np.frombuffer(unpack(shard["main_png"], shard["main_png_offsets"], i), np.uint8),
                        cv2.IMREAD_COLOR)[..., ::-1]
    cm = cv2.imdecode(np.frombuffer(unpack(shard["depth_png"], shard["depth_png_offsets"], i), np.uint8),
                      cv2.IMREAD_UNCHANGED)
    depth = np.where(cm > 0, cm.astype(np.float32) / 100.0, np.float32(np.inf))
    extra = {}
    if "depth_gt_png" in shard:
        gt = cv2.imdecode(np.frombuffer(unpack(shard["depth_gt_png"], shard["depth_gt_png_offsets"], i), np.uint8),
                          cv2.IMREAD_UNCHANGED)
        extra["depth_gt"] = np.where(gt > 0, gt.astype(np.float32) / 100.0, np.float32(np.inf))
    right = cv2.imdecode(np.frombuffer(unpack(shard["stereo_right_png"], shard["stereo_right_png_offsets"], i),
                                       np.uint8), cv2.IMREAD_COLOR)[..., ::-1]
    world = world_from_dict(json.loads(unpack(shard["world_json"], shard["world_json_offsets"], i)))
    return {"main": np.ascontiguousarray(main), "depth": depth, "stereo_right": np.ascontiguousarray(right),
            "world": world, **extra}


# ------------------------------------------------------------------------------------------ collect

def collect_scenario(scenario, every_frames: int = 1, driver: Optional[str] = None,
                     label_source: Optional[str] = None, depth_source: Optional[str] = None,
                     driver_track: bool = False):
    """The scenario as collection runs it: cameras on, dataset recording, an MPC expert if needed.

    label_source 'lidar': the MPC sees the LiDAR detector's target (perception.type lidar, the LiDAR
    on); 'ground_truth': SUMO's; None: as the scenario says. depth_source: 'ground_truth' | 'sgbm'
    (None: the scenario's output.dataset_depth_source). driver_track: the learned driver holds its
    pose by prediction where the camera cannot see the target (controller.policy.track)."""
    if driver_track and not driver:
        raise UserError("--driver-track needs --driver (a learned policy that drives)")
    views = COLLECT_VIEWS + (("policy",) if driver else ())  # a learned driver sees the main crop, as trained
    cam = replace(scenario.sensors.camera, enabled=True, views=views, policy_from_main=bool(driver))
    sensors = scenario.sensors.with_section("camera", cam)
    if label_source == "lidar":
        sensors = sensors.with_section("lidar", replace(scenario.sensors.lidar, enabled=True))
    s = replace(scenario, sensors=sensors,
                output=replace(scenario.output, dataset=True, dataset_every_frames=every_frames, video=False,
                               plot=False, dataset_depth_source=depth_source or scenario.output.dataset_depth_source))
    from cosim.scenario import scenario_from_dict

    data = s.to_dict()
    if label_source == "lidar":
        data["perception"] = {"type": "lidar", "lidar": s.perception.to_dict().get("lidar", {})}
    elif label_source == "ground_truth":
        data["perception"] = {"type": "ground_truth"}
    if driver:
        from .policy import resolve_policy_checkpoints

        pose, control = resolve_policy_checkpoints(driver)
        data["controller"] = {"type": "policy", "policy": {"pose": str(pose), "control": str(control),
                                                           "track": bool(driver_track)}}
        data["expert"] = {"type": "mpc", "mpc": s.controller.to_dict().get("mpc", {})}
    elif s.controller.type != "mpc" and not s.expert.enabled:
        data["expert"] = {"type": "mpc"}
    return scenario_from_dict(data, source=scenario.source or "<collect>")


def collect(suite_path, out_dir, workers: int = 1, every_frames: int = 1, driver: Optional[str] = None,
            backend: str = "local", ray_address: Optional[str] = None, progress: bool = True,
            label_source: Optional[str] = None, depth_source: Optional[str] = None,
            driver_track: bool = False) -> dict:
    """Run the suite's episodes as collection episodes; write DATA/manifest.json. Resumable."""
    from cosim import __version__
    from cosim.batch.driver import run_suite
    from cosim.batch.suite import config_hash, load_suite

    from .dataset import Manifest, write_manifest

    if every_frames < 1:
        raise UserError(f"--every must be >= 1, got {every_frames}")
    suite = load_suite(suite_path)
    specs = []
    for spec in suite.episodes:
        s = collect_scenario(spec.scenario, every_frames, driver, label_source, depth_source, driver_track)
        specs.append(replace(spec, scenario=s, config_hash=config_hash(s)))
    suite = replace(suite, episodes=tuple(specs))
    out = Path(out_dir)
    result = run_suite(suite, out, workers=workers, backend=backend, ray_address=ray_address, progress=progress,
                       kind="collect")  # the folder policy of cosim.outputs: a dataset folder, resumable
    manifest = Manifest(kind="cosim-collected")
    label_source = "mpc(" + ("ground_truth" if suite.episodes[0].scenario.perception.type == "ground_truth"
                             else suite.episodes[0].scenario.perception.type) + ")"
    total_bytes = 0
    for i, spec in enumerate(suite.episodes):
        shard = out / "episodes" / spec.episode_id / SHARD_NAME
        if not shard.is_file():
            continue
        import zipfile

        with zipfile.ZipFile(shard) as zf:
            n = int(np.load(zf.open("frame.npy")).shape[0])
        total_bytes += shard.stat().st_size
        rel = str(shard.relative_to(out))
        manifest.add_shard(rel, n, [i])
        s = spec.scenario
        manifest.add_episode(i, s.name, s.network, s.seed, n, episode_id=spec.episode_id,
                             driver=s.controller.type, perturbation_level=s.perturbation.level)
    manifest.extra.update(
        suite=str(suite_path), code_version=__version__, label_source=label_source,
        depth_source=suite.episodes[0].scenario.output.dataset_depth_source,
        driver=driver or "mpc", driver_track=bool(driver_track), every_frames=every_frames,
        camera=_camera_dict(suite.episodes[0].scenario),
        bytes_per_frame=round(total_bytes / max(1, manifest.n)), failed_episodes=result.n_failed,
        command=" ".join(sys.argv) if sys.argv and sys.argv[0].endswith("cosim") else "")
    write_manifest(out, manifest)
    return {"out": str(out), "episodes": len(manifest.episodes), "frames": manifest.n, "failed": result.n_failed,
            "bytes_per_frame": manifest.extra["bytes_per_frame"], "size_mb": round(total_bytes / 1e6, 1)}


def _camera_dict(scenario) -> dict:
    import dataclasses

    return dataclasses.asdict(scenario.sensors.camera)


def data_info(folder) -> dict:
    """`cosim data info DATA`: frames, episodes, networks, size on disk."""
    from .dataset import read_manifest

    folder = Path(folder)
    m = read_manifest(folder)
    size = sum(p.stat().st_size for p in folder.rglob("*") if p.is_file())
    networks: dict[str, int] = {}
    for ep in m.episodes:
        networks[ep["network"]] = networks.get(ep["network"], 0) + int(ep["frames"])
    return {"kind": m.kind, "frames": m.n, "episodes": len(m.episodes), "networks": networks,
            "size_mb": round(size / 1e6, 1), "bytes_per_frame": round(size / max(1, m.n)),
            **{k: m.extra[k] for k in ("label_source", "depth_source", "driver", "code_version") if k in m.extra}}
