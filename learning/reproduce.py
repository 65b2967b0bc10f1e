"""`cosim reproduce --preset small|paper --out DIR`: the paper's comparison, end to end, resumable.

Stages (each leaves DIR/stages/<key>.json when it finished; a rerun skips those, and every stage's
own command resumes inside itself: collection per episode, augmentation per shard, training per epoch,
evaluation per episode):

    collect   DIR/data/<source>      MPC-driven, MPC-labelled episodes (cosim collect); the source is
                                     "gt" (ground-truth labels) or "lidar" (the MPC sees the LiDAR
                                     detector; labels are the detector's, no ground truth in training)
    augment   DIR/aug/<name>         cosim augment: none | three_camera | warp (GT or SGBM depth) | rerender
    train     DIR/models/<name>      cosim train pose / control
    dagger    DIR/dagger/round<k>    the previous round's policy drives, the MPC labels, data aggregated
    eval      DIR/eval               one cosim batch over every method x network x seed x level
    frames    DIR/frames             first-person frames of Baseline and Ours after a perturbation
    report    DIR/report.md, .html, tables.json, figures

Methods (the paper's rows, `METHODS`) name their data and their networks; rows whose parts are not
available (the LiDAR detector and SGBM depth) are reported as "needs perception", nothing faked.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional, Sequence

import numpy as np

from cosim.errors import UserError

STAGES_DIR = "stages"
REPORT_VERSION = 1


# ------------------------------------------------------------------------------------------- presets

@dataclass(frozen=True)
class Preset:
    """Everything a reproduction's size depends on; written into the report."""

    name: str
    train_networks: tuple[str, ...]
    train_seeds: tuple[int, ...]
    collect_duration_s: float
    every_frames: int  # record every N-th control step
    step_s: float
    views_fast: int
    views_slow: int
    lateral_step_m: float
    backbone: str
    pose_samples: int  # images a pose model sees in training (same budget for every method)
    pose_min_epochs: int
    pose_batch: int
    control_epochs: int
    dagger_rounds: int
    dagger_seeds: tuple[int, ...]  # seeds of each round's policy-driven episodes (one per train network)
    eval_seeds: tuple[int, ...]
    unseen_networks: tuple[str, ...]
    eval_duration_s: float
    levels: tuple[float, ...]  # perturbation levels on held-out routes
    unseen_levels: tuple[float, ...]
    workers: int
    threads: int = 0  # torch threads in training (0: torch's default)
    description: str = ""

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


PRESETS: dict[str, Preset] = {
    # Sized for <= 60 min on a 2-core CPU (see docs/reproduce.md for the measured stage times).
    "small": Preset(
        name="small", train_networks=("roundabout", "town", "sumo:A10KW"), train_seeds=(10, 11),
        collect_duration_s=60.0, every_frames=2, step_s=0.1, views_fast=8, views_slow=8, lateral_step_m=0.5,
        backbone="compact", pose_samples=15_000, pose_min_epochs=2, pose_batch=128, control_epochs=60,
        dagger_rounds=2, dagger_seeds=(20, 21), eval_seeds=(0, 1), unseen_networks=("sumo:DRT", "sumo:bs3d"),
        eval_duration_s=30.0, levels=(0.0, 0.5), unseen_levels=(0.0, 0.5), workers=2,
        description="3 training networks x 2 seeds x 60 s, 8 views per frame (lateral sweep 0.5 m apart), "
                    "compact PoseCNN, 15k training images per model; evaluation 30 s on 2 held-out seeds, levels 0 and 0.5"),
    # The paper's sizes: released view counts, AlexNet-shaped backbone, released schedule.
    "paper": Preset(
        name="paper", train_networks=("roundabout", "roundabout2", "grid", "town", "sumo:A10KW"),
        train_seeds=(10, 11, 12, 13, 14, 15), collect_duration_s=100.0, every_frames=1, step_s=0.1,
        views_fast=32, views_slow=22, lateral_step_m=0.2, backbone="alexnet", pose_samples=0, pose_min_epochs=120,
        pose_batch=256, control_epochs=120, dagger_rounds=3, dagger_seeds=(20, 21, 22), eval_seeds=(0, 1, 2, 3, 4),
        unseen_networks=("sumo:DRT", "sumo:bs3d"), eval_duration_s=100.0,
        levels=(0.0, 0.1, 0.2, 0.3, 0.4, 0.5), unseen_levels=(0.0, 0.1, 0.2, 0.3, 0.4, 0.5),
        workers=max(1, (os.cpu_count() or 2)),
        description="5 training networks x 6 seeds x 100 s, every step, 32/22 views per frame (0.2 m sweep), "
                    "AlexNet-shaped PoseCNN, 120 epochs with the released schedule; evaluation 100 s, 5 seeds"),
    # A smoke preset for tests and a first look (minutes): the same stages, tiny sizes.
    "tiny": Preset(
        name="tiny", train_networks=("roundabout",), train_seeds=(10, 11), collect_duration_s=8.0, every_frames=4,
        step_s=0.1, views_fast=3, views_slow=3, lateral_step_m=0.5, backbone="compact", pose_samples=64,
        pose_min_epochs=1, pose_batch=16, control_epochs=2, dagger_rounds=1, dagger_seeds=(20,),
        eval_seeds=(0,), unseen_networks=("grid",), eval_duration_s=6.0, levels=(0.0, 0.5), unseen_levels=(0.0,),
        workers=1, description="smoke test of every stage; its numbers mean nothing"),
}


# ------------------------------------------------------------------------------------------- methods

@dataclass(frozen=True)
class Method:
    key: str
    label: str
    tables: tuple[str, ...]  # "I", "II"
    source: str = "gt"  # collected data: "gt" | "lidar"
    augment: str = "none"  # none | three_camera | warp | rerender
    depth: str = "ground_truth"  # warp depth: ground_truth | sgbm
    drive: str = "policy"  # policy (CNN + MLP) | gt_pose_mlp | cnn_mpc | mpc | dagger
    uses: str = ""  # the method whose networks a module row reuses (gt_pose_mlp, cnn_mpc)
    perturbation_sweep: bool = True
    paper: Optional[dict] = None  # the paper's numbers (RC %, IC, MTE, CD), labelled as the paper's
    note: str = ""


METHODS: tuple[Method, ...] = (
    Method("baseline", "Baseline (on-trajectory only)", ("I",),
           paper={"rc": 36.87, "ic": 0.01, "mte": 2.90, "cd": 0.29}),
    Method("three_camera", "Three-camera (Bojarski et al.)", ("I",), augment="three_camera",
           paper={"rc": 40.09, "ic": 0.11, "mte": 2.15, "cd": 0.48}),
    Method("ours_sgbm", "Ours (SGBM depth + LiDAR-detector labels)", ("I", "II"), source="lidar", augment="warp",
           depth="sgbm", paper={"rc": 90.88, "ic": 0.41, "mte": 0.80, "cd": 0.24},
           note="the paper's Stereo-depth row; its Table II row uses self-supervised depth (90.72 / 0.49 / 0.61 / 0.21)"),
    Method("ours_gt_depth", "Ours (GT depth + LiDAR-detector labels)", ("I", "II"), source="lidar", augment="warp",
           paper={"rc": 91.13, "ic": 0.46, "mte": 0.62, "cd": 0.19}),
    Method("oracle", "Oracle (GT depth + GT relative transform)", ("I", "II"), augment="warp",
           paper={"rc": 92.90, "ic": 0.42, "mte": 0.57, "cd": 0.17}),
    Method("rerender", "Re-render (exact offset views; not in the paper)", ("I",), augment="rerender"),
    Method("dagger", "DAgger (Ross et al. 2011; not in the paper)", ("I",), drive="dagger"),
    Method("sgbm_gt_labels", "SGBM depth + GT labels", ("II",), augment="warp", depth="sgbm",
           perturbation_sweep=False, paper={"rc": 90.42, "ic": 0.51, "mte": 0.54, "cd": 0.19},
           note="the paper's row uses self-supervised depth"),
    Method("gt_pose_mlp", "GT pose -> ControlMLP (Ours' MLP)", ("II",), source="lidar", drive="gt_pose_mlp",
           uses="ours_sgbm", perturbation_sweep=False, paper={"rc": 100.0, "ic": 0.19, "mte": 0.85, "cd": 0.10}),
    Method("cnn_mpc", "PoseCNN -> MPC (Ours' CNN)", ("II",), source="lidar", drive="cnn_mpc", uses="ours_sgbm",
           perturbation_sweep=False, paper={"rc": 91.30, "ic": 0.13, "mte": 0.78, "cd": 0.13}),
    Method("mpc", "MPC on ground-truth pose (the expert; reference)", ("I",), drive="mpc"),
)
METHOD_BY_KEY = {m.key: m for m in METHODS}
OURS = "ours_sgbm"


def perception_available() -> dict[str, bool]:
    """Which no-ground-truth parts this installation has: the LiDAR detector and SGBM depth."""
    from cosim import components  # noqa: F401  (registers the built-in plug-ins)
    from cosim.registry import names

    try:
        lidar = "lidar" in names("perception")
    except Exception:  # an unknown registry kind: the part is not there
        lidar = False
    try:
        from cosim.render import stereo  # noqa: F401

        sgbm = hasattr(stereo, "sgbm_depth")
    except ImportError:
        sgbm = False
    return {"lidar": lidar, "sgbm": sgbm}


def method_missing(method: Method, have: dict[str, bool]) -> Optional[str]:
    """Why a method cannot run here ("needs perception: ..."), or None."""
    need = []
    if method.source == "lidar" and not have["lidar"]:
        need.append("the LiDAR detector")
    if method.depth == "sgbm" and not have["sgbm"]:
        need.append("SGBM depth")
    if method.uses and METHOD_BY_KEY[method.uses].depth == "sgbm" and not have["sgbm"]:
        need.append("SGBM depth")
    return f"needs perception ({' and '.join(dict.fromkeys(need))})" if need else None


# ------------------------------------------------------------------------------------------- stages

@dataclass
class Stage:
    key: str
    title: str
    estimate_s: float
    run: Callable[[], dict]


class Reproduction:
    def __init__(self, preset: Preset, out_dir, progress: bool = True, only: Optional[Sequence[str]] = None,
                 backend: str = "local", ray_address: Optional[str] = None):
        self.p = preset
        self.backend, self.ray_address = backend, ray_address
        self.out = Path(out_dir).resolve()
        self.progress = progress
        self.have = perception_available()
        self.methods = [m for m in METHODS if only is None or m.key in only]
        self.runnable = [m for m in self.methods if method_missing(m, self.have) is None]

    # ---- paths
    def data(self, source: str) -> Path:
        return self.out / "data" / source

    def aug(self, name: str) -> Path:
        return self.out / "aug" / name

    def model(self, name: str) -> Path:
        return self.out / "models" / name

    # ---- plan
    def stages(self) -> list[Stage]:
        p, st = self.p, []
        sources = sorted({m.source for m in self.runnable if m.drive != "mpc"} | {"gt"})
        n_train_eps = len(p.train_networks) * len(p.train_seeds)
        frames = n_train_eps * p.collect_duration_s / p.step_s / p.every_frames
        views = frames * (p.views_fast + p.views_slow) / 2
        for source in sources:
            st.append(Stage(f"collect-{source}", f"collect {source}", 1.1 * n_train_eps * p.collect_duration_s
                            / max(1, min(p.workers, n_train_eps)) * (1.6 if source == "lidar" else 1.0),
                            lambda s=source: self._collect(s)))
        for name, (source, method, depth) in self._augment_sets().items():
            rate = {"warp": 250.0, "rerender": 120.0, "none": 600.0, "three_camera": 500.0}[method]
            n = views if method in ("warp", "rerender") else frames * (3 if method == "three_camera" else 1)
            st.append(Stage(f"augment-{name}", f"augment {name}", 10 + n / rate * (1.5 if depth == "sgbm" else 1),
                            lambda n=name: self._augment(n)))
        for source in sources:
            st.append(Stage(f"train-control_{source}", f"train control ({source} labels)", 30 + p.control_epochs,
                            lambda s=source: self._train_control(f"control_{s}", self.aug(f"none_{s}"))))
        for m in self.runnable:
            if m.drive == "policy":
                st.append(Stage(f"train-pose_{m.key}", f"train pose {m.key}", 20 + self._pose_samples_est() / 400,
                                lambda m=m: self._train_pose(f"pose_{m.key}", self.aug(self._aug_name(m)))))
        if any(m.drive == "dagger" for m in self.runnable):
            for r in range(1, p.dagger_rounds + 1):
                st.append(Stage(f"dagger-{r}", f"DAgger round {r}",
                                len(p.train_networks) * p.collect_duration_s * 1.3 / max(1, p.workers)
                                + 30 + self._pose_samples_est() / 400, lambda r=r: self._dagger_round(r)))
        episodes = self.eval_episodes()
        # Keyed by what they cover: adding a method later (e.g. once perception exists) reruns these,
        # and the batch underneath reuses every episode already finished.
        tag = _digest([m.key for m in self.runnable])
        st.append(Stage(f"eval-{tag}", f"evaluate ({len(episodes)} episodes)",
                        len(episodes) * (4 + p.eval_duration_s / p.step_s / 80) / max(1, p.workers), self._evaluate))
        st.append(Stage(f"frames-{tag}", "first-person frames", 60, self._frames))
        st.append(Stage(f"report-{tag}", "report", 20, self._report))
        return st

    def _pose_samples_est(self) -> float:
        return self.p.pose_samples or 120 * 20_000

    def _aug_name(self, m: Method) -> str:
        if m.augment in ("none", "three_camera", "rerender"):
            return f"{m.augment}_{m.source}"
        return f"warp_{'sgbm' if m.depth == 'sgbm' else 'gtdepth'}_{m.source}"

    def _augment_sets(self) -> dict[str, tuple[str, str, str]]:
        sets: dict[str, tuple[str, str, str]] = {}
        for m in self.runnable:
            if m.drive == "mpc":
                continue
            sets[f"none_{m.source}"] = (m.source, "none", "ground_truth")  # control MLP and baseline
            if m.drive == "policy":
                sets[self._aug_name(m)] = (m.source, m.augment, m.depth)
        return dict(sorted(sets.items()))

    # ---- run
    def run(self) -> dict:
        prev = self.out / "preset.json"
        if prev.is_file():
            try:
                before = json.loads(prev.read_text()).get("preset")
            except (OSError, ValueError):
                before = None
            now = json.loads(json.dumps(self.p.to_dict()))
            if {k: v for k, v in (before or {}).items() if k != "workers"} != \
                    {k: v for k, v in now.items() if k != "workers"}:  # workers never change a result
                raise UserError(f"{self.out}: holds a reproduction with another preset "
                                f"({(before or {}).get('name', '?')}); resume it with that preset or use another --out")
        from cosim.outputs import open_folder

        open_folder(self.out, "reproduce")  # new, empty or a reproduction: never a folder of the user's
        (self.out / STAGES_DIR).mkdir(exist_ok=True)
        _write_json(self.out / "preset.json", {"preset": self.p.to_dict(), "perception": self.have,
                                               "methods": [m.key for m in self.methods]})
        stages = self.stages()
        t0 = time.monotonic()
        spent_est = spent_real = 0.0
        results = {}
        for i, stage in enumerate(stages, 1):
            marker = self.out / STAGES_DIR / f"{stage.key}.json"
            if marker.is_file():
                results[stage.key] = json.loads(marker.read_text())
                self._say(f"stage {i}/{len(stages)} {stage.title}: done earlier, skipped")
                continue
            left_est = sum(s.estimate_s for s in stages[i - 1:])
            scale = spent_real / spent_est if spent_est > 0 else 1.0
            self._say(f"stage {i}/{len(stages)} {stage.title}; elapsed {(time.monotonic() - t0) / 60:.1f} min, "
                      f"about {left_est * scale / 60:.0f} min left")
            s0 = time.monotonic()
            out = stage.run() or {}
            wall = time.monotonic() - s0
            spent_est += stage.estimate_s
            spent_real += wall
            out = {"stage": stage.key, "wall_s": round(wall, 1), **out}
            _write_json(marker, out)
            results[stage.key] = out
        self._say(f"done in {(time.monotonic() - t0) / 60:.1f} min: {self.out / 'report.md'}")
        return {"out": str(self.out), "report": str(self.out / "report.md"),
                "stages": {k: v.get("wall_s") for k, v in results.items()}}

    def _say(self, text: str) -> None:
        if self.progress:
            print(f"cosim reproduce: {text}", file=sys.stderr, flush=True)

    # ---- collect
    def _suite_dict(self, name: str, networks, seeds, duration_s: float) -> dict:
        return {"name": name, "description": f"cosim reproduce --preset {self.p.name}: {name}",
                "base": {"name": name, "network": networks[0], "duration_s": duration_s, "step_s": self.p.step_s,
                         "controller": {"type": "mpc"}, "output": {"video": False}},
                "matrix": {"network": list(networks), "seed": list(seeds)},
                "timeout_s": 3600, "recycle_after": 5}

    def _write_suite(self, name: str, data: dict) -> Path:
        import yaml

        path = self.out / "suites" / f"{name}.yaml"
        path.parent.mkdir(parents=True, exist_ok=True)
        _atomic_text(path, yaml.safe_dump(data, sort_keys=False))
        return path

    def _collect(self, source: str, driver: Optional[Path] = None, seeds=None, out: Optional[Path] = None,
                 name: Optional[str] = None) -> dict:
        from .collect import collect

        name = name or f"collect_{source}"
        suite = self._write_suite(name, self._suite_dict(name, self.p.train_networks, seeds or self.p.train_seeds,
                                                         self.p.collect_duration_s))
        # "lidar": the MPC drives on the LiDAR detector's track and its estimate is the label
        res = collect(suite, out or self.data(source), workers=self.p.workers, every_frames=self.p.every_frames,
                      driver=str(driver) if driver else None, backend=self.backend, ray_address=self.ray_address,
                      progress=self.progress, label_source="lidar" if source == "lidar" else "ground_truth")
        if res["failed"]:
            raise UserError(f"reproduce: {res['failed']} collection episodes failed in {res['out']}; "
                            "see its report.md, then rerun the same command")
        return res

    # ---- augment
    def _augment_config(self):
        from .augment import AugmentConfig

        return AugmentConfig(views_fast=self.p.views_fast, views_slow=self.p.views_slow,
                             lateral_step_m=self.p.lateral_step_m)

    def _augment(self, name: str) -> dict:
        from .pipeline import augment_dataset

        source, method, depth = self._augment_sets()[name]
        kwargs = {"depth_source": "sgbm"} if depth == "sgbm" else {}  # SGBM on the recorded stereo pair
        return augment_dataset(self.data(source), self.aug(name), method, self._augment_config(), seed=0,
                               progress=self.progress, workers=self.p.workers, **kwargs)

    # ---- train
    def _train_cfg(self, kind: str, n_train: int):
        from .train import TrainConfig

        p = self.p
        if kind == "control":
            e = p.control_epochs
            return TrainConfig(epochs=e, batch_size=256, lr_milestones_epochs=_milestones(e),
                               lr_factors=(0.1, 0.001), seed=0, num_threads=p.threads)
        if p.pose_samples:
            e = max(p.pose_min_epochs, math.ceil(p.pose_samples / max(1, n_train)))
        else:
            e = p.pose_min_epochs
        return TrainConfig(epochs=e, batch_size=p.pose_batch, backbone=p.backbone, lr_milestones_epochs=_milestones(e),
                           lr_factors=(0.1, 0.001), seed=0, num_threads=p.threads)

    def _train_pose(self, name: str, data: Path) -> dict:
        from .train import train

        n = _n_train_estimate(data)
        res = train("pose", data, self.model(name), self._train_cfg("pose", n), progress=self.progress)
        return _train_summary(res)

    def _train_control(self, name: str, data: Path) -> dict:
        from .train import train

        res = train("control", data, self.model(name), self._train_cfg("control", 0), progress=self.progress)
        return _train_summary(res)

    def policy_paths(self, m: Method) -> tuple[Optional[Path], Path]:
        """(pose, control) best.pt of a method."""
        if m.drive == "dagger":
            r = self.p.dagger_rounds
            return self.model(f"dagger_pose_{r}") / "best.pt", self.model(f"dagger_control_{r}") / "best.pt"
        if m.drive in ("gt_pose_mlp", "cnn_mpc"):
            pose, control = self.policy_paths(METHOD_BY_KEY[m.uses])
            return (None if m.drive == "gt_pose_mlp" else pose), control
        return self.model(f"pose_{m.key}") / "best.pt", self.model(f"control_{m.source}") / "best.pt"

    # ---- DAgger
    def _dagger_round(self, r: int) -> dict:
        """Round r: the round r-1 policy (round 0: Baseline) drives, the MPC labels; aggregate; retrain."""
        from .dataset import merge_datasets

        base = self.out / "dagger" / f"round{r}"
        prev_pose, prev_control = (self.policy_paths(METHOD_BY_KEY["baseline"]) if r == 1 else
                                   (self.model(f"dagger_pose_{r - 1}") / "best.pt",
                                    self.model(f"dagger_control_{r - 1}") / "best.pt"))
        driver = base / "driver.json"
        base.mkdir(parents=True, exist_ok=True)
        _write_json(driver, {"pose": str(prev_pose), "control": str(prev_control)})
        seed = self.p.dagger_seeds[(r - 1) % len(self.p.dagger_seeds)]
        t0 = time.monotonic()
        col = self._collect("gt", driver=driver, seeds=[seed], out=base / "data", name=f"dagger_round{r}")
        sim_s = time.monotonic() - t0
        from .pipeline import augment_dataset

        augment_dataset(base / "data", base / "aug", "none", self._augment_config(), seed=0, progress=self.progress,
                        workers=self.p.workers)
        sources = [self.aug("none_gt")] + [self.out / "dagger" / f"round{k}" / "aug" for k in range(1, r + 1)]
        merged = base / "merged"
        merge_datasets(sources, merged)
        pose = self._train_pose(f"dagger_pose_{r}", merged)
        control = self._train_control(f"dagger_control_{r}", merged)
        return {"frames_collected": col["frames"], "episodes": col["episodes"], "collect_wall_s": round(sim_s, 1),
                "simulated_s": col["episodes"] * self.p.collect_duration_s, "pose": pose, "control": control}

    # ---- evaluation
    def eval_episodes(self) -> list[dict]:
        """Every evaluation episode as suite overrides (name = method key; group in `description`)."""
        p, eps = self.p, []
        for m in self.runnable:
            for group, networks, levels in (("held_out_routes", p.train_networks, p.levels),
                                            ("unseen_networks", p.unseen_networks, p.unseen_levels)):
                if not m.perturbation_sweep:
                    levels = tuple(lv for lv in levels if lv == 0.0) or levels[:1]
                for net in networks:
                    for seed in p.eval_seeds:
                        for level in levels:
                            eps.append({"name": f"{m.key}", "network": net, "seed": seed,
                                        "perturbation.level": float(level), **self._drive_overrides(m)})
        return eps

    def _drive_overrides(self, m: Method) -> dict:
        if m.drive == "mpc":
            return {"controller.type": "mpc", "sensors.camera.enabled": False}
        pose, control = self.policy_paths(m)
        if m.drive == "cnn_mpc":
            return {"controller.type": "mpc", "perception.type": "pose_cnn",
                    "perception.pose_cnn.checkpoint": str(pose)}
        return {"controller.type": "policy", "controller.policy.pose": str(pose) if pose else "",
                "controller.policy.control": str(control)}

    def eval_suite_dict(self) -> dict:
        p = self.p
        base = {"name": "reproduce_eval", "network": p.train_networks[0], "duration_s": p.eval_duration_s,
                "step_s": p.step_s, "controller": {"type": "mpc"},
                "sensors": {"camera": {"enabled": True, "views": ["policy"], "policy_from_main": True}},
                "output": {"video": False}}
        return {"name": "reproduce_eval", "description": f"cosim reproduce --preset {p.name}: evaluation",
                "base": base, "episodes": self.eval_episodes(), "timeout_s": 3600, "recycle_after": 10}

    def _evaluate(self) -> dict:
        from cosim.batch.driver import run_suite
        from cosim.batch.suite import load_suite

        suite = load_suite(self._write_suite("eval", self.eval_suite_dict()))
        res = run_suite(suite, self.out / "eval", workers=self.p.workers, backend=self.backend,
                        ray_address=self.ray_address, progress=self.progress)
        return {"episodes": res.n_episodes, "failed": res.n_failed, "episodes_wall_s": round(res.episodes_wall_s, 1)}

    # ---- frames
    def _frames(self) -> dict:
        """Baseline and Ours, same route and seed, the moment after the first perturbation that moved most."""
        from cosim.loop import render_moment
        from cosim.scenario import load_scenario

        ours = OURS if any(m.key == OURS for m in self.runnable) else (
            "oracle" if any(m.key == "oracle" for m in self.runnable) else None)
        if ours is None or not any(m.key == "baseline" for m in self.runnable):
            return {"frames": []}
        level = max(self.p.levels)
        net, seed = self.p.train_networks[-1], self.p.eval_seeds[0]
        # Perturbations act at frames with frame % 40 in {30, 31, 32}: look 1 s after the second one.
        at = min(self.p.eval_duration_s - self.p.step_s, 7.3 + 1.0)
        written = []
        for key in ("baseline", ours):
            m = METHOD_BY_KEY[key]
            overrides = {"network": net, "seed": seed, "perturbation.level": level,
                         "sensors.camera.enabled": True, "sensors.camera.views": ["policy", "main"],
                         "sensors.camera.policy_from_main": True, **self._drive_overrides(m)}
            scenario = load_scenario(_base_scenario_file(self.out), overrides)
            paths = render_moment(scenario, at, self.out / "frames" / key)
            written += [str(Path(p).relative_to(self.out)) for p in paths]
        return {"frames": written, "at_s": at, "network": net, "seed": seed, "level": level}

    # ---- report
    def _report(self) -> dict:
        from .reproduce_report import write_reproduce_report

        return write_reproduce_report(self)


# ------------------------------------------------------------------------------------------- helpers

def _milestones(epochs: int) -> tuple[int, ...]:
    """The released schedule's shape (drops at 1/6 and 5/8 of 120 epochs), scaled; at least one epoch apart."""
    a = max(1, round(epochs * 20 / 120))
    b = max(a + 1, round(epochs * 75 / 120))
    return (a, b)


def _digest(value) -> str:
    import hashlib

    return hashlib.sha1(json.dumps(value, sort_keys=True).encode()).hexdigest()[:8]


def _n_train_estimate(data: Path) -> int:
    """Training samples after the episode split holds out about 15 % (TrainConfig.val_fraction)."""
    from .dataset import read_manifest

    return int(read_manifest(data).n * 0.85)


def _train_summary(res) -> dict:
    return {"epochs": res.epochs_done, "best_epoch": res.best_epoch, "best_val_loss": res.best_val_loss,
            "n_train": res.n_train, "n_val": res.n_val, "samples_per_s": round(float(res.samples_per_s), 1)
            if res.samples_per_s == res.samples_per_s else None,
            "val": {k: res.metrics[k] for k in ("split", "mae_x_m", "mae_y_m", "mae_yaw_deg", "mae_throttle",
                                                 "mae_steer") if k in res.metrics}}


def _write_json(path: Path, data) -> None:
    from cosim.record import json_default

    _atomic_text(path, json.dumps(data, indent=1, default=json_default) + "\n")


def _atomic_text(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + f".tmp{os.getpid()}")
    tmp.write_text(text)
    os.replace(tmp, path)


def _base_scenario_file(out: Path) -> Path:
    """A scenario file holding the evaluation base (so --set style overrides apply as in `cosim run`)."""
    import yaml

    data = yaml.safe_load((out / "suites" / "eval.yaml").read_text())["base"]
    path = out / "suites" / "eval_base.yaml"
    _atomic_text(path, yaml.safe_dump(data, sort_keys=False))
    return path


def reproduce(preset: str, out_dir, progress: bool = True, methods: Optional[Sequence[str]] = None,
              workers: Optional[int] = None, backend: str = "local", ray_address: Optional[str] = None) -> dict:
    """Run (or resume) a reproduction; `workers` overrides the preset's parallel episodes."""
    if preset not in PRESETS:
        raise UserError(f"--preset: expected one of {', '.join(PRESETS)}, got {preset!r}")
    p = PRESETS[preset]
    if workers is not None:
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
            raise UserError(f"--workers must be an integer >= 1, got {workers!r}")
        p = dataclasses.replace(p, workers=workers)
    if methods:
        unknown = [m for m in methods if m not in METHOD_BY_KEY]
        if unknown:
            raise UserError(f"--methods: unknown method {unknown[0]!r}; expected some of {', '.join(METHOD_BY_KEY)}")
        need = set(methods)
        for m in list(need):  # rows that reuse another method's networks need it
            if METHOD_BY_KEY[m].uses:
                need.add(METHOD_BY_KEY[m].uses)
            if m == "dagger":
                need.add("baseline")
        methods = [m.key for m in METHODS if m.key in need]
    return Reproduction(p, out_dir, progress=progress, only=methods, backend=backend, ray_address=ray_address).run()
