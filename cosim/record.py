"""Episode log, summary.json, the atomic output directory, and SUMO replay files (run.sumocfg,
routes.rou.xml, fcd.xml).

The per-step log is written as an .npz whose bytes depend only on its contents (fixed zip
timestamps, sorted keys), so that the same seed gives a byte-identical file.
"""

from __future__ import annotations

import io
import json
import math
import os
import zipfile
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator
from xml.sax.saxutils import escape as xml_escape, quoteattr

import numpy as np


_ZIP_EPOCH = (1980, 1, 1, 0, 0, 0)



class EpisodeLog:
    """Columns of per-frame values; append one row (a dict) per frame."""

    def __init__(self):
        self._columns: dict[str, list] = {}
        self._dtypes: dict[str, type] = {}
        self.n = 0

    def append(self, **row) -> None:
        if self.n and row.keys() != self._columns.keys():
            missing = set(self._columns) ^ set(row)
            raise ValueError(f"log row has different columns: {sorted(missing)}")
        for key, value in row.items():
            self._columns.setdefault(key, []).append(value)
        self.n += 1

    def arrays(self) -> dict[str, np.ndarray]:
        out = {}
        for key, values in self._columns.items():
            arr = np.asarray(values)
            if arr.dtype.kind == "U":
                arr = arr.astype("U")
            elif arr.dtype.kind == "f":
                arr = arr.astype(np.float64)
            out[key] = arr
        return out

    def __getitem__(self, key: str) -> np.ndarray:
        return np.asarray(self._columns[key])


def write_npz_deterministic(path: Path, arrays: dict[str, np.ndarray]) -> None:
    tmp = path.with_name(path.name + ".tmp")
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for key in sorted(arrays):
            buf = io.BytesIO()
            np.lib.format.write_array(buf, np.ascontiguousarray(arrays[key]), allow_pickle=False)
            info = zipfile.ZipInfo(f"{key}.npy", date_time=_ZIP_EPOCH)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, buf.getvalue())
    os.replace(tmp, path)


def write_json(path: Path, data) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, sort_keys=True, default=json_default) + "\n")
    os.replace(tmp, path)


def json_default(value):
    """JSON for numpy scalars and arrays and paths (json.dumps(..., default=json_default))."""
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


@contextmanager
def atomic_directory(final: Path) -> Iterator[Path]:
    """A run's output folder, all or nothing (cosim.outputs.replacing: the folder policy)."""
    from .outputs import replacing

    with replacing(final, "run") as tmp:
        yield tmp


def pid_alive(pid: int) -> bool:
    """Whether a process with this id exists (used to tell stale temporary files from live ones)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


REPLAY_ROUTES = "routes.rou.xml"  # beside run.sumocfg: what SUMO drove, for `sumo-gui -c run.sumocfg`
FCD_FILE = "fcd.xml"  # both cars' trajectories as SUMO floating car data


def write_sumocfg(path: Path, net_path: Path, step_s: float, seed: int, duration_s: float) -> None:
    """A config that replays the episode's SUMO traffic in sumo-gui (sumo-gui -c run.sumocfg).

    It names the network and, when the loop wrote one beside it, the replay routes (REPLAY_ROUTES:
    the target and the background cars as SUMO drove them; the ego is our own car, see fcd.xml).
    """
    path = Path(path)
    routes = ""
    if (path.parent / REPLAY_ROUTES).is_file():
        routes = f"\n        <route-files value={quoteattr(REPLAY_ROUTES)}/>"
    text = f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <net-file value={quoteattr(str(net_path))}/>{routes}
    </input>
    <time>
        <begin value="0"/>
        <end value="{duration_s:g}"/>
        <step-length value="{step_s:g}"/>
    </time>
    <processing>
        <!-- a car seen to jump (a SUMO teleport) has a gap in its route: drive on, do not stop -->
        <ignore-route-errors value="true"/>
        <collision.action value="none"/>
    </processing>
    <random_number>
        <seed value="{seed}"/>
    </random_number>
</configuration>
"""
    _write_text(path, text)


def _write_text(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


@dataclass
class _Seen:
    """One SUMO car as the snapshots showed it."""

    role: str
    depart_s: float
    lane_id: str
    x: float
    y: float
    yaw: float
    v: float
    length_m: float
    color: tuple
    edges: list


class ReplayRecorder:
    """What SUMO drove, from the snapshots: each SUMO car's first sighting on a normal lane (time,
    lane, position, speed) and the edges it drove since, in order. `observe(snapshot)` every frame,
    `write_routes(path)` at the end. The ego is not a SUMO car and is left out."""

    def __init__(self, scenario, roadmap):
        self.scenario = scenario
        self.roadmap = roadmap
        self._seen: dict[str, _Seen] = {}

    def observe(self, snapshot) -> None:
        cars = ([snapshot.target] if snapshot.target is not None else []) + list(snapshot.others)
        for car in cars:
            lane = car.lane_id
            if not lane or lane.startswith(":"):  # internal (junction) lanes are no route edges
                continue
            edge = lane.rsplit("_", 1)[0]
            seen = self._seen.get(car.id)
            if seen is None:
                self._seen[car.id] = _Seen(car.role, snapshot.time_s, lane, car.x, car.y, car.yaw, car.v,
                                           car.length_m, tuple(car.color), [edge])
            elif seen.edges[-1] != edge:
                seen.edges.append(edge)

    def _depart_pos(self, seen: _Seen) -> float:
        """Front bumper's distance along its lane (SUMO's departPos)."""
        import shapely

        lane = self.roadmap.lane(seen.lane_id)
        line = shapely.LineString(lane.centerline)
        front = shapely.Point(seen.x + 0.5 * seen.length_m * math.cos(seen.yaw),
                              seen.y + 0.5 * seen.length_m * math.sin(seen.yaw))
        scale = lane.length_m / line.length if line.length > 0 else 1.0
        return min(lane.length_m, max(seen.length_m, line.project(front) * scale))

    def routes_xml(self) -> str:
        s = self.scenario
        t = s.target
        lines = ['<?xml version="1.0" encoding="UTF-8"?>',
                 f"<!-- cosim replay of {xml_escape(s.name)}, seed {s.seed}: the SUMO cars as they drove "
                 "(first seen at depart; times are episode time) -->",
                 "<routes>",
                 f'    <vType id="cosim_target" length="{t.length_m:g}" width="{t.width_m:g}" accel="{t.max_accel_mps2:g}" '
                 f'decel="{min(4.5, t.max_decel_mps2):g}" emergencyDecel="{t.max_decel_mps2:g}" '
                 f'speedFactor="{t.speed_factor:g}" speedDev="0" minGap="2.5"/>',
                 f'    <vType id="cosim_traffic" speedFactor="{s.traffic.speed_factor:g}"/>']
        for vid, seen in sorted(self._seen.items(), key=lambda kv: (kv[1].depart_s, kv[0] != "target", kv[0])):
            is_target = seen.role == "target"
            vtype = "cosim_target" if is_target else "cosim_traffic"
            # Traffic entered at "max" (the highest safe speed) as cosim.traffic inserts it; the
            # observed speed can be refused (too fast for a junction just ahead).
            speed = f"{max(0.0, seen.v):.2f}" if is_target else "max"
            color = ",".join(str(int(c)) for c in seen.color[:3])
            lines.append(f'    <vehicle id={quoteattr(vid)} type="{vtype}" depart="{seen.depart_s:.3f}" '
                         f'departLane="{seen.lane_id.rsplit("_", 1)[1]}" departPos="{self._depart_pos(seen):.2f}" '
                         f'departSpeed="{speed}" color="{color}">')
            lines.append(f'        <route edges={quoteattr(" ".join(seen.edges))}/>')
            lines.append("    </vehicle>")
        lines.append("</routes>")
        return "\n".join(lines) + "\n"

    def write_routes(self, path: Path) -> None:
        _write_text(Path(path), self.routes_xml())


def write_fcd(path: Path, log: dict, target_track: dict, step_s: float, ego_length_m: float,
              target_length_m: float) -> None:
    """Both cars' trajectories as SUMO FCD XML (what `sumo --fcd-output` writes): one <timestep> per
    frame, x/y the front bumper in network coordinates, angle in SUMO degrees (0 = north, clockwise),
    speed in m/s. The ego while the episode ran, the target over the whole duration."""
    from .geometry import yaw_to_sumo_angle

    rows: dict[int, list[str]] = {}

    def add(frames, xs, ys, yaws, vs, vid, vtype, length):
        for k, x, y, yaw, v in zip(frames, xs, ys, yaws, vs):
            fx, fy = x + 0.5 * length * math.cos(yaw), y + 0.5 * length * math.sin(yaw)
            rows.setdefault(int(k), []).append(
                f'        <vehicle id="{vid}" x="{fx:.2f}" y="{fy:.2f}" angle="{yaw_to_sumo_angle(yaw):.2f}" '
                f'type="{vtype}" speed="{v:.2f}"/>')

    if len(log.get("frame", ())):
        add(log["frame"], log["ego_x"], log["ego_y"], log["ego_yaw"], log["ego_v"], "ego", "cosim_ego", ego_length_m)
    if len(target_track.get("frame", ())):
        add(target_track["frame"], target_track["x"], target_track["y"], target_track["yaw"], target_track["v"],
            "target", "cosim_target", target_length_m)
    out = ['<?xml version="1.0" encoding="UTF-8"?>', "<fcd-export>"]
    for k in sorted(rows):
        out.append(f'    <timestep time="{k * step_s:.3f}">')
        out.extend(rows[k])
        out.append("    </timestep>")
    out.append("</fcd-export>")
    _write_text(Path(path), "\n".join(out) + "\n")
