"""The on-disk dataset format that collection and augmentation write and training reads.

A dataset folder:

    <folder>/manifest.json      written atomically; what the folder holds (see `Manifest`)
    <folder>/shards/*.npz       compressed numpy archives, each written atomically

Augmented shards (what training reads) hold, for n samples (`AUGMENTED_KEYS`):

    image     uint8   (n, 128, 128, 3)  RGB policy-camera view
    speeds    float32 (n, 2)            (v_target, v_ego) m/s
    pose      float32 (n, 3)            target pose (x m, y m, yaw rad) in the (possibly offset) ego
                                        frame: origin at the ego's reference point (EgoState x, y),
                                        x forward along the ego's yaw, y to the left, yaw relative
    control   float32 (n, 2)            expert (throttle, steer)
    episode   int32   (n,)              episode id (manifest "episodes"[i]["id"])
    frame     int32   (n,)              frame index inside the episode
    identity  bool    (n,)              True for the on-trajectory (un-augmented) view

`target_pose_in_ego` / `pose_in_world` are the one definition of that frame for everybody.
This module needs numpy only; torch is imported when a `PursuitDataset` is built.
"""

from __future__ import annotations

import hashlib
import io
import json
import math
import os
import tempfile
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping, Optional, Sequence

import numpy as np

from cosim.record import json_default
from cosim.errors import UserError

FORMAT_VERSION = 1
KINDS = ("cosim-augmented", "cosim-collected", "cosim-visibility")  # the last: learning/visibility.py
MANIFEST_NAME = "manifest.json"
SHARDS_DIR = "shards"
IMAGE_SHAPE = (128, 128, 3)

# key -> (dtype, per-sample shape); shape None entries mean "any" (checked only for the leading n)
AUGMENTED_KEYS: dict[str, tuple[np.dtype, tuple]] = {
    "image": (np.dtype(np.uint8), IMAGE_SHAPE),
    "speeds": (np.dtype(np.float32), (2,)),
    "pose": (np.dtype(np.float32), (3,)),
    "control": (np.dtype(np.float32), (2,)),
    "episode": (np.dtype(np.int32), ()),
    "frame": (np.dtype(np.int32), ()),
    "identity": (np.dtype(np.bool_), ()),
}


class DatasetError(UserError):
    """A dataset folder, manifest or shard is missing, corrupt or not what was asked for (one line)."""


# ------------------------------------------------------------------------------------ atomic files


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write `data` to `path` through a temporary file in the same folder: fsync, then os.replace."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.fchmod(fd, 0o644)  # mkstemp makes it private; results are shared files
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    _fsync_dir(path.parent)


def _fsync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)




def json_bytes(data) -> bytes:
    """The same layout as cosim.record.write_json (indent 2, sorted keys, trailing newline)."""
    return (json.dumps(data, indent=2, sort_keys=True, default=json_default) + "\n").encode()


def write_json_atomic(path: Path, data) -> None:
    atomic_write_bytes(Path(path), json_bytes(data))


# ------------------------------------------------------------------------------------------ shards


def write_shard(path, **arrays: np.ndarray) -> Path:
    """A compressed .npz of `arrays`, written atomically (temp file in the same folder, fsync, replace).

    The zip entries carry a fixed timestamp, so equal arrays give byte-identical files.
    """
    if not arrays:
        raise ValueError("write_shard needs at least one array")
    path = Path(path)
    if path.suffix != ".npz":
        path = path.with_name(path.name + ".npz")
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=6) as zf:
        for key in sorted(arrays):
            arr = np.ascontiguousarray(np.asarray(arrays[key]))
            if arr.dtype.hasobject:
                raise ValueError(f"write_shard: array {key!r} has dtype object")
            entry = io.BytesIO()
            np.lib.format.write_array(entry, arr, allow_pickle=False)
            info = zipfile.ZipInfo(f"{key}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, entry.getvalue())
    atomic_write_bytes(path, buf.getvalue())
    return path


def read_shard(path, keys: Optional[Iterable[str]] = None) -> dict[str, np.ndarray]:
    """The arrays of one shard (only `keys` if given); a missing/corrupt file or key is a DatasetError."""
    path = Path(path)
    if not path.is_file():
        raise DatasetError(f"{path}: shard not found")
    try:
        with np.load(path, allow_pickle=False) as npz:
            names = list(npz.files)
            wanted = names if keys is None else list(keys)
            missing = [k for k in wanted if k not in names]
            if missing:
                raise DatasetError(f"{path}: shard lacks {', '.join(missing)} (has {', '.join(sorted(names))})")
            return {k: npz[k] for k in wanted}
    except DatasetError:
        raise
    except Exception as exc:  # zipfile.BadZipFile, ValueError, OSError, EOFError, zlib.error ...
        raise DatasetError(f"{path}: corrupt shard ({type(exc).__name__}: {_one_line(exc)})") from None


def validate_augmented(arrays: Mapping[str, np.ndarray], where: str = "shard", keys: Optional[Iterable[str]] = None) -> int:
    """Check dtypes and shapes against AUGMENTED_KEYS; returns n. Raises DatasetError."""
    n = None
    for key in (AUGMENTED_KEYS if keys is None else keys):
        dtype, shape = AUGMENTED_KEYS[key]
        if key not in arrays:
            raise DatasetError(f"{where}: missing array {key!r}")
        arr = arrays[key]
        if arr.dtype != dtype or tuple(arr.shape[1:]) != shape:
            raise DatasetError(f"{where}: {key!r} must be {dtype} (n, {', '.join(map(str, shape))}), "
                               f"got {arr.dtype} {tuple(arr.shape)}")
        if n is None:
            n = arr.shape[0]
        elif arr.shape[0] != n:
            raise DatasetError(f"{where}: {key!r} has {arr.shape[0]} rows, other arrays {n}")
    return int(n or 0)


# ---------------------------------------------------------------------------------------- manifest


@dataclass
class Manifest:
    """manifest.json: kind, format_version, shards, episodes, plus free keys kept in `extra`.

    shards:   [{"path": "shards/xxx.npz", "n": int, "episodes": [int, ...]}]
    episodes: [{"id": int, "scenario": str, "network": str, "seed": int, "frames": int}]
    extra:    label_source, depth_source, code_version, config, ... (any JSON)
    """

    kind: str
    shards: list[dict] = field(default_factory=list)
    episodes: list[dict] = field(default_factory=list)
    extra: dict = field(default_factory=dict)
    format_version: int = FORMAT_VERSION

    def __post_init__(self):
        if self.kind not in KINDS:
            raise DatasetError(f"manifest kind must be one of {', '.join(KINDS)}, got {self.kind!r}")

    # -- building
    def add_shard(self, rel_path: str, n: int, episodes: Sequence[int]) -> None:
        self.shards.append({"path": str(rel_path), "n": int(n), "episodes": sorted({int(e) for e in episodes})})

    def add_episode(self, id: int, scenario: str, network: str, seed: int, frames: int, **more) -> None:
        self.episodes.append({"id": int(id), "scenario": str(scenario), "network": str(network), "seed": int(seed),
                              "frames": int(frames), **more})

    @property
    def n(self) -> int:
        return sum(int(s["n"]) for s in self.shards)

    # -- (de)serialising
    def to_dict(self) -> dict:
        out = dict(self.extra)
        out.update({"kind": self.kind, "format_version": int(self.format_version), "shards": self.shards,
                    "episodes": self.episodes})
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = "manifest") -> "Manifest":
        if not isinstance(data, Mapping):
            raise DatasetError(f"{where}: not a JSON object")
        for key in ("kind", "format_version", "shards", "episodes"):
            if key not in data:
                raise DatasetError(f"{where}: missing key {key!r}")
        if data["format_version"] != FORMAT_VERSION:
            raise DatasetError(f"{where}: format_version {data['format_version']!r} is not supported "
                               f"(this code reads {FORMAT_VERSION})")
        if data["kind"] not in KINDS:
            raise DatasetError(f"{where}: kind {data['kind']!r} is not one of {', '.join(KINDS)}")
        shards, episodes = data["shards"], data["episodes"]
        if not isinstance(shards, list) or not all(isinstance(s, Mapping) and "path" in s and "n" in s for s in shards):
            raise DatasetError(f"{where}: 'shards' must be a list of {{path, n, episodes}}")
        if not isinstance(episodes, list) or not all(isinstance(e, Mapping) and "id" in e for e in episodes):
            raise DatasetError(f"{where}: 'episodes' must be a list of {{id, scenario, network, seed, frames}}")
        extra = {k: v for k, v in data.items() if k not in ("kind", "format_version", "shards", "episodes")}
        return cls(kind=data["kind"], shards=[dict(s) for s in shards], episodes=[dict(e) for e in episodes],
                   extra=extra, format_version=int(data["format_version"]))

    def write(self, folder) -> Path:
        path = Path(folder) / MANIFEST_NAME
        write_json_atomic(path, self.to_dict())
        return path

    @classmethod
    def read(cls, folder) -> "Manifest":
        return read_manifest(folder)


def read_manifest(folder) -> Manifest:
    folder = Path(folder)
    if not folder.is_dir():
        raise DatasetError(f"{folder}: dataset folder not found")
    path = folder / MANIFEST_NAME
    if not path.is_file():
        raise DatasetError(f"{folder}: not a dataset folder (no {MANIFEST_NAME})")
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise DatasetError(f"{path}: corrupt manifest ({type(exc).__name__}: {_one_line(exc)})") from None
    return Manifest.from_dict(data, where=str(path))


def write_manifest(folder, manifest: Manifest) -> Path:
    return manifest.write(folder)


def manifest_sha256(folder) -> str:
    """sha256 (hex) of the manifest file's bytes: identifies the data a model was trained on."""
    path = Path(folder) / MANIFEST_NAME
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except FileNotFoundError:
        raise DatasetError(f"{Path(folder)}: not a dataset folder (no {MANIFEST_NAME})") from None


# ------------------------------------------------------------------------------------------ loading


def merge_datasets(sources: Sequence, out_dir) -> Manifest:
    """One augmented dataset from several (DAgger's aggregation): shards rewritten with episode ids made
    unique (source k's episodes follow source k-1's), so the split by episode still holds. Resumable:
    a shard already written is kept (names are deterministic)."""
    out_dir = Path(out_dir)
    (out_dir / SHARDS_DIR).mkdir(parents=True, exist_ok=True)
    merged = Manifest(kind="cosim-augmented")
    next_id = 0
    for k, src in enumerate(sources):
        src = Path(src)
        m = read_manifest(src)
        if m.kind != "cosim-augmented":
            raise DatasetError(f"{src}: merge needs augmented datasets, got {m.kind!r}")
        new_id = {int(e["id"]): next_id + i for i, e in enumerate(m.episodes)}
        next_id += len(m.episodes)
        for e in m.episodes:
            merged.add_episode(new_id[int(e["id"])], e["scenario"], e["network"], int(e["seed"]), int(e["frames"]),
                               source=str(src))
        for sh in m.shards:
            rel = f"{SHARDS_DIR}/src{k:02d}-{Path(sh['path']).name}"
            if not (out_dir / rel).is_file():
                arrays = read_shard(src / sh["path"])
                arrays["episode"] = np.array([new_id[int(e)] for e in arrays["episode"]], np.int32)
                write_shard(out_dir / rel, **arrays)
            merged.add_shard(rel, int(sh["n"]), [new_id[int(e)] for e in sh["episodes"]])
        merged.extra.setdefault("sources", []).append({"path": str(src), "sha256": manifest_sha256(src),
                                                       **{k2: m.extra.get(k2) for k2 in ("method", "label_source")}})
    merged.write(out_dir)
    return merged


def load_arrays(folder, keys: Optional[Sequence[str]] = None, identity_only: bool = False,
                manifest: Optional[Manifest] = None) -> dict[str, np.ndarray]:
    """All shards of a dataset folder concatenated in manifest order, as numpy (images stay uint8).

    Memory is preallocated from the manifest's counts, so peak use is the data plus one shard.
    A collected (not augmented) folder without `identity` loads it as all True.
    `identity_only` keeps the on-trajectory rows only.
    """
    folder = Path(folder)
    manifest = manifest or read_manifest(folder)
    keys = list(AUGMENTED_KEYS if keys is None else keys)
    if not manifest.shards:
        raise DatasetError(f"{folder}: the manifest lists no shards")
    out: dict[str, np.ndarray] = {}
    total = manifest.n if not identity_only else None
    chunks: dict[str, list[np.ndarray]] = {k: [] for k in keys}
    offset = 0
    for entry in manifest.shards:
        shard_path = folder / entry["path"]
        want = [k for k in keys if k != "identity"] + (["identity"] if ("identity" in keys or identity_only) else [])
        arrays = _read_with_identity(shard_path, want, manifest.kind)
        where = str(shard_path)
        n = validate_augmented(arrays, where, keys=[k for k in want if k in AUGMENTED_KEYS])
        if n != int(entry["n"]):
            raise DatasetError(f"{where}: holds {n} samples, the manifest says {entry['n']}")
        if identity_only:
            keep = arrays["identity"]
            for k in keys:
                chunks[k].append(arrays[k][keep])
            continue
        for k in keys:
            if k not in out:
                dtype, shape = AUGMENTED_KEYS.get(k, (arrays[k].dtype, arrays[k].shape[1:]))
                out[k] = np.empty((total,) + tuple(shape), dtype=dtype)
            out[k][offset:offset + n] = arrays[k]
        offset += n
        del arrays
    if identity_only:
        out = {k: (np.concatenate(v) if v else np.empty((0,) + AUGMENTED_KEYS[k][1], AUGMENTED_KEYS[k][0]))
               for k, v in chunks.items()}
    return out


def shard_keys(path) -> list[str]:
    """The array names stored in a shard."""
    path = Path(path)
    if not path.is_file():
        raise DatasetError(f"{path}: shard not found")
    try:
        with np.load(path, allow_pickle=False) as npz:
            return list(npz.files)
    except Exception as exc:
        raise DatasetError(f"{path}: corrupt shard ({type(exc).__name__}: {_one_line(exc)})") from None


def _read_with_identity(path: Path, keys: list[str], kind: str) -> dict[str, np.ndarray]:
    if "identity" in keys and kind == "cosim-collected" and "identity" not in shard_keys(path):
        arrays = read_shard(path, [k for k in keys if k != "identity"])
        n = next(iter(arrays.values())).shape[0] if arrays else 0
        arrays["identity"] = np.ones(n, dtype=bool)
        return arrays
    return read_shard(path, keys)


def split_by_episode(episode_ids, val_fraction: float = 0.15, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """(train_idx, val_idx) over samples whose episode is `episode_ids[i]`; no episode is in both.

    Episodes are shuffled with `seed` and moved to validation until it holds at least val_fraction of
    the samples (at least one episode, and never all of them). val_fraction 0 gives an empty val set.
    Deterministic for a seed; indices are sorted.
    """
    ids = np.asarray(episode_ids).reshape(-1)
    if not 0.0 <= float(val_fraction) < 1.0:
        raise ValueError(f"val_fraction must be in [0, 1), got {val_fraction}")
    if ids.size == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    unique, counts = np.unique(ids, return_counts=True)
    if val_fraction == 0.0:
        return np.arange(ids.size, dtype=np.int64), np.zeros(0, dtype=np.int64)
    if unique.size < 2:
        raise DatasetError(f"a validation split needs at least 2 episodes, the data has {unique.size}; "
                           "use val_fraction 0")
    order = np.random.default_rng(int(seed)).permutation(unique.size)
    target = float(val_fraction) * ids.size
    val_eps, n_val = [], 0
    for i in order[:-1]:  # the last one always stays in train
        if n_val >= target:
            break
        val_eps.append(unique[i])
        n_val += int(counts[i])
    is_val = np.isin(ids, np.asarray(val_eps))
    return np.flatnonzero(~is_val).astype(np.int64), np.flatnonzero(is_val).astype(np.int64)


# ------------------------------------------------------------------------------------ pose frames


def target_pose_in_ego(ego_x: float, ego_y: float, ego_yaw: float,
                       target_x: float, target_y: float, target_yaw: float) -> tuple[float, float, float]:
    """The target's (x, y, yaw) in the ego frame: x forward, y left, yaw wrapped to [-pi, pi)."""
    dx, dy = target_x - ego_x, target_y - ego_y
    c, s = math.cos(ego_yaw), math.sin(ego_yaw)
    dyaw = (target_yaw - ego_yaw + math.pi) % (2.0 * math.pi) - math.pi
    return c * dx + s * dy, -s * dx + c * dy, dyaw


def pose_in_world(ego_x: float, ego_y: float, ego_yaw: float,
                  x: float, y: float, yaw: float) -> tuple[float, float, float]:
    """Inverse of `target_pose_in_ego`: world (x, y, yaw); yaw = ego_yaw + yaw, not wrapped."""
    c, s = math.cos(ego_yaw), math.sin(ego_yaw)
    return ego_x + c * x - s * y, ego_y + s * x + c * y, ego_yaw + yaw


# --------------------------------------------------------------------------------- torch Dataset


def _dataset_class():
    import torch
    from torch.utils.data import Dataset

    class PursuitDataset(Dataset):
        """A map-style torch Dataset over in-memory arrays (images stay uint8 until a batch is built).

        `dataset[i]` gives one sample, `dataset.__getitems__(indices)` a whole batch at once (the
        DataLoader uses it when given a batch_sampler and `collate_fn=collate_batch`), each a dict of
        tensors: image uint8 (.., 128, 128, 3), speeds / pose / control float32, episode, frame,
        identity. `indices` restricts the dataset to those rows (e.g. a split) without copying.
        """

        def __init__(self, arrays: Mapping[str, np.ndarray], indices: Optional[Sequence[int]] = None):
            self.arrays = {k: torch.from_numpy(np.ascontiguousarray(v)) for k, v in arrays.items()}
            n = len(next(iter(self.arrays.values())))
            self.indices = (torch.arange(n) if indices is None
                            else torch.as_tensor(np.asarray(indices, dtype=np.int64)))

        @classmethod
        def from_folder(cls, folder, keys: Optional[Sequence[str]] = None, identity_only: bool = False):
            return cls(load_arrays(folder, keys=keys, identity_only=identity_only))

        def subset(self, indices: Sequence[int]) -> "PursuitDataset":
            sub = cls_ref.__new__(cls_ref)
            sub.arrays = self.arrays
            sub.indices = self.indices[torch.as_tensor(np.asarray(indices, dtype=np.int64))]
            return sub

        def __len__(self) -> int:
            return int(self.indices.numel())

        def __getitem__(self, i: int) -> dict:
            j = self.indices[i]
            return {k: v[j] for k, v in self.arrays.items()}

        def __getitems__(self, idx) -> dict:
            j = self.indices[torch.as_tensor(idx, dtype=torch.int64)]
            return {k: v.index_select(0, j) for k, v in self.arrays.items()}

    cls_ref = PursuitDataset
    PursuitDataset.__module__ = __name__
    PursuitDataset.__qualname__ = "PursuitDataset"
    return PursuitDataset


def collate_batch(batch):
    """collate_fn for a DataLoader over PursuitDataset with a batch_sampler: the batch is already built."""
    return batch


_LAZY_CLASSES: dict[str, Any] = {}


def __getattr__(name: str):
    if name == "PursuitDataset":
        if name not in _LAZY_CLASSES:
            _LAZY_CLASSES[name] = _dataset_class()
        return _LAZY_CLASSES[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _one_line(exc: BaseException, limit: int = 160) -> str:
    text = " ".join(str(exc).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."
