"""The Gymnasium environment: checker, determinism, spaces, rewards, vectorised use, video."""

import subprocess
import sys
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import cosim.env  # noqa: F401  (registers cosim/Pursuit-v0)
from cosim.errors import UserError

REPO = Path(__file__).resolve().parents[1]
SCENARIO = str(REPO / "scenarios" / "roundabout.yaml")


def make(**kw):
    kw.setdefault("duration_s", 5.0)
    return gymnasium.make("cosim/Pursuit-v0", scenario=SCENARIO, **kw)


def test_env_passes_the_gymnasium_checker():
    env = make(observation="state")
    try:
        # the render check would open a second simulation in this process, which libsumo forbids
        check_env(env.unwrapped, skip_render_check=True)
    finally:
        env.close()


def _rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out, rewards = [obs], []
    for a in actions:
        obs, r, term, trunc, info = env.step(a)
        out.append(obs)
        rewards.append(r)
        if term or trunc:
            break
    return out, rewards, info


def test_same_seed_and_actions_give_identical_observations():
    actions = [np.array([0.6, 0.1 * np.sin(k / 5)], np.float32) for k in range(40)]
    env = make(observation="state")
    try:
        a, ra, _ = _rollout(env, 7, actions)
        b, rb, _ = _rollout(env, 7, actions)
        c, _, _ = _rollout(env, 8, actions)
    finally:
        env.close()
    assert len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b)) and ra == rb
    assert not all(np.array_equal(x, y) for x, y in zip(a, c))
    assert env.observation_space.contains(a[5]) and a[0].shape == (5,)
    # the first state: the target ahead (x > 0) on the ego's lane, both at rest
    assert a[0][0] > 5 and abs(a[0][1]) < 1.0 and a[0][4] == 0.0


def test_mpc_through_the_env_tracks_and_ends_with_the_paper_metrics():
    from cosim.controllers import make_controller

    # the reward's reference is the paper's point (docs/env.md), so drive the paper's MPC formulation
    env = make(observation="state", duration_s=8.0,
               overrides={"controller.mpc.reference": "paper", "controller.mpc.target_brake_mps2": 0.0})
    try:
        env.reset(seed=1)
        ep = env.unwrapped._episode
        mpc = make_controller(ep.scenario.controller, ep.context)
        obs, total = ep.observation, 0.0
        while True:
            _, r, term, trunc, info = env.step(np.array([*_as_tuple(mpc.act(obs))], np.float32))
            total += r
            if term or trunc:
                break
            obs = ep.observation
    finally:
        env.close()
    assert trunc and not term and info["status"] == "completed"
    m = info["episode_metrics"]
    assert m["route_completion"] == 1.0 and m["collisions"] == 0 and "mte" in m and "infraction_score" in m
    assert total > 0.5 * 80  # the MPC holds its own reference point most of the time


def _as_tuple(u):
    return u.throttle, u.steer


def test_losing_the_target_terminates_with_a_penalty():
    env = make(observation="state", duration_s=20.0)
    try:
        env.reset(seed=2)
        for _ in range(200):
            _, r, term, trunc, info = env.step(np.array([0.0, 0.0], np.float32))  # never drives off
            if term or trunc:
                break
    finally:
        env.close()
    assert term and info["status"] == "lost" and r < 0
    assert info["episode_metrics"]["route_completion"] < 0.1


def test_a_second_env_in_one_process_fails_at_once_naming_async():
    env = make(observation="state")
    other = make(observation="state")
    try:
        env.reset(seed=0)
        with pytest.raises(UserError, match="vectorization_mode='async'") as err:
            other.reset(seed=0)
        assert "\n" not in str(err.value)
    finally:
        other.close()
        env.close()


def test_async_vector_env_runs_two_simulations():
    envs = gymnasium.make_vec("cosim/Pursuit-v0", num_envs=2, vectorization_mode="async",
                              scenario=SCENARIO, observation="state", duration_s=3.0)
    try:
        obs, _ = envs.reset(seed=[1, 2])
        assert obs.shape == (2, 5)
        for _ in range(5):
            obs, rewards, term, trunc, _ = envs.step(np.tile(np.array([0.5, 0.0], np.float32), (2, 1)))
        assert obs.shape == (2, 5) and rewards.shape == (2,)
    finally:
        envs.close()


def test_bad_observation_kind_is_a_user_error():
    with pytest.raises(UserError, match="observation: expected one of state, image, both"):
        make(observation="pixels")


@pytest.mark.gl
def test_image_observation_and_video_recording(tmp_path):
    from gymnasium.wrappers import RecordVideo

    env = RecordVideo(make(observation="image", render_mode="rgb_array", duration_s=2.0), str(tmp_path),
                      episode_trigger=lambda i: True, disable_logger=True)
    try:
        obs, _ = env.reset(seed=0)
        assert obs["image"].shape == (128, 128, 3) and obs["image"].dtype == np.uint8 and obs["image"].std() > 5
        assert env.observation_space.contains(obs)
        frame = env.render()
        assert frame.shape == (352, 1200, 3)
        for _ in range(25):
            obs, _, term, trunc, _ = env.step(np.array([0.5, 0.0], np.float32))
            if term or trunc:
                break
    finally:
        env.close()
    videos = list(tmp_path.glob("*.mp4"))
    assert videos and videos[0].stat().st_size > 1000


def test_the_example_runs_the_mpc_through_the_env():
    proc = subprocess.run([sys.executable, str(REPO / "examples" / "mpc_through_env.py"), "--duration", "4"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "route_completion" in proc.stdout
