"""The built-in component types, registered by name. Factories are imported only when built."""

from __future__ import annotations

from .controllers.config import MPCConfig
from .detection import DetectorConfig, LidarConfig
from .ego import BicycleParams, PaperModelParams
from .registry import register
from .scenario import CameraConfig, PoseCNNConfig, PolicyConfig

# controllers (also usable as the expert)
register("controller", "mpc", "cosim.controllers.mpc:make_mpc", section="mpc", config=MPCConfig,
         doc="LTV-MPC on Clarabel toward the point d_safe behind the target (docs/mpc.md)")
register("controller", "mpc_slsqp", "cosim.controllers.slsqp:make_slsqp", section="mpc", config=MPCConfig,
         doc="the released SLSQP formulation (paper ego model only)")
register("controller", "policy", "cosim.controllers.policy:make_policy", section="policy", config=PolicyConfig,
         doc="learned PoseCNN + ControlMLP (learning/); with policy.pose empty, perceived pose → ControlMLP")

# perception
register("perception", "ground_truth", "cosim.perception:make_ground_truth",
         doc="SUMO's target state, unchanged (as the released collection script)")
register("perception", "pose_cnn", "cosim.perception:make_pose_cnn", section="pose_cnn", config=PoseCNNConfig,
         doc="the learned PoseCNN on the policy camera gives the target pose (PoseCNN → MPC)")
register("perception", "lidar", "cosim.perception:make_lidar_perception", section="lidar", config=DetectorConfig,
         doc="classical 3D detector on the LiDAR sweep + target track (needs sensors.lidar; docs/perception.md)")

# sensors
register("sensor", "camera", "cosim.sensors:make_camera", section="camera", config=CameraConfig,
         doc="pyrender cameras of the rig (main, policy, stereo, three-camera), headless EGL")
register("sensor", "lidar", "cosim.render.lidar:make_lidar", section="lidar", config=LidarConfig,
         doc="spinning LiDAR (64 x 2048 rays, Embree ray casting), N x 4 points in the ego frame")

# ego dynamics
register("dynamics", "paper", "cosim.ego:make_paper_model", section="paper", config=PaperModelParams,
         doc="the paper's model with the released constants (no brake)")
register("dynamics", "bicycle", "cosim.ego:make_bicycle_model", section="bicycle", config=BicycleParams,
         doc="kinematic bicycle with brake, steering-rate and acceleration limits")
