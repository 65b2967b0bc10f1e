"""Scenario files: frozen, typed config objects with units in their names, loaded from YAML at the edge.

Every dataclass validates itself in __post_init__ (raising FieldError with its own field name); the
loader adds the dotted path, rejects unknown keys with the nearest valid key, and checks types.
"""

from __future__ import annotations

import dataclasses
import difflib
import re
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, Union


from .ego import BicycleParams, PaperModelParams
from .errors import FieldError, ScenarioError, brief, brief_key
from .networks import looks_like_path
from .yamlio import loads as _yaml_loads, read_yaml_mapping  # noqa: F401  (read_yaml_mapping: used by suites)


@dataclass(frozen=True)
class BrakeEvent:
    """The target brakes hard at `at_s`, stays stopped for `hold_s`, then resumes."""

    at_s: float
    decel_mps2: float = 8.0
    hold_s: float = 2.0

    def __post_init__(self):
        if self.at_s < 0:
            raise FieldError("at_s", f"must be >= 0, got {self.at_s}")
        if self.decel_mps2 <= 0:
            raise FieldError("decel_mps2", f"must be > 0, got {self.decel_mps2}")
        if self.hold_s < 0:
            raise FieldError("hold_s", f"must be >= 0, got {self.hold_s}")


@dataclass(frozen=True)
class TargetConfig:
    route: Union[Literal["random"], tuple[str, ...]] = "random"
    speed_factor: float = 0.6  # released code: 40 % below the speed limit
    length_m: float = 4.7
    width_m: float = 1.9
    max_accel_mps2: float = 2.6
    max_decel_mps2: float = 9.0
    # False (as the released evaluation): lights turn green for the target's approach as it nears them.
    obey_red_lights: bool = False
    brakes: tuple[BrakeEvent, ...] = ()
    # Random routes: each leg (the first route and every extension) is at least min_route_m long
    # where the network allows; of route_candidates random legs the one through the most roundabouts,
    # then the most intersections per km ("roundabouts"), or the most intersections per km
    # ("junctions"), is driven; "none": the first long enough (the choice before route preferences).
    min_route_m: float = 300.0
    route_preference: Literal["roundabouts", "junctions", "none"] = "roundabouts"
    route_candidates: int = 8

    def __post_init__(self):
        if self.route != "random" and len(self.route) == 0:
            raise FieldError("route", "must be 'random' or a non-empty list of edge ids")
        if not self.min_route_m > 0:
            raise FieldError("min_route_m", f"must be > 0, got {self.min_route_m}")
        if self.route_candidates < 1:
            raise FieldError("route_candidates", f"must be >= 1, got {self.route_candidates}")
        if not 0 < self.speed_factor <= 2:
            raise FieldError("speed_factor", f"must be in (0, 2], got {self.speed_factor}")
        for name in ("length_m", "width_m", "max_accel_mps2", "max_decel_mps2"):
            if getattr(self, name) <= 0:
                raise FieldError(name, f"must be > 0, got {getattr(self, name)}")


@dataclass(frozen=True)
class TrafficConfig:
    vehicles_per_hour: float = 0.0
    speed_factor: float = 1.0

    def __post_init__(self):
        if self.vehicles_per_hour < 0:
            raise FieldError("vehicles_per_hour", f"must be >= 0, got {self.vehicles_per_hour}")
        if self.speed_factor <= 0:
            raise FieldError("speed_factor", f"must be > 0, got {self.speed_factor}")


@dataclass(frozen=True)
class EgoConfig:
    model: Literal["paper", "bicycle"] = "paper"
    initial_gap_m: float = 10.0  # bumper-to-bumper, behind the target on its first lane
    width_m: float = 1.9
    paper: PaperModelParams = PaperModelParams()
    bicycle: BicycleParams = BicycleParams()

    def __post_init__(self):
        if self.initial_gap_m <= 0:
            raise FieldError("initial_gap_m", f"must be > 0, got {self.initial_gap_m}")
        if self.width_m <= 0:
            raise FieldError("width_m", f"must be > 0, got {self.width_m}")

    @property
    def params(self):
        return self.paper if self.model == "paper" else self.bicycle

    @property
    def length_m(self) -> float:
        return self.params.length_m

    @property
    def mass_kg(self) -> float:
        return self.params.mass_kg


@dataclass(frozen=True)
class PolicyConfig:
    """The learned controller (learning/): PoseCNN + ControlMLP checkpoints (folders or .pt files).

    With `pose` empty the ControlMLP is fed the perceived pose (ground truth by default): the
    paper's "GT pose → ControlMLP" variant."""

    pose: str = ""
    control: str = ""
    # Not in the paper: where the camera cannot see the target (outside ±track_fov_deg) or the PoseCNN's
    # pose jumps farther than track_gate_m from the prediction, the MLP is given the predicted pose
    # (learning/pose_track.py; docs/learning.md).
    track: bool = False
    track_fov_deg: float = 47.0  # half-angle of the policy crop (600 of 1200 px at the 130° camera)
    track_gate_m: float = 3.0
    track_reacquire_s: float = 0.5  # disagreement inside the field of view before the PoseCNN wins
    track_max_coast_s: float = 5.0  # prediction outside the field of view before the PoseCNN wins
    # the prediction: "straight" (constant heading), "turning" (constant turn rate, the kept headings'
    # rate over track_turn_window_s), "both" (a pose either explains is kept; learning/pose_track.py)
    track_motion: Literal["straight", "turning", "both"] = "straight"
    track_turn_window_s: float = 1.0
    track_max_turn_deg: float = 90.0  # the turning prediction's turn since the last kept pose, at most
    # the predictions' heading: "pose" (the PoseCNN's yaw) or "motion" (the path of the kept positions;
    # not taken on validation, results/policy_warp/heading_rule.txt)
    track_heading: Literal["pose", "motion"] = "pose"
    # a VisibilityHead on the PoseCNN's features (learning/visibility.py): a pose it rates below
    # track_min_visibility is no measurement, and the track coasts; empty: every pose is one
    visibility: str = ""
    track_min_visibility: float = 0.5
    # Not in the paper: turn the policy crop within the main camera's wider view towards the target, by
    # up to gaze_max_deg once its bearing passes gaze_deadband_deg (a homography of the main image;
    # results/policy_warp/gaze_rule.txt); 0: the fixed centre crop, as in the paper
    gaze_max_deg: float = 0.0
    gaze_deadband_deg: float = 15.0

    def required_views(self) -> tuple[str, ...]:
        if not self.pose:
            return ()
        return ("policy", "main") if self.gaze_max_deg > 0 else ("policy",)

    def check_in_use(self) -> None:
        if not self.control:
            raise FieldError("control", "controller.type 'policy' needs a ControlMLP checkpoint (policy.control)")
        if self.track and not self.pose:
            raise FieldError("track", "needs policy.pose (the PoseCNN): with a perceived pose there is nothing to hold")
        if self.visibility and not self.track:
            raise FieldError("visibility", "needs policy.track: true (a pose it rejects is held by the track)")
        if self.gaze_max_deg > 0 and not self.pose:
            raise FieldError("gaze_max_deg", "needs policy.pose (the PoseCNN): the gaze turns its crop")


@dataclass(frozen=True)
class PoseCNNConfig:
    """Perception by the learned PoseCNN on the policy camera (the paper's "PoseCNN → MPC")."""

    checkpoint: str = ""

    def required_views(self) -> tuple[str, ...]:
        return ("policy",)

    def check_in_use(self) -> None:
        if not self.checkpoint:
            raise FieldError("checkpoint", "perception.type 'pose_cnn' needs a PoseCNN checkpoint")


class _Sections:
    """Config sections keyed by registered name (`controller.mpc`, `sensors.camera`, ...).

    Which names exist comes from `cosim.registry`, so a new component type adds its section there.
    Sections that are not given take their dataclass defaults."""

    KIND: typing.ClassVar[str] = ""

    def section(self, name: str):
        given = dict(self.sections)
        if name in given:
            return given[name]
        from . import registry

        cls = registry.sections(self.KIND).get(name)
        if cls is None:
            raise KeyError(f"no {self.KIND} config section {name!r}")
        return cls()

    def __getattr__(self, name: str):
        if name.startswith("_") or name in ("sections", "type"):
            raise AttributeError(name)
        from . import registry

        if name in registry.sections(self.KIND):
            return self.section(name)
        raise AttributeError(f"{type(self).__name__} has no attribute or section {name!r}")

    @classmethod
    def _parse_sections(cls, data: dict, prefix: str, skip: tuple[str, ...]) -> tuple:
        from . import registry

        known = registry.sections(cls.KIND)
        out = []
        for key, value in data.items():
            if key in skip:
                continue
            if key not in known:
                options = [*skip, *known]
                close = difflib.get_close_matches(str(key), options, n=1, cutoff=0.5)
                hint = f"; did you mean '{prefix}{close[0]}'?" if close else f"; valid keys: {', '.join(options)}"
                raise FieldError(f"{prefix}{key}", f"unknown key{hint}")
            out.append((key, _convert_checked(known[key], value, f"{prefix}{key}")))
        return tuple(sorted(out, key=lambda kv: kv[0]))

    def _plain_sections(self) -> dict:
        return {name: _plain(dataclasses.asdict(cfg)) for name, cfg in self.sections}


@dataclass(frozen=True)
class ComponentConfig(_Sections):
    """A pluggable component: `type` picks the registry entry; the other keys are config sections.

    The component's own section (e.g. `mpc` for type `mpc`) is always present, with defaults."""

    type: str = ""
    sections: tuple = ()
    DEFAULT_TYPE: typing.ClassVar[str] = ""
    OPTIONAL: typing.ClassVar[bool] = False  # may be type 'none' (no component)

    def __post_init__(self):
        from . import registry

        if not isinstance(self.type, str) or not self.type or len(self.type) > 100:
            raise FieldError("type", f"must name a {self.KIND} type, got {brief(self.type)}")
        if self.OPTIONAL and self.type == "none":
            return
        entry = registry.get(self.KIND, self.type)
        if entry.section is not None:
            if entry.section not in dict(self.sections):
                object.__setattr__(self, "sections", tuple(sorted(
                    (*self.sections, (entry.section, entry.config())), key=lambda kv: kv[0])))
            own = self.section(entry.section)
            check = getattr(own, "check_in_use", None)
            if check is not None:
                try:
                    check()
                except FieldError as exc:
                    raise FieldError(f"{entry.section}.{exc.field}", exc.detail) from None

    @property
    def enabled(self) -> bool:
        return self.type != "none"

    @property
    def params(self):
        """The component's own config section (None if its type has none)."""
        from . import registry

        if not self.enabled:
            return None
        entry = registry.get(self.KIND, self.type)
        return self.section(entry.section) if entry.section else None

    @classmethod
    def _from_mapping(cls, data: dict, prefix: str):
        kind = data.get("type", cls.DEFAULT_TYPE)
        if not isinstance(kind, str):
            raise FieldError(f"{prefix}type", f"expected a string, got {brief(kind)}")
        return cls(type=kind, sections=cls._parse_sections(data, prefix, ("type",)))

    def to_dict(self) -> dict:
        return {"type": self.type, **self._plain_sections()}


@dataclass(frozen=True)
class ControllerConfig(ComponentConfig):
    """The controller that drives: `type` is a registered controller (mpc, mpc_slsqp, policy, ...)."""

    type: str = "mpc"
    KIND: typing.ClassVar[str] = "controller"
    DEFAULT_TYPE: typing.ClassVar[str] = "mpc"


@dataclass(frozen=True)
class ExpertConfig(ComponentConfig):
    """A second controller that sees the same observation; its control is logged as the label, never applied."""

    type: str = "none"
    KIND: typing.ClassVar[str] = "controller"
    DEFAULT_TYPE: typing.ClassVar[str] = "none"
    OPTIONAL: typing.ClassVar[bool] = True


@dataclass(frozen=True)
class PerceptionConfig(ComponentConfig):
    """Where the controller's target pose comes from: ground_truth, pose_cnn, ..."""

    type: str = "ground_truth"
    KIND: typing.ClassVar[str] = "perception"
    DEFAULT_TYPE: typing.ClassVar[str] = "ground_truth"


@dataclass(frozen=True)
class PerturbationConfig:
    """Impulses of ±2·level·m_ego along a random world axis when frame % period ∈ [start, start+duration)."""

    level: float = 0.0
    period_frames: int = 40
    duration_frames: int = 3
    start_frame: int = 30

    def __post_init__(self):
        if not 0 <= self.level <= 5:
            raise FieldError("level", f"must be in [0, 5], got {self.level}")
        if self.period_frames < 1:
            raise FieldError("period_frames", f"must be >= 1, got {self.period_frames}")
        if not 0 <= self.duration_frames <= self.period_frames:
            raise FieldError("duration_frames", f"must be in [0, period_frames], got {self.duration_frames}")
        if not 0 <= self.start_frame < self.period_frames:
            raise FieldError("start_frame", f"must be in [0, period_frames), got {self.start_frame}")

    def active(self, frame: int) -> bool:
        phase = frame % self.period_frames
        return self.level > 0 and self.start_frame <= phase < self.start_frame + self.duration_frames


@dataclass(frozen=True)
class MetricsConfig:
    """The released code's 'lost' rule: ends the episode at the third lost frame."""

    lost_distance_m: float = 30.0
    lost_ego_speed_mps: float = 0.3
    lost_target_speed_mps: float = 1.0
    max_lost_frames: int = 3

    def __post_init__(self):
        if self.lost_distance_m <= 0:
            raise FieldError("lost_distance_m", f"must be > 0, got {self.lost_distance_m}")
        if self.max_lost_frames < 1:
            raise FieldError("max_lost_frames", f"must be >= 1, got {self.max_lost_frames}")


@dataclass(frozen=True)
class CameraConfig:
    """First-person camera on the ego (defaults: the released data-collection camera)."""

    enabled: bool = False
    width_px: int = 1200
    height_px: int = 352
    fov_deg: float = 130.0
    mount_height_m: float = 2.3
    mount_forward_m: float = 0.0  # from the ego's footprint centre
    log_every_frames: int = 0  # 0: keep no frames in the episode log
    pitch_deg: float = 0.0  # positive looks down
    stereo_baseline_m: float = 0.5  # stereo_right sits this far to the right of stereo_left (= main)
    rig_lateral_m: float = 0.5  # the three-camera rig: left/right cameras this far from centre
    policy_width_px: int = 128  # the policy camera renders the paper's crop directly at this size
    policy_height_px: int = 128
    # centre crop of the main image the policy camera covers; 0: the paper's proportions
    # (600 x 350 of 1200 x 352, i.e. half the width and 350/352 of the height)
    policy_crop_width_px: int = 0
    policy_crop_height_px: int = 0
    draw_distance_m: float = 300.0  # radius on the ground beyond which nothing is drawn
    detail_distance_m: float = 120.0  # poles, trunks, kerbs and markings only within this radius
    bonnet: bool = False  # draw the ego's own bonnet in its cameras
    # which cameras of the rig are rendered each step (main, policy, stereo_left, stereo_right, left, right)
    views: tuple[str, ...] = ("main",)
    # policy view = the paper's crop of the main image, area-resized (what collection and training see),
    # instead of rendering the 128x128 crop directly (faster, but point-sampled)
    policy_from_main: bool = False

    def __post_init__(self):
        from .render.camera import CAMERA_NAMES  # numpy only: no GL at import

        if not self.views:
            raise FieldError("views", "must name at least one camera")
        for i, view in enumerate(self.views):
            if view not in CAMERA_NAMES:
                close = difflib.get_close_matches(view, CAMERA_NAMES, n=1, cutoff=0.5)
                hint = f"; did you mean {close[0]!r}?" if close else f"; cameras: {', '.join(CAMERA_NAMES)}"
                raise FieldError(f"views[{i}]", f"unknown camera {brief(view)}{hint}")
        if len(set(self.views)) != len(self.views):
            raise FieldError("views", f"lists a camera twice: {brief(list(self.views))}")
        if self.width_px < 8 or self.height_px < 8:
            raise FieldError("width_px", f"image must be at least 8x8 px, got {self.width_px}x{self.height_px}")
        if not 1 <= self.fov_deg < 179:
            raise FieldError("fov_deg", f"must be in [1, 179), got {self.fov_deg}")
        if self.log_every_frames < 0:
            raise FieldError("log_every_frames", f"must be >= 0, got {self.log_every_frames}")
        if not -60.0 <= self.pitch_deg <= 60.0:
            raise FieldError("pitch_deg", f"must be in [-60, 60], got {self.pitch_deg}")
        if self.stereo_baseline_m <= 0:
            raise FieldError("stereo_baseline_m", f"must be > 0, got {self.stereo_baseline_m}")
        if self.rig_lateral_m <= 0:
            raise FieldError("rig_lateral_m", f"must be > 0, got {self.rig_lateral_m}")
        if self.policy_width_px < 8 or self.policy_height_px < 8:
            raise FieldError("policy_width_px", "policy image must be at least 8x8 px, got "
                             f"{self.policy_width_px}x{self.policy_height_px}")
        if not (0 <= self.policy_crop_width_px <= self.width_px
                and 0 <= self.policy_crop_height_px <= self.height_px):
            raise FieldError("policy_crop_width_px", f"crop {self.policy_crop_width_px}x"
                             f"{self.policy_crop_height_px} must fit the {self.width_px}x{self.height_px} image")
        if self.draw_distance_m < 10:
            raise FieldError("draw_distance_m", f"must be >= 10, got {self.draw_distance_m}")
        if self.detail_distance_m < 0:
            raise FieldError("detail_distance_m", f"must be >= 0, got {self.detail_distance_m}")

    @property
    def policy_crop_px(self) -> tuple[int, int]:
        """(width, height) of the main-image crop the policy camera sees."""
        w = self.policy_crop_width_px or max(1, round(self.width_px * 600 / 1200))
        h = self.policy_crop_height_px or max(1, round(self.height_px * 350 / 352))
        return w, h


@dataclass(frozen=True)
class SensorsConfig(_Sections):
    """Sensors by registered name (`sensors.camera`, ...); each section has `enabled`."""

    sections: tuple = ()
    KIND: typing.ClassVar[str] = "sensor"

    def __post_init__(self):  # every registered sensor has its section (defaults: disabled)
        from . import registry

        given = dict(self.sections)
        full = {name: given.get(name, cls()) for name, cls in registry.sections(self.KIND).items()}
        object.__setattr__(self, "sections", tuple(sorted(full.items(), key=lambda kv: kv[0])))

    @classmethod
    def _from_mapping(cls, data: dict, prefix: str):
        return cls(sections=cls._parse_sections(data, prefix, ()))

    def to_dict(self) -> dict:
        from . import registry

        return {name: _plain(dataclasses.asdict(self.section(name))) for name in registry.sections(self.KIND)}

    def enabled_names(self) -> tuple[str, ...]:
        return tuple(name for name, cfg in self.sections if getattr(cfg, "enabled", False))

    def with_section(self, name: str, config) -> "SensorsConfig":
        rest = tuple(kv for kv in self.sections if kv[0] != name)
        return SensorsConfig(tuple(sorted((*rest, (name, config)), key=lambda kv: kv[0])))


@dataclass(frozen=True)
class OutputConfig:
    dir: str = ""  # empty: runs/<name> under the current directory
    video: bool = False
    plot: bool = True
    dataset: bool = False  # also write dataset.npz (camera frames, depth, world, labels: cosim collect)
    dataset_every_frames: int = 1
    # depth_png of the dataset: the renderer's z-depth, or SGBM on the stereo pair (GT then kept beside)
    dataset_depth_source: Literal["ground_truth", "sgbm"] = "ground_truth"

    def __post_init__(self):
        if self.dataset_every_frames < 1:
            raise FieldError("dataset_every_frames", f"must be >= 1, got {self.dataset_every_frames}")


@dataclass(frozen=True)
class Scenario:
    name: str
    network: str  # built-in name, path to a .net.xml (relative to the YAML), or sumo:<folder>
    seed: int = 0
    duration_s: float = 100.0
    step_s: float = 0.1
    target: TargetConfig = TargetConfig()
    traffic: TrafficConfig = TrafficConfig()
    ego: EgoConfig = EgoConfig()
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    expert: ExpertConfig = field(default_factory=ExpertConfig)
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)
    perturbation: PerturbationConfig = PerturbationConfig()
    metrics: MetricsConfig = MetricsConfig()
    sensors: SensorsConfig = field(default_factory=SensorsConfig)
    output: OutputConfig = OutputConfig()
    source: str = field(default="", compare=False)  # the YAML file it came from, for messages
    label: str = field(default="", compare=False)  # what ran, when it is more than `name` (see title)

    def __post_init__(self):
        if not self.name or any(c in self.name for c in "/\\\0") or len(self.name) > 100:
            raise FieldError("name", f"must be a non-empty name without slashes, at most 100 characters, "
                             f"got {brief(self.name)}")
        if not self.network:
            raise FieldError("network", "must name a network")
        if len(self.network) > 1000:
            raise FieldError("network", f"a name or path of at most 1000 characters, got {len(self.network)}")
        if self.seed < 0 or self.seed >= 2**31:
            raise FieldError("seed", f"must be in [0, 2^31), got {self.seed}")
        if self.step_s <= 0:
            raise FieldError("step_s", f"must be > 0, got {self.step_s}")
        if abs(self.step_s * 1000.0 - round(self.step_s * 1000.0)) > 1e-6:
            # SUMO's clock counts whole milliseconds: 0.0333 would run SUMO at 0.033 s per step.
            raise FieldError("step_s", f"must be a whole number of milliseconds (SUMO steps in ms), "
                             f"got {self.step_s:g}; e.g. {max(0.001, round(self.step_s, 3)):g}")
        if self.duration_s <= 0:
            raise FieldError("duration_s", f"must be > 0, got {self.duration_s}")
        if self.duration_s < self.step_s:
            raise FieldError("duration_s", f"{self.duration_s} is shorter than one step ({self.step_s} s)")
        if self.n_steps > MAX_STEPS:
            raise FieldError("duration_s", f"{self.duration_s:g} s at step_s {self.step_s:g} is {self.n_steps} steps; "
                             f"at most {MAX_STEPS} per episode")
        camera = self.sensors.camera
        for where, component in (("controller", self.controller), ("expert", self.expert),
                                 ("perception", self.perception)):
            needs = getattr(component.params, "required_views", lambda: ())()
            missing = [v for v in needs if not (camera.enabled and v in camera.views)]
            if missing:
                raise FieldError("sensors.camera.views", f"{where}.type {component.type!r} reads the "
                                 f"{missing[0]!r} camera: set sensors.camera.enabled: true and list {missing[0]!r} "
                                 "in sensors.camera.views")
            for sensor in getattr(component.params, "required_sensors", lambda: ())():
                if sensor not in self.sensors.enabled_names():
                    raise FieldError(f"sensors.{sensor}.enabled", f"{where}.type {component.type!r} reads "
                                     f"sensors.{sensor}: set sensors.{sensor}.enabled: true")
        for i, brake in enumerate(self.target.brakes):
            if brake.at_s > self.duration_s:
                raise FieldError(f"target.brakes[{i}].at_s", f"{brake.at_s} is after duration_s {self.duration_s}")

    @property
    def n_steps(self) -> int:
        return int(round(self.duration_s / self.step_s))

    @property
    def title(self) -> str:
        """What ran, for folder names and plot titles: the name, plus the network when an override
        changed it (`roundabout-grid6`)."""
        return self.label or self.name

    def to_dict(self) -> dict:
        return {f.name: _plain(getattr(self, f.name)) for f in dataclasses.fields(self)
                if f.name not in ("source", "label")}


def _plain(value):
    if hasattr(value, "to_dict"):
        return value.to_dict()
    if dataclasses.is_dataclass(value):
        return {f.name: _plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


# --------------------------------------------------------------------------------------------- loading

def load_scenario(path: str | Path, overrides: typing.Sequence[str] | typing.Mapping[str, Any] = ()) -> Scenario:
    """Read a scenario YAML, apply `a.b=value` overrides, resolve relative paths, validate."""
    path = Path(path)
    data = read_yaml_mapping(path, "scenario", "scenario keys at the top level")
    suite_keys = sorted(set(data) & {"base", "set", "matrix", "episodes"})  # no scenario has these
    if suite_keys:
        raise ScenarioError(f"{path}: this is a suite (it has {', '.join(suite_keys)}), not a scenario; "
                            f"run it with: cosim batch {path}")
    data = _resolve_paths(data, path.parent)
    file_network = data.get("network")
    # Paths given as overrides are the caller's: relative to the current folder, not the YAML's.
    items = overrides.items() if isinstance(overrides, typing.Mapping) else [parse_override(o) for o in overrides]
    items = [(key, _resolve_override_path(key, value)) for key, value in items]
    data = apply_overrides(data, dict(items))
    scenario = scenario_from_dict(data, source=str(path))
    keys = {key for key, _ in items}
    label = ""
    if "network" in keys and "name" not in keys and scenario.network != file_network:
        label = f"{scenario.name}-{network_tag(scenario.network)}"  # the network that ran, not the file's
    return dataclasses.replace(scenario, source=str(path), label=label)


def network_tag(network: str) -> str:
    """A short folder-safe name of a network reference: sumo:grid6 -> grid6, nets/a.net.xml -> a."""
    name = network.removeprefix("sumo:").rstrip("/\\").replace("\\", "/").rsplit("/", 1)[-1]
    for suffix in (".gz", ".xml", ".net"):
        name = name.removesuffix(suffix)
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._-")[:60] or "network"


def scenario_from_dict(data: dict, source: str = "<dict>") -> Scenario:
    try:
        return _build(Scenario, data, "")
    except FieldError as exc:
        raise ScenarioError(f"{source}: {exc}") from None


def parse_override(text: str) -> tuple[str, Any]:
    key, sep, raw = text.partition("=")
    if not sep or not key.strip():
        raise ScenarioError(f"--set {brief(text)}: expected KEY=VALUE, e.g. --set target.speed_factor=0.5")
    from .yamlio import MalformedYaml

    try:
        value = _yaml_loads(raw, f"--set {brief(key.strip(), 60)}") if raw.strip() else ""
    except MalformedYaml:
        value = raw  # not YAML: the text itself (e.g. a path with a colon)
    return key.strip(), value


def apply_overrides(data: dict, overrides) -> dict:
    """Return a copy of data with dotted-key overrides set (values parsed as YAML scalars)."""
    import copy

    data = copy.deepcopy(data)
    items = overrides.items() if isinstance(overrides, typing.Mapping) else (parse_override(o) for o in overrides)
    for key, value in items:
        node = data
        parts = key.split(".")
        for i, part in enumerate(parts[:-1]):
            child = node.get(part)
            if child is None:
                child = node[part] = {}
            if not isinstance(child, dict):
                raise ScenarioError(f"--set {key}: {'.'.join(parts[:i + 1])} is not a mapping")
            node = child
        node[parts[-1]] = value
    return data


# Keys whose values are paths: relative to the YAML file that wrote them (to the current folder for
# --set). "*" matches one component name (controller, expert, perception).
PATH_KEYS = ("network", "output.dir", "*.policy.pose", "*.policy.control", "*.policy.visibility",
             "*.pose_cnn.checkpoint")


def is_path_key(dotted: str) -> bool:
    parts = dotted.split(".")
    for pattern in PATH_KEYS:
        pp = pattern.split(".")
        if len(pp) == len(parts) and all(a == "*" or a == b for a, b in zip(pp, parts)):
            return True
    return False


def resolve_path_value(key: str, value, base: Path):
    """`value` made absolute against `base` if `key` is a path key and the value a relative path."""
    if not is_path_key(key) or not isinstance(value, str) or not value:
        return value
    if key == "network" and (value.startswith("sumo:") or not looks_like_path(value)):
        return value
    return str((Path(base) / value).resolve())


def _resolve_override_path(key: str, value):
    return resolve_path_value(key, value, Path.cwd())


def _resolve_paths(data: dict, base: Path, prefix: str = "") -> dict:
    for key, value in data.items():
        dotted = f"{prefix}{key}"
        if isinstance(value, dict):
            _resolve_paths(value, base, f"{dotted}.")
        else:
            data[key] = resolve_path_value(dotted, value, base)
    return data


def _type_name(tp) -> str:
    origin = typing.get_origin(tp)
    if origin is Literal:
        return " or ".join(repr(a) for a in typing.get_args(tp))
    if origin in (Union, types.UnionType):
        return " or ".join(_type_name(a) for a in typing.get_args(tp))
    if origin is tuple:
        return f"a list of {_type_name(typing.get_args(tp)[0])}"
    if dataclasses.is_dataclass(tp):
        return "a mapping"
    return {float: "a number", int: "an integer", str: "a string", bool: "true or false"}.get(tp, str(tp))


class _Mismatch(Exception):
    pass


_YAML11_EXPONENT = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+$")


def _convert(tp, value, path: str):
    origin = typing.get_origin(tp)
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, dict):
            raise _Mismatch
        return _build(tp, value, f"{path}.")
    if origin is Literal:
        if value not in typing.get_args(tp):
            raise _Mismatch
        return value
    if origin in (Union, types.UnionType):
        for arg in typing.get_args(tp):
            try:
                return _convert(arg, value, path)
            except _Mismatch:
                continue
        raise _Mismatch
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise _Mismatch
        (item_tp, *_rest) = typing.get_args(tp)
        return tuple(_convert_checked(item_tp, v, f"{path}[{i}]") for i, v in enumerate(value))
    if tp is bool:
        if not isinstance(value, bool):
            raise _Mismatch
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise _Mismatch
        return value
    if tp is float:
        if isinstance(value, str) and _YAML11_EXPONENT.match(value):
            value = float(value)  # PyYAML (YAML 1.1) reads 1e9 as a string; YAML 1.2 as a number
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise _Mismatch
        if value != value or value in (float("inf"), float("-inf")):
            raise _Mismatch
        return float(value)
    if tp is str:
        if not isinstance(value, str):
            raise _Mismatch
        return value
    raise TypeError(f"unsupported config type {tp}")


# ---------------------------------------------------------------------------------------------- ranges

@dataclass(frozen=True)
class Range:
    """A closed or half-open interval written as in mathematics: "[0, 2]", "(0, 30]", "[1, 179)"."""

    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False

    @classmethod
    def parse(cls, text: str) -> "Range":
        m = re.fullmatch(r"\s*([\[(])\s*([^,]+),\s*([^\])]+)\s*([\])])\s*", text)
        if not m:
            raise ValueError(f"not a range: {text!r}")
        return cls(float(m.group(2)), float(m.group(3)), m.group(1) == "(", m.group(4) == ")")

    def __contains__(self, x) -> bool:
        above = x > self.lo if self.lo_open else x >= self.lo
        below = x < self.hi if self.hi_open else x <= self.hi
        return bool(above and below)

    def __str__(self) -> str:
        def num(x: float) -> str:
            return str(int(x)) if x == int(x) else f"{x:g}"

        return f"{'(' if self.lo_open else '['}{num(self.lo)}, {num(self.hi)}{')' if self.hi_open else ']'}"


MAX_STEPS = 200_000  # steps per episode (3600 s at 0.02 s): the per-step log stays well under 1 GB

# The accepted range of every numeric config field, by config class name. They keep a machine alive
# (a 10^9 vehicles/h flow, a 10^5-step MPC horizon and a 10^6-px camera do not) and keep values
# physical; docs/scenarios.md lists them (tests/test_scenario.py checks that the two agree and that
# every numeric field has one). A plug-in's own section may instead give
# `field(default=..., metadata={"range": "[0, 1]"})`.
FIELD_RANGES: dict[str, dict[str, str]] = {
    "Scenario": {"seed": "[0, 2147483647]", "duration_s": "(0, 14400]", "step_s": "[0.001, 1]"},
    "TargetConfig": {"speed_factor": "(0, 2]", "length_m": "[1, 20]", "width_m": "[0.5, 5]",
                     "max_accel_mps2": "(0, 20]", "max_decel_mps2": "(0, 30]", "min_route_m": "(0, 100000]",
                     "route_candidates": "[1, 100]"},
    "BrakeEvent": {"at_s": "[0, 14400]", "decel_mps2": "(0, 30]", "hold_s": "[0, 3600]"},
    "TrafficConfig": {"vehicles_per_hour": "[0, 10000]", "speed_factor": "(0, 2]"},
    "EgoConfig": {"initial_gap_m": "(0, 200]", "width_m": "[0.5, 5]"},
    "PaperModelParams": {"length_m": "[0.5, 20]", "accel_per_throttle_mps2": "(0, 50]", "steer_gain_rad": "(0, 20]",
                         "drag_per_s": "[0, 100]", "mass_kg": "[100, 100000]"},
    "BicycleParams": {"length_m": "[0.5, 20]", "wheelbase_m": "[0.3, 20]", "max_accel_mps2": "(0, 20]",
                      "max_brake_mps2": "(0, 30]", "max_steer_rad": "(0, 1.5]", "max_steer_rate_radps": "(0, 20]",
                      "drag_per_s": "[0, 10]", "mass_kg": "[100, 100000]"},
    "PerturbationConfig": {"level": "[0, 5]", "period_frames": "[1, 100000]", "duration_frames": "[0, 100000]",
                           "start_frame": "[0, 100000]"},
    "MetricsConfig": {"lost_distance_m": "(0, 1000]", "lost_ego_speed_mps": "[0, 50]",
                      "lost_target_speed_mps": "[0, 50]", "max_lost_frames": "[1, 1000000]"},
    "OutputConfig": {"dataset_every_frames": "[1, 100000]"},
    "PolicyConfig": {"track_fov_deg": "(0, 180]", "track_gate_m": "(0, 100]", "track_reacquire_s": "[0, 60]",
                     "track_max_coast_s": "(0, 600]", "track_turn_window_s": "(0, 60]",
                     "track_max_turn_deg": "(0, 360]", "track_min_visibility": "[0, 1]",
                     "gaze_max_deg": "[0, 90]", "gaze_deadband_deg": "[0, 90)"},
    "MPCConfig": {"trail_spacing_m": "(0, 10]", "trail_lateral_weight": "[0, 1000000]",
                  "relinearise_yaw_rad": "[0, 10]", "horizon_steps": "[1, 100]", "dt_s": "[0.01, 1]",
                  "safe_distance_gain_per_mps": "[0, 10]", "heading_blend": "[0, 10]",
                  "safe_distance_length_m": "[0, 50]", "position_weight": "[0, 1000000]",
                  "range_weight": "[0, 1000000]", "yaw_weight": "[0, 1000000]", "clearance_m": "[0, 50]",
                  "target_brake_mps2": "[0, 30]", "clearance_weight": "[0, 1000000]",
                  "velocity_weight": "[0, 1000000]", "steer_rate_weight": "[0, 1000000]",
                  "throttle_rate_weight": "[0, 1000000]", "max_steer_rate_per_s": "(0, 100]",
                  "sqp_iterations": "[1, 20]", "cold_start_sqp_iterations": "[1, 50]",
                  "trust_region_yaw_rad": "[0, 10]", "fallback_brake_fraction": "[0, 1]"},
    "CameraConfig": {"width_px": "[8, 4096]", "height_px": "[8, 4096]", "fov_deg": "[1, 179)",
                     "mount_height_m": "[0, 20]", "mount_forward_m": "[-20, 20]", "log_every_frames": "[0, 100000]",
                     "pitch_deg": "[-60, 60]", "stereo_baseline_m": "(0, 10]", "rig_lateral_m": "(0, 10]",
                     "policy_width_px": "[8, 1024]", "policy_height_px": "[8, 1024]",
                     "policy_crop_width_px": "[0, 4096]", "policy_crop_height_px": "[0, 4096]",
                     "draw_distance_m": "[10, 5000]", "detail_distance_m": "[0, 5000]"},
    "LidarConfig": {"channels": "[1, 256]", "upper_fov_deg": "[-90, 90]", "lower_fov_deg": "[-90, 90]",
                    "azimuth_steps": "[1, 8192]", "range_m": "(0, 500]", "min_range_m": "[0, 100]",
                    "rate_hz": "(0, 100]", "mount_height_m": "[0, 20]", "mount_forward_m": "[-20, 20]",
                    "range_noise_m": "[0, 10]", "dropout": "[0, 1]"},
    "DetectorConfig": {"ground_clearance_m": "[0, 5]", "ceiling_margin_m": "[0, 5]", "max_point_height_m": "(0, 20]", "ground_inlier_m": "(0, 5]",
                       "cell_m": "[0.01, 5]", "cluster_radius_m": "(0, 10]", "min_points": "[1, 100000]",
                       "min_top_m": "[0, 10]", "max_top_m": "(0, 20]", "min_extent_m": "[0, 20]",
                       "body_band_m": "[0, 10]", "min_body_extent_m": "[0, 20]", "max_length_m": "(0, 50]",
                       "max_width_m": "(0, 20]", "prior_length_m": "(0, 50]", "prior_width_m": "(0, 20]",
                       "closeness_floor_m": "[0, 10]", "max_distance_m": "(0, 500]", "min_forward_m": "[-100, 100]",
                       "gate_m": "(0, 100]", "coast_frames": "[0, 10000]", "position_noise_m": "[0, 100]",
                       "accel_noise_mps2": "[0, 100]", "yaw_gain": "[0, 1]", "yaw_rate_gain": "[0, 1]"},
}


def field_range(cls, name: str):
    """The declared Range of a config field (None if it has none)."""
    for f in dataclasses.fields(cls):
        if f.name == name and "range" in f.metadata:
            return Range.parse(f.metadata["range"])
    text = FIELD_RANGES.get(cls.__name__, {}).get(name)
    return Range.parse(text) if text else None


def check_range(cls, name: str, value, path: str) -> None:
    """FieldError (exit 2) if a numeric value, or a number in a list, lies outside the field's range."""
    rng = field_range(cls, name)
    if rng is None:
        return
    values = value if isinstance(value, tuple) else (value,)
    for v in values:
        if isinstance(v, (int, float)) and not isinstance(v, bool) and v not in rng:
            raise FieldError(path, f"must be in {rng}, got {brief(v)}")


def _convert_checked(tp, value, path: str):
    try:
        return _convert(tp, value, path)
    except _Mismatch:
        raise FieldError(path, f"expected {_type_name(tp)}, got {brief(value)}") from None


def _build(cls, data: dict, prefix: str):
    if hasattr(cls, "_from_mapping"):  # registry-backed sections (controller, expert, perception, sensors)
        try:
            return cls._from_mapping(data, prefix)
        except FieldError as exc:
            if exc.field.startswith(prefix):
                raise
            raise FieldError(f"{prefix}{exc.field}", exc.detail) from None
    hints = typing.get_type_hints(cls)
    # source and label: set by the loader, never by the file
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init and f.name not in ("source", "label")}
    kwargs = {}
    for key, value in data.items():
        dotted = f"{prefix}{key}"
        if key not in fields:
            dotted = f"{prefix}{brief_key(key)}"
            close = difflib.get_close_matches(str(key)[:100], list(fields), n=1, cutoff=0.5)
            hint = f"; did you mean '{prefix}{close[0]}'?" if close else f"; valid keys: {', '.join(fields)}"
            raise FieldError(dotted, f"unknown key{hint}")
        kwargs[key] = _convert_checked(hints[key], value, dotted)
        check_range(cls, key, kwargs[key], dotted)
    missing = [name for name, f in fields.items() if name not in kwargs
               and f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
    if missing:
        raise FieldError(f"{prefix}{missing[0]}", "required key is missing")
    try:
        return cls(**kwargs)
    except FieldError as exc:
        if exc.field.startswith(prefix):
            raise
        raise FieldError(f"{prefix}{exc.field}", exc.detail) from None
