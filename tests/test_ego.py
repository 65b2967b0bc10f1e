"""Ego dynamics against analytic solutions."""

import math

import numpy as np
import pytest

from cosim.ego import (BicycleModel, BicycleParams, Control, EgoState, PaperModel, PaperModelParams,
                       SLIP_DECAY_S, apply_impulse)
from cosim.errors import FieldError


def roll(model, state, control, n, dt=0.1):
    states = [state]
    for _ in range(n):
        states.append(model.step(states[-1], control, dt))
    return states


def test_paper_model_coasting_decays_geometrically():
    m = PaperModel()
    s = roll(m, EgoState(0, 0, 0, 10.0), Control(0.0, 0.0), 20)
    expected = 10.0 * (1 - m.p.drag_per_s * 0.1) ** 20
    assert s[-1].v == pytest.approx(expected, rel=1e-12)
    # released code: v <- v - v/19.8 per 0.1 s step
    assert s[1].v == pytest.approx(10.0 - 10.0 / 19.8)
    assert s[-1].y == pytest.approx(0.0) and s[-1].x == pytest.approx(sum(st.v for st in s[:-1]) * 0.1)


def test_paper_model_terminal_speed_under_full_throttle():
    m = PaperModel()
    s = roll(m, EgoState(0, 0, 0, 0.0), Control(1.0, 0.0), 400)
    assert s[-1].v == pytest.approx(m.p.accel_per_throttle_mps2 / m.p.drag_per_s, rel=1e-6)  # 14.06 m/s


def test_paper_model_constant_steer_drives_a_circle():
    m = PaperModel()
    steer, v, dt = 0.1, 5.0, 0.01
    # hold speed: the throttle that cancels drag
    thr = m.p.drag_per_s * v / m.p.accel_per_throttle_mps2
    radius = m.p.length_m / (m.p.steer_gain_rad * steer)
    s = roll(m, EgoState(0, 0, 0, v), Control(thr, steer), int(2 * math.pi * radius / v / dt), dt)
    centre = np.array([0.0, radius])
    dists = [np.hypot(st.x - centre[0], st.y - centre[1]) for st in s]
    assert max(abs(d - radius) for d in dists) < 0.02 * radius
    assert s[-1].yaw == pytest.approx(2 * math.pi, abs=0.02)  # yaw stays continuous, not wrapped


def test_controls_are_clipped_to_paper_bounds():
    m = PaperModel()
    a = m.step(EgoState(0, 0, 0, 5), Control(3.0, 5.0), 0.1)
    b = m.step(EgoState(0, 0, 0, 5), Control(1.0, 1.0), 0.1)
    assert a == b
    c = m.step(EgoState(0, 0, 0, 5), Control(-1.0, 0.0), 0.1)  # no brake in the paper's model
    assert c.v == pytest.approx(5 - m.p.drag_per_s * 5 * 0.1)


@pytest.mark.parametrize("model", [PaperModel(), BicycleModel()])
def test_linearization_matches_finite_differences(model):
    x = np.array([3.0, -2.0, 0.7, 6.0])
    u = np.array([0.4, 0.2])
    A, B, c = model.linearize(x, u, 0.1)

    def f(xx, uu):
        st = EgoState(*xx, steer_rad=uu[1] * getattr(model.p, "max_steer_rad", 0.0))
        n = model.step(st, Control(*uu), 0.1)
        return np.array([n.x, n.y, n.yaw, n.v])

    eps = 1e-6
    num_A = np.column_stack([(f(x + eps * e, u) - f(x - eps * e, u)) / (2 * eps) for e in np.eye(4)])
    num_B = np.column_stack([(f(x, u + eps * e) - f(x, u - eps * e)) / (2 * eps) for e in np.eye(2)])
    assert np.allclose(A, num_A, atol=1e-5)
    if isinstance(model, PaperModel):  # bicycle's steer goes through a rate limit in step()
        assert np.allclose(B, num_B, atol=1e-5)
    assert np.allclose(A @ x + B @ u + c, f(x, u), atol=1e-9)


@pytest.mark.parametrize("model", [PaperModel(), BicycleModel(BicycleParams(max_steer_rate_radps=100.0))])
def test_inverse_recovers_controls(model):
    rng = np.random.default_rng(0)
    lo = model.throttle_bounds[0]
    controls = np.column_stack([rng.uniform(max(lo, -0.5), 0.9, 50), rng.uniform(-0.3, 0.3, 50)])
    s = [EgoState(0, 0, 0.3, 4.0)]
    for u in controls:
        s.append(model.step(s[-1], Control(*u), 0.1))
    arr = np.array([[st.x, st.y, st.yaw, st.v] for st in s])
    rec = model.inverse(arr[:, 0], arr[:, 1], arr[:, 2], arr[:, 3], 0.1)
    assert np.allclose(rec, controls, atol=1e-9)


def test_bicycle_brakes_and_limits_steering_rate():
    p = BicycleParams()
    m = BicycleModel(p)
    s = roll(m, EgoState(0, 0, 0, 10.0), Control(-1.0, 0.0), 5)
    assert s[1].v == pytest.approx(10.0 - (p.max_brake_mps2 + p.drag_per_s * 10.0) * 0.1)
    s = roll(m, EgoState(0, 0, 0, 5.0), Control(0.0, 1.0), 3)
    assert [round(st.steer_rad, 9) for st in s] == [0.0, round(p.max_steer_rate_radps * 0.1, 9),
                                                   round(2 * p.max_steer_rate_radps * 0.1, 9),
                                                   round(3 * p.max_steer_rate_radps * 0.1, 9)]
    assert roll(m, EgoState(0, 0, 0, 0.5), Control(-1.0, 0), 3)[-1].v == 0.0  # no reversing


def test_impulse_splits_into_speed_and_decaying_slip():
    s = EgoState(0, 0, 0, 10.0)
    kicked = apply_impulse(s, 2 * 0.5 * 1845.0, 0.0, 1845.0)  # along the heading: +1 m/s
    assert kicked.v == pytest.approx(11.0) and kicked.slip_vy == 0.0
    side = apply_impulse(s, 0.0, 2 * 0.5 * 1845.0, 1845.0)  # across: lateral slip of 1 m/s
    assert side.v == pytest.approx(10.0) and side.slip_vy == pytest.approx(1.0)
    m = PaperModel()
    n = m.step(side, Control(0.0, 0.0), 0.1)
    assert n.y == pytest.approx(0.1)
    assert n.slip_vy == pytest.approx(math.exp(-0.1 / SLIP_DECAY_S))


def test_params_reject_nonsense():
    with pytest.raises(FieldError, match="length_m: must be > 0"):
        PaperModelParams(length_m=0)
    with pytest.raises(FieldError, match="wheelbase_m"):
        BicycleParams(wheelbase_m=6.0, length_m=4.0)
