"""The libsumo adapter, on real SUMO."""

import math
import tempfile
from pathlib import Path

import numpy as np
import pytest

from cosim.errors import RouteError, SumoError
from cosim.ego import EgoState
from cosim.networks import resolve_network
from cosim.scenario import scenario_from_dict
from cosim.traffic import EGO_ID, TARGET_ID, Traffic


def make_traffic(tmp_path, **over):
    s = scenario_from_dict({"name": "t", "network": "roundabout", "seed": 1, "duration_s": 200.0, **over})
    return Traffic(s, resolve_network(s.network).path, tmp_path / "sumo.log"), s


def drive(traffic, n, ego=None):
    states = []
    for k in range(n):
        traffic.mirror_ego(ego or traffic.ego_start)
        traffic.step()
        states.append(traffic.target_state())
    return states


def test_random_route_never_runs_out(tmp_path):
    traffic, s = make_traffic(tmp_path)
    with traffic:
        states = drive(traffic, 2000)  # 200 s: longer than any single random leg
    assert traffic.status.state == "running"
    assert all(st is not None for st in states)
    path = np.array([[st.x, st.y] for st in states])
    assert np.linalg.norm(np.diff(path, axis=0), axis=1).sum() > 600.0


def test_ego_starts_behind_target_with_the_gap(tmp_path):
    traffic, s = make_traffic(tmp_path)
    with traffic:
        target = traffic.target_state()
        ego = traffic.ego_start
        centre_gap = math.hypot(target.x - ego.x, target.y - ego.y)
        assert centre_gap == pytest.approx(s.ego.initial_gap_m + (s.ego.length_m + s.target.length_m) / 2, abs=0.5)
        # mirrored into SUMO at its front bumper
        traffic.mirror_ego(EgoState(ego.x, ego.y, ego.yaw, 0.0))
        traffic.step()
        fx, fy = traffic._ts.vehicle.getPosition(EGO_ID)
        half = s.ego.length_m / 2
        assert fx == pytest.approx(ego.x + half * math.cos(ego.yaw), abs=0.05)
        assert fy == pytest.approx(ego.y + half * math.sin(ego.yaw), abs=0.05)


def test_same_seed_same_target_path_and_other_seed_differs(tmp_path):
    paths = []
    for seed in (1, 1, 2):
        traffic, _ = make_traffic(tmp_path, seed=seed, traffic={"vehicles_per_hour": 600})
        with traffic:
            paths.append(np.array([[st.x, st.y, st.v] for st in drive(traffic, 300)]))
    assert np.array_equal(paths[0], paths[1])
    assert not np.array_equal(paths[0], paths[2])


def test_scripted_brake_stops_holds_and_resumes(tmp_path):
    traffic, s = make_traffic(tmp_path, target={"brakes": [{"at_s": 20.0, "decel_mps2": 8.0, "hold_s": 3.0}]})
    with traffic:
        v = np.array([st.v for st in drive(traffic, 400)])
    t = (np.arange(len(v)) + 1) * s.step_s
    v_before = v[np.searchsorted(t, 20.0) - 1]
    assert v_before > 3.0
    stop_at = t[np.argmax((t > 20.0) & (v == 0.0))]
    assert stop_at - 20.0 == pytest.approx(v_before / 8.0, abs=0.3)
    held = (t > stop_at) & (t < stop_at + 2.9)
    assert np.all(v[held] == 0.0)
    assert v[-1] > 3.0  # resumed under SUMO's own driving


def test_background_traffic_appears(tmp_path):
    traffic, _ = make_traffic(tmp_path, traffic={"vehicles_per_hour": 900})
    with traffic:
        drive(traffic, 100)
        others = traffic.others()
    assert len(others) >= 3
    assert all(o.role == "traffic" and o.id not in (TARGET_ID, EGO_ID) for o in others)


def test_given_route_and_bad_routes(tmp_path, two_islands_net):
    with pytest.raises(RouteError, match=r"target.route\[1\]: edge 'nope' is not in network"):
        with make_traffic(tmp_path, target={"route": ["oE_rE", "nope"]})[0]:
            pass
    s = scenario_from_dict({"name": "t", "network": str(two_islands_net), "target": {"route": ["A", "B"]}})
    with pytest.raises(RouteError, match=r"target.route\[1\]: edge 'B' cannot be reached from 'A'"):
        with Traffic(s, two_islands_net, tmp_path / "l.log"):
            pass
    # a given route ends: the target arrives and leaves, recorded as a status, not a crash
    s = scenario_from_dict({"name": "t", "network": str(two_islands_net), "target": {"route": ["A"]}})
    with Traffic(s, two_islands_net, tmp_path / "l.log") as traffic:
        drive(traffic, 600)
        assert traffic.status.state == "target_arrived"
        assert traffic.target_state() is None


def test_one_simulation_per_process(tmp_path):
    a, _ = make_traffic(tmp_path)
    with a:
        b, _ = make_traffic(tmp_path)
        with pytest.raises(SumoError, match="already running"):
            b.start()
    a.close()  # idempotent
    with make_traffic(tmp_path)[0]:  # and a new one can start afterwards
        pass


def test_vanished_target_is_a_status(tmp_path):
    traffic, _ = make_traffic(tmp_path)
    with traffic:
        drive(traffic, 10)
        traffic._ts.vehicle.remove(TARGET_ID)
        traffic.step()
        assert traffic.status.state in ("target_vanished", "target_arrived")
        assert traffic.target_state() is None


def _next_light_states(traffic, n):
    seen = []
    for _ in range(n):
        traffic.mirror_ego(traffic.ego_start)
        traffic.step()
        for _tls, _idx, dist, state in traffic._ts.vehicle.getNextTLS(TARGET_ID):
            if dist < 30.0:
                seen.append(state)
    return seen


def test_lights_turn_green_for_the_target_as_released(tmp_path):
    # route_preference "none": the route this test was written for (it meets red lights).
    forced, _ = make_traffic(tmp_path, network="grid", seed=0, target={"obey_red_lights": False, "route_preference": "none"})
    with forced:
        states = _next_light_states(forced, 1500)
    assert states and all(s in "Gg" for s in states)
    obeying, _ = make_traffic(tmp_path, network="grid", seed=0, target={"obey_red_lights": True, "route_preference": "none"})
    with obeying:
        states = _next_light_states(obeying, 1500)
    assert any(s in "rRyY" for s in states)  # the same route meets red lights when they are not forced


# ------------------------------------------------------------------------------ random route choice

def _first_route(network, seed, **target):
    s = scenario_from_dict({"name": "t", "network": network, "seed": seed, "target": target})
    traffic = Traffic(s, resolve_network(network).path, Path(tempfile.mkdtemp()) / "sumo.log")
    with traffic:
        return list(traffic._route)


def test_random_routes_prefer_roundabouts_then_intersections_deterministically():
    from cosim.networks import route_graph

    for network in ("roundabout", "town"):
        graph = route_graph(resolve_network(network).path)
        chosen = [_first_route(network, seed) for seed in range(5)]
        assert all(graph.roundabouts_entered(r) >= 1 for r in chosen), network
        assert chosen[0] == _first_route(network, 0)  # the same seed, the same route
        plain = [_first_route(network, seed, route_preference="none") for seed in range(5)]
        assert any(graph.roundabouts_entered(r) == 0 for r in plain), network  # what it was before
    graph = route_graph(resolve_network("grid").path)

    def per_km(route):
        return graph.junctions_crossed(route) / sum(graph.lengths[e] for e in route) * 1000

    for seed in range(3):
        best = _first_route("grid", seed, route_preference="junctions")
        assert per_km(best) >= per_km(_first_route("grid", seed, route_preference="none")) - 1e-9
        assert sum(graph.lengths[e] for e in best[1:]) >= 300.0  # target.min_route_m


def test_one_way_network_route_runs_to_its_border(tmp_path):
    """Three one-way 200 m edges in a row: no cycle, so random routes use every edge and end."""
    from netbuild import build_net

    nodes = "".join(f'<node id="n{i}" x="{200 * i}" y="0"/>' for i in range(4))
    edges = "".join(f'<edge id="e{i}" from="n{i}" to="n{i + 1}" numLanes="1" speed="13.89"/>' for i in range(3))
    net = build_net(tmp_path, "chain", nodes, edges)
    for seed in range(3):
        s = scenario_from_dict({"name": "t", "network": str(net), "seed": seed, "duration_s": 200.0})
        with Traffic(s, net, tmp_path / "l.log") as traffic:
            roads = []
            for _ in range(1500):
                traffic.mirror_ego(traffic.ego_start)
                traffic.step()
                if traffic.status.state != "running":
                    break
                roads.append(traffic._ts.vehicle.getRoadID(TARGET_ID))
            assert traffic.status.state == "target_arrived"  # at the border: nothing to extend to
            assert [r for r in roads if not r.startswith(":")][-1] == "e2"
    # No route reaches min_route_m: the longest one found is driven, from the first edge.
    for seed in range(3):
        s = scenario_from_dict({"name": "t", "network": str(net), "seed": seed, "target": {"min_route_m": 5000.0}})
        with Traffic(s, net, tmp_path / "l.log") as traffic:
            assert traffic._route == ["e0", "e1", "e2"]


def test_route_choice_fields_are_validated():
    from cosim.errors import ScenarioError

    with pytest.raises(ScenarioError, match=r"target\.min_route_m: must be"):
        scenario_from_dict({"name": "t", "network": "roundabout", "target": {"min_route_m": 0}})
    with pytest.raises(ScenarioError, match=r"target\.route_candidates: must be"):
        scenario_from_dict({"name": "t", "network": "roundabout", "target": {"route_candidates": 0}})
    with pytest.raises(ScenarioError, match="target.route_preference"):
        scenario_from_dict({"name": "t", "network": "roundabout", "target": {"route_preference": "scenic"}})
