"""run_episode: the driver over `cosim.Episode` that the CLI and the batch runner use.

    scenario → traffic (SUMO target) → ego → sensors → perception → controller (+ expert) → metrics
"""

from __future__ import annotations

import math
import os
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from .controllers import make_controller
from .episode import Episode
from .errors import CosimError, ScoringError
from .interfaces import Controller
from .record import FCD_FILE, REPLAY_ROUTES, ReplayRecorder, write_fcd
from .scenario import Scenario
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


def build_controllers(scenario: Scenario, episode: Episode) -> tuple[Controller, Optional[Controller]]:
    """The driver and (optionally) the expert the scenario names, each built from its own section."""
    driver = make_controller(scenario.controller, episode.context)
    expert = make_controller(scenario.expert, episode.context) if scenario.expert.enabled else None
    return driver, expert


def run_episode(scenario: Scenario, work_dir: Path, progress: bool = False,
                frame_hook: Optional[FrameHook] = None, stop_at_frame: Optional[int] = None,
                collect_solve_times: bool = False,
                on_log: Optional[Callable[[dict, dict], None]] = None) -> EpisodeResult:
    """Run one pursuit episode: a short driver over `Episode` that feeds the recorders (per-step log
    inside the episode, logged camera frames, video, SUMO replay). `work_dir` receives SUMO's log, the
    replay routes and fcd.xml (cosim.record) and the video."""
    bar = _progress_bar(scenario.n_steps, scenario.name, progress)
    frames: dict[int, dict[str, np.ndarray]] = {}
    video = None
    try:
        with Episode(scenario, work_dir) as episode:
            driver, expert = build_controllers(scenario, episode)
            replay = ReplayRecorder(scenario, episode.roadmap)
            if scenario.output.video:
                from .render.video import EpisodeVideo

                video = EpisodeVideo(Path(work_dir) / "video.mp4", fps=1.0 / scenario.step_s, net_path=episode.net_path)
            driver.reset()
            if expert is not None:
                expert.reset()
            obs = episode.reset()
            every = scenario.sensors.camera.log_every_frames if "camera" in episode.sensors else 0
            while not episode.done:
                world, data = episode.world, episode.sensor_data
                u = driver.act(obs)
                diagnostics = dict(driver.info())
                label = None
                if expert is not None:
                    label = expert.act(obs)  # sees the same observation; logged, never applied
                    diagnostics.update({f"expert_{k}": v for k, v in expert.info().items()})
                if frame_hook is not None:
                    frame_hook(world, data)
                replay.observe(world)
                if every and world.frame % every == 0:
                    frames[world.frame] = {"rgb": data["main"].copy()}
                if video is not None:
                    video.add(world, episode.sensors["camera"].last_frames["main"], episode.target_route_ahead(),
                              lidar=data.get("lidar"))
                result = episode.step(u, label=label, diagnostics=diagnostics)
                if not result.done and stop_at_frame is not None and world.frame >= stop_at_frame:
                    episode.status = "stopped"
                    episode.frames_survived = world.frame + 1
                    break
                bar.update(1)
                obs = result.observation
            if on_log is not None:  # the per-step log first: a scoring failure must not lose the run
                on_log(episode.log, episode.target_track)
            try:
                summary = episode.summary(driver)
            except CosimError:
                raise
            except Exception as exc:
                raise ScoringError(f"{type(exc).__name__}: {exc}") from exc
            replay.write_routes(Path(work_dir) / REPLAY_ROUTES)
            write_fcd(Path(work_dir) / FCD_FILE, episode.log, episode.target_track, scenario.step_s,
                      scenario.ego.length_m, scenario.target.length_m)
            wall_s = time.perf_counter() - episode.wall_start
            timings = _timings(episode.timings, wall_s, episode.steps_logged, collect_solve_times)
            return EpisodeResult(scenario=scenario, net_path=episode.net_path, summary=summary, log=episode.log,
                                 target_track=episode.target_track, events=episode.events_list, timings=timings,
                                 frames=frames)
    finally:
        bar.close()
        if video is not None:
            video.close()


def _timings(series: dict[str, list[float]], wall_s: float, steps: int, keep_all: bool) -> dict:
    """Medians of every *_ms series (kept out of the summary, which depends on the seed only)."""
    def median(key):
        values = np.asarray(series.get(key, []), dtype=float)
        values = values[np.isfinite(values)]
        return float(np.median(values)) if len(values) else None

    out = {"wall_time_s": wall_s, "steps_per_s": steps / wall_s if wall_s > 0 else None}
    for key in ("mpc_step_ms", "solver_ms", "render_ms", *series):  # the first three always present
        out[f"{key}_median"] = median(key)
        if keep_all:
            out[f"{key}_all"] = [v for v in series.get(key, []) if math.isfinite(v)]
    return out


class _NoBar:
    def update(self, n):
        pass

    def close(self):
        pass


def _progress_bar(total: int, name: str, enabled: bool):
    """A bar on a terminal, a line every few seconds otherwise (cosim.progress)."""
    if not enabled:
        return _NoBar()
    from .progress import Progress

    # A dup of stderr: SUMO's stderr (fd 2) is redirected to its log while libsumo runs.
    try:
        console = os.fdopen(os.dup(sys.stderr.fileno()), "w")
    except (AttributeError, OSError, ValueError):  # a stream without a descriptor (captured output)
        return Progress(total, name, "step", stream=sys.stderr)
    return _ClosingBar(Progress(total, name, "step", stream=console), console)


class _ClosingBar:
    def __init__(self, bar, console):
        self._bar, self._console = bar, console

    def update(self, n):
        self._bar.update(n)

    def close(self):
        self._bar.close()
        self._console.close()


def render_moment(scenario: Scenario, at_s: float, out_dir: Path) -> list[Path]:
    """Step the scenario (no rendering) to the frame at `at_s`, then render the camera there."""
    from .errors import ScenarioError

    if not 0 <= at_s <= scenario.duration_s:
        raise ScenarioError(f"--at: {at_s} is outside the scenario's duration [0, {scenario.duration_s}] s")
    frame = min(scenario.n_steps - 1, int(round(at_s / scenario.step_s)))
    camera = scenario.sensors.camera
    try:  # step without rendering, unless the driver itself looks through the camera (a learned policy)
        quiet = replace(scenario, sensors=scenario.sensors.with_section("camera", replace(camera, enabled=False)),
                        output=replace(scenario.output, video=False))
    except ScenarioError:
        quiet = replace(scenario, output=replace(scenario.output, video=False))
    with Episode(quiet) as episode:
        driver, _ = build_controllers(quiet, episode)
        driver.reset()
        obs = episode.reset()
        while not episode.done and episode.frame < frame:
            obs = episode.step(driver.act(obs)).observation
        if episode.done or episode.frame != frame:
            raise ScenarioError(f"--at: the episode ended ({episode.status}) before {at_s} s")
        world, net_path = episode.world, episode.net_path
    from .render.io import write_frame_images
    from .render.session import RenderSession

    from .outputs import open_folder

    out_dir = open_folder(Path(out_dir), "render")  # new, empty or an earlier render folder (cosim.outputs)
    with RenderSession(net_path, camera, scenario.seed) as session:
        rendered = session.render(world, "main")
    return list(write_frame_images(rendered, out_dir, f"{scenario.name}_t{at_s:06.2f}s"))
