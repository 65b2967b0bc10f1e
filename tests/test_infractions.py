"""InfractionMonitor on tiny netconvert networks: rising-edge counting with analytic geometry."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sumo

from netbuild import build_net

from cosim.errors import FieldError
from cosim.infractions import InfractionCounts, InfractionMonitor, InfractionSettings
from cosim.roadmap import RoadMap
from cosim.world import VehicleState

A10KW = Path(sumo.SUMO_HOME) / "tools" / "game" / "A10KW" / "osm.net.xml"


@pytest.fixture(scope="module")
def straight(tmp_path_factory) -> RoadMap:
    """200 m, two lanes each way: AB east (lane 0 at y=-4.8, lane 1 at y=-1.6), divider y=-3.2."""
    d = tmp_path_factory.mktemp("straight")
    return RoadMap.from_net(build_net(
        d, "s", '<node id="A" x="0" y="0"/><node id="B" x="200" y="0"/>',
        '<edge id="AB" from="A" to="B" numLanes="2"/><edge id="BA" from="B" to="A" numLanes="2"/>'))


@pytest.fixture(scope="module")
def crossing(tmp_path_factory) -> RoadMap:
    """4-way traffic light at (0,0); WC arrives from the west along y<0, its lane 0 centre y=-4.8."""
    d = tmp_path_factory.mktemp("cross")
    nodes = ('<node id="C" x="0" y="0" type="traffic_light"/><node id="N" x="0" y="100"/>'
             '<node id="S" x="0" y="-100"/><node id="E" x="100" y="0"/><node id="W" x="-100" y="0"/>')
    edges = "".join(f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="{n}"/>'
                    for a, b, n in [("W", "C", 2), ("C", "W", 2), ("E", "C", 2), ("C", "E", 2),
                                    ("N", "C", 1), ("C", "N", 1), ("S", "C", 1), ("C", "S", 1)])
    return RoadMap.from_net(build_net(d, "x", nodes, edges))


def car(x, y, yaw=0.0, id="ego", lane_id=""):
    return VehicleState(id=id, x=float(x), y=float(y), yaw=float(yaw), v=5.0, length_m=4.5, width_m=1.8,
                        lane_id=lane_id)


def test_crossing_the_divider_counts_once(straight):
    mon = InfractionMonitor(straight)
    frames_touching = 0
    for k, y in enumerate(np.linspace(-4.8, -1.6, 33)):  # lane 0 -> lane 1, 0.1 m per frame
        ev = mon.update(k, car(100.0 + k, y))
        frames_touching += bool(ev.touching_markings)
    assert frames_touching > 10  # contact lasts many frames...
    assert mon.counts.lane_invasions == 1  # ...but is one invasion
    assert [e.kind for e in mon.events] == ["lane_invasion"]
    assert "div:AB_0|AB_1" in mon.events[0].detail
    # and back again: a second, separate invasion
    for k, y in enumerate(np.linspace(-1.6, -4.8, 33)):
        mon.update(100 + k, car(140.0 + k, y))
    assert mon.counts.lane_invasions == 2
    assert mon.counts.offroad == 0 and mon.counts.collisions == 0


def test_released_counting_is_one_per_frame_in_contact(straight):
    """The released code's counting: every frame touching a marking adds one (lane_invasion_ticks)."""
    mon = InfractionMonitor(straight)
    # Cross the divider (y = -3.2) at 0.1 m per frame: the 1.8 m wide car touches it while
    # |y + 3.2| <= 0.9, i.e. y = -4.05 ... -2.35: 18 frames, one invasion.
    for k, y in enumerate(-4.75 + 0.1 * np.arange(32)):
        mon.update(k, car(60.0 + k, y))
    assert (mon.counts.lane_invasions, mon.counts.lane_invasion_ticks) == (1, 18)
    for k in range(5):  # clear of every line
        mon.update(40 + k, car(100.0 + k, -4.8))
    for k in range(20):  # ride along the divider for 2 s: still one (new) invasion, 20 ticks
        mon.update(50 + k, car(110.0 + k, -3.2))
    assert (mon.counts.lane_invasions, mon.counts.lane_invasion_ticks) == (2, 38)
    assert [e.kind for e in mon.events] == ["lane_invasion", "lane_invasion"]  # ticks are no events
    assert InfractionCounts(lane_invasion_ticks=38).minus(InfractionCounts(lane_invasion_ticks=40)) \
        == InfractionCounts()


def test_riding_along_a_marking_counts_once(straight):
    mon = InfractionMonitor(straight)
    for k in range(150):
        mon.update(k, car(20.0 + k, -3.2))
    assert mon.counts.lane_invasions == 1
    mon2 = InfractionMonitor(straight)
    for k in range(150):
        mon2.update(k, car(20.0 + k, -4.8))  # centred in lane 0
    assert mon2.counts == InfractionCounts()


def test_dividers_chained_across_a_plain_node_count_once(tmp_path):
    rm = RoadMap.from_net(build_net(
        tmp_path, "chain", '<node id="A" x="0" y="0"/><node id="M" x="100" y="0"/><node id="B" x="200" y="0"/>',
        '<edge id="AM" from="A" to="M" numLanes="2"/><edge id="MB" from="M" to="B" numLanes="2"/>'))
    div_y = float(rm.marking("div:AM_0|AM_1").polyline[0, 1])
    mon = InfractionMonitor(rm)
    for k in range(100):
        mon.update(k, car(50.0 + k, div_y))
    touched = {m for e in mon.events for m in [e.detail]}
    assert mon.counts.lane_invasions == 1, touched


def test_offroad_once_per_excursion_and_static_when_deep(straight):
    # right road edge at y=-6.4. Excursion 1: centre 10 m beyond it (off-road + static collision);
    # excursion 2: centre 0.5 m beyond it (wheels out: off-road only), flickering back on for
    # 3 frames, which is still the same excursion (re-arming needs 10 frames on the road)
    mon = InfractionMonitor(straight)
    ys = [-4.8] * 3 + [-16.4] * 5 + [-4.8] * 10 + [-6.9] * 2 + [-4.8] * 3 + [-6.9] * 2 + [-4.8]
    for k, y in enumerate(ys):
        ev = mon.update(k, car(100.0, y))
        if k == 3:
            assert ev.went_offroad and ev.collision_static and not ev.on_road
        if k == 4:
            assert not ev.any  # still off: no new event
    assert mon.counts.offroad == 2
    assert mon.counts.collisions_static == 1
    assert [e.kind for e in mon.events if e.kind != "lane_invasion"] == ["collision_static", "offroad", "offroad"]
    assert not straight.is_on_road(car(100.0, -16.4).box())


def test_vehicle_collision_counted_once_per_actor(straight):
    mon = InfractionMonitor(straight)
    other = car(103.0, -4.8, id="t1")  # 3 m ahead, boxes 4.5 m long: overlapping
    far = car(150.0, -4.8, id="t2")
    for k in range(20):
        ev = mon.update(k, car(100.0, -4.8), [other, far, car(100.0, -4.8)])  # the subject itself is ignored
        if k == 0:
            assert ev.collided_with == ("t1",)
    assert mon.counts.collisions_vehicle == 1
    mon.update(20, car(148.0, -4.8), [other, far])
    assert mon.counts.collisions_vehicle == 2
    assert [e.detail for e in mon.events if e.kind == "collision_vehicle"] == ["t1", "t2"]
    assert mon.counts.collisions == 2
    # touching exactly edge to edge is still not an overlap 0.01 m apart
    mon3 = InfractionMonitor(straight)
    mon3.update(0, car(100.0, -4.8), [car(104.51, -4.8, id="t3")])
    assert mon3.counts.collisions_vehicle == 0


def _states(crossing, lane_id, red_to: set[str], n: int = 16) -> dict[str, str]:
    """Signal string for tls C: links of `lane_id` to a lane in red_to are red, everything else green."""
    state = ["G"] * n
    for link in crossing.tls_links[lane_id]:
        if link.to_lane_id in red_to:
            state[link.link_index] = "r"
    return {"C": "".join(state)}


def _drive(mon, crossing, points, tls):
    for k, (x, y, yaw) in enumerate(points):
        mon.update(k, car(x, y, yaw), [], tls)
    return mon.counts.red_lights


def _straight_through(crossing):
    (x_stop, _), _ = crossing.stop_lines["WC_0"]
    return [(x, -4.8, 0.0) for x in np.arange(x_stop - 20.0, x_stop + 15.0, 1.0)]


def _turn(crossing, from_lane="WC_0", to_lane="CS_0"):
    """Drive along `from_lane`, then the internal lanes of its link to `to_lane`, then 15 m of it."""
    link = next(l for l in crossing.tls_links[from_lane] if l.to_lane_id == to_lane)
    (x_stop, _), _ = crossing.stop_lines[from_lane]
    y_lane = float(crossing.lane(from_lane).centerline[-1][1])
    pts = [(x, y_lane, 0.0) for x in np.arange(x_stop - 20.0, x_stop, 1.0)]
    path = [crossing.lane(v).centerline for v in link.via_chain] + [crossing.lane(to_lane).centerline]
    cl = np.vstack(path)
    cl = cl[np.r_[True, np.linalg.norm(np.diff(cl, axis=0), axis=1) > 1e-6]]
    arc = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(cl, axis=0), axis=1))]
    for s in np.arange(0.0, min(arc[-1], arc[-1] - crossing.lane(to_lane).length_m + 15.0), 0.7):
        i = min(int(np.searchsorted(arc, s, side="right")) - 1, len(cl) - 2)
        a, b = cl[i], cl[i + 1]
        p = a + (s - arc[i]) / (arc[i + 1] - arc[i]) * (b - a)
        pts.append((p[0], p[1], float(np.arctan2(*(b - a)[::-1]))))
    return pts


def _right_turn(crossing):
    return _turn(crossing, "WC_0", "CS_0")


def test_red_light_counts_on_red_not_on_green(crossing):
    all_red = _states(crossing, "WC_0", {"CS_0", "CE_0"})
    all_green = _states(crossing, "WC_0", set())
    assert _drive(InfractionMonitor(crossing), crossing, _straight_through(crossing), all_red) == 1
    assert _drive(InfractionMonitor(crossing), crossing, _straight_through(crossing), all_green) == 0
    mon = InfractionMonitor(crossing)
    _drive(mon, crossing, _straight_through(crossing), all_red)
    assert [e.detail for e in mon.events if e.kind == "red_light"] == ["WC_0"]
    # unknown signal (tls missing from the states) is never red
    assert _drive(InfractionMonitor(crossing), crossing, _straight_through(crossing), {}) == 0


def test_red_light_uses_the_link_actually_taken(crossing):
    straight_red = _states(crossing, "WC_0", {"CE_0"})  # right turn green, straight red
    assert _drive(InfractionMonitor(crossing), crossing, _straight_through(crossing), straight_red) == 1
    assert _drive(InfractionMonitor(crossing), crossing, _right_turn(crossing), straight_red) == 0
    right_red = _states(crossing, "WC_0", {"CS_0"})
    assert _drive(InfractionMonitor(crossing), crossing, _right_turn(crossing), right_red) == 1
    assert _drive(InfractionMonitor(crossing), crossing, _straight_through(crossing), right_red) == 0


def test_red_light_left_turn_through_internal_junction(crossing):
    # WC_1 goes straight (CE_1) or left (CN_0); the left turn waits on an internal junction lane
    link = next(l for l in crossing.tls_links["WC_1"] if l.to_lane_id == "CN_0")
    assert len(link.via_chain) == 2
    left_red = _states(crossing, "WC_1", {"CN_0"})
    straight_red = _states(crossing, "WC_1", {"CE_1"})
    left = _turn(crossing, "WC_1", "CN_0")
    ahead = _turn(crossing, "WC_1", "CE_1")
    assert _drive(InfractionMonitor(crossing), crossing, left, left_red) == 1
    assert _drive(InfractionMonitor(crossing), crossing, left, straight_red) == 0
    assert _drive(InfractionMonitor(crossing), crossing, ahead, straight_red) == 1
    assert _drive(InfractionMonitor(crossing), crossing, ahead, left_red) == 0


def test_divider_tip_at_junction_exit_is_graced(crossing):
    tip = crossing.marking("div:CE_0|CE_1").polyline[0]  # divider starts where CE leaves the junction
    mon = InfractionMonitor(crossing)
    ev = mon.update(0, car(tip[0] - 2.25 + 1.0, tip[1]))  # footprint covers the first 1 m of it
    assert "div:CE_0|CE_1" not in ev.touching_markings and mon.counts.lane_invasions == 0
    mon.update(1, car(tip[0] + 5.0, tip[1]))  # further along: a real invasion
    assert mon.counts.lane_invasions == 1
    strict = InfractionMonitor(crossing, InfractionSettings(divider_exit_grace_m=0.0))
    strict.update(0, car(tip[0] - 2.25 + 1.0, tip[1]))
    assert strict.counts.lane_invasions == 1


def test_reversing_over_a_stop_line_is_not_a_red_light(crossing):
    all_red = _states(crossing, "WC_0", {"CS_0", "CE_0"})
    backwards = list(reversed(_straight_through(crossing)))
    assert _drive(InfractionMonitor(crossing), crossing, backwards, all_red) == 0


def test_counts_arithmetic_and_settings_validation():
    ego = InfractionCounts(collisions_vehicle=2, lane_invasions=1, red_lights=0)
    target = InfractionCounts(collisions_vehicle=1, lane_invasions=3, red_lights=1)
    assert ego.minus(target) == InfractionCounts(collisions_vehicle=1)
    with pytest.raises(FieldError):
        InfractionSettings(offroad_tolerance_m=-1.0)
    with pytest.raises(FieldError):
        InfractionSettings(marking_roles=("zebra",))


def test_update_is_cheap_on_a10kw():
    rm = RoadMap.from_net(A10KW)
    mon = InfractionMonitor(rm)
    lane = max((ln for ln in rm.lanes if ln.allows_passenger and not ln.is_internal), key=lambda ln: ln.length_m)
    cl = lane.centerline
    others = [car(cl[0][0] + 30.0 * i, cl[0][1] + 30.0, id=f"t{i}") for i in range(20)]
    for k in range(200):
        t = 0.05 + 0.9 * k / 200.0  # stay clear of the lane ends (one is the map border)
        i = min(int(t * (len(cl) - 1)), len(cl) - 2)
        p = cl[i] + (t * (len(cl) - 1) - i) * (cl[i + 1] - cl[i])
        yaw = float(np.arctan2(*(cl[i + 1] - cl[i])[::-1]))
        mon.update(k, car(p[0], p[1], yaw), others, {})
    assert mon.counts.offroad == 0  # driving the centreline of a passenger lane stays on the road


def test_markings_of_a_road_on_another_level_are_not_invasions(tmp_path):
    # AB (x axis) and CD (rising at ~40 deg) overlap at x=100 without a junction: a bridge
    rm = RoadMap.from_net(build_net(
        tmp_path, "bridge",
        '<node id="A" x="0" y="0"/><node id="B" x="200" y="0"/>'
        '<node id="C" x="40" y="-50"/><node id="D" x="160" y="50"/>',
        '<edge id="AB" from="A" to="B" numLanes="2"/><edge id="BA" from="B" to="A" numLanes="2"/>'
        '<edge id="CD" from="C" to="D" numLanes="1"/>'))
    assert "CD" in rm.grade_separated["div:AB_0|AB_1"]
    cd = rm.lane("CD_0").centerline
    yaw = float(np.arctan2(*(cd[-1] - cd[0])[::-1]))
    over = InfractionMonitor(rm)
    for k, t in enumerate(np.linspace(0.2, 0.8, 60)):
        p = cd[0] + t * (cd[-1] - cd[0])
        ev = over.update(k, car(p[0], p[1], yaw))
    assert over.counts.lane_invasions == 0 and over.counts.offroad == 0
    # a lane change on the road below, right under the bridge, still counts
    below = InfractionMonitor(rm)
    for k, y in enumerate(np.linspace(-4.8, -1.6, 33)):
        below.update(k, car(95.0 + 0.5 * k, y))
    assert below.counts.lane_invasions == 1


@pytest.mark.parametrize("network, seed", [("roundabout", 0), ("grid", 0), ("town", 1)])
def test_a_car_that_sumo_drives_is_never_off_road(tmp_path, network, seed):
    """SUMO keeps its own cars on the road: the monitor must agree (tight 90° corners included)."""
    from cosim.networks import resolve_network
    from cosim.scenario import scenario_from_dict
    from cosim.traffic import Traffic

    s = scenario_from_dict({"name": "t", "network": network, "seed": seed, "duration_s": 100.0})
    net = resolve_network(network).path
    monitor = InfractionMonitor(RoadMap.from_net(net))
    with Traffic(s, net, tmp_path / "sumo.log") as traffic:
        for frame in range(1000):
            monitor.update(frame, traffic.target_state())
            traffic.mirror_ego(traffic.ego_start)
            traffic.step()
    assert monitor.counts.offroad == 0 and monitor.counts.collisions_static == 0
