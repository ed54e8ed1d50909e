"""emogait's computational core: geometry, kinematics, poses, gait, dynamics and balance.

Pure computation on numpy and Pinocchio; never imports viser. Units: metres, radians,
kilograms, seconds in the API; pose files use millimetres (their keys say so).
"""

from robot.balance import BalanceSettings, plan_zmp_shift, support_geometry
from robot.body import (
    RobotFK,
    RobotIK,
    base_ankle_to_body_foot,
    body_foot_to_base_ankle,
    leg_clearance,
    robot_fk,
    robot_foot_pose,
    robot_ik,
    robot_ik_tracked,
)
from robot.gait import crawl
from robot.geometry import DEFAULT_GEOMETRY, LEGS, SWING_ORDER, RobotGeometry, ServoSpec
from robot.kinematics import (
    KneeState,
    LegIK,
    elbow_angle,
    inverse_rodrigues,
    leg_fk,
    leg_ik,
    leg_ik_solve,
    leg_ik_tracked,
)
from robot.pose import FootTargets, LegDeviation, Pose, PoseError
from robot.urdf import urdf_path, urdf_string, write_urdf
from robot.walk import (
    GaitResult,
    GaitSettings,
    LiveShrink,
    ShrinkResult,
    check_settings,
    gait_summary,
    live_shrink_step,
    max_stable_scale,
    simulate,
)

__all__ = [
    "BalanceSettings",
    "DEFAULT_GEOMETRY",
    "GaitResult",
    "GaitSettings",
    "LiveShrink",
    "ShrinkResult",
    "check_settings",
    "crawl",
    "gait_summary",
    "leg_clearance",
    "live_shrink_step",
    "max_stable_scale",
    "plan_zmp_shift",
    "simulate",
    "support_geometry",
    "LEGS",
    "SWING_ORDER",
    "FootTargets",
    "KneeState",
    "LegDeviation",
    "LegIK",
    "Pose",
    "PoseError",
    "RobotFK",
    "RobotGeometry",
    "RobotIK",
    "ServoSpec",
    "base_ankle_to_body_foot",
    "body_foot_to_base_ankle",
    "elbow_angle",
    "inverse_rodrigues",
    "leg_fk",
    "leg_ik",
    "leg_ik_solve",
    "leg_ik_tracked",
    "robot_fk",
    "robot_foot_pose",
    "robot_ik",
    "robot_ik_tracked",
    "urdf_path",
    "urdf_string",
    "write_urdf",
]
