"""Episode: one pursuit you can step. `reset() -> Observation`, `step(control) -> StepResult`.

    with cosim.Episode(scenario) as ep:
        obs = ep.reset()
        while True:
            r = ep.step(my_controller.act(obs))
            if r.done:
                break
            obs = r.observation
        print(ep.summary()["route_completion"])

It owns the traffic adapter (SUMO), the ego model, the perturber, the infraction monitors, the
lost-target tracker, the sensors and the perception; controllers stay outside, so any driver (the
`run_episode` loop, a Gymnasium agent, a trainer) can act. SUMO is closed as soon as the episode
ends; GL when the episode is closed (also on garbage collection or leaving a `with` block).
"""

from __future__ import annotations

import math
import shutil
import tempfile
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Mapping, Optional

import numpy as np

from . import metrics
from .ego import Control, EgoState, make_model
from .errors import ScenarioError
from .infractions import InfractionEvents, InfractionMonitor
from .interfaces import BuildContext, Controller, Sensor
from .networks import resolve_network
from .perception import make_perception
from .perturbation import Perturber
from .record import EpisodeLog
from .roadmap import RoadMap
from .scenario import Scenario
from .world import Observation, WorldSnapshot

RUNNING = "running"
STAGES = ("traffic", "ego", "infractions", "render", "perception")


@dataclass
class StepResult:
    """What one `step` produced.

    observation: the next observation (None once done); world: the snapshot of the next frame (the
    last one seen when done); events: the ego's infractions at that frame; info: the row logged for
    the frame just stepped (deterministic values) plus `timings_ms` of this step."""

    observation: Optional[Observation]
    world: Optional[WorldSnapshot]
    events: Optional[InfractionEvents]
    done: bool
    status: str
    info: dict = field(default_factory=dict)


class Episode:
    def __init__(self, scenario: Scenario, work_dir: Optional[Path | str] = None):
        self.scenario = scenario
        self.net_path = resolve_network(scenario.network).path
        self.model = make_model(scenario.ego.model, scenario.ego.params)
        self.roadmap = RoadMap.from_net(self.net_path)
        self._own_work_dir = work_dir is None
        self.work_dir = Path(tempfile.mkdtemp(prefix="cosim-episode-")) if work_dir is None else Path(work_dir)
        self.context = self._context(scenario)
        self.perception = make_perception(scenario.perception, self.context)
        self.sensors: dict[str, Sensor] = {}
        self._sensor_seed: Optional[int] = None
        self._traffic = None
        self._closed = False
        self._started = False
        self.status = RUNNING
        self.frame = 0

    # ------------------------------------------------------------------ lifecycle
    def _context(self, scenario: Scenario) -> BuildContext:
        return BuildContext(model=self.model, step_s=scenario.step_s, seed=scenario.seed, net_path=self.net_path,
                            work_dir=self.work_dir, ego_length_m=scenario.ego.length_m,
                            ego_width_m=scenario.ego.width_m, video=scenario.output.video,
                            camera=scenario.sensors.camera if scenario.sensors.camera.enabled else None)

    def _build_sensors(self) -> None:
        """Sensors that are enabled (the camera also when a video is asked for), built once per seed."""
        s = self.scenario
        if self._sensor_seed == s.seed:
            return
        self._close_sensors()
        from .registry import get

        names = list(s.sensors.enabled_names())
        if s.output.video and "camera" not in names:
            names.append("camera")
        for name in names:
            self.sensors[name] = get("sensor", name, field=f"sensors.{name}").create(s.sensors.section(name),
                                                                                      self.context)
        self._sensor_seed = s.seed

    def reset(self, seed: Optional[int] = None) -> Observation:
        """Start (or restart) the episode at frame 0 and return its first observation."""
        from .traffic import Traffic

        if self._closed:
            raise ScenarioError("this episode is closed; create a new Episode")
        self._close_traffic()
        if seed is not None and seed != self.scenario.seed:
            self.scenario = replace(self.scenario, seed=int(seed))
            self.context = self._context(self.scenario)
        s = self.scenario
        self._build_sensors()
        self.perception.reset()
        self.ego_monitor, self.target_monitor = InfractionMonitor(self.roadmap), InfractionMonitor(self.roadmap)
        self.lost = metrics.LostTracker(s.metrics)
        self.perturber = Perturber(s.perturbation, s.ego.mass_kg, np.random.default_rng([s.seed, 2]))
        self._log, self._track = EpisodeLog(), EpisodeLog()
        self.timings: dict[str, list[float]] = {"render_ms": []}
        self.stage_s = dict.fromkeys(STAGES, 0.0)  # wall time per stage, for `cosim bench env`
        self.status, self.frames_survived, self.teleports = RUNNING, s.n_steps, 0
        self.wall_start = time.perf_counter()
        traffic = Traffic(s, self.net_path, self.work_dir / "sumo.log", route_graph=self.roadmap.route_graph)
        traffic.start()
        self._traffic = traffic
        self._started = True
        self.ego = traffic.ego_start
        self.frame = 0
        self._observe()
        if self.status != RUNNING:  # no target at frame 0
            return Observation(frame=0, time_s=0.0, ego=self.ego, target_estimate=None)
        return self.observation

    def close(self) -> None:
        """Close SUMO and GL; idempotent."""
        if self._closed:
            return
        self._closed = True
        self._close_traffic()
        self._close_sensors()
        if self._own_work_dir:
            shutil.rmtree(self.work_dir, ignore_errors=True)

    def _close_traffic(self) -> None:
        if self._traffic is not None:
            self.teleports = self._traffic.teleports
            self._traffic.close()
            self._traffic = None

    def _close_sensors(self) -> None:
        for sensor in self.sensors.values():
            sensor.close()
        self.sensors = {}
        self._sensor_seed = None

    def __enter__(self) -> "Episode":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    # ------------------------------------------------------------------ per step
    @property
    def done(self) -> bool:
        return self.status != RUNNING

    def _observe(self) -> None:
        """Read the world at self.frame; judge infractions and the lost rule; capture; perceive."""
        s, traffic, frame, clock = self.scenario, self._traffic, self.frame, self.stage_s
        t0 = time.perf_counter()
        world = traffic.snapshot(frame, self.ego)
        self.world = world
        t1 = time.perf_counter()
        clock["traffic"] += t1 - t0
        if world.target is None:
            self.status, self.frames_survived = _target_gone_status(
                traffic.status.state, frame, s.n_steps, s.target.route == "random")
            self.events = None
            self.observation = None
            self._close_traffic()
            return
        self.events = self.ego_monitor.update(frame, world.ego, world.others + (world.target,), world.tls_states)
        self.target_monitor.update(frame, world.target, world.others + (world.ego,), world.tls_states)
        self.gap_m = math.hypot(world.target.x - self.ego.x, world.target.y - self.ego.y)
        self.was_lost = self.lost.update(self.gap_m, self.ego.v, world.target.v)
        t2 = time.perf_counter()
        clock["infractions"] += t2 - t1
        data: dict[str, np.ndarray] = {}
        if self.sensors:
            for sensor in self.sensors.values():
                data.update(sensor.capture(world))
            self.timings["render_ms"].append((time.perf_counter() - t2) * 1e3)
        t3 = time.perf_counter()
        clock["render"] += t3 - t2
        self.sensor_data = data
        self.observation = self.perception.observe(world, self.ego, data)
        clock["perception"] += time.perf_counter() - t3

    def step(self, control: Control, *, label: Optional[Control] = None,
             diagnostics: Optional[Mapping[str, Any]] = None) -> StepResult:
        """Apply `control` for one step. `label` (default: the control) is logged as the expert's
        label; `diagnostics` (a controller's info()) are logged too: `*_ms` keys as timings."""
        if not self._started:
            raise ScenarioError("call reset() before step()")
        if self.done:
            raise ScenarioError(f"the episode has ended ({self.status}); call reset()")
        control = Control(float(control.throttle), float(control.steer))
        label = control if label is None else label
        extra: dict[str, Any] = {}
        step_timings: dict[str, float] = {}
        for source in (self.perception.info(), diagnostics or {}):
            for key, value in source.items():
                if key.endswith("_ms"):
                    step_timings[key] = float(value)
                    self.timings.setdefault(key, []).append(float(value))
                else:
                    extra[key] = value
        world, frame = self.world, self.frame
        pushed, impulse = self.perturber.apply(self.ego, frame)
        row = _log_row(world, self.ego, control, label, extra, self.gap_m, self.was_lost, impulse, self.events)
        self._log.append(**row)
        self._track.append(frame=world.frame, x=world.target.x, y=world.target.y, yaw=world.target.yaw,
                           v=world.target.v)
        if self.lost.ended:
            self.status, self.frames_survived = "lost", frame + 1
            self._drive_target_alone(frame)
        else:
            t0 = time.perf_counter()
            self.ego = self.model.step(pushed, control, self.scenario.step_s)
            t1 = time.perf_counter()
            self._traffic.mirror_ego(self.ego)
            self._traffic.step()
            self.stage_s["ego"] += t1 - t0
            self.stage_s["traffic"] += time.perf_counter() - t1
            self.frame = frame + 1
            if self.frame >= self.scenario.n_steps:
                self.status, self.frames_survived = "completed", self.scenario.n_steps
                self._close_traffic()
            else:
                self._observe()
        return StepResult(observation=self.observation if not self.done else None, world=self.world,
                          events=self.events if not self.done else None, done=self.done, status=self.status,
                          info={**row, "timings_ms": step_timings})

    def _drive_target_alone(self, frame: int) -> None:
        """The distance-based RC needs the target's whole path, so the target drives on alone."""
        traffic, s, last = self._traffic, self.scenario, self.world
        traffic.remove_ego()
        for k in range(frame + 1, s.n_steps):
            traffic.step()
            target = traffic.target_state()
            if target is None:
                break
            self._track.append(frame=k, x=target.x, y=target.y, yaw=target.yaw, v=target.v)
        self.world = last
        self._close_traffic()

    # ------------------------------------------------------------------ results
    @property
    def log(self) -> dict[str, np.ndarray]:
        return self._log.arrays()

    @property
    def target_track(self) -> dict[str, np.ndarray]:
        return self._track.arrays()

    @property
    def steps_logged(self) -> int:
        return self._log.n

    def summary(self, controller: Optional[Controller] = None) -> dict:
        """The paper's metrics over what ran (a finished episode, or the frames so far).

        `controller` (the driver) gives the follow distance for the distance-based RC and its own
        episode counts (e.g. mpc_failures); without one the scenario's MPC reference is used."""
        s = self.scenario
        log, track = self.log, self.target_track
        if not len(log.get("frame", ())):
            raise ScenarioError("no step was taken: nothing to score")
        v_final = float(track["v"][-1]) if len(track.get("v", [])) else 0.0
        end_gap = controller.follow_distance_m(v_final) if controller is not None else None
        if end_gap is None:  # the MPC's d_safe = L (1 + w1 v), as the scenario configures it
            mpc = s.controller.mpc
            end_gap = (mpc.safe_distance_length_m or s.ego.length_m) * (1.0 + mpc.safe_distance_gain_per_mps * v_final)
        frames_survived = self.frames_survived if self.done else self.lost.frames_survived
        summary = metrics.summarize_episode(
            ego_xyyaw=np.stack([log["ego_x"], log["ego_y"], log["ego_yaw"]], axis=1),
            ego_v=log["ego_v"], ego_controls=np.stack([log["throttle"], log["steer"]], axis=1),
            target_xyyawv=np.stack([track["x"], track["y"], track["yaw"], track["v"]], axis=1),
            frames_survived=frames_survived, total_frames=s.n_steps,
            ego_counts=self.ego_monitor.counts, target_counts=self.target_monitor.counts,
            end_gap_m=end_gap, model=self.model, dt=s.step_s)
        summary.update(status=self.status, seed=s.seed, scenario=s.name, network=s.network,
                       controller=s.controller.type, perturbation_level=s.perturbation.level,
                       frames=int(len(log["frame"])), total_frames=s.n_steps, mpc_failures=0)
        if controller is not None:
            summary.update(controller.episode_stats())
        teleports = self._traffic.teleports if self._traffic is not None else self.teleports
        summary.update(teleports=int(teleports), network_path=str(self.net_path))
        return summary

    def target_route_ahead(self) -> tuple[str, ...]:
        """The target's remaining route edges, its current edge first; () once it is gone."""
        traffic = self._traffic
        if traffic is None or traffic.status.state != "running":
            return ()
        return traffic.target_route_ahead()

    @property
    def events_list(self) -> list:
        return list(self.ego_monitor.events)


def _target_gone_status(state: str, frame: int, n_steps: int, random_route: bool) -> tuple[str, int]:
    if state == "target_arrived" and not random_route:  # the given route is done: nothing left to pursue
        return "completed", n_steps
    return state, frame  # a random route that ran out, a teleport or a vanished target


def _log_row(world: WorldSnapshot, ego: EgoState, u: Control, label: Control, extra: Mapping[str, Any],
             gap_m: float, was_lost: bool, impulse, ego_events) -> dict:
    t = world.target
    return dict(
        frame=world.frame, time_s=world.time_s,
        ego_x=ego.x, ego_y=ego.y, ego_yaw=ego.yaw, ego_v=ego.v,
        target_x=t.x, target_y=t.y, target_yaw=t.yaw, target_v=t.v, target_accel=t.accel_mps2,
        throttle=u.throttle, steer=u.steer,
        label_throttle=float(label.throttle), label_steer=float(label.steer),
        **extra,
        gap_m=gap_m, lost=was_lost,
        impulse_x_ns=impulse[0] if impulse else 0.0, impulse_y_ns=impulse[1] if impulse else 0.0,
        n_traffic=len(world.others),
        collision=bool(ego_events.collided_with or ego_events.collision_static),
        lane_invasion=bool(ego_events.lane_invasions), on_road=bool(ego_events.on_road),
    )
