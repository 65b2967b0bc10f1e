"""Typed controller configs (pure dataclasses, no solver imports)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from ..errors import FieldError


@dataclass(frozen=True)
class MPCConfig:
    """LTV-MPC toward the point d_safe behind the target (paper Sec. III-A)."""

    # "trail": the point d_safe behind the target along the path it drove (its trail); "paper": the
    # point w2 d_safe (h_ego + h_target) behind the target's centre (Sec. III-A). docs/mpc.md.
    reference: Literal["paper", "trail"] = "trail"
    trail_spacing_m: float = 0.5  # the trail keeps a target position every this many metres
    trail_lateral_weight: float = 10.0  # on the position error across the trail (along it: position_weight)
    horizon_steps: int = 10
    dt_s: float = 0.1
    safe_distance_gain_per_mps: float = 0.2  # w1: d_safe = L (1 + w1 v_ref)
    heading_blend: float = 0.5  # w2: D = w2 d_safe (h_ego + h_ref)
    # Released code: constant speed along the target's heading. "constant_acceleration" also uses
    # the target's reported accel_mps2 (until it stops): lets a brakeless ego start coasting early.
    target_prediction: Literal["constant_velocity", "constant_acceleration"] = "constant_velocity"
    safe_distance_length_m: float = 0.0  # L in d_safe; 0 means the ego model's length
    position_weight: float = 1.0
    range_weight: float = 1.0  # released code's (|p_ref - p| - d_safe)^2, linearised along the line of sight
    yaw_weight: float = 1.0
    clearance_m: float = 1.0  # gap kept between the two footprints along the line of sight (soft)
    # The clearance term assumes the target may brake this hard (m/s^2) to a stop; 0: the way the ego
    # itself can stop (then the two stopping distances cancel at equal speeds). docs/mpc.md.
    target_brake_mps2: float = 4.5
    clearance_weight: float = 100.0  # L1 penalty per metre of clearance violated per step; 0 disables
    velocity_weight: float = 2.0  # w3 in the cost
    steer_rate_weight: float = 2.0  # on steer changes per MPC step, incl. from the applied steer
    throttle_rate_weight: float = 1.0  # on throttle changes (brake in drive units); tuned, see docs/mpc.md
    max_steer_rate_per_s: float = 4.0  # |Δsteer| per second, in units of full lock
    sqp_iterations: int = 1
    # One more QP when the first one's yaw plan is farther than this (rad) from the linearisation; 0: never.
    relinearise_yaw_rad: float = 0.05
    cold_start_sqp_iterations: int = 3  # without a previous plan to linearise around
    trust_region_yaw_rad: float = 0.5  # |yaw - linearisation yaw| bound; 0 disables
    fallback_brake_fraction: float = 0.5  # of full brake, when no plan is left (models with a brake)

    def __post_init__(self):
        if self.horizon_steps < 1:
            raise FieldError("horizon_steps", f"must be >= 1, got {self.horizon_steps}")
        if self.dt_s <= 0:
            raise FieldError("dt_s", f"must be > 0, got {self.dt_s}")
        if self.sqp_iterations < 1:
            raise FieldError("sqp_iterations", f"must be >= 1, got {self.sqp_iterations}")
        if self.target_prediction not in ("constant_velocity", "constant_acceleration"):
            raise FieldError("target_prediction",
                             f"must be 'constant_velocity' or 'constant_acceleration', got {self.target_prediction!r}")
        if self.reference not in ("paper", "trail"):
            raise FieldError("reference", f"must be 'paper' or 'trail', got {self.reference!r}")
        if not self.trail_spacing_m > 0:
            raise FieldError("trail_spacing_m", f"must be > 0, got {self.trail_spacing_m}")
        if self.cold_start_sqp_iterations < 1:
            raise FieldError("cold_start_sqp_iterations", f"must be >= 1, got {self.cold_start_sqp_iterations}")
        for name in ("position_weight", "range_weight", "yaw_weight", "velocity_weight", "steer_rate_weight",
                     "throttle_rate_weight", "safe_distance_gain_per_mps", "heading_blend",
                     "safe_distance_length_m", "trust_region_yaw_rad", "clearance_m", "clearance_weight",
                     "target_brake_mps2", "trail_lateral_weight", "relinearise_yaw_rad"):
            if getattr(self, name) < 0:
                raise FieldError(name, f"must be >= 0, got {getattr(self, name)}")
        if not 0 <= self.fallback_brake_fraction <= 1:
            raise FieldError("fallback_brake_fraction", f"must be in [0, 1], got {self.fallback_brake_fraction}")
        if self.max_steer_rate_per_s <= 0:
            raise FieldError("max_steer_rate_per_s", f"must be > 0, got {self.max_steer_rate_per_s}")
