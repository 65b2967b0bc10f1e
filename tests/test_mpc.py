"""LTV-MPC: closed loops against analytic targets, with the real cvxpy + Clarabel."""

from __future__ import annotations

import dataclasses
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cosim.controllers.config import MPCConfig
from cosim.controllers.mpc import MPCController, MPCResult
from cosim.ego import BicycleModel, Control, EgoState, PaperModel
from cosim.errors import FieldError
from cosim.geometry import wrap_angle
from cosim.world import Observation, VehicleState

TARGET_LENGTH_M = 4.7
DT = 0.1
# The paper's formulation (Sec. III-A): its reference point, and a clearance that assumes the target
# stops the way the ego does, so that steady following sits at d_safe. The analytic oracles below
# (d_safe, the cost's dead zone) are for it; the defaults (trail reference, target braking at
# 4.5 m/s^2) have their own tests further down.
PAPER = MPCConfig(reference="paper", target_brake_mps2=0.0)


def target_state(x, y, yaw, v, accel=0.0) -> VehicleState:
    return VehicleState("target", float(x), float(y), float(yaw), float(v), TARGET_LENGTH_M, 1.9,
                        role="target", accel_mps2=accel)


def run_straight(model, config=MPCConfig(), heading=0.7, speed=7.0, gap0=15.0, duration_s=30.0, step_s=DT,
                 brake_at_s=None, decel=8.0, tell_accel=False):
    """Target on a straight line through the origin along `heading`, braking at `brake_at_s` if set.

    Rows per step: centre distance, ego speed, target speed, throttle, steer, ego's lateral offset
    from the target's line, ego yaw, fallback.
    """
    ctl = MPCController(model, config, step_s)
    c, s = math.cos(heading), math.sin(heading)
    ego = EgoState(-gap0 * c, -gap0 * s, heading, speed)
    along, v_t = 0.0, speed
    rows = []
    for i in range(int(round(duration_s / step_s))):
        braking = brake_at_s is not None and i * step_s >= brake_at_s and v_t > 0
        target = target_state(along * c, along * s, heading, v_t, -decel if (braking and tell_accel) else 0.0)
        result = ctl.solve(ego, target)
        ego = model.step(ego, result.control, step_s)
        if braking:
            v_t = max(0.0, v_t - decel * step_s)
        along += v_t * step_s
        dx, dy = along * c - ego.x, along * s - ego.y
        rows.append((math.hypot(dx, dy), ego.v, v_t, result.control.throttle, result.control.steer,
                     -s * ego.x + c * ego.y, ego.yaw, result.fallback))
    return ctl, np.array(rows)


def circle_target(t, radius, speed):
    angle = speed / radius * t
    # Reported yaw wrapped to [-pi, pi) as a sensor would: crosses +-pi every lap.
    return target_state(radius * math.cos(angle), radius * math.sin(angle), wrap_angle(angle + math.pi / 2), speed)


def bound_to_bound_flips(steer: np.ndarray, level: float = 0.9) -> int:
    a, b = steer[:-1], steer[1:]
    return int(np.sum((np.abs(a) > level) & (np.abs(b) > level) & (np.sign(a) != np.sign(b))))


def dead_zone_m(config: MPCConfig) -> float:
    """Largest along-track gap error the cost tolerates at steady speed.

    A speed pulse d at step 1 moves positions 2..H by d*dt: the squared position and range terms
    fall by 2 (w_pos + w_range) e dt (H-1) d while w3 |v - v_ref| rises by w3 d. Below this e the
    L1 speed term wins and the ego does not close the gap.
    """
    return config.velocity_weight / (2 * (config.position_weight + config.range_weight) * config.dt_s
                                     * (config.horizon_steps - 1))


# ------------------------------------------------------------------------------------ structure

def test_problem_is_dpp_and_cvxpy_is_imported_lazily():
    code = "import sys, cosim.controllers.mpc; sys.exit('cvxpy' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code], cwd=Path(__file__).resolve().parents[1]).returncode == 0
    for model in (PaperModel(), BicycleModel()):
        assert MPCController(model, MPCConfig(), DT).is_dpp()


def test_result_fields_and_prediction_matches_the_model():
    model = PaperModel()
    ctl = MPCController(model, MPCConfig(), DT)
    ego = EgoState(-9.0, 0.5, 0.1, 6.0)
    for i in range(5):
        solved_from = ego
        result = ctl.solve(ego, target_state(7.0 * DT * i, 0.0, 0.0, 7.0))
        ego = model.step(ego, result.control, DT)
    assert isinstance(result, MPCResult) and result.ok and not result.fallback
    assert result.status == "optimal" and result.qp_solves == 1 and result.iterations > 0
    assert result.controls.shape == (10, 2) and result.predicted_states.shape == (11, 4)
    assert 0 < result.solver_time_s < result.solve_time_s
    assert math.isfinite(result.cost) and ctl.last_result is result and ctl.failures == 0
    # The QP's (linearised) prediction agrees with the nonlinear model under the same controls.
    np.testing.assert_allclose(result.predicted_states[0], solved_from.as_array(), atol=1e-6)
    state = solved_from
    for k in range(10):
        state = model.step(state, Control(*result.controls[k]), DT)
        assert math.hypot(state.x - result.predicted_states[k + 1, 0], state.y - result.predicted_states[k + 1, 1]) < 0.05
        assert abs(state.v - result.predicted_states[k + 1, 3]) < 0.02


@pytest.mark.parametrize("model", [PaperModel(), BicycleModel()], ids=["paper", "bicycle"])
def test_bounds_and_steer_rate_are_respected(model):
    config = MPCConfig()
    ctl = MPCController(model, config, DT)
    rate_step = ctl.steer_rate_per_s * DT
    lo, hi = model.throttle_bounds
    rng = np.random.default_rng(3)
    for _ in range(25):
        ctl.reset()
        ego = EgoState(0.0, 0.0, rng.uniform(-3, 3), rng.uniform(0, 15))
        # Targets anywhere around, including behind and stopped: pushes controls to their bounds.
        angle, dist = rng.uniform(-np.pi, np.pi), rng.uniform(2, 40)
        target = target_state(dist * math.cos(angle), dist * math.sin(angle), rng.uniform(-np.pi, np.pi), rng.uniform(0, 15))
        result = ctl.solve(ego, target)
        assert result.ok
        u = result.controls
        assert np.all(u[:, 0] >= lo - 1e-9) and np.all(u[:, 0] <= hi + 1e-9)
        assert np.all(np.abs(u[:, 1]) <= 1 + 1e-9)
        steps = np.abs(np.diff(np.r_[0.0, u[:, 1]]))  # a fresh controller starts from steer 0
        assert np.all(steps <= rate_step + 1e-6)
    if lo < 0:  # the bicycle brakes for a stopped target just ahead
        ctl.reset()
        result = ctl.solve(EgoState(0, 0, 0, 10.0), target_state(8.0, 0, 0, 0.0))
        assert result.control.throttle < -0.5


def test_config_validation():
    with pytest.raises(FieldError):
        MPCConfig(horizon_steps=0)
    with pytest.raises(FieldError):
        MPCConfig(target_prediction="psychic")
    with pytest.raises(FieldError):
        MPCConfig(clearance_weight=-1.0)
    with pytest.raises(ValueError):
        MPCController(PaperModel(), MPCConfig(), step_s=0.0)


# ----------------------------------------------------------------------------------- closed loops

@pytest.mark.parametrize("model", [PaperModel(), BicycleModel()], ids=["paper", "bicycle"])
def test_straight_target_converges_to_d_safe_and_its_speed(model):
    config = PAPER
    ctl, log = run_straight(model, config, heading=0.7, speed=7.0, gap0=15.0, duration_s=12.0)
    d_safe = model.length_m * (1 + config.safe_distance_gain_per_mps * 7.0)
    final = log[-40:]
    # Approaching from behind, the ego stops closing once inside the cost's dead zone.
    assert np.all(final[:, 0] > d_safe - 0.05)
    assert np.all(final[:, 0] < d_safe + dead_zone_m(config) + 0.05)
    assert np.all(np.abs(final[:, 1] - 7.0) < 0.02)
    assert np.max(np.abs(log[:, 5])) < 0.05  # lateral offset from the target's line
    assert np.max(np.abs(np.diff(log[:, 4]))) < 0.01  # no steering activity on a straight line
    assert ctl.failures == 0


def test_mpc_dt_differs_from_simulation_step():
    config = PAPER
    model = PaperModel()
    _, log = run_straight(model, config, heading=-2.0, speed=5.0, gap0=12.0, duration_s=8.0, step_s=0.05)
    d_safe = model.length_m * (1 + config.safe_distance_gain_per_mps * 5.0)
    assert abs(log[-1, 0] - d_safe) < dead_zone_m(config) + 0.1
    assert abs(log[-1, 1] - 5.0) < 0.05


def test_circular_target_is_followed_without_chattering():
    """Radius 25 m at 7 m/s for 100 s (4.5 laps), target yaw reported wrapped."""
    model = PaperModel()
    radius, speed = 25.0, 7.0
    ctl = MPCController(model, PAPER, DT)
    back = -9.0 / radius
    ego = EgoState(radius * math.cos(back), radius * math.sin(back), back + math.pi / 2, speed)
    distance, radial, steer = [], [], []
    for i in range(1000):
        target = circle_target(i * DT, radius, speed)
        result = ctl.solve(ego, target)
        ego = model.step(ego, result.control, DT)
        after = circle_target((i + 1) * DT, radius, speed)
        distance.append(math.hypot(after.x - ego.x, after.y - ego.y))
        radial.append(math.hypot(ego.x, ego.y) - radius)
        steer.append(result.control.steer)
    distance, radial, steer = map(np.array, (distance, radial, steer))
    assert distance.max() < 30.0 and distance[100:].max() < 10.0
    assert np.mean(np.abs(radial)) < 0.1 and np.max(np.abs(radial)) < 0.5
    assert np.mean(np.abs(np.diff(steer))) < 0.005
    assert bound_to_bound_flips(steer) == 0
    # Steady turn: yaw rate v/R = v * gain * steer / L  =>  steer = L / (R * gain).
    expected = model.p.length_m / (radius * model.p.steer_gain_rad)
    assert abs(np.mean(steer[500:]) - expected) < 0.05 * expected
    assert ctl.failures == 0


@pytest.mark.parametrize("reported", [math.pi - 0.01, -math.pi + 0.01], ids=["+pi", "-pi"])
def test_target_heading_near_pi_gives_no_spin(reported):
    model = PaperModel()
    ctl = MPCController(model, PAPER, DT)
    ego = EgoState(10.0, 0.02, math.pi - 0.005, 6.0)  # driving west, continuous yaw near +pi
    x_t = 0.0
    yaws, steer = [], []
    for i in range(150):
        # Heading west but reported on either side of the wrap, flipping sides every step.
        yaw = reported if i % 2 == 0 else -reported
        result = ctl.solve(ego, target_state(x_t, 0.0, yaw, 6.0))
        ego = model.step(ego, result.control, DT)
        x_t -= 6.0 * DT
        yaws.append(ego.yaw)
        steer.append(result.control.steer)
    assert np.max(np.abs(np.array(yaws) - math.pi)) < 0.05
    assert np.max(np.abs(steer)) < 0.05


def test_bicycle_brakes_for_a_hard_stop_and_keeps_clear():
    """The scenario's default brake event (8 m/s^2) with the released constant-velocity prediction."""
    model = BicycleModel()
    config = PAPER
    d_safe = model.length_m * (1 + config.safe_distance_gain_per_mps * 7.0)
    _, log = run_straight(model, config, heading=0.3, speed=7.0, gap0=d_safe, duration_s=20.0, brake_at_s=8.0, decel=8.0)
    assert log[:, 0].min() > (model.length_m + TARGET_LENGTH_M) / 2
    assert log[-1, 1] < 0.05  # stopped
    assert log[:, 3].min() < -0.5  # by braking
    assert np.all(log[:, 7] == 0)


def test_paper_model_coasts_to_a_stop_behind_a_braking_target():
    """No brake: the ego loses speed only by drag, v' = -k v, so from v0 it coasts v0/k = 13.9 m.

    From the d_safe gap (9.45 m) at 7 m/s the target must stop over at least 13.9 - (9.45 - 4.2)
    = 8.6 m, i.e. brake at most 7^2 / (2 * 8.6) = 2.85 m/s^2, for any controller to keep the centres
    (3.7 + 4.7) / 2 = 4.2 m apart. At 2 m/s^2 it is possible, but only when the prediction uses the
    target's deceleration: a constant-velocity prediction sees the stop too late for coasting.
    """
    model = PaperModel()
    config = dataclasses.replace(PAPER, target_prediction="constant_acceleration")
    d_safe = model.length_m * (1 + config.safe_distance_gain_per_mps * 7.0)
    _, log = run_straight(model, config, heading=0.0, speed=7.0, gap0=d_safe + dead_zone_m(config),
                          duration_s=25.0, brake_at_s=8.0, decel=2.0, tell_accel=True)
    assert log[:, 0].min() > (model.length_m + TARGET_LENGTH_M) / 2
    assert log[-1, 1] < 0.05


def test_extra_sqp_iterations_still_converge():
    model = PaperModel()
    config = dataclasses.replace(PAPER, sqp_iterations=3)
    ctl, log = run_straight(model, config, heading=1.2, speed=8.0, gap0=20.0, duration_s=8.0)
    d_safe = model.length_m * (1 + config.safe_distance_gain_per_mps * 8.0)
    assert abs(log[-1, 0] - d_safe) < dead_zone_m(config) + 0.1
    assert np.max(np.abs(log[-40:, 5])) < 0.05
    assert ctl.last_result.qp_solves >= 1 and ctl.failures == 0


# ---------------------------------------------------------------------------------------- fallback

class _ImpossibleSpeedDrop(PaperModel):
    """Claims every step loses 100 m/s whatever the throttle: with v >= 0 the QP is infeasible."""

    def linearize(self, x, u, dt):
        A, B, c = super().linearize(x, u, dt)
        c = c.copy()
        c[3] -= 100.0
        return A, B, c


class _ImpossibleBicycle(BicycleModel):
    def linearize(self, x, u, dt):
        A, B, c = super().linearize(x, u, dt)
        c = c.copy()
        c[3] -= 100.0
        return A, B, c


def test_nan_input_falls_back_to_the_shifted_plan_then_to_a_safe_command():
    model = PaperModel()
    ctl = MPCController(model, MPCConfig(), DT)
    ego = EgoState(-9.0, 0.0, 0.0, 7.0)
    good = None
    for i in range(5):
        good = ctl.solve(ego, target_state(7.0 * DT * i, 0.0, 0.0, 7.0))
        ego = model.step(ego, good.control, DT)
    nan_target = target_state(float("nan"), 0.0, 0.0, 7.0)
    first = ctl.solve(ego, nan_target)
    assert first.fallback and not first.ok and ctl.failures == 1
    assert first.control == Control(*good.controls[1])  # previous plan, one step on
    for _ in range(12):  # keeps consuming the plan, then has none left
        last = ctl.solve(ego, nan_target)
    assert last.fallback and ctl.failures == 13
    assert last.control.throttle == 0.0 and abs(last.control.steer) <= 1.0
    assert math.isfinite(last.control.steer)
    nan_ego = ctl.solve(EgoState(float("nan"), 0.0, 0.0, 5.0), target_state(10, 0, 0, 5))
    assert nan_ego.fallback and math.isfinite(nan_ego.control.throttle)


@pytest.mark.parametrize("model, throttle_check", [
    (_ImpossibleSpeedDrop(), lambda thr: thr == 0.0),
    (_ImpossibleBicycle(), lambda thr: thr < 0.0),
], ids=["paper-coasts", "bicycle-brakes"])
def test_infeasible_qp_without_a_plan_gives_a_safe_command_toward_the_target(model, throttle_check):
    ctl = MPCController(model, MPCConfig(), DT)
    result = ctl.solve(EgoState(0.0, 0.0, 0.0, 5.0), target_state(10.0, 6.0, 0.5, 5.0))  # ahead, to the left
    assert result.fallback and not result.ok and result.status.startswith("fallback: infeasible")
    assert ctl.failures == 1 and math.isnan(result.cost)
    assert throttle_check(result.control.throttle)
    assert 0.0 < result.control.steer <= ctl.steer_rate_per_s * DT + 1e-9  # toward it, rate-limited


def test_act_uses_the_estimate_and_stops_safely_without_one():
    for model, expected_throttle in ((PaperModel(), 0.0), (BicycleModel(), -0.5)):
        ctl = MPCController(model, MPCConfig(), DT)
        ego = EgoState(0.0, 0.0, 0.0, 5.0)
        obs = Observation(frame=0, time_s=0.0, ego=ego, target_estimate=target_state(20.0, 0.0, 0.0, 5.0))
        control = ctl.act(obs)
        assert control == ctl.last_result.control and control.throttle > 0
        blind = Observation(frame=1, time_s=0.1, ego=ego, target_estimate=None)
        assert ctl.act(blind) == Control(throttle=expected_throttle, steer=0.0)
        assert ctl.failures == 0 and ctl.last_result is None  # nothing was solved this step
        assert not ctl.solve(ego, target_state(20.0, 0.0, 0.0, 5.0)).fallback  # and it resumes


# ------------------------------------------------------------- the defaults: trail, braking target

def _bend_path(s: float, radius: float):
    """Along +x to s = 0, a 90-degree left arc of `radius`, then along +y: (x, y, yaw) at arc s."""
    if s <= 0:
        return s, 0.0, 0.0
    arc = radius * math.pi / 2
    if s <= arc:
        a = s / radius
        return radius * math.sin(a), radius * (1 - math.cos(a)), a
    return radius, radius + (s - arc), math.pi / 2


def _distance_to_bend(x, y, radius):
    if x <= 0:
        return abs(y)
    if y >= radius:
        return abs(x - radius)
    return abs(math.hypot(x, y - radius) - radius)


def run_bend(config, radius=15.0, speed=12.0, duration_s=12.0):
    """Target at constant speed through the bend; the ego starts on the path at the follow distance.
    Returns the controller and, per step, the ego's distance from the path and its steer."""
    model = PaperModel()
    ctl = MPCController(model, config, DT)
    s0 = -60.0
    ego = EgoState(s0 - ctl.follow_distance_m(speed), 0.0, 0.0, speed)
    rows = []
    for i in range(int(round(duration_s / DT))):
        result = ctl.solve(ego, target_state(*_bend_path(s0 + speed * i * DT, radius), speed))
        ego = model.step(ego, result.control, DT)
        rows.append((_distance_to_bend(ego.x, ego.y, radius), result.control.steer))
    return ctl, np.array(rows)


def test_trail_reference_drives_where_the_target_drove_and_the_paper_point_cuts_the_bend():
    trail_ctl, trail = run_bend(MPCConfig())
    paper_ctl, paper = run_bend(dataclasses.replace(MPCConfig(), reference="paper"))
    assert trail[:, 0].max() < 0.1  # on the target's path through a 15 m bend at 12 m/s
    assert paper[:, 0].max() > 1.0  # the point behind the target's centre cuts inside
    assert np.mean(np.abs(np.diff(trail[:, 1]))) < 0.005 and bound_to_bound_flips(trail[:, 1]) == 0
    assert trail_ctl.failures == paper_ctl.failures == 0


def test_default_follow_distance_lets_a_brakeless_ego_coast_behind_a_braking_target():
    """Paper model, no brake: from v it coasts v / k (k = drag 0.505 /s, 13.9 m from 7 m/s). The
    default keeps the gap at which that is enough behind a target braking at target_brake_mps2."""
    model = PaperModel()
    config = MPCConfig()
    ctl = MPCController(model, config, DT)
    v, k = 7.0, model.p.drag_per_s
    coast = sum(v * (1 - k * DT) ** i * DT for i in range(600))  # the discrete model's own sum
    in_line = (model.length_m + TARGET_LENGTH_M) / 2 + config.clearance_m
    expected = in_line + 1.5 + coast - v ** 2 / (2 * config.target_brake_mps2)
    assert ctl.follow_distance_m(v) == pytest.approx(expected, abs=0.15)  # the table's 1 m/s steps
    assert ctl.follow_distance_m(v) > model.length_m * (1 + config.safe_distance_gain_per_mps * v)
    _, log = run_straight(model, config, heading=0.4, speed=v, gap0=expected, duration_s=25.0,
                          brake_at_s=8.0, decel=config.target_brake_mps2)
    settled = log[60:80, 0]
    assert np.all(np.abs(settled - ctl.follow_distance_m(v)) < dead_zone_m(config) + 0.1)
    assert log[:, 0].min() > (model.length_m + TARGET_LENGTH_M) / 2 + 0.5  # coasted to a stop behind it
    assert log[-1, 1] < 0.05
    # The paper's clearance (target stops as the ego would) follows at d_safe and cannot.
    _, paper = run_straight(model, PAPER, heading=0.4, speed=v, gap0=10.0, duration_s=25.0,
                            brake_at_s=8.0, decel=config.target_brake_mps2)
    assert paper[:, 0].min() < (model.length_m + TARGET_LENGTH_M) / 2


def test_trail_is_seeded_from_the_ego_and_read_behind_the_target():
    from cosim.controllers.mpc import _Trail

    trail = _Trail(0.5)
    trail.add(np.array([10.0, 0.0, 0.0, 4.0]), np.array([0.0, 0.0, 0.0]))  # ego 10 m behind on the line
    for x in np.arange(10.5, 20.01, 0.5):
        trail.add(np.array([x, 0.0, 0.0, 6.0]), np.array([0.0, 0.0, 0.0]))
    points, yaws, speeds = trail.points_behind(np.array([-15.0, -5.0, 2.0]), np.array([1.0, 0.0]), 0.0)
    np.testing.assert_allclose(points, [[5.0, 0.0], [15.0, 0.0], [22.0, 0.0]], atol=1e-9)
    np.testing.assert_allclose(yaws, 0.0, atol=1e-9)
    assert speeds[0] == 4.0 and speeds[1] == 6.0 and math.isnan(speeds[2])  # ahead: not driven yet
    arc, tangent = trail.project(np.array([[12.0, 1.0], [25.0, -0.5]]), np.array([1.0, 0.0]))
    np.testing.assert_allclose(arc, [-8.0, 5.0], atol=1e-9)
    np.testing.assert_allclose(tangent, [[1.0, 0.0], [1.0, 0.0]], atol=1e-9)
    trail.add(np.array([60.0, 0.0, 0.0, 6.0]), np.array([50.0, 0.0, 0.0]))  # a jump: a new trail
    assert len(trail) == 21
