"""The closed-form leg kinematics against FK round trips, an independent reference of the
thesis's formulas, and the slips of the seed."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from robot.geometry import DEFAULT_GEOMETRY as G
from robot.kinematics import (
    REACH_MARGIN,
    KneeState,
    elbow_angle,
    elbow_point,
    inverse_rodrigues,
    leg_fk,
    leg_frames,
    leg_ik,
    leg_ik_solve,
    leg_ik_tracked,
)

D3, D5 = G.d3, G.d5


def random_reachable_q(rng, n):
    """Joint angles whose ankle is strictly inside the reach margin (|theta4| >= 0.25)."""
    q = rng.uniform(-np.pi, np.pi, (n, 7))
    q[:, 3] = rng.choice([-1, 1], n) * rng.uniform(0.25, np.pi - 0.05, n)
    return q


def rotation_error(Ra, Rb):
    """Angle (rad) of Ra^T Rb, batched."""
    Re = np.swapaxes(Ra, -1, -2) @ Rb
    c = np.clip((np.trace(Re, axis1=-2, axis2=-1) - 1) / 2, -1, 1)
    # arccos is ill-conditioned near 0: use the skew part for small angles
    s = np.linalg.norm(
        np.stack([Re[..., 2, 1] - Re[..., 1, 2], Re[..., 0, 2] - Re[..., 2, 0],
                  Re[..., 1, 0] - Re[..., 0, 1]], -1), axis=-1) / 2
    return np.arctan2(s, c)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), knee=st.sampled_from([-1, 1]))
def test_fk_of_ik_is_identity_on_random_targets(seed, knee):
    rng = np.random.default_rng(seed)
    T = leg_fk(random_reachable_q(rng, 2000))
    elbow = rng.uniform(-2 * np.pi, 2 * np.pi, 2000)
    sol = leg_ik_solve(T, elbow, knee=knee)
    assert not sol.clamped.any()
    assert np.all(np.isfinite(sol.q))
    assert np.all(np.sign(sol.q[:, 3]) == knee)
    T2 = leg_fk(sol.q)
    assert np.max(np.linalg.norm(T2[:, :3, 3] - T[:, :3, 3], axis=-1)) < 1e-9
    assert np.max(rotation_error(T2[:, :3, :3], T[:, :3, :3])) < 1e-9


def thesis_elbow_reference(p_a, theta_e, knee):
    """p_e by the chapter 2 formulas, one target at a time, rotated with scipy (not ours)."""
    r = np.linalg.norm(p_a)
    t4 = knee * 2 * np.arctan(np.sqrt(((D3 + D5) ** 2 - r**2) / (r**2 - (D3 - D5) ** 2)))
    t1p = np.arctan2(p_a[1], p_a[0])
    A1p = np.array([[np.cos(t1p), 0, np.sin(t1p)], [np.sin(t1p), 0, -np.cos(t1p)], [0, 1, 0]])
    p1 = A1p.T @ p_a
    phi = np.arctan2(p1[1], p1[0])
    psi = np.arctan2(D5 * np.sin(t4), D3 + D5 * np.cos(t4))
    t2p = phi - psi + np.pi / 2
    pe_p = D3 * np.array([np.cos(t1p) * np.sin(t2p), np.sin(t1p) * np.sin(t2p), -np.cos(t2p)])
    axis = p_a / r  # appendix B's axis (hip to ankle)
    return Rotation.from_rotvec(theta_e * axis).apply(pe_p)


def test_elbow_point_from_fk_is_the_thesis_pe():
    rng = np.random.default_rng(1)
    T = leg_fk(random_reachable_q(rng, 300))
    elbow = rng.uniform(-np.pi, np.pi, 300)
    for knee in (-1, 1):
        q = leg_ik(T, elbow, knee=knee)
        p_knee_fk = leg_frames(q)[:, 3, :3, 3]  # origin of DH frame 3
        ref = np.array([thesis_elbow_reference(T[i, :3, 3], elbow[i], knee) for i in range(300)])
        assert np.max(np.abs(p_knee_fk - ref)) < 1e-12
        assert np.max(np.abs(elbow_point(q) - ref)) < 1e-12
        # and reading the elbow angle back from the joint angles gives the requested one
        back = elbow_angle(q)
        assert np.max(np.abs(np.angle(np.exp(1j * (back - elbow))))) < 1e-9


def test_seed_slip_theta4_printed_formula_is_wrong_half_angle_is_right():
    rng = np.random.default_rng(2)
    q = random_reachable_q(rng, 1000)
    r = np.linalg.norm(leg_fk(q)[:, :3, 3], axis=-1)
    half_angle = 2 * np.arctan(np.sqrt(((D3 + D5) ** 2 - r**2) / (r**2 - (D3 - D5) ** 2)))
    assert np.max(np.abs(half_angle - np.abs(q[:, 3]))) < 1e-9
    with np.errstate(invalid="ignore"):
        printed = np.arctan(np.sqrt((D3 + D5) ** 2 - r**2) / (r**2 - (D3 + D5) ** 2))
    assert np.median(np.abs(printed - np.abs(q[:, 3]))) > 0.1


@settings(max_examples=50, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_inverse_rodrigues_recovers_random_rotations(seed):
    rng = np.random.default_rng(seed)
    n = rng.normal(size=(500, 3))
    a = rng.normal(size=(500, 3)) * rng.uniform(0.01, 10, (500, 1))
    theta = rng.uniform(-np.pi, np.pi, 500)
    n_unit = n / np.linalg.norm(n, axis=1, keepdims=True)
    b = Rotation.from_rotvec(theta[:, None] * n_unit).apply(a)
    got = inverse_rodrigues(a, b, n)  # n need not be unit
    assert np.max(np.abs(np.angle(np.exp(1j * (got - theta))))) < 1e-9


def test_seed_slip_appendix_a_sine_needs_the_division():
    rng = np.random.default_rng(3)
    n = rng.normal(size=(200, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    a = rng.normal(size=(200, 3)) * 3.0  # |n x a| far from 1
    theta = rng.uniform(-np.pi, np.pi, 200)
    b = Rotation.from_rotvec(theta[:, None] * n).apply(a)
    na = np.sum(n * a, 1)
    cos_t = (np.sum(a * b, 1) - na**2) / (np.sum(a * a, 1) - na**2)
    sin_appendix = np.sum(np.cross(n, a) * (b - n * na[:, None]), 1)
    wrong = np.arctan2(sin_appendix, cos_t)
    assert np.median(np.abs(np.angle(np.exp(1j * (wrong - theta))))) > 0.05
    sin_chapter2 = sin_appendix / np.sum(np.cross(n, a) ** 2, 1)
    right = np.arctan2(sin_chapter2, cos_t)
    assert np.max(np.abs(np.angle(np.exp(1j * (right - theta))))) < 1e-9


def test_seed_slip_chapter2_rotation_axis_is_a_no_op():
    # Rotating p'_e about n' = p'_e / |p'_e| leaves it where it is: the elbow angle would do
    # nothing. Appendix B's axis (hip to ankle) moves the knee and the FK agrees with it.
    rng = np.random.default_rng(4)
    T = leg_fk(random_reachable_q(rng, 50))
    for i in range(50):
        p_a = T[i, :3, 3]
        pe_p = thesis_elbow_reference(p_a, 0.0, 1)
        moved = Rotation.from_rotvec(1.0 * pe_p / np.linalg.norm(pe_p)).apply(pe_p)
        assert np.allclose(moved, pe_p)
    q = leg_ik(T, 1.0)
    q0 = leg_ik(T, 0.0)
    assert np.min(np.linalg.norm(elbow_point(q) - elbow_point(q0), axis=1)) > 1e-3


def singular_q(which, value, n=200, seed=5):
    q = random_reachable_q(np.random.default_rng(seed), n)
    q[:, which] = value
    return q


@pytest.mark.parametrize(
    "joint, value, flag",
    [(1, 0.0, 0), (1, np.pi, 0), (5, 0.0, 2), (5, np.pi, 2), (5, 1e-13, 2), (1, 1e-14, 0)],
)
def test_shoulder_and_wrist_singularities_are_finite_exact_and_flagged(joint, value, flag):
    q = singular_q(joint, value)
    T = leg_fk(q)
    # the elbow angle and knee sign of q itself, so that the solution is q's singular pose
    sol = leg_ik_solve(T, elbow_angle(q), knee=np.sign(q[:, 3]).astype(int))
    assert np.all(np.isfinite(sol.q))
    T2 = leg_fk(sol.q)
    assert np.max(np.abs(T2 - T)) < 1e-9
    assert sol.singular[:, flag].all()


def test_knee_singularity_straight_leg_is_finite_clamped_and_flagged():
    q = singular_q(3, 0.0)  # fully stretched: on the workspace boundary
    T = leg_fk(q)
    sol = leg_ik_solve(T, 0.3)
    assert np.all(np.isfinite(sol.q)) and sol.clamped.all()
    r = np.linalg.norm(leg_fk(sol.q)[:, :3, 3], axis=1)
    assert np.allclose(r, (D3 + D5) * (1 - REACH_MARGIN))
    # theta4 is then as small as the reach margin allows, and the wrist still orients the foot
    assert np.max(rotation_error(leg_fk(sol.q)[:, :3, :3], T[:, :3, :3])) < 1e-9
    # exactly on the axis (folded leg, ankle at the hip) the shoulder and knee degenerate
    T0 = np.eye(4)
    sol0 = leg_ik_solve(T0, 0.0)
    assert np.all(np.isfinite(sol0.q)) and sol0.clamped


def test_unreachable_targets_are_pulled_back_along_the_ray_and_flagged():
    rng = np.random.default_rng(7)
    d = rng.normal(size=(100, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    T = np.tile(np.eye(4), (100, 1, 1))
    T[:, :3, 3] = d * rng.uniform(0.47, 5.0, (100, 1))
    sol = leg_ik_solve(T, 0.5)
    assert sol.clamped.all() and np.all(np.isfinite(sol.q))
    p = leg_fk(sol.q)[:, :3, 3]
    assert np.allclose(p, d * (D3 + D5) * (1 - REACH_MARGIN), atol=1e-9)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_nan_or_inf_input_raises_a_clear_error(bad):
    T = leg_fk(np.full(7, 0.5))
    T[0, 3] = bad
    with pytest.raises(ValueError, match="T_base_ankle.*NaN or inf"):
        leg_ik(T, 0.0)
    with pytest.raises(ValueError, match="elbow.*NaN or inf"):
        leg_ik(leg_fk(np.full(7, 0.5)), bad)
    with pytest.raises(ValueError, match="knee"):
        leg_ik(leg_fk(np.full(7, 0.5)), 0.0, knee=0)


def test_knee_tracking_keeps_the_configuration_where_the_raw_solution_flips():
    # An ankle path that crosses the joint-1 axis: theta1' = atan2(p_y, p_x) jumps by pi
    # there and the raw planar knee jumps to the other side of the leg.
    s = np.linspace(-1, 1, 400)
    p = np.stack([0.02 * s, 0.01 * s, -0.35 + 0.02 * s**2], axis=1)
    T = np.tile(np.eye(4), (len(s), 1, 1))
    T[:, :3, 3] = p
    elbow = np.full(len(s), 0.4)
    raw = leg_ik_solve(T, elbow)
    raw_n = np.cross(raw.p_elbow, raw.p_ankle)
    assert np.any(np.sum(raw_n[1:] * raw_n[:-1], 1) < 0), "the path must provoke a flip"
    sol, state = leg_ik_tracked(T, elbow, KneeState.initial())
    n = np.cross(sol.p_elbow, sol.p_ankle)
    assert np.all(np.sum(n[1:] * n[:-1], 1) > 0)
    assert np.max(np.linalg.norm(np.diff(sol.p_elbow, axis=0), axis=1)) < 0.01
    assert np.max(np.abs(leg_fk(sol.q) - T)) < 1e-9
    # streaming in chunks with the state passed along gives the same answer
    q_parts, st_ = [], KneeState.initial()
    for chunk in np.array_split(np.arange(len(s)), 7):
        part, st_ = leg_ik_tracked(T[chunk], elbow[chunk], st_)
        q_parts.append(part.q)
    assert np.allclose(np.concatenate(q_parts), sol.q)
    assert np.allclose(st_.normal, state.normal)
