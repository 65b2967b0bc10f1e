"""Matplotlib figures (Agg backend, imported lazily)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np


def plot_trajectory(path: Path, roadmap, log: dict, target_track: dict, title: str = "") -> None:
    """Network map with the target's and the ego's paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    xs = np.concatenate([log["ego_x"], target_track["x"]])
    ys = np.concatenate([log["ego_y"], target_track["y"]])
    pad = 40.0
    lo = np.array([xs.min() - pad, ys.min() - pad])
    hi = np.array([xs.max() + pad, ys.max() + pad])
    fig, ax = plt.subplots(figsize=(8, 8), dpi=110)
    for lane in roadmap.lanes:
        c = lane.centerline
        if (c[:, 0].max() < lo[0] or c[:, 0].min() > hi[0] or c[:, 1].max() < lo[1] or c[:, 1].min() > hi[1]):
            continue
        ax.plot(c[:, 0], c[:, 1], color="0.75", lw=max(0.5, lane.width_m * 0.9), solid_capstyle="butt", zorder=1)
    ax.plot(target_track["x"], target_track["y"], color="tab:red", lw=1.6, label="target (SUMO)", zorder=3)
    ax.plot(log["ego_x"], log["ego_y"], color="tab:blue", lw=1.2, ls="--", label="ego", zorder=4)
    ax.plot(log["ego_x"][:1], log["ego_y"][:1], "o", color="tab:blue", zorder=5)
    ax.plot(log["ego_x"][-1:], log["ego_y"][-1:], "s", color="tab:blue", zorder=5)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title)
    ax.legend(loc="best")
    fig.tight_layout()
    tmp = Path(path).with_name(Path(path).name + ".tmp.png")
    fig.savefig(tmp)
    plt.close(fig)
    os.replace(tmp, path)
