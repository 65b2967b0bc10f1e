"""Sensors in the loop: the ego camera (render/, imported lazily) and the episode video."""

from __future__ import annotations

import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np

from .scenario import Scenario
from .world import WorldSnapshot


class CameraSensors:
    """Renders the ego camera each frame when asked; keeps every n-th frame; feeds the video."""

    def __init__(self, scenario: Scenario, net_path: Path, work_dir: Path):
        from render.session import RenderSession

        self.config = scenario.sensors.camera
        self.session = RenderSession(net_path, self.config, scenario.seed)
        self.video = None
        if scenario.output.video:
            from render.video import EpisodeVideo

            self.video = EpisodeVideo(Path(work_dir) / "video.mp4", fps=1.0 / scenario.step_s, net_path=net_path)
        self.logged_frames: dict[int, dict[str, np.ndarray]] = {}

    def capture(self, world: WorldSnapshot) -> dict[str, np.ndarray]:
        frame = self.session.render(world, "main")
        images = {"rgb": frame.rgb, "depth": frame.depth}
        every = self.config.log_every_frames
        if every and world.frame % every == 0:
            self.logged_frames[world.frame] = {"rgb": frame.rgb.copy()}
        if self.video is not None:
            self.video.add(world, frame)
        return images

    def close(self) -> None:
        if self.video is not None:
            self.video.close()
            self.video = None
        self.session.close()


def render_moment(scenario: Scenario, at_s: float, out_dir: Path) -> list[Path]:
    """Run the scenario (without rendering) up to `at_s`, then render the camera at that moment."""
    from .errors import ScenarioError
    from .loop import run_episode
    from .networks import resolve_network

    if not 0 <= at_s <= scenario.duration_s:
        raise ScenarioError(f"--at: {at_s} is outside the scenario's duration [0, {scenario.duration_s}] s")
    frame = min(scenario.n_steps - 1, int(round(at_s / scenario.step_s)))
    captured: dict[str, WorldSnapshot] = {}
    quiet = replace(scenario, sensors=replace(scenario.sensors, camera=replace(scenario.sensors.camera, enabled=False)),
                    output=replace(scenario.output, video=False))

    def keep(world, _images):
        captured["world"] = world

    with tempfile.TemporaryDirectory() as tmp:
        run_episode(quiet, Path(tmp), frame_hook=keep, stop_at_frame=frame)
    world = captured.get("world")
    if world is None:
        raise ScenarioError(f"--at: the episode ended before {at_s} s")
    from render.io import write_frame_images
    from render.session import RenderSession

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    with RenderSession(resolve_network(scenario.network).path, scenario.sensors.camera, scenario.seed) as session:
        rendered = session.render(world, "main")
    return list(write_frame_images(rendered, out_dir, f"{scenario.name}_t{at_s:06.2f}s"))
