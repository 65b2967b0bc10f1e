"""The learned components in the loop (paper Sec. III-C): controllers and a perception over checkpoints.

    PolicyController(pose_ckpt, control_ckpt)   policy image -> PoseCNN -> pose -> ControlMLP -> Control
    Gaze(camera, max_deg)                       the policy crop turned towards the target (not in the paper)
    ControlOnlyController(control_ckpt)         ground-truth relative pose -> ControlMLP -> Control
    PoseCNNPerception(pose_ckpt)                policy image -> PoseCNN -> target_estimate in WORLD
                                                coordinates (for the MPC, unchanged)

The CNN's speed input is (v_ref, v_ego): v_ref is the target's speed (obs.target_estimate.v, or the
ground-truth target's for the perception; the paper assumes it is known, e.g. by V2V), v_ego is
obs.ego.v. Inference runs in torch.inference_mode, in eval mode, on preallocated input tensors.
`bench_policy_inference` times the whole act() for both backbones (`cosim bench policy`).
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import replace
from pathlib import Path
from typing import Mapping, Optional, Sequence

import numpy as np

from cosim.ego import Control, EgoState
from cosim.errors import ScenarioError
from cosim.world import Observation, VehicleState, WorldSnapshot

from .augment import rotated_crop, unrelabel
from .dataset import pose_in_world, target_pose_in_ego
from .pose_track import PoseTrack

POLICY_IMAGE_KEY = "policy"
DEFAULT_NUM_THREADS = 1


def _load(source, kind: str):
    """A module from a checkpoint path / training folder, or an already built module."""
    import torch

    if isinstance(source, torch.nn.Module):
        if getattr(source, "kind", None) != kind:
            raise ScenarioError(f"expected a {kind} model, got {type(source).__name__}")
        return source.eval()
    from .train import load_checkpoint

    return load_checkpoint(source, kind).model


def _set_threads(num_threads: Optional[int]) -> None:
    import torch

    if num_threads:
        torch.set_num_threads(int(num_threads))


class _PoseRunner:
    """PoseCNN on one policy image at a time, into preallocated tensors."""

    def __init__(self, model, image_key: str = POLICY_IMAGE_KEY):
        import torch

        self.model = model.eval()
        self.image_key = image_key
        size = int(getattr(model, "image_size", 128))
        self.shape = (size, size, 3)
        self._image = torch.zeros((1,) + self.shape, dtype=torch.uint8)
        self._image_np = self._image.numpy()
        self._speeds = torch.zeros((1, 2), dtype=torch.float32)
        self._speeds_np = self._speeds.numpy()

    def image_from(self, images: Mapping[str, np.ndarray]) -> np.ndarray:
        image = images.get(self.image_key) if images else None
        if image is None:
            raise ScenarioError(f"the learned policy needs the {self.image_key!r} camera image "
                                f"(a {self.shape[1]}x{self.shape[0]} RGB policy camera); it is not in the sensor data")
        image = np.asarray(image)
        if image.shape != self.shape or image.dtype != np.uint8:
            raise ScenarioError(f"the {self.image_key!r} image is {image.dtype} {image.shape}; the PoseCNN was trained "
                                f"on uint8 {self.shape} (sensors.policy_width_px/policy_height_px)")
        return image

    def _fill(self, image: np.ndarray, v_ref: float, v_ego: float) -> None:
        np.copyto(self._image_np[0], image)
        self._speeds_np[0, 0] = v_ref
        self._speeds_np[0, 1] = v_ego

    def __call__(self, image: np.ndarray, v_ref: float, v_ego: float):
        import torch

        self._fill(image, v_ref, v_ego)
        with torch.inference_mode():
            return self.model(self._image, self._speeds)

    def with_visibility(self, image: np.ndarray, v_ref: float, v_ego: float, head):
        """(pose, p(visible)): the PoseCNN and a VisibilityHead on one pass of its features."""
        import torch

        self._fill(image, v_ref, v_ego)
        with torch.inference_mode():
            features = self.model.pooled_features(self._image)
            return self.model.pose_from_features(features, self._speeds), float(torch.sigmoid(head(features))[0])


class _ControlRunner:
    def __init__(self, model):
        import torch

        self.model = model.eval()
        self._pose = torch.zeros((1, 3), dtype=torch.float32)
        self._speeds = torch.zeros((1, 2), dtype=torch.float32)
        self._pose_np, self._speeds_np = self._pose.numpy(), self._speeds.numpy()

    def __call__(self, pose, v_ref: float, v_ego: float) -> np.ndarray:
        import torch

        with torch.inference_mode():
            if isinstance(pose, torch.Tensor):
                pose_t = pose
            else:
                self._pose_np[0] = pose
                pose_t = self._pose
            self._speeds_np[0, 0] = v_ref
            self._speeds_np[0, 1] = v_ego
            return self.model(pose_t, self._speeds)[0].numpy().astype(np.float64)


class Gaze:
    """Turns the policy crop within the main camera's view towards the target (`controller.policy.gaze_max_deg`).

    Not in the paper. yaw_for(bearing) is 0 within ±deadband of straight ahead and turns by how far past it
    the bearing is, by at most max_deg; view() cuts that crop out of the main image (`rotated_crop`, a
    homography: the camera turns about its own centre) and gives the ego offset that relabels its poses.
    """

    def __init__(self, camera, max_deg: float, deadband_deg: float = 15.0, image_key: str = "main"):
        from cosim.render.camera import camera_rig

        if camera is None:
            raise ScenarioError("controller.policy.gaze_max_deg needs the camera (sensors.camera.enabled: true)")
        if not 0.0 < max_deg <= 90.0 or not 0.0 <= deadband_deg < 90.0:
            raise ScenarioError(f"gaze: max_deg {max_deg} must be in (0, 90] and deadband_deg {deadband_deg} in [0, 90)")
        rig = camera_rig(camera)
        self.intrinsics, self.mount = rig["main"].intrinsics, rig["main"].mount
        self.crop_px = tuple(camera.policy_crop_px)
        # past 90 deg from the main camera's axis a turned crop's rays point behind it, where the
        # homography would fold in the image's other side
        half = rig["policy"].intrinsics.horizontal_fov_deg / 2.0
        if max_deg + half >= 90.0:
            raise ScenarioError(f"controller.policy.gaze_max_deg: {max_deg:g} turns the ±{half:.1f}° policy crop past "
                                f"90° from the camera's axis; at most {math.floor(90.0 - half - 1e-9):g}")
        self.size_px = (camera.policy_width_px, camera.policy_height_px)
        self.max_rad, self.deadband_rad = math.radians(max_deg), math.radians(deadband_deg)
        self.image_key = image_key

    def yaw_for(self, bearing_rad: float) -> float:
        if not math.isfinite(bearing_rad):
            return 0.0
        return math.copysign(min(max(abs(bearing_rad) - self.deadband_rad, 0.0), self.max_rad), bearing_rad)

    def view(self, images: Mapping[str, np.ndarray], yaw_rad: float) -> tuple[np.ndarray, np.ndarray]:
        main = images.get(self.image_key) if images else None
        if main is None:
            raise ScenarioError(f"controller.policy.gaze_max_deg needs the {self.image_key!r} camera image "
                                f"(list {self.image_key!r} in sensors.camera.views)")
        return rotated_crop(main, self.intrinsics, self.mount, yaw_rad, self.crop_px, self.size_px)


def _bounds(name: str, b: Sequence[float]) -> tuple[float, float]:
    lo, hi = float(b[0]), float(b[1])
    if not lo < hi:
        raise ScenarioError(f"{name}: lower bound {lo} must be below upper bound {hi}")
    return lo, hi


class _LearnedController:
    """Shared parts: bounds, the speed input, reset and info."""

    def __init__(self, throttle_bounds, steer_bounds):
        self.throttle_bounds = _bounds("throttle_bounds", throttle_bounds)
        self.steer_bounds = _bounds("steer_bounds", steer_bounds)
        self._info: dict[str, float] = {}
        self._last_v_ref: Optional[float] = None

    def reset(self) -> None:
        self._info = {}
        self._last_v_ref = None

    def info(self) -> dict[str, float]:
        return dict(self._info)

    def _v_ref(self, obs: Observation) -> tuple[float, float]:
        """(v_ref, known): the target's speed, else the last one seen, else the ego's own speed."""
        if obs.target_estimate is not None:
            self._last_v_ref = float(obs.target_estimate.v)
            return self._last_v_ref, 1.0
        if self._last_v_ref is not None:
            return self._last_v_ref, 0.0
        return float(obs.ego.v), 0.0

    def _control(self, raw: np.ndarray) -> Control:
        thr = float(np.clip(raw[0], *self.throttle_bounds)) if math.isfinite(raw[0]) else self.throttle_bounds[0]
        steer = float(np.clip(raw[1], *self.steer_bounds)) if math.isfinite(raw[1]) else 0.0
        return Control(throttle=thr, steer=steer)


class PolicyController(_LearnedController):
    """The paper's learned policy: policy image -> PoseCNN -> pose -> ControlMLP -> (throttle, steer).

    pose_checkpoint / control_checkpoint: a checkpoint file, a training folder (its best.pt) or a
    built module. Controls are clipped to throttle_bounds / steer_bounds (the ego model's: the paper
    model has throttle in [0, 1], the bicycle [-1, 1]). num_threads sets torch's CPU threads for the
    process (1 by default: at batch size 1 more threads help little and stall badly when SUMO or the
    renderer hold the other cores); None leaves it as it is.
    """

    name = "policy"

    def __init__(self, pose_checkpoint, control_checkpoint, *, throttle_bounds: Sequence[float] = (0.0, 1.0),
                 steer_bounds: Sequence[float] = (-1.0, 1.0), image_key: str = POLICY_IMAGE_KEY,
                 num_threads: Optional[int] = DEFAULT_NUM_THREADS, track: Optional[PoseTrack] = None,
                 visibility=None, min_visibility: float = 0.5, gaze: Optional[Gaze] = None):
        super().__init__(throttle_bounds, steer_bounds)
        self.gaze = gaze  # None: the fixed centre crop, as in the paper
        self._last_bearing = math.nan  # of the pose given to the MLP at the step before (for the gaze)
        _set_threads(num_threads)
        self.pose = _PoseRunner(_load(pose_checkpoint, "pose"), image_key)
        self.control = _ControlRunner(_load(control_checkpoint, "control"))
        self.track = track  # None: the PoseCNN's pose every step, as in the paper
        self.visibility = None  # a VisibilityHead: poses it rates below min_visibility are not measurements
        if visibility is not None:
            if track is None:
                raise ScenarioError("controller.policy.visibility needs controller.policy.track: true")
            if getattr(visibility, "kind", None) == "visibility":
                self.visibility = visibility.eval()
            else:
                from .visibility import load_visibility

                self.visibility = load_visibility(visibility, pose_checkpoint)
        self.min_visibility = float(min_visibility)

    def reset(self) -> None:
        super().reset()
        self._last_bearing = math.nan
        if self.track is not None:
            self.track.reset()

    @classmethod
    def from_checkpoint(cls, path, model=None, **kwargs) -> "PolicyController":
        """From one path naming both networks (see `resolve_policy_checkpoints`); bounds from the ego model."""
        pose, control = resolve_policy_checkpoints(path)
        if model is not None and "throttle_bounds" not in kwargs and hasattr(model, "throttle_bounds"):
            kwargs["throttle_bounds"] = tuple(model.throttle_bounds)
        return cls(pose, control, **kwargs)

    def act(self, obs: Observation) -> Control:
        t0 = time.perf_counter()
        gaze = self.gaze.yaw_for(self._last_bearing) if self.gaze is not None else 0.0
        if gaze:
            image, offset = self.gaze.view(obs.images, gaze)
        else:
            image = self.pose.image_from(obs.images)
        v_ref, known = self._v_ref(obs)
        v_ego = float(obs.ego.v)
        visible = None
        if self.visibility is not None:
            pose_t, visible = self.pose.with_visibility(image, v_ref, v_ego, self.visibility)
        else:
            pose_t = self.pose(image, v_ref, v_ego)
        t1 = time.perf_counter()
        pose, mlp_input, tracked = pose_t[0].numpy(), pose_t, None
        if gaze:  # the turned view's pose, back in the ego frame: T_offset . T_ref^ego'
            pose = mlp_input = unrelabel(pose.astype(np.float64), offset).astype(np.float32)
        if self.track is not None:
            ego = obs.ego
            measured = pose.tolist() if visible is None or visible >= self.min_visibility else [math.nan] * 3
            tracked = self.track.update(obs.time_s, ego.x, ego.y, ego.yaw, measured, v_ref, view_yaw_rad=gaze)
            if not tracked.measured:
                pose = mlp_input = np.array([tracked.x, tracked.y, tracked.yaw], dtype=np.float32)
        self._last_bearing = math.atan2(float(pose[1]), float(pose[0]))
        raw = self.control(mlp_input, v_ref, v_ego)
        t2 = time.perf_counter()
        control = self._control(raw)
        self._info = {"pose_x_m": float(pose[0]), "pose_y_m": float(pose[1]), "pose_yaw_rad": float(pose[2]),
                      "raw_throttle": float(raw[0]), "raw_steer": float(raw[1]), "v_ref_mps": v_ref,
                      "v_ref_known": known, "cnn_ms": (t1 - t0) * 1e3, "mlp_ms": (t2 - t1) * 1e3,
                      "infer_ms": (time.perf_counter() - t0) * 1e3}
        if tracked is not None:  # pose_* above is what the MLP was given
            self._info.update({"track_measured": float(tracked.measured), "track_coast_s": tracked.coast_s,
                               "track_bearing_deg": tracked.bearing_deg})
            if self.track.motion != "straight":  # only with the turning prediction: older logs stay as they were
                self._info["track_turn_rate_radps"] = tracked.turn_rate_radps
            if visible is not None:
                self._info["visibility_p"] = visible
        if self.gaze is not None:
            self._info["gaze_deg"] = math.degrees(gaze)
        return control


class ControlOnlyController(_LearnedController):
    """ControlMLP on the ground-truth relative pose (obs.target_estimate in the ego frame): the MLP alone.

    Without a target estimate it coasts: throttle = max(lower bound, 0), steer 0.
    """

    name = "control_only"

    def __init__(self, control_checkpoint, *, throttle_bounds: Sequence[float] = (0.0, 1.0),
                 steer_bounds: Sequence[float] = (-1.0, 1.0), num_threads: Optional[int] = DEFAULT_NUM_THREADS):
        super().__init__(throttle_bounds, steer_bounds)
        _set_threads(num_threads)
        self.control = _ControlRunner(_load(control_checkpoint, "control"))

    def act(self, obs: Observation) -> Control:
        t0 = time.perf_counter()
        target = obs.target_estimate
        if target is None:
            self._info = {"v_ref_known": 0.0, "infer_ms": 0.0}
            return Control(throttle=max(self.throttle_bounds[0], 0.0), steer=0.0)
        ego = obs.ego
        pose = target_pose_in_ego(ego.x, ego.y, ego.yaw, target.x, target.y, target.yaw)
        v_ref, known = self._v_ref(obs)
        raw = self.control(np.asarray(pose, dtype=np.float32), v_ref, float(ego.v))
        control = self._control(raw)
        self._info = {"pose_x_m": float(pose[0]), "pose_y_m": float(pose[1]), "pose_yaw_rad": float(pose[2]),
                      "raw_throttle": float(raw[0]), "raw_steer": float(raw[1]), "v_ref_mps": v_ref,
                      "v_ref_known": known, "infer_ms": (time.perf_counter() - t0) * 1e3}
        return control


class PoseCNNPerception:
    """Target pose from the policy image: the PoseCNN's ego-frame pose turned into a WORLD VehicleState.

    The estimate copies the ground-truth target's speed, acceleration, size and colour (the paper
    assumes the speeds are known) and replaces x, y, yaw; lane_id is cleared. With no target in the
    world there is no speed to give the CNN, and target_estimate is None.
    """

    name = "pose_cnn"

    def __init__(self, pose_checkpoint, *, image_key: str = POLICY_IMAGE_KEY,
                 num_threads: Optional[int] = DEFAULT_NUM_THREADS):
        _set_threads(num_threads)
        self.pose = _PoseRunner(_load(pose_checkpoint, "pose"), image_key)
        self._info: dict[str, float] = {}

    def reset(self) -> None:
        self._info = {}

    def info(self) -> dict[str, float]:
        return dict(self._info)

    def observe(self, world: WorldSnapshot, ego: EgoState, sensor_data: Optional[Mapping[str, np.ndarray]] = None
                ) -> Observation:
        images = sensor_data or {}
        target = world.target
        if target is None:
            self._info = {"infer_ms": 0.0}
            return Observation(frame=world.frame, time_s=world.time_s, ego=ego, target_estimate=None, images=images)
        t0 = time.perf_counter()
        image = self.pose.image_from(images)
        pose = self.pose(image, float(target.v), float(ego.v))[0].numpy().astype(np.float64)
        x, y, yaw = pose_in_world(ego.x, ego.y, ego.yaw, float(pose[0]), float(pose[1]), float(pose[2]))
        estimate = replace(target, x=x, y=y, yaw=yaw, lane_id="")
        gt = target_pose_in_ego(ego.x, ego.y, ego.yaw, target.x, target.y, target.yaw)
        self._info = {"pose_x_m": float(pose[0]), "pose_y_m": float(pose[1]), "pose_yaw_rad": float(pose[2]),
                      "pose_err_x_m": float(pose[0] - gt[0]), "pose_err_y_m": float(pose[1] - gt[1]),
                      "pose_err_yaw_rad": float((pose[2] - gt[2] + math.pi) % (2 * math.pi) - math.pi),
                      "infer_ms": (time.perf_counter() - t0) * 1e3}
        return Observation(frame=world.frame, time_s=world.time_s, ego=ego, target_estimate=estimate, images=images)


def resolve_policy_checkpoints(path) -> tuple[Path, Path]:
    """(pose, control) checkpoints named by one path, as `controller.policy.checkpoint` gives it:

    - a JSON file {"pose": "...", "control": "..."} (relative paths are relative to the file);
    - a folder holding pose/ and control/ training folders (their best.pt), or pose.pt and control.pt.
    """
    from .train import CheckpointError

    path = Path(path)
    if path.is_file() and path.suffix == ".json":
        try:
            spec = json.loads(path.read_text())
            pose, control = Path(spec["pose"]), Path(spec["control"])
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise CheckpointError(f"{path}: not a policy file {{\"pose\": ..., \"control\": ...}} "
                                  f"({type(exc).__name__})") from None
        return (pose if pose.is_absolute() else path.parent / pose,
                control if control.is_absolute() else path.parent / control)
    if path.is_dir():
        for pose, control in ((path / "pose", path / "control"), (path / "pose.pt", path / "control.pt")):
            if pose.exists() and control.exists():
                return pose, control
        raise CheckpointError(f"{path}: a policy folder needs pose/ and control/ (or pose.pt and control.pt)")
    if not path.exists():
        raise CheckpointError(f"{path}: policy checkpoint not found")
    raise CheckpointError(f"{path}: a policy needs two networks: give a folder with pose/ and control/ or a "
                          "JSON file naming both")


# --------------------------------------------------------------------------------------- benchmark


def _fake_observation(rng: np.random.Generator, size: int = 128) -> Observation:
    ego = EgoState(x=10.0, y=5.0, yaw=0.3, v=8.0)
    target = VehicleState(id="target", x=22.0, y=9.0, yaw=0.35, v=8.5, length_m=4.7, width_m=1.9, role="target")
    image = rng.integers(0, 256, (size, size, 3), dtype=np.uint8)
    return Observation(frame=0, time_s=0.0, ego=ego, target_estimate=target, images={POLICY_IMAGE_KEY: image})


def bench_policy_inference(frames: int = 200, backbones: Sequence[str] = ("compact", "alexnet"),
                           pose_checkpoint=None, control_checkpoint=None, num_threads: Optional[int] = 1,
                           warmup: int = 20, seed: int = 0, **_) -> dict:
    """Median ms of PolicyController.act (CNN + MLP, batch 1) per backbone, and the fps that gives.

    Without checkpoints it times randomly initialised networks of the released shapes (the speed
    does not depend on the weights); with them, only the given pose checkpoint's backbone.
    """
    import platform

    import torch

    from .models import ControlMLP, PoseCNN, count_parameters

    if num_threads:
        torch.set_num_threads(int(num_threads))
    rng = np.random.default_rng(seed)
    frames = max(int(frames), 10)
    control_model = _load(control_checkpoint, "control") if control_checkpoint else ControlMLP().eval()
    if pose_checkpoint:
        pose_models = {None: _load(pose_checkpoint, "pose")}
    else:
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(seed)
            pose_models = {bb: PoseCNN(bb).eval() for bb in backbones}
    out: dict = {"bench": "policy", "frames": frames, "num_threads": torch.get_num_threads(),
                 "mlp_params": count_parameters(control_model), "machine": platform.machine(),
                 "python": platform.python_version(), "torch": str(torch.__version__)}
    for key, pose_model in pose_models.items():
        backbone = pose_model.backbone if key is None else key
        controller = PolicyController(pose_model, control_model, num_threads=None)
        obs = [_fake_observation(rng, pose_model.image_size) for _ in range(8)]
        for i in range(warmup):
            controller.act(obs[i % len(obs)])
        total, cnn, mlp = [], [], []
        for i in range(frames):
            t = time.perf_counter()
            controller.act(obs[i % len(obs)])
            total.append((time.perf_counter() - t) * 1e3)
            info = controller.info()
            cnn.append(info["cnn_ms"])
            mlp.append(info["mlp_ms"])
        med = float(np.median(total))
        out[backbone] = {"params": count_parameters(pose_model), "act_ms_median": round(med, 3),
                         "act_ms_p90": round(float(np.percentile(total, 90)), 3),
                         "cnn_ms_median": round(float(np.median(cnn)), 3),
                         "mlp_ms_median": round(float(np.median(mlp)), 3), "fps": round(1e3 / med, 1)}
    out["gaze_view_ms_median"] = _bench_gaze_view(rng, frames)
    return out


def _bench_gaze_view(rng: np.random.Generator, frames: int) -> float:
    """Median ms of one turned crop (Gaze.view, 20 deg) of a random 1200x352 main image: what the gaze adds
    to act() on the steps where it turns."""
    from cosim.scenario import CameraConfig

    camera = CameraConfig(enabled=True, views=("policy", "main"))
    gaze = Gaze(camera, 30.0)
    images = {"main": rng.integers(0, 256, (camera.height_px, camera.width_px, 3), dtype=np.uint8)}
    times = []
    for _ in range(frames):
        t = time.perf_counter()
        gaze.view(images, math.radians(20.0))
        times.append((time.perf_counter() - t) * 1e3)
    return round(float(np.median(times)), 3)
