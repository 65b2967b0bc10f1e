"""A replica of the released MPC: nonconvex single shooting solved with scipy SLSQP.

Kept as the baseline the LTV-MPC is measured against (`cosim bench mpc` times both on the same
states) and as `controller.type: mpc_slsqp` for reproducing the released behaviour. The cost and
plant follow the authors' released code (docs/paper.md): squared positional terms toward the point
D = L (1 + 0.2 v_ref) behind the target along the mean heading, the range term (|p_ref - p| - D)^2,
the unsquared yaw term ||psi mod 2pi - pi| - |psi_ref mod 2pi - pi||, and 2 |v_ref - v|.
"""

from __future__ import annotations

import math
import time

import numpy as np

from ..ego import Control, EgoState, PaperModel, PaperModelParams, paper_kinematics
from ..errors import ScenarioError
from ..world import Observation, VehicleState
from .config import MPCConfig
from .mpc import MPCDiagnostics, MPCResult


class SLSQPController(MPCDiagnostics):
    """Released formulation: decision vector H x (throttle, steer), bounds [0,1] x [-1,1], tol 1e-5."""

    def __init__(self, params: PaperModelParams, config: MPCConfig = MPCConfig(), step_s: float = 0.1):
        from scipy.optimize import minimize  # lazily: only this baseline needs it

        self._minimize = minimize
        self.p = params
        self.config = config
        self.step_s = step_s
        self.failures = 0
        self.last_result: MPCResult | None = None
        self._plan = np.zeros((config.horizon_steps, 2))

    def reset(self) -> None:
        self._plan = np.zeros((self.config.horizon_steps, 2))
        self.failures = 0
        self.last_result = None

    def act(self, obs: Observation) -> Control:
        if obs.target_estimate is None:
            self.last_result = None
            return Control(0.0, 0.0)
        return self.solve(obs.ego, obs.target_estimate).control

    def follow_distance_m(self, target_speed_mps: float) -> float:
        return self.p.length_m * (1.0 + self.config.safe_distance_gain_per_mps * target_speed_mps)

    def _cost(self, flat: np.ndarray, ego: EgoState, target: VehicleState) -> float:
        p, cfg = self.p, self.config
        dt = cfg.dt_s
        u = flat.reshape(-1, 2)
        x, y, psi, v = ego.x, ego.y, ego.yaw, ego.v
        tx, ty, tpsi, tv = target.x, target.y, target.yaw, target.v
        ref_yaw = abs(tpsi % (2 * math.pi) - math.pi)
        d_safe = (tv * cfg.safe_distance_gain_per_mps + 1.0) * p.length_m
        cost = 0.0
        for k in range(len(u)):
            x, y, psi, v = paper_kinematics(x, y, psi, v, u[k, 0], u[k, 1], dt, p)
            tx += tv * math.cos(tpsi) * dt
            ty += tv * math.sin(tpsi) * dt
            dx = d_safe * cfg.heading_blend * (math.cos(psi) + math.cos(tpsi))
            dy = d_safe * cfg.heading_blend * (math.sin(psi) + math.sin(tpsi))
            cost += (tx - dx - x) ** 2 + (ty - dy - y) ** 2 + (math.hypot(tx - x, ty - y) - d_safe) ** 2
            cost += abs(abs(psi % (2 * math.pi) - math.pi) - ref_yaw)
            cost += cfg.velocity_weight * abs(tv - v)
        return cost

    def solve(self, ego: EgoState, target: VehicleState) -> MPCResult:
        t0 = time.perf_counter()
        h = self.config.horizon_steps
        guess = np.vstack([self._plan[1:], self._plan[-1:]])  # the previous solution shifted by one
        bounds = [(0.0, 1.0), (-1.0, 1.0)] * h
        res = self._minimize(self._cost, guess.ravel(), args=(ego, target), method="SLSQP", bounds=bounds, tol=1e-5)
        plan = np.clip(res.x.reshape(h, 2), [0.0, -1.0], [1.0, 1.0])
        if not np.all(np.isfinite(plan)):
            self.failures += 1
            plan = guess
        self._plan = plan
        elapsed = time.perf_counter() - t0
        self.last_result = MPCResult(
            control=Control(float(plan[0, 0]), float(plan[0, 1])), controls=plan,
            predicted_states=np.zeros((h + 1, 4)), status=str(res.message), ok=bool(res.success),
            cost=float(res.fun), solve_time_s=elapsed, solver_time_s=elapsed, iterations=int(res.nit),
            fallback=not np.all(np.isfinite(res.x)))
        return self.last_result


def make_slsqp(config: MPCConfig, context) -> SLSQPController:
    """Registry factory for `controller.type: mpc_slsqp` (reads controller.mpc; paper model only)."""
    if not isinstance(context.model, PaperModel):
        raise ScenarioError("controller.type: 'mpc_slsqp' (the released formulation) needs ego.model 'paper'")
    return SLSQPController(context.model.p, config, context.step_s)
