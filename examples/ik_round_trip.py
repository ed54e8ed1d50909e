"""Solve one leg's closed-form IK for a foot pose and check it with the forward kinematics."""

import numpy as np

from robot import robot_fk, robot_foot_pose, robot_ik

# thesis table 2: the neutral pose (m, rad); right side mirrored
p = np.array([[0.15, 0.2, -0.3], [0.15, -0.2, -0.3], [-0.13, 0.2, -0.3], [-0.13, -0.2, -0.3]])
rpy = np.zeros((4, 3))
elbow = np.array([-np.pi / 2, np.pi / 2, np.pi / 2, -np.pi / 2])

sol = robot_ik(p, rpy, elbow)
print("joint angles (deg):\n", np.degrees(sol.q).round(1))
print("knee points (mm):\n", (robot_fk(sol.q).p_knee * 1000).round(0))
p_back, rpy_back, elbow_back = robot_foot_pose(sol.q)
print("round-trip error (m):", np.abs(p_back - p).max())
