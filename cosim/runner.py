"""cosim.run: one episode from a scenario to a complete output directory (or none at all)."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import numpy as np
import yaml

from .errors import NetworkError, RouteError, ScoringError, SumoError
from .loop import EpisodeResult, run_episode
from .outputs import fresh_default, replacing
from .record import write_json, write_npz_deterministic, write_sumocfg
from .scenario import Scenario

LOG_NAME = "log.npz"


def default_out_dir(scenario: Scenario) -> Path:
    """output.dir if the scenario names one; else runs/<what ran>, or its first free numbered sibling
    (runs/<what ran>-2, ...) when that already holds something: a default never replaces a result."""
    if scenario.output.dir:
        return Path(scenario.output.dir)
    return fresh_default(Path("runs") / scenario.title)


def run(scenario: Scenario, out_dir: Optional[Path | str] = None, progress: bool = False) -> EpisodeResult:
    """Run the episode and write summary.json, log.npz, trajectory.png, run.sumocfg, events.json, sumo.log.

    The directory appears complete or not at all: everything is written to a temporary sibling first
    (cosim.outputs.replacing: an explicit folder may replace an earlier cosim run, nothing else).
    The per-step log is written before the metrics are computed: if scoring fails (ScoringError),
    the folder is kept with log.npz and failure.json, and the error names it.
    """
    final = Path(out_dir) if out_dir is not None else default_out_dir(scenario)
    failure: Optional[ScoringError] = None
    with replacing(final, "run", scenario=scenario.name, seed=scenario.seed) as tmp:
        recorder = None
        if scenario.output.dataset:  # cosim collect: the frames and labels of every recorded step
            from .learning.collect import DatasetRecorder

            recorder = DatasetRecorder(scenario)
        try:
            result = run_episode(scenario, tmp, progress=progress, frame_hook=recorder,
                                 on_log=lambda log, track: write_log(tmp, log, track))
        except (SumoError, RouteError, NetworkError) as exc:
            raise _without_temporary_paths(exc, tmp) from None
        except ScoringError as exc:
            failure = exc
            write_json(tmp / "failure.json", {"status": "scoring_failed", "error": str(exc)})
            (tmp / "scenario.yaml").write_text(yaml.safe_dump(scenario.to_dict(), sort_keys=False))
        else:
            write_episode(result, tmp, log_written=True)
            if recorder is not None:
                from .learning.collect import SHARD_NAME

                recorder.write(tmp / SHARD_NAME, result.log)
    if failure is not None:
        raise ScoringError(f"the episode ran but its metrics failed ({failure}); its per-step log is kept "
                           f"in {Path(final).resolve() / LOG_NAME}") from failure
    return result


def _without_temporary_paths(exc: Exception, tmp: Path) -> Exception:
    """The same error, but quoting SUMO's log instead of pointing into the temporary folder, which
    is deleted with the failed run."""
    text = str(exc)
    if str(tmp) not in text:
        return exc
    said = ""
    for name in ("sumo.stderr.log", "sumo.log"):
        try:
            lines = [ln.strip() for ln in (tmp / name).read_text(errors="replace").splitlines() if ln.strip()]
        except OSError:
            continue
        errors = [ln for ln in lines if "error" in ln.lower()] or lines[-1:]
        if errors:
            said = errors[-1][:200]
            break
    for name in ("sumo.stderr.log", "sumo.log"):
        text = text.replace(f"; see {tmp / name}", "").replace(f"see {tmp / name}", "")
    text = text.replace(str(tmp), "<the run folder>")
    return type(exc)(text + (f"; SUMO said: {said}" if said else ""))


def write_log(out: Path, log: dict, target_track: dict) -> None:
    log = dict(log)
    log.update({f"target_track_{k}": v for k, v in target_track.items()})
    write_npz_deterministic(Path(out) / LOG_NAME, log)


def write_episode(result: EpisodeResult, out: Path, log_written: bool = False) -> None:
    s = result.scenario
    write_json(out / "summary.json", result.summary)
    write_json(out / "timings.json", result.timings)
    write_json(out / "events.json", [e.__dict__ if hasattr(e, "__dict__") else e for e in result.events])
    if not log_written:
        write_log(out, result.log, result.target_track)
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
                        result.target_track, title=f"{s.title} · seed {s.seed} · {result.status}")
