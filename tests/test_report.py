"""Batch report figures: only those that mean something for the suite."""

from pathlib import Path

import pandas as pd

from cosim.batch.report import write_report
from cosim.batch.suite import suite_from_dict

REPO = Path(__file__).resolve().parents[1]


def _table(levels):
    rows = [{"episode_id": f"e{i}", "batch_status": "ok", "network": "roundabout", "controller": "mpc", "seed": i,
             "perturbation_level": level, "route_completion": 1.0 - level, "route_completion_distance": 0.9 - level,
             "status": "completed", "mte": 0.5, "error": None}
            for i, level in enumerate(levels)]
    return pd.DataFrame(rows)


def _suite(matrix):
    return suite_from_dict({"name": "figs", "base": "scenarios/roundabout.yaml", "set": {"duration_s": 3.0},
                            "matrix": matrix}, base_dir=REPO)


def test_no_rc_vs_perturbation_figure_without_varying_perturbation(tmp_path):
    figure = tmp_path / "figures" / "rc_vs_perturbation.png"
    figure.parent.mkdir()
    figure.write_bytes(b"stale")  # from an earlier run of this folder: removed, not shown
    paths = write_report(_suite({"seed": [0, 1]}), _table([0.0, 0.0]), {}, tmp_path)
    assert figure not in paths.figures and not figure.exists()
    assert "rc_vs_perturbation" not in paths.markdown.read_text()


def test_rc_vs_perturbation_figure_when_the_suite_varies_it(tmp_path):
    paths = write_report(_suite({"perturbation.level": [0.0, 0.3]}), _table([0.0, 0.3]), {}, tmp_path)
    figure = tmp_path / "figures" / "rc_vs_perturbation.png"
    assert figure in paths.figures and figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "figures/rc_vs_perturbation.png" in paths.markdown.read_text()
