"""Batched closed-form leg IK against Pinocchio's numerical IK on the same URDF leg.

Run by hand: ``python benchmarks/ik.py [--n 100000] [--n-clik 300]``. Both solvers get the same
random reachable targets (ankle pose plus the knee point that fixes the redundancy) and must
reach them to the same tolerance; the script prints throughput, the ratio and both accuracies.
The numerical baseline is the CLIK loop of Pinocchio's inverse-kinematics example (damped
least squares, ``pin.integrate``), on the FL leg of the generated URDF with the other legs
locked, with a 9-D task: the foot frame's 6-D pose error (log6) and the knee point.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np
import pinocchio as pin

from robot.geometry import DEFAULT_GEOMETRY as G
from robot.geometry import LEGS
from robot.kinematics import elbow_angle, leg_fk, leg_ik_solve
from robot.urdf import REPO_URDF_PATH

TOL = 1e-9


def targets(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, (n, 7))
    q[:, 3] = rng.uniform(0.25, np.pi - 0.05, n)  # knee +1, strictly inside the reach margin
    return q, leg_fk(q), elbow_angle(q)


def errors(T_goal: np.ndarray, T: np.ndarray) -> tuple[float, float]:
    pos = np.linalg.norm(T[:, :3, 3] - T_goal[:, :3, 3], axis=-1).max()
    Re = np.swapaxes(T_goal[:, :3, :3], -1, -2) @ T[:, :3, :3]
    c = (np.trace(Re, axis1=-2, axis2=-1) - 1) / 2
    skew = np.stack([Re[:, 2, 1] - Re[:, 1, 2], Re[:, 0, 2] - Re[:, 2, 0],
                     Re[:, 1, 0] - Re[:, 0, 1]], axis=-1)
    return float(pos), float(np.arctan2(np.linalg.norm(skew, axis=-1) / 2, c).max())


def bench_closed_form(n: int, repeats: int = 5):
    q, T, e = targets(n)
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        sol = leg_ik_solve(T, e, knee=1)
        best = min(best, time.perf_counter() - t0)
    pos, rot = errors(T, leg_fk(sol.q))
    return n / best, pos, rot


def fl_leg_model():
    full = pin.buildModelFromUrdf(str(REPO_URDF_PATH))
    lock = [full.getJointId(f"{leg}_j{i}") for leg in LEGS if leg != "FL" for i in range(1, 8)]
    model = pin.buildReducedModel(full, lock, pin.neutral(full))
    return model


def bench_clik(n: int, it_max: int = 1000, dt: float = 1.0, damp: float = 1e-12):
    model = fl_leg_model()
    data = model.createData()
    foot = model.getFrameId("FL_foot")
    knee_joint = model.getJointId("FL_j4")  # sits at DH frame 3: the knee point
    q_goal, T_goal_base, _ = targets(n, seed=1)
    T_body_base = G.T_body_base("FL")
    T_ankle_foot = G.T_ankle_foot("FL")
    q0 = np.array([0.15, 1.0, -2.5, 1.9, -1.9, 1.5, 2.4])  # near the neutral FL pose
    solved, iters, T_got = 0, [], []
    t0 = time.perf_counter()
    for k in range(n):
        # the goal in the body frame: foot pose and knee point from the same q
        T_goal = T_body_base @ T_goal_base[k] @ T_ankle_foot
        oMdes = pin.SE3(T_goal[:3, :3], T_goal[:3, 3])
        p_knee = (T_body_base @ np.append(G.d3 * _z2(q_goal[k]), 1.0))[:3]
        q = q0.copy()
        for i in range(it_max):  # noqa: B007 (i counts the iterations after the loop)
            pin.computeJointJacobians(model, data, q)  # also the forward kinematics
            pin.updateFramePlacements(model, data)
            iMd = data.oMf[foot].actInv(oMdes)
            err6 = pin.log(iMd).vector
            err3 = data.oMi[knee_joint].translation - p_knee
            err = np.concatenate([err6, err3])
            if np.linalg.norm(err6[:3]) < TOL and np.linalg.norm(err6[3:]) < TOL and \
                    np.linalg.norm(err3) < TOL:
                solved += 1
                break
            J6 = pin.getFrameJacobian(model, data, foot, pin.LOCAL)
            J6 = -pin.Jlog6(iMd.inverse()) @ J6
            J3 = pin.getJointJacobian(model, data, knee_joint, pin.LOCAL_WORLD_ALIGNED)[:3]
            J = np.vstack([J6, J3])
            v = -np.linalg.solve(J.T @ J + damp * np.eye(7), J.T @ err)
            q = pin.integrate(model, q, v * dt)
        iters.append(i + 1)
        pin.framesForwardKinematics(model, data, q)
        T_got.append(data.oMf[foot].homogeneous)
    elapsed = time.perf_counter() - t0
    T_goal_body = T_body_base @ T_goal_base @ T_ankle_foot
    pos, rot = errors(T_goal_body, np.array(T_got))
    return n / elapsed, pos, rot, solved / n, float(np.median(iters))


def _z2(q):
    c1, s1, c2, s2 = np.cos(q[0]), np.sin(q[0]), np.cos(q[1]), np.sin(q[1])
    return np.array([c1 * s2, s1 * s2, -c2])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=100_000, help="closed-form targets")
    ap.add_argument("--n-clik", type=int, default=300, help="numerical IK targets")
    args = ap.parse_args()
    print(f"cores: {os.cpu_count()}, numpy {np.__version__}, pinocchio {pin.__version__}")
    cf_rate, cf_pos, cf_rot = bench_closed_form(args.n)
    print(f"closed form : {cf_rate:12.0f} leg solves/s  max pos err {cf_pos:.1e} m  "
          f"max rot err {cf_rot:.1e} rad  ({args.n} targets)")
    # dt = 1: Gauss-Newton steps, the fastest form of the loop (the headline ratio);
    # dt = 0.1: the step of Pinocchio's example as printed.
    for dt, n in ((1.0, args.n_clik), (0.1, max(args.n_clik // 10, 10))):
        nk_rate, nk_pos, nk_rot, ok, med_it = bench_clik(n, dt=dt)
        print(f"pinocchio IK: {nk_rate:12.0f} leg solves/s  max pos err {nk_pos:.1e} m  "
              f"max rot err {nk_rot:.1e} rad  ({n} targets, dt {dt:g}, {ok:.0%} converged "
              f"to {TOL:g}, median {med_it:.0f} iterations)")
        print(f"ratio       : {cf_rate / nk_rate:12.0f} x  (closed form / CLIK with dt {dt:g})")
    single = []
    _, T, e = targets(4)
    for _ in range(2000):
        t0 = time.perf_counter()
        leg_ik_solve(T, e)
        single.append(time.perf_counter() - t0)
    print(f"one call of 4 legs (a UI frame): {np.median(single) * 1e6:.0f} us median")


if __name__ == "__main__":
    main()
