"""How close the depth warp comes to the exact view: PSNR / SSIM of warp vs re-render, and a figure.

    with RenderSession(net_path, camera) as session:
        result = evaluate(moments(session, snapshots), session=session)
        print(format_table(result))
        save_figure("docs/images/augment_town.png", session, *moments(session, snapshots[:1])[0])

For each offset (lateral: dy = +-value, yaw: dyaw = +-value, both signs averaged) and each moment,
three 128x128 policy images are compared against the re-rendered offset view (`rerender`):
- warp: `warp(rgb, depth, ...)` of the moment's main frame;
- original: the moment's own image, not moved at all ("doing nothing" as augmentation);
and the hole fraction of the warp is reported. Two references:
- "main": the main camera rendered at the offset pose and `crop_resize`d: the same operation as the
  collected data, so the warp's identity is exact against it (an exact warp would score inf);
- "policy": the policy camera rendered at the offset pose (128x128 directly, point-sampled, as the
  deployed policy sees it); even the identity scores only about 30 dB against it, its floor.

Metrics: PSNR over all three channels, peak 255. SSIM: Wang et al. 2004 on each RGB channel, then
the mean of the three: Gaussian window sigma 1.5 truncated at 11x11 (cv2.GaussianBlur, borders
reflected), K1 = 0.01, K2 = 0.03, L = 255, averaged over the pixels at least 5 px from the border
(as scikit-image does). Scores are averaged over moments and signs (PSNR: the mean of per-image dB).
"""

from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path
from typing import Iterable, Optional, Sequence

import numpy as np

from cosim.errors import FieldError
from cosim.render.camera import crop_resize
from cosim.world import WorldSnapshot

from .augment import WarpConfig, rerender, warp

PSNR_CAP_DB = 100.0  # identical images: reported as this instead of inf (JSON has no inf)
REFERENCES = ("main", "policy")


def psnr(a: np.ndarray, b: np.ndarray) -> float:
    """Peak signal-to-noise ratio (dB) of two uint8 images, peak 255, capped at PSNR_CAP_DB."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    if a.shape != b.shape:
        raise FieldError("images", f"shapes differ: {a.shape} vs {b.shape}")
    mse = float(np.mean((a - b) ** 2))
    return PSNR_CAP_DB if mse <= 0 else min(PSNR_CAP_DB, 10.0 * math.log10(255.0 ** 2 / mse))


def ssim(a: np.ndarray, b: np.ndarray) -> float:
    """Mean SSIM of two uint8 images (H, W) or (H, W, C): per channel, then averaged (see module doc)."""
    import cv2

    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    if a.shape != b.shape:
        raise FieldError("images", f"shapes differ: {a.shape} vs {b.shape}")
    if a.ndim == 2:
        a, b = a[..., None], b[..., None]
    c1, c2 = (0.01 * 255) ** 2, (0.03 * 255) ** 2
    pad = 5

    def blur(x):
        return cv2.GaussianBlur(x, (11, 11), 1.5, borderType=cv2.BORDER_REFLECT)

    scores = []
    for ch in range(a.shape[2]):
        x, y = a[..., ch], b[..., ch]
        mx, my = blur(x), blur(y)
        sxx = blur(x * x) - mx * mx
        syy = blur(y * y) - my * my
        sxy = blur(x * y) - mx * my
        s = ((2 * mx * my + c1) * (2 * sxy + c2)) / ((mx * mx + my * my + c1) * (sxx + syy + c2))
        if s.shape[0] > 2 * pad and s.shape[1] > 2 * pad:
            s = s[pad:-pad, pad:-pad]
        scores.append(float(s.mean()))
    return float(np.mean(scores))


def moments(session, snapshots: Iterable[WorldSnapshot]) -> list[tuple[WorldSnapshot, np.ndarray, np.ndarray]]:
    """(snapshot, main rgb, main z-depth) for each snapshot, rendered by `session`."""
    out = []
    for snap in snapshots:
        frame = session.render(snap, "main")
        out.append((snap, frame.rgb, frame.depth))
    return out


def offset_grid(lateral_m: Sequence[float], yaw_rad: Sequence[float], both_signs: bool = True):
    """[(kind, magnitude, (K, 3) offsets)]: lateral dy = +-m, yaw dyaw = +-rad."""
    rows = []
    signs = (1.0, -1.0) if both_signs else (1.0,)
    for m in lateral_m:
        rows.append(("lateral_m", float(m), np.array([(0.0, s * float(m), 0.0) for s in signs])))
    for r in yaw_rad:
        rows.append(("yaw_rad", float(r), np.array([(0.0, 0.0, s * float(r)) for s in signs])))
    return rows


def evaluate(samples: Iterable[tuple[WorldSnapshot, np.ndarray, np.ndarray]],
             lateral_m: Sequence[float] = (0.5, 1.0, 2.0, 3.0), yaw_rad: Sequence[float] = (0.05, 0.1), *,
             session, references: Sequence[str] = REFERENCES, both_signs: bool = True,
             warp_config: Optional[WarpConfig] = None) -> dict:
    """PSNR / SSIM of warp and of the un-warped original against `rerender`, per offset magnitude.

    samples: (snapshot, main rgb, main depth) moments, e.g. `moments(session, snapshots)`; session:
    the RenderSession that rendered them (its camera gives the intrinsics, mount and policy crop).
    Returns {"rows": [{"offset", "value", "n", "hole_fraction", "warp": {ref: {"psnr", "ssim"}},
    "original": {...}}], "identity": {...}, "warp_beats_original": bool, ...}.
    """
    for ref in references:
        if ref not in REFERENCES:
            raise FieldError("references", f"unknown reference {ref!r}; choose from {', '.join(REFERENCES)}")
    spec = session.rig["main"]
    cam = session.camera
    crop, size = cam.policy_crop_px, (cam.policy_width_px, cam.policy_height_px)
    grid = offset_grid(lateral_m, yaw_rad, both_signs)
    all_offsets = np.concatenate([g[2] for g in grid], axis=0)
    acc = {i: {"hole": [], **{f"{w}:{r}:{m}": [] for w in ("warp", "original") for r in references
                               for m in ("psnr", "ssim")}} for i in range(len(grid))}
    ident = {f"{r}:{m}": [] for r in references for m in ("psnr", "ssim")}
    n_samples = 0
    for snapshot, rgb, depth in samples:
        n_samples += 1
        warped = warp(rgb, depth, spec.intrinsics, spec.mount, all_offsets, out_size=size, crop=crop,
                      config=warp_config)
        original = crop_resize(rgb, *crop, size)
        exact = {r: rerender(session, snapshot, np.vstack([all_offsets, np.zeros((1, 3))]), r) for r in references}
        for r in references:
            ident[f"{r}:psnr"].append(psnr(original, exact[r][-1]))
            ident[f"{r}:ssim"].append(ssim(original, exact[r][-1]))
        k = 0
        for i, (_, _, offs) in enumerate(grid):
            for _ in range(len(offs)):
                acc[i]["hole"].append(float(warped.holes[k].mean()))
                for r in references:
                    for name, img in (("warp", warped.images[k]), ("original", original)):
                        acc[i][f"{name}:{r}:psnr"].append(psnr(img, exact[r][k]))
                        acc[i][f"{name}:{r}:ssim"].append(ssim(img, exact[r][k]))
                k += 1
    if not n_samples:
        raise FieldError("samples", "no moments to evaluate")
    rows = []
    beats = True
    for i, (kind, value, offs) in enumerate(grid):
        a = acc[i]
        row = {"offset": kind, "value": value, "n": len(a["hole"]),
               "hole_fraction": round(float(np.mean(a["hole"])), 4)}
        for name in ("warp", "original"):
            row[name] = {r: {m: round(float(np.mean(a[f"{name}:{r}:{m}"])), 4 if m == "ssim" else 2)
                             for m in ("psnr", "ssim")} for r in references}
        for r in references:
            for m in ("psnr", "ssim"):
                beats &= row["warp"][r][m] > row["original"][r][m]
        rows.append(row)
    identity = {r: {m: round(float(np.mean(ident[f"{r}:{m}"])), 4 if m == "ssim" else 2) for m in ("psnr", "ssim")}
                for r in references}
    return {"n_samples": n_samples, "references": list(references), "both_signs": bool(both_signs),
            "rows": rows, "identity_original_vs_reference": identity, "warp_beats_original": bool(beats),
            "ssim": "per RGB channel then mean; Gaussian sigma 1.5, 11x11; K1 0.01, K2 0.03, L 255; 5 px border cut",
            "psnr": f"RGB, peak 255, mean of per-image dB, capped at {PSNR_CAP_DB:g}"}


def format_table(result: dict) -> str:
    """A Markdown table of `evaluate`'s result: one row per offset, warp vs original per reference."""
    refs = result["references"]
    head = ["offset", "holes"] + [f"{w} {m} ({r})" for r in refs for m in ("PSNR dB", "SSIM")
                                   for w in ("warp", "original")]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row in result["rows"]:
        unit = "m" if row["offset"] == "lateral_m" else "rad"
        name = ("lateral" if unit == "m" else "yaw") + f" ±{row['value']:g} {unit}"
        cells = [name, f"{100 * row['hole_fraction']:.1f} %"]
        for r in refs:
            for m, fmt in (("psnr", "{:.1f}"), ("ssim", "{:.3f}")):
                for w in ("warp", "original"):
                    cells.append(fmt.format(row[w][r][m]))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def save_figure(path, session, snapshot: WorldSnapshot, rgb: np.ndarray, depth: np.ndarray,
                offsets: Sequence[Sequence[float]] = ((0.0, 1.0, 0.0), (0.0, -3.0, 0.0), (0.0, 0.0, 0.1),
                                                      (-1.0, 0.5, 0.0)),
                reference: str = "main", warp_config: Optional[WarpConfig] = None, title: str = "",
                dpi: int = 100) -> Path:
    """A PNG: one row per offset of original | warped | re-rendered | |warped - re-rendered| (x2).

    Written atomically (a temporary file in the same folder, then os.replace). Returns the path.
    """
    from matplotlib.figure import Figure  # no pyplot: no global backend state

    path = Path(path)
    spec = session.rig["main"]
    cam = session.camera
    crop, size = cam.policy_crop_px, (cam.policy_width_px, cam.policy_height_px)
    offsets = np.asarray(offsets, dtype=float).reshape(-1, 3)
    warped = warp(rgb, depth, spec.intrinsics, spec.mount, offsets, out_size=size, crop=crop, config=warp_config)
    exact = rerender(session, snapshot, offsets, reference)
    original = crop_resize(rgb, *crop, size)
    n = len(offsets)
    fig = Figure(figsize=(7.2, 1.95 * n + (0.35 if title else 0)))
    axes = fig.subplots(n, 4, squeeze=False)
    cols = ("original (not moved)", "warped", f"re-rendered ({reference})", "|warped − re-rendered| ×2")
    for i, o in enumerate(offsets):
        diff = np.clip(2 * np.abs(warped.images[i].astype(int) - exact[i].astype(int)), 0, 255).astype(np.uint8)
        panels = (original, warped.images[i], exact[i], diff)
        notes = (f"PSNR {psnr(original, exact[i]):.1f} dB", f"PSNR {psnr(warped.images[i], exact[i]):.1f} dB, "
                 f"holes {100 * warped.holes[i].mean():.1f} %", "", "")
        for j, (ax, img) in enumerate(zip(axes[i], panels)):
            ax.imshow(img, interpolation="nearest")
            ax.set_xticks([])
            ax.set_yticks([])
            if i == 0:
                ax.set_title(cols[j], fontsize=7)
            ax.set_xlabel(notes[j], fontsize=6.5, labelpad=2)
        axes[i][0].set_ylabel(f"dx {o[0]:+.2g} m, dy {o[1]:+.2g} m\ndyaw {o[2]:+.2g} rad", fontsize=7)
    if title:
        fig.suptitle(title, fontsize=8)
    fig.tight_layout(pad=0.4, h_pad=0.6, w_pad=0.3, rect=(0, 0, 1, 1 - 0.3 / fig.get_figheight() if title else 1))
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=path.suffix or ".png", dir=path.parent)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=dpi, format="png")
        os.chmod(tmp, 0o644)  # mkstemp makes it private
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def main(argv: Optional[Sequence[str]] = None) -> int:
    """python -m cosim.learning.eval_augment [--network town] [--moments 8] [--figure PNG] [--json OUT]"""
    import argparse
    import json

    from cosim.render.bench import drive_along_lanes, resolve_net_path
    from cosim.render.session import RenderSession
    from cosim.scenario import CameraConfig

    parser = argparse.ArgumentParser(description="warp vs re-render PSNR / SSIM on moments of a network")
    parser.add_argument("--network", action="append", help="built-in name or sumo:<folder> (repeatable)")
    parser.add_argument("--moments", type=int, default=8, help="moments per network (every 10th frame)")
    parser.add_argument("--figure", default="", help="write the figure of the first network here")
    parser.add_argument("--figure-moment", type=int, default=3)
    parser.add_argument("--json", default="", help="write the results here")
    args = parser.parse_args(argv)
    results = {}
    for i, network in enumerate(args.network or ["town", "sumo:A10KW"]):
        net_path = resolve_net_path(network)
        snapshots = drive_along_lanes(net_path, 10 * args.moments, step_m=2.0, gap_m=14.0)[5::10][:args.moments]
        with RenderSession(net_path, CameraConfig(enabled=True), seed=0) as session:
            samples = moments(session, snapshots)
            results[network] = evaluate(samples, session=session)
            if args.figure and i == 0:
                save_figure(args.figure, session, *samples[min(args.figure_moment, len(samples) - 1)],
                            title=f"{network}, moment {min(args.figure_moment, len(samples) - 1)}: "
                                  "128x128 policy images, reference = main camera re-rendered")
        print(f"## {network} ({results[network]['n_samples']} moments, both signs)\n")
        print(format_table(results[network]), "\n")
        print("identity (original vs reference):", json.dumps(results[network]["identity_original_vs_reference"]))
        print("warp beats original everywhere:", results[network]["warp_beats_original"], "\n")
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
