"""Shared fixtures: tiny networks built with the real netconvert, short real episodes."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def netconvert(tmp: Path, name: str, nodes: str, edges: str) -> Path:
    import sumo

    (tmp / f"{name}.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (tmp / f"{name}.edg.xml").write_text(f"<edges>{edges}</edges>")
    out = tmp / f"{name}.net.xml"
    subprocess.run([os.path.join(sumo.SUMO_HOME, "bin", "netconvert"), "-n", str(tmp / f"{name}.nod.xml"),
                    "-e", str(tmp / f"{name}.edg.xml"), "-o", str(out), "--no-turnarounds", "false"],
                   check=True, capture_output=True)
    return out


@pytest.fixture(scope="session")
def two_islands_net(tmp_path_factory) -> Path:
    """Two separate straight two-way roads: no route joins them."""
    tmp = tmp_path_factory.mktemp("islands")
    nodes = ('<node id="a0" x="0" y="0"/><node id="a1" x="300" y="0"/>'
             '<node id="b0" x="0" y="500"/><node id="b1" x="300" y="500"/>')
    edges = ('<edge id="A" from="a0" to="a1" numLanes="1" speed="13.89"/>'
             '<edge id="-A" from="a1" to="a0" numLanes="1" speed="13.89"/>'
             '<edge id="B" from="b0" to="b1" numLanes="1" speed="13.89"/>'
             '<edge id="-B" from="b1" to="b0" numLanes="1" speed="13.89"/>')
    return netconvert(tmp, "islands", nodes, edges)


@pytest.fixture
def scenario_dict():
    def make(**over):
        base = {"name": "t", "network": "roundabout", "seed": 1, "duration_s": 10.0, "step_s": 0.1}
        base.update(over)
        return base
    return make
