"""LTV-MPC toward the point d_safe behind the target (paper Sec. III-A), as a convex QP.

The released code solves the nonconvex single-shooting problem with SLSQP (~36 ms). Here the ego
dynamics are linearised around the previous plan shifted by one step (rolled out from the current
state), the problem is built once as a DPP cvxpy problem with Parameters, and each step only the
parameter values change before a Clarabel re-solve. Optional SQP iterations re-linearise around the
new solution. See docs/mpc.md for the formulation and the measured timings.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from ..ego import Control, EgoState
from ..geometry import unwrap_near, wrap_angle
from ..world import Observation, VehicleState
from .config import MPCConfig

_OK_STATUSES = ("optimal", "optimal_inaccurate")
# Probe points for the Jacobians' sparsity pattern: entries zero at all of them are left out of the QP.
_PATTERN_PROBES = 24


@dataclass(frozen=True)
class MPCResult:
    control: Control  # the first step of the plan, to apply for one simulation step
    controls: np.ndarray  # (H, 2) throttle, steer
    predicted_states: np.ndarray  # (H+1, 4) x, y, yaw, v as the QP predicts them (linearised model)
    status: str  # cvxpy status of the last QP (or "fallback: <why>")
    ok: bool
    cost: float  # QP objective of the last SQP iteration (nan on fallback)
    solve_time_s: float  # wall time of the whole solve(), parameter updates and cvxpy overhead included
    solver_time_s: float  # Clarabel's own time, summed over SQP iterations
    iterations: int  # Clarabel iterations, summed over SQP iterations
    fallback: bool


class MPCController:
    """act(observation) -> Control with a linearised MPC; solve() exposes the whole plan.

    `model` is a PaperModel or BicycleModel (anything with throttle_bounds, length_m, linearize).
    The MPC's internal dt (config.dt_s) may differ from the simulation step `step_s`; the first
    planned control is held for one simulation step and the plan is shifted by step_s next time.
    """

    def __init__(self, model, config: MPCConfig = MPCConfig(), step_s: float = 0.1):
        if not step_s > 0:
            raise ValueError(f"step_s must be > 0, got {step_s}")
        import cvxpy as cp  # heavy; only when an MPC is actually built

        self._cp = cp
        self.model = model
        self.config = config
        self.step_s = float(step_s)
        self.horizon = config.horizon_steps
        self.dt = config.dt_s
        self.throttle_bounds = tuple(float(b) for b in model.throttle_bounds)
        self.length_for_gap_m = config.safe_distance_length_m or float(model.length_m)
        self._a_pattern, self._b_pattern = self._probe_pattern()
        self._build()
        self.failures = 0
        self.last_result: MPCResult | None = None
        self.reset()

    # ------------------------------------------------------------------------------------ public

    def reset(self) -> None:
        """Forget the previous plan and applied command (a new episode)."""
        self._plan: np.ndarray | None = None  # (H, 2) controls of the last accepted plan
        self._plan_age_s = 0.0  # how long ago that plan was made
        self._last_applied: np.ndarray | None = None  # (2,) last command returned

    def act(self, obs: Observation) -> Control:
        if obs.target_estimate is None:
            control = self._safe_control(obs.ego, None)
            self._remember_fallback(control)
            return control
        return self.solve(obs.ego, obs.target_estimate).control

    def solve(self, ego: EgoState, target: VehicleState) -> MPCResult:
        t_start = time.perf_counter()
        cfg = self.config
        x0 = np.array([ego.x, ego.y, ego.yaw, max(0.0, ego.v)], dtype=float)
        target_arr = np.array([target.x, target.y, target.yaw, target.v], dtype=float)
        if not (np.all(np.isfinite(x0)) and np.all(np.isfinite(target_arr))):
            return self._fallback(ego, target, "fallback: non-finite input", t_start, 0.0, 0)

        prev = self._previous_steer_throttle(ego)
        controls = self._initial_guess(prev)
        iterations = cfg.sqp_iterations if self._plan is not None else max(cfg.sqp_iterations, cfg.cold_start_sqp_iterations)
        solver_time = 0.0
        solver_iters = 0
        accepted = None  # (controls, status, cost) of the last successful iteration
        status = ""
        for _ in range(iterations):
            rollout = self._linearise_and_set(x0, controls, target_arr, prev)
            if rollout is None:
                status = "fallback: non-finite linearisation"
                break
            try:
                self._problem.solve(solver=self._cp.CLARABEL, warm_start=True, ignore_dpp=False,
                                    **self._solver_opts)
                status = str(self._problem.status)
            except (self._cp.SolverError, ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
                status = f"solver error: {type(exc).__name__}"
            stats = self._problem.solver_stats
            if stats is not None:
                solver_time += float(stats.solve_time or 0.0)
                solver_iters += int(stats.num_iters or 0)
            if status not in _OK_STATUSES:
                break
            u_val = np.stack([np.asarray(c.value, dtype=float) for c in self._controls], axis=1)
            x_val = np.stack([np.asarray(x.value, dtype=float) for x in self._states], axis=1)
            if not (np.all(np.isfinite(u_val)) and np.all(np.isfinite(x_val))):
                status = "non-finite solution"
                break
            controls = self._clip_controls(u_val)
            accepted = (controls, x_val, status, float(self._problem.value) + self._cost_constant)
        if accepted is None:
            return self._fallback(ego, target, f"fallback: {status}", t_start, solver_time, solver_iters)

        controls, predicted, status, cost = accepted
        self._plan = controls.copy()
        self._plan_age_s = 0.0
        self._last_applied = controls[0].copy()
        result = MPCResult(
            control=Control(throttle=float(controls[0, 0]), steer=float(controls[0, 1])),
            controls=controls, predicted_states=predicted, status=status, ok=True,
            cost=cost, solve_time_s=time.perf_counter() - t_start, solver_time_s=solver_time,
            iterations=solver_iters, fallback=False)
        self.last_result = result
        return result

    # ------------------------------------------------------------------------------ construction

    def _probe_pattern(self):
        """Which Jacobian entries can be nonzero; the QP multiplies only those (fewer parameters)."""
        rng = np.random.default_rng(0)
        lo, hi = self.throttle_bounds
        a_nz = np.zeros((4, 4), dtype=bool)
        b_nz = np.zeros((4, 2), dtype=bool)
        for _ in range(_PATTERN_PROBES):
            x = np.array([rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-np.pi, np.pi), rng.uniform(0.5, 30)])
            u = np.array([rng.uniform(lo, hi), rng.uniform(-1, 1)])
            A, B, _ = self.model.linearize(x, u, self.dt)
            a_nz |= np.asarray(A) != 0
            b_nz |= np.asarray(B) != 0
        return a_nz, b_nz

    def _build(self) -> None:
        """The QP, built once. Per solve only the packed parameter vector changes.

        Written for cvxpy's per-solve overhead, which exceeds Clarabel's own time at this size:
        - one Variable per state/control channel, so quadratic costs are quad_forms of bare Variables
          with constant matrices (cvxpy adds no auxiliary variable for those);
        - every parameter-dependent linear cost term sits in one scalar epigraph variable, so the
          objective cvxpy re-evaluates after each solve is a handful of nodes;
        - all equalities in one constraint and all inequalities in another (dual unpacking is per
          constraint object);
        - one packed Parameter (cvxpy validates each Parameter on assignment).
        """
        cp = self._cp
        cfg = self.config
        H = self.horizon
        states = [cp.Variable(H + 1, name=n) for n in ("x", "y", "yaw", "v")]
        controls = [cp.Variable(H, name=n) for n in ("throttle", "steer")]
        self._states, self._controls = states, controls
        px, py, yaw, v = states
        thr, steer = controls

        a_keys = [(int(i), int(j)) for i, j in zip(*np.nonzero(self._a_pattern))]
        b_keys = [(int(i), int(m)) for i, m in zip(*np.nonzero(self._b_pattern))]
        sizes = {"x0": 4, "prev_u": 2, **{f"c{i}": H for i in range(4)},
                 **{f"A{i}{j}": H for i, j in a_keys}, **{f"B{i}{m}": H for i, m in b_keys},
                 "ref_x": H, "ref_y": H, "los_x": H, "los_y": H, "los_offset": H,
                 "yaw_ref": H, "v_ref": H, "yaw_bar": H}
        self._slices: dict[str, slice] = {}
        start = 0
        for key, size in sizes.items():
            self._slices[key] = slice(start, start + size)
            start += size
        self._theta = cp.Parameter(start, name="mpc_data")
        self._theta_value = np.zeros(start)
        p = {key: self._theta[sl] for key, sl in self._slices.items()}

        equalities = [cp.hstack(states)[:: H + 1] - p["x0"]]  # the first element of each channel
        for i in range(4):
            rhs = p[f"c{i}"]
            for r, j in a_keys:
                if r == i:
                    rhs = rhs + cp.multiply(p[f"A{r}{j}"], states[j][:-1])
            for r, m in b_keys:
                if r == i:
                    rhs = rhs + cp.multiply(p[f"B{r}{m}"], controls[m])
            equalities.append(states[i][1:] - rhs)

        lo, hi = self.throttle_bounds
        d_steer = steer - cp.hstack([p["prev_u"][1:2], steer[:-1]])
        steer_step_max = np.full(H, cfg.max_steer_rate_per_s * self.dt)
        steer_step_max[0] = cfg.max_steer_rate_per_s * self.step_s  # applied commands change every step_s
        inequalities = [  # each expression <= 0
            lo - thr, thr - hi, -1.0 - steer, steer - 1.0,
            d_steer - steer_step_max, -d_steer - steer_step_max,
            -v[1:],
        ]
        if cfg.trust_region_yaw_rad > 0:
            yaw_dev = yaw[1:] - p["yaw_bar"]
            inequalities += [yaw_dev - cfg.trust_region_yaw_rad, -yaw_dev - cfg.trust_region_yaw_rad]
        # w3 |v - v_ref| through an epigraph variable.
        speed_excess = cp.Variable(H, name="speed_error_bound")
        inequalities += [v[1:] - p["v_ref"] - speed_excess, p["v_ref"] - v[1:] - speed_excess]

        # sum_k w (s_k - r_k)^2 = w s'Ms - 2 w r's + w r'r: the quadratic part on the Variable, the
        # linear part in `linear_cost`, the constant r'r added back in numpy (_cost_constant).
        # Dense: cvxpy re-evaluates the objective after every solve, and dense 11x11 is faster there.
        future = np.diag(np.r_[0.0, np.ones(H)])  # k = 1..H; k = 0 is fixed by x0
        diff = np.eye(H) - np.eye(H, k=-1)  # first differences; the first row is completed by prev_u
        rate_form = diff.T @ diff
        linear_cost = cp.Variable(name="linear_cost")
        equalities.append(cp.reshape(
            linear_cost
            + 2 * cfg.position_weight * (p["ref_x"] @ px[1:] + p["ref_y"] @ py[1:])
            + 2 * cfg.yaw_weight * (p["yaw_ref"] @ yaw[1:])
            + 2 * cfg.steer_rate_weight * (p["prev_u"][1] * steer[0])
            + 2 * cfg.throttle_rate_weight * (p["prev_u"][0] * thr[0]), (1,), order="C"))
        cost = (cfg.position_weight * (cp.quad_form(px, future) + cp.quad_form(py, future))
                + cfg.yaw_weight * cp.quad_form(yaw, future)
                + cfg.steer_rate_weight * cp.quad_form(steer, rate_form)
                + cfg.throttle_rate_weight * cp.quad_form(thr, rate_form)
                + cfg.velocity_weight * cp.sum(speed_excess)
                + linear_cost)
        if cfg.range_weight > 0:
            # Released code's (|p_ref - p| - d_safe)^2, linearised along the planned line of sight.
            range_error = cp.Variable(H, name="range_error")
            equalities.append(range_error - (cp.multiply(p["los_x"], px[1:]) + cp.multiply(p["los_y"], py[1:])
                                             - p["los_offset"]))
            cost = cost + cfg.range_weight * cp.sum_squares(range_error)
        self._problem = cp.Problem(cp.Minimize(cost),
                                   [cp.hstack(equalities) == 0, cp.hstack(inequalities) <= 0])
        # Presolve off keeps Clarabel's data-update path (no re-allocation between solves).
        self._solver_opts = {"presolve_enable": False}

    def is_dpp(self) -> bool:
        return bool(self._problem.is_dcp(dpp=True))

    # --------------------------------------------------------------------------------- each step

    def _previous_steer_throttle(self, ego: EgoState) -> np.ndarray:
        if self._last_applied is not None:
            return self._last_applied.copy()
        return np.array([min(max(0.0, self.throttle_bounds[0]), self.throttle_bounds[1]), 0.0])

    def _initial_guess(self, prev: np.ndarray) -> np.ndarray:
        """The previous plan advanced by the time since it was made (zero-order hold), else hold prev."""
        H = self.horizon
        if self._plan is None:
            return np.tile(prev, (H, 1))
        age = self._plan_age_s + self.step_s
        idx = np.minimum(np.floor(np.arange(H) + age / self.dt + 1e-9).astype(int), H - 1)
        return self._plan[idx].copy()

    def _rollout(self, x0: np.ndarray, controls: np.ndarray) -> np.ndarray:
        """The model's discrete step (f = A x + B u + c at the point itself), speed kept >= 0."""
        xs = np.empty((self.horizon + 1, 4))
        xs[0] = x0
        for k in range(self.horizon):
            A, B, c = self.model.linearize(xs[k], controls[k], self.dt)
            xs[k + 1] = A @ xs[k] + B @ controls[k] + c
            xs[k + 1, 3] = max(0.0, xs[k + 1, 3])
        return xs

    def _linearise_and_set(self, x0, controls, target_arr, prev) -> np.ndarray | None:
        cfg = self.config
        H, dt = self.horizon, self.dt
        xs = np.empty((H + 1, 4))
        xs[0] = x0
        a_vals = np.empty((H, 4, 4))
        b_vals = np.empty((H, 4, 2))
        c_vals = np.empty((H, 4))
        for k in range(H):
            A, B, c = self.model.linearize(xs[k], controls[k], dt)
            a_vals[k], b_vals[k], c_vals[k] = A, B, c
            xs[k + 1] = A @ xs[k] + B @ controls[k] + c
            xs[k + 1, 3] = max(0.0, xs[k + 1, 3])
        if not (np.all(np.isfinite(a_vals)) and np.all(np.isfinite(b_vals)) and np.all(np.isfinite(c_vals))):
            return None
        if np.any(a_vals[:, ~self._a_pattern] != 0) or np.any(b_vals[:, ~self._b_pattern] != 0):
            # A Jacobian entry the probes never saw nonzero: widen the pattern and rebuild once.
            self._a_pattern |= np.any(a_vals != 0, axis=0)
            self._b_pattern |= np.any(b_vals != 0, axis=0)
            self._build()

        tx, ty, tyaw, tv = target_arr
        tv = max(0.0, tv)
        times = dt * np.arange(1, H + 1)
        ctx, sty = math.cos(tyaw), math.sin(tyaw)
        target_xy = np.stack([tx + tv * ctx * times, ty + tv * sty * times], axis=1)
        yaw_bar = xs[1:, 2]
        d_safe = self.length_for_gap_m * (1.0 + cfg.safe_distance_gain_per_mps * tv)
        offset = cfg.heading_blend * d_safe * np.stack([np.cos(yaw_bar) + ctx, np.sin(yaw_bar) + sty], axis=1)
        los = target_xy - xs[1:, 0:2]
        los_norm = np.linalg.norm(los, axis=1, keepdims=True)
        los_unit = np.where(los_norm > 1e-6, los / np.maximum(los_norm, 1e-6), np.array([[ctx, sty]]))
        # Target yaw unwrapped next to the ego's continuous yaw: no 2*pi jumps in the yaw error.
        yaw_ref = unwrap_near(tyaw, float(x0[2]))

        put = self._put
        put("x0", x0)
        put("prev_u", prev)
        for i in range(4):
            put(f"c{i}", c_vals[:, i])
        for i, j in zip(*np.nonzero(self._a_pattern)):
            put(f"A{i}{j}", a_vals[:, i, j])
        for i, m in zip(*np.nonzero(self._b_pattern)):
            put(f"B{i}{m}", b_vals[:, i, m])
        ref_xy = target_xy - offset
        put("ref_x", ref_xy[:, 0])
        put("ref_y", ref_xy[:, 1])
        put("los_x", los_unit[:, 0])
        put("los_y", los_unit[:, 1])
        put("los_offset", np.sum(los_unit * target_xy, axis=1) - d_safe)
        put("yaw_ref", np.full(H, yaw_ref))
        put("v_ref", np.full(H, tv))
        put("yaw_bar", yaw_bar)
        self._theta.value = self._theta_value.copy()
        self._cost_constant = (cfg.position_weight * float(np.sum(ref_xy ** 2)) + cfg.yaw_weight * H * yaw_ref ** 2
                               + cfg.steer_rate_weight * prev[1] ** 2 + cfg.throttle_rate_weight * prev[0] ** 2)
        return xs

    def _put(self, key: str, value) -> None:
        self._theta_value[self._slices[key]] = value

    def _clip_controls(self, u: np.ndarray) -> np.ndarray:
        lo, hi = self.throttle_bounds
        out = u.copy()
        out[:, 0] = np.clip(out[:, 0], lo, hi)
        out[:, 1] = np.clip(out[:, 1], -1.0, 1.0)
        return out

    # ---------------------------------------------------------------------------------- fallback

    def _safe_control(self, ego: EgoState, target: VehicleState | None) -> Control:
        """No plan to fall back on: coast (paper model) or brake moderately (bicycle), steer toward target."""
        lo, hi = self.throttle_bounds
        throttle = lo * self.config.fallback_brake_fraction if lo < 0 else max(lo, 0.0)
        prev_steer = float(self._last_applied[1]) if self._last_applied is not None else 0.0
        steer = 0.0
        values = [ego.x, ego.y, ego.yaw, ego.v] + ([target.x, target.y] if target is not None else [])
        if target is not None and np.all(np.isfinite(values)):
            bearing_error = float(wrap_angle(math.atan2(target.y - ego.y, target.x - ego.x) - ego.yaw))
            _, B, _ = self.model.linearize(np.array([ego.x, ego.y, ego.yaw, max(ego.v, 0.0)]),
                                           np.array([0.0, 0.0]), self.dt)
            yaw_rate_per_steer = abs(B[2, 1]) / self.dt
            # Turn the bearing error away in about a second.
            steer = bearing_error / max(yaw_rate_per_steer, 1e-3) if math.isfinite(yaw_rate_per_steer) else 0.0
        if not math.isfinite(steer):
            steer = 0.0
        max_step = self.config.max_steer_rate_per_s * self.step_s
        steer = float(np.clip(np.clip(steer, prev_steer - max_step, prev_steer + max_step), -1.0, 1.0))
        return Control(throttle=float(throttle), steer=steer)

    def _remember_fallback(self, control: Control) -> None:
        self._last_applied = np.array([control.throttle, control.steer])

    def _fallback(self, ego, target, status, t_start, solver_time, solver_iters) -> MPCResult:
        self.failures += 1
        H = self.horizon
        plan_left = self._plan is not None and self._plan_age_s + self.step_s < H * self.dt - 1e-9
        if plan_left:
            controls = self._initial_guess(self._last_applied if self._last_applied is not None else np.zeros(2))
            self._plan_age_s += self.step_s  # keep consuming the same plan on repeated failures
            control = Control(throttle=float(controls[0, 0]), steer=float(controls[0, 1]))
        else:
            self._plan = None
            control = self._safe_control(ego, target)
            controls = np.tile([control.throttle, control.steer], (H, 1))
        self._remember_fallback(control)
        x0 = np.array([ego.x, ego.y, ego.yaw, max(0.0, ego.v) if math.isfinite(ego.v) else 0.0])
        states = self._rollout(x0, controls) if np.all(np.isfinite(x0)) else np.full((H + 1, 4), np.nan)
        result = MPCResult(
            control=control, controls=controls, predicted_states=states, status=status, ok=False,
            cost=float("nan"), solve_time_s=time.perf_counter() - t_start, solver_time_s=solver_time,
            iterations=solver_iters, fallback=True)
        self.last_result = result
        return result
