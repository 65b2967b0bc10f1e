"""Render timing: median ms per frame for the main camera (RGB + depth) and the policy camera.

    python -m render.bench [--frames 60] [network ...]      # prints one JSON object

The ego drives along real lanes of each network (2 m per frame over its longest lanes) with a
target 15 m ahead and a few parked cars, so culling and the draw lists change every frame.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from dataclasses import replace
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from cosim.world import VehicleState, WorldSnapshot


def resolve_net_path(spec: str) -> Path:
    try:
        from cosim.networks import resolve_network
    except ImportError:  # early trees: resolve sumo:<folder> and paths directly
        resolve_network = None
    if resolve_network is not None:
        return Path(resolve_network(spec).path)
    if spec.startswith("sumo:"):
        import sumo

        folder = Path(sumo.SUMO_HOME) / "tools" / "game" / spec[5:]
        nets = sorted(folder.glob("*.net.xml"))
        if nets:
            return nets[0]
    return Path(spec)


def drive_along_lanes(net_path: Path, n_frames: int, step_m: float = 2.0, gap_m: float = 15.0):
    """Snapshots of an ego moving along the network's longest passenger lanes, a target ahead."""
    from cosim.roadmap import RoadMap

    roadmap = RoadMap.from_net(net_path)
    lanes = [ln for ln in roadmap.lanes if ln.allows_passenger and not ln.is_internal and ln.length_m > gap_m + 10]
    if not lanes:
        lanes = [ln for ln in roadmap.lanes if ln.allows_passenger and ln.length_m > 5]
    lanes.sort(key=lambda ln: (-ln.length_m, ln.id))
    snapshots = []
    palette = [(40, 90, 200), (230, 230, 230), (30, 30, 30), (90, 160, 90), (200, 170, 40)]
    for lane in lanes:
        cl = lane.centerline
        seg = np.linalg.norm(np.diff(cl, axis=0), axis=1)
        arc = np.concatenate([[0.0], np.cumsum(seg)])

        def pose(s):
            s = float(np.clip(s, 0.0, arc[-1] - 0.5))
            x, y = np.interp(s, arc, cl[:, 0]), np.interp(s, arc, cl[:, 1])
            x2, y2 = np.interp(s + 0.5, arc, cl[:, 0]), np.interp(s + 0.5, arc, cl[:, 1])
            return float(x), float(y), math.atan2(y2 - y, x2 - x)

        s = 2.0
        while s + gap_m < arc[-1] and len(snapshots) < n_frames:
            ex, ey, eyaw = pose(s)
            tx, ty, tyaw = pose(s + gap_m)
            ego = VehicleState("ego", ex, ey, eyaw, 8.0, 4.5, 1.8, role="ego")
            target = VehicleState("target", tx, ty, tyaw, 8.0, 4.5, 1.8, role="target",
                                  braking=len(snapshots) % 20 < 5)
            others = []
            for k, ahead in enumerate((30.0, 45.0, 60.0)):
                if s + ahead < arc[-1]:
                    ox, oy, oyaw = pose(s + ahead)
                    others.append(VehicleState(f"car{k}", ox, oy, oyaw, 8.0, 4.3, 1.7,
                                               color=palette[k % len(palette)]))
            snapshots.append(WorldSnapshot(len(snapshots), 0.1 * len(snapshots), ego, target, tuple(others)))
            s += step_m
        if len(snapshots) >= n_frames:
            break
    return snapshots


def bench_render(networks: Sequence[str] = ("town", "sumo:A10KW"), n_frames: int = 60, camera=None,
                 seed: int = 0, warmup_frames: int = 5) -> dict:
    """Median ms per frame (main 1200x352 RGB + depth, policy 128x128) and triangles drawn, per network."""
    from cosim.scenario import CameraConfig

    from .session import RenderSession

    camera = camera or CameraConfig()
    camera = replace(camera, enabled=True)
    results: dict = {"n_frames": int(n_frames), "networks": {}}
    for spec in networks:
        net_path = resolve_net_path(spec)
        t0 = time.perf_counter()
        snapshots = drive_along_lanes(net_path, n_frames + warmup_frames)
        with RenderSession(net_path, camera, seed) as session:
            setup_s = time.perf_counter() - t0
            info = session.info()
            entry = {"net_path": str(net_path), "setup_s": round(setup_s, 3),
                     "scene_triangles": info["scene_triangles"], "tiles": info["tiles"]}
            for which in ("main", "policy"):
                walls, cpus, tris = [], [], []
                for i, snap in enumerate(snapshots):
                    t, c = time.perf_counter(), time.process_time()
                    session.render(snap, which)
                    wall, cpu = time.perf_counter() - t, time.process_time() - c
                    if i >= warmup_frames:
                        walls.append(wall)
                        cpus.append(cpu)
                        tris.append(session.last_stats["triangles_drawn"])
                spec_ = session.rig[which].intrinsics
                entry[which] = {
                    "size_px": [spec_.width_px, spec_.height_px],
                    "ms_median": round(1000 * float(np.median(walls)), 2),
                    "ms_p90": round(1000 * float(np.percentile(walls, 90)), 2),
                    "ms_min": round(1000 * float(np.min(walls)), 2),
                    "cpu_ms_median": round(1000 * float(np.median(cpus)), 2),  # all threads of the process
                    "triangles_drawn_median": int(np.median(tris)),
                }
            results["networks"][spec] = entry
            results["gl"] = {k: info[k] for k in ("platform", "renderer", "version")}
    return results


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("networks", nargs="*", default=["town", "sumo:A10KW"])
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    print(json.dumps(bench_render(args.networks, args.frames, seed=args.seed)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
