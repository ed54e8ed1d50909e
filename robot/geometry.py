"""The one source of truth for the robot's dimensions, masses and limits.

Robot (body) frame as in the thesis: x forward, y left, z up, origin at the body centre.
Units: metres, kilograms, radians, newton-metres. The URDF in ``urdf/`` is generated from
:data:`DEFAULT_GEOMETRY` by :mod:`robot.urdf`; a test fails if the committed file differs.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

LEGS: tuple[str, ...] = ("FL", "FR", "HL", "HR")
"""Leg names in the order used by every array with a leg axis."""

LEFT_LEGS: tuple[str, ...] = ("FL", "HL")
"""The legs a pose defines; FR and HR are their mirror images across the x-z plane."""

SWING_ORDER: tuple[str, ...] = ("HR", "FR", "HL", "FL")
"""The crawl's swing order {RH, RF, LH, LF} (thesis, central pattern generator)."""

MIRROR_Y = np.diag([1.0, -1.0, 1.0])
"""Reflection across the body's x-z plane (left <-> right)."""

DH_FLIP_X = np.diag([-1.0, 1.0, 1.0])
"""The axis flip that turns a mirrored DH frame back into a right-handed one while keeping
the DH table identical (joint angles change sign)."""


def rot_x(a: float) -> np.ndarray:
    """Rotation matrix about x by ``a`` rad."""
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_z(a: float) -> np.ndarray:
    """Rotation matrix about z by ``a`` rad."""
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def transform(R: np.ndarray, p) -> np.ndarray:
    """The 4x4 homogeneous transform of rotation ``R`` and translation ``p``."""
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


@dataclass(frozen=True)
class ServoSpec:
    """The servo class every joint is built from."""

    name: str = "Dynamixel MX-64 class (126 g)"
    """What it is."""
    mass: float = 0.126
    """Mass of one servo, kg."""
    stall_torque: float = 6.0
    """Stall torque at 12 V, N m (the effort limit written to the URDF)."""
    max_speed: float = 6.6
    """No-load speed at 12 V, rad/s (63 rpm; the URDF velocity limit)."""


@dataclass(frozen=True)
class LinkSpec:
    """Mass and primitive shape of one leg link (the URDF visual, collision and inertia)."""

    mass: float
    """Link mass including the servo it carries, kg."""
    shape: str
    """"box" or "cylinder"; the inertia is that of the solid primitive."""
    size: tuple[float, ...]
    """Box (x, y, z) edge lengths, or cylinder (radius, length), m."""
    offset: tuple[float, float, float]
    """Centre of the primitive (and of mass) in the link's frame, m."""


@dataclass(frozen=True)
class RobotGeometry:
    """Every number of the robot (the thesis's Mr. Pete, completed where the thesis is silent).

    The thesis gives the body (350 mm x 250 mm), the 50 cm standing height, the 45 degree hip
    mounting and the DH table; the rest is chosen so that those hold (see README, robot card).
    """

    body_length: float = 0.350
    """Body length along x, m (thesis)."""
    body_width: float = 0.250
    """Body width along y, m (thesis); the hips sit at the corners."""
    body_thickness: float = 0.060
    """Body plate thickness along z (visual only), m."""
    body_mass: float = 2.0
    """Body mass: frame, battery, controller and the four hip servos (joint 1), kg."""
    d3: float = 0.230
    """Hip-to-knee link length (DH d3), m."""
    d5: float = 0.230
    """Knee-to-ankle link length (DH d5), m."""
    sole: float = 0.040
    """Ankle centre to sole, along the foot's -z axis, m. d3 + d5 + sole = 0.5 m: standing
    fully upright (legs straight down) puts the body 50 cm above the ground (thesis)."""
    mount_angle: float = np.pi / 4
    """Hip mounting angle below the body's x-y plane, rad (thesis: 45 degrees)."""
    mount_turn: float = -np.pi / 18
    """Turn of every hip mount about the vertical, rad (the thesis does not say): at -10
    degrees the long, deeply bent legs of the neutral pose pass each other (their tubes stay
    21 mm apart; with no turn they collide) and every built-in final pose walks with its
    legs clear, within the servos' speed and away from singularities."""
    servo: ServoSpec = field(default_factory=ServoSpec)
    """The servo class of all 28 joints."""
    link_masses: tuple[float, ...] = (0.15, 0.15, 0.20, 0.15, 0.20, 0.15, 0.05)
    """Masses of links 1..7 of each leg, kg: link i moves with joint i and carries servo i+1
    (126 g) with its bracket; links 3 and 5 add the thigh and shank tubes, link 7 is the foot."""
    joint_lower: tuple[float, ...] = tuple(np.deg2rad([-270, -165, -270, -150, -270, -165, -270]))
    """Lower joint limits theta1..theta7, rad. The twist joints (1, 3, 5, 7) run their servos
    in multi-turn mode, limited by the cables to +-270 degrees; the bending joints (2, 4, 6)
    by the brackets: 165 degrees, the knee folds to 150."""
    joint_upper: tuple[float, ...] = tuple(np.deg2rad([270, 165, 270, 150, 270, 165, 270]))
    """Upper joint limits theta1..theta7, rad."""
    knee_sign: tuple[int, ...] = (1, 1, -1, -1)
    """Sign of theta4 per leg (FL, FR, HL, HR): front knees bend back, hind knees forward."""

    @property
    def links(self) -> tuple[LinkSpec, ...]:
        """Mass and primitive shape of links 1..7 (servo boxes, thigh and shank tubes, foot)."""
        m = self.link_masses
        return (
            LinkSpec(m[0], "box", (0.045, 0.035, 0.05), (0.0, 0.0, 0.0)),
            LinkSpec(m[1], "box", (0.035, 0.05, 0.045), (0.0, 0.0, 0.0)),
            LinkSpec(m[2], "cylinder", (0.018, self.d3), (0.0, 0.0, self.d3 / 2)),
            LinkSpec(m[3], "box", (0.045, 0.035, 0.05), (0.0, 0.0, 0.0)),
            LinkSpec(m[4], "cylinder", (0.016, self.d5), (0.0, 0.0, self.d5 / 2)),
            LinkSpec(m[5], "box", (0.035, 0.045, 0.05), (0.0, 0.0, 0.0)),
            # Frame 7's -y axis is the foot's up axis: the foot block spans ankle to sole.
            LinkSpec(m[6], "box", (0.08, self.sole, 0.05), (0.0, self.sole / 2, 0.0)),
        )

    @property
    def leg_mass(self) -> float:
        """Mass of one leg, kg."""
        return float(sum(self.link_masses))

    @property
    def total_mass(self) -> float:
        """Mass of the whole robot, kg."""
        return self.body_mass + 4 * self.leg_mass

    @property
    def upright_height(self) -> float:
        """Body height above the ground with all legs straight down, m."""
        return self.d3 + self.d5 + self.sole

    def hip_position(self, leg: str) -> np.ndarray:
        """Hip (leg base frame origin) in the body frame, m."""
        fx = 1.0 if leg[0] == "F" else -1.0
        fy = 1.0 if leg[1] == "L" else -1.0
        return np.array([fx * self.body_length / 2, fy * self.body_width / 2, 0.0])

    def T_body_base(self, leg: str) -> np.ndarray:
        """The thesis's ^robot T_0: the leg's DH base frame in the body frame (4, 4).

        The straight leg of the zero configuration points along -z0, 45 degrees below the x-y
        plane (``mount_angle``), outward-sideways on the front legs and inward on the hind
        legs, whose mount is the front mount turned 180 degrees about the vertical; every
        mount is then turned by ``mount_turn`` about the vertical. The right legs are the
        mirror images of the left ones: ``R_right = MIRROR_Y @ R_left @ DH_FLIP_X``.
        """
        _check_leg(leg)
        # The -90 degree turn about z0 puts theta1 near +90 degrees on all four legs in the
        # neutral pose, far from the +-180 degree stops (the mirror maps theta1 to pi - theta1).
        R = rot_z(self.mount_turn) @ rot_x(-self.mount_angle) @ rot_z(-np.pi / 2)
        if leg[0] == "F":
            R = rot_z(np.pi) @ R
        if leg[1] == "R":
            R = MIRROR_Y @ R @ DH_FLIP_X
        return transform(R, self.hip_position(leg))

    def T_ankle_foot(self, leg: str) -> np.ndarray:
        """The thesis's ^ankle T_foot: the foot (sole) frame in DH frame 7 (4, 4).

        Joint 7's axis is the foot's y axis (ankle flexion), so the wrist stays far from its
        singularity when the shank is near vertical; the sole is ``sole`` below the ankle.
        """
        _check_leg(leg)
        R = rot_x(np.pi / 2)
        T = transform(R, R @ np.array([0.0, 0.0, -self.sole]))
        if leg[1] == "R":
            F = np.diag([-1.0, 1.0, 1.0, 1.0])
            T = F @ T @ np.diag([1.0, -1.0, 1.0, 1.0])
        return T

    def knee(self, leg: str) -> int:
        """Sign of theta4 for ``leg``."""
        return self.knee_sign[LEGS.index(leg)]


def _check_leg(leg: str) -> None:
    if leg not in LEGS:
        raise ValueError(f"leg must be one of {LEGS}, got {leg!r}")


DEFAULT_GEOMETRY = RobotGeometry()
"""The robot of the thesis as built here."""
