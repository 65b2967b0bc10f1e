"""Real pursuits (SUMO target, MPC on ground truth) on the networks `cosim networks` offers, the
target's U-turn on sumo:fkk_in, and the default scenario's roundabout."""

from __future__ import annotations

import re
import tempfile
from pathlib import Path

import numpy as np
import pytest
import shapely

from cosim.episode import Episode
from cosim.loop import build_controllers, run_episode
from cosim.networks import list_networks, resolve_network, route_graph, usability
from cosim.roadmap import RoadMap
from cosim.scenario import load_scenario

REPO = Path(__file__).resolve().parents[1]
DEFAULT = REPO / "scenarios" / "roundabout.yaml"


def _run(overrides):
    scenario = load_scenario(DEFAULT, overrides)
    with tempfile.TemporaryDirectory() as tmp:
        return run_episode(scenario, Path(tmp)).summary


@pytest.fixture(scope="module")
def listed(tmp_path_factory):
    """What `cosim networks` lists (without the user's own imports): (ref, usability)."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("COSIM_NETWORKS_DIR", str(tmp_path_factory.mktemp("no_user_networks")))
        yield [(ref, usability(ref)) for ref in list_networks()]


def test_a_20_s_pursuit_runs_on_every_network_listed_as_usable(listed):
    usable = [ref.name for ref, u in listed if u.usable]
    assert {"roundabout", "town", "sumo:A10KW", "sumo:DRT", "sumo:corridor", "sumo:cross", "sumo:fkk_in"} <= set(usable)
    failed = {}
    for name in usable:
        summary = _run([f"network={name}", "duration_s=20"])
        if summary["status"] != "completed" or summary["collisions"] or summary["mpc_failures"]:
            failed[name] = (summary["status"], summary["collisions"], summary["mpc_failures"])
    assert failed == {}


def test_networks_listed_apart_say_why_and_the_advice_works(listed):
    apart = {ref.name: u.reason for ref, u in listed if not u.usable}
    assert {"sumo:racing", "sumo:rail", "sumo:rail_demo"} <= set(apart)
    assert all(apart[n] == "no road that passenger cars may use" for n in ("sumo:racing", "sumo:rail", "sumo:rail_demo"))
    too_fast = {n: r for n, r in apart.items() if "faster than the default ego" in r}
    assert set(too_fast) == {"sumo:highway", "sumo:ramp"}
    for name, reason in too_fast.items():
        factor = re.search(r"set target\.speed_factor: ([0-9.]+)", reason).group(1)
        summary = _run([f"network={name}", "duration_s=20", f"target.speed_factor={factor}"])
        assert summary["status"] == "completed" and summary["collisions"] == 0, name


def test_target_turning_round_on_fkk_in_is_no_collision():
    """sumo:fkk_in: the target turns round at the ends of a short road, its centre almost still while
    it turns (seed 1 does so at ~38 s). The default MPC keeps its distance; the paper's formulation
    (reference point behind the centre, clearance assuming the target stops as the ego does, which
    cannot brake) runs into it."""
    base = ["network=sumo:fkk_in", "seed=1", "duration_s=45"]
    assert _run(base)["collisions"] == 0
    paper = _run(base + ["controller.mpc.reference=paper", "controller.mpc.target_brake_mps2=0"])
    assert paper["collisions"] >= 1


def _roundabout_area(net_path):
    """The rings' lanes and the junctions of their nodes (the network's <roundabout> elements)."""
    import sumolib

    net = sumolib.net.readNet(str(net_path))
    nodes = {n for r in net.getRoundabouts() for n in r.getNodes()}
    edges = route_graph(net_path).roundabout_edges
    roadmap = RoadMap.from_net(net_path)
    parts = [lane.polygon for lane in roadmap.lanes if lane.edge_id in edges]
    parts += [j.polygon for j in roadmap.junctions if j.id in nodes]
    assert nodes and edges
    return shapely.union_all(parts)


@pytest.mark.parametrize("seed", range(5))
def test_default_scenario_enters_its_roundabout(seed):
    scenario = load_scenario(DEFAULT, [f"seed={seed}"])
    area = _roundabout_area(resolve_network(scenario.network).path)
    with Episode(scenario) as ep:
        obs = ep.reset()
        driver, _ = build_controllers(scenario, ep)
        entered = False
        while not entered:  # until the ego is inside a ring (the rest of the 100 s is not needed)
            result = ep.step(driver.act(obs), diagnostics=driver.info())
            log = ep.log
            entered = bool(shapely.contains_xy(area, log["ego_x"][-1], log["ego_y"][-1]))
            assert not result.done, f"seed {seed}: {result.status} before the ego entered the roundabout"
            obs = result.observation
        frames = np.asarray(log["frame"])
        assert frames[-1] < scenario.n_steps
        assert shapely.contains_xy(area, log["target_x"], log["target_y"]).any()  # the target went first
