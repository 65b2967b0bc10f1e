"""Per-frame infraction detection for one vehicle (the ego, or the target for relative counts).

`InfractionMonitor(roadmap).update(frame, subject, others, tls_states)` returns what happened this
frame and accumulates `.counts` and `.events`; `others` may include the subject (skipped by id). Semantics (all rising-edge, so a state that lasts
many frames is counted once):

- collisions_vehicle: the subject's footprint overlaps another vehicle's (separating-axis test).
  Counted once per other actor id for the whole run, as in the released code.
- offroad: a wheel leaves the drivable area (passenger lanes, internal lanes and junction
  polygons) grown by `offroad_tolerance_m`. Wheels, not the body's corners: in a tight turn the
  overhang of a car that SUMO itself drives sweeps past the junction outline. One count per
  excursion; an excursion ends after `offroad_rearm_frames` frames back on the road.
- collisions_static: the footprint *centre* is more than `static_depth_m` outside the drivable
  area, i.e. the car has gone through the kerb into the static world (there is no 3-D world to
  collide with). One count per excursion, counted independently of offroad (an excursion that
  goes that deep increments both).
- lane_invasions: the footprint starts touching a marking line (divider, road edge or centre
  line). Markings that continue each other across a small node gap (`RoadMap.marking_continuity`)
  form one chain, and the rising edge is per chain, so riding along a line counts once. Ignored,
  to keep the metric free of geometric noise:
  * contacts with only the first `divider_exit_grace_m` of a lane divider that starts at a junction
    exit (cars coming out of a turn onto a multi-lane edge clip the divider tip);
  * markings crossed at more than `marking_max_angle_deg` to the subject's heading (broadside is
    not a lane change; a car leaving the road that way is counted as offroad);
  * markings of a road the subject's road passes over or under without a junction (SUMO networks
    are flat, so bridges overlap in x/y; `RoadMap.grade_separated` and `RoadMap.road_at`).
- lane_invasion_ticks: the released code's counting, one per frame in which the footprint touches
  any marking (after the same filters); riding along a line for 2 s counts 20.
- red_lights: the footprint centre crosses the stop line of a signalised incoming lane, moving
  along it (within 60 degrees), into one of that lane's junction paths, while the link taken is
  red ('r'/'R'). The link is the one whose internal lanes the subject is on (its `lane_id`, else
  the internal lanes containing its centre); if several are still possible and disagree, the
  decision waits (with the states of the crossing frame) until the position singles one out, and
  is dropped if it never does. A signal whose state is unknown is never red. Counted per crossing.

A subject starting the run off-road or overlapping someone counts on the first frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping, Optional, Sequence

from .errors import FieldError
from .roadmap import RoadMap, box_polygon, tangent_cos
from .world import VehicleState

RED_STATES = frozenset("rR")


@dataclass(frozen=True)
class InfractionSettings:
    offroad_tolerance_m: float = 0.3
    static_depth_m: float = 1.0
    divider_exit_grace_m: float = 2.0
    marking_chain_gap_m: float = 4.0
    marking_max_angle_deg: float = 60.0
    marking_roles: tuple[str, ...] = ("lane_divider", "road_edge", "centre_line")
    # An off-road excursion ends only after this many frames back on the road, so that a wheel
    # flickering over the edge is one excursion, not several.
    offroad_rearm_frames: int = 10

    def __post_init__(self):
        if not isinstance(self.offroad_rearm_frames, int) or self.offroad_rearm_frames < 1:
            raise FieldError("offroad_rearm_frames", f"must be an integer >= 1, got {self.offroad_rearm_frames!r}")
        for name in ("offroad_tolerance_m", "static_depth_m", "divider_exit_grace_m", "marking_chain_gap_m",
                     "marking_max_angle_deg"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0.0):
                raise FieldError(name, f"must be a finite number >= 0, got {value!r}")
        if self.marking_max_angle_deg > 90.0:
            raise FieldError("marking_max_angle_deg", f"must be <= 90 (90 disables the filter), got {self.marking_max_angle_deg}")
        unknown = set(self.marking_roles) - {"lane_divider", "road_edge", "centre_line"}
        if unknown:
            raise FieldError("marking_roles", f"unknown roles {sorted(unknown)}")


@dataclass(frozen=True)
class InfractionCounts:
    collisions_vehicle: int = 0
    collisions_static: int = 0
    offroad: int = 0
    red_lights: int = 0
    lane_invasions: int = 0
    lane_invasion_ticks: int = 0  # frames touching a marking (the released counting)

    @property
    def collisions(self) -> int:
        return self.collisions_vehicle + self.collisions_static

    def minus(self, other: "InfractionCounts") -> "InfractionCounts":
        """Relative counts (self - other), floored at 0 per kind, as the released metric does."""
        return InfractionCounts(**{k: max(0, getattr(self, k) - getattr(other, k)) for k in _COUNT_FIELDS})

    def plus(self, events: "InfractionEvents") -> "InfractionCounts":
        return InfractionCounts(
            collisions_vehicle=self.collisions_vehicle + len(events.collided_with),
            collisions_static=self.collisions_static + int(events.collision_static),
            offroad=self.offroad + int(events.went_offroad),
            red_lights=self.red_lights + len(events.red_lights),
            lane_invasions=self.lane_invasions + len(events.lane_invasions),
            lane_invasion_ticks=self.lane_invasion_ticks + int(bool(events.touching_markings)),
        )


_COUNT_FIELDS = ("collisions_vehicle", "collisions_static", "offroad", "red_lights", "lane_invasions",
                 "lane_invasion_ticks")


@dataclass(frozen=True)
class InfractionEvents:
    """What started this frame, plus the current contact state."""

    frame: int
    collided_with: tuple[str, ...] = ()  # new actor ids this frame
    collision_static: bool = False
    went_offroad: bool = False
    red_lights: tuple[str, ...] = ()  # incoming lane ids whose red stop line was crossed
    lane_invasions: tuple[str, ...] = ()  # marking ids newly touched (one per chain)
    on_road: bool = True
    touching_markings: frozenset = frozenset()

    @property
    def any(self) -> bool:
        return bool(self.collided_with or self.collision_static or self.went_offroad
                    or self.red_lights or self.lane_invasions)


@dataclass(frozen=True)
class InfractionEvent:
    frame: int
    kind: str  # "collision_vehicle" | "collision_static" | "offroad" | "red_light" | "lane_invasion"
    detail: str


@dataclass
class _PendingRedLight:
    lane_id: str
    red_by_link: dict  # candidate link (its via lane id, else to-lane id) -> was red at the crossing
    lanes_of_link: dict  # same keys -> internal lanes the link drives through
    has_internal_lanes: bool = True


class InfractionMonitor:
    """Tracks one subject vehicle; role-agnostic (use one monitor for the ego, one for the target)."""

    def __init__(self, roadmap: RoadMap, settings: Optional[InfractionSettings] = None):
        self.roadmap = roadmap
        self.settings = settings or InfractionSettings()
        self.counts = InfractionCounts()
        self.events: list[InfractionEvent] = []
        self._collided: set[str] = set()
        self._was_offroad = False
        self._on_road_frames = 0
        self._was_deep_offroad = False
        self._prev_chains: set[int] = set()
        self._prev_xy: Optional[tuple[float, float]] = None
        self._pending: Optional[_PendingRedLight] = None
        self._continuity = roadmap.marking_continuity(self.settings.marking_chain_gap_m)
        self._roles = frozenset(self.settings.marking_roles)
        self._grace_lines: dict[int, object] = {}
        self._cos_max_angle = math.cos(math.radians(self.settings.marking_max_angle_deg))
        roadmap.drivable_buffered(self.settings.offroad_tolerance_m)  # build caches up front
        roadmap.drivable_buffered(self.settings.static_depth_m)

    # ------------------------------------------------------------------ main entry
    def update(self, frame: int, subject: VehicleState, others: Sequence[VehicleState] = (),
               tls_states: Optional[Mapping[str, str]] = None) -> InfractionEvents:
        import shapely

        s = self.settings
        rm = self.roadmap
        footprint = box_polygon(subject.box())

        collided = tuple(self._new_collisions(subject, others))

        off = not bool(shapely.contains(rm.drivable_buffered(s.offroad_tolerance_m), _wheel_points(subject)))
        went_offroad = off and not self._was_offroad
        self._on_road_frames = 0 if off else self._on_road_frames + 1
        self._was_offroad = off or (self._was_offroad and self._on_road_frames < s.offroad_rearm_frames)

        centre = shapely.Point(subject.x, subject.y)
        deep = not bool(shapely.contains(rm.drivable_buffered(s.static_depth_m), centre))
        static_hit = deep and not self._was_deep_offroad
        self._was_deep_offroad = deep

        touching_ids, invasions = self._lane_invasions(footprint, subject)
        red = tuple(self._red_lights(subject, tls_states or {}))
        self._prev_xy = (subject.x, subject.y)

        ev = InfractionEvents(frame=frame, collided_with=collided, collision_static=static_hit,
                              went_offroad=went_offroad, red_lights=red, lane_invasions=invasions,
                              on_road=not off, touching_markings=frozenset(touching_ids))
        if ev.any or ev.touching_markings:
            self.counts = self.counts.plus(ev)
        if ev.any:
            self._log(ev)
        return ev

    def reset(self) -> None:
        self.__init__(self.roadmap, self.settings)

    # ------------------------------------------------------------------ parts
    def _new_collisions(self, subject: VehicleState, others: Sequence[VehicleState]):
        box = subject.box()
        reach = 0.5 * math.hypot(subject.length_m, subject.width_m)
        for other in others:
            if other.id == subject.id or other.id in self._collided:
                continue
            # cheap circle rejection before the separating-axis test
            if math.hypot(other.x - subject.x, other.y - subject.y) > reach + 0.5 * math.hypot(other.length_m, other.width_m):
                continue
            if box.overlaps(other.box()):
                self._collided.add(other.id)
                yield other.id

    def _lane_invasions(self, footprint, subject: VehicleState) -> tuple[list[str], tuple[str, ...]]:
        import shapely

        rm = self.roadmap
        centre = None
        subject_road: Optional[set[str]] = None
        chain_of = self._continuity.chain_of
        touching: list[str] = []
        chains: dict[int, str] = {}
        for i in rm.markings_touching_geometry(footprint):
            m = rm.markings[i]
            if m.role not in self._roles:
                continue
            if m.role == "lane_divider" and self.settings.divider_exit_grace_m > 0.0:
                trimmed = self._graced_line(i)
                if trimmed is None or not trimmed.intersects(footprint):
                    continue
            if self.settings.marking_max_angle_deg < 90.0:
                centre = centre or shapely.Point(subject.x, subject.y)
                if abs(tangent_cos(rm.marking_line(i), centre, subject.yaw)) < self._cos_max_angle:
                    continue  # crossing it broadside is not a lane change
            foreign = rm.grade_separated.get(m.id)
            if foreign:
                if subject_road is None:
                    subject_road = rm.road_at(subject.x, subject.y, subject.yaw)
                if subject_road and subject_road <= foreign:
                    continue  # the subject drives a road passing over/under this marking's road
            touching.append(m.id)
            chains.setdefault(chain_of[m.id], m.id)
        new = tuple(mid for chain, mid in sorted(chains.items()) if chain not in self._prev_chains)
        self._prev_chains = set(chains)
        return touching, new

    def _graced_line(self, index: int):
        """The divider minus its first `divider_exit_grace_m` if it starts at a junction exit."""
        if index in self._grace_lines:
            return self._grace_lines[index]
        from shapely.ops import substring

        line = self.roadmap.marking_line(index)
        m = self.roadmap.markings[index]
        grace = self.settings.divider_exit_grace_m
        if m.id in self._continuity.linked_start:
            trimmed = line  # continues another divider: not a junction exit
        elif line.length <= grace:
            trimmed = None
        else:
            trimmed = substring(line, grace, line.length)
        self._grace_lines[index] = trimmed
        return trimmed

    def _red_lights(self, subject: VehicleState, tls_states: Mapping[str, str]):
        rm = self.roadmap
        if self._pending is not None:
            pending = self._pending
            verdict = self._resolve(pending, subject)
            if verdict is not None:
                self._pending = None
                if verdict:
                    yield pending.lane_id
        if self._prev_xy is None:
            return
        x0, y0 = self._prev_xy
        for lane_id in rm.stop_lines_crossed(x0, y0, subject.x, subject.y):
            red_by_link: dict[str, bool] = {}
            lanes_of_link: dict[str, frozenset] = {}
            for link in rm.tls_links.get(lane_id, []):
                key = link.via_lane_id or link.to_lane_id
                red_by_link[key] = red_by_link.get(key, True) and _is_red(tls_states, link.tls_id, link.link_index)
                lanes_of_link[key] = frozenset(link.via_chain or (key,))
            if not red_by_link:
                continue
            pending = _PendingRedLight(lane_id, red_by_link, lanes_of_link,
                                       has_internal_lanes=any(l.via_lane_id for l in rm.tls_links[lane_id]))
            verdict = self._resolve(pending, subject, at_crossing=True)
            if verdict is None:
                self._pending = pending
            elif verdict:
                yield lane_id

    def _resolve(self, pending: _PendingRedLight, subject: VehicleState, at_crossing: bool = False) -> Optional[bool]:
        """True = red run, False = not, None = still ambiguous."""
        cands = pending.red_by_link
        keys = {k for k in cands if subject.lane_id and subject.lane_id in pending.lanes_of_link[k]}
        if not keys:
            here = self.roadmap.lanes_containing(subject.x, subject.y)
            keys = {k for k in cands if pending.lanes_of_link[k] & here}
        if not keys:
            if at_crossing and not pending.has_internal_lanes:
                keys = set(cands)  # network without internal lanes: all links of the lane
            else:
                # not on any of the lane's junction paths: it did not enter the junction from this
                # lane (e.g. a bridge over it), or it left every candidate while still ambiguous
                return False
        reds = {cands[k] for k in keys}
        if len(reds) == 1:
            return reds.pop()
        pending.red_by_link = {k: cands[k] for k in keys}  # narrow for the next frame
        return None

    def _log(self, ev: InfractionEvents) -> None:
        f = ev.frame
        self.events += [InfractionEvent(f, "collision_vehicle", other) for other in ev.collided_with]
        if ev.collision_static:
            self.events.append(InfractionEvent(f, "collision_static", f"centre > {self.settings.static_depth_m} m off road"))
        if ev.went_offroad:
            self.events.append(InfractionEvent(f, "offroad", "footprint left the drivable area"))
        self.events += [InfractionEvent(f, "red_light", lane) for lane in ev.red_lights]
        for mid in ev.lane_invasions:
            self.events.append(InfractionEvent(f, "lane_invasion", f"{self.roadmap.marking(mid).role} {mid}"))


def _is_red(tls_states: Mapping[str, str], tls_id: str, link_index: int) -> bool:
    state = tls_states.get(tls_id)
    if state is None or not (0 <= link_index < len(state)):
        return False
    return state[link_index] in RED_STATES


# Axles sit this share of the length apart (a 4.7 m car with a 2.9 m wheelbase); tyres this far
# inside the body's sides.
WHEELBASE_FRACTION = 0.62
TYRE_INSET_M = 0.1


def _wheel_points(vehicle: VehicleState):
    import shapely

    c, s = math.cos(vehicle.yaw), math.sin(vehicle.yaw)
    half_base = WHEELBASE_FRACTION * vehicle.length_m / 2.0
    half_track = vehicle.width_m / 2.0 - TYRE_INSET_M
    return shapely.MultiPoint([(vehicle.x + c * lon - s * lat, vehicle.y + s * lon + c * lat)
                               for lon in (half_base, -half_base) for lat in (half_track, -half_track)])
