"""PoseCNN error on the centre policy crop against crops turned towards the target (the gaze's development
probe, results/policy_warp/gaze_rule.txt). Ground-truth pose -> ControlMLP drives one episode; every step the
shipped PoseCNN sees the main image's crop turned by each yaw in PSI_DEG (learning.augment.rotated_crop), its
pose is relabelled back to the ego frame and compared with the truth. Run from the repository root:
  python results/policy_warp/gaze_probe.py sumo:fkk_in 35 sumo:bs3d 30 > results/policy_warp/gaze_probe.json
(development seeds only: both were used before.)"""
import json
import math
import sys
import tempfile
from pathlib import Path

import numpy as np
import torch

from cosim.learning.augment import rotated_crop, unrelabel
from cosim.learning.dataset import target_pose_in_ego
from cosim.learning.train import load_checkpoint
from cosim.loop import run_episode
from cosim.render.camera import camera_rig
from cosim.scenario import load_scenario

PSI_DEG = (0, 9, 18, 30)  # turned towards the target's side
BINS_DEG = ((0, 15), (15, 30), (30, 40), (40, 47), (47, 55), (55, 65), (65, 90), (90, 180))


def episode(net: str, seed: int, model) -> np.ndarray:
    """(N, 3 + 2 * len(PSI_DEG) * 3): truth, then each turn's pose for the left and the right side."""
    sc = load_scenario("scenarios/policy_town.yaml", {
        "network": net, "seed": seed, "controller.policy.pose": "", "controller.policy.track": False, "controller.policy.gaze_max_deg": 0,
        "sensors.camera.views": ["policy", "main"]})
    cam = sc.sensors.camera
    main = camera_rig(cam)["main"]
    size = (cam.policy_width_px, cam.policy_height_px)
    psis = [math.radians(s * p) for s in (1, -1) for p in PSI_DEG]
    rows = []

    def hook(world, data):
        t, e = world.target, world.ego
        if t is None:
            return
        truth = target_pose_in_ego(e.x, e.y, e.yaw, t.x, t.y, t.yaw)
        views = [rotated_crop(data["main"], main.intrinsics, main.mount, p, cam.policy_crop_px, size) for p in psis]
        with torch.inference_mode():
            out = model(torch.from_numpy(np.stack([v[0] for v in views])),
                        torch.tensor([[t.v, e.v]] * len(views), dtype=torch.float32)).numpy()
        back = unrelabel(out.astype(float), np.stack([v[1] for v in views]))
        rows.append(np.concatenate([truth, back.ravel()]))

    with tempfile.TemporaryDirectory() as d:
        run_episode(sc, Path(d), frame_hook=hook)
    return np.array(rows)


def main(*args):
    torch.set_num_threads(1)
    model = load_checkpoint("models/policy_warp/pose.pt", "pose").model.eval()
    rows = np.concatenate([episode(args[i], int(args[i + 1]), model) for i in range(0, len(args), 2)])
    truth, pred = rows[:, :3], rows[:, 3:].reshape(len(rows), 2, len(PSI_DEG), 3)
    bearing = np.degrees(np.arctan2(truth[:, 1], truth[:, 0]))
    side = np.where(bearing >= 0, 0, 1)  # turn towards the target
    out = {"episodes": [f"{args[i]} {args[i + 1]}" for i in range(0, len(args), 2)], "frames": len(rows),
           "pose": "models/policy_warp/pose.pt", "bins": {}}
    for lo, hi in BINS_DEG:
        sel = (np.abs(bearing) >= lo) & (np.abs(bearing) < hi)
        if not sel.any():
            continue
        b = {"n": int(sel.sum())}
        for k, psi in enumerate(PSI_DEG):
            p = pred[sel, side[sel], k]
            err = np.abs(p - truth[sel])
            err[:, 2] = np.abs((p[:, 2] - truth[sel, 2] + np.pi) % (2 * np.pi) - np.pi)
            b[f"psi {psi} deg"] = {"mae_x_m": round(float(err[:, 0].mean()), 2),
                                   "mae_y_m": round(float(err[:, 1].mean()), 2),
                                   "mae_yaw_deg": round(float(np.degrees(err[:, 2].mean())), 1),
                                   "within_3m": round(float((np.hypot(err[:, 0], err[:, 1]) <= 3.0).mean()), 2)}
        out["bins"][f"|bearing| {lo}-{hi} deg"] = b
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main(*sys.argv[1:])
