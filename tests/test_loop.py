"""Whole episodes through the real stack (SUMO, MPC on Clarabel, metrics)."""

import numpy as np
import pytest

import cosim
from cosim.loop import run_episode
from cosim.scenario import scenario_from_dict


def test_same_seed_gives_byte_identical_log(tmp_path, scenario_dict):
    s = scenario_from_dict(scenario_dict(duration_s=12.0, seed=5, traffic={"vehicles_per_hour": 600},
                                         perturbation={"level": 0.3}))
    a = cosim.run(s, tmp_path / "a")
    b = cosim.run(s, tmp_path / "b")
    assert (tmp_path / "a" / "log.npz").read_bytes() == (tmp_path / "b" / "log.npz").read_bytes()
    assert a.summary == b.summary  # every metric, not only the log
    c = cosim.run(scenario_from_dict(scenario_dict(duration_s=12.0, seed=6, traffic={"vehicles_per_hour": 600},
                                                   perturbation={"level": 0.3})), tmp_path / "c")
    assert (tmp_path / "a" / "log.npz").read_bytes() != (tmp_path / "c" / "log.npz").read_bytes()
    assert c.summary["seed"] == 6


def test_perturbation_pushes_at_the_released_frames(tmp_path, scenario_dict):
    s = scenario_from_dict(scenario_dict(duration_s=12.0, perturbation={"level": 0.5}))
    log = run_episode(s, tmp_path).log
    pushed = np.flatnonzero((log["impulse_x_ns"] != 0) | (log["impulse_y_ns"] != 0))
    assert pushed.tolist() == [30, 31, 32, 70, 71, 72, 110, 111, 112]
    mag = np.hypot(log["impulse_x_ns"][pushed], log["impulse_y_ns"][pushed])
    assert np.allclose(mag, 2 * 0.5 * s.ego.mass_kg)
    assert np.all((log["impulse_x_ns"][pushed] == 0) | (log["impulse_y_ns"][pushed] == 0))  # one world axis


def test_mpc_keeps_the_target_and_its_distance(tmp_path, scenario_dict):
    s = scenario_from_dict(scenario_dict(duration_s=40.0, seed=2))
    r = run_episode(s, tmp_path)
    assert r.status == "completed"
    assert r.summary["route_completion"] == 1.0
    assert r.summary["collisions"] == 0
    gap = r.log["gap_m"][100:]
    from cosim.controllers.mpc import MPCController
    from cosim.ego import make_model

    mpc = MPCController(make_model(s.ego.model, s.ego.params), s.controller.mpc, s.step_s)
    d_follow = mpc.follow_distance_m(r.log["target_v"][100:])
    # centre distance ≈ the follow distance (d_safe, or what a brakeless ego needs behind a braking target)
    assert np.median(np.abs(gap - d_follow)) < 3.0
    assert r.summary["mpc_failures"] == 0


def test_losing_the_target_ends_the_episode_and_the_target_drives_on(tmp_path, scenario_dict):
    # an ego that cannot accelerate is lost after three frames of (ego stopped, target moving)
    s = scenario_from_dict(scenario_dict(duration_s=30.0, ego={"paper": {"accel_per_throttle_mps2": 0.01}}))
    r = run_episode(s, tmp_path)
    assert r.status == "lost"
    n = len(r.log["frame"])
    assert r.summary["route_completion"] == pytest.approx(n / 300)
    assert int(r.log["lost"].sum()) == 3
    assert len(r.target_track["x"]) == 300  # the whole duration, for the distance-based RC
    assert r.summary["route_completion_distance"] < 0.2


def test_scripted_brake_lands_on_its_episode_time(tmp_path, scenario_dict):
    s = scenario_from_dict(scenario_dict(duration_s=12.0, target={"brakes": [{"at_s": 8.0, "decel_mps2": 6.0}]}))
    log = run_episode(s, tmp_path).log
    k = int(np.flatnonzero(np.isclose(log["time_s"], 8.0))[0])
    v = log["target_v"]
    assert v[k] >= v[k - 1] - 0.2  # not yet braking at 7.9 s and 8.0 s
    assert v[k + 1] == pytest.approx(v[k] - 6.0 * 0.1, abs=0.05)  # the step from 8.0 s on decelerates


def test_target_gone_statuses():
    from cosim.episode import _target_gone_status

    assert _target_gone_status("target_arrived", 40, 100, random_route=False) == ("completed", 100)
    assert _target_gone_status("target_arrived", 40, 100, random_route=True) == ("target_arrived", 40)
    assert _target_gone_status("target_teleported", 40, 100, random_route=True) == ("target_teleported", 40)


def test_vanished_target_ends_the_run_with_its_status(tmp_path, scenario_dict):
    s = scenario_from_dict(scenario_dict(duration_s=10.0))

    def remove_target(world, _images):
        if world.frame == 30:
            import libsumo

            libsumo.vehicle.remove("target")

    r = run_episode(s, tmp_path, frame_hook=remove_target)
    assert r.status == "target_vanished"
    assert r.summary["route_completion"] == pytest.approx(31 / 100)
    assert len(r.log["frame"]) == 31
