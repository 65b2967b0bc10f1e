"""Suite files: a base scenario, inline overrides and a matrix, expanded into validated episodes.

    name: perturbation_sweep          # optional; default: the file's stem
    base: ../scenarios/roundabout.yaml # a path (relative to this file) or an inline scenario mapping
    set: {duration_s: 30}             # overrides applied to the base for every episode
    matrix:                           # cartesian product, in this order
      seed: [0, 1, 2]
      perturbation.level: [0, 0.1]
    episodes:                         # optional explicit list; each is crossed with the matrix
      - {network: roundabout, target.route: [a, b]}
    timeout_s: 600                    # wall-clock limit per episode
    recycle_after: 20                 # a worker process is replaced after this many episodes

Keys in `set`, `matrix` and `episodes` are scenario keys, dotted or nested (a nested mapping merges into
the base instead of replacing it). Everything is validated before anything runs.
"""

from __future__ import annotations

import difflib
import hashlib
import itertools
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping


from ..errors import ScenarioError, UserError, brief, brief_key
from ..scenario import Scenario, apply_overrides, load_scenario, resolve_path_value, scenario_from_dict
from ..yamlio import read_yaml_mapping

SUITE_KEYS = ("name", "description", "base", "set", "matrix", "episodes", "timeout_s", "recycle_after")
DEFAULT_TIMEOUT_S = 1800.0
DEFAULT_RECYCLE_AFTER = 20
_ID_READABLE_MAX = 60
_MAX_ERRORS_SHOWN = 5
# More episodes than this is more likely a mistake (a matrix key too many) than a plan: refused
# before any is built, unless the caller raises the limit (`cosim batch --max-episodes N`).
DEFAULT_MAX_EPISODES = 10_000


@dataclass(frozen=True)
class EpisodeSpec:
    """One episode of a suite: its stable id, the overrides that make it differ, its scenario."""

    index: int
    episode_id: str
    overrides: dict[str, Any]  # dotted key -> value: the explicit-episode entry, then the matrix values
    scenario: Scenario
    config_hash: str  # of the whole resolved scenario: a finished result is reused only if it matches

    @property
    def label(self) -> str:
        return _label(self.overrides)


@dataclass(frozen=True)
class Suite:
    name: str
    source: str
    episodes: tuple[EpisodeSpec, ...]
    varying_keys: tuple[str, ...]  # dotted keys set per episode (matrix and explicit episodes), in order
    timeout_s: float = DEFAULT_TIMEOUT_S
    recycle_after: int = DEFAULT_RECYCLE_AFTER
    description: str = ""
    raw: dict = field(default_factory=dict, compare=False)  # the suite as read, for the output folder

    def episode(self, episode_id: str) -> EpisodeSpec:
        for ep in self.episodes:
            if ep.episode_id == episode_id:
                return ep
        raise KeyError(episode_id)


# --------------------------------------------------------------------------------------------- loading

def load_suite(path: str | Path, max_episodes: int | None = None) -> Suite:
    """Read and expand a suite YAML; raises ScenarioError (exit 2) naming the key or the episode."""
    path = Path(path)
    data = read_yaml_mapping(path, "suite", f"suite keys ({', '.join(SUITE_KEYS)})")
    data.setdefault("name", path.stem)
    return suite_from_dict(data, base_dir=path.parent, source=str(path), max_episodes=max_episodes)


def suite_from_dict(data: Mapping, base_dir: str | Path = ".", source: str = "<suite>",
                    max_episodes: int | None = None) -> Suite:
    """Expand a suite mapping. Relative paths (base, networks, checkpoints) resolve against base_dir.

    More than `max_episodes` (default DEFAULT_MAX_EPISODES) episodes: ScenarioError, before any is built."""
    base_dir = Path(base_dir)
    if not isinstance(data, Mapping):
        raise ScenarioError(f"{source}: expected a mapping of suite keys")
    for key in data:
        if key not in SUITE_KEYS:
            close = difflib.get_close_matches(str(key), SUITE_KEYS, n=1, cutoff=0.5)
            hint = f"; did you mean '{close[0]}'?" if close else f"; valid keys: {', '.join(SUITE_KEYS)}"
            raise ScenarioError(f"{source}: {brief_key(key)}: unknown suite key{hint}")

    name = data.get("name", "suite")
    if not isinstance(name, str) or not name or not _is_safe_name(name):
        raise ScenarioError(f"{source}: name: must be a non-empty name of letters, digits, '.', '_' or '-' "
                            f"(at most 100), got {brief(name)}")
    description = data.get("description", "")
    if not isinstance(description, str):
        raise ScenarioError(f"{source}: description: expected a string")
    timeout_s = _number(data.get("timeout_s", DEFAULT_TIMEOUT_S), "timeout_s", source)
    if timeout_s <= 0:
        raise ScenarioError(f"{source}: timeout_s: must be > 0, got {timeout_s}")
    recycle_after = data.get("recycle_after", DEFAULT_RECYCLE_AFTER)
    if isinstance(recycle_after, bool) or not isinstance(recycle_after, int) or recycle_after < 1:
        raise ScenarioError(f"{source}: recycle_after: must be an integer >= 1, got {brief(recycle_after)}")

    if "base" not in data:
        raise ScenarioError(f"{source}: base: required key is missing (a scenario path or an inline scenario)")
    base = data["base"]
    if isinstance(base, str):
        base_path = base_dir / base
        if not base_path.is_file():
            raise ScenarioError(f"{source}: base: scenario file not found: {base}")
        base_flat: dict[str, Any] = {}
    elif isinstance(base, Mapping):
        base_path = None
        base_flat = _resolve_paths(_flatten(base, "base", source), base_dir)
    else:
        raise ScenarioError(f"{source}: base: expected a scenario path or mapping, got {brief(base)}")

    for key in ("matrix", "episodes"):  # `matrix:` with nothing under it is more likely a slip than a plan
        if key in data and data[key] is None:
            raise ScenarioError(f"{source}: {key}: is empty; list values under it, or write `{key}: "
                                f"{'{}' if key == 'matrix' else '[{}]'}` for none on purpose")
    common = _resolve_paths(_flatten(_mapping(data.get("set", {}), "set", source), "set", source), base_dir)
    matrix = _read_matrix(data.get("matrix", {}), base_dir, source)
    explicit = _read_explicit(data.get("episodes", None), base_dir, source)
    limit = DEFAULT_MAX_EPISODES if max_episodes is None else max_episodes
    count = len(explicit) * math.prod(len(values) for values in matrix.values())
    if count > limit:
        sizes = " × ".join([f"{len(explicit)} episodes"] * (len(explicit) > 1)
                           + [f"{len(v)} {k}" for k, v in matrix.items()])
        raise ScenarioError(f"{source}: {count} episodes ({sizes}), more than the limit of {limit}; "
                            f"if that is what you mean, run it with --max-episodes {count}")

    varying: list[str] = []
    for group in [*explicit, *(g for values in matrix.values() for g in values)]:
        varying.extend(k for k in group if k not in varying)

    combos = list(itertools.product(*matrix.values())) if matrix else [()]
    specs, errors, seen = [], [], {}
    same_scenario: dict[str, EpisodeSpec] = {}  # config hash -> the first episode with it
    for entry_index, entry in enumerate(explicit):
        for combo in combos:
            overrides = dict(entry)
            for matrix_key, group in zip(matrix, combo):
                for key, value in group.items():
                    if key in overrides:
                        raise ScenarioError(f"{source}: matrix.{matrix_key}: sets {key}, which "
                                            f"{'episodes[%d]' % entry_index if key in entry else 'another matrix key'}"
                                            f" sets too; set it in one place only")
                    overrides[key] = value
            eid = episode_id(overrides)
            if eid in seen:
                raise ScenarioError(f"{source}: episode {eid} ({_label(overrides)}) appears twice")
            seen[eid] = len(specs)
            try:
                scenario = _build_scenario(base_path, base_flat, {**common, **overrides}, source)
            except UserError as exc:
                errors.append(f"episode {eid} ({_label(overrides)}): {exc}")
                continue
            spec = EpisodeSpec(len(specs), eid, overrides, scenario, config_hash(scenario))
            twin = same_scenario.setdefault(spec.config_hash, spec)
            if twin is not spec:
                raise ScenarioError(f"{source}: episodes {twin.episode_id} ({twin.label}) and {eid} "
                                    f"({spec.label}) are the same scenario; list it once")
            specs.append(spec)
    if errors:
        more = f"; … and {len(errors) - _MAX_ERRORS_SHOWN} more" if len(errors) > _MAX_ERRORS_SHOWN else ""
        # One line, as every user error: the first few episodes' reasons, separated by semicolons.
        raise ScenarioError(f"{source}: {len(errors)} of {len(errors) + len(specs)} episodes are invalid: "
                            + "; ".join(errors[:_MAX_ERRORS_SHOWN]) + more)
    _check_networks(specs, source)
    return Suite(name=name, source=source, episodes=tuple(specs), varying_keys=tuple(varying),
                 timeout_s=timeout_s, recycle_after=recycle_after, description=description,
                 raw=json.loads(json.dumps(dict(data), default=str)))


def _build_scenario(base_path: Path | None, base_flat: dict, overrides: dict, source: str) -> Scenario:
    if base_path is not None:
        return load_scenario(base_path, overrides)
    return scenario_from_dict(apply_overrides({}, {**base_flat, **overrides}), source=f"{source}: base")


def _check_networks(specs: list[EpisodeSpec], source: str) -> None:
    """Resolve and read every distinct network once and check explicit route edges, before anything
    runs: a corrupt network fails here, as `cosim run` fails, not in every episode.

    Reading is what an episode does first (RoadMap.from_net, cached): well under a second a network.
    """
    from ..errors import RouteError
    from ..networks import resolve_network
    from ..roadmap import RoadMap

    paths: dict[str, Path] = {}
    edges: dict[Path, frozenset[str]] = {}
    for spec in specs:
        net = spec.scenario.network
        if net not in paths:
            try:
                paths[net] = resolve_network(net).path
                RoadMap.from_net(paths[net])
            except UserError as exc:
                raise type(exc)(f"{source}: episode {spec.episode_id}: {exc}") from None
        route = spec.scenario.target.route
        if route == "random":
            continue
        path = paths[net]
        if path not in edges:
            edges[path] = _edge_ids(path)
        for i, edge in enumerate(route):
            if edge not in edges[path]:
                near = difflib.get_close_matches(edge, sorted(edges[path]), n=1)
                hint = f"; did you mean {near[0]!r}?" if near else ""
                raise RouteError(f"{source}: episode {spec.episode_id} ({spec.label}): target.route[{i}]: "
                                 f"edge {brief(edge)} is not in network {net}{hint}")


def _edge_ids(net_path: Path) -> frozenset[str]:
    import gzip
    import xml.etree.ElementTree as ET

    opener = gzip.open if str(net_path).endswith(".gz") else open
    ids = set()
    with opener(net_path, "rb") as fh:
        for _, elem in ET.iterparse(fh, events=("start",)):
            if elem.tag == "edge" and elem.get("function") != "internal" and elem.get("id"):
                ids.add(elem.get("id"))
            elem.clear()
    return frozenset(ids)


# ---------------------------------------------------------------------------------------------- parts

def _read_matrix(raw, base_dir: Path, source: str) -> dict[str, list]:
    raw = _mapping(raw, "matrix", source)
    matrix: dict[str, list] = {}
    for key, values in raw.items():
        if not isinstance(key, str) or not key:
            raise ScenarioError(f"{source}: matrix: keys must be dotted scenario keys, got {brief(key)}")
        if not isinstance(values, list) or not values:
            raise ScenarioError(f"{source}: matrix.{brief_key(key)}: expected a non-empty list of values, "
                                f"got {brief(values)}")
        expanded = []
        for i, value in enumerate(values):
            # A mapping value sets several keys at once (e.g. a controller); it must not collide.
            flat = _flatten({key: value}, f"matrix.{key}[{i}]", source) if isinstance(value, Mapping) else {key: value}
            expanded.append(_resolve_paths(flat, base_dir))
        first: dict[str, int] = {}
        for i, v in enumerate(expanded):
            if first.setdefault(_canonical(v), i) != i:
                raise ScenarioError(f"{source}: matrix.{key}: value {_compact(values[i])} is listed twice")
        matrix[key] = expanded
    return matrix


def _read_explicit(raw, base_dir: Path, source: str) -> list[dict]:
    if raw is None:
        return [{}]
    if not isinstance(raw, list) or not raw:
        raise ScenarioError(f"{source}: episodes: expected a non-empty list of override mappings")
    out = []
    for i, entry in enumerate(raw):
        if not isinstance(entry, Mapping):
            raise ScenarioError(f"{source}: episodes[{i}]: expected a mapping of scenario keys, got {brief(entry)}")
        out.append(_resolve_paths(_flatten(entry, f"episodes[{i}]", source), base_dir))
    return out


def _flatten(mapping: Mapping, where: str, source: str, prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in mapping.items():
        if not isinstance(key, str) or not key:
            raise ScenarioError(f"{source}: {where}: keys must be non-empty strings, got {brief(key)}")
        dotted = f"{prefix}{key}"
        if isinstance(value, Mapping) and value:
            out.update(_flatten(value, where, source, f"{dotted}."))
        else:
            out[dotted] = value
    return out


def _mapping(value, where: str, source: str) -> Mapping:
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise ScenarioError(f"{source}: {where}: expected a mapping, got {brief(value)}")
    return value


def _number(value, where: str, source: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ScenarioError(f"{source}: {where}: expected a number, got {brief(value)}")
    return float(value)


def _resolve_paths(flat: dict[str, Any], base_dir: Path) -> dict[str, Any]:
    """Paths written in a suite are relative to the suite file (the base's own paths to the base's file)."""
    return {key: resolve_path_value(key, value, base_dir) for key, value in flat.items()}


# ------------------------------------------------------------------------------------------------- ids

def episode_id(overrides: Mapping[str, Any]) -> str:
    """Readable part from the scalar override values, plus a short hash of all of them.

    A pure function of the (key, value) pairs: neither their order nor the machine matters, so the id
    can name the result folder that resume looks for.
    """
    flat = dict(sorted(overrides.items()))
    parts = []
    for key, value in flat.items():
        short = key.rsplit(".", 1)[-1]
        if isinstance(value, bool):
            parts.append(f"{short}-{'on' if value else 'off'}")
        elif isinstance(value, int):
            parts.append(f"{short}{value}")
        elif isinstance(value, float):
            parts.append(f"{short}{format(value, 'g')}")
        elif isinstance(value, str):
            parts.append(value.rsplit("/", 1)[-1].removesuffix(".xml").removesuffix(".net"))
        elif isinstance(value, (list, tuple)) and value and all(isinstance(v, str) for v in value):
            parts.append(f"{short}-{value[0]}" + (f"-{value[-1]}" if len(value) > 1 else ""))  # e.g. a route
    readable = re.sub(r"[^A-Za-z0-9._-]+", "_", "_".join(parts)).strip("._-")[:_ID_READABLE_MAX] or "base"
    digest = hashlib.sha1(_canonical(flat).encode()).hexdigest()[:8]
    return f"{readable}-{digest}"


def config_hash(scenario: Scenario) -> str:
    return hashlib.sha1(_canonical(scenario.to_dict()).encode()).hexdigest()[:16]


def _canonical(value) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"), default=str)


def _compact(value) -> str:
    text = json.dumps(value, default=str) if not isinstance(value, str) else value
    return text if len(text) <= 40 else text[:37] + "..."


def _label(overrides: Mapping) -> str:
    return ", ".join(f"{k}={_compact(v)}" for k, v in overrides.items()) or "(base)"


def _is_safe_name(name: str) -> bool:
    return len(name) <= 100 and re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._-]*", name) is not None
