"""report.md / report.html of a suite: aggregates (mean ± sample std over succeeded episodes), the paper's
figures (route completion against perturbation level; |Δv| and |Δa| by target-speed range), failures,
and one row per episode linking its trajectory plot and video.
"""

from __future__ import annotations

import html
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Optional

from .results import OK, FAILED_STATUSES
from .suite import Suite

# (column, heading, decimals) of the aggregate tables, in order; absent columns are skipped.
HEADLINE_METRICS = (
    ("route_completion", "RC", 3),
    ("route_completion_distance", "RC dist.", 3),
    ("driving_score", "DS", 3),
    ("infraction_score", "IS", 3),
    ("infraction_coefficient", "IC", 3),
    ("mte", "MTE m", 3),
    ("mte_paper", "MTE² m²", 3),
    ("cd", "CD", 3),
    ("collisions", "collisions", 2),
    ("lane_invasions", "lane inv.", 2),
    ("mpc_failures", "MPC fail.", 2),
)


@dataclass(frozen=True)
class ReportPaths:
    markdown: Path
    html: Path
    figures: tuple[Path, ...]


@dataclass(frozen=True)
class _Table:
    title: str
    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    links: tuple[tuple[tuple[str, str], ...], ...] = ()  # per row: (label, relative href) pairs


def write_report(suite: Suite, table, records: Mapping[str, dict], out_dir: Path,
                 run_info: Optional[dict] = None) -> ReportPaths:
    out_dir = Path(out_dir)
    fig_dir = out_dir / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    ok = table[table["batch_status"] == OK]
    figures = [p for p in (_figure_rc_vs_perturbation(ok, fig_dir / "rc_vs_perturbation.png"),
                           _figure_speed_ranges(suite, records, fig_dir / "speed_difference_by_range.png"))
               if p is not None]

    tables = [_aggregate(table, "network", "By network"), _aggregate(table, "controller", "By controller")]
    for key in ("perturbation_level", "vehicles_per_hour", *suite.varying_keys):
        if key in ("network", "controller", "seed", "controller.type", "perturbation.level",
                   "traffic.vehicles_per_hour") or key not in table:
            continue
        if table[key].nunique(dropna=False) > 1 and not any(t.title == f"By {key}" for t in tables):
            tables.append(_aggregate(table, key, f"By {key}"))
    failures = table[table["batch_status"].isin(FAILED_STATUSES + ("missing",))]
    fail_table = _Table("Failures", ("episode", "status", "error"),
                        tuple((r.episode_id, r.batch_status, str(r.error or "")) for r in failures.itertuples()))
    episode_table = _episodes(table, out_dir)

    n, n_ok = len(table), int((table["batch_status"] == OK).sum())
    facts = [f"suite `{suite.name}` from `{suite.source}`", f"{n} episodes: {n_ok} succeeded, {n - n_ok} failed"]
    if run_info:
        facts += [f"{k.replace('_', ' ')}: {v}" for k, v in run_info.items()]
    facts.append("aggregates: mean ± sample standard deviation over the succeeded episodes; "
                 "RC = the released code's frame-based route completion, RC dist. = distance-based")
    md = _markdown(suite, facts, tables, figures, fail_table, episode_table, out_dir)
    htm = _html(suite, facts, tables, figures, fail_table, episode_table, out_dir)
    md_path, html_path = out_dir / "report.md", out_dir / "report.html"
    _atomic_write(md_path, md)
    _atomic_write(html_path, htm)
    return ReportPaths(md_path, html_path, tuple(figures))


# ------------------------------------------------------------------------------------------- tables

def _fmt(value, decimals: int = 3) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "—"
    if isinstance(value, float):
        return f"{value:.{decimals}f}"
    return str(value)


def _mean_std(series, decimals: int) -> str:
    values = series.dropna()
    if values.empty:
        return "—"
    mean = float(values.mean())
    std = float(values.std(ddof=1)) if len(values) > 1 else math.nan
    return f"{mean:.{decimals}f} ± {std:.{decimals}f}" if math.isfinite(std) else f"{mean:.{decimals}f}"


def _aggregate(table, key: str, title: str) -> _Table:
    """One row per value of `key`: episodes succeeded / all, then each metric over the succeeded ones."""
    metrics = [(c, h, d) for c, h, d in HEADLINE_METRICS if c in table]
    header = (key, "ok / n", *(h for _, h, _ in metrics))
    rows = []
    if key in table and not table.empty:
        for value, group in table.groupby(key, sort=True, dropna=False):
            ok = group[group["batch_status"] == OK]
            rows.append((_fmt(value), f"{len(ok)} / {len(group)}", *(_mean_std(ok[c], d) for c, _, d in metrics)))
    return _Table(title, header, tuple(rows))


def _episodes(table, out_dir: Path) -> _Table:
    header = ("episode", "network", "seed", "controller", "level", "status", "RC", "RC dist.", "MTE m", "files")
    rows, links = [], []
    for r in table.itertuples():
        d = r._asdict()
        rows.append((r.episode_id, str(r.network), str(r.seed), str(r.controller), _fmt(r.perturbation_level, 2),
                     str(r.status), _fmt(d.get("route_completion"), 3), _fmt(d.get("route_completion_distance"), 3),
                     _fmt(d.get("mte"), 3), ""))
        row_links = []
        for name in ("trajectory.png", "video.mp4", "summary.json"):
            if (out_dir / "episodes" / r.episode_id / name).is_file():
                row_links.append((name.split(".")[0], f"episodes/{r.episode_id}/{name}"))
        links.append(tuple(row_links))
    return _Table("Episodes", header, tuple(rows), tuple(links))


# ------------------------------------------------------------------------------------------ figures

def _figure_rc_vs_perturbation(ok, path: Path) -> Optional[Path]:
    """RC against perturbation level; only for a suite whose succeeded episodes have two levels or
    more (one level is a single point on a meaningless axis)."""
    levels = ok["perturbation_level"].nunique() if "perturbation_level" in ok else 0
    if ok.empty or "route_completion" not in ok or levels < 2:
        Path(path).unlink(missing_ok=True)  # a figure left by an earlier run of the folder
        return None
    from matplotlib.figure import Figure  # no pyplot: no global figure state in a library

    fig = Figure(figsize=(9, 3.6), dpi=110)
    axes = fig.subplots(1, 2, sharey=True)
    for ax, column, title in zip(axes, ("route_completion", "route_completion_distance"),
                                 ("RC (frames, released code)", "RC (distance)")):
        if column not in ok:
            ax.set_visible(False)
            continue
        for controller, group in ok.groupby("controller", sort=True):
            stats = group.groupby("perturbation_level")[column].agg(["mean", "std", "count"]).reset_index()
            ax.errorbar(stats["perturbation_level"], stats["mean"], yerr=stats["std"].fillna(0.0),
                        marker="o", capsize=3, label=str(controller))
        ax.set_xlabel("perturbation level L (impulse 2·L·m_ego)")
        ax.set_title(title)
        ax.set_ylim(-0.02, 1.05)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("route completion (mean ± std)")
    axes[0].legend(title="controller")
    fig.tight_layout()
    _save_atomically(fig, path)
    return path


def _figure_speed_ranges(suite: Suite, records: Mapping[str, dict], path: Path) -> Optional[Path]:
    """Sample-weighted mean |Δv| and |Δa| per target-speed bin, pooled over each controller's episodes."""
    from .results import controller_label

    groups: dict[str, list[dict]] = {}
    for spec in suite.episodes:
        record = records.get(spec.episode_id)
        if record and record.get("batch_status") == OK:
            groups.setdefault(controller_label(spec.scenario), []).append(record.get("summary") or {})
    return speed_ranges_figure(groups, path, legend_title="controller")


def speed_ranges_figure(groups: Mapping[str, list], path: Path, title: str = "",
                        legend_title: Optional[str] = None) -> Optional[Path]:
    """The paper's Fig. 7: per group (label -> episode summaries), the sample-weighted mean |Δv| and
    |Δa| between target and ego in each target-speed range (the summaries' `speed_ranges`)."""
    import numpy as np

    pooled: dict[str, dict[tuple, list[float]]] = {}
    for label, summaries in groups.items():
        bins = pooled.setdefault(str(label), {})
        for summary in summaries:
            for r in summary.get("speed_ranges") or []:
                lo, hi = r.get("lo_mps", r.get("lo")), r.get("hi_mps", r.get("hi"))
                n = r.get("n") or 0
                dv = r.get("mean_abs_dv_mps", r.get("mean_abs_dv"))
                da = r.get("mean_abs_da_mps2", r.get("mean_abs_da"))
                acc = bins.setdefault((lo, hi), [0.0, 0.0, 0.0])
                if n and dv is not None and da is not None:
                    acc[0] += n
                    acc[1] += n * dv
                    acc[2] += n * da
    pooled = {k: v for k, v in pooled.items() if v}
    if not pooled:
        return None
    from matplotlib import colormaps
    from matplotlib.figure import Figure

    edges = sorted({key for bins in pooled.values() for key in bins}, key=lambda k: k[0])
    ticks = [f"{lo:g}–{hi:g}" if hi is not None else f"≥{lo:g}" for lo, hi in edges]
    fig = Figure(figsize=(9 if len(pooled) <= 3 else 14, 3.6 if len(pooled) <= 3 else 4.2), dpi=110)
    axes = fig.subplots(1, 2)
    width = 0.8 / len(pooled)
    x = np.arange(len(edges))
    cmap = colormaps["tab20" if len(pooled) > 10 else "tab10"]  # one distinct colour per group
    for i, (label, bins) in enumerate(sorted(pooled.items())):
        n = np.array([bins.get(k, [0, 0, 0])[0] for k in edges], dtype=float)
        with np.errstate(invalid="ignore", divide="ignore"):
            dv = np.array([bins.get(k, [0, 0, 0])[1] for k in edges]) / n
            da = np.array([bins.get(k, [0, 0, 0])[2] for k in edges]) / n
        for ax, values in zip(axes, (dv, da)):  # NaN: an empty bin, no bar
            ax.bar(x + (i - (len(pooled) - 1) / 2) * width, values, width, label=label, color=cmap(i % cmap.N))
    for ax, ylabel, name in zip(axes, ("mean |Δv| (m/s)", "mean |Δa| (m/s²)"), ("velocity", "acceleration")):
        ax.set_xticks(x, ticks, rotation=30)
        ax.set_xlabel("target speed range (m/s)")
        ax.set_ylabel(ylabel)
        ax.set_title(f"{name} difference{title}")
        ax.grid(axis="y", alpha=0.3)
    if len(pooled) <= 3:
        axes[0].legend(title=legend_title)
        fig.tight_layout()
    else:  # many groups: the legend beside the plots, not over the bars
        handles, labels = axes[0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="center right", fontsize=7, title=legend_title)
        fig.tight_layout(rect=(0, 0, 0.8, 1))
    _save_atomically(fig, path)
    return path


# ------------------------------------------------------------------------------------------ writers

def _md_row(cells) -> str:
    return "| " + " | ".join(str(c).replace("|", "\\|").replace("\n", " ") for c in cells) + " |"


def _md_table(t: _Table) -> list[str]:
    lines = [f"## {t.title}", ""]
    if not t.rows:
        return lines + ["(none)", ""]
    lines += [_md_row(t.header), _md_row(["---"] * len(t.header))]
    for i, row in enumerate(t.rows):
        cells = list(row)
        if t.links:
            cells[-1] = " ".join(f"[{label}]({href})" for label, href in t.links[i])
        lines.append(_md_row(cells))
    return lines + [""]


def _markdown(suite, facts, tables, figures, failures, episodes, out_dir) -> str:
    lines = [f"# Batch report: {suite.name}", ""]
    if suite.description:
        lines += [suite.description, ""]
    lines += [f"- {f}" for f in facts] + [""]
    for t in tables:
        lines += _md_table(t)
    if figures:
        lines += ["## Figures", ""]
        lines += [f"![{p.stem}]({os.path.relpath(p, out_dir)})" for p in figures] + [""]
    lines += _md_table(failures)
    lines += _md_table(episodes)
    return "\n".join(lines)


def _html_table(t: _Table) -> str:
    e = html.escape
    parts = [f"<h2>{e(t.title)}</h2>"]
    if not t.rows:
        return parts[0] + "<p>(none)</p>"
    parts.append("<table><thead><tr>" + "".join(f"<th>{e(h)}</th>" for h in t.header) + "</tr></thead><tbody>")
    for i, row in enumerate(t.rows):
        cells = [e(c) for c in row]
        if t.links:
            cells[-1] = " ".join(f'<a href="{e(href)}">{e(label)}</a>' for label, href in t.links[i])
        parts.append("<tr>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
    return "".join(parts) + "</tbody></table>"


def _html(suite, facts, tables, figures, failures, episodes, out_dir) -> str:
    e = html.escape
    style = ("body{font-family:sans-serif;margin:2em;max-width:1400px}table{border-collapse:collapse;margin:.5em 0}"
             "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}th{background:#eee}"
             "td:first-child{text-align:left}img{max-width:48%;margin:4px}")
    body = [f"<h1>Batch report: {e(suite.name)}</h1>"]
    if suite.description:
        body.append(f"<p>{e(suite.description)}</p>")
    body.append("<ul>" + "".join(f"<li>{e(f)}</li>" for f in facts) + "</ul>")
    body += [_html_table(t) for t in tables]
    if figures:
        body.append("<h2>Figures</h2>" + "".join(
            f'<a href="{e(os.path.relpath(p, out_dir))}"><img src="{e(os.path.relpath(p, out_dir))}" '
            f'alt="{e(p.stem)}"></a>' for p in figures))
    body += [_html_table(failures), _html_table(episodes)]
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{e(suite.name)}</title>"
            f"<style>{style}</style></head><body>{''.join(body)}</body></html>\n")


def _atomic_write(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    tmp.write_text(text)
    os.replace(tmp, path)


def _save_atomically(fig, path: Path) -> None:
    tmp = Path(path).with_name(f".{Path(path).name}.tmp-{os.getpid()}.png")
    fig.savefig(tmp)
    os.replace(tmp, path)
