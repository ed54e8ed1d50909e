"""Whole-robot kinematics: the thesis's neutral pose, mirror symmetry, round trips."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from robot.body import (
    base_ankle_to_body_foot,
    body_foot_to_base_ankle,
    foot_transforms,
    robot_fk,
    robot_foot_pose,
    robot_ik,
)
from robot.geometry import DEFAULT_GEOMETRY as G
from robot.geometry import LEGS

# Thesis table 2 (mm, rad), the right side mirrored.
NEUTRAL_P = np.array([[150, 200, -300], [150, -200, -300], [-130, 200, -300], [-130, -200, -300]])
NEUTRAL_P = NEUTRAL_P / 1000.0
NEUTRAL_ELBOW = np.array([-np.pi / 2, np.pi / 2, np.pi / 2, -np.pi / 2])
MIRROR = np.array([1.0, -1.0, 1.0])


def test_geometry_holds_the_thesis_numbers():
    assert G.body_length == 0.35 and G.body_width == 0.25
    assert abs(G.upright_height - 0.5) < 1e-12
    # the neutral pose lowers the body 200 mm from upright (thesis, CPG section)
    assert abs(G.upright_height + NEUTRAL_P[0, 2] - 0.2) < 1e-12
    for leg in LEGS:
        T = G.T_body_base(leg)
        assert np.allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3)) and np.linalg.det(T[:3, :3]) > 0
        leg_dir = -T[:3, 2]  # the straight zero-configuration leg points along -z0
        assert abs(np.degrees(np.arcsin(-leg_dir[2])) - 45.0) < 1e-9
        hip = [0.175 if leg[0] == "F" else -0.175, 0.125 if leg[1] == "L" else -0.125, 0.0]
        assert np.allclose(T[:3, 3], hip)  # the hips sit at the body's corners


def step_targets():
    """Neutral foot targets over the neutral step: x within +-40 mm, lift 0..40 mm."""
    out = []
    for dx in np.linspace(-0.04, 0.04, 9):
        for lift in np.linspace(0, 0.04, 5):
            out.append(NEUTRAL_P + [dx, 0, lift])
    return np.array(out)


def test_neutral_pose_knees_in_and_away_from_singularities_over_the_step():
    p = step_targets()
    sol = robot_ik(p, np.zeros_like(p), np.broadcast_to(NEUTRAL_ELBOW, p.shape[:2]))
    assert not sol.clamped.any() and sol.within_limits.all()
    assert np.degrees(sol.singularity_margin).min() >= 15.0
    fk = robot_fk(sol.q)
    assert np.max(np.abs(fk.T_body_foot[..., :3, 3] - p)) < 1e-12
    # knee relative to the hip-to-ankle line: front knees behind it, hind knees in front
    hip, knee, ankle = fk.p_hip, fk.p_knee, fk.p_ankle
    axis = (ankle - hip) / np.linalg.norm(ankle - hip, axis=-1, keepdims=True)
    rel = knee - hip
    off = rel - np.sum(rel * axis, -1, keepdims=True) * axis
    assert np.all(off[:, :2, 0] < -0.1)  # FL, FR: more than 10 cm behind
    assert np.all(off[:, 2:, 0] > 0.1)  # HL, HR: more than 10 cm ahead


def mirror_left_to_right(p_left, rpy_left, elbow_left):
    """Four-leg targets from the left legs (FL, HL): y, roll, yaw and elbow negated."""
    p = np.stack([p_left[0], p_left[0] * MIRROR, p_left[1], p_left[1] * MIRROR])
    m = np.array([-1.0, 1.0, -1.0])
    rpy = np.stack([rpy_left[0], rpy_left[0] * m, rpy_left[1], rpy_left[1] * m])
    e = np.array([elbow_left[0], -elbow_left[0], elbow_left[1], -elbow_left[1]])
    return p, rpy, e


@settings(max_examples=200, deadline=None)
@given(
    dp=st.lists(st.floats(-0.08, 0.08), min_size=6, max_size=6),
    rpy=st.lists(st.floats(-1.2, 1.2), min_size=6, max_size=6),
    de=st.lists(st.floats(-1.5, 1.5), min_size=2, max_size=2),
)
def test_mirrored_pose_gives_mirrored_joint_positions(dp, rpy, de):
    p_left = NEUTRAL_P[[0, 2]] + np.reshape(dp, (2, 3))
    p, r, e = mirror_left_to_right(p_left, np.reshape(rpy, (2, 3)), NEUTRAL_ELBOW[[0, 2]] + de)
    sol = robot_ik(p, r, e)
    pts = robot_fk(sol.q).T_body_frames[..., :3, 3]  # every frame, incl. foot
    assert np.max(np.abs(pts[0] * MIRROR - pts[1])) < 1e-9
    assert np.max(np.abs(pts[2] * MIRROR - pts[3])) < 1e-9
    # orientations mirror too: R_right = M R_left M for the feet
    Tf = robot_fk(sol.q).T_body_foot
    M = np.diag(MIRROR)
    assert np.max(np.abs(M @ Tf[0, :3, :3] @ M - Tf[1, :3, :3])) < 1e-9


@settings(max_examples=100, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_body_foot_pose_round_trip_including_elbow(seed):
    rng = np.random.default_rng(seed)
    p = NEUTRAL_P + rng.uniform(-0.07, 0.07, (64, 4, 3))
    rpy = rng.uniform(-1.3, 1.3, (64, 4, 3))
    e = NEUTRAL_ELBOW + rng.uniform(-1.5, 1.5, (64, 4))
    sol = robot_ik(p, rpy, e)
    assert not sol.clamped.any()
    p2, rpy2, e2 = robot_foot_pose(sol.q)
    assert np.max(np.abs(p2 - p)) < 1e-9
    assert np.max(np.abs(np.angle(np.exp(1j * (rpy2 - rpy))))) < 1e-9
    assert np.max(np.abs(np.angle(np.exp(1j * (e2 - e))))) < 1e-9
    T = foot_transforms(p, rpy)
    assert np.max(np.abs(base_ankle_to_body_foot(body_foot_to_base_ankle(T)) - T)) < 1e-12


def test_segment_distance_against_brute_force():
    from robot.body import _segment_distance

    rng = np.random.default_rng(4)
    p1, q1, p2, q2 = rng.normal(size=(4, 200, 3))
    q1[:10] = p1[:10] + 1e-9  # near-degenerate segments too
    d = _segment_distance(p1, q1, p2, q2)
    s = np.linspace(0, 1, 401)
    a = p1[:, None, :] + s[None, :, None] * (q1 - p1)[:, None, :]
    b = p2[:, None, :] + s[None, :, None] * (q2 - p2)[:, None, :]
    brute = np.linalg.norm(a[:, :, None] - b[:, None, :], axis=-1).min(axis=(1, 2))
    assert np.all(d <= brute + 1e-12) and np.all(brute - d < 5e-3)


def test_neutral_gait_legs_pass_each_other_without_colliding():
    from robot.body import leg_clearance
    from robot.geometry import RobotGeometry
    from robot.pose import Pose
    from robot.walk import GaitSettings, simulate

    run = simulate(Pose.builtin("neutral"), GaitSettings(seconds=4.0, torques=False))
    assert run.clearance.min() > 0.01 and np.allclose(run.clearance, leg_clearance(run.q))
    # without the mount's turn about the vertical the neutral legs would collide
    plain = RobotGeometry(mount_turn=0.0)
    run0 = simulate(Pose.builtin("neutral"), GaitSettings(seconds=4.0, torques=False), 1.0,
                    plain)
    assert run0.clearance.min() < 0 and not run0.stable
    assert any("legs collide" in p for p in run0.problems)
