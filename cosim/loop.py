"""run_episode: the few lines that wire the stages, one per stage.

    scenario → traffic (SUMO target) → ego → sensors → perception → controller → metrics
"""

from __future__ import annotations

import math
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from . import metrics
from .controllers import make_controller
from .ego import Control, EgoState, make_model
from .infractions import InfractionMonitor
from .networks import resolve_network
from .perception import make_perception
from .perturbation import Perturber
from .record import EpisodeLog
from .roadmap import RoadMap
from .scenario import Scenario
from .traffic import Traffic
from .world import WorldSnapshot


@dataclass
class EpisodeResult:
    """What one episode produced: summary metrics, the per-step log, events and timings."""

    scenario: Scenario
    net_path: Path
    summary: dict
    log: dict[str, np.ndarray]
    target_track: dict[str, np.ndarray]  # the target for the whole duration (continues after an early end)
    events: list = field(default_factory=list)
    timings: dict = field(default_factory=dict)
    frames: dict[int, dict[str, np.ndarray]] = field(default_factory=dict)  # logged camera frames

    @property
    def status(self) -> str:
        return self.summary["status"]


FrameHook = Callable[[WorldSnapshot, dict], None]


def run_episode(scenario: Scenario, work_dir: Path, progress: bool = False,
                frame_hook: Optional[FrameHook] = None, stop_at_frame: Optional[int] = None,
                collect_solve_times: bool = False) -> EpisodeResult:
    """Run one pursuit episode. `work_dir` receives SUMO's log; nothing else is written here."""
    net = resolve_network(scenario.network)
    model = make_model(scenario.ego.model, scenario.ego.params)
    controller = make_controller(scenario, model)
    perception = make_perception(scenario.controller.perception)
    roadmap = RoadMap.from_net(net.path)
    ego_monitor, target_monitor = InfractionMonitor(roadmap), InfractionMonitor(roadmap)
    lost = metrics.LostTracker(scenario.metrics)
    perturber = Perturber(scenario.perturbation, scenario.ego.mass_kg, np.random.default_rng([scenario.seed, 2]))
    sensors = _make_sensors(scenario, net.path, Path(work_dir))
    n_steps, dt = scenario.n_steps, scenario.step_s
    log, target_track = EpisodeLog(), EpisodeLog()
    solve_ms, solver_ms, render_ms = [], [], []
    status, frames_survived = "completed", n_steps
    wall_start = time.perf_counter()
    bar = _progress_bar(n_steps, scenario.name, progress)
    try:
        with Traffic(scenario, net.path, Path(work_dir) / "sumo.log", random_edges=roadmap.passenger_core) as traffic:
            ego = traffic.ego_start
            frame = 0
            for frame in range(n_steps):
                world = traffic.snapshot(frame, ego)
                if world.target is None:
                    status, frames_survived = _target_gone_status(traffic.status.state, frame, n_steps,
                                                                  scenario.target.route == "random")
                    break
                ego_events = ego_monitor.update(frame, world.ego, world.others + (world.target,), world.tls_states)
                target_monitor.update(frame, world.target, world.others + (world.ego,), world.tls_states)
                gap = math.hypot(world.target.x - ego.x, world.target.y - ego.y)
                was_lost = lost.update(gap, ego.v, world.target.v)

                images = {}
                if sensors:
                    t0 = time.perf_counter()
                    images = sensors.capture(world)
                    render_ms.append((time.perf_counter() - t0) * 1e3)
                obs = perception.observe(world, ego, images)
                u = controller.act(obs)
                result = getattr(controller, "last_result", None)
                if result is not None:
                    solve_ms.append(result.solve_time_s * 1e3)
                    solver_ms.append(result.solver_time_s * 1e3)
                if frame_hook is not None:
                    frame_hook(world, images)

                pushed, impulse = perturber.apply(ego, frame)
                _log_row(log, world, ego, u, result, was_lost, impulse, ego_events)
                _track_row(target_track, world)
                if lost.ended:
                    status, frames_survived = "lost", frame + 1
                    break
                if stop_at_frame is not None and frame >= stop_at_frame:
                    status, frames_survived = "stopped", frame + 1
                    break
                ego = model.step(pushed, u, dt)
                traffic.mirror_ego(ego)
                traffic.step()
                bar.update(1)
            # The distance-based RC needs the target's whole path, so the target drives on alone.
            if status in ("lost",):
                traffic.remove_ego()
                for k in range(frame + 1, n_steps):
                    traffic.step()
                    target = traffic.target_state()
                    if target is None:
                        break
                    _track_row(target_track, WorldSnapshot(k, k * dt, world.ego, target))
            teleports = traffic.teleports
    finally:
        bar.close()
        if sensors:
            sensors.close()
    wall_s = time.perf_counter() - wall_start

    arrays, track = log.arrays(), target_track.arrays()
    summary = _summarize(scenario, model, arrays, track, status, frames_survived, n_steps,
                         ego_monitor, target_monitor, controller)
    summary.update(teleports=int(teleports), network_path=str(net.path))
    timings = {  # kept out of the summary, which depends on the seed only
        "wall_time_s": wall_s,
        "mpc_step_ms_median": float(np.median(solve_ms)) if solve_ms else None,
        "solver_ms_median": float(np.median(solver_ms)) if solver_ms else None,
        "render_ms_median": float(np.median(render_ms)) if render_ms else None,
        "steps_per_s": log.n / wall_s if wall_s > 0 else None,
    }
    if collect_solve_times:
        timings.update(mpc_step_ms_all=solve_ms, solver_ms_all=solver_ms)
    return EpisodeResult(scenario=scenario, net_path=net.path, summary=summary, log=arrays, target_track=track,
                         events=list(ego_monitor.events), timings=timings,
                         frames=sensors.logged_frames if sensors else {})


def _target_gone_status(state: str, frame: int, n_steps: int, random_route: bool) -> tuple[str, int]:
    if state == "target_arrived" and not random_route:  # the given route is done: nothing left to pursue
        return "completed", n_steps
    return state, frame  # a random route that ran out, a teleport or a vanished target


def _log_row(log: EpisodeLog, world: WorldSnapshot, ego: EgoState, u: Control, result, was_lost: bool,
             impulse, ego_events) -> None:
    t = world.target
    log.append(
        frame=world.frame, time_s=world.time_s,
        ego_x=ego.x, ego_y=ego.y, ego_yaw=ego.yaw, ego_v=ego.v,
        target_x=t.x, target_y=t.y, target_yaw=t.yaw, target_v=t.v, target_accel=t.accel_mps2,
        throttle=u.throttle, steer=u.steer,
        label_throttle=u.throttle, label_steer=u.steer,
        mpc_ok=bool(result.ok) if result is not None else True,
        gap_m=math.hypot(t.x - ego.x, t.y - ego.y), lost=was_lost,
        impulse_x_ns=impulse[0] if impulse else 0.0, impulse_y_ns=impulse[1] if impulse else 0.0,
        n_traffic=len(world.others),
        collision=bool(ego_events.collided_with or ego_events.collision_static),
        lane_invasion=bool(ego_events.lane_invasions), on_road=bool(ego_events.on_road),
    )


def _track_row(track: EpisodeLog, world: WorldSnapshot) -> None:
    t = world.target
    track.append(frame=world.frame, x=t.x, y=t.y, yaw=t.yaw, v=t.v)


def _summarize(scenario, model, log, track, status, frames_survived, n_steps, ego_monitor, target_monitor,
               controller) -> dict:
    v_final = float(track["v"][-1]) if len(track.get("v", [])) else 0.0
    mpc = scenario.controller.mpc
    length_m = mpc.safe_distance_length_m or scenario.ego.length_m  # the MPC's L (0: the ego's length)
    end_gap_m = length_m * (1.0 + mpc.safe_distance_gain_per_mps * v_final)
    summary = metrics.summarize_episode(
        ego_xyyaw=np.stack([log["ego_x"], log["ego_y"], log["ego_yaw"]], axis=1),
        ego_v=log["ego_v"], ego_controls=np.stack([log["throttle"], log["steer"]], axis=1),
        target_xyyawv=np.stack([track["x"], track["y"], track["yaw"], track["v"]], axis=1),
        frames_survived=frames_survived, total_frames=n_steps,
        ego_counts=ego_monitor.counts, target_counts=target_monitor.counts,
        end_gap_m=end_gap_m, model=model, dt=scenario.step_s)
    summary.update(status=status, seed=scenario.seed, scenario=scenario.name, network=scenario.network,
                   controller=scenario.controller.type, perturbation_level=scenario.perturbation.level,
                   frames=int(len(log["frame"])), total_frames=n_steps,
                   mpc_failures=int(getattr(controller, "failures", 0)))
    return summary


class _NoBar:
    def update(self, n):
        pass

    def close(self):
        pass


def _progress_bar(total: int, name: str, enabled: bool):
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    # A dup of the terminal's stderr: SUMO's stderr is redirected to its log while it runs.
    console = os.fdopen(os.dup(sys.stderr.fileno()), "w")
    return _ClosingBar(tqdm(total=total, desc=name, unit="step", file=console, leave=False, dynamic_ncols=True),
                       console)


class _ClosingBar:
    def __init__(self, bar, console):
        self._bar, self._console = bar, console

    def update(self, n):
        self._bar.update(n)

    def close(self):
        self._bar.close()
        self._console.close()


def _make_sensors(scenario: Scenario, net_path: Path, work_dir: Path):
    if not scenario.sensors.camera.enabled and not scenario.output.video:
        return None
    from .sensors import CameraSensors  # lazy: GL only when a scenario asks for a camera

    return CameraSensors(scenario, net_path, work_dir)
