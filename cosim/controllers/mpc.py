"""LTV-MPC toward a point d_safe behind the target, as a convex QP.

Two references: "trail" (default), the point d_safe behind the target along the path it drove, and
"paper" (Sec. III-A), the point w2 d_safe (h_ego + h_target) behind its centre. The released code
solves the nonconvex single-shooting problem with SLSQP (~36 ms a solve). Here the ego dynamics and
the (heading-dependent) reference point are linearised around the previous plan shifted by one step
and rolled out from the current state; the QP is built once as a DPP cvxpy problem whose data sit in
one packed Parameter, and each step only that Parameter changes before a Clarabel re-solve. Optional
SQP iterations re-linearise around the new plan, with a backtracking line search on the nonlinear
cost. docs/mpc.md has the formulation, the measured episodes and timings.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from ..ego import Control, EgoState
from ..errors import SolverError
from ..geometry import unwrap_near, wrap_angle
from ..interfaces import Controller
from ..world import Observation, VehicleState
from .config import MPCConfig

_OK_STATUSES = ("optimal", "optimal_inaccurate")
# Random linearisation points used to find which Jacobian entries can be nonzero.
_PATTERN_PROBES = 24
# Step fractions tried by the SQP line search (iterations after the first).
_LINE_SEARCH_STEPS = (1.0, 0.5, 0.25)
# L1 weight on drive + brake (split throttle): only breaks the tie so that one of them is zero.
_SPLIT_THROTTLE_L1 = 1e-3
# Stopping-distance table: speeds 0.._MAX in steps of _STEP, each simulated for at most _HORIZON.
_STOP_TABLE_MAX_MPS = 40.0
_STOP_TABLE_STEP_MPS = 1.0
_STOP_TABLE_HORIZON_S = 60.0
# Bearing error (rad) the no-plan fallback turns away in this many seconds.
_FALLBACK_TURN_S = 1.0
# Trail reference: the trail is seeded with the ego's position when the target is this close (the
# ego starts behind it on its lane), restarted when the target jumps farther than _TRAIL_JUMP_M in one
# step (a new episode without reset, a perception outlier), and trimmed to _TRAIL_KEEP_M of path.
# The clearance term counts a target whose footprint comes within this much of the ego's side.
_LANE_MARGIN_M = 0.5
# With target_brake_mps2, the follow distance is this much beyond the gap the clearance term keeps,
# so that steady following does not ride on the clearance's L1 kink.
_FOLLOW_MARGIN_M = 1.5
_TRAIL_SEED_MAX_M = 50.0
_TRAIL_JUMP_M = 20.0
_TRAIL_KEEP_M = 150.0
_TRAIL_TANGENT_HALF_M = 0.75  # the reference yaw is the chord's direction over +-this much trail


@dataclass(frozen=True)
class MPCResult:
    control: Control  # first step of the plan, to hold for one simulation step
    controls: np.ndarray  # (H, 2) throttle, steer
    predicted_states: np.ndarray  # (H+1, 4) x, y, yaw, v as the linearised model predicts them
    status: str  # cvxpy status of the last accepted QP, or "fallback: <why>"
    ok: bool
    cost: float  # QP objective of the accepted plan (nan on fallback)
    solve_time_s: float  # wall time of the whole solve(): linearisation, parameters, cvxpy, Clarabel
    solver_time_s: float  # Clarabel's own time, summed over the QPs of this solve
    iterations: int  # Clarabel iterations, summed over the QPs of this solve
    fallback: bool
    qp_solves: int = 0  # QPs solved this call (1 + extra SQP iterations)


@dataclass(frozen=True)
class _Reference:
    """The target's predicted motion over the horizon and what the cost derives from it."""

    target_xy: np.ndarray  # (H, 2)
    heading: np.ndarray  # (2,) unit vector of the target's heading
    yaw: np.ndarray  # (H,) yaw reference, unwrapped next to the ego's continuous yaw
    speed: np.ndarray  # (H,) predicted target speed, v_ref
    accel: float  # acceleration used in the prediction (0 for constant velocity)
    d_safe: np.ndarray  # (H,) L (1 + w1 v_ref)
    half_size: tuple[float, float]  # the target's half length and half width
    # Trail reference: the fixed points to follow and their distance to the predicted target (what
    # the range term keeps). None for the paper's point, which moves with the ego's heading.
    point_xy: np.ndarray | None = None
    range_m: np.ndarray | None = None
    speed_ref: np.ndarray | None = None  # (H,) the ego's speed reference (default: the target's speed)

    @property
    def range_target(self) -> np.ndarray:
        return self.d_safe if self.range_m is None else self.range_m

    @property
    def ego_speed(self) -> np.ndarray:
        return self.speed if self.speed_ref is None else self.speed_ref


class MPCDiagnostics(Controller):
    """info() and episode_stats() of a controller that keeps `last_result` (an MPCResult) and `failures`."""

    last_result: "MPCResult | None" = None
    failures: int = 0

    def info(self) -> dict:
        """mpc_ok goes to the log; the *_ms timings to timings.json (nan when nothing was solved)."""
        r = self.last_result
        if r is None:
            return {"mpc_ok": True, "mpc_step_ms": math.nan, "solver_ms": math.nan}
        return {"mpc_ok": bool(r.ok), "mpc_step_ms": r.solve_time_s * 1e3, "solver_ms": r.solver_time_s * 1e3}

    def episode_stats(self) -> dict:
        return {"mpc_failures": int(self.failures)}


class MPCController(MPCDiagnostics):
    """act(observation) -> Control with a linearised MPC; solve() returns the whole plan.

    `model` is a PaperModel or BicycleModel (throttle_bounds, length_m, linearize(x, u, dt)).
    The MPC's own dt (config.dt_s) may differ from the simulation step `step_s`: the first planned
    control is held for one simulation step and next time the plan is advanced by step_s.
    """

    def __init__(self, model, config: MPCConfig = MPCConfig(), step_s: float = 0.1, width_m: float = 1.9):
        """`width_m`: the ego's width (the clearance term's footprint; the models know only its length)."""
        if not step_s > 0:
            raise ValueError(f"step_s must be > 0, got {step_s}")
        import cvxpy as cp  # heavy: imported only when an MPC is built

        self._cp = cp
        self.model = model
        self.config = config
        self.step_s = float(step_s)
        self.horizon = config.horizon_steps
        self.dt = config.dt_s
        self.throttle_bounds = (float(model.throttle_bounds[0]), float(model.throttle_bounds[1]))
        self.gap_length_m = config.safe_distance_length_m or float(model.length_m)
        self.half_size = (0.5 * float(model.length_m), 0.5 * float(width_m))
        self._target_length_m = 4.7  # until a target is seen (follow_distance_m before the first solve)
        self.steer_rate_per_s = min(config.max_steer_rate_per_s, _model_steer_rate_limit(model))
        self._a_pattern, self._b_pattern = self._probe_pattern()
        self._split_throttle = self.throttle_bounds[0] < 0
        self._drive_gain, self._brake_gain = self._nominal_throttle_gains()
        self._stop_speeds, self._stop_distances = self._stopping_table()
        self._build()
        self.failures = 0
        self.last_result: MPCResult | None = None
        self.reset()

    # ------------------------------------------------------------------------------------ public

    def reset(self) -> None:
        """Forget the previous plan and command (a new episode). `failures` keeps counting."""
        self._plan: np.ndarray | None = None  # (H, 2) controls of the last accepted plan
        self._plan_age_s = 0.0  # simulation time consumed from that plan by fallbacks since it was made
        self._last_applied: np.ndarray | None = None  # (2,) the last command returned
        self._trail = _Trail(self.config.trail_spacing_m)  # the target's recent path (trail reference)

    def follow_distance_m(self, target_speed_mps):
        """The centre gap the MPC aims for: d_safe = L (1 + w1 v_ref), or, with target_brake_mps2 > 0,
        the gap the clearance term keeps at equal speeds if that is longer (a brakeless ego needs
        room to coast to a stop behind a braking target). Scalar or array."""
        cfg = self.config
        v = np.maximum(0.0, np.asarray(target_speed_mps, dtype=float))
        d_safe = self.gap_length_m * (1.0 + cfg.safe_distance_gain_per_mps * v)
        if cfg.target_brake_mps2 > 0:
            in_line = self.half_size[0] + 0.5 * self._target_length_m + cfg.clearance_m
            d_safe = np.maximum(d_safe, in_line + _FOLLOW_MARGIN_M + self._stopping_distance(v)[0] - v ** 2 / (2.0 * cfg.target_brake_mps2))
        return float(d_safe) if d_safe.ndim == 0 else d_safe

    def is_dpp(self) -> bool:
        return bool(self._problem.is_dcp(dpp=True))

    def act(self, obs: Observation) -> Control:
        if obs.target_estimate is None:
            lo, _ = self.throttle_bounds
            throttle = lo * self.config.fallback_brake_fraction if lo < 0 else 0.0
            control = Control(throttle=float(throttle), steer=0.0)
            self._plan = None  # what we apply now is not that plan any more
            self._last_applied = np.array([control.throttle, control.steer])
            self.last_result = None  # no solve this step
            return control
        return self.solve(obs.ego, obs.target_estimate).control

    def solve(self, ego: EgoState, target: VehicleState) -> MPCResult:
        t_start = time.perf_counter()
        x0 = np.array([ego.x, ego.y, ego.yaw, ego.v], dtype=float)
        target_arr = np.array([target.x, target.y, target.yaw, target.v], dtype=float)
        if not (np.all(np.isfinite(x0)) and np.all(np.isfinite(target_arr))):
            return self._fallback(ego, target, "fallback: non-finite input", t_start, 0.0, 0, 0)
        x0[3] = max(0.0, x0[3])
        target_length = float(target.length_m) if math.isfinite(target.length_m) and target.length_m > 0 \
            else float(self.model.length_m)
        self._target_length_m = target_length
        target_width = float(target.width_m) if math.isfinite(target.width_m) and target.width_m > 0 else 1.9
        accel = float(target.accel_mps2) if math.isfinite(target.accel_mps2) else 0.0
        if self.config.reference == "trail":
            self._trail.add(target_arr, x0[:3])
        prev = self._previous_command(ego)
        cold = self._plan is None
        n_qp = max(self.config.sqp_iterations, self.config.cold_start_sqp_iterations if cold else 1)
        controls = self._initial_guess(prev)
        ref = self._reference(target_arr, float(x0[2]), (target_length, target_width), accel)

        accepted = None  # (controls, states, status, cost)
        current_cost = math.inf
        solver_time, solver_iters, qp_solves, status = 0.0, 0, 0, ""
        iteration = -1
        while iteration + 1 < n_qp:
            iteration += 1
            xs = self._linearise_and_set(x0, controls, ref, prev)
            if xs is None:
                status = "non-finite linearisation"
                break
            qp_solves += 1
            try:
                self._problem.solve(solver=self._cp.CLARABEL, warm_start=True, ignore_dpp=False,
                                    **self._solver_opts)
                status = str(self._problem.status)
                stats = self._problem.solver_stats
                solver_time += float(stats.solve_time or 0.0)
                solver_iters += int(stats.num_iters or 0)
            except (self._cp.SolverError, ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
                status = f"solver error: {type(exc).__name__}"
            if status not in _OK_STATUSES:
                break
            throttle = np.asarray(self._drive.value, dtype=float)
            if self._brake is not None:
                throttle = throttle - np.asarray(self._brake.value, dtype=float)
            u_qp = np.stack([throttle, np.asarray(self._steer.value, dtype=float)], axis=1)
            x_qp = np.stack([np.asarray(x.value, dtype=float) for x in self._states], axis=1)
            if not (np.all(np.isfinite(u_qp)) and np.all(np.isfinite(x_qp))):
                status = "non-finite solution"
                break
            u_qp = self._clip_controls(u_qp)
            qp_cost = float(self._problem.value) + self._cost_constant
            if iteration == 0:
                # Real-time iteration: the first QP is always taken in full.
                accepted = (u_qp, x_qp, status, qp_cost)
                controls = u_qp
                limit = self.config.relinearise_yaw_rad
                if n_qp == 1 and limit > 0 and np.max(np.abs(x_qp[:, 2] - xs[:, 2])) > limit:
                    # The plan turned far from where the model was linearised (fast, lagging: the
                    # yaw-position coupling is then off and one QP swings from side to side).
                    n_qp = max(2, self.config.cold_start_sqp_iterations)
                if n_qp > 1:
                    current_cost = self._nonlinear_cost(self._rollout(x0, u_qp), u_qp, ref, prev)
                continue
            # Later iterations: Gauss-Newton SQP overshoots when the residuals are large, so
            # shorten the step until the nonlinear cost goes down; stop when it does not.
            step = self._line_search(x0, controls, u_qp, ref, prev, current_cost)
            if step is None:
                break
            alpha, new_cost = step
            # Linear in the controls around the same linearisation: blending states is exact.
            accepted = (controls + alpha * (u_qp - controls), xs + alpha * (x_qp - xs), status, qp_cost)
            controls, current_cost = accepted[0], new_cost
        if accepted is None:
            return self._fallback(ego, target, f"fallback: {status}", t_start, solver_time, solver_iters, qp_solves)

        controls, predicted, status, cost = accepted
        self._plan = controls.copy()
        self._plan_age_s = 0.0
        self._last_applied = controls[0].copy()
        result = MPCResult(
            control=Control(throttle=float(controls[0, 0]), steer=float(controls[0, 1])),
            controls=controls, predicted_states=predicted, status=status, ok=True, cost=cost,
            solve_time_s=time.perf_counter() - t_start, solver_time_s=solver_time,
            iterations=solver_iters, fallback=False, qp_solves=qp_solves)
        self.last_result = result
        return result

    # ------------------------------------------------------------------------------ construction

    def _probe_pattern(self):
        """Which Jacobian entries can be nonzero; the QP multiplies only those (fewer parameters)."""
        rng = np.random.default_rng(0)
        lo, hi = self.throttle_bounds
        a_nonzero = np.zeros((4, 4), dtype=bool)
        b_nonzero = np.zeros((4, 2), dtype=bool)
        for _ in range(_PATTERN_PROBES):
            x = np.array([rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-np.pi, np.pi), rng.uniform(0.5, 30)])
            u = np.array([rng.uniform(lo, hi), rng.uniform(-1, 1)])
            A, B, _ = self.model.linearize(x, u, self.dt)
            a_nonzero |= np.asarray(A) != 0
            b_nonzero |= np.asarray(B) != 0
        return a_nonzero, b_nonzero

    def _nominal_throttle_gains(self) -> tuple[float, float]:
        """d v' / d throttle for half throttle and for half brake at a typical speed."""
        x = np.array([0.0, 0.0, 0.0, 5.0])
        drive = abs(float(self.model.linearize(x, np.array([0.5 * self.throttle_bounds[1], 0.0]), self.dt)[1][3, 0]))
        if not self._split_throttle:
            return drive, drive
        brake = abs(float(self.model.linearize(x, np.array([0.5 * self.throttle_bounds[0], 0.0]), self.dt)[1][3, 0]))
        if not (drive > 0 and brake > 0):
            raise SolverError(f"{type(self.model).__name__}: throttle has no effect on speed")
        return drive, brake

    def _stopping_table(self):
        """Distance the ego needs to stop from each speed at its lowest throttle (model.step itself)."""
        speeds = np.arange(0.0, _STOP_TABLE_MAX_MPS + 1e-9, _STOP_TABLE_STEP_MPS)
        lowest = Control(throttle=self.throttle_bounds[0], steer=0.0)
        distances = np.zeros_like(speeds)
        for i, speed in enumerate(speeds[1:], start=1):
            state, travelled = EgoState(0.0, 0.0, 0.0, float(speed)), 0.0
            for _ in range(int(_STOP_TABLE_HORIZON_S / self.dt)):
                state = self.model.step(state, lowest, self.dt)
                travelled = state.x
                if state.v < 0.01:
                    break
            distances[i] = travelled
        return speeds, distances

    def _stopping_distance(self, speed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Stopping distance and its slope d s / d v at each speed (piecewise linear in the table)."""
        speed = np.asarray(speed, dtype=float)
        dist = np.interp(speed, self._stop_speeds, self._stop_distances)
        idx = np.clip(np.searchsorted(self._stop_speeds, speed, side="right") - 1, 0, len(self._stop_speeds) - 2)
        slope = (self._stop_distances[idx + 1] - self._stop_distances[idx]) / _STOP_TABLE_STEP_MPS
        beyond = speed > self._stop_speeds[-1]
        dist = np.where(beyond, self._stop_distances[-1] + slope * (speed - self._stop_speeds[-1]), dist)
        return dist, slope

    def _clearance_terms(self, ego_xy: np.ndarray, ego_heading: np.ndarray, ref: _Reference):
        """Per step: whether the clearance applies, the gap at which the footprints are clearance_m
        apart, how far the target moves before it stops (braking at target_brake_mps2, or as the ego
        would with 0; sooner if it is braking harder now), the gap now and the direction in which
        moving the ego shrinks it.

        Paper reference: in the frame of the ego's heading h, while the target is in the ego's lane
        ahead (its footprint within the ego's half width plus _LANE_MARGIN_M sideways, not behind);
        the target's motion counts along h, negative when it comes toward the ego (a U-turn), so that
        the gap kept grows. Trail reference: the gap is the arc distance along the trail (the ego
        drives it), from the ego's nearest trail point to the predicted target, always applied; a
        target whose centre stops while it turns round shortens it as the ego comes on."""
        cfg = self.config
        if ref.point_xy is not None:
            arc, tangent = self._trail.project(ego_xy, ref.heading)
            travelled = (ref.target_xy - self._trail.current_xy) @ ref.heading
            min_gap = self.half_size[0] + ref.half_size[0] + cfg.clearance_m
            return (np.ones(len(ego_xy), dtype=bool), min_gap, self._target_stop(ref.speed, ref.accel),
                    travelled - arc, tangent)
        rel = ref.target_xy - ego_xy
        ahead = np.sum(rel * ego_heading, axis=1)
        side = ego_heading[:, 0] * rel[:, 1] - ego_heading[:, 1] * rel[:, 0]
        cos = ego_heading @ ref.heading  # the target's heading in the ego's frame
        sin = ego_heading[:, 0] * ref.heading[1] - ego_heading[:, 1] * ref.heading[0]
        (ego_half_length, ego_half_width), (half_length, half_width) = self.half_size, ref.half_size
        target_along = half_length * np.abs(cos) + half_width * np.abs(sin)
        target_across = half_length * np.abs(sin) + half_width * np.abs(cos)
        active = (np.abs(side) < ego_half_width + target_across + _LANE_MARGIN_M) & (ahead > -ego_half_length)
        min_gap = ego_half_length + target_along + cfg.clearance_m
        along = ref.speed * cos
        return active, min_gap, np.sign(along) * self._target_stop(np.abs(along), ref.accel), ahead, ego_heading

    def _target_stop(self, speed: np.ndarray, accel: float = 0.0) -> np.ndarray:
        """The target's stopping distance from `speed` (see _clearance_terms)."""
        brake = self.config.target_brake_mps2
        own = speed ** 2 / (2.0 * brake) if brake > 0 else self._stopping_distance(speed)[0]
        return np.minimum(own, speed ** 2 / (2.0 * -accel)) if accel < 0 else own

    def _build(self) -> None:
        """The QP, built once. Per solve only the packed parameter vector changes.

        The layout is chosen for cvxpy's per-solve overhead, which exceeds Clarabel's own time here:
        - one Variable per state/control channel, so quadratic costs are quad_forms or sum_squares of
          bare Variables with constant matrices (cvxpy adds no auxiliary variables for those);
        - parameter-dependent linear cost terms sit in one scalar variable, so the objective cvxpy
          re-evaluates after each solve has a handful of nodes;
        - all equalities in one constraint and all inequalities in another (duals unpack per object);
        - one packed Parameter (cvxpy validates each Parameter on assignment).
        """
        cp = self._cp
        cfg = self.config
        H = self.horizon
        states = [cp.Variable(H + 1, name=n) for n in ("x", "y", "yaw", "v")]
        steer = cp.Variable(H, name="steer")
        self._states, self._steer = states, steer
        px, py, yaw, v = states
        lo, hi = self.throttle_bounds
        if self._split_throttle:
            # throttle = drive - brake, each >= 0 with its own gain: a kinked throttle map (the
            # bicycle's 3.5 vs 8 m/s^2) is then exact instead of linearised at the kink, where the
            # gain used would flip with the sign of the planned throttle and the throttle with it.
            self._drive = cp.Variable(H, name="drive")
            self._brake = cp.Variable(H, name="brake")
            thr = self._drive - self._brake
            # Rate cost on the acceleration it asks for (nominal gains), so that pressing both at
            # once never pays; a tiny L1 on both picks the one that is pressed alone.
            accel_like = self._drive - (self._brake_gain / self._drive_gain) * self._brake
        else:
            self._drive, self._brake = cp.Variable(H, name="throttle"), None
            thr = accel_like = self._drive

        a_keys = [(int(i), int(j)) for i, j in zip(*np.nonzero(self._a_pattern))]
        b_keys = [(int(i), int(m)) for i, m in zip(*np.nonzero(self._b_pattern))]
        brake_keys = [(i, m) for i, m in b_keys if m == 0] if self._split_throttle else []
        sizes = {"x0": 4, "prev_u": 2, **{f"c{i}": H for i in range(4)},
                 **{f"A{i}{j}": H for i, j in a_keys}, **{f"B{i}{m}": H for i, m in b_keys},
                 **{f"Bbrake{i}": H for i, _ in brake_keys},
                 "pe_x": 2 * H, "pe_y": 2 * H, "pe_yaw": 2 * H, "pe_offset": 2 * H,
                 "los_x": H, "los_y": H, "los_offset": H, "clear_x": H, "clear_y": H, "clearance_rhs": H, "stop_slope": H, "yaw_ref": H, "v_ref": H, "yaw_bar": H}
        self._slices: dict[str, slice] = {}
        start = 0
        for key, size in sizes.items():
            self._slices[key] = slice(start, start + size)
            start += size
        self._theta = cp.Parameter(start, name="mpc_data")
        self._theta_value = np.zeros(start)
        p = {key: self._theta[sl] for key, sl in self._slices.items()}

        # Dynamics x_{k+1} = A_k x_k + B_k u_k + c_k, one channel at a time, known-zero entries left out.
        equalities = [cp.hstack(states)[:: H + 1] - p["x0"]]  # element 0 of each channel
        for i in range(4):
            rhs = p[f"c{i}"]
            for r, j in a_keys:
                if r == i:
                    rhs = rhs + cp.multiply(p[f"A{r}{j}"], states[j][:-1])
            for r, m in b_keys:
                if r == i:
                    rhs = rhs + cp.multiply(p[f"B{r}{m}"], self._drive if m == 0 else steer)
            for r, _ in brake_keys:
                if r == i:
                    rhs = rhs - cp.multiply(p[f"Bbrake{r}"], self._brake)
            equalities.append(states[i][1:] - rhs)

        d_steer = steer - cp.hstack([p["prev_u"][1:2], steer[:-1]])
        steer_step_max = np.full(H, self.steer_rate_per_s * self.dt)
        steer_step_max[0] = self.steer_rate_per_s * self.step_s  # applied commands change every step_s
        if self._split_throttle:
            throttle_bounds = [-self._drive, self._drive - hi, -self._brake, self._brake + lo]
        else:
            throttle_bounds = [lo - thr, thr - hi]
        inequalities = throttle_bounds + [  # each expression <= 0
            -1.0 - steer, steer - 1.0,
            d_steer - steer_step_max, -d_steer - steer_step_max,
            -v[1:],
        ]
        if cfg.trust_region_yaw_rad > 0:
            yaw_dev = yaw[1:] - p["yaw_bar"]
            inequalities += [yaw_dev - cfg.trust_region_yaw_rad, -yaw_dev - cfg.trust_region_yaw_rad]
        speed_error_bound = cp.Variable(H, name="speed_error_bound")  # epigraph of |v - v_ref|
        inequalities += [v[1:] - p["v_ref"] - speed_error_bound, p["v_ref"] - v[1:] - speed_error_bound]

        # The point d_safe behind the target moves with the ego's heading (D uses it), linearised
        # around the planned yaw: the QP sees that turning shifts its own reference. The error
        # p - r(yaw) is taken along two axes per step, each row scaled by the square root of its
        # weight: x and y for the paper's point, along and across the trail for the trail's. So each
        # row is pe_x x + pe_y y + pe_yaw yaw - pe_offset (products of parameters are not DPP).
        position_error = cp.Variable(2 * H, name="position_error")
        equalities.append(position_error - (
            cp.multiply(p["pe_x"], cp.hstack([px[1:], px[1:]])) + cp.multiply(p["pe_y"], cp.hstack([py[1:], py[1:]]))
            + cp.multiply(p["pe_yaw"], cp.hstack([yaw[1:], yaw[1:]])) - p["pe_offset"]))
        # sum_k w (s_k - r_k)^2 = w s'Ms - 2 w r's + w r'r: the quadratic part on the Variable, the
        # linear part in `linear_cost`, the constant r'r added back in numpy (_cost_constant).
        # Dense matrices: cvxpy re-evaluates the objective after every solve and dense is faster there.
        future = np.diag(np.r_[0.0, np.ones(H)])  # k = 1..H; k = 0 is fixed by x0
        diff = np.eye(H) - np.eye(H, k=-1)  # first differences; row 0 is completed by prev_u
        rate_form = diff.T @ diff
        linear_cost = cp.Variable(name="linear_cost")
        equalities.append(cp.reshape(
            linear_cost
            + 2 * cfg.yaw_weight * (p["yaw_ref"] @ yaw[1:])
            + 2 * cfg.steer_rate_weight * (p["prev_u"][1] * steer[0])
            + 2 * cfg.throttle_rate_weight * (p["prev_u"][0] * accel_like[0]), (1,), order="C"))
        cost = (cp.sum_squares(position_error)
                + cfg.yaw_weight * cp.quad_form(yaw, future)
                + cfg.velocity_weight * cp.sum(speed_error_bound)
                + cfg.steer_rate_weight * cp.quad_form(steer, rate_form)
                + linear_cost)
        if self._split_throttle:
            throttle_rate = cp.Variable(H, name="accel_like")  # a bare Variable for the quad_form
            equalities.append(throttle_rate - accel_like)
            cost = (cost + cfg.throttle_rate_weight * cp.quad_form(throttle_rate, rate_form)
                    + _SPLIT_THROTTLE_L1 * cp.sum(self._drive + self._brake))
        else:
            cost = cost + cfg.throttle_rate_weight * cp.quad_form(self._drive, rate_form)
        along_los = cp.multiply(p["los_x"], px[1:]) + cp.multiply(p["los_y"], py[1:])
        if cfg.range_weight > 0:
            # The released code's (|p_ref - p| - d_safe)^2, linearised along the planned line of sight.
            range_error = cp.Variable(H, name="range_error")
            equalities.append(range_error - (along_los - p["los_offset"]))
            cost = cost + cfg.range_weight * cp.sum_squares(range_error)
        if cfg.clearance_weight > 0:
            # While the target is in the ego's lane ahead (at the planned pose), the gap along the
            # planned heading h_k, h_k.(p_target,k - p_k) >= min_gap_k + s_stop(v_k) - s_target,k: the
            # footprints stay clearance_m apart even if both then stop, the ego the way it can, the
            # target at target_brake_mps2 from its speed along h_k. Along the heading, not the line of
            # sight: a brakeless ego could otherwise gain gap by steering off its path. s_stop is
            # linearised around the planned speed; steps with the target out of the lane get zero
            # rows. Soft with an exact L1 penalty: without a brake it cannot always hold.
            clearance_slack = cp.Variable(H, name="clearance_slack")
            along_heading = cp.multiply(p["clear_x"], px[1:]) + cp.multiply(p["clear_y"], py[1:])
            inequalities += [p["clearance_rhs"] + along_heading + cp.multiply(p["stop_slope"], v[1:])
                             - clearance_slack, -clearance_slack]
            cost = cost + cfg.clearance_weight * cp.sum(clearance_slack)
        self._problem = cp.Problem(cp.Minimize(cost), [cp.hstack(equalities) == 0, cp.hstack(inequalities) <= 0])
        if not self._problem.is_dcp(dpp=True):
            raise SolverError("MPC problem is not DPP; every solve would recompile it")
        # Presolve off keeps Clarabel's data-update path (no re-allocation between solves).
        # Iterative refinement off: ~0.4 ms less per solve, identical closed loops (docs/mpc.md).
        self._solver_opts = {"presolve_enable": False, "iterative_refinement_enable": False}

    # --------------------------------------------------------------------------------- each step

    def _reference(self, target_arr: np.ndarray, ego_yaw: float, target_size_m: tuple[float, float],
                   target_accel_mps2: float) -> _Reference:
        """Target prediction along its current heading: constant speed (released code), or with
        config.target_prediction = "constant_acceleration" its reported acceleration until it stops.
        With the trail reference, the points d_safe behind the predicted target along its trail."""
        tx, ty, tyaw, tv = target_arr
        tv = max(0.0, float(tv))
        accel = target_accel_mps2 if self.config.target_prediction == "constant_acceleration" else 0.0
        heading = np.array([math.cos(tyaw), math.sin(tyaw)])
        times = self.dt * np.arange(1, self.horizon + 1)
        if accel < 0 and tv > 0:
            moving = np.minimum(times, tv / -accel)  # it stops and stays
            travelled = tv * moving + 0.5 * accel * moving ** 2
        else:
            travelled = tv * times + 0.5 * accel * times ** 2
        speed = np.maximum(0.0, tv + accel * times)
        d_safe = self.follow_distance_m(speed)
        target_xy = np.array([tx, ty]) + travelled[:, None] * heading
        half_size = (0.5 * target_size_m[0], 0.5 * target_size_m[1])
        target_yaw = unwrap_near(float(tyaw), ego_yaw)  # no 2*pi jumps in the yaw error
        if self.config.reference == "paper":
            return _Reference(target_xy=target_xy, heading=heading, yaw=np.full(self.horizon, target_yaw),
                              speed=speed, accel=accel, d_safe=d_safe, half_size=half_size)
        # Beyond the trail's end (d_safe shorter than the predicted travel) it goes on straight ahead.
        points, yaws, trail_speed = self._trail.points_behind(travelled - d_safe, heading, float(tyaw))
        yaws = np.array([unwrap_near(float(y), ego_yaw) for y in yaws])
        # The ego is to drive no faster than the target drove where the ego will be (so it does not
        # take a bend faster than the target did) nor than the target's speed now (to keep the gap).
        speed_ref = np.where(np.isnan(trail_speed), speed, np.minimum(trail_speed, speed))
        return _Reference(target_xy=target_xy, heading=heading, yaw=yaws, speed=speed, accel=accel,
                          speed_ref=speed_ref,
                          d_safe=d_safe, half_size=half_size, point_xy=points,
                          range_m=np.linalg.norm(target_xy - points, axis=1))

    def _previous_command(self, ego: EgoState) -> np.ndarray:
        """Throttle and steer in force now: the last command, else the wheel angle the state reports."""
        if self._last_applied is not None:
            return self._last_applied.copy()
        lo, hi = self.throttle_bounds
        steer = 0.0
        scale = _steer_rad_per_unit(self.model)
        if scale and math.isfinite(ego.steer_rad):
            steer = float(np.clip(ego.steer_rad / scale, -1.0, 1.0))
        return np.array([min(max(0.0, lo), hi), steer])

    def _initial_guess(self, prev: np.ndarray) -> np.ndarray:
        """The last plan advanced by one more simulation step (zero-order hold), else hold prev."""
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

    def _linearise_and_set(self, x0, controls, ref: _Reference, prev) -> np.ndarray | None:
        """Roll out `controls`, linearise along it, write every QP parameter. Returns the rollout."""
        cfg = self.config
        H, dt = self.horizon, self.dt
        xs = np.empty((H + 1, 4))
        xs[0] = x0
        a_vals = np.empty((H, 4, 4))
        b_vals = np.empty((H, 4, 2))
        c_vals = np.empty((H, 4))
        brake_vals = np.zeros((H, 4))  # split throttle: B's throttle column on the brake side
        lo, hi = self.throttle_bounds
        for k in range(H):
            A, B, c = self.model.linearize(xs[k], controls[k], dt)
            a_vals[k], b_vals[k], c_vals[k] = A, B, c
            if self._split_throttle:
                # c is consistent with either side: at u_bar only the side it lies on is nonzero.
                other = np.array([0.5 * (lo if controls[k, 0] >= 0 else hi), controls[k, 1]])
                B_other = self.model.linearize(xs[k], other, dt)[1]
                if controls[k, 0] >= 0:
                    brake_vals[k] = B_other[:, 0]
                else:
                    brake_vals[k] = B[:, 0]
                    b_vals[k, :, 0] = B_other[:, 0]
            xs[k + 1] = A @ xs[k] + B @ controls[k] + c
            xs[k + 1, 3] = max(0.0, xs[k + 1, 3])
        if not (np.all(np.isfinite(a_vals)) and np.all(np.isfinite(b_vals)) and np.all(np.isfinite(c_vals))
                and np.all(np.isfinite(brake_vals))):
            return None
        if np.any(a_vals[:, ~self._a_pattern] != 0) or np.any(b_vals[:, ~self._b_pattern] != 0):
            # A Jacobian entry the probes never saw nonzero: widen the pattern and rebuild.
            self._a_pattern |= np.any(a_vals != 0, axis=0)
            self._b_pattern |= np.any(b_vals != 0, axis=0)
            self._build()

        yaw_bar = xs[1:, 2]
        ego_heading = np.stack([np.cos(yaw_bar), np.sin(yaw_bar)], axis=1)
        if ref.point_xy is None:
            blend = cfg.heading_blend * ref.d_safe[:, None]
            # r(yaw) = p_target - w2 d_safe (h_ego(yaw) + h_ref) ~ r(yaw_bar) + dr/dyaw (yaw - yaw_bar)
            ref_xy = ref.target_xy - blend * (ego_heading + ref.heading)
            dref_dyaw = blend * np.stack([ego_heading[:, 1], -ego_heading[:, 0]], axis=1)
        else:  # trail points do not move with the ego
            ref_xy, dref_dyaw = ref.point_xy, np.zeros((H, 2))
        ref_at_zero_yaw = ref_xy - dref_dyaw * yaw_bar[:, None]
        los = ref.target_xy - xs[1:, 0:2]
        los_norm = np.linalg.norm(los, axis=1, keepdims=True)
        los_unit = np.where(los_norm > 1e-6, los / np.maximum(los_norm, 1e-6), ref.heading[None, :])

        put = self._put
        put("x0", x0)
        prev_rate = np.array([self._accel_like(prev[0]), prev[1]])
        put("prev_u", prev_rate)
        for i in range(4):
            put(f"c{i}", c_vals[:, i])
        for i, j in zip(*np.nonzero(self._a_pattern)):
            put(f"A{i}{j}", a_vals[:, i, j])
        for i, m in zip(*np.nonzero(self._b_pattern)):
            put(f"B{i}{m}", b_vals[:, i, m])
            if self._split_throttle and m == 0:
                put(f"Bbrake{i}", brake_vals[:, i])
        axes, scale = self._error_axes(ref)  # (H, 2, 2) unit axes per step, (2,) sqrt weights
        rows = axes * scale[None, :, None]  # row i of step k: scale_i * axis_i
        put("pe_x", rows[:, :, 0].T.ravel())
        put("pe_y", rows[:, :, 1].T.ravel())
        put("pe_yaw", -np.einsum("kij,kj->ik", rows, dref_dyaw).ravel())
        put("pe_offset", np.einsum("kij,kj->ik", rows, ref_at_zero_yaw).ravel())
        put("los_x", los_unit[:, 0])
        put("los_y", los_unit[:, 1])
        along_target = np.sum(los_unit * ref.target_xy, axis=1)
        put("los_offset", along_target - ref.range_target)
        stop_bar, stop_slope = self._stopping_distance(xs[1:, 3])
        active, min_gap, stop_target, gap, direction = self._clearance_terms(xs[1:, 0:2], ego_heading, ref)
        # gap(p) ~ gap(p_bar) + direction.(p_target - p) - direction.(p_target - p_bar), linear in p
        rhs = (min_gap - gap - np.sum(direction * xs[1:, 0:2], axis=1) - stop_target
               + stop_bar - stop_slope * xs[1:, 3])
        put("clear_x", np.where(active, direction[:, 0], 0.0))
        put("clear_y", np.where(active, direction[:, 1], 0.0))
        put("clearance_rhs", np.where(active, rhs, -1.0))
        put("stop_slope", np.where(active, stop_slope, 0.0))
        put("yaw_ref", ref.yaw)
        put("v_ref", ref.ego_speed)
        put("yaw_bar", yaw_bar)
        self._theta.value = self._theta_value.copy()
        self._cost_constant = (cfg.yaw_weight * float(np.sum(ref.yaw ** 2))
                               + cfg.steer_rate_weight * prev[1] ** 2 + cfg.throttle_rate_weight * prev_rate[0] ** 2)
        return xs

    def _error_axes(self, ref: _Reference) -> tuple[np.ndarray, np.ndarray]:
        """Axes the position error is weighted along, (H, 2, 2), and the square roots of the weights:
        x and y with position_weight (paper); along the trail with position_weight and across it
        with trail_lateral_weight (trail), so that weaving off the trail costs more than lagging."""
        cfg = self.config
        H = self.horizon
        if ref.point_xy is None:
            return np.tile(np.eye(2), (H, 1, 1)), np.sqrt([cfg.position_weight, cfg.position_weight])
        along = np.stack([np.cos(ref.yaw), np.sin(ref.yaw)], axis=1)
        across = np.stack([-along[:, 1], along[:, 0]], axis=1)
        return np.stack([along, across], axis=1), np.sqrt([cfg.position_weight, cfg.trail_lateral_weight])

    def _accel_like(self, throttle):
        """Throttle in drive units: brake scaled by its nominal gain (what the throttle-rate cost sees)."""
        throttle = np.asarray(throttle, dtype=float)
        return np.where(throttle >= 0, throttle, throttle * (self._brake_gain / self._drive_gain))

    def _put(self, key: str, value) -> None:
        self._theta_value[self._slices[key]] = value

    def _clip_controls(self, u: np.ndarray) -> np.ndarray:
        """Clarabel meets bounds to its tolerance only; the plant and the next QP want them exact."""
        lo, hi = self.throttle_bounds
        return np.stack([np.clip(u[:, 0], lo, hi), np.clip(u[:, 1], -1.0, 1.0)], axis=1)

    def _nonlinear_cost(self, xs: np.ndarray, controls: np.ndarray, ref: _Reference, prev: np.ndarray) -> float:
        """The cost the QP approximates, on a nonlinear rollout (for the SQP line search)."""
        cfg = self.config
        pos, yaw, v = xs[1:, 0:2], xs[1:, 2], xs[1:, 3]
        ego_heading = np.stack([np.cos(yaw), np.sin(yaw)], axis=1)
        if ref.point_xy is None:
            point = ref.target_xy - cfg.heading_blend * ref.d_safe[:, None] * (ego_heading + ref.heading)
        else:
            point = ref.point_xy
        los = ref.target_xy - pos
        distance = np.linalg.norm(los, axis=1)
        active, min_gap, stop_target, gap, _ = self._clearance_terms(pos, ego_heading, ref)
        shortfall = min_gap + self._stopping_distance(v)[0] - stop_target - gap
        d_u = np.diff(np.vstack([prev, controls]), axis=0)
        d_u[:, 0] = np.diff(self._accel_like(np.r_[prev[0], controls[:, 0]]))
        axes, scale = self._error_axes(ref)
        return float(np.sum((np.einsum("kij,kj->ki", axes, pos - point) * scale[None, :]) ** 2)
                     + cfg.range_weight * np.sum((distance - ref.range_target) ** 2)
                     + cfg.clearance_weight * np.sum(np.where(active, np.maximum(0.0, shortfall), 0.0))
                     + cfg.yaw_weight * np.sum((yaw - ref.yaw) ** 2)
                     + cfg.velocity_weight * np.sum(np.abs(v - ref.ego_speed))
                     + cfg.steer_rate_weight * np.sum(d_u[:, 1] ** 2) + cfg.throttle_rate_weight * np.sum(d_u[:, 0] ** 2))

    def _line_search(self, x0, controls, u_qp, ref, prev, current_cost):
        for alpha in _LINE_SEARCH_STEPS:
            candidate = controls + alpha * (u_qp - controls)  # convex combination: still feasible
            cost = self._nonlinear_cost(self._rollout(x0, candidate), candidate, ref, prev)
            if cost < current_cost - 1e-9:
                return alpha, cost
        return None

    # ---------------------------------------------------------------------------------- fallback

    def _safe_control(self, ego: EgoState, target: VehicleState) -> Control:
        """No plan to fall back on: coast (paper model) or brake moderately, steer toward the target."""
        lo, _ = self.throttle_bounds
        throttle = lo * self.config.fallback_brake_fraction if lo < 0 else 0.0
        prev_steer = float(self._last_applied[1]) if self._last_applied is not None else 0.0
        steer = 0.0
        finite = np.all(np.isfinite([ego.x, ego.y, ego.yaw, ego.v, target.x, target.y]))
        if finite:
            bearing_error = float(wrap_angle(math.atan2(target.y - ego.y, target.x - ego.x) - ego.yaw))
            _, B, _ = self.model.linearize(np.array([ego.x, ego.y, ego.yaw, max(ego.v, 0.0)]),
                                           np.array([0.0, 0.0]), self.dt)
            yaw_rate_per_steer = abs(float(B[2, 1])) / self.dt
            steer = bearing_error / max(yaw_rate_per_steer * _FALLBACK_TURN_S, 1e-3)
        if not math.isfinite(steer):
            steer = 0.0
        max_step = self.steer_rate_per_s * self.step_s
        steer = float(np.clip(np.clip(steer, prev_steer - max_step, prev_steer + max_step), -1.0, 1.0))
        return Control(throttle=float(throttle), steer=steer)

    def _fallback(self, ego, target, status, t_start, solver_time, solver_iters, qp_solves) -> MPCResult:
        """A failed solve: the last plan advanced by one step while it lasts, else a safe command."""
        self.failures += 1
        H = self.horizon
        if self._plan is not None and self._plan_age_s + self.step_s < H * self.dt - 1e-9:
            controls = self._initial_guess(self._last_applied if self._last_applied is not None else np.zeros(2))
            self._plan_age_s += self.step_s  # repeated failures keep consuming the same plan
            control = Control(throttle=float(controls[0, 0]), steer=float(controls[0, 1]))
        else:
            self._plan = None
            control = self._safe_control(ego, target)
            controls = np.tile([control.throttle, control.steer], (H, 1))
        self._last_applied = np.array([control.throttle, control.steer])
        x0 = np.array([ego.x, ego.y, ego.yaw, ego.v], dtype=float)
        if np.all(np.isfinite(x0)):
            x0[3] = max(0.0, x0[3])
            states = self._rollout(x0, controls)
        else:
            states = np.full((H + 1, 4), np.nan)
        result = MPCResult(
            control=control, controls=controls, predicted_states=states, status=status, ok=False,
            cost=float("nan"), solve_time_s=time.perf_counter() - t_start, solver_time_s=solver_time,
            iterations=solver_iters, fallback=True, qp_solves=qp_solves)
        self.last_result = result
        return result


def _seed_path(ego_pose: np.ndarray, target_pose: np.ndarray, spacing_m: float) -> list[np.ndarray]:
    """Before the target has driven anywhere: a cubic Hermite curve from the ego's pose to the
    target's (the ego starts behind it on its lane, so on a curved lane this is close to the lane),
    or the target's position alone when it is far or not ahead."""
    ego_xy, target_xy = ego_pose[:2], target_pose[:2]
    chord = target_xy - ego_xy
    gap = float(np.linalg.norm(chord))
    h0 = np.array([math.cos(ego_pose[2]), math.sin(ego_pose[2])])
    h1 = np.array([math.cos(target_pose[2]), math.sin(target_pose[2])])
    if not (1e-3 < gap <= _TRAIL_SEED_MAX_M) or float(chord @ h0) <= 0 or float(chord @ h1) <= 0:
        return [target_xy.copy()]
    t = np.linspace(0.0, 1.0, max(2, int(math.ceil(gap / spacing_m)) + 1))[:, None]
    curve = ((2 * t ** 3 - 3 * t ** 2 + 1) * ego_xy + (t ** 3 - 2 * t ** 2 + t) * gap * h0
             + (-2 * t ** 3 + 3 * t ** 2) * target_xy + (t ** 3 - t ** 2) * gap * h1)
    return [p for p in curve]


class _Trail:
    """The target's recent path (x, y and its speed there), read at arc offsets from where it is now."""

    def __init__(self, spacing_m: float):
        self.spacing_m = float(spacing_m)
        self._rows: list[np.ndarray] = []  # (x, y, v) every spacing_m or more
        self._current: np.ndarray | None = None  # the target now, not yet spacing_m from the last row

    def __len__(self) -> int:
        return len(self._rows)

    @property
    def current_xy(self) -> np.ndarray:
        return self._current[:2]

    def add(self, target: np.ndarray, ego_pose: np.ndarray) -> None:
        """Record the target's (x, y, yaw, v); the ego's (x, y, yaw) seeds a new trail."""
        row = np.array([target[0], target[1], max(0.0, float(target[3]))], dtype=float)
        last = self._rows[-1] if self._rows else None
        step = np.inf if last is None else float(np.linalg.norm(row[:2] - last[:2]))
        if step > _TRAIL_JUMP_M:
            path = _seed_path(np.asarray(ego_pose, dtype=float), np.asarray(target[:3], dtype=float), self.spacing_m)
            self._rows = [np.array([x, y, row[2]]) for x, y in path]
        elif step >= self.spacing_m:
            self._rows.append(row)
            if len(self._rows) > 2 * _TRAIL_KEEP_M / self.spacing_m:
                del self._rows[0]
        self._current = row

    def _polyline(self) -> tuple[np.ndarray, np.ndarray]:
        rows = np.array(self._rows)
        if self._current is not None and np.linalg.norm(self._current[:2] - rows[-1, :2]) > 1e-9:
            rows = np.vstack([rows, self._current])
        arc = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(rows[:, :2], axis=0), axis=1))]
        return rows, arc - arc[-1]  # arc 0 at the target's current position

    def points_behind(self, offsets_m: np.ndarray, heading: np.ndarray, yaw: float):
        """Points at arc offsets from the target (negative: behind it on the trail; positive: ahead,
        straight along `heading`), the trail's direction there and the speed the target had there
        (nan ahead of it)."""
        rows, arc = self._polyline()
        pts = rows[:, :2]
        offsets_m = np.asarray(offsets_m, dtype=float)
        first_dir = pts[1] - pts[0] if len(pts) > 1 else heading
        first_dir = first_dir / max(float(np.linalg.norm(first_dir)), 1e-9)

        def at(s):
            xy = np.stack([np.interp(s, arc, pts[:, 0]), np.interp(s, arc, pts[:, 1])], axis=-1)
            xy = np.where((s > 0.0)[:, None], pts[-1] + np.maximum(s, 0.0)[:, None] * heading, xy)
            return np.where((s < arc[0])[:, None], pts[0] + (s - arc[0])[:, None] * first_dir, xy)

        points = at(offsets_m)
        chord = at(offsets_m + _TRAIL_TANGENT_HALF_M) - at(offsets_m - _TRAIL_TANGENT_HALF_M)
        moving = np.linalg.norm(chord, axis=1) > 1e-6
        yaws = np.where(moving, np.arctan2(chord[:, 1], chord[:, 0]), yaw)
        speeds = np.where(offsets_m > 0.0, np.nan, np.interp(offsets_m, arc, rows[:, 2]))
        return points, yaws, speeds

    def project(self, xy: np.ndarray, heading: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Arc position (0 at the target, negative behind it) and unit tangent of the nearest point
        of the trail, extended straight ahead along `heading` beyond the target, for each row of xy."""
        rows, arc = self._polyline()
        pts = rows[:, :2]
        far = pts[-1] + _TRAIL_KEEP_M * heading  # the straight extension ahead, as one more segment
        pts, arc = np.vstack([pts, far]), np.r_[arc, _TRAIL_KEEP_M]
        a, seg = pts[:-1], np.diff(pts, axis=0)
        length = np.maximum(np.linalg.norm(seg, axis=1), 1e-9)
        rel = xy[:, None, :] - a[None, :, :]
        t = np.clip(np.sum(rel * seg[None], axis=2) / length[None] ** 2, 0.0, 1.0)
        dist = np.linalg.norm(rel - t[..., None] * seg[None], axis=2)
        best = np.argmin(dist, axis=1)
        idx = np.arange(len(xy))
        return arc[best] + t[idx, best] * length[best], seg[best] / length[best][:, None]


def _steer_rad_per_unit(model) -> float | None:
    """Wheel (or yaw-gain) angle per unit steer command, as the model stores it in steer_rad."""
    params = getattr(model, "p", None)
    for name in ("max_steer_rad", "steer_gain_rad"):
        value = getattr(params, name, None)
        if value:
            return float(value)
    return None


def _model_steer_rate_limit(model) -> float:
    """Full-lock units per second the plant itself allows (bicycle); inf when it has no limit."""
    params = getattr(model, "p", None)
    rate = getattr(params, "max_steer_rate_radps", None)
    max_steer = getattr(params, "max_steer_rad", None)
    if rate and max_steer:
        return float(rate) / float(max_steer)
    return math.inf


def make_mpc(config: MPCConfig, context) -> MPCController:
    """Registry factory for `controller.type: mpc` (its section: controller.mpc)."""
    return MPCController(context.model, config, context.step_s, width_m=context.ego_width_m)
