"""cosim.run: one episode from a scenario to a complete output directory (or none at all)."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import numpy as np
import yaml

from .loop import EpisodeResult, run_episode
from .record import atomic_directory, write_json, write_npz_deterministic, write_sumocfg
from .scenario import Scenario


def default_out_dir(scenario: Scenario) -> Path:
    return Path(scenario.output.dir) if scenario.output.dir else Path("runs") / scenario.name


def run(scenario: Scenario, out_dir: Optional[Path | str] = None, progress: bool = False) -> EpisodeResult:
    """Run the episode and write summary.json, log.npz, trajectory.png, run.sumocfg, events.json, sumo.log.

    The directory appears complete or not at all: everything is written to a temporary sibling first.
    """
    final = Path(out_dir) if out_dir is not None else default_out_dir(scenario)
    with atomic_directory(final) as tmp:
        recorder = None
        if scenario.output.dataset:  # cosim collect: the frames and labels of every recorded step
            from .learning.collect import DatasetRecorder

            recorder = DatasetRecorder(scenario)
        result = run_episode(scenario, tmp, progress=progress, frame_hook=recorder)
        write_episode(result, tmp)
        if recorder is not None:
            from .learning.collect import SHARD_NAME

            recorder.write(tmp / SHARD_NAME, result.log)
    return result


def write_episode(result: EpisodeResult, out: Path) -> None:
    s = result.scenario
    write_json(out / "summary.json", result.summary)
    write_json(out / "timings.json", result.timings)
    write_json(out / "events.json", [e.__dict__ if hasattr(e, "__dict__") else e for e in result.events])
    log = dict(result.log)
    log.update({f"target_track_{k}": v for k, v in result.target_track.items()})
    write_npz_deterministic(out / "log.npz", log)
    if result.frames:  # camera frames kept every sensors.camera.log_every_frames
        frames = sorted(result.frames)
        write_npz_deterministic(out / "frames.npz", {
            "frame": np.array(frames),
            **{name: np.stack([result.frames[f][name] for f in frames]) for name in result.frames[frames[0]]}})
    (out / "scenario.yaml").write_text(yaml.safe_dump(s.to_dict(), sort_keys=False))
    write_sumocfg(out / "run.sumocfg", result.net_path, s.step_s, s.seed, s.duration_s)
    if s.output.plot and len(result.log.get("frame", ())):
        from .plots import plot_trajectory
        from .roadmap import RoadMap

        plot_trajectory(out / "trajectory.png", RoadMap.from_net(result.net_path), result.log,
                        result.target_track, title=f"{s.name} · seed {s.seed} · {result.status}")
