"""docs/images/edge_views.png: on-trajectory views (left) beside an edge view of the same frame (right), from
an augmented dataset made with --edge-views. Run from the repository root:
  python results/policy_warp/edge_views_figure.py data/policy_train_edge 16 docs/images/edge_views.png"""
import sys
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from cosim.learning.dataset import read_manifest, read_shard  # noqa: E402

folder, episode, out = Path(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
shard = read_manifest(folder).shards[episode]
a = read_shard(folder / shard["path"], ["image", "pose", "identity", "frame"])
bearing = np.degrees(np.arctan2(a["pose"][:, 1], a["pose"][:, 0]))
edge = np.flatnonzero((np.abs(bearing) > 38) & (np.abs(bearing) < 50) & ~a["identity"])
picks = edge[np.linspace(0, len(edge) - 1, 4).astype(int)]
fig, axes = plt.subplots(len(picks), 2, figsize=(5, 2.6 * len(picks)))
for row, i in zip(axes, picks):
    ident = np.flatnonzero((a["frame"] == a["frame"][i]) & a["identity"])[0]
    for ax, j, what in ((row[0], ident, "on trajectory"), (row[1], i, "edge view")):
        ax.imshow(a["image"][j])
        ax.set_title(f"{what}: target at {bearing[j]:+.0f}°", fontsize=9)
        ax.axis("off")
fig.suptitle("Edge views (cosim augment --edge-views): the crop's half-angle is 47°", fontsize=9)
fig.tight_layout()
fig.savefig(out, dpi=110)
print(out)
