"""The report of `cosim reproduce`: tables.json, report.md, report.html and the figures.

tables.json holds one record per method x network group x perturbation level:
    {"method", "label", "group" ("held_out_routes" | "unseen_networks"), "level", "n", "status",
     "<metric>_mean", "<metric>_std" for every metric in METRICS, "paper": {...} or null}
Methods that could not run carry status "needs perception (...)" and no metrics.
"""

from __future__ import annotations

import html
import json
import math
from pathlib import Path
from typing import Optional

import numpy as np

# summary key -> (column, decimals, scale): RC in percent like the paper's tables
METRICS = {
    "route_completion": ("RC", 1, 100.0),
    "route_completion_distance": ("RC dist", 1, 100.0),
    "infraction_coefficient": ("IC", 2, 1.0),
    "infraction_score": ("IS", 2, 1.0),
    "mte": ("MTE", 2, 1.0),
    "cd": ("CD", 2, 1.0),
    "collisions": ("coll.", 2, 1.0),
}
GROUPS = ("held_out_routes", "unseen_networks")


def collect_records(repro) -> list[dict]:
    """Per-episode rows from DIR/eval/results/*.json: method, group, level, seed, network, metrics."""
    rows = []
    results = repro.out / "eval" / "results"
    train = set(repro.p.train_networks)
    for path in sorted(results.glob("*.json")) if results.is_dir() else []:
        try:
            rec = json.loads(path.read_text())
        except (OSError, ValueError):
            continue
        s = rec.get("summary") or {}
        if rec.get("batch_status") != "ok" or not s:
            continue
        keys = rec.get("keys") or {}
        method = keys.get("name") or s.get("scenario")
        rows.append({"method": method, "group": "held_out_routes" if keys.get("network") in train
                     else "unseen_networks", "level": float(keys.get("perturbation_level", 0.0)),
                     "network": keys.get("network"), "seed": keys.get("seed"), "summary": s})
    return rows


def aggregate(repro, rows: list[dict]) -> list[dict]:
    from .reproduce import method_missing

    out = []
    for m in repro.methods:
        missing = method_missing(m, repro.have)
        levels = sorted({r["level"] for r in rows if r["method"] == m.key}) or [0.0]
        for group in GROUPS:
            for level in levels:
                sel = [r for r in rows if r["method"] == m.key and r["group"] == group and r["level"] == level]
                rec = {"method": m.key, "label": m.label, "group": group, "level": level, "n": len(sel),
                       "status": missing or ("ok" if sel else "not run"), "paper": m.paper, "tables": list(m.tables)}
                for key in METRICS:
                    vals = np.array([float(r["summary"][key]) for r in sel
                                     if r["summary"].get(key) is not None
                                     and math.isfinite(float(r["summary"][key]))], dtype=float)
                    rec[f"{key}_mean"] = float(vals.mean()) if vals.size else None
                    rec[f"{key}_std"] = float(vals.std(ddof=1)) if vals.size > 1 else (0.0 if vals.size else None)
                out.append(rec)
    return out


def _get(records, method, group, level=0.0, key="route_completion"):
    for r in records:
        if r["method"] == method and r["group"] == group and r["level"] == level:
            return r.get(f"{key}_mean")
    return None


def acceptance(records) -> list[dict]:
    """The issue's orderings, each with its numbers and whether it holds (None: a part is missing)."""
    def rc(m, g="held_out_routes", lv=0.0):
        v = _get(records, m, g, lv)
        return None if v is None else 100.0 * v

    checks = []

    def add(text, ok, numbers):
        checks.append({"check": text, "holds": ok, "numbers": numbers})

    b, o, t = rc("baseline"), rc("ours_sgbm"), rc("three_camera")
    orc, rr = rc("oracle"), rc("rerender")
    ok = lambda *v: all(x is not None for x in v)  # noqa: E731
    add("held-out: Ours >= Baseline + 30 RC points", (o >= b + 30) if ok(o, b) else None, {"ours": o, "baseline": b})
    add("held-out: Baseline <= Three-camera <= Ours", (b <= t <= o) if ok(b, t, o) else None,
        {"baseline": b, "three_camera": t, "ours": o})
    add("held-out: Oracle >= Ours - 5", (orc >= o - 5) if ok(orc, o) else None, {"oracle": orc, "ours": o})
    add("held-out: Re-render >= Ours - 5", (rr >= o - 5) if ok(rr, o) else None, {"rerender": rr, "ours": o})
    bu, ou = rc("baseline", "unseen_networks"), rc("ours_sgbm", "unseen_networks")
    add("unseen: Ours >= Baseline + 20 RC points", (ou >= bu + 20) if ok(ou, bu) else None,
        {"ours": ou, "baseline": bu})
    levels = sorted({r["level"] for r in records if r["method"] == "ours_sgbm" and r["n"]})
    hi = max(levels) if levels else None
    if hi is not None and hi > 0:
        o5, b5 = rc("ours_sgbm", lv=hi), rc("baseline", lv=hi)
        add(f"held-out, level {hi:g}: Ours keeps >= 80 % of its unperturbed RC",
            (o5 >= 0.8 * o) if ok(o5, o) else None, {"ours_level0": o, f"ours_level{hi:g}": o5})
        add(f"held-out, level {hi:g}: Baseline drops further than Ours",
            ((b - b5) > (o - o5)) if ok(b, b5, o, o5) else None,
            {"baseline_drop": None if not ok(b, b5) else b - b5, "ours_drop": None if not ok(o, o5) else o - o5})
    return checks


# ------------------------------------------------------------------------------------------- figures

def figure_perturbation(records, path: Path) -> Optional[Path]:
    from matplotlib.figure import Figure

    fig = Figure(figsize=(13, 4.2), dpi=110)
    axes = fig.subplots(1, 2, sharey=True)
    colours = _colours(sorted({r["label"] for r in records}))
    drawn = False
    for ax, group in zip(axes, GROUPS):
        by_method: dict[str, list] = {}
        for r in records:
            if r["group"] == group and r["route_completion_mean"] is not None:
                by_method.setdefault(r["label"], []).append((r["level"], r["route_completion_mean"] * 100,
                                                             (r["route_completion_std"] or 0) * 100))
        for label, pts in sorted(by_method.items()):
            pts.sort()
            if len(pts) < 2:
                continue
            lv, mean, std = map(np.array, zip(*pts))
            ax.errorbar(lv, mean, yerr=std, marker="o", capsize=3, label=label, color=colours[label])
            drawn = True
        ax.set_title(group.replace("_", " "))
        ax.set_xlabel("perturbation level L (impulse 2·L·m_ego)")
        ax.set_ylim(-2, 105)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("RC % (frames; mean ± std over episodes)")
    if not drawn:
        return None
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="center right", fontsize=7)
    fig.tight_layout(rect=(0, 0, 0.76, 1))
    _save(fig, path)
    return path


def figure_speed_ranges(repro, rows, path: Path) -> Optional[Path]:
    """Paper Fig. 7 for every method: held-out routes, level 0."""
    from cosim.batch.report import speed_ranges_figure

    label = {m.key: m.label for m in repro.methods}
    groups: dict[str, list] = {}
    for r in rows:
        if r["group"] == "held_out_routes" and r["level"] == 0.0:
            groups.setdefault(label.get(r["method"], r["method"]), []).append(r["summary"])
    return speed_ranges_figure(groups, path, title=", target vs ego (held-out routes, L = 0)")


def _colours(names) -> dict:
    """One distinct colour per method (tab20: more methods than tab10 has colours)."""
    from matplotlib import colormaps

    cmap = colormaps["tab20"]
    return {name: cmap(i % 20) for i, name in enumerate(names)}


def figure_frames(repro, frames: dict, path: Path) -> Optional[Path]:
    """The first-person frames of Baseline and Ours side by side, labelled."""
    import cv2

    files = [repro.out / f for f in frames.get("frames", []) if f.endswith("_rgb.png")]
    if len(files) < 2:
        return None
    tiles = []
    for f in files:
        img = cv2.imread(str(f))
        if img is None:
            continue
        who = Path(f).parent.name
        cv2.putText(img, f"{who}  t={frames.get('at_s'):.1f} s  L={frames.get('level')}", (10, 28),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.8, (255, 255, 255), 2, cv2.LINE_AA)
        tiles.append(img)
    if len(tiles) < 2:
        return None
    w = min(t.shape[1] for t in tiles)
    tiles = [cv2.resize(t, (w, int(t.shape[0] * w / t.shape[1]))) for t in tiles]
    tmp = path.with_name(path.stem + ".tmp.png")
    cv2.imwrite(str(tmp), np.concatenate(tiles, axis=0))
    tmp.replace(path)
    return path


def _save(fig, path: Path) -> None:
    tmp = path.with_name(path.stem + ".tmp.png")
    fig.savefig(tmp)
    tmp.replace(path)


# ------------------------------------------------------------------------------------------- writers

def _cell(r: Optional[dict], key: str) -> str:
    if r is None or r["status"] != "ok":
        return "" if r is None else r["status"]
    _, dec, scale = METRICS[key]
    m, s = r.get(f"{key}_mean"), r.get(f"{key}_std")
    if m is None:
        return "–"
    return f"{m * scale:.{dec}f} ± {(s or 0) * scale:.{dec}f}"


def _table(records, table: str, level: float = 0.0) -> tuple[list[str], list[list[str]]]:
    keys = ("route_completion", "route_completion_distance", "infraction_coefficient", "mte", "cd")
    head = ["method"] + [f"{g.split('_')[0]} {METRICS[k][0]}" for g in GROUPS for k in keys] + \
           ["paper RC / IC / MTE / CD"]
    rows, seen = [], []
    for r in records:
        if table not in r["tables"] or r["method"] in seen:
            continue
        seen.append(r["method"])
        by_group = {g: next((x for x in records if x["method"] == r["method"] and x["group"] == g
                             and x["level"] == level), None) for g in GROUPS}
        status = by_group["held_out_routes"]["status"] if by_group["held_out_routes"] else "not run"
        if status != "ok" and status != "not run" and all(b is None or b["status"] == status for b in by_group.values()):
            cells = [status] + [""] * (len(keys) * 2 - 1)
        else:
            cells = [_cell(by_group[g], k) for g in GROUPS for k in keys]
        p = r["paper"]
        rows.append([r["label"]] + cells + [f"{p['rc']:.2f} / {p['ic']:.2f} / {p['mte']:.2f} / {p['cd']:.2f}"
                                            if p else "–"])
    return head, rows


def write_reproduce_report(repro) -> dict:
    from .reproduce import _atomic_text, _write_json

    out = repro.out
    rows = collect_records(repro)
    records = aggregate(repro, rows)
    checks = acceptance(records)
    figs = out / "figures"
    figs.mkdir(exist_ok=True)
    stage = {p.stem: json.loads(p.read_text()) for p in sorted((out / "stages").glob("*.json"))}
    fig_pert = figure_perturbation(records, figs / "rc_vs_perturbation.png")
    fig_speed = figure_speed_ranges(repro, rows, figs / "speed_ranges.png")
    frames = next((v for k, v in sorted(stage.items()) if k.startswith("frames-")), {})
    fig_frames = figure_frames(repro, frames, figs / "first_person.png")
    _write_json(out / "tables.json", {"version": 1, "preset": repro.p.to_dict(), "perception": repro.have,
                                      "records": records, "acceptance": checks})

    md = [f"# cosim reproduce --preset {repro.p.name}", "",
          f"Preset: {repro.p.description}.", "",
          "RC in % (frame-based, the released rule; `RC dist`: distance-based), IC, MTE (m), CD; "
          "mean ± sample std over episodes (seeds x networks of the group). `held` = held-out routes (other "
          f"seeds) on the training networks {', '.join(repro.p.train_networks)}; `unseen` = networks never "
          f"used in training ({', '.join(repro.p.unseen_networks)}). The last column is the paper's own "
          "numbers (CARLA, its Tables I and II), for comparison only.", ""]
    for table, title in (("I", "Table I: methods (perturbation level 0)"),
                         ("II", "Table II: with and without ground truth; the modules alone (level 0)")):
        head, body = _table(records, table)
        md += [f"## {title}", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        md += ["| " + " | ".join(r) + " |" for r in body] + [""]
    md += ["## Perturbation levels (RC %, frames)", ""]
    levels = sorted({r["level"] for r in records})
    for group in GROUPS:
        head = ["method"] + [f"L={lv:g}" for lv in levels]
        md += [f"**{group.replace('_', ' ')}**", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for m in repro.methods:
            cells = []
            for lv in levels:
                r = next((x for x in records if x["method"] == m.key and x["group"] == group and x["level"] == lv),
                         None)
                cells.append(_cell(r, "route_completion") if r and r["n"] else "")
            if any(cells):
                md.append("| " + " | ".join([m.label] + cells) + " |")
        md.append("")
    md += ["## The issue's orderings", ""]
    for c in checks:
        verdict = {True: "holds", False: "**does not hold**", None: "not measured"}[c["holds"]]
        nums = ", ".join(f"{k} {v:.1f}" if isinstance(v, float) else f"{k} {v}" for k, v in c["numbers"].items())
        md.append(f"- {c['check']}: {verdict} ({nums})")
    md.append("")
    dagger = [v for k, v in stage.items() if k.startswith("dagger-")]
    if dagger:
        md += ["## DAgger's extra simulation", "",
               f"{len(dagger)} rounds beyond the Baseline's data: "
               f"{sum(d.get('episodes', 0) for d in dagger)} policy-driven episodes, "
               f"{sum(d.get('simulated_s', 0) for d in dagger):.0f} s simulated, "
               f"{sum(d.get('frames_collected', 0) for d in dagger)} frames labelled by the MPC, "
               f"{sum(d.get('wall_s', 0) for d in dagger) / 60:.1f} min wall (collection "
               f"{sum(d.get('collect_wall_s', 0) for d in dagger) / 60:.1f} min); the offline methods need none.", ""]
    md += ["## Figures", ""]
    for f, cap in ((fig_pert, "RC against perturbation level"),
                   (fig_speed, "velocity / acceleration difference by target-speed range (paper Fig. 7)"),
                   (fig_frames, "first-person frames, Baseline above Ours, same route and moment after a "
                                "perturbation")):
        if f:
            md += [f"![{cap}](figures/{f.name})", "", f"*{cap}*", ""]
    md += _training_table(out)
    md += _offset_table(repro)
    md += ["## Stages (wall time)", "", "| stage | minutes |", "|---|---|"]
    md += [f"| {k} | {v.get('wall_s', 0) / 60:.1f} |" for k, v in stage.items()]
    total = sum(v.get("wall_s", 0) for v in stage.values())
    md += [f"| **total** | **{total / 60:.1f}** |", "", "## Preset", "", "```json",
           json.dumps(repro.p.to_dict(), indent=1), "```", ""]
    text = "\n".join(md)
    _atomic_text(out / "report.md", text)
    _atomic_text(out / "report.html", _html(text, repro.p.name))
    return {"records": len(records), "episodes": len(rows), "acceptance": checks}


OFFSET_BINS_M = (0.0, 0.25, 0.75, 1.25, 1.75, 3.5)  # |lateral offset| bin edges


def offset_errors(repro) -> list[dict]:
    """Each PoseCNN's error on the exact off-trajectory views (`rerender`) of the held-out training
    episodes, by |lateral offset|: the covariate shift the augmentation is for, measured offline."""
    import torch

    from .dataset import load_arrays, read_manifest
    from .train import load_checkpoint

    exact = repro.aug("rerender_gt")
    models = sorted((repro.out / "models").glob("pose_*/best.pt")) + \
        sorted((repro.out / "models").glob("dagger_pose_*/best.pt"))
    if not (exact / "manifest.json").is_file() or not models:
        return []
    first = load_checkpoint(models[0], "pose")
    val = set(first.payload["data"].get("val_episodes") or [])
    arrays = load_arrays(exact, manifest=read_manifest(exact))
    keep = np.isin(arrays["episode"], sorted(val))
    if not keep.any():
        return []
    a = {k: v[keep] for k, v in arrays.items()}
    # the offset of each view: its frame's identity label composed with the inverse of its own label
    ident = {(int(e), int(f)): p for e, f, p, i in zip(a["episode"], a["frame"], a["pose"], a["identity"]) if i}
    base = np.array([ident[(int(e), int(f))] for e, f in zip(a["episode"], a["frame"])])
    lateral = np.abs(_offset_from(base, a["pose"])[:, 1])
    out = []
    for path in models:
        ck = load_checkpoint(path, "pose")
        if set(ck.payload["data"].get("val_episodes") or []) != val:
            continue  # another split: its "held-out" episodes would not be held out
        preds = []
        with torch.inference_mode():
            for s in range(0, len(lateral), 256):
                preds.append(ck.model(torch.from_numpy(a["image"][s:s + 256]),
                                      torch.from_numpy(a["speeds"][s:s + 256])).numpy())
        diff = np.concatenate(preds) - a["pose"]
        diff[:, 2] = np.angle(np.exp(1j * diff[:, 2]))  # wrapped yaw difference
        err = np.abs(diff)
        err[:, 2] = np.degrees(err[:, 2])
        for lo, hi in zip(OFFSET_BINS_M[:-1], OFFSET_BINS_M[1:]):
            sel = (lateral >= lo) & (lateral < hi) if lo > 0 else lateral < hi
            if sel.any():
                out.append({"model": path.parent.name, "lo_m": lo, "hi_m": hi, "n": int(sel.sum()),
                            "mae_x_m": float(err[sel, 0].mean()), "mae_y_m": float(err[sel, 1].mean()),
                            "mae_yaw_deg": float(err[sel, 2].mean())})
    return out


def _offset_from(base: np.ndarray, moved: np.ndarray) -> np.ndarray:
    """T_offset from T_ref^ego (base) and T_ref^ego' (moved): T_offset = T_base . inverse(T_moved)."""
    yaw = base[:, 2] - moved[:, 2]
    c, s = np.cos(yaw), np.sin(yaw)
    x = base[:, 0] - (c * moved[:, 0] - s * moved[:, 1])
    y = base[:, 1] - (s * moved[:, 0] + c * moved[:, 1])
    return np.stack([x, y, yaw], axis=1)


def _offset_table(repro) -> list[str]:
    rows = offset_errors(repro)
    if not rows:
        return []
    bins = sorted({(r["lo_m"], r["hi_m"]) for r in rows})
    head = ["PoseCNN"] + [f"|dy| {'0' if lo == 0 else f'{lo:g}–{hi:g}'} m" for lo, hi in bins]
    md = ["## PoseCNN error off the trajectory (offline)", "",
          "Mean absolute error (x m / y m / yaw °) of each PoseCNN on the exact off-trajectory views (rendered again "
          "at the offset from the recorded world) of the held-out training episodes, by lateral offset. "
          "This is the covariate shift of the paper, measured without driving.", "",
          "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for model in dict.fromkeys(r["model"] for r in rows):
        cells = []
        for b in bins:
            r = next((x for x in rows if x["model"] == model and (x["lo_m"], x["hi_m"]) == b), None)
            cells.append(f"{r['mae_x_m']:.2f} / {r['mae_y_m']:.2f} / {r['mae_yaw_deg']:.1f}" if r else "")
        md.append("| " + " | ".join([model] + cells) + " |")
    return md + [""]


def _training_table(out: Path) -> list[str]:
    """Validation errors (whole held-out training episodes) of every trained network, physical units."""
    rows = []
    for path in sorted((out / "models").glob("*/metrics.json")) + sorted((out / "dagger").glob("*/models/*/metrics.json")):
        try:
            m = json.loads(path.read_text())
        except (OSError, ValueError):
            continue
        on = m.get("on_trajectory") or {}
        if m.get("kind") == "pose":
            err = (f"x {m.get('mae_x_m', float('nan')):.3f} m, y {m.get('mae_y_m', float('nan')):.3f} m, "
                   f"yaw {m.get('mae_yaw_deg', float('nan')):.2f}°")
            err_on = (f"x {on.get('mae_x_m', float('nan')):.3f} m, y {on.get('mae_y_m', float('nan')):.3f} m, "
                      f"yaw {on.get('mae_yaw_deg', float('nan')):.2f}°") if on else ""
        else:
            err = f"throttle {m.get('mae_throttle', float('nan')):.3f}, steer {m.get('mae_steer', float('nan')):.3f}"
            err_on = ""
        rows.append(f"| {path.parent.name} | {m.get('n_train')} | {m.get('epochs_done')} (best {m.get('best_epoch')}) "
                    f"| {err} | {err_on} |")
    if not rows:
        return []
    return ["## Trained networks (validation MAE on held-out training episodes)", "",
            "| network | training samples | epochs | MAE, all views | MAE, on-trajectory views |",
            "|---|---|---|---|---|", *rows, ""]


def _html(markdown: str, name: str) -> str:
    """A plain HTML rendering of the report's markdown (tables, headings, lists, images)."""
    e = html.escape
    body, table = [], []

    def flush():
        if table:
            rows = [r.strip("|").split(" | ") for r in table if not set(r) <= set("|-")]
            cells = "".join("<tr>" + "".join(f"<{'th' if i == 0 else 'td'}>{e(c.strip())}</{'th' if i == 0 else 'td'}>"
                                             for c in row) + "</tr>" for i, row in enumerate(rows))
            body.append(f"<table>{cells}</table>")
            table.clear()

    in_code = False
    for line in markdown.splitlines():
        if line.startswith("```"):
            flush()
            body.append("</pre>" if in_code else "<pre>")
            in_code = not in_code
            continue
        if in_code:
            body.append(e(line))
            continue
        if line.startswith("|"):
            table.append(line)
            continue
        flush()
        if line.startswith("#"):
            level = len(line) - len(line.lstrip("#"))
            body.append(f"<h{level}>{e(line.lstrip('#').strip())}</h{level}>")
        elif line.startswith("!["):
            src = line[line.index("(") + 1:line.rindex(")")]
            body.append(f"<p><img src='{e(src)}' style='max-width:100%'></p>")
        elif line.startswith("- "):
            body.append(f"<li>{e(line[2:])}</li>")
        elif line:
            body.append(f"<p>{e(line)}</p>")
    flush()
    style = "body{font-family:sans-serif;max-width:1200px;margin:auto}table{border-collapse:collapse}" \
            "td,th{border:1px solid #ccc;padding:3px 6px;font-size:12px}"
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>cosim reproduce {e(name)}</title>"
            f"<style>{style}</style></head><body>{''.join(body)}</body></html>\n")
