"""Pinocchio dynamics on the generated URDF: centre of mass, the swing leg's Newton-Euler
wrench, the centre of pressure, contact forces and joint torques.

The Pinocchio model is fixed-base (the body is its root) and read-only; every function makes
its own ``pin.Data``. The body moves at constant velocity (an inertial frame) apart from the
balance shift, whose acceleration the ``full`` model adds. Arrays with a leg axis are in
LEGS order; q, v, a have shape (N, 4, 7). Units: SI.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pinocchio as pin

from robot.body import robot_fk
from robot.geometry import DEFAULT_GEOMETRY, LEGS, RobotGeometry
from robot.urdf import urdf_path

GRAVITY = 9.81
"""Standard gravity, m/s^2 (Pinocchio's default)."""


@dataclass(frozen=True)
class DynamicsModel:
    """The read-only Pinocchio model of the robot and the indices the algorithms need."""

    model: pin.Model
    """Fixed-base model of the URDF (body = root); never modified after construction."""
    q_index: np.ndarray
    """(4, 7) index of each (leg, joint) in Pinocchio's q and v."""
    hip_joint: tuple[int, ...]
    """Pinocchio joint id of each leg's joint 1."""
    foot_frame: tuple[int, ...]
    """Pinocchio frame id of each leg's foot (sole) frame."""
    ankle_joint: tuple[int, ...]
    """Pinocchio joint id of each leg's joint 7 (the foot's parent joint)."""
    body_mass: float
    """Mass of the body link (not part of the fixed-base model's moving links), kg."""
    total_mass: float
    """Mass of the whole robot, kg."""
    effort_limit: np.ndarray
    """(4, 7) torque limit of each joint, N m."""


@lru_cache(maxsize=4)
def dynamics_model(geometry: RobotGeometry = DEFAULT_GEOMETRY) -> DynamicsModel:
    """The (cached) dynamics model of ``geometry``, built from its generated URDF."""
    model = pin.buildModelFromUrdf(str(urdf_path(geometry)))
    qi = np.array(
        [[model.joints[model.getJointId(f"{leg}_j{i}")].idx_q for i in range(1, 8)]
         for leg in LEGS]
    )
    legs_mass = float(sum(model.inertias[i].mass for i in range(1, model.njoints)))
    for leg in LEGS:
        assert model.parents[model.getJointId(f"{leg}_j1")] == 0, "hip joints hang on the body"
    return DynamicsModel(
        model=model,
        q_index=qi,
        hip_joint=tuple(model.getJointId(f"{leg}_j1") for leg in LEGS),
        foot_frame=tuple(model.getFrameId(f"{leg}_foot") for leg in LEGS),
        ankle_joint=tuple(model.getJointId(f"{leg}_j7") for leg in LEGS),
        body_mass=geometry.body_mass,
        total_mass=legs_mass + geometry.body_mass,
        effort_limit=np.asarray(model.effortLimit)[qi],
    )


def _flat(dm: DynamicsModel, x: np.ndarray) -> np.ndarray:
    out = np.zeros(x.shape[:-2] + (dm.model.nq,))
    out[..., dm.q_index.ravel()] = x.reshape(x.shape[:-2] + (28,))
    return out


def com_body(dm: DynamicsModel, q: np.ndarray) -> np.ndarray:
    """(N, 3) centre of mass of the whole robot in the body frame, m (body box centred)."""
    data = dm.model.createData()
    qf = _flat(dm, q)
    legs_mass = dm.total_mass - dm.body_mass
    out = np.empty((len(qf), 3))
    for k in range(len(qf)):
        out[k] = pin.centerOfMass(dm.model, data, qf[k], False)
    return out * (legs_mass / dm.total_mass)


def leg_base_wrenches(
    dm: DynamicsModel, q: np.ndarray, v: np.ndarray, a: np.ndarray, legs: np.ndarray
) -> np.ndarray:
    """(N, 6) the wrench [force, moment about the body origin] (body frame) that the body
    must apply to the selected legs to move them as q, v, a do, without gravity.

    The recursive Newton-Euler algorithm on the legs; ``legs`` (N, 4) booleans selects whose
    motion counts (the thesis: only the swing leg's). The ground has to supply this wrench
    on top of the robot's weight.
    """
    model = pin.Model(dm.model)
    model.gravity = pin.Motion.Zero()
    data = model.createData()
    legs = np.asarray(legs, dtype=bool)
    sel = legs.astype(float)[..., None]
    qf, vf, af = _flat(dm, q), _flat(dm, v * sel), _flat(dm, a * sel)
    f_local = np.zeros((len(qf), 4, 6))  # joint 1's transmitted force in its own frame
    chosen = [np.flatnonzero(row) for row in legs]
    for k in range(len(qf)):
        pin.rnea(model, data, qf[k], vf[k], af[k])
        for li in chosen[k]:
            f_local[k, li] = data.f[dm.hip_joint[li]].vector
    # joint 1's parent is the body: ^body M_j1 = (its placement) Rz(q1), done in numpy
    out = np.zeros((len(qf), 6))
    for li in range(4):
        place = model.jointPlacements[dm.hip_joint[li]]
        c, s_ = np.cos(q[:, li, 0]), np.sin(q[:, li, 0])
        Rz = np.zeros((len(qf), 3, 3))
        Rz[:, 0, 0], Rz[:, 0, 1], Rz[:, 1, 0], Rz[:, 1, 1], Rz[:, 2, 2] = c, -s_, s_, c, 1.0
        R = place.rotation @ Rz
        lin = np.einsum("nij,nj->ni", R, f_local[:, li, :3])
        ang = np.einsum("nij,nj->ni", R, f_local[:, li, 3:]) + np.cross(place.translation, lin)
        out[:, :3] += lin
        out[:, 3:] += ang
    return out


def centre_of_pressure(
    p_world_com: np.ndarray,
    total_mass: float,
    R_world_body: np.ndarray,
    p_world_body: np.ndarray,
    wrench_body: np.ndarray,
) -> np.ndarray:
    """(N, 2) centre of pressure on the ground (z = 0) of the world frame, m.

    The static centre of pressure (the centre of mass's ground projection) moved by the
    dynamic wrench (force, moment about the body origin, body frame) that the ground must add:
    with the body origin above the static point this is the thesis's
    ``dx = -(tau_y + h F_x)/(F_z + w)``, ``dy = (tau_x - h F_y)/(F_z + w)``.
    """
    c = np.asarray(p_world_com)
    w = total_mass * GRAVITY
    F = wrench_body[:, :3] @ R_world_body.T
    tau = wrench_body[:, 3:] @ R_world_body.T + np.cross(p_world_body, F)
    n = np.cross(c, np.array([0.0, 0.0, w])) + tau
    fz = w + F[:, 2]
    return np.stack([-n[:, 1] / fz, n[:, 0] / fz], axis=1)


def contact_weights(p_feet_xy: np.ndarray, contact: np.ndarray, cop: np.ndarray) -> np.ndarray:
    """(N, 4) share of the ground force each foot carries for the centre of pressure ``cop``.

    Three feet: the barycentric coordinates of the centre of pressure (clipped at 0 when it
    is outside, where the robot tips). Four: the least-norm shares that sum to 1 and put the
    resultant at the centre of pressure. ``p_feet_xy`` (N, 4, 2), ``contact`` (N, 4).
    """
    p_feet_xy, contact, cop = np.asarray(p_feet_xy), np.asarray(contact), np.asarray(cop)
    N = len(cop)
    out = np.zeros((N, 4))
    three = contact.sum(axis=1) == 3
    if three.any():
        k = np.flatnonzero(three)
        idx = np.argsort(~contact[k], axis=1, kind="stable")[:, :3]  # the three stance feet
        tri = np.take_along_axis(p_feet_xy[k], idx[..., None], axis=1)
        a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
        det = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
        p = cop[k]
        lb = ((p[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (p[:, 1] - a[:, 1]))
        lc = ((b[:, 0] - a[:, 0]) * (p[:, 1] - a[:, 1]) - (p[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1]))
        lam = np.clip(np.stack([det - lb - lc, lb, lc], axis=1) / det[:, None], 0.0, None)
        lam /= np.maximum(lam.sum(axis=1, keepdims=True), 1e-12)
        rows = out[k]
        np.put_along_axis(rows, idx, lam, axis=1)
        out[k] = rows
    for k in np.flatnonzero(~three):
        idx = np.flatnonzero(contact[k])
        A = np.vstack([np.ones(len(idx)), p_feet_xy[k, idx].T])
        lam = np.clip(np.linalg.lstsq(A, np.array([1.0, *cop[k]]), rcond=None)[0], 0.0, None)
        out[k, idx] = lam / max(lam.sum(), 1e-12)
    return out


def joint_torques(
    dm: DynamicsModel,
    q: np.ndarray,
    v: np.ndarray,
    a: np.ndarray,
    R_world_body: np.ndarray,
    foot_forces_world: np.ndarray,
    geometry: RobotGeometry = DEFAULT_GEOMETRY,
) -> np.ndarray:
    """(N, 4, 7) joint torques, N m: RNEA with gravity and the stance feet's ground forces.

    ``foot_forces_world`` (N, 4, 3) are the forces the ground applies at each sole (world
    axes). Gravity is the world's, seen from the (possibly pitched) body.
    """
    model = pin.Model(dm.model)
    model.gravity = pin.Motion(R_world_body.T @ np.array([0.0, 0.0, -GRAVITY]), np.zeros(3))
    data = model.createData()
    qf, vf, af = _flat(dm, q), _flat(dm, v), _flat(dm, a)
    f_body = foot_forces_world @ R_world_body  # world -> body axes
    # the forces in each ankle joint's frame (joint 7 sits at DH frame 7; the foot hangs on it)
    frames = robot_fk(q, geometry).T_body_frames
    R7 = frames[:, :, 7, :3, :3]
    arm = frames[:, :, 8, :3, 3] - frames[:, :, 7, :3, 3]
    lin = np.einsum("nlji,nlj->nli", R7, f_body)
    ang = np.einsum("nlji,nlj->nli", R7, np.cross(arm, f_body))
    loaded = np.any(f_body != 0, axis=-1)
    fext = pin.StdVec_Force()
    for _ in range(model.njoints):
        fext.append(pin.Force.Zero())
    out = np.empty((len(qf), model.nv))
    zero = pin.Force.Zero()
    for k in range(len(qf)):
        for li in range(4):
            fext[dm.ankle_joint[li]] = pin.Force(lin[k, li], ang[k, li]) if loaded[k, li] else zero
        out[k] = pin.rnea(model, data, qf[k], vf[k], af[k], fext)
    return out[:, dm.q_index]


def standing_torques_reference(
    dm: DynamicsModel, q: np.ndarray, R_world_body: np.ndarray, foot_forces_world: np.ndarray
) -> np.ndarray:
    """(4, 7) static torques g(q) - sum_i J_i^T f_i by Pinocchio's generalized gravity and
    foot Jacobians: an independent check of :func:`joint_torques` at rest."""
    model = pin.Model(dm.model)
    model.gravity = pin.Motion(R_world_body.T @ np.array([0.0, 0.0, -GRAVITY]), np.zeros(3))
    data = model.createData()
    qf = _flat(dm, q[None])[0]
    tau = pin.computeGeneralizedGravity(model, data, qf).copy()
    pin.computeJointJacobians(model, data, qf)
    pin.updateFramePlacements(model, data)
    for li in range(4):
        J = pin.getFrameJacobian(model, data, dm.foot_frame[li], pin.LOCAL_WORLD_ALIGNED)[:3]
        tau -= J.T @ (R_world_body.T @ foot_forces_world[li])
    return tau[dm.q_index]
