"""PoseCNN MAE by the target's bearing (and |relative yaw|) on an augmented dataset, for several checkpoints on
the same views. Run from the repository root, e.g.
  python results/policy_warp/pose_error_by_bearing.py data/policy_val_pose_rerender \
      shipped=models/policy_warp/pose.pt edge=runs/pose_edge/best.pt > results/policy_warp/pose_error_by_bearing.json"""
import json
import sys

import numpy as np
import torch

from cosim.learning.dataset import load_arrays
from cosim.learning.train import load_checkpoint

BEARING_BINS_DEG = ((0, 15), (15, 30), (30, 40), (40, 47), (47, 60), (30, 60))
YAW_BINS_RAD = ((0, 0.5), (0.5, 1.5), (1.5, 4))


def _mae(err, sel):
    return {"n": int(sel.sum()), "mae_x_m": round(float(err[sel, 0].mean()), 3),
            "mae_y_m": round(float(err[sel, 1].mean()), 3),
            "mae_yaw_deg": round(float(np.degrees(err[sel, 2].mean())), 2)} if sel.any() else {"n": 0}


def main(folder, *named):
    torch.set_num_threads(2)
    a = load_arrays(folder, ["image", "speeds", "pose"])
    pose = a["pose"]
    bearing = np.degrees(np.abs(np.arctan2(pose[:, 1], pose[:, 0])))
    out = {"data": folder, "views": int(len(pose))}
    for item in named:
        name, path = item.split("=", 1)
        model = load_checkpoint(path, "pose").model.eval()
        preds = []
        with torch.inference_mode():
            for i in range(0, len(pose), 256):
                preds.append(model(torch.from_numpy(a["image"][i:i + 256]),
                                   torch.from_numpy(a["speeds"][i:i + 256])).numpy())
        p = np.concatenate(preds)
        err = np.abs(p - pose)
        err[:, 2] = np.abs((p[:, 2] - pose[:, 2] + np.pi) % (2 * np.pi) - np.pi)
        res = {"checkpoint": path, "all": _mae(err, np.ones(len(pose), bool))}
        for lo, hi in BEARING_BINS_DEG:
            res[f"|bearing| {lo}-{hi} deg"] = _mae(err, (bearing >= lo) & (bearing < hi))
        ay = np.abs(pose[:, 2])
        for lo, hi in YAW_BINS_RAD:
            res[f"|yaw| {lo}-{hi} rad"] = _mae(err, (ay >= lo) & (ay < hi))
        out[name] = res
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main(*sys.argv[1:])
