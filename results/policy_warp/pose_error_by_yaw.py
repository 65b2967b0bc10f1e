"""MAE of the DAgger-1 and DAgger-2 PoseCNNs on DAgger-2 held-out episodes (A10KW seeds 54, 56; neither model trained on them), by |relative yaw|. Run from the repository root: python results/policy_warp/pose_error_by_yaw.py > results/policy_warp/pose_error_by_yaw.json"""
import json, sys, numpy as np, torch
from pathlib import Path
from cosim.learning.dataset import read_manifest, read_shard
from cosim.learning.train import load_checkpoint
torch.set_num_threads(2)
folder = Path('data/policy_dagger2_warp'); man = read_manifest(folder)
seeds = {54, 56}
ids = {e['id'] for e in man.episodes if e['seed'] in seeds} if isinstance(man.episodes, list) else None
arrs = []
for sh in man.shards:
    if set(sh['episodes']) & ids:
        arrs.append(read_shard(folder / sh['path'], ['image', 'speeds', 'pose']))
img = np.concatenate([a['image'] for a in arrs]); spd = np.concatenate([a['speeds'] for a in arrs]); pose = np.concatenate([a['pose'] for a in arrs])
out = {'n': int(len(pose))}
for name, path in (('dagger1', 'runs/pose_dagger/best.pt'), ('dagger2', 'runs/pose_dagger2/best.pt')):
    m = load_checkpoint(path, 'pose').model.eval(); preds = []
    with torch.inference_mode():
        for i in range(0, len(img), 256):
            preds.append(m(torch.from_numpy(img[i:i+256]), torch.from_numpy(spd[i:i+256])).numpy())
    p = np.concatenate(preds); err = np.abs(p - pose); err[:, 2] = np.abs((p[:, 2] - pose[:, 2] + np.pi) % (2*np.pi) - np.pi)
    ay = np.abs(pose[:, 2]); res = {}
    for lo, hi in ((0, 0.5), (0.5, 1.5), (1.5, 4)):
        sel = (ay >= lo) & (ay < hi)
        res[f'|yaw| {lo}-{hi} rad'] = {'n': int(sel.sum()), 'mae_x_m': round(float(err[sel, 0].mean()), 3), 'mae_y_m': round(float(err[sel, 1].mean()), 3), 'mae_yaw_deg': round(float(np.degrees(err[sel, 2].mean())), 2)}
    res['all'] = {'mae_x_m': round(float(err[:, 0].mean()), 3), 'mae_y_m': round(float(err[:, 1].mean()), 3), 'mae_yaw_deg': round(float(np.degrees(err[:, 2].mean())), 2)}
    out[name] = res
print(json.dumps(out, indent=1))
