"""The one libsumo adapter: SUMO drives the target and background traffic; our ego is mirrored in.

libsumo allows one simulation per process and is not thread-safe, so this class refuses a second
live instance. SUMO's own messages go to a log file (``--log``), never to the user's terminal.
"""

from __future__ import annotations

import math
import os
import sys
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np

from .ego import EgoState
from .errors import RouteError, SumoError
from .geometry import sumo_angle_to_yaw, yaw_to_sumo_angle
from .networks import RouteGraph, route_graph
from .scenario import Scenario
from .world import VehicleState, WorldSnapshot

TARGET_ID = "target"
EGO_ID = "ego"
TARGET_COLOR = (220, 30, 30)
EGO_COLOR = (40, 90, 220)
# A random route is extended when the target has this many edges left, so it never arrives (where
# the network goes on: one-way networks end at their border).
EXTEND_WHEN_EDGES_LEFT = 3
# Random destinations tried per leg (route_preference "none": for the first leg long enough).
_DESTINATION_TRIES = 30
FORCE_GREEN_WITHIN_M = 60.0
FORCE_GREEN_HOLD_S = 5.0

_live_instance: Optional["Traffic"] = None


def _libsumo():
    try:
        import libsumo
    except ImportError as exc:  # pragma: no cover - libsumo is a core dependency
        raise SumoError(f"libsumo cannot be imported ({exc}); reinstall with: pip install -e .") from None
    return libsumo


def sumo_binary() -> str:
    import sumo

    return os.path.join(sumo.SUMO_HOME, "bin", "sumo")


@dataclass(frozen=True)
class TrafficStatus:
    """Why the target is no longer available, if it is not ('running' while it is)."""

    state: str  # running | target_arrived | target_teleported | target_vanished
    time_s: float


class Traffic:
    """Owns the SUMO simulation: start, step, mirror the ego, read the world, close (idempotent)."""

    def __init__(self, scenario: Scenario, net_path: Path, log_path: Path,
                 route_graph: Optional[RouteGraph] = None):
        """`route_graph`: where random routes may go and what they pass (default: computed here from
        the file; the episode passes the road map's, parsed once already)."""
        self.scenario = scenario
        self.net_path = Path(net_path)
        self.log_path = Path(log_path)
        self.rng = np.random.default_rng([scenario.seed, 1])
        self._graph = route_graph
        self._ts = None
        self._route: list[str] = []
        self._random_route = scenario.target.route == "random"
        self._brake_phase: dict[int, tuple[str, float]] = {}
        self._traffic_arrivals: list[float] = []
        self._traffic_counter = 0
        self._colors: dict[str, tuple[int, int, int]] = {}
        self._passenger_edges: list[str] = []
        self._edge_length: dict[str, float] = {}
        self._tls_ids: tuple[str, ...] = ()
        self._forced_tls: dict[str, tuple[str, Optional[float]]] = {}  # tls -> (program, release time)
        self.status = TrafficStatus("running", 0.0)
        self._t0 = 0.0
        self.teleports = 0

    # ------------------------------------------------------------------ lifecycle
    def __enter__(self) -> "Traffic":
        self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def start(self) -> None:
        global _live_instance
        if _live_instance is not None:
            raise SumoError("a SUMO simulation is already running in this process (libsumo allows one)")
        ts = _libsumo()
        s = self.scenario
        self.log_path.parent.mkdir(parents=True, exist_ok=True)
        # Collisions are judged by cosim's own oriented boxes: SUMO's lane-based gaps misjudge the
        # ego, which moveToXY maps onto lanes, and would log collisions that did not happen.
        args = [sumo_binary(), "-n", str(self.net_path), "--seed", str(s.seed), "--step-length", str(s.step_s),
                "--log", str(self.log_path), "--no-step-log", "true", "--duration-log.disable", "true",
                "--collision.action", "none", "--begin", "0", "--device.rerouting.probability", "0"]
        self._open_stderr_log()
        try:
            with self._quiet():
                ts.start(args)
        except Exception as exc:
            self._close_stderr_log()
            raise SumoError(f"{self.net_path}: SUMO failed to start ({exc}); see {self.log_path}") from None
        self._ts = ts
        _live_instance = self
        try:
            with self._quiet():
                self._setup()
        except BaseException:
            self.close()
            raise

    def close(self) -> None:
        global _live_instance
        if self._ts is not None:
            try:
                with self._quiet():
                    self._ts.close()
            except Exception:
                pass
            self._ts = None
        self._close_stderr_log()
        if _live_instance is self:
            _live_instance = None

    # SUMO's C++ warnings bypass --log's console switch: fd 2 goes to a log file, but only while
    # libsumo runs, so that the caller's own errors (a notebook, a Gymnasium agent) stay visible.
    def _open_stderr_log(self) -> None:
        self._log_fd = os.open(self.log_path.with_name(self.log_path.stem + ".stderr.log"),
                               os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
        self._saved_stderr = os.dup(2)

    def _close_stderr_log(self) -> None:
        for name in ("_log_fd", "_saved_stderr"):
            fd = getattr(self, name, None)
            if fd is not None:
                os.close(fd)
                setattr(self, name, None)

    @contextmanager
    def _quiet(self):
        if getattr(self, "_log_fd", None) is None:
            yield
            return
        sys.stderr.flush()
        os.dup2(self._log_fd, 2)
        try:
            yield
        finally:
            sys.stderr.flush()
            os.dup2(self._saved_stderr, 2)

    # ------------------------------------------------------------------ set-up
    def _setup(self) -> None:
        ts, s = self._ts, self.scenario
        for edge in ts.edge.getIDList():
            if edge.startswith(":"):
                continue
            lanes = [f"{edge}_{i}" for i in range(ts.edge.getLaneNumber(edge))]
            if any(self._lane_allows_passenger(l) for l in lanes):
                self._passenger_edges.append(edge)
                self._edge_length[edge] = ts.lane.getLength(lanes[0])
        self._passenger_edges.sort()
        if not self._passenger_edges:
            raise RouteError(f"{self.net_path}: network has no edge that passenger cars may use")
        # Random routes stay in the largest strongly connected part, so that they can always go on
        # (real OSM networks have one-way stubs and islands); where that part holds no cycle (one-way
        # networks) they use every drivable edge and end at the border.
        if self._graph is None:
            self._graph = route_graph(self.net_path)
        if self._graph.random_edges:
            self._passenger_edges = [e for e in self._passenger_edges if e in self._graph.random_edges]
        self._roundabout_exits = [e for e in self._passenger_edges if e in self._graph.roundabout_exits]
        self._tls_ids = tuple(sorted(ts.trafficlight.getIDList()))

        t = s.target
        ts.vehicletype.copy("DEFAULT_VEHTYPE", "cosim_target")
        for fn, val in ((ts.vehicletype.setLength, t.length_m), (ts.vehicletype.setWidth, t.width_m),
                        (ts.vehicletype.setAccel, t.max_accel_mps2), (ts.vehicletype.setDecel, min(4.5, t.max_decel_mps2)),
                        (ts.vehicletype.setEmergencyDecel, t.max_decel_mps2), (ts.vehicletype.setSpeedFactor, t.speed_factor),
                        (ts.vehicletype.setMinGap, 2.5)):
            fn("cosim_target", val)
        ts.vehicletype.setSpeedDeviation("cosim_target", 0.0)
        ts.vehicletype.copy("DEFAULT_VEHTYPE", "cosim_ego")
        ts.vehicletype.setLength("cosim_ego", s.ego.length_m)
        ts.vehicletype.setWidth("cosim_ego", s.ego.width_m)
        ts.vehicletype.copy("DEFAULT_VEHTYPE", "cosim_traffic")
        ts.vehicletype.setSpeedFactor("cosim_traffic", s.traffic.speed_factor)

        start_edge_min = 1.0 + s.ego.length_m + s.ego.initial_gap_m + t.length_m + 5.0
        self._route = self._initial_route(start_edge_min)
        ts.route.add("target_route", self._route)
        depart_pos = start_edge_min - 5.0
        lane_index = self._start_lane_index(self._route[0])
        ts.vehicle.add(TARGET_ID, "target_route", typeID="cosim_target", depart="now", departLane=str(lane_index),
                       departPos=f"{depart_pos:.3f}", departSpeed="0")
        ts.vehicle.setColor(TARGET_ID, (*TARGET_COLOR, 255))
        ego_center_s = 1.0 + s.ego.length_m / 2.0
        x0, y0 = ts.simulation.convert2D(self._route[0], ego_center_s, lane_index)
        x1, y1 = ts.simulation.convert2D(self._route[0], ego_center_s + 1.0, lane_index)
        self.ego_start = EgoState(x=x0, y=y0, yaw=math.atan2(y1 - y0, x1 - x0), v=0.0)
        ts.route.add("ego_route", [self._route[0]])
        ts.vehicle.add(EGO_ID, "ego_route", typeID="cosim_ego", depart="now", departLane=str(lane_index),
                       departPos=f"{ego_center_s + s.ego.length_m / 2.0:.3f}", departSpeed="0")
        ts.vehicle.setColor(EGO_ID, (*EGO_COLOR, 255))
        ts.vehicle.setSpeedMode(EGO_ID, 0)
        self._colors[TARGET_ID] = TARGET_COLOR
        self._colors[EGO_ID] = EGO_COLOR
        self._plan_background_traffic()
        self._brake_phase = {i: ("pending", 0.0) for i in range(len(t.brakes))}
        ts.simulationStep()
        self._t0 = ts.simulation.getTime()
        if TARGET_ID not in ts.vehicle.getIDList():
            raise RouteError(f"target.route: SUMO could not insert the target on edge {self._route[0]!r}; see {self.log_path}")

    def _start_lane_index(self, edge: str) -> int:
        """The rightmost lane of the start edge that passenger cars may use (not a bus or bike lane)."""
        for i in range(self._ts.edge.getLaneNumber(edge)):
            if self._lane_allows_passenger(f"{edge}_{i}"):
                return i
        raise RouteError(f"target.route[0]: edge {edge!r} has no lane that passenger cars may use")

    def _lane_allows_passenger(self, lane: str) -> bool:
        ts = self._ts
        allowed = ts.lane.getAllowed(lane)
        disallowed = ts.lane.getDisallowed(lane)
        return ("passenger" in allowed) or (not allowed and "passenger" not in disallowed)

    def _find_route(self, a: str, b: str):
        try:
            r = self._ts.simulation.findRoute(a, b, vType="cosim_target")
        except self._ts.TraCIException:
            return None
        return r if r.edges else None

    def _initial_route(self, start_edge_min_m: float) -> list[str]:
        t = self.scenario.target
        if not self._random_route:
            known = set(self._ts.edge.getIDList())
            for i, e in enumerate(t.route):
                if e not in known:
                    raise RouteError(f"target.route[{i}]: edge {e!r} is not in network {self.net_path.name}")
            if self._edge_length.get(t.route[0], 0.0) < start_edge_min_m:
                raise RouteError(f"target.route[0]: edge {t.route[0]!r} is {self._edge_length.get(t.route[0], 0):.1f} m long; "
                                 f"the ego and target need {start_edge_min_m:.1f} m (shorten ego.initial_gap_m or start elsewhere)")
            route = [t.route[0]]
            for i in range(1, len(t.route)):
                leg = self._find_route(route[-1], t.route[i])
                if leg is None:
                    raise RouteError(f"target.route[{i}]: edge {t.route[i]!r} cannot be reached from {route[-1]!r}")
                route.extend(leg.edges[1:])
            return route
        candidates = [e for e in self._passenger_edges if self._edge_length[e] >= start_edge_min_m]
        if not candidates:
            raise RouteError(f"{self.net_path.name}: no edge is long enough ({start_edge_min_m:.0f} m) to start the ego and target")
        order = self.rng.permutation(len(candidates))
        fallback: list[str] = []
        routes: list[list[str]] = []
        wanted = 1 if t.route_preference == "none" else t.route_candidates
        for idx in order[:50]:
            start = candidates[idx]
            leg = self._random_leg(start)
            if leg and (self._graph.cyclic or self._leg_length(leg) >= t.min_route_m):
                routes.append([start] + leg)
                if len(routes) >= wanted:
                    break
            elif leg and self._leg_length(leg) > self._leg_length(fallback[1:]):
                fallback = [start] + leg  # where routes end at the border: the longest found
        if routes:  # the start counts too: a route that starts next to a roundabout scores higher
            return max(routes, key=self._leg_score) if len(routes) > 1 else routes[0]
        if fallback:
            return fallback
        raise RouteError(f"{self.net_path.name}: found no drivable route for the target from "
                         f"{min(50, len(candidates))} start edges")

    def _leg_length(self, edges) -> float:
        return float(sum(self._edge_length.get(e, 0.0) for e in edges))

    def _random_leg(self, from_edge: str) -> list[str]:
        """Edges after from_edge toward a random destination at least target.min_route_m away: with
        route_preference "none" the first such, otherwise the best of target.route_candidates by
        roundabouts entered, then intersections per km (see TargetConfig). Shorter only where no
        destination is that far (the longest found)."""
        t = self.scenario.target
        edges = self._passenger_edges
        # Every other destination is drawn among the edges leaving roundabouts, so that some
        # candidates pass through one even where few random destinations lie beyond a ring.
        exits = self._roundabout_exits if t.route_preference == "roundabouts" else []
        best: list[str] = []
        legs: list[list[str]] = []
        wanted = 1 if t.route_preference == "none" else t.route_candidates
        for attempt in range(_DESTINATION_TRIES * wanted):
            pool = exits if exits and attempt % 2 == 0 else edges
            dest = pool[int(self.rng.integers(len(pool)))]
            if dest == from_edge:
                continue
            r = self._find_route(from_edge, dest)
            if r is None:
                continue
            if r.length >= t.min_route_m:
                legs.append(list(r.edges[1:]))
                if len(legs) >= wanted:
                    break
            elif len(r.edges) > len(best) + 1:
                best = list(r.edges[1:])
        if not legs:
            return best
        if t.route_preference == "none":
            return legs[0]
        return max(legs, key=lambda leg: self._leg_score([from_edge] + leg))  # first of equals: deterministic

    def _leg_score(self, edges: list[str]) -> tuple:
        """Higher is preferred: roundabouts entered, then intersections crossed, per km (rounded, so
        that float noise breaks no ties). `edges` starts with the edge the leg leaves from."""
        km = max(self._leg_length(edges), 1.0) / 1000.0
        junctions = round(self._graph.junctions_crossed(edges) / km, 6)
        if self.scenario.target.route_preference == "roundabouts":
            return (round(self._graph.roundabouts_entered(edges) / km, 6), junctions)
        return (junctions,)

    def _plan_background_traffic(self) -> None:
        s = self.scenario
        rate = s.traffic.vehicles_per_hour / 3600.0
        if rate <= 0:
            return
        t, arrivals = 0.0, []
        while True:
            t += float(self.rng.exponential(1.0 / rate))
            if t >= s.duration_s:
                break
            arrivals.append(t)
        self._traffic_arrivals = arrivals[::-1]  # pop from the end
        # Vehicles already on the road at t = 0: the steady-state count for ~60 s trips.
        for _ in range(int(round(rate * 60.0))):
            self._add_background_vehicle(depart_pos="random")

    def _add_background_vehicle(self, depart_pos: str = "base") -> None:
        ts = self._ts
        edges = self._passenger_edges
        for _ in range(10):
            a = edges[int(self.rng.integers(len(edges)))]
            b = edges[int(self.rng.integers(len(edges)))]
            r = self._find_route(a, b) if a != b else None
            if r is None or r.length < 100.0:
                continue
            vid = f"bg{self._traffic_counter}"
            self._traffic_counter += 1
            ts.route.add(f"{vid}_route", list(r.edges))
            ts.vehicle.add(vid, f"{vid}_route", typeID="cosim_traffic", depart="now", departLane="best",
                           departPos=depart_pos, departSpeed="max")
            color = tuple(int(c) for c in self.rng.integers(40, 230, size=3))
            ts.vehicle.setColor(vid, (*color, 255))
            self._colors[vid] = color
            return

    # ------------------------------------------------------------------ per step
    @property
    def time_s(self) -> float:
        """Episode time: 0 at frame 0 (SUMO has already made the insertion step by then)."""
        return self._ts.simulation.getTime() - self._t0

    def mirror_ego(self, ego: EgoState) -> None:
        """Place our ego into SUMO (front bumper reference) so that traffic sees and reacts to it."""
        with self._quiet():
            self._mirror_ego(ego)

    def _mirror_ego(self, ego: EgoState) -> None:
        ts = self._ts
        half = self.scenario.ego.length_m / 2.0
        fx, fy = ego.x + half * math.cos(ego.yaw), ego.y + half * math.sin(ego.yaw)
        try:
            ts.vehicle.moveToXY(EGO_ID, "", -1, fx, fy, yaw_to_sumo_angle(ego.yaw), keepRoute=2)
        except ts.TraCIException:
            pass  # off the network: SUMO cannot place it; our own geometry still tracks it

    def step(self) -> None:
        """One SUMO step (background arrivals, scripted brakes, route extension, forced greens first)."""
        with self._quiet():
            self._step()

    def _step(self) -> None:
        ts = self._ts
        now = self.time_s
        while self._traffic_arrivals and self._traffic_arrivals[-1] <= now:
            self._traffic_arrivals.pop()
            self._add_background_vehicle()
        if self.status.state == "running" and TARGET_ID not in ts.vehicle.getIDList():
            self.status = TrafficStatus("target_vanished", now)
        if self.status.state == "running":
            self._apply_brakes(now)
            self._extend_route()
            if not self.scenario.target.obey_red_lights:
                self._force_green_for_target(now)
        try:
            ts.simulationStep()
        except ts.FatalTraCIError as exc:
            raise SumoError(f"SUMO stopped: {exc}; see {self.log_path}") from None
        if self.status.state == "running":
            teleported = TARGET_ID in ts.simulation.getStartingTeleportIDList()
            if teleported:
                self.status = TrafficStatus("target_teleported", self.time_s)
            elif TARGET_ID in ts.simulation.getArrivedIDList():
                self.status = TrafficStatus("target_arrived", self.time_s)
            elif TARGET_ID not in ts.vehicle.getIDList():
                self.status = TrafficStatus("target_vanished", self.time_s)
        self.teleports += ts.simulation.getStartingTeleportNumber()

    def _extend_route(self) -> None:
        if not self._random_route:
            return
        ts = self._ts
        idx = ts.vehicle.getRouteIndex(TARGET_ID)
        route = ts.vehicle.getRoute(TARGET_ID)
        if idx < 0 or len(route) - idx > EXTEND_WHEN_EDGES_LEFT:
            return
        leg = self._random_leg(route[-1])
        if leg:
            try:
                ts.vehicle.setRoute(TARGET_ID, list(route[idx:]) + leg)
            except ts.TraCIException:
                pass

    def _force_green_for_target(self, now: float) -> None:
        """As the released evaluation does: the light ahead of the target turns green for its approach
        (and red for every other approach) until the target, and the ego behind it, have passed."""
        ts = self._ts
        ahead = {}
        for tls_id, link_index, distance, _state in ts.vehicle.getNextTLS(TARGET_ID):
            if distance <= FORCE_GREEN_WITHIN_M:
                ahead[tls_id] = link_index
        for tls_id, (program, release_at) in list(self._forced_tls.items()):
            if tls_id in ahead:
                continue
            if release_at is None:  # the target just passed: hold green for the ego following it
                self._forced_tls[tls_id] = (program, now + FORCE_GREEN_HOLD_S)
            elif now >= release_at:
                ts.trafficlight.setProgram(tls_id, program)
                del self._forced_tls[tls_id]
        for tls_id, link_index in ahead.items():
            links = ts.trafficlight.getControlledLinks(tls_id)
            approach = links[link_index][0][0].rsplit("_", 1)[0] if links[link_index] else None
            state = "".join("G" if lk and lk[0][0].rsplit("_", 1)[0] == approach else "r" for lk in links)
            program = self._forced_tls.get(tls_id, (ts.trafficlight.getProgram(tls_id), None))[0]
            self._forced_tls[tls_id] = (program, None)
            if ts.trafficlight.getRedYellowGreenState(tls_id) != state:
                ts.trafficlight.setRedYellowGreenState(tls_id, state)

    def _apply_brakes(self, now: float) -> None:
        """Scripted sudden brakes: decelerate at decel_mps2 to a stop, hold, then resume SUMO's driving."""
        ts, s = self._ts, self.scenario
        normal_mode = 31
        for i, brake in enumerate(s.target.brakes):
            phase, until = self._brake_phase[i]
            if phase == "pending" and now >= brake.at_s:
                phase = "braking"
                ts.vehicle.setSpeedMode(TARGET_ID, normal_mode & ~4)  # allow more than the vType's decel
            if phase == "braking":
                v_next = max(0.0, ts.vehicle.getSpeed(TARGET_ID) - brake.decel_mps2 * s.step_s)
                ts.vehicle.setSpeed(TARGET_ID, v_next)
                if v_next == 0.0:
                    phase, until = "holding", now + brake.hold_s
            elif phase == "holding" and now >= until:
                ts.vehicle.setSpeed(TARGET_ID, -1)
                ts.vehicle.setSpeedMode(TARGET_ID, normal_mode)
                phase = "done"
            self._brake_phase[i] = (phase, until)

    # ------------------------------------------------------------------ reading the world
    def _vehicle_state(self, vid: str, role: str) -> VehicleState:
        ts = self._ts
        fx, fy = ts.vehicle.getPosition(vid)
        yaw = sumo_angle_to_yaw(ts.vehicle.getAngle(vid))
        length = ts.vehicle.getLength(vid)
        return VehicleState(
            id=vid, x=fx - length / 2.0 * math.cos(yaw), y=fy - length / 2.0 * math.sin(yaw), yaw=yaw,
            v=ts.vehicle.getSpeed(vid), length_m=length, width_m=ts.vehicle.getWidth(vid),
            height_m=ts.vehicle.getHeight(vid), role=role, accel_mps2=ts.vehicle.getAcceleration(vid),
            lane_id=ts.vehicle.getLaneID(vid), color=self._colors.get(vid, (160, 160, 160)),
            braking=bool(ts.vehicle.getSignals(vid) & 8))

    def target_route_ahead(self) -> tuple[str, ...]:
        """The target's remaining route edges, its current edge first; () once it is gone."""
        ts = self._ts
        if ts is None:
            return ()
        try:
            route, index = ts.vehicle.getRoute(TARGET_ID), ts.vehicle.getRouteIndex(TARGET_ID)
        except ts.TraCIException:
            return ()
        return tuple(route[max(0, index):])

    def target_state(self) -> Optional[VehicleState]:
        if self.status.state != "running":
            return None
        return self._vehicle_state(TARGET_ID, "target")

    def others(self) -> tuple[VehicleState, ...]:
        ids = [v for v in self._ts.vehicle.getIDList() if v not in (TARGET_ID, EGO_ID)]
        return tuple(self._vehicle_state(v, "traffic") for v in ids)

    def tls_states(self) -> dict[str, str]:
        tl = self._ts.trafficlight
        return {t: tl.getRedYellowGreenState(t) for t in self._tls_ids}

    def snapshot(self, frame: int, ego: EgoState, with_others: bool = True) -> WorldSnapshot:
        s = self.scenario
        ego_vs = VehicleState(id=EGO_ID, x=ego.x, y=ego.y, yaw=ego.yaw, v=ego.v, length_m=s.ego.length_m,
                              width_m=s.ego.width_m, role="ego", color=EGO_COLOR)
        return WorldSnapshot(frame=frame, time_s=frame * s.step_s, ego=ego_vs, target=self.target_state(),
                             others=self.others() if with_others else (), tls_states=self.tls_states())

    def remove_ego(self) -> None:
        try:
            self._ts.vehicle.remove(EGO_ID)
        except self._ts.TraCIException:
            pass
