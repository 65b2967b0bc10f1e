"""Per-episode result records (results/<id>.json, one line, temp+rename) and the table of a suite."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path
from typing import Any, Mapping, Optional

from ..record import pid_alive
from .suite import EpisodeSpec, Suite

OK = "ok"
FAILED_STATUSES = ("error", "crashed", "timeout")
# Scenario keys every table has, beside the suite's own varying keys.
SCENARIO_COLUMNS = ("name", "network", "seed", "controller", "perturbation_level", "vehicles_per_hour",
                    "duration_s")
# Dotted keys that a scenario column above already shows.
_ALIASES = {"perturbation.level", "traffic.vehicles_per_hour", "controller.type"}
RECORD_COLUMNS = ("episode_id", "index", "batch_status", "status", "error", "wall_s", "cpu_s", "attempt")


def controller_label(scenario) -> str:
    """'mpc', or 'policy:<checkpoint stem>' (so that two checkpoints aggregate apart)."""
    c = scenario.controller
    label = c.type if c.type != "policy" else f"policy:{Path(c.policy.control).stem}"
    perception = scenario.perception.type
    return label if perception == "ground_truth" else f"{label}/{perception}"


def scenario_keys(spec: EpisodeSpec) -> dict[str, Any]:
    s = spec.scenario
    return {"name": s.name, "network": s.network, "seed": s.seed, "controller": controller_label(s),
            "perturbation_level": s.perturbation.level, "vehicles_per_hour": s.traffic.vehicles_per_hour,
            "duration_s": s.duration_s}


def make_record(spec: EpisodeSpec, outcome: Mapping, backend: str, attempt: int) -> dict:
    summary = outcome.get("summary")
    batch_status = outcome.get("batch_status", "error")
    return {
        "episode_id": spec.episode_id,
        "index": spec.index,
        "batch_status": batch_status,
        "status": summary.get("status", batch_status) if summary else batch_status,
        "error": outcome.get("error"),
        "wall_s": outcome.get("wall_s"),
        "cpu_s": outcome.get("cpu_s"),
        "attempt": attempt,
        "backend": backend,
        "worker_pid": outcome.get("worker_pid"),
        "finished_at": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "config_hash": spec.config_hash,
        "overrides": spec.overrides,
        "keys": scenario_keys(spec),
        "summary": summary,
        "traceback": outcome.get("traceback"),
    }


def write_record(results_dir: Path, record: dict) -> Path:
    """One line of JSON, written to a temporary name and renamed: a reader sees all of it or none."""
    path = Path(results_dir) / f"{record['episode_id']}.json"
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    tmp.write_text(json.dumps(record, sort_keys=True, default=str) + "\n")
    os.replace(tmp, path)
    return path


def read_records(results_dir: Path) -> dict[str, dict]:
    """Every complete record by episode id; temporary files of a killed run are ignored (and removed)."""
    results_dir = Path(results_dir)
    records: dict[str, dict] = {}
    if not results_dir.is_dir():
        return records
    for stale in results_dir.glob(".*.json.tmp-*"):
        pid = stale.name.rsplit("-", 1)[-1]
        if not pid.isdigit() or not pid_alive(int(pid)):
            stale.unlink(missing_ok=True)
    for path in sorted(results_dir.glob("*.json")):
        try:
            record = json.loads(path.read_text())
        except (OSError, json.JSONDecodeError):
            continue  # cannot happen with temp+rename; a hand-edited file is treated as not done
        if isinstance(record, dict) and record.get("episode_id") == path.stem:
            records[path.stem] = record
    return records


def is_finished(record: Optional[dict], spec: EpisodeSpec, episodes_dir: Path) -> bool:
    """Done = succeeded with this very configuration and its episode folder is there."""
    return (record is not None and record.get("batch_status") == OK
            and record.get("config_hash") == spec.config_hash
            and (Path(episodes_dir) / spec.episode_id / "summary.json").is_file())


def build_table(suite: Suite, records: Mapping[str, dict]):
    """One row per suite episode (suite order): ids, outcome, scenario keys, varying keys, scalar metrics."""
    import pandas as pd

    rows, metric_names = [], []
    for spec in suite.episodes:
        record = records.get(spec.episode_id)
        row: dict[str, Any] = {"episode_id": spec.episode_id, "index": spec.index}
        if record is None:
            row.update(batch_status="missing", status="missing", error=None, wall_s=None, cpu_s=None, attempt=0)
        else:
            row.update({k: record.get(k) for k in RECORD_COLUMNS[2:]})
        row.update(scenario_keys(spec))
        for key in suite.varying_keys:
            if key in row or key in _ALIASES:
                continue
            value = spec.overrides.get(key)
            row[key] = value if value is None or isinstance(value, (str, int, float, bool)) else \
                json.dumps(value, sort_keys=True)
        summary = (record or {}).get("summary") or {}
        for key, value in summary.items():
            if key in row or key == "status" or isinstance(value, (list, dict)):
                continue
            if key not in metric_names:
                metric_names.append(key)
            row[f"m:{key}"] = value
        rows.append(row)
    table = pd.DataFrame(rows)
    table = table.rename(columns={f"m:{k}": k for k in metric_names})
    for name in metric_names:  # None (undefined metric) -> NaN, so the column is numeric
        if name in table and table[name].map(lambda v: v is None or isinstance(v, (int, float))).all():
            table[name] = pd.to_numeric(table[name], errors="coerce")
    return table


def write_table(table, out_dir: Path) -> tuple[Path, Path]:
    out_dir = Path(out_dir)
    csv_path, parquet_path = out_dir / "results.csv", out_dir / "results.parquet"
    tmp = csv_path.with_name(f".{csv_path.name}.tmp-{os.getpid()}")
    table.to_csv(tmp, index=False)
    os.replace(tmp, csv_path)
    tmp = parquet_path.with_name(f".{parquet_path.name}.tmp-{os.getpid()}")
    table.to_parquet(tmp, index=False, engine="pyarrow")
    os.replace(tmp, parquet_path)
    return csv_path, parquet_path

