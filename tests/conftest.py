"""Shared fixtures: tiny networks built with the real netconvert, short real episodes."""

from __future__ import annotations

from pathlib import Path

import pytest
from netbuild import build_net

REPO = Path(__file__).resolve().parents[1]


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
    return build_net(tmp, "islands", nodes, edges)


@pytest.fixture
def scenario_dict():
    def make(**over):
        base = {"name": "t", "network": "roundabout", "seed": 1, "duration_s": 10.0, "step_s": 0.1}
        base.update(over)
        return base
    return make


@pytest.fixture(scope="module")
def straight_net(tmp_path_factory) -> Path:
    """A 400 m two-way road, two lanes each way, along +x at y = 0."""
    tmp = tmp_path_factory.mktemp("render_straight")
    return build_net(tmp, "straight", '<node id="a" x="0" y="0"/><node id="b" x="400" y="0"/>',
                     '<edge id="E" from="a" to="b" numLanes="2" speed="13.89"/>'
                     '<edge id="-E" from="b" to="a" numLanes="2" speed="13.89"/>', keep_offsets=False)
