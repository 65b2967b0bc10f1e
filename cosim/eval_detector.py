"""`cosim eval-detector SUITE --out DIR`: the paper's Table III for the classical detector.

For every episode of the suite a ground-truth MPC pursuit is run (no sensors) and its world
snapshots kept. At every `every_frames`-th frame the ego is put back on the target's own path, a
gap d ~ U(min_gap_m, max_gap_m) behind it (so the 5-10, 10-20 and 20-30 m bands are all covered,
on straights and in curves), and the detector (cosim.detection) runs on three point clouds of that
same moment:

- `lidar`: the simulated LiDAR sweep (render.lidar, 64 x 2048, range noise on);
- `sgbm`: the main/stereo_right pair rendered, OpenCV SGBM depth, back-projected (render.stereo),
  every 2nd pixel, pixels on depth edges (stereo's flying pixels) dropped;
- `gt_depth`: the renderer's exact z-depth of the main camera, back-projected the same way.

A frame counts as detected when a box (after the distance pruning) lies within `match_m` of the
true target's centre; the MSEs are over detected frames, of the errors in the ego frame: x is
lateral and y longitudinal as in the paper's table (MSE_x = lateral = our ego-frame y), yaw in
rad². A box that is within `match_m` of no vehicle is a false positive. The target chosen by the
distance heuristic (`select_target` with no track) is scored too.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Optional

import numpy as np

from .errors import UserError

SOURCES = ("lidar", "sgbm", "gt_depth")
BANDS = ((5.0, 10.0), (10.0, 20.0), (20.0, 30.0))


@dataclass(frozen=True)
class EvalConfig:
    every_frames: int = 5
    min_gap_m: float = 5.0  # centre distance wanted between the ego and the target
    max_gap_m: float = 30.0
    match_m: float = 2.0  # a box this close to the target's centre is a detection of it
    stereo_stride_px: int = 2  # every n-th pixel of the depth images becomes a point
    max_depth_m: float = 60.0  # depth points farther than this are dropped
    edge_ratio: float = 0.03  # and pixels on a depth edge (3x3 spread > this x depth): flying pixels
    seed: int = 0

    def __post_init__(self):
        if self.every_frames < 1:
            raise UserError(f"--every must be >= 1, got {self.every_frames}")
        if not 0 < self.min_gap_m < self.max_gap_m:
            raise UserError(f"gaps: need 0 < min_gap_m < max_gap_m, got {self.min_gap_m}, {self.max_gap_m}")


# ------------------------------------------------------------------------------------ placement

def place_behind(track_xy: np.ndarray, track_yaw: np.ndarray, k: int, gap_m: float):
    """(x, y, yaw) on the path `track_xy[:k+1]` whose straight-line distance to point k is `gap_m`,
    searching back along the path; None if the path is not that long yet."""
    p = track_xy[: k + 1]
    if len(p) < 2:
        return None
    dist = np.hypot(p[:, 0] - p[-1, 0], p[:, 1] - p[-1, 1])
    far = np.flatnonzero(dist >= gap_m)
    if not len(far):
        return None
    j = int(far[-1])  # the latest point at least gap_m away; j + 1 is nearer
    if j + 1 > k:
        return None
    d0, d1 = dist[j], dist[j + 1]
    t = 0.0 if d0 == d1 else float(np.clip((d0 - gap_m) / (d0 - d1), 0.0, 1.0))
    xy = p[j] + t * (p[j + 1] - p[j])
    seg = p[j + 1] - p[j]
    yaw = math.atan2(seg[1], seg[0]) if np.hypot(*seg) > 1e-3 else float(track_yaw[j])
    return float(xy[0]), float(xy[1]), yaw


def _gt_in_ego(ego, v):
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    dx, dy = v.x - ego.x, v.y - ego.y
    return c * dx + s * dy, -s * dx + c * dy, math.atan2(math.sin(v.yaw - ego.yaw), math.cos(v.yaw - ego.yaw))


# ------------------------------------------------------------------------------------ evaluation

def evaluate_suite(suite_path, out_dir, config: EvalConfig = EvalConfig(), progress: bool = True,
                   figure: Optional[Path] = None) -> dict:
    """Run the evaluation; write DIR/table3.md, DIR/table3.json and DIR/samples.csv (atomically)."""
    from .batch.suite import load_suite

    suite = load_suite(suite_path)
    rows: list[dict] = []
    t0 = time.monotonic()
    figure_sample = None
    for n, spec in enumerate(suite.episodes):
        ep_rows, sample = _evaluate_episode(spec.scenario, n, config, want_figure=figure is not None
                                            and figure_sample is None)
        rows += ep_rows
        figure_sample = figure_sample or sample
        if progress:
            print(f"cosim eval-detector: {n + 1}/{len(suite.episodes)} episodes ({spec.scenario.network}), "
                  f"{len(rows)} samples, {time.monotonic() - t0:.0f} s", file=sys.stderr, flush=True)
    if not rows:
        raise UserError(f"{suite_path}: no frame had the target {config.min_gap_m}-{config.max_gap_m} m "
                        "ahead on its path; use longer episodes")
    table = summarise(rows, config)
    table.update(suite=str(suite_path), episodes=len(suite.episodes), config=dataclasses.asdict(config),
                 wall_s=round(time.monotonic() - t0, 1))
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    from .record import write_json

    write_json(out / "table3.json", table)
    _write_text(out / "table3.md", markdown(table))
    _write_text(out / "samples.csv", _csv(rows))
    if figure is not None and figure_sample is not None:
        save_topdown_figure(Path(figure), *figure_sample)
    return {"out": str(out), "samples": len(rows), **{s: table["sources"][s]["all"] for s in SOURCES}}


def _evaluate_episode(scenario, index: int, config: EvalConfig, want_figure: bool = False):
    from .detection import detect_vehicles, prune_by_distance, select_target
    from .loop import run_episode
    from .networks import resolve_network
    from .render.lidar import Lidar
    from .render.scene import load_scene_geometry
    from .render.session import RenderSession
    from .render.stereo import StereoConfig, depth_to_ego_points, sgbm_depth
    from .scenario import scenario_from_dict
    from .world import VehicleState

    data = scenario.to_dict()
    data["perception"] = {"type": "ground_truth"}
    data["sensors"] = {}
    data["output"] = {"video": False, "plot": False}
    gt_scenario = scenario_from_dict(data, source=scenario.source or "<eval-detector>")
    worlds = []
    with tempfile.TemporaryDirectory() as tmp:
        run_episode(gt_scenario, Path(tmp), frame_hook=lambda world, _data: worlds.append(world))
    if not worlds:
        return [], None
    track_xy = np.array([[w.target.x, w.target.y] for w in worlds])
    track_yaw = np.array([w.target.yaw for w in worlds])
    net_path = resolve_network(scenario.network).path
    det = scenario.perception.section("lidar")  # the scenario's detector settings, else the defaults
    lidar_cfg = replace(scenario.sensors.lidar, enabled=True)
    camera = replace(scenario.sensors.camera, enabled=True, views=("stereo_left", "stereo_right"))
    stereo = StereoConfig()
    lidar = Lidar(lidar_cfg, load_scene_geometry(net_path, scenario.seed), scenario.seed)
    rows, figure = [], None
    try:
        with RenderSession(net_path, camera, scenario.seed) as session:
            for k in range(0, len(worlds), config.every_frames):
                world = worlds[k]
                rng = np.random.default_rng([config.seed, index, k])
                gap = float(rng.uniform(config.min_gap_m, config.max_gap_m))
                pose = place_behind(track_xy, track_yaw, k, gap)
                if pose is None:
                    continue
                e = world.ego
                ego = VehicleState("ego", pose[0], pose[1], pose[2], world.target.v, e.length_m, e.width_m,
                                   e.height_m, role="ego")
                snap = replace(world, ego=ego)  # the pursuing ego is gone; the sensors ride on the new one
                clouds, sensor_xy = {}, {}
                clouds["lidar"] = lidar.sweep(snap)[:, :3]
                sensor_xy["lidar"] = (lidar_cfg.mount_forward_m, 0.0)
                pair = session.render_rig(snap, ("stereo_left", "stereo_right"))
                left, right = pair["stereo_left"], pair["stereo_right"]
                depth = sgbm_depth(left.rgb, right.rgb, left.intrinsics.fx, camera.stereo_baseline_m, stereo)
                for name, z in (("sgbm", depth), ("gt_depth", left.depth)):
                    clouds[name] = depth_to_ego_points(z, left.intrinsics, left.pose_world, ego,
                                                       config.stereo_stride_px, config.max_depth_m,
                                                       config.edge_ratio)
                    sensor_xy[name] = (camera.mount_forward_m, 0.0)
                gx, gy, gyaw = _gt_in_ego(ego, world.target)
                vehicles = [_gt_in_ego(ego, v)[:2] for v in (world.target, *world.others)]
                row = {"episode": index, "network": scenario.network, "seed": scenario.seed, "frame": world.frame,
                       "distance_m": math.hypot(gx, gy), "gt_x": gx, "gt_y": gy, "gt_yaw": gyaw}
                boxes_by = {}
                ceiling = {"lidar": (lidar_cfg.mount_height_m, math.radians(lidar_cfg.upper_fov_deg))}
                for name in SOURCES:
                    boxes = prune_by_distance(detect_vehicles(clouds[name], det, sensor_xy=sensor_xy[name],
                                                              ceiling=ceiling.get(name)), det)
                    boxes_by[name] = boxes
                    near = min(boxes, key=lambda b: math.hypot(b.x - gx, b.y - gy), default=None)
                    found = near is not None and math.hypot(near.x - gx, near.y - gy) <= config.match_m
                    fp = sum(1 for b in boxes if min(math.hypot(b.x - vx, b.y - vy) for vx, vy in vehicles)
                             > config.match_m)
                    chosen = select_target(boxes, det)
                    row.update({
                        f"{name}_found": found, f"{name}_boxes": len(boxes), f"{name}_fp": fp,
                        f"{name}_selected_ok": chosen is not None and math.hypot(chosen.x - gx, chosen.y - gy)
                        <= config.match_m,
                        f"{name}_dx": near.x - gx if found else math.nan,
                        f"{name}_dy": near.y - gy if found else math.nan,
                        f"{name}_dyaw": math.atan2(math.sin(near.yaw - gyaw), math.cos(near.yaw - gyaw))
                        if found else math.nan,
                        f"{name}_points": int(len(clouds[name]))})
                rows.append(row)
                if want_figure and figure is None and 12.0 < row["distance_m"] < 20.0 and abs(gyaw) > 0.15:
                    figure = (lidar.sweep(snap), clouds["sgbm"], boxes_by, (gx, gy, gyaw, world.target.length_m,
                                                                            world.target.width_m),
                              f"{scenario.network}, frame {world.frame}")
    finally:
        lidar.close()
    return rows, figure


def summarise(rows: list[dict], config: EvalConfig) -> dict:
    dist = np.array([r["distance_m"] for r in rows])
    out = {"samples": len(rows), "bands_m": [list(b) for b in BANDS], "sources": {}}
    for name in SOURCES:
        per = {}
        for label, (lo, hi) in [("all", (BANDS[0][0], BANDS[-1][1]))] + [(f"{a:g}-{b:g}", (a, b)) for a, b in BANDS]:
            sel = [r for r, d in zip(rows, dist) if lo <= d < hi]
            found = [r for r in sel if r[f"{name}_found"]]
            boxes = sum(r[f"{name}_boxes"] for r in sel)
            fps = sum(r[f"{name}_fp"] for r in sel)

            def mse(key):
                vals = np.array([r[key] for r in found], float)
                return round(float(np.mean(vals ** 2)), 4) if len(vals) else None

            per[label] = {
                "frames": len(sel), "detection_rate": round(len(found) / len(sel), 4) if sel else None,
                # the paper's naming: x lateral, y longitudinal (ego frame: y left, x forward)
                "mse_x_lateral_m2": mse(f"{name}_dy"), "mse_y_longitudinal_m2": mse(f"{name}_dx"),
                "mse_yaw_rad2": mse(f"{name}_dyaw"),
                # modulo the box's symmetry (a heading off by pi counts as right), and how often
                "mse_yaw_mod_pi_rad2": round(float(np.mean(np.array([math.remainder(r[f"{name}_dyaw"], math.pi)
                                                                     for r in found]) ** 2)), 4) if found else None,
                "heading_flips": sum(1 for r in found if abs(r[f"{name}_dyaw"]) > math.pi / 2),
                "false_positive_rate": round(fps / boxes, 4) if boxes else None,
                "false_positives_per_frame": round(fps / len(sel), 4) if sel else None,
                "selection_rate": round(sum(r[f"{name}_selected_ok"] for r in sel) / len(sel), 4) if sel else None,
            }
        out["sources"][name] = per
    return out


_NAMES = {"lidar": "LiDAR (64 x 2048)", "sgbm": "SGBM stereo", "gt_depth": "ground-truth depth"}


def markdown(table: dict) -> str:
    def f(v, digits=3):
        return "–" if v is None else f"{v:.{digits}f}"

    lines = ["# Table III: detection error by point-cloud source", "",
             f"{table['samples']} moments from `{table.get('suite', '')}`, the target {BANDS[0][0]:g}–"
             f"{BANDS[-1][1]:g} m ahead on its path. MSE over detected frames; x lateral, y longitudinal (the "
             "paper's naming); MSE_θ mod π counts a box facing the wrong way as right (a box is symmetric), "
             "heading flips are the detected frames more than 90° off; detection rate = frames with a box within "
             f"{table.get('config', {}).get('match_m', 2.0)} m of the target; false-positive rate = boxes near no "
             "vehicle / all boxes.", "",
             "| point cloud | MSE_x lateral (m²) | MSE_y longitudinal (m²) | MSE_θ (rad²) | MSE_θ mod π | "
             "heading flips | detection rate | false-positive rate | frames |", "|---|---|---|---|---|---|---|---|---|"]
    for name in SOURCES:
        a = table["sources"][name]["all"]
        lines.append(f"| {_NAMES[name]} | {f(a['mse_x_lateral_m2'])} | {f(a['mse_y_longitudinal_m2'])} | "
                     f"{f(a['mse_yaw_rad2'], 4)} | {f(a['mse_yaw_mod_pi_rad2'], 4)} | {a['heading_flips']} | "
                     f"{f(a['detection_rate'])} | {f(a['false_positive_rate'])} | {a['frames']} |")
    lines += ["", "By distance band:", "",
              "| point cloud | band (m) | MSE_x (m²) | MSE_y (m²) | MSE_θ (rad²) | detection rate | FP rate "
              "| frames |",
              "|---|---|---|---|---|---|---|---|"]
    for name in SOURCES:
        for a, b in BANDS:
            r = table["sources"][name][f"{a:g}-{b:g}"]
            lines.append(f"| {_NAMES[name]} | {a:g}–{b:g} | {f(r['mse_x_lateral_m2'])} | "
                         f"{f(r['mse_y_longitudinal_m2'])} | {f(r['mse_yaw_rad2'], 4)} | {f(r['detection_rate'])} | "
                         f"{f(r['false_positive_rate'])} | {r['frames']} |")
    lines += ["", "The paper (CARLA, PointRCNN): SGBM 1.50 / 3.00 / 0.24, CDN 4.89 / 3.97 / 0.77, LiDAR 0.18 / 0.05 / "
              "0.04 (MSE_x / MSE_y / MSE_θ).", ""]
    return "\n".join(lines)


def _csv(rows: list[dict]) -> str:
    keys = list(rows[0])
    body = [",".join(keys)]
    for r in rows:
        body.append(",".join(f"{v:.5g}" if isinstance(v, float) else str(v) for v in (r[k] for k in keys)))
    return "\n".join(body) + "\n"


def _write_text(path: Path, text: str) -> None:
    import os

    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    tmp.write_text(text)
    os.replace(tmp, path)


# ------------------------------------------------------------------------------------ figure

def save_topdown_figure(path: Path, lidar_cloud: np.ndarray, stereo_cloud: np.ndarray, boxes_by: dict,
                        gt_box, title: str = "", extent_m: float = 40.0) -> Path:
    """Top-down view (ego frame, x up): LiDAR points by label and height, SGBM points, boxes, the truth."""
    import os

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .geometry import OrientedBox

    fig, axes = plt.subplots(1, 2, figsize=(11, 6.2))
    for ax, cloud, name, label in ((axes[0], lidar_cloud, "lidar", "LiDAR sweep"),
                                   (axes[1], stereo_cloud, "sgbm", "SGBM stereo points")):
        pts = np.asarray(cloud)
        keep = (pts[:, 0] > -5) & (pts[:, 0] < extent_m) & (np.abs(pts[:, 1]) < extent_m / 2)
        pts = pts[keep]
        ground = pts[:, 2] < 0.25
        ax.scatter(-pts[ground, 1], pts[ground, 0], s=0.2, c="0.75", linewidths=0, rasterized=True)
        up = pts[~ground]
        ax.scatter(-up[:, 1], up[:, 0], s=0.6, c=np.clip(up[:, 2], 0.25, 3.0), cmap="viridis", linewidths=0,
                   rasterized=True)
        gx, gy, gyaw, gl, gw = gt_box
        c = OrientedBox(gx, gy, gyaw, gl, gw).corners()
        ax.fill(-c[:, 1], c[:, 0], fill=False, ec="black", lw=1.2, ls="--", label="true target", zorder=3)
        for i, b in enumerate(boxes_by.get(name, [])):
            c = OrientedBox(b.x, b.y, b.yaw, b.length_m, b.width_m).corners()
            ax.fill(-c[:, 1], c[:, 0], fill=False, ec="tab:orange", lw=1.5, label="detected boxes" if i == 0 else None,
                    zorder=4)
        if pts.shape[1] > 3:  # the LiDAR's label column: ground truth, for the picture only
            car = pts[:, 3] > 0
            ax.scatter(-pts[car, 1], pts[car, 0], s=2.0, c="tab:red", linewidths=0, zorder=5,
                       label="returns from cars (label > 0)")
        ax.plot([0], [0], marker="^", color="tab:blue", ms=8, ls="none", label="ego (sensor)")
        ax.set_xlim(-extent_m / 2, extent_m / 2)
        ax.set_ylim(-5, extent_m)
        ax.set_aspect("equal")
        ax.set_xlabel("lateral (m, right positive)")
        ax.set_ylabel("forward x (m)")
        ax.set_title(f"{label}: {title}", fontsize=10)
        ax.legend(loc="lower right", fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    return path
