"""The crawl central pattern generator (thesis, "Central Pattern Generator").

Duty factor 0.75, swing order {RH, RF, LH, LF}, one leg in swing at a time, the swing foot on
half a sine wave in the world x-z plane, the body at constant velocity, height and
orientation, stance feet still on the ground (in the body frame they move at one third of the
swing foot's pace). The pose overlay sets the body posture (from where its feet stand), the
foot orientations and elbow angles (held through the gait), step heights, step length and
the speed factor.

World frame: the ground is z = 0, x is the walking direction, origin under the body at t = 0.
Pure functions of time: the same inputs give the same arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robot.geometry import LEGS, SWING_ORDER
from robot.pose import FootTargets

DUTY_FACTOR = 0.75
"""Fraction of the cycle each foot is on the ground (the crawl, the fastest static gait)."""

NEUTRAL_CYCLE_S = 2.0
"""Cycle period at speed factor 1, s: the neutral gait walks 80 mm per 2 s cycle."""

SWING_START = np.array([SWING_ORDER.index(leg) / 4.0 for leg in LEGS])
"""Phase (cycle fraction) at which each leg (LEGS order) lifts off: HR 0, FR 1/4, HL 1/2,
FL 3/4."""


@dataclass(frozen=True)
class BodyPosture:
    """The body's posture over flat ground implied by where a pose puts its feet."""

    R_world_body: np.ndarray
    """Body orientation in the world (3, 3): the pose's foot plane made level, no yaw."""
    height: float
    """Height of the body origin above the ground, m."""
    p_world_foot0: np.ndarray
    """(4, 3) foot positions at the centre of their stroke, world frame with the body origin
    at (0, 0, height); their z is 0."""


def body_posture(targets: FootTargets) -> BodyPosture:
    """Level the plane through the pose's feet (left-right symmetric, so they are coplanar)."""
    p = np.asarray(targets.foot_position_m)
    normal = np.cross(p[1] - p[0], p[2] - p[0])
    normal = normal / np.linalg.norm(normal)
    if normal[2] < 0:
        normal = -normal
    # rotation about y taking the plane normal (body frame) to the world's z axis
    pitch = np.arctan2(normal[0], normal[2])
    c, s = np.cos(pitch), np.sin(pitch)
    R = np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])
    height = float(-(normal @ p[0]))
    p_world = p @ R.T + [0.0, 0.0, height]
    p_world[:, 2] = 0.0  # exact for a symmetric pose; removes rounding
    return BodyPosture(R_world_body=R, height=height, p_world_foot0=p_world)


@dataclass(frozen=True)
class CrawlPlan:
    """Feet and body of the crawl over a time grid, before any balance shift (world frame)."""

    time: np.ndarray
    """(N,) sample times, s."""
    phase: np.ndarray
    """(N,) cycle phase in [0, 1)."""
    swing_leg: np.ndarray
    """(N,) index into LEGS of the leg in swing."""
    swing_progress: np.ndarray
    """(N,) progress of that swing in [0, 1)."""
    p_world_body: np.ndarray
    """(N, 3) body origin, m."""
    p_world_foot: np.ndarray
    """(N, 4, 3) foot (sole) positions, m."""
    in_stance: np.ndarray
    """(N, 4) True where the foot is on the ground."""
    posture: BodyPosture
    """The constant body posture."""
    cycle_s: float
    """Cycle period, s."""
    velocity: float
    """Body velocity along world x, m/s (negative walks backward)."""


SWING_TIMINGS = ("cycloid", "linear")
"""How the swing foot moves along its half-sine path: "linear" advances it at constant speed
(the thesis's literal CPG: the foot's velocity jumps at lift-off and touch-down, so its
accelerations, and the Newton-Euler wrench, are unbounded there); "cycloid" eases it in and
out so that position, velocity and acceleration are continuous (the default)."""


def swing_fraction(sw: np.ndarray, timing: str = "cycloid") -> np.ndarray:
    """Fraction of the step length covered at swing progress ``sw`` in [0, 1]."""
    if timing == "linear":
        return sw
    if timing == "cycloid":
        return sw - np.sin(2 * np.pi * sw) / (2 * np.pi)
    raise ValueError(f"swing timing must be one of {SWING_TIMINGS}, got {timing!r}")


def crawl(
    targets: FootTargets,
    time: np.ndarray,
    neutral_cycle_s: float = NEUTRAL_CYCLE_S,
    swing_timing: str = "cycloid",
) -> CrawlPlan:
    """Foot and body trajectories of the crawl for a pose's targets at the given times.

    The phase runs at ``|s| / neutral_cycle_s`` per second whatever the sign of the speed
    factor s, so the swing order stays {RH, RF, LH, LF}; the sign sets the direction. Each
    foot advances one step length per cycle, in a quarter of the cycle, along a half sine
    in the world x-z plane: z = h sin(pi x / L), x from 0 to L (``swing_timing`` says how
    fast along it).
    """
    t = np.asarray(time, dtype=float)
    s = float(targets.speed_factor)
    if s == 0.0:
        raise ValueError("speed_factor is 0: the crawl needs a nonzero speed factor")
    direction = np.sign(s)
    cycle = neutral_cycle_s / abs(s)
    L = float(targets.step_length_m)
    posture = body_posture(targets)
    cycles = t / cycle
    phase = np.mod(cycles, 1.0)
    swing_leg = np.array([LEGS.index(SWING_ORDER[k]) for k in range(4)])[
        np.minimum((phase * 4).astype(int), 3)
    ]
    u = np.mod(cycles[:, None] - SWING_START[None, :], 1.0)  # (N, 4) leg phase since liftoff
    swinging = u < 1.0 - DUTY_FACTOR
    sw = u / (1.0 - DUTY_FACTOR)
    along = swing_fraction(np.clip(sw, 0.0, 1.0), swing_timing)
    # body-relative stroke offset along the walking direction: -3L/8 at liftoff, +3L/8 at
    # touchdown, back again at the body's speed over the stance
    stroke = 0.75 * L
    # (in the world the swing foot covers L while the body covers L/4: relative stroke 3L/4)
    offset = np.where(swinging, -stroke / 2 + L * along - L * (1.0 - DUTY_FACTOR) * sw,
                      stroke / 2 - stroke * (u - (1.0 - DUTY_FACTOR)) / DUTY_FACTOR)
    x_body = direction * L * cycles
    p_body = np.stack([x_body, np.zeros_like(t), np.full_like(t, posture.height)], axis=1)
    feet = np.repeat(posture.p_world_foot0[None], len(t), axis=0)
    feet[..., 0] += x_body[:, None] + direction * offset
    heights = np.asarray(targets.step_height_m)
    feet[..., 2] = np.where(swinging, heights[None, :] * np.sin(np.pi * along), 0.0)
    progress = np.take_along_axis(sw, swing_leg[:, None], axis=1)[:, 0]
    return CrawlPlan(
        time=t,
        phase=phase,
        swing_leg=swing_leg,
        swing_progress=progress,
        p_world_body=p_body,
        p_world_foot=feet,
        in_stance=~swinging,
        posture=posture,
        cycle_s=cycle,
        velocity=direction * L / cycle,
    )


MAX_SAMPLES = 2_000_000
"""Longest run, in samples (about 5 h of gait at 100 Hz; a few GB of arrays)."""


def time_grid(seconds: float, rate_hz: float) -> np.ndarray:
    """Sample times 0, 1/rate, ... below ``seconds`` (validated)."""
    if not (np.isfinite(seconds) and seconds > 0):
        raise ValueError(f"seconds must be a positive number, got {seconds!r}")
    if not (np.isfinite(rate_hz) and 1 <= rate_hz <= 10_000):
        raise ValueError(f"rate must be between 1 and 10000 Hz, got {rate_hz!r}")
    n = int(np.floor(seconds * rate_hz + 1e-9))
    if n > MAX_SAMPLES:
        raise ValueError(f"{seconds:g} s at {rate_hz:g} Hz is {n} samples, more than "
                         f"{MAX_SAMPLES}; shorten the time span or lower the rate")
    return np.arange(max(n, 2)) / rate_hz
