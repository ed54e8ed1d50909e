"""Whole-robot kinematics: body-frame foot poses of the four legs to joint angles and back.

Arrays with a leg axis use the order of :data:`robot.geometry.LEGS` (FL, FR, HL, HR).
Body frame: x forward, y left, z up, origin at the body centre; metres and radians.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robot.geometry import DEFAULT_GEOMETRY, LEGS, RobotGeometry
from robot.kinematics import (
    KneeState,
    LegIK,
    elbow_angle,
    leg_frames,
    leg_ik_solve,
    leg_ik_tracked,
)
from robot.transforms import invert_transform, make_transform, matrix_to_rpy, rpy_to_matrix


def leg_mounts(geometry: RobotGeometry = DEFAULT_GEOMETRY) -> tuple[np.ndarray, np.ndarray]:
    """``(T_body_base, T_ankle_foot)`` of all four legs, each (4, 4, 4)."""
    return (
        np.stack([geometry.T_body_base(leg) for leg in LEGS]),
        np.stack([geometry.T_ankle_foot(leg) for leg in LEGS]),
    )


def body_foot_to_base_ankle(
    T_body_foot: np.ndarray, geometry: RobotGeometry = DEFAULT_GEOMETRY
) -> np.ndarray:
    """^0 T_ankle = (^robot T_0)^-1 ^robot T_foot (^ankle T_foot)^-1 for (..., 4, 4, 4)."""
    T_body_base, T_ankle_foot = leg_mounts(geometry)
    return invert_transform(T_body_base) @ np.asarray(T_body_foot) @ invert_transform(T_ankle_foot)


def base_ankle_to_body_foot(
    T_base_ankle: np.ndarray, geometry: RobotGeometry = DEFAULT_GEOMETRY
) -> np.ndarray:
    """^robot T_foot = ^robot T_0 ^0 T_ankle ^ankle T_foot for (..., 4, 4, 4)."""
    T_body_base, T_ankle_foot = leg_mounts(geometry)
    return T_body_base @ np.asarray(T_base_ankle) @ T_ankle_foot


@dataclass(frozen=True)
class RobotIK:
    """Closed-form IK of all four legs, with the diagnostics of each."""

    q: np.ndarray
    """Joint angles (..., 4, 7), rad, legs in LEGS order."""
    p_body_knee: np.ndarray
    """Knee points in the body frame (..., 4, 3), m."""
    p_body_ankle: np.ndarray
    """Ankle points actually solved for (after any pull-back), body frame (..., 4, 3), m."""
    clamped: np.ndarray
    """(..., 4) True where a foot target was out of reach and pulled back."""
    singular: np.ndarray
    """(..., 4, 3) shoulder, knee, wrist within 1 degree of 0 or pi."""
    singularity_margin: np.ndarray
    """(..., 4, 3) distance of theta2, theta4, theta6 from 0 and pi, rad."""
    within_limits: np.ndarray
    """(..., 4, 7) True where the joint angle is within the geometry's joint limits."""


def _pack(sols: list[LegIK], geometry: RobotGeometry) -> RobotIK:
    T_body_base, _ = leg_mounts(geometry)
    q = np.stack([s.q for s in sols], axis=-2)
    def to_body(points):
        p = np.stack(points, axis=-2)
        return np.einsum("lij,...lj->...li", T_body_base[:, :3, :3], p) + T_body_base[:, :3, 3]
    lo, hi = np.array(geometry.joint_lower), np.array(geometry.joint_upper)
    return RobotIK(
        q=q,
        p_body_knee=to_body([s.p_elbow for s in sols]),
        p_body_ankle=to_body([s.p_ankle for s in sols]),
        clamped=np.stack([s.clamped for s in sols], axis=-1),
        singular=np.stack([s.singular for s in sols], axis=-2),
        singularity_margin=np.stack([s.singularity_margin for s in sols], axis=-2),
        within_limits=(q >= lo - 1e-12) & (q <= hi + 1e-12),
    )


def foot_transforms(p_body_foot: np.ndarray, rpy_body_foot: np.ndarray) -> np.ndarray:
    """^robot T_foot (..., 4, 4) from foot positions (..., 3) m and roll-pitch-yaw (..., 3)."""
    return make_transform(rpy_to_matrix(rpy_body_foot), p_body_foot)


def robot_ik(
    p_body_foot: np.ndarray,
    rpy_body_foot: np.ndarray,
    elbow: np.ndarray,
    geometry: RobotGeometry = DEFAULT_GEOMETRY,
) -> RobotIK:
    """IK of all four legs from body-frame foot poses (..., 4, 3), (..., 4, 3), elbows (..., 4)."""
    T_base_ankle = body_foot_to_base_ankle(foot_transforms(p_body_foot, rpy_body_foot), geometry)
    elbow = np.asarray(elbow, dtype=float)
    sols = [
        leg_ik_solve(
            T_base_ankle[..., i, :, :], elbow[..., i], geometry.d3, geometry.d5, geometry.knee(leg)
        )
        for i, leg in enumerate(LEGS)
    ]
    return _pack(sols, geometry)


def robot_ik_tracked(
    p_body_foot: np.ndarray,
    rpy_body_foot: np.ndarray,
    elbow: np.ndarray,
    states: tuple[KneeState, ...] | None = None,
    geometry: RobotGeometry = DEFAULT_GEOMETRY,
) -> tuple[RobotIK, tuple[KneeState, ...]]:
    """:func:`robot_ik` along a trajectory (axis 0 is time, shapes (T, 4, 3), (T, 4, 3),
    (T, 4)) with the knee-consistency check per leg; returns the solution and the new states."""
    if states is None:
        states = tuple(KneeState.initial() for _ in LEGS)
    T_base_ankle = body_foot_to_base_ankle(foot_transforms(p_body_foot, rpy_body_foot), geometry)
    elbow = np.broadcast_to(np.asarray(elbow, dtype=float), T_base_ankle.shape[:2])
    sols, new_states = [], []
    for i, leg in enumerate(LEGS):
        sol, st = leg_ik_tracked(
            T_base_ankle[:, i], elbow[:, i], states[i], geometry.d3, geometry.d5,
            geometry.knee(leg),
        )
        sols.append(sol)
        new_states.append(st)
    return _pack(sols, geometry), tuple(new_states)


@dataclass(frozen=True)
class RobotFK:
    """Forward kinematics of all four legs in the body frame."""

    T_body_frames: np.ndarray
    """(..., 4, 9, 4, 4): DH frames 0..7 of each leg, then its foot (sole) frame."""

    @property
    def joint_positions(self) -> np.ndarray:
        """(..., 4, 7, 3) a point on each joint axis: joint i sits at the origin of frame i-1."""
        return self.T_body_frames[..., :7, :3, 3]

    @property
    def p_hip(self) -> np.ndarray:
        """(..., 4, 3) hip centres, m."""
        return self.T_body_frames[..., 0, :3, 3]

    @property
    def p_knee(self) -> np.ndarray:
        """(..., 4, 3) knee points, m."""
        return self.T_body_frames[..., 3, :3, 3]

    @property
    def p_ankle(self) -> np.ndarray:
        """(..., 4, 3) ankle centres, m."""
        return self.T_body_frames[..., 7, :3, 3]

    @property
    def T_body_foot(self) -> np.ndarray:
        """(..., 4, 4, 4) foot (sole) frames."""
        return self.T_body_frames[..., 8, :, :]


def robot_fk(q: np.ndarray, geometry: RobotGeometry = DEFAULT_GEOMETRY) -> RobotFK:
    """Every frame of every leg in the body frame for joint angles (..., 4, 7)."""
    q = np.asarray(q, dtype=float)
    if q.shape[-2:] != (4, 7):
        raise ValueError(f"q must have shape (..., 4, 7), got {q.shape}")
    T_body_base, T_ankle_foot = leg_mounts(geometry)
    frames = leg_frames(q, geometry.d3, geometry.d5)  # (..., 4, 8, 4, 4)
    frames = T_body_base[:, None] @ frames
    foot = frames[..., 7:8, :, :] @ T_ankle_foot[:, None]
    return RobotFK(T_body_frames=np.concatenate([frames, foot], axis=-3))


def robot_foot_pose(
    q: np.ndarray, geometry: RobotGeometry = DEFAULT_GEOMETRY
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Back from joint angles (..., 4, 7) to (p_body_foot, rpy_body_foot, elbow) per leg."""
    T = robot_fk(q, geometry).T_body_foot
    return T[..., :3, 3], matrix_to_rpy(T[..., :3, :3]), elbow_angle(q, geometry.d3, geometry.d5)


def _segment_distance(p1, q1, p2, q2):
    """Closest distance between segments p1-q1 and p2-q2 (..., 3), batched."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a = np.sum(d1 * d1, -1)
    e = np.sum(d2 * d2, -1)
    b = np.sum(d1 * d2, -1)
    c = np.sum(d1 * r, -1)
    f = np.sum(d2 * r, -1)
    den = a * e - b * b
    ok = den > 1e-15
    s = np.clip(np.where(ok, (b * f - c * e) / np.where(ok, den, 1.0), 0.0), 0.0, 1.0)
    t = np.clip((b * s + f) / e, 0.0, 1.0)
    s = np.clip((b * t - c) / a, 0.0, 1.0)
    return np.linalg.norm(p1 + d1 * s[..., None] - p2 - d2 * t[..., None], axis=-1)


def tube_clearance(p_hip: np.ndarray, p_knee: np.ndarray, p_ankle: np.ndarray,
                   geometry: RobotGeometry = DEFAULT_GEOMETRY) -> np.ndarray:
    """(...,) the smallest gap (m) between the thigh and shank tubes of different legs, from
    hip, knee and ankle points (..., 4, 3): the distance of their axes less both radii."""
    r_thigh, r_shank = geometry.links[2].size[0], geometry.links[4].size[0]
    # every tube (2 per leg) against every tube of another leg, in one batched call
    start = np.concatenate([np.broadcast_to(p_hip, p_knee.shape), p_knee], axis=-2)
    end = np.concatenate([p_knee, p_ankle], axis=-2)  # (..., 8, 3): thighs then shanks
    radius = np.array([r_thigh] * 4 + [r_shank] * 4)
    leg = np.array([0, 1, 2, 3] * 2)
    i, j = np.array([(a, b) for a in range(8) for b in range(8) if leg[a] < leg[b]]).T
    d = _segment_distance(start[..., i, :], end[..., i, :], start[..., j, :], end[..., j, :])
    return (d - radius[i] - radius[j]).min(axis=-1)


def leg_clearance(q: np.ndarray, geometry: RobotGeometry = DEFAULT_GEOMETRY) -> np.ndarray:
    """:func:`tube_clearance` of joint angles (..., 4, 7) through the forward kinematics
    (< 0: two legs collide)."""
    fk = robot_fk(q, geometry)
    return tube_clearance(fk.p_hip, fk.p_knee, fk.p_ankle, geometry)
