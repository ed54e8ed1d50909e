"""A pose walked: the crawl, the IK with knee tracking, dynamics, balance and the shrinking.

:func:`simulate` runs a pose's gait over a time span and returns everything a researcher (or
the physical robot) needs; :func:`max_stable_scale` is the thesis's emotional-overlay rule
(reduce the pose's deviation along its own direction until the gait runs stable).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from robot.balance import (
    BalanceSettings,
    balance_step,
    plan_zmp_shift,
    polygon_margin,
    support_geometry,
)
from robot.body import RobotIK, robot_ik_tracked, tube_clearance
from robot.dynamics import (
    GRAVITY,
    centre_of_pressure,
    com_body,
    contact_weights,
    dynamics_model,
    joint_torques,
    leg_base_wrenches,
)
from robot.gait import NEUTRAL_CYCLE_S, SWING_TIMINGS, CrawlPlan, crawl, time_grid
from robot.geometry import DEFAULT_GEOMETRY, LEGS, RobotGeometry
from robot.pose import Pose
from robot.transforms import matrix_to_rpy

COP_MODELS = ("thesis", "full")
"""Centre-of-pressure models: the thesis's (static plus the swing leg's Newton-Euler
wrench) and the full one (every leg's motion and the body's balance-shift acceleration)."""


@dataclass(frozen=True)
class GaitSettings:
    """How a gait is run and judged."""

    seconds: float = 10.0
    """Time span, s."""
    rate_hz: float = 100.0
    """Sample rate, Hz."""
    neutral_cycle_s: float = NEUTRAL_CYCLE_S
    """Cycle period at speed factor 1, s."""
    swing_timing: str = "cycloid"
    """How the swing foot moves along its half sine (robot.gait.SWING_TIMINGS)."""
    balance: bool = True
    """Apply the balance correction (body shift); off: the bare CPG."""
    balance_settings: BalanceSettings = field(default_factory=BalanceSettings)
    """How the correction moves the body."""
    cop_model: str = "thesis"
    """One of COP_MODELS."""
    torques: bool = True
    """Compute joint torques of all four legs."""
    torque_limits_count: bool = False
    """Count a joint torque above its limit as unstable (for the shrinking rule)."""

    def __post_init__(self) -> None:
        if self.cop_model not in COP_MODELS:
            raise ValueError(f"cop_model must be one of {COP_MODELS}, got {self.cop_model!r}")
        time_grid(self.seconds, self.rate_hz)  # validates both
        if self.swing_timing not in SWING_TIMINGS:
            raise ValueError(f"swing_timing must be one of {SWING_TIMINGS}, "
                             f"got {self.swing_timing!r}")
        if not (self.neutral_cycle_s > 0 and np.isfinite(self.neutral_cycle_s)):
            raise ValueError("neutral_cycle_s must be a positive number of seconds")


@dataclass(frozen=True)
class GaitResult:
    """One run of a gait: per-sample arrays (leading axis time) and the verdict."""

    pose_name: str
    """Name of the pose walked."""
    pose_hash: str
    """Content hash of the pose as authored (before scaling)."""
    scale: float
    """Pose scale in force (0 neutral, 1 as authored)."""
    time: np.ndarray
    """(N,) s."""
    p_world_body: np.ndarray
    """(N, 3) body origin in the world (ground z = 0), balance shift included, m."""
    rpy_world_body: np.ndarray
    """(3,) constant body orientation (roll, pitch, yaw), rad."""
    p_world_foot: np.ndarray
    """(N, 4, 3) foot (sole) targets, m."""
    p_body_foot: np.ndarray
    """(N, 4, 3) foot targets in the body frame, m."""
    q: np.ndarray
    """(N, 4, 7) joint angles, rad, continuous in time (unwrapped)."""
    swing_leg: np.ndarray
    """(N,) index into LEGS of the swing leg."""
    in_stance: np.ndarray
    """(N, 4) foot on the ground."""
    support: np.ndarray
    """(N, 3, 2) support triangle (stance feet, counter-clockwise), m."""
    buffered: np.ndarray
    """(N, 3, 2) the buffered support triangle, m."""
    com_xy: np.ndarray
    """(N, 2) static centre of pressure (centre of mass on the ground), m."""
    cop: np.ndarray
    """(N, 2) centre of pressure, m."""
    margin: np.ndarray
    """(N,) distance of the centre of pressure inside the support triangle (< 0: outside), m."""
    shift: np.ndarray
    """(N, 2) balance shift of the body, m."""
    clamped: np.ndarray
    """(N, 4) foot target out of reach (pulled back by the IK)."""
    within_limits: np.ndarray
    """(N, 4, 7) joint angle within its limits."""
    singularity_margin: np.ndarray
    """(N, 4, 3) theta2, theta4, theta6 distance from 0 and pi, rad."""
    clearance: np.ndarray
    """(N,) smallest gap between the thigh and shank tubes of different legs, m (< 0: the
    legs collide)."""
    joint_speed: np.ndarray
    """(N, 4, 7) |joint velocity|, rad/s."""
    torque: np.ndarray | None
    """(N, 4, 7) joint torques, N m (None if not computed)."""
    torque_ratio: np.ndarray | None
    """(N, 4, 7) |torque| / limit."""
    cycle_s: float
    """Cycle period, s."""
    velocity: float
    """Body velocity along world x, m/s."""
    step_length: float
    """Step length, m."""
    step_height: np.ndarray
    """(4,) step height per leg, m."""
    stable: bool
    """Balanced (centre of pressure always inside), reachable, within limits (and torque
    limits, if the settings count them)."""
    problems: tuple[str, ...]
    """Readable reasons for ``stable`` being False."""

    @property
    def min_margin(self) -> float:
        """Smallest stability margin over the run, m."""
        return float(self.margin.min())

    @property
    def peak_torque_ratio(self) -> float:
        """Largest |torque| / limit over the run and the joints (nan without torques)."""
        return float(self.torque_ratio.max()) if self.torque_ratio is not None else float("nan")


def _unwrap_time(q: np.ndarray) -> np.ndarray:
    return np.unwrap(q, axis=0)


def _derivatives(q: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Central first and (three-point) second differences along time, one-sided at the ends."""
    v = np.gradient(q, dt, axis=0, edge_order=2)
    a = np.empty_like(q)
    a[1:-1] = (q[2:] - 2 * q[1:-1] + q[:-2]) / dt**2
    a[0], a[-1] = a[1], a[-2]
    return v, a


@dataclass(frozen=True)
class _Pass:
    """One kinematic and dynamic evaluation of a plan under a body shift."""

    p_world_body: np.ndarray
    """(N, 3) body origin in the world, shift included, m."""
    p_body_foot: np.ndarray
    """(N, 4, 3) foot targets in the body frame, m."""
    q: np.ndarray
    """(N, 4, 7) joint angles, unwrapped in time, rad."""
    v: np.ndarray
    """(N, 4, 7) joint rates used by the dynamics, rad/s."""
    a: np.ndarray
    """(N, 4, 7) joint accelerations used by the dynamics, rad/s^2."""
    ik: RobotIK
    """The IK solution with its diagnostics."""
    com_world: np.ndarray
    """(N, 3) whole-robot centre of mass in the world, m."""
    wrench: np.ndarray | None
    """(N, 6) dynamic wrench the ground supplies (body frame, about the body origin)."""


def _kinematics(plan, targets, shift, dm, geometry, dyn_from: _Pass | None = None) -> _Pass:
    """IK (with knee tracking) and centre of mass under a body shift (N, 2). Joint rates come
    from the shifted motion itself, or from ``dyn_from`` (the thesis: the balance shift is
    quasi-static and the CPG's own motion carries the dynamics)."""
    R = plan.posture.R_world_body
    p_body = plan.p_world_body.copy()
    p_body[:, :2] += shift
    p_body_foot = (plan.p_world_foot - p_body[:, None, :]) @ R  # R^T (p_W - p_B)
    n = len(plan.time)
    rpy = np.broadcast_to(targets.foot_euler_rad, (n, 4, 3))
    elbow = np.broadcast_to(targets.elbow_rad, (n, 4))
    ik, _ = robot_ik_tracked(p_body_foot, rpy, elbow, None, geometry)
    q = _unwrap_time(ik.q)
    if dyn_from is None:
        v, a = _derivatives(q, float(plan.time[1] - plan.time[0]))
    else:
        v, a = dyn_from.v, dyn_from.a
    com_w = p_body + com_body(dm, q) @ R.T
    return _Pass(p_body, p_body_foot, q, v, a, ik, com_w, None)


def _with_wrench(ev: _Pass, plan, shift, dm, cop_model) -> _Pass:
    """Add the dynamic wrench the ground must supply (body frame, about the body origin)."""
    n = len(plan.time)
    if cop_model == "thesis":
        legs = np.zeros((n, 4), dtype=bool)
        legs[np.arange(n), plan.swing_leg] = True
    else:
        legs = np.ones((n, 4), dtype=bool)
    wrench = leg_base_wrenches(dm, ev.q, ev.v, ev.a, legs)
    if cop_model == "full":
        R = plan.posture.R_world_body
        a_shift = np.zeros((n, 3))
        a_shift[:, :2] = _derivatives(shift, float(plan.time[1] - plan.time[0]))[1]
        F = dm.total_mass * a_shift @ R  # world -> body axes
        wrench[:, :3] += F
        wrench[:, 3:] += np.cross((ev.com_world - ev.p_world_body) @ R, F)
    return replace(ev, wrench=wrench)


def _cop(ev: _Pass, plan, dm) -> np.ndarray:
    return centre_of_pressure(ev.com_world, dm.total_mass, plan.posture.R_world_body,
                              ev.p_world_body, ev.wrench)


def _smooth_shift(shift: np.ndarray, dt: float, time_constant: float) -> np.ndarray:
    """A critically damped second-order follower of the commanded shift: a body the
    actuators can move (continuous velocity), for the full centre-of-pressure model."""
    out = np.empty_like(shift)
    x = shift[0].copy()
    v = np.zeros(2)
    w = 1.0 / time_constant
    for k in range(len(shift)):
        acc = w * w * (shift[k] - x) - 2.0 * w * v
        v = v + acc * dt
        x = x + v * dt
        out[k] = x
    return out


def _balance_shift(
    plan: CrawlPlan, cop0: np.ndarray, kappa: np.ndarray, support, settings: BalanceSettings
) -> np.ndarray:
    """Run the correction along the plan on the linearised centre of pressure."""
    n = len(plan.time)
    dt = float(plan.time[1] - plan.time[0])
    shift = np.zeros((n, 2))
    s = np.zeros(2)
    for k in range(n):
        cop = cop0[k] + kappa[k] * s
        s = balance_step(s, cop, kappa[k], support.triangle[k], support.line_point[k],
                         support.line_normal[k], dt, settings)
        shift[k] = s
    return shift


def simulate(
    pose: Pose,
    settings: GaitSettings | None = None,
    scale: float = 1.0,
    geometry: RobotGeometry = DEFAULT_GEOMETRY,
) -> GaitResult:
    """Walk ``pose`` scaled by ``scale`` for ``settings.seconds``; deterministic."""
    settings = settings or GaitSettings()
    posed = pose.scaled(scale)
    targets = posed.mirrored()
    dm = dynamics_model(geometry)
    plan = crawl(targets, time_grid(settings.seconds, settings.rate_hz),
                 settings.neutral_cycle_s, settings.swing_timing)
    n = len(plan.time)
    support = support_geometry(plan.p_world_foot, plan.swing_leg, targets.buffer_fraction)
    zero = np.zeros((n, 2))
    base = _kinematics(plan, targets, zero, dm, geometry)
    thesis = settings.cop_model == "thesis"
    if settings.balance:
        base = _with_wrench(base, plan, zero, dm, settings.cop_model)
        eps = 0.01
        probe = _kinematics(plan, targets, np.full((n, 2), eps), dm, geometry, base)
        kappa = (probe.com_world[:, :2] - base.com_world[:, :2]) / eps
        bs = settings.balance_settings
        dt = float(plan.time[1] - plan.time[0])
        if bs.method == "zmp":
            com_height = float(np.mean(base.com_world[:, 2]))
            shift = plan_zmp_shift(_cop(base, plan, dm), kappa, com_height, support.buffered,
                                   dt, bs.axes)
            shift = np.clip(shift, -bs.max_shift_m, bs.max_shift_m)
        else:
            shift = _balance_shift(plan, _cop(base, plan, dm), kappa, support, bs)
            if not thesis:
                shift = _smooth_shift(shift, dt, bs.follow_time_s)
        ev = _kinematics(plan, targets, shift, dm, geometry, base if thesis else None)
        ev = replace(ev, wrench=base.wrench) if thesis else _with_wrench(
            ev, plan, shift, dm, settings.cop_model)
    else:
        shift = zero
        ev = _with_wrench(base, plan, zero, dm, settings.cop_model)
    cop = _cop(ev, plan, dm)
    margin = polygon_margin(support.triangle, cop)

    torque = ratio = None
    if settings.torques:
        p_feet_xy = plan.p_world_foot[..., :2]
        share = contact_weights(p_feet_xy, plan.in_stance, cop)
        # the ground force (weight plus what the modelled motion needs), split by the shares
        ground = ev.wrench[:, :3] @ plan.posture.R_world_body.T
        ground[:, 2] += dm.total_mass * GRAVITY
        forces = share[..., None] * ground[:, None, :]
        torque = joint_torques(dm, ev.q, ev.v, ev.a, plan.posture.R_world_body, forces, geometry)
        ratio = np.abs(torque) / dm.effort_limit

    hips = np.stack([geometry.hip_position(leg) for leg in LEGS])
    clearance = tube_clearance(hips, ev.ik.p_body_knee, ev.ik.p_body_ankle, geometry)
    problems = _problems(plan.time, margin, ev.ik.clamped, ev.q, ratio, geometry,
                         settings.torque_limits_count, clearance)
    return GaitResult(
        pose_name=pose.name,
        pose_hash=pose.content_hash(),
        scale=float(scale),
        time=plan.time,
        p_world_body=ev.p_world_body,
        rpy_world_body=matrix_to_rpy(plan.posture.R_world_body),
        p_world_foot=plan.p_world_foot,
        p_body_foot=ev.p_body_foot,
        q=ev.q,
        swing_leg=plan.swing_leg,
        in_stance=plan.in_stance,
        support=support.triangle,
        buffered=support.buffered,
        com_xy=ev.com_world[:, :2],
        cop=cop,
        margin=margin,
        shift=shift,
        clamped=ev.ik.clamped,
        within_limits=_within_limits(ev.q, geometry),
        singularity_margin=ev.ik.singularity_margin,
        clearance=clearance,
        joint_speed=np.abs(ev.v),
        torque=torque,
        torque_ratio=ratio,
        cycle_s=plan.cycle_s,
        velocity=plan.velocity,
        step_length=float(targets.step_length_m),
        step_height=np.asarray(targets.step_height_m),
        stable=not problems,
        problems=tuple(problems),
    )


def _within_limits(q: np.ndarray, geometry: RobotGeometry) -> np.ndarray:
    lo, hi = np.array(geometry.joint_lower), np.array(geometry.joint_upper)
    return (q >= lo - 1e-9) & (q <= hi + 1e-9)


def _problems(time, margin, clamped, q, ratio, geometry, count_torque, clearance) -> list[str]:
    out = []
    if margin.min() < 0:
        k = int(np.argmin(margin))
        out.append(
            f"centre of pressure outside the support polygon for "
            f"{np.mean(margin < 0):.0%} of the time (worst {margin[k] * 1000:.1f} mm at "
            f"t = {time[k]:.2f} s)"
        )
    if clamped.any():
        k, leg = np.argwhere(clamped)[0]
        out.append(f"{LEGS[leg]} foot out of reach (first at t = {time[k]:.2f} s)")
    ok = _within_limits(q, geometry)
    if not ok.all():
        k, leg, j = np.argwhere(~ok)[0]
        lo, hi = geometry.joint_lower[j], geometry.joint_upper[j]
        out.append(
            f"joint {LEGS[leg]}_j{j + 1} at {np.degrees(q[k, leg, j]):.1f} deg is outside its "
            f"limits [{np.degrees(lo):.0f}, {np.degrees(hi):.0f}] deg (t = {time[k]:.2f} s)"
        )
    if clearance.min() < 0:
        k = int(np.argmin(clearance))
        out.append(f"legs collide: tubes {-clearance[k] * 1000:.1f} mm into each other at "
                   f"t = {time[k]:.2f} s")
    if count_torque and ratio is not None and ratio.max() > 1.0:
        k, leg, j = np.unravel_index(np.argmax(ratio), ratio.shape)
        out.append(
            f"joint {LEGS[leg]}_j{j + 1} needs {ratio[k, leg, j]:.0%} of its torque limit "
            f"(t = {time[k]:.2f} s)"
        )
    return out


@dataclass(frozen=True)
class ShrinkResult:
    """The largest scale at which a pose's gait runs stable, and the runs that found it."""

    scale: float
    """Largest stable scale found, to the resolution (1.0: the pose as authored is stable)."""
    authored: GaitResult
    """The gait of the pose as authored (scale 1)."""
    stable: GaitResult | None
    """The gait at ``scale`` (None if even the neutral pose is unstable)."""
    evaluations: int
    """Number of gait runs the search took."""


def check_settings(pose: Pose, settings: GaitSettings | None = None) -> GaitSettings:
    """Settings for judging a pose: two full cycles (the first settles the balance), sampled
    at the settings' rate but at most 1000 samples a cycle (a very slow pose's cycle is long)."""
    settings = settings or GaitSettings()
    s = abs(pose.speed_factor)
    if s == 0:
        raise ValueError(f"pose {pose.name!r}: speed_factor is 0; the crawl needs a nonzero "
                         "speed factor (negative walks backward)")
    cycle = settings.neutral_cycle_s / s
    rate = min(settings.rate_hz, max(1.0, 1000.0 / cycle))
    return replace(settings, seconds=2.0 * cycle, rate_hz=rate)


def _judge(pose: Pose, settings: GaitSettings | None, scale: float,
           geometry: RobotGeometry) -> GaitResult | None:
    """The gait of ``pose`` at ``scale`` over two of its own cycles (None: it cannot walk,
    its speed factor being 0 at this scale)."""
    shown = pose.scaled(scale)
    if shown.speed_factor == 0:
        return None
    return simulate(pose, check_settings(shown, settings), scale, geometry)


def max_stable_scale(
    pose: Pose,
    settings: GaitSettings | None = None,
    resolution: float = 0.01,
    geometry: RobotGeometry = DEFAULT_GEOMETRY,
    method: str = "bisect",
) -> ShrinkResult:
    """Reduce the pose's deviation from neutral along its own direction (the thesis) until
    its gait runs stable; the largest stable scale in [0, 1] to ``resolution``.

    Each scale is judged over two cycles of its own gait (``check_settings``; the other
    settings as given). ``method="bisect"`` (about 8 runs) assumes the unstable scales lie
    above the stable ones; ``method="scan"`` walks down from 1 one resolution step at a time
    and so finds the largest stable scale whatever the shape of the stable set.
    """
    if method not in ("bisect", "scan"):
        raise ValueError(f"method must be 'bisect' or 'scan', got {method!r}")
    steps = int(round(1.0 / resolution))
    authored = simulate(pose, check_settings(pose, settings), 1.0, geometry)
    evals = 1
    if authored.stable:
        return ShrinkResult(1.0, authored, authored, evals)

    def stable_at(k: int) -> GaitResult | None:
        nonlocal evals
        evals += 1
        run = _judge(pose, settings, k / steps, geometry)
        return run if run is not None and run.stable else None

    if method == "scan":
        for k in range(steps - 1, -1, -1):
            run = stable_at(k)
            if run is not None:
                return ShrinkResult(k / steps, authored, run, evals)
        return ShrinkResult(0.0, authored, None, evals)
    lo_run = stable_at(0)
    if lo_run is None:
        return ShrinkResult(0.0, authored, None, evals)
    lo, hi = 0, steps  # lo stable, hi unstable (in units of resolution)
    while hi - lo > 1:
        mid = (lo + hi) // 2
        run = stable_at(mid)
        if run is not None:
            lo, lo_run = mid, run
        else:
            hi = mid
    return ShrinkResult(lo / steps, authored, lo_run, evals)


def gait_summary(result: GaitResult) -> dict:
    """The gait's figures measured on its output arrays (JSON-ready, mm and s).

    Duty factor, swing order, step length and heights are read off the foot trajectories
    and contact flags, not restated from the settings.
    """
    t, stance, feet = result.time, result.in_stance, result.p_world_foot
    dt = t[1] - t[0]
    whole = int(np.floor(len(t) * dt / result.cycle_s + 1e-9))  # whole cycles in the run
    n_whole = int(round(whole * result.cycle_s / dt)) if whole else len(t)
    lifts = [tuple(x) for x in np.argwhere(stance[:-1] & ~stance[1:])]
    lifts += [(-1, leg) for leg in np.flatnonzero(~stance[0])]  # swinging from the start
    order = [LEGS[leg] for _, leg in sorted(lifts)]
    seq: list[str] = []
    for leg in order:
        if leg in seq:
            break
        seq.append(leg)
    steps, heights = [], []
    for leg in range(4):
        c = stance[:, leg]
        up = np.flatnonzero(c[:-1] & ~c[1:])
        down = np.flatnonzero(~c[:-1] & c[1:]) + 1
        for a in up:
            later = down[down > a]
            if len(later):
                steps.append(abs(feet[later[0], leg, 0] - feet[a, leg, 0]))
        heights.append(float(feet[~c, leg, 2].max()) if (~c).any() else 0.0)
    span = t[-1] - t[0]
    return {
        "pose": result.pose_name,
        "pose_hash": result.pose_hash,
        "scale": result.scale,
        "duration_s": float(span),
        "samples": len(t),
        "duty_factor": {leg: float(stance[:n_whole, i].mean()) for i, leg in enumerate(LEGS)},
        "swing_order": seq,
        "step_length_mm": float(np.mean(steps)) * 1000 if steps else 0.0,
        "step_height_mm": {leg: heights[i] * 1000 for i, leg in enumerate(LEGS)},
        "body_velocity_mm_s": float(
            (result.p_world_body[-1, 0] - result.p_world_body[0, 0]) / span * 1000),
        "body_height_mm": float(result.p_world_body[0, 2] * 1000),
        "body_pitch_deg": float(np.degrees(result.rpy_world_body[1])),
        "cycle_s": result.cycle_s,
        "min_margin_mm": result.min_margin * 1000,
        "max_shift_mm": float(np.abs(result.shift).max() * 1000),
        "stable": result.stable,
        "reachable": not bool(result.clamped.any()),
        "within_joint_limits": bool(result.within_limits.all()),
        "min_singularity_margin_deg": float(np.degrees(result.singularity_margin.min())),
        "min_leg_clearance_mm": float(result.clearance.min() * 1000),
        "peak_joint_speed_rad_s": float(result.joint_speed.max()),
        "peak_torque_ratio": result.peak_torque_ratio,
        "peak_torque_ratio_by_joint": (
            {f"{leg}_j{j + 1}": float(result.torque_ratio[:, i, j].max())
             for i, leg in enumerate(LEGS) for j in range(7)}
            if result.torque_ratio is not None else None),
        "problems": list(result.problems),
    }


@dataclass(frozen=True)
class LiveShrink:
    """The running form of the shrinking rule (thesis chapter 6): the scale in force of a gait
    that is judged cycle by cycle, lowered while unstable, raised again while stable."""

    target: float
    """The intensity the author asked for (1 = the pose as authored)."""
    scale: float
    """The scale in force."""
    ceiling: float
    """The lowest scale found unstable so far: climbing stops just below it."""
    stable_cycles: int = 0
    """Stable cycles in a row at the current scale."""
    step_down: float = 0.05
    """Scale decrement after an unstable cycle."""
    step_up: float = 0.01
    """Scale increment after ``settle_cycles`` stable cycles."""
    settle_cycles: int = 2
    """Stable cycles needed before climbing."""

    @staticmethod
    def start(target: float) -> LiveShrink:
        """The state for a newly chosen pose at intensity ``target``."""
        return LiveShrink(target=float(target), scale=float(target), ceiling=np.inf)


def live_shrink_step(state: LiveShrink, stable: bool) -> LiveShrink:
    """The state after one judged cycle at ``state.scale``."""
    if not stable:
        return replace(state, scale=max(0.0, round(state.scale - state.step_down, 6)),
                       ceiling=min(state.ceiling, state.scale), stable_cycles=0)
    n = state.stable_cycles + 1
    top = min(state.target, state.ceiling - state.step_up)
    if n >= state.settle_cycles and state.scale < top - 1e-12:
        return replace(state, scale=min(top, round(state.scale + state.step_up, 6)),
                       stable_cycles=0)
    return replace(state, stable_cycles=n)


@dataclass(frozen=True)
class BufferTuning:
    """The balance buffer of one pose tuned as the thesis did by hand, per emotion: the
    fraction whose gait keeps the largest margin."""

    fractions: np.ndarray
    """Buffer fractions tried."""
    min_margin: np.ndarray
    """Smallest stability margin of each one's gait, m."""
    max_shift: np.ndarray
    """Largest balance shift of each one's gait, m."""
    stable: np.ndarray
    """Whether each one's gait is stable."""
    best: float | None
    """The stable fraction with the largest margin (the smallest such within 1 mm), or None."""


def tune_buffer(
    pose: Pose,
    settings: GaitSettings | None = None,
    fractions: np.ndarray | None = None,
    geometry: RobotGeometry = DEFAULT_GEOMETRY,
) -> BufferTuning:
    """Walk ``pose`` with each buffer fraction (default 0 to 0.7 in steps of 0.05) over two
    cycles and pick the stable one with the largest margin; ties (within 1 mm) go to the
    smaller buffer, which sways the body less."""
    if fractions is None:
        fractions = np.round(np.arange(0.0, 0.701, 0.05), 2)
    fractions = np.asarray(fractions, dtype=float)
    if fractions.ndim != 1 or not len(fractions) or np.any((fractions < 0) | (fractions >= 1)):
        raise ValueError("buffer fractions must be a non-empty list of numbers in [0, 1)")
    margins, shifts, stable = [], [], []
    base = pose.to_dict()
    for f in fractions:
        p = Pose.from_dict({**base, "balance_buffer_fraction": float(f)})
        run = simulate(p, check_settings(p, settings), 1.0, geometry)
        margins.append(run.min_margin)
        shifts.append(float(np.abs(run.shift).max()))
        stable.append(run.stable)
    margins, stable = np.array(margins), np.array(stable)
    best = None
    if stable.any():
        top = margins[stable].max()
        best = float(fractions[stable & (margins >= top - 0.001)].min())
    return BufferTuning(fractions, margins, np.array(shifts), stable, best)
