"""Gait invariants measured on the output (forward kinematics of the joint angles), the
dynamics against independent computations, balance and the shrinking rule."""

import numpy as np
import pinocchio as pin
import pytest

from robot import LEGS, Pose, robot_fk
from robot.balance import buffered_triangle, polygon_margin
from robot.dynamics import (
    GRAVITY,
    centre_of_pressure,
    contact_weights,
    dynamics_model,
    joint_torques,
    leg_base_wrenches,
    standing_torques_reference,
)
from robot.gait import SWING_START
from robot.walk import GaitSettings, check_settings, max_stable_scale, simulate

RATE = 100.0


@pytest.fixture(scope="module")
def runs():
    """Three cycles of each final pose (no torques: faster)."""
    out = {}
    for name in ("neutral", "happy", "sad", "angry", "fearful"):
        pose = Pose.builtin(name)
        seconds = 3 * 2.0 / abs(pose.speed_factor)
        out[name] = simulate(pose, GaitSettings(seconds=seconds, rate_hz=RATE, torques=False))
    return out


def world_feet(run):
    """Sole positions in the world from FK of the output joint angles (not the targets)."""
    fk = robot_fk(run.q).T_body_foot[..., :3, 3]  # (N, 4, 3) body frame
    R = _rot(run.rpy_world_body)
    return run.p_world_body[:, None, :] + fk @ R.T


def _rot(rpy):
    from robot.transforms import rpy_to_matrix

    return rpy_to_matrix(np.asarray(rpy))


def contact_from_fk(run):
    return world_feet(run)[..., 2] < 1e-9


def test_duty_factor_is_three_quarters_for_every_leg(runs):
    for name, run in runs.items():
        contact = contact_from_fk(run)
        whole = int(3 * run.cycle_s * RATE)  # three whole cycles
        duty = contact[:whole].mean(axis=0)
        assert np.allclose(duty, 0.75, atol=1.5 / (run.cycle_s * RATE)), (name, duty)
        # one leg in swing at a time
        assert np.all((~contact).sum(axis=1) <= 1), name


def test_swing_order_is_rh_rf_lh_lf(runs):
    for name, run in runs.items():
        contact = contact_from_fk(run)
        lift = np.argwhere(contact[:-1] & ~contact[1:])  # (sample, leg) of each lift-off
        order = [LEGS[leg] for _, leg in sorted(map(tuple, lift))]
        assert len(order) >= 8, name
        start = order.index("HR")
        assert order[start:start + 8] == ["HR", "FR", "HL", "FL"] * 2, (name, order)


def test_step_length_and_height_are_the_poses(runs):
    for name, run in runs.items():
        pose = Pose.builtin(name)
        L = (80.0 + pose.step_length_mm) / 1000.0
        heights = np.array([40 + pose.front_left.step_height_mm] * 2
                           + [40 + pose.hind_left.step_height_mm] * 2) / 1000.0
        feet = world_feet(run)
        contact = feet[..., 2] < 1e-9
        direction = np.sign(pose.speed_factor)
        for leg in range(4):
            c = contact[:, leg]
            lifts = np.flatnonzero(c[:-1] & ~c[1:])
            downs = np.flatnonzero(~c[:-1] & c[1:]) + 1
            pairs = [(a, d) for a in lifts for d in downs[downs > a][:1]]
            assert pairs, (name, leg)
            for a, d in pairs:
                dx = feet[d, leg, 0] - feet[a, leg, 0]
                assert abs(dx - direction * L) < 1e-9, (name, leg, dx)
                assert abs(feet[a:d, leg, 2].max() - heights[leg]) < 2e-4, (name, leg)
                # the path is half a sine wave in x-z
                x = (feet[a:d, leg, 0] - feet[a, leg, 0]) / (direction * L)
                assert np.allclose(feet[a:d, leg, 2], heights[leg] * np.sin(np.pi * x),
                                   atol=1e-9)


def test_body_velocity_is_proportional_to_the_speed_factor(runs):
    def mean_velocity(run):
        k = int(run.cycle_s * RATE)  # whole cycles: the balance sway averages out in x
        return (run.p_world_body[k, 0] - run.p_world_body[0, 0]) / (run.time[k] - run.time[0])

    v0 = mean_velocity(runs["neutral"])
    assert abs(v0 - 0.040) < 1e-9  # 80 mm per 2 s cycle
    assert abs(mean_velocity(runs["sad"]) - 0.5 * v0) < 1e-9
    assert abs(mean_velocity(runs["fearful"]) + 0.5 * v0) < 1e-9  # backward
    happy = Pose.builtin("happy")
    assert abs(mean_velocity(runs["happy"]) - 0.9 * (80 + happy.step_length_mm) / 80 * v0) < 1e-9
    # constant height and orientation: z of the body never changes
    for run in runs.values():
        assert np.ptp(run.p_world_body[:, 2]) == 0.0


def test_stance_feet_do_not_slide_in_the_world(runs):
    for name, run in runs.items():
        feet = world_feet(run)
        contact = feet[..., 2] < 1e-9
        for leg in range(4):
            c = contact[:, leg]
            edges = np.flatnonzero(np.diff(c.astype(int)) != 0) + 1
            for seg in np.split(np.arange(len(c)), edges):
                if c[seg[0]] and len(seg) > 1:
                    drift = np.ptp(feet[seg, leg, :2], axis=0).max()
                    assert drift < 1e-9, (name, LEGS[leg], drift)


def test_knees_never_flip_configuration(runs):
    for name, run in runs.items():
        fk = robot_fk(run.q)
        normal = np.cross(fk.p_knee - fk.p_hip, fk.p_ankle - fk.p_hip)
        dots = np.sum(normal[1:] * normal[:-1], axis=-1)
        assert np.all(dots > 0), name
    fk = robot_fk(runs["neutral"].q)
    axis = fk.p_ankle - fk.p_hip
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    rel = fk.p_knee - fk.p_hip
    off = rel - np.sum(rel * axis, -1, keepdims=True) * axis
    assert np.all(off[:, :2, 0] < 0) and np.all(off[:, 2:, 0] > 0)  # knees in, always


def test_the_gait_is_deterministic():
    pose = Pose.builtin("happy")
    a = simulate(pose, GaitSettings(seconds=2.5))
    b = simulate(pose, GaitSettings(seconds=2.5))
    for field in ("q", "cop", "margin", "shift", "torque"):
        assert np.array_equal(getattr(a, field), getattr(b, field)), field


def test_cop_formula_against_a_hand_computed_case():
    # body origin straight above the static centre of pressure: the thesis's formula exactly
    M, h = 6.2, 0.30
    w = M * GRAVITY
    com = np.array([[0.02, -0.01, 0.25]])
    body = np.array([[0.02, -0.01, h]])
    F, tau = np.array([1.5, -2.0, 3.0]), np.array([0.2, -0.1, 0.05])
    cop = centre_of_pressure(com, M, np.eye(3), body, np.concatenate([F, tau])[None])
    # dx = -(tau_y + h F_x)/(F_z + w) = -(-0.1 + 0.45)/63.822 ; dy = (tau_x - h F_y)/(F_z + w)
    assert abs(F[2] + w - 63.822) < 1e-12
    assert np.allclose(cop[0], [0.02 - 0.35 / 63.822, -0.01 + 0.8 / 63.822], atol=1e-12)
    # no wrench: the centre of mass's ground projection
    assert np.allclose(centre_of_pressure(com, M, np.eye(3), body, np.zeros((1, 6)))[0],
                       [0.02, -0.01])


def test_swing_wrench_is_the_rate_of_change_of_the_legs_momentum():
    dm = dynamics_model()
    run = simulate(Pose.builtin("neutral"), GaitSettings(seconds=1.0, rate_hz=1000.0,
                                                         balance=False, torques=False))
    q = run.q
    dt = 1e-3
    v = np.gradient(q, dt, axis=0, edge_order=2)
    a = np.gradient(v, dt, axis=0, edge_order=2)
    legs = np.zeros((len(q), 4), dtype=bool)
    legs[:, 0] = True  # FL
    W = leg_base_wrenches(dm, q, v, a, legs)
    # independent: the FL leg's momentum about the body origin from Pinocchio's centroidal
    # momentum (legs other than FL at rest), differentiated numerically
    model, data = dm.model, dm.model.createData()
    h = np.zeros((len(q), 6))
    for k in range(len(q)):
        qf = np.zeros(model.nq)
        qf[dm.q_index.ravel()] = q[k].ravel()
        vf = np.zeros(model.nv)
        vf[dm.q_index[0]] = v[k, 0]
        hg = pin.computeCentroidalMomentum(model, data, qf, vf)
        c = data.com[0]
        h[k, :3] = hg.linear
        h[k, 3:] = hg.angular + np.cross(c, hg.linear)  # about the body origin
    dh = np.gradient(h, dt, axis=0)
    inner = slice(5, -5)
    scale = np.abs(W[inner]).max(axis=0) + 1e-9
    assert np.max(np.abs(dh[inner] - W[inner]) / scale) < 1e-3


def test_standing_torques_equal_pinocchios_static_gravity_torques():
    dm = dynamics_model()
    pose = Pose.builtin("neutral")
    run = simulate(pose, GaitSettings(seconds=0.05, balance=False, torques=False))
    q = run.q[:1]
    R = _rot(run.rpy_world_body)
    feet = world_feet(run)[:1]
    com = run.com_xy[:1]
    share = contact_weights(feet[..., :2], np.ones((1, 4), dtype=bool), com)
    assert np.allclose(share.sum(), 1.0) and np.all(share > 0)
    forces = share[..., None] * np.array([0.0, 0.0, dm.total_mass * GRAVITY])
    # the shares put the resultant at the centre of mass
    assert np.allclose(np.sum(share[0, :, None] * feet[0, :, :2], axis=0), com[0])
    tau = joint_torques(dm, q, np.zeros_like(q), np.zeros_like(q), R, forces)
    ref = standing_torques_reference(dm, q[0], R, forces[0])
    assert np.max(np.abs(tau[0] - ref)) < 1e-9
    assert np.abs(tau).max() > 0.1  # the legs really carry the body


def test_balance_keeps_the_cop_inside_and_buffered_polygon_is_inside():
    run = simulate(Pose.builtin("neutral"), GaitSettings(seconds=6.0, torques=False))
    assert run.stable and run.min_margin > 0
    assert np.all(polygon_margin(run.support, run.cop) == run.margin)
    # every buffered vertex lies inside its support triangle
    inner = polygon_margin(run.support[:, None], run.buffered)
    assert np.all(inner > 0)
    tri = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    buf = buffered_triangle(tri, 0.2)
    inradius = 1 / (2 + np.sqrt(2))
    assert np.allclose(polygon_margin(tri[None], buf).min(), 0.2 * inradius)
    bare = simulate(Pose.builtin("neutral"), GaitSettings(seconds=6.0, torques=False,
                                                          balance=False))
    assert bare.min_margin < run.min_margin and np.all(bare.shift == 0)


def test_xy_balance_and_full_cop_model_run():
    from robot.balance import BalanceSettings

    s = GaitSettings(seconds=4.0, torques=False, balance_settings=BalanceSettings(axes="xy"))
    run = simulate(Pose.builtin("neutral"), s)
    assert run.stable and np.abs(run.shift[:, 0]).max() > 1e-4
    full = simulate(Pose.builtin("neutral"), GaitSettings(seconds=4.0, cop_model="full",
                                                          torques=False))
    assert np.all(np.isfinite(full.cop))
    # the full model's body follows smoothly: no jumps in the shift
    assert np.abs(np.diff(full.shift, axis=0)).max() < 0.01


@pytest.mark.parametrize("name", ["neutral", "happy", "sad", "angry", "fearful"])
def test_builtin_final_poses_run_stable_after_shrinking(name):
    pose = Pose.builtin(name)
    result = max_stable_scale(pose, check_settings(pose))
    assert 0 < result.scale <= 1
    assert result.stable is not None and result.stable.stable
    assert result.stable.scale == result.scale
    if result.scale < 1:
        assert not result.authored.stable and result.authored.problems


def unbalanceable_pose():
    """Front feet pulled back behind the hind feet's line: no y shift can balance that."""
    d = Pose.neutral().to_dict()
    d["name"] = "unbalanceable"
    d["front_left"]["foot_position_mm"] = [-270.0, 0.0, 0.0]
    return Pose.from_dict(d)


def test_an_unbalanceable_pose_is_shrunk_until_stable():
    pose = unbalanceable_pose()
    settings = check_settings(pose)
    assert not simulate(pose, settings).stable
    result = max_stable_scale(pose, settings)
    assert 0 < result.scale < 1
    assert result.stable.stable
    # and one resolution step more is not stable (the search found the edge)
    assert not simulate(pose, settings, min(result.scale + 0.01, 1.0)).stable
    # the exhaustive downward scan finds the same largest stable scale
    scan = max_stable_scale(pose, settings, method="scan")
    assert scan.scale == result.scale and scan.stable.stable


def test_torque_limits_can_count_in_the_shrinking_rule():
    pose = Pose.builtin("happy")
    settings = check_settings(pose, GaitSettings(torque_limits_count=True))
    authored = simulate(pose, settings)
    if authored.peak_torque_ratio <= 1:
        pytest.skip("happy is within the torque limits on this robot")
    result = max_stable_scale(pose, settings)
    assert result.scale < 1 and result.stable.peak_torque_ratio <= 1
    assert any("torque" in p for p in result.authored.problems)


def test_swing_start_phases_follow_the_swing_order():
    assert dict(zip(LEGS, SWING_START, strict=True)) == {"HR": 0.0, "FR": 0.25, "HL": 0.5,
                                                         "FL": 0.75}


def test_live_shrinking_lowers_while_unstable_and_climbs_back_when_stable():
    from robot.walk import LiveShrink, live_shrink_step

    s = LiveShrink.start(1.0)
    s = live_shrink_step(s, False)
    assert s.scale == 0.95 and s.ceiling == 1.0
    s = live_shrink_step(live_shrink_step(s, True), True)  # two stable cycles: climb
    assert s.scale == 0.96
    for _ in range(20):
        s = live_shrink_step(s, True)
    assert s.scale == 0.99  # never back to the scale that failed
    # a running gait judged cycle by cycle settles on a stable scale of the bad pose
    pose = unbalanceable_pose()
    settings = check_settings(pose)
    state, history = LiveShrink.start(1.0), []
    for _ in range(40):
        run = simulate(pose, settings, state.scale)
        history.append((state.scale, run.stable))
        state = live_shrink_step(state, run.stable)
    assert history[-1][1] and history[-1][0] < 1.0
    assert sum(stable for _, stable in history[-10:]) >= 8


@pytest.mark.parametrize("name", ["neutral", "happy", "sad", "angry", "fearful"])
def test_zmp_planned_sway_balances_the_full_dynamics(name):
    from robot.balance import BalanceSettings

    pose = Pose.builtin(name)
    seconds = 2 * 2.0 / abs(pose.speed_factor)
    reactive = simulate(pose, GaitSettings(seconds=seconds, cop_model="full", torques=False))
    planned = {
        axes: simulate(pose, GaitSettings(seconds=seconds, cop_model="full", torques=False,
                                          balance_settings=BalanceSettings(method="zmp",
                                                                           axes=axes)))
        for axes in ("y", "xy")
    }
    # the thesis's reactive shift jumps at swing transitions: the full dynamics see it
    assert reactive.min_margin < 0
    for run in planned.values():
        assert run.min_margin > 0, name
        assert np.abs(np.diff(run.shift, axis=0)).max() < 0.01  # a smooth sway
    # shifting along the line's normal needs less sway than shifting in y only
    assert np.abs(planned["xy"].shift).max() < np.abs(planned["y"].shift).max()


def test_zmp_plan_solves_the_cart_table_model():
    from robot.balance import closest_point_in_triangle, plan_zmp_shift

    rng = np.random.default_rng(3)
    n, dt, h = 400, 0.01, 0.25
    tri = np.array([[0.2, 0.15], [-0.15, 0.2], [0.15, -0.2]])
    tris = np.broadcast_to(tri, (n, 3, 2)).copy()
    zmp0 = 0.1 * np.stack([np.sin(np.linspace(0, 6, n)), np.cos(np.linspace(0, 4, n))], 1)
    k = np.full((n, 2), 0.8) + 0.05 * rng.random((n, 2))
    d = plan_zmp_shift(zmp0, k, h, tris, dt, axes="xy")
    acc = np.zeros_like(d)
    acc[1:-1] = (d[2:] - 2 * d[1:-1] + d[:-2]) / dt**2
    zmp = zmp0 + k * d - h / 9.81 * acc
    target = closest_point_in_triangle(tris, zmp0)
    assert np.max(np.abs(zmp[1:-1] - target[1:-1])) < 1e-9
    assert np.all(polygon_margin(tris, target) >= -1e-12)
    inside = polygon_margin(tris, zmp0) >= 0
    assert np.allclose(target[inside], zmp0[inside])
    # a point outside goes to the boundary
    out = ~inside
    assert np.allclose(polygon_margin(tris[out], target[out]), 0, atol=1e-12)


def test_shrinking_through_zero_speed_does_not_stop_the_search():
    d = unbalanceable_pose().to_dict()
    d["speed_factor"] = -1.0  # the scaled speed 1 + a (s - 1) is 0 at a = 0.5, a grid point
    pose = Pose.from_dict(d)
    result = max_stable_scale(pose)
    assert result.stable is not None and result.stable.stable
    assert pose.scaled(result.scale).speed_factor != 0
    zero = Pose.from_dict({**d, "speed_factor": 0.0})
    with pytest.raises(ValueError, match="speed_factor is 0"):
        max_stable_scale(zero)


def test_buffer_tuning_picks_the_stable_fraction_with_the_largest_margin():
    from robot.walk import tune_buffer

    t = tune_buffer(Pose.builtin("neutral"), fractions=[0.0, 0.1, 0.2, 0.4])
    assert t.best in (0.1, 0.2, 0.4)
    chosen = list(t.fractions).index(t.best)
    assert t.stable[chosen]
    assert t.min_margin[chosen] >= t.min_margin[t.stable].max() - 0.001
    # a larger buffer keeps the centre of pressure further inside, at the cost of more sway
    assert t.min_margin[3] > t.min_margin[1] and t.max_shift[3] >= t.max_shift[1]
    with pytest.raises(ValueError, match="buffer fractions"):
        tune_buffer(Pose.builtin("neutral"), fractions=[1.2])
