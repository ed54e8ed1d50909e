"""Closed-form kinematics of the 7-DOF leg (thesis table 1, chapter 2, appendices A and B).

Every function is batched over leading axes and works in the leg's base frame ``0`` (the
hip), in metres and radians. Standard DH: ``T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``
with ``a_i = 0``, ``d = (0, 0, d3, 0, d5, 0, 0)`` and
``alpha = (pi/2, pi/2, -pi/2, pi/2, -pi/2, pi/2, 0)``. Frames 0-2 sit at the hip, 3-4 at the
knee (the thesis's "elbow") and 5-7 at the ankle (the 6R arm's "wrist").

Slips in the seed that the tests check: the printed theta4 formula is wrong, the half-angle
form of appendix B is right; appendix A's sin(theta) lacks the division by |n x a|^2; the elbow
is rotated about the hip-to-ankle axis (appendix B), not about p'_e (chapter 2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robot.geometry import DEFAULT_GEOMETRY

DH_ALPHA = np.array([np.pi / 2, np.pi / 2, -np.pi / 2, np.pi / 2, -np.pi / 2, np.pi / 2, 0.0])
"""The seven DH twist angles of table 1 (rad)."""

SINGULAR_TOL = 1e-12
"""Below this (a sine, or a length in metres) a joint axis counts as exactly degenerate and
the thesis's rule applies: the preceding joint angle is set to 0."""

SINGULAR_WARN = np.deg2rad(1.0)
"""A solution whose theta2, theta4 or theta6 is within this of 0 or pi is flagged singular."""

REACH_MARGIN = 0.005
"""Targets beyond (1 - REACH_MARGIN) * (d3 + d5) are pulled back onto that sphere (appendix B
uses the same 0.5 % margin)."""

_D3 = DEFAULT_GEOMETRY.d3
_D5 = DEFAULT_GEOMETRY.d5


def _check_finite(name: str, x: np.ndarray) -> None:
    if not np.all(np.isfinite(x)):
        raise ValueError(f"{name} contains NaN or inf: pass finite numbers (metres, radians)")


def dh_transforms(q: np.ndarray, d3: float = _D3, d5: float = _D5) -> np.ndarray:
    """The seven link transforms ``T_{i-1,i}`` for joint angles ``q`` (..., 7): (..., 7, 4, 4)."""
    q = np.asarray(q, dtype=float)
    if q.shape[-1:] != (7,):
        raise ValueError(f"q must have shape (..., 7), got {q.shape}")
    c, s = np.cos(q), np.sin(q)
    ca, sa = np.cos(DH_ALPHA), np.sin(DH_ALPHA)
    d = np.array([0.0, 0.0, d3, 0.0, d5, 0.0, 0.0])
    T = np.zeros(q.shape + (4, 4))
    T[..., 0, 0] = c
    T[..., 0, 1] = -s * ca
    T[..., 0, 2] = s * sa
    T[..., 1, 0] = s
    T[..., 1, 1] = c * ca
    T[..., 1, 2] = -c * sa
    T[..., 2, 1] = sa
    T[..., 2, 2] = ca
    T[..., 2, 3] = d
    T[..., 3, 3] = 1.0
    return T


def leg_frames(q: np.ndarray, d3: float = _D3, d5: float = _D5) -> np.ndarray:
    """All DH frames ``T_base_i`` for i = 0..7 in the leg's base frame: (..., 8, 4, 4)."""
    T = dh_transforms(q, d3, d5)
    out = np.empty(T.shape[:-3] + (8, 4, 4))
    out[..., 0, :, :] = np.eye(4)
    for i in range(7):
        out[..., i + 1, :, :] = out[..., i, :, :] @ T[..., i, :, :]
    return out


def leg_fk(q: np.ndarray, d3: float = _D3, d5: float = _D5) -> np.ndarray:
    """Forward kinematics ``T_base_ankle`` (frame 7 in frame 0) of joint angles (..., 7)."""
    T = dh_transforms(q, d3, d5)
    out = T[..., 0, :, :]
    for i in range(1, 7):
        out = out @ T[..., i, :, :]
    return out


def _inverse_rodrigues_cs(a, b, n):
    """inverse_rodrigues on component triples (x, y, z) with a unit axis n: the angle and its
    cosine and sine (angle 0, cosine 1 where a is parallel to n)."""
    na = n[0] * a[0] + n[1] * a[1] + n[2] * a[2]
    cx, cy, cz = n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0]
    den = cx * cx + cy * cy + cz * cz  # |n x a|^2, the divisor appendix A's sine lacks
    cos_t = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] - na * na
    sin_t = cx * b[0] + cy * b[1] + cz * b[2]
    # both are over den; atan2 needs them on the same scale, not the division itself
    c, s = _unit_xy(cos_t, sin_t, _norm2(cos_t, sin_t), 0.0)
    degenerate = den <= SINGULAR_TOL**2
    if np.any(degenerate):
        c, s = np.where(degenerate, 1.0, c), np.where(degenerate, 0.0, s)
    return np.arctan2(s, c), c, s


def _inverse_rodrigues_unit(a, b, n):
    """inverse_rodrigues on component triples with a unit axis n."""
    return _inverse_rodrigues_cs(a, b, n)[0]


def inverse_rodrigues(a: np.ndarray, b: np.ndarray, n: np.ndarray) -> np.ndarray:
    """The angle theta (rad) that rotates vector ``a`` into ``b`` about the axis ``n``.

    The inverse of Euler's finite rotation formula
    ``b = n (n.a)(1 - cos t) + a cos t + (n x a) sin t`` (appendix A), with both cosine and
    sine divided by ``|n x a|^2`` as in chapter 2. ``n`` is normalised here. Where ``a`` is
    parallel to ``n`` the angle is undefined and 0 is returned. Shapes (..., 3) -> (...).
    """
    a, b, n = (np.asarray(v, dtype=float) for v in (a, b, n))
    for name, v in (("a", a), ("b", b), ("n", n)):
        _check_finite(name, v)
    n = n / np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-300)
    return _inverse_rodrigues_unit(
        np.moveaxis(a, -1, 0), np.moveaxis(b, -1, 0), np.moveaxis(n, -1, 0)
    )


@dataclass(frozen=True)
class LegIK:
    """One batch of closed-form leg IK solutions with the thesis's diagnostics."""

    q: np.ndarray
    """Joint angles theta1..theta7 (..., 7), rad, wrapped to [-pi, pi]."""
    p_elbow: np.ndarray
    """The knee (elbow) point p_e in the leg's base frame (..., 3), m."""
    p_ankle: np.ndarray
    """The ankle point actually solved for (after any pull-back) in the base frame (..., 3), m."""
    clamped: np.ndarray
    """True where the target was out of reach and was pulled back into the workspace (...)."""
    singular: np.ndarray
    """(..., 3) booleans: shoulder (theta2), knee (theta4), wrist (theta6) within
    ``SINGULAR_WARN`` of 0 or pi."""
    singularity_margin: np.ndarray
    """(..., 3) distance (rad) of theta2, theta4, theta6 from the nearest of 0 and pi."""


def _singularity_margin(theta: np.ndarray) -> np.ndarray:
    t = np.abs(theta)  # theta in [-pi, pi]
    return np.minimum(t, np.pi - t)


def _norm2(x, y):
    """sqrt(x^2 + y^2) (np.hypot is ten times slower; lengths here are far from overflow)."""
    return np.sqrt(x * x + y * y)


def _unit_xy(x, y, rho, tol):
    """(x, y) / rho, and (1, 0) where rho <= tol (the direction is undefined there)."""
    inv = 1.0 / np.maximum(rho, 1e-300)
    c, s = x * inv, y * inv
    bad = rho <= tol
    if np.any(bad):
        c, s = np.where(bad, 1.0, c), np.where(bad, 0.0, s)
    return c, s


def _planar_elbow_xyz(px, py, pz, r, c4, s4, d3, d5):
    """Components of the planar knee point p'_e (theta3 = 0) for an ankle point (px, py, pz)
    at distance r from the hip, with theta4's cosine and sine consistent with r."""
    rho_p = _norm2(px, py)
    c1p, s1p = _unit_xy(px, py, rho_p, 0.0)
    # 1p'_a = A1p^T p with A1p = Rz(t1p) Rx(pi/2) is (rho_p, p_z): phi = atan2(p_z, rho_p),
    # psi = atan2(d5 s4, d3 + d5 c4), and both vectors have length r (law of cosines), so
    # theta2' = phi - psi + pi/2 has sin = cos(phi - psi) and cos = -sin(phi - psi)
    inv = 1.0 / (r * r)
    a, b = d3 + d5 * c4, d5 * s4
    s2p = (rho_p * a + pz * b) * inv
    c2p = -(pz * a - rho_p * b) * inv
    return d3 * c1p * s2p, d3 * s1p * s2p, -d3 * c2p


def planar_elbow(p_ankle: np.ndarray, theta4: np.ndarray, d3: float = _D3, d5: float = _D5):
    """The knee point p'_e (..., 3) of the planar solution (theta3 = 0) for an ankle point.

    theta1' = atan2(p_y, p_x) puts the leg in the plane through z0 and the ankle (the
    four-quadrant arctangent keeps it consistent along a trajectory), theta2' = phi - psi + pi/2.
    """
    p = np.asarray(p_ankle, dtype=float)
    t4 = np.asarray(theta4, dtype=float)
    r = np.linalg.norm(p, axis=-1)
    e = _planar_elbow_xyz(p[..., 0], p[..., 1], p[..., 2], r, np.cos(t4), np.sin(t4), d3, d5)
    return np.stack(e, axis=-1)


def leg_ik_solve(
    T_base_ankle: np.ndarray,
    elbow: np.ndarray | float,
    d3: float = _D3,
    d5: float = _D5,
    knee: np.ndarray | int = 1,
) -> LegIK:
    """Closed-form IK of the 7-DOF leg with task-space augmentation (the elbow angle).

    ``T_base_ankle`` (..., 4, 4) is the ankle pose in the leg's base frame, ``elbow`` the
    angle (rad) by which the planar knee is turned about the hip-to-ankle axis, ``knee`` the
    sign of theta4 (+1 or -1). Follows appendix B: theta4 by the half-angle form, theta1' and
    theta2' by the planar solution, the knee rotated by Euler's finite rotation formula,
    theta1, theta2 from the knee point, theta3 by the inverse formula, theta5..7 by the
    spherical wrist. Never NaN: singular and out-of-reach targets give a finite solution and a
    flag (see :class:`LegIK`).
    """
    T = np.asarray(T_base_ankle, dtype=float)
    if T.shape[-2:] != (4, 4):
        raise ValueError(f"T_base_ankle must have shape (..., 4, 4), got {T.shape}")
    _check_finite("T_base_ankle", T)
    batch = T.shape[:-2]
    theta_e = np.broadcast_to(np.asarray(elbow, dtype=float), batch)
    _check_finite("elbow", theta_e)
    knee = np.broadcast_to(np.asarray(knee), batch)
    if not np.all(np.abs(knee) == 1):
        raise ValueError("knee must be +1 or -1 (the sign of theta4)")
    px, py, pz = (T[..., i, 3].copy() for i in range(3))

    # Pull out-of-reach (or too close) targets back into the workspace, along the hip ray.
    r = np.sqrt(px * px + py * py + pz * pz)
    r_max = (d3 + d5) * (1.0 - REACH_MARGIN)
    r_min = abs(d3 - d5) + (d3 + d5) * REACH_MARGIN
    r_new = np.clip(r, r_min, r_max)
    clamped = r_new != r
    if clamped.any():
        scale = np.where(r > 0, r_new / np.maximum(r, 1e-300), 0.0)
        px, py = px * scale, py * scale
        pz = np.where(r > 0, pz * scale, -r_new)  # a target at the hip: straight down z0
        r = r_new
    r2 = r * r

    # theta4: the half-angle form of appendix B (the printed formula's denominator is wrong).
    # With A = (d3+d5)^2 - r^2 and B = r^2 - (d3-d5)^2: tan(theta4/2) = sqrt(A/B), so
    # cos theta4 = (B - A)/(A + B) and sin theta4 = 2 sqrt(AB)/(A + B).
    A = np.maximum((d3 + d5) ** 2 - r2, 0.0)
    B = np.maximum(r2 - (d3 - d5) ** 2, 0.0)
    sA, sB = np.sqrt(A), np.sqrt(B)
    t4 = 2.0 * np.arctan2(sA, sB) * knee
    inv = 1.0 / (A + B)
    c4, s4 = (B - A) * inv, 2.0 * sA * sB * inv * knee

    # Planar solution (theta3 = 0): theta1' = atan2(p_y, p_x), theta2' = phi - psi + pi/2.
    ex, ey, ez = _planar_elbow_xyz(px, py, pz, r, c4, s4, d3, d5)  # p'_e

    # Rotate the planar knee about the hip-to-ankle axis by the elbow angle (appendix B).
    nx, ny, nz = px / r, py / r, pz / r
    ce, se = np.cos(theta_e), np.sin(theta_e)
    k = (nx * ex + ny * ey + nz * ez) * (1 - ce)
    pex = nx * k + ex * ce + (ny * ez - nz * ey) * se
    pey = ny * k + ey * ce + (nz * ex - nx * ez) * se
    pez = nz * k + ez * ce + (nx * ey - ny * ex) * se

    # theta1, theta2 from the knee point; shoulder singularity -> theta1 = 0.
    rho = _norm2(pex, pey)
    c1, s1 = _unit_xy(pex, pey, rho, SINGULAR_TOL)
    t1 = np.arctan2(s1, c1)
    t2 = np.arctan2(rho, -pez)
    le = _norm2(rho, pez)
    s2, c2 = rho / le, -pez / le
    x2 = (c1 * c2, s1 * c2, s2)
    y2 = (s1, -c1, 0.0)
    z2 = (c1 * s2, s1 * s2, -c2)

    # theta3: the ankle with theta3 = 0 is p_e + d5 (s4 x2 + c4 z2); the inverse of Euler's
    # formula turns it onto p_a about z2 (knee singularity -> 0).
    a = tuple(d5 * (s4 * x2[i] + c4 * z2[i]) for i in range(3))
    t3, c3, s3 = _inverse_rodrigues_cs(a, (px - pex, py - pey, pz - pez), z2)

    # Frames 3 and 4 from frame 2: x3 = c3 x2 + s3 y2, y3 = -z2, z3 = -s3 x2 + c3 y2,
    # x4 = c4 x3 + s4 y3, y4 = z3, z4 = s4 x3 - c4 y3.
    x3 = tuple(c3 * x2[i] + s3 * y2[i] for i in range(3))
    y4 = tuple(-s3 * x2[i] + c3 * y2[i] for i in range(3))
    x4 = tuple(c4 * x3[i] - s4 * z2[i] for i in range(3))
    z4 = tuple(s4 * x3[i] + c4 * z2[i] for i in range(3))

    # Spherical wrist: W = (R0_4)^T R0_7, W[i, j] = axis_i(frame 4) . column_j(R0_7).
    def w(axis, j):
        return axis[0] * T[..., 0, j] + axis[1] * T[..., 1, j] + axis[2] * T[..., 2, j]

    w13, w23, w33 = w(x4, 2), w(y4, 2), w(z4, 2)
    w11, w21, w12, w22 = w(x4, 0), w(y4, 0), w(x4, 1), w(y4, 1)
    rho6 = _norm2(w13, w23)
    regular = rho6 > SINGULAR_TOL
    c5, s5 = _unit_xy(w13, w23, rho6, SINGULAR_TOL)
    t5 = np.arctan2(w23, w13)
    t6 = np.arctan2(w13 * c5 + w23 * s5, w33)
    t7 = np.arctan2(-w11 * s5 + w21 * c5, -w12 * s5 + w22 * c5)
    if not regular.all():
        # Wrist singularity (theta6 = 0 or pi): theta7 = 0, theta5 takes the whole twist.
        up = w33 > 0
        t5_sing = np.where(up, np.arctan2(w21, w11), np.arctan2(-w21, -w11))
        t5 = np.where(regular, t5, t5_sing)
        t6 = np.where(regular, t6, np.where(up, 0.0, np.pi))
        t7 = np.where(regular, t7, 0.0)

    # Every angle comes from atan2 (theta4 from 2 atan2 of non-negatives): all in [-pi, pi].
    q = np.stack(np.broadcast_arrays(t1, t2, t3, t4, t5, t6, t7), axis=-1)
    margin = np.stack([_singularity_margin(t) for t in (t2, t4, t6)], axis=-1)
    return LegIK(
        q=q,
        p_elbow=np.stack([pex, pey, pez], axis=-1),
        p_ankle=np.stack([px, py, pz], axis=-1),
        clamped=clamped,
        singular=margin < SINGULAR_WARN,
        singularity_margin=margin,
    )


def leg_ik(
    T_base_ankle: np.ndarray,
    elbow: np.ndarray | float,
    d3: float = _D3,
    d5: float = _D5,
    knee: np.ndarray | int = 1,
) -> np.ndarray:
    """Joint angles (..., 7) of :func:`leg_ik_solve` (without its diagnostics)."""
    return leg_ik_solve(T_base_ankle, elbow, d3, d5, knee).q


def elbow_angle(q: np.ndarray, d3: float = _D3, d5: float = _D5) -> np.ndarray:
    """The elbow angle theta_e (...) that :func:`leg_ik` needs to reproduce joint angles q.

    The inverse of Euler's finite rotation formula applied to the planar knee and the actual
    knee about the hip-to-ankle axis (the thesis's way of reading a pose's elbow angles).
    The knee sign is that of theta4.
    """
    q = np.asarray(q, dtype=float)
    p_a = leg_fk(q, d3, d5)[..., :3, 3]
    pe_p = planar_elbow(p_a, q[..., 3], d3, d5)
    return inverse_rodrigues(pe_p, elbow_point(q, d3), p_a)


def elbow_point(q: np.ndarray, d3: float = _D3) -> np.ndarray:
    """The knee point p_e = d3 z2 in the base frame for joint angles (..., 7), m."""
    q = np.asarray(q, dtype=float)
    c1, s1, c2, s2 = np.cos(q[..., 0]), np.sin(q[..., 0]), np.cos(q[..., 1]), np.sin(q[..., 1])
    return d3 * np.stack([c1 * s2, s1 * s2, -c2], axis=-1)


@dataclass(frozen=True)
class KneeState:
    """What the knee-consistency check remembers of one leg between calls (appendix B)."""

    normal: np.ndarray
    """The last non-degenerate leg-plane normal p_e x p_a of the corrected solution, base
    frame (3,), m^2; zeros before the first solve."""
    flipped: bool = False
    """Whether pi was added to the requested elbow angle in the last solve."""

    @staticmethod
    def initial() -> KneeState:
        """The state before any solve: the first solution is taken as it comes."""
        return KneeState(normal=np.zeros(3))


def knee_flips(normals: np.ndarray, reference: np.ndarray, eps: float) -> np.ndarray:
    """Which steps of a trajectory need pi added to the elbow angle (T,) booleans.

    ``normals`` (T, 3) are the raw leg-plane normals p_e x p_a, ``reference`` the corrected
    normal before the first step (zeros: none). A step flips when its raw normal points
    against the corrected normal of the last non-degenerate step; degenerate steps (a straight
    leg, norm <= eps) carry the previous decision.
    """
    ok = np.linalg.norm(normals, axis=-1) > eps
    idx = np.flatnonzero(ok)
    flip = np.zeros(len(normals), dtype=bool)
    if len(idx) == 0:
        return flip
    n = normals[idx]
    x = np.empty(len(idx), dtype=bool)
    x[0] = np.dot(n[0], reference) < 0
    x[1:] = np.sum(n[1:] * n[:-1], axis=-1) < 0
    c = np.cumsum(x) % 2 == 1
    # Forward-fill the decisions onto the degenerate steps after each non-degenerate one.
    last = np.maximum.accumulate(np.where(ok, np.arange(len(normals)), -1))
    pos = np.searchsorted(idx, last[last >= 0])
    flip[last >= 0] = c[pos]
    return flip


def leg_ik_tracked(
    T_base_ankle: np.ndarray,
    elbow: np.ndarray | float,
    state: KneeState,
    d3: float = _D3,
    d5: float = _D5,
    knee: int = 1,
) -> tuple[LegIK, KneeState]:
    """Leg IK along a trajectory (axis 0 is time) keeping the knee configuration consistent.

    The thesis's check: if ``(p_e,old x p_a,old) . (p_e x p_a) < 0`` then pi is added to the
    elbow angle. Adding pi turns the knee half a turn about the hip-to-ankle axis and so
    exactly negates the normal, hence the corrections along a trajectory are a running parity
    of sign changes between consecutive raw solutions, computed here without a Python loop.
    Returns the corrected solutions (T, ...) and the state to pass to the next call.
    """
    T = np.asarray(T_base_ankle, dtype=float)
    if T.ndim != 3:
        raise ValueError(f"T_base_ankle must be a trajectory of shape (T, 4, 4), got {T.shape}")
    elbow = np.broadcast_to(np.asarray(elbow, dtype=float), T.shape[:1])
    raw = leg_ik_solve(T, elbow, d3, d5, knee)
    flip = knee_flips(np.cross(raw.p_elbow, raw.p_ankle), state.normal, 1e-9 * (d3 + d5) ** 2)
    sol = leg_ik_solve(T, elbow + np.pi * flip, d3, d5, knee) if flip.any() else raw
    final_normals = np.cross(sol.p_elbow, sol.p_ankle)
    good = np.flatnonzero(np.linalg.norm(final_normals, axis=-1) > 1e-9 * (d3 + d5) ** 2)
    new_normal = final_normals[good[-1]] if len(good) else state.normal
    return sol, KneeState(normal=np.array(new_normal), flipped=bool(flip[-1]))
