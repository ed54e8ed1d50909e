"""Emotive poses as data: deviations from the neutral pose (thesis "Pose Creation", Tables 2-6).

A pose is defined on the left side only; the right side is its mirror image across the body's
x-z plane. Robot (body) frame: x forward, y left, z up, origin at the body centre.

Units are part of every name: foot positions, step heights and step length in millimetres,
angles in radians. Foot orientations are Euler angles, extrinsic X-Y-Z roll-pitch-yaw,
``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)`` (the URDF ``rpy`` convention). The neutral foot
orientations are zero, so a foot's absolute Euler angles equal its deviation.

Every deviation (foot position, foot Euler angles, elbow angle, step height, step length) is
relative to the neutral pose (``NEUTRAL_*``). Two quantities are absolute: the speed factor
``s`` (neutral 1.0, negative walks backward) and the balance buffer fraction.

The on-disk format is versioned JSON (``"schema": "emogait.pose/1"``, see
``robot/data/pose.schema.json``). Loading validates everything first and raises a single
:class:`PoseError` listing every problem; no half-loaded pose ever exists.

This module depends on numpy and the standard library only.
"""

from __future__ import annotations

import contextlib
import difflib
import hashlib
import json
import math
import numbers
import os
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import cache, lru_cache
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

# --------------------------------------------------------------------------------------------
# Constants
# --------------------------------------------------------------------------------------------

SCHEMA_ID = "emogait.pose/1"
"""The ``schema`` value this module reads and writes."""

_SCHEMA_FAMILY = "emogait.pose/"

DATA_DIR = Path(__file__).parent / "data"
"""Package data directory (``robot/data``)."""

POSES_DIR = DATA_DIR / "poses"
"""The built-in pose library: one ``<name>.json`` per pose."""

SCHEMA_PATH = DATA_DIR / "pose.schema.json"
"""JSON Schema (draft 2020-12) of the pose file format."""

LEG_ORDER: tuple[str, ...] = ("FL", "FR", "HL", "HR")
"""Leg order of every array with a leg axis (same as ``robot.geometry.LEGS``)."""

NEUTRAL_FRONT_LEFT_FOOT_MM: tuple[float, float, float] = (150.0, 200.0, -300.0)
"""Neutral front-left foot position in the body frame, mm (thesis Table 2)."""

NEUTRAL_HIND_LEFT_FOOT_MM: tuple[float, float, float] = (-130.0, 200.0, -300.0)
"""Neutral hind-left foot position in the body frame, mm (thesis Table 2)."""

NEUTRAL_FOOT_EULER_RAD: tuple[float, float, float] = (0.0, 0.0, 0.0)
"""Neutral foot orientation (roll, pitch, yaw), rad, front and hind (thesis Table 2)."""

NEUTRAL_FRONT_ELBOW_RAD: float = -math.pi / 2
"""Neutral front-left elbow (knee) angle relative to the body, rad (thesis Table 2)."""

NEUTRAL_HIND_ELBOW_RAD: float = math.pi / 2
"""Neutral hind-left elbow (knee) angle relative to the body, rad (thesis Table 2)."""

NEUTRAL_STEP_LENGTH_MM: float = 80.0
"""Neutral step length, mm (thesis, "Central Pattern Generator": 80 mm step length)."""

NEUTRAL_FRONT_STEP_HEIGHT_MM: float = 40.0
"""Neutral front step height, mm (thesis, "Central Pattern Generator": 40 mm step height)."""

NEUTRAL_HIND_STEP_HEIGHT_MM: float = 40.0
"""Neutral hind step height, mm (same 40 mm as the front)."""

NEUTRAL_SPEED_FACTOR: float = 1.0
"""Neutral speed factor (thesis Table 2)."""

DEFAULT_BALANCE_BUFFER_FRACTION: float = 0.2
"""Default fraction by which the support polygon is shrunk for balancing."""

MAX_POSITION_DEVIATION_MM = 1000.0
"""Largest plausible |foot position deviation| per axis, mm; beyond it the unit is suspect."""

MAX_ANGLE_DEVIATION_RAD = 2 * math.pi
"""Largest plausible |angle deviation|, rad; beyond it the value is probably in degrees."""

MAX_STEP_DEVIATION_MM = 1000.0
"""Largest plausible |step height or step length deviation|, mm."""

MAX_ABS_SPEED_FACTOR = 10.0
"""Largest plausible |speed factor|."""

DEVIATION_VECTOR_LABELS: tuple[str, ...] = tuple(
    [
        f"{leg}.{name}"
        for leg in ("front_left", "hind_left")
        for name in (
            "foot_position_mm[0]",
            "foot_position_mm[1]",
            "foot_position_mm[2]",
            "foot_euler_rad[0]",
            "foot_euler_rad[1]",
            "foot_euler_rad[2]",
            "elbow_rad",
            "step_height_mm",
        )
    ]
    + ["step_length_mm", "speed_factor - 1"]
)
"""What each entry of :meth:`Pose.deviation_vector` is (mixed units: mm and rad)."""

_LEGS = ("front_left", "hind_left")
_LEG_KEYS = ("foot_position_mm", "foot_euler_rad", "elbow_rad", "step_height_mm")
_TOP_KEYS = (
    "schema",
    "name",
    "description",
    "source",
    "front_left",
    "hind_left",
    "step_length_mm",
    "speed_factor",
    "balance_buffer_fraction",
)
_TOP_REQUIRED = ("schema", "name", "front_left", "hind_left", "step_length_mm", "speed_factor")
_NEUTRAL_STEP_HEIGHT = {
    "front_left": NEUTRAL_FRONT_STEP_HEIGHT_MM,
    "hind_left": NEUTRAL_HIND_STEP_HEIGHT_MM,
}
_AXES = {"foot_position_mm": ("x", "y", "z"), "foot_euler_rad": ("roll", "pitch", "yaw")}
_MISSING_HINTS = {
    "schema": f'add "schema": "{SCHEMA_ID}"',
    "name": 'add "name": "<short name>"',
    "front_left": "add the front-left leg object with foot_position_mm, foot_euler_rad, "
    "elbow_rad and step_height_mm (deviations from neutral)",
    "hind_left": "add the hind-left leg object with foot_position_mm, foot_euler_rad, "
    "elbow_rad and step_height_mm (deviations from neutral)",
    "foot_position_mm": "add the foot position deviation from neutral in millimetres, "
    "e.g. [0.0, 0.0, 0.0]",
    "foot_euler_rad": "add the foot orientation deviation as roll, pitch, yaw in radians, "
    "e.g. [0.0, 0.0, 0.0]",
    "elbow_rad": "add the elbow angle deviation from neutral in radians, e.g. 0.0",
    "step_height_mm": "add the step height deviation from neutral in millimetres, e.g. 0.0",
    "step_length_mm": "add the step length deviation from neutral in millimetres, e.g. 0.0",
    "speed_factor": "add the (absolute) speed factor, 1.0 = neutral speed",
}
# Unit suffixes recognised on a known quantity given in the wrong unit: suffix -> the fix.
_LENGTH_UNITS = {
    "m": "multiply by 1000",
    "metres": "multiply by 1000",
    "meters": "multiply by 1000",
    "cm": "multiply by 10",
    "in": "multiply by 25.4",
    "inch": "multiply by 25.4",
    "": "make sure the values are in millimetres",
}
_ANGLE_UNITS = {
    "deg": "multiply by pi/180",
    "degrees": "multiply by pi/180",
    "": "make sure the values are in radians",
}
_QUANTITIES = {
    # base name -> (expected key, unit table, wording of the rule)
    "foot_position": ("foot_position_mm", _LENGTH_UNITS, "positions are in millimetres"),
    "foot_euler": ("foot_euler_rad", _ANGLE_UNITS, "angles are in radians"),
    "elbow": ("elbow_rad", _ANGLE_UNITS, "angles are in radians"),
    "step_height": ("step_height_mm", _LENGTH_UNITS, "step heights are in millimetres"),
    "step_length": ("step_length_mm", _LENGTH_UNITS, "step lengths are in millimetres"),
}


# --------------------------------------------------------------------------------------------
# Errors
# --------------------------------------------------------------------------------------------


class PoseError(ValueError):
    """An invalid pose (file or values). ``problems`` lists every problem found, each a string
    starting with its field path (``front_left.foot_position_mm[2]: ...``) and saying the fix;
    ``source`` is the file (or other origin) when known."""

    def __init__(self, problems: Sequence[str], source: str | os.PathLike[str] | None = None):
        self.problems: list[str] = list(problems) or ["unknown problem"]
        self.source: str | None = None if source is None else str(source)
        super().__init__(str(self))

    def __str__(self) -> str:
        n = len(self.problems)
        head = f"invalid pose ({n} problem{'s' if n != 1 else ''})"
        if self.source:
            head = f"{self.source}: {head}"
        return head + ":\n" + "\n".join(f"  {p}" for p in self.problems)


# --------------------------------------------------------------------------------------------
# Low-level value checks (shared by the file loader and the dataclass constructors)
# --------------------------------------------------------------------------------------------


def _json_type(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return f"boolean {'true' if value else 'false'}"
    if isinstance(value, str):
        return f"string {value!r}"
    if isinstance(value, Mapping):
        return "an object"
    if isinstance(value, Sequence):
        return "an array"
    if isinstance(value, numbers.Real):
        return "a number"
    return type(value).__name__


def _number(value: Any, path: str, problems: list[str]) -> float | None:
    """``value`` as a finite float, or None after appending a problem."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        hint = ""
        if isinstance(value, str):
            with contextlib.suppress(ValueError):
                float(value)
                hint = "; write the number without quotes"
        problems.append(f"{path}: expected a number, got {_json_type(value)}{hint}")
        return None
    x = float(value)
    if math.isnan(x):
        problems.append(f"{path}: NaN is not allowed; write a finite number")
        return None
    if math.isinf(x):
        problems.append(
            f"{path}: {'-' if x < 0 else ''}Infinity is not allowed; write a finite number"
        )
        return None
    return x + 0.0  # -0.0 -> 0.0, so equal values hash equally


def _vector3(
    value: Any, path: str, problems: list[str], axes: Sequence[str] = ("x", "y", "z")
) -> tuple[float, float, float] | None:
    """``value`` as a tuple of three finite floats, or None after appending problem(s)."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, str | bytes | Mapping) or not isinstance(value, Sequence):
        problems.append(
            f"{path}: expected an array of 3 numbers [{', '.join(axes)}], got {_json_type(value)}"
        )
        return None
    if len(value) != 3:
        problems.append(f"{path}: expected 3 numbers [{', '.join(axes)}], got {len(value)}")
        return None
    before = len(problems)
    out = [_number(v, f"{path}[{i}]", problems) for i, v in enumerate(value)]
    if len(problems) != before:
        return None
    return (out[0], out[1], out[2])  # type: ignore[return-value]


def _string(value: Any, path: str, problems: list[str], *, nonempty: bool = False) -> str | None:
    if not isinstance(value, str):
        problems.append(f"{path}: expected a string, got {_json_type(value)}")
        return None
    if nonempty and not value.strip():
        problems.append(f"{path}: must not be empty; give the pose a short name")
        return None
    return value


def _range_problems(values: Mapping[str, Any]) -> list[str]:
    """Plausibility checks on type-checked motion values (a ``to_dict``-shaped mapping whose
    entries may be None where the type check already failed)."""
    problems: list[str] = []
    for leg in _LEGS:
        d = values.get(leg) or {}
        pos = d.get("foot_position_mm")
        if pos is not None:
            for i, v in enumerate(pos):
                if abs(v) > MAX_POSITION_DEVIATION_MM:
                    problems.append(
                        f"{leg}.foot_position_mm[{i}]: {v:g} mm is implausible for a foot "
                        f"position deviation (limit ±{MAX_POSITION_DEVIATION_MM:g} mm); "
                        "positions are deviations from neutral in millimetres: convert the value"
                    )
        eul = d.get("foot_euler_rad")
        if eul is not None:
            for i, v in enumerate(eul):
                if abs(v) > MAX_ANGLE_DEVIATION_RAD:
                    problems.append(
                        f"{leg}.foot_euler_rad[{i}]: {v:g} rad is beyond ±2π, implausible for an "
                        f"angle; angles are in radians: if this is degrees, multiply by pi/180 "
                        f"({math.radians(v):.6g} rad)"
                    )
        elbow = d.get("elbow_rad")
        if elbow is not None and abs(elbow) > MAX_ANGLE_DEVIATION_RAD:
            problems.append(
                f"{leg}.elbow_rad: {elbow:g} rad is beyond ±2π, implausible for an angle; angles "
                f"are in radians: if this is degrees, multiply by pi/180 "
                f"({math.radians(elbow):.6g} rad)"
            )
        step = d.get("step_height_mm")
        if step is not None:
            problems += _step_problems(
                f"{leg}.step_height_mm", step, _NEUTRAL_STEP_HEIGHT[leg], "step height"
            )
    step_length = values.get("step_length_mm")
    if step_length is not None:
        problems += _step_problems(
            "step_length_mm", step_length, NEUTRAL_STEP_LENGTH_MM, "step length"
        )
    s = values.get("speed_factor")
    if s is not None and abs(s) > MAX_ABS_SPEED_FACTOR:
        problems.append(
            f"speed_factor: {s:g} is implausible (limit ±{MAX_ABS_SPEED_FACTOR:g}); the speed "
            "factor is absolute: 1.0 = neutral speed, 0.5 = half speed, negative walks backward"
        )
    f = values.get("balance_buffer_fraction")
    if f is not None and not 0.0 <= f < 1.0:
        if 1.0 <= f <= 100.0:
            fix = f"if it is a percentage, divide by 100 ({f / 100:g})"
        else:
            fix = "use a fraction 0 <= f < 1 (default 0.2)"
        problems.append(
            f"balance_buffer_fraction: {f:g} is not a fraction in [0, 1) of the support polygon; "
            + fix
        )
    return problems


def _step_problems(path: str, v: float, neutral: float, what: str) -> list[str]:
    if abs(v) > MAX_STEP_DEVIATION_MM:
        return [
            f"{path}: {v:g} mm is implausible for a {what} deviation (limit "
            f"±{MAX_STEP_DEVIATION_MM:g} mm); {what}s are deviations from neutral in millimetres: "
            "convert the value"
        ]
    if neutral + v < 0.0:
        return [
            f"{path}: deviation {v:g} mm gives a negative {what} ({neutral + v:g} mm = neutral "
            f"{neutral:g} mm + deviation); it must be >= {-neutral:g} mm"
        ]
    return []


# --------------------------------------------------------------------------------------------
# Data classes
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class LegDeviation:
    """One left leg's deviation from the neutral pose."""

    foot_position_mm: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """Foot position deviation (x, y, z) from neutral in the body frame, mm."""

    foot_euler_rad: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """Foot orientation deviation as extrinsic X-Y-Z Euler angles (roll, pitch, yaw), rad.
    Neutral orientations are zero, so these are also the foot's absolute Euler angles."""

    elbow_rad: float = 0.0
    """Elbow (knee) angle deviation from neutral, rad."""

    step_height_mm: float = 0.0
    """Step height deviation from neutral (40 mm), mm."""

    def __post_init__(self) -> None:
        problems: list[str] = []
        pos = _vector3(self.foot_position_mm, "foot_position_mm", problems)
        eul = _vector3(self.foot_euler_rad, "foot_euler_rad", problems, _AXES["foot_euler_rad"])
        elbow = _number(self.elbow_rad, "elbow_rad", problems)
        step = _number(self.step_height_mm, "step_height_mm", problems)
        if problems:
            raise PoseError(problems)
        object.__setattr__(self, "foot_position_mm", pos)
        object.__setattr__(self, "foot_euler_rad", eul)
        object.__setattr__(self, "elbow_rad", elbow)
        object.__setattr__(self, "step_height_mm", step)

    def to_dict(self) -> dict[str, Any]:
        """The leg's JSON object (``front_left``/``hind_left`` in a pose file)."""
        return {
            "foot_position_mm": list(self.foot_position_mm),
            "foot_euler_rad": list(self.foot_euler_rad),
            "elbow_rad": self.elbow_rad,
            "step_height_mm": self.step_height_mm,
        }

    def vector(self) -> np.ndarray:
        """The leg's 8 deviations: position (3, mm), Euler (3, rad), elbow (rad), step (mm)."""
        return np.array(
            [*self.foot_position_mm, *self.foot_euler_rad, self.elbow_rad, self.step_height_mm]
        )

    @classmethod
    def from_vector(cls, v: Sequence[float] | np.ndarray) -> LegDeviation:
        """Inverse of :meth:`vector`."""
        v = [float(x) for x in v]
        if len(v) != 8:
            raise ValueError(f"a leg deviation vector has 8 entries, got {len(v)}")
        return cls(
            foot_position_mm=(v[0], v[1], v[2]),
            foot_euler_rad=(v[3], v[4], v[5]),
            elbow_rad=v[6],
            step_height_mm=v[7],
        )


@dataclass(frozen=True, eq=False)
class FootTargets:
    """Absolute targets of all four feet (the left side and its mirror image), SI units.

    Leg axis order is :data:`LEG_ORDER` (FL, FR, HL, HR). The right side is the left side
    mirrored across the body's x-z plane: y negated, roll and yaw negated (pitch kept), elbow
    angle negated. Arrays are read-only."""

    LEGS: ClassVar[tuple[str, ...]] = LEG_ORDER

    foot_position_m: np.ndarray
    """Absolute foot positions in the body frame, m, shape (4, 3)."""

    foot_euler_rad: np.ndarray
    """Absolute foot orientations, extrinsic X-Y-Z roll-pitch-yaw, rad, shape (4, 3)."""

    elbow_rad: np.ndarray
    """Absolute elbow (knee) angles relative to the body, rad, shape (4,)."""

    step_height_m: np.ndarray
    """Swing step height of each foot, m, shape (4,)."""

    step_length_m: float
    """Step length, m."""

    speed_factor: float
    """Absolute speed factor (1.0 = neutral speed, negative walks backward)."""

    buffer_fraction: float
    """Fraction by which the support polygon is shrunk for balancing, 0 <= f < 1."""

    def __post_init__(self) -> None:
        for name, shape in (
            ("foot_position_m", (4, 3)),
            ("foot_euler_rad", (4, 3)),
            ("elbow_rad", (4,)),
            ("step_height_m", (4,)),
        ):
            a = np.array(getattr(self, name), dtype=float)
            if a.shape != shape:
                raise ValueError(f"FootTargets.{name} must have shape {shape}, got {a.shape}")
            a.setflags(write=False)
            object.__setattr__(self, name, a)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form: per-leg absolute targets (SI units) plus the gait scalars."""
        return {
            "legs": {
                leg: {
                    "foot_position_m": self.foot_position_m[i].tolist(),
                    "foot_euler_rad": self.foot_euler_rad[i].tolist(),
                    "elbow_rad": float(self.elbow_rad[i]),
                    "step_height_m": float(self.step_height_m[i]),
                }
                for i, leg in enumerate(self.LEGS)
            },
            "step_length_m": self.step_length_m,
            "speed_factor": self.speed_factor,
            "buffer_fraction": self.buffer_fraction,
        }


@dataclass(frozen=True, kw_only=True)
class Pose:
    """An emotive pose: the left legs' deviations from neutral plus the gait's speed factor and
    balance buffer. Immutable; construction validates every value (raising :class:`PoseError`).
    Equality compares every field including the name; use :meth:`content_hash` to compare
    motions only."""

    name: str = "unnamed"
    """Short identifier (built-ins: the file stem, e.g. ``happy``)."""

    front_left: LegDeviation = field(default_factory=LegDeviation)
    """Front-left leg deviation from neutral; the front-right leg is its mirror image."""

    hind_left: LegDeviation = field(default_factory=LegDeviation)
    """Hind-left leg deviation from neutral; the hind-right leg is its mirror image."""

    step_length_mm: float = 0.0
    """Step length deviation from neutral (80 mm), mm."""

    speed_factor: float = NEUTRAL_SPEED_FACTOR
    """Absolute speed factor s: 1.0 = neutral speed, negative walks backward. Scaled by alpha
    as 1 + alpha * (s - 1)."""

    balance_buffer_fraction: float = DEFAULT_BALANCE_BUFFER_FRACTION
    """Absolute fraction 0 <= f < 1 by which the support polygon is shrunk; never scaled."""

    description: str = ""
    """Free text: what the pose looks like."""

    source: str = ""
    """Free text: where the numbers come from."""

    def __post_init__(self) -> None:
        problems: list[str] = []
        for key in ("name", "description", "source"):
            _string(getattr(self, key), key, problems, nonempty=key == "name")
        for leg in _LEGS:
            if not isinstance(getattr(self, leg), LegDeviation):
                problems.append(
                    f"{leg}: expected a LegDeviation, got {type(getattr(self, leg)).__name__}"
                )
        scalars = {}
        for key in ("step_length_mm", "speed_factor", "balance_buffer_fraction"):
            scalars[key] = _number(getattr(self, key), key, problems)
        if problems:
            raise PoseError(problems)
        for key, value in scalars.items():
            object.__setattr__(self, key, value)
        problems = _range_problems(self._motion_dict())
        if problems:
            raise PoseError(problems, self.name)

    # ---- constructors -----------------------------------------------------------------------

    @classmethod
    def neutral(cls) -> Pose:
        """The neutral pose: all deviations zero, speed factor 1, default balance buffer."""
        return cls(
            name="neutral",
            description="The neutral crawl: no deviation from neutral, neutral speed.",
            source="thesis Table 2; 80 mm step length and 40 mm step height from the "
            "'Central Pattern Generator' section",
        )

    @classmethod
    def from_dict(cls, d: Any, *, source: str | os.PathLike[str] | None = None) -> Pose:
        """Validate a pose file's JSON object and build the pose. Raises one :class:`PoseError`
        listing every problem (``source`` names the origin in the message)."""
        problems = _parse_problems(d)
        if problems:
            raise PoseError(problems, source)
        legs = {leg: LegDeviation(**{k: d[leg][k] for k in _LEG_KEYS}) for leg in _LEGS}
        return cls(
            name=d["name"],
            description=d.get("description", ""),
            source=d.get("source", ""),
            step_length_mm=d["step_length_mm"],
            speed_factor=d["speed_factor"],
            balance_buffer_fraction=d.get(
                "balance_buffer_fraction", DEFAULT_BALANCE_BUFFER_FRACTION
            ),
            **legs,
        )

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Pose:
        """Read a pose file. Unreadable files, invalid JSON and invalid poses all raise one
        :class:`PoseError` naming the file (and, for JSON syntax, the line and column)."""
        path = Path(path)
        try:
            text = path.read_bytes().decode("utf-8-sig")
        except OSError as exc:
            raise PoseError([f"{path}: cannot read the file: {exc.strerror or exc}"], path) from exc
        except UnicodeDecodeError as exc:
            raise PoseError(
                [f"{path}: not UTF-8 text (byte {exc.start}); save the file as UTF-8"], path
            ) from exc
        try:
            data = json.loads(text, object_pairs_hook=_JsonObject.from_pairs)
        except json.JSONDecodeError as exc:
            raise PoseError(
                [f"{path}:{exc.lineno}:{exc.colno}: invalid JSON: {exc.msg}"], path
            ) from exc
        return cls.from_dict(data, source=path)

    @classmethod
    def builtin_names(cls) -> tuple[str, ...]:
        """Names of the built-in poses: ``neutral`` first, then alphabetical."""
        return _builtin_names()

    @classmethod
    def builtin(cls, name: str) -> Pose:
        """A pose from the built-in library (``robot/data/poses/<name>.json``). An unknown name
        raises ValueError listing the available names."""
        names = _builtin_names()
        if name not in names:
            raise ValueError(f"unknown built-in pose {name!r}; available: {', '.join(names)}")
        return _load_builtin(name)

    @classmethod
    def resolve(cls, spec: str | os.PathLike[str]) -> Pose:
        """A built-in name or a pose file path. A bare built-in name wins over a file of the
        same name in the working directory (write ``./happy`` to force the file)."""
        text = os.fspath(spec)
        if text in _builtin_names():
            return _load_builtin(text)
        looks_like_path = (
            os.sep in text or "/" in text or text.endswith(".json") or Path(text).exists()
        )
        if looks_like_path:
            return cls.load(text)
        raise ValueError(
            f"{text!r} is neither a built-in pose ({', '.join(_builtin_names())}) nor a path to "
            "a pose file"
        )

    @classmethod
    def from_deviation_vector(cls, v: Sequence[float] | np.ndarray, **metadata: Any) -> Pose:
        """Inverse of :meth:`deviation_vector`; ``metadata`` sets name, description, source and
        balance_buffer_fraction."""
        return cls(**metadata).with_deviation_vector(v)

    # ---- serialisation ----------------------------------------------------------------------

    def to_dict(self) -> dict[str, Any]:
        """The pose file's JSON object (``"schema": "emogait.pose/1"``)."""
        return {
            "schema": SCHEMA_ID,
            "name": self.name,
            "description": self.description,
            "source": self.source,
            **self._motion_dict(with_schema=False),
        }

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the pose file atomically (a temporary file in the same directory, then
        ``os.replace``): readers see the old file or the new one, never a partial one."""
        _atomic_write_text(Path(path), dumps_pretty(self.to_dict()) + "\n")

    def _motion_dict(self, *, with_schema: bool = False) -> dict[str, Any]:
        d: dict[str, Any] = {"schema": SCHEMA_ID} if with_schema else {}
        d.update(
            front_left=self.front_left.to_dict(),
            hind_left=self.hind_left.to_dict(),
            step_length_mm=self.step_length_mm,
            speed_factor=self.speed_factor,
            balance_buffer_fraction=self.balance_buffer_fraction,
        )
        return d

    def canonical_json(self) -> str:
        """Canonical JSON of everything that defines the motion: the deviations, the speed
        factor, the balance buffer and the schema version (not name, description, source).
        Sorted keys, no whitespace, floats as Python ``repr`` (-0.0 written as 0.0)."""
        return json.dumps(
            self._motion_dict(with_schema=True),
            sort_keys=True,
            separators=(",", ":"),
            allow_nan=False,
            ensure_ascii=True,
        )

    def content_hash(self) -> str:
        """Hex SHA-256 of :meth:`canonical_json`: identifies the exact motion of this pose."""
        return hashlib.sha256(self.canonical_json().encode("utf-8")).hexdigest()

    # ---- scaling and vectors ----------------------------------------------------------------

    def scaled(self, alpha: float) -> Pose:
        """The pose with its emphasis scaled: 0 = neutral, 1 = this pose, > 1 more emphatic.
        Every deviation is multiplied by ``alpha``, the speed factor becomes
        ``1 + alpha * (s - 1)``, the balance buffer and the metadata are unchanged. ``alpha``
        must be finite and >= 0 (else ValueError); a result outside the plausible ranges (e.g. a
        negative step height) raises :class:`PoseError`."""
        if isinstance(alpha, bool) or not isinstance(alpha, numbers.Real):
            raise ValueError(f"alpha must be a real number, got {type(alpha).__name__}")
        a = float(alpha)
        if not math.isfinite(a) or a < 0:
            raise ValueError(f"alpha must be finite and >= 0, got {alpha!r}")
        if a == 1.0:
            return self
        return self.with_deviation_vector(a * self.deviation_vector())

    def deviation_vector(self) -> np.ndarray:
        """All scaled quantities as one flat array (18,), labelled by
        :data:`DEVIATION_VECTOR_LABELS`: per left leg (front, hind) foot position (mm), Euler
        angles (rad), elbow (rad) and step height (mm); then step length (mm) and ``s - 1``.
        ``scaled(a).deviation_vector() == a * deviation_vector()``. Units are mixed, so weight
        the entries before taking a norm."""
        return np.concatenate(
            [
                self.front_left.vector(),
                self.hind_left.vector(),
                [self.step_length_mm, self.speed_factor - NEUTRAL_SPEED_FACTOR],
            ]
        )

    def with_deviation_vector(self, v: Sequence[float] | np.ndarray) -> Pose:
        """A copy with the deviations (and speed factor) taken from ``v`` (see
        :meth:`deviation_vector`); name, description, source and balance buffer are kept."""
        arr = np.asarray(v, dtype=float)
        n = len(DEVIATION_VECTOR_LABELS)
        if arr.shape != (n,):
            raise ValueError(f"a deviation vector has shape ({n},), got {arr.shape}")
        if not np.all(np.isfinite(arr)):
            bad = [DEVIATION_VECTOR_LABELS[i] for i in np.flatnonzero(~np.isfinite(arr))]
            raise ValueError(f"deviation vector has non-finite entries: {', '.join(bad)}")
        return replace(
            self,
            front_left=LegDeviation.from_vector(arr[0:8]),
            hind_left=LegDeviation.from_vector(arr[8:16]),
            step_length_mm=float(arr[16]),
            speed_factor=NEUTRAL_SPEED_FACTOR + float(arr[17]),
        )

    def same_motion(self, other: Pose) -> bool:
        """True if both poses define exactly the same motion (ignores name/description/source)."""
        return self.canonical_json() == other.canonical_json()

    # ---- absolute targets -------------------------------------------------------------------

    def mirrored(self) -> FootTargets:
        """Absolute targets of all four feet in SI units (order FL, FR, HL, HR)."""
        fl, hl = self.front_left, self.hind_left
        fl_pos = np.add(NEUTRAL_FRONT_LEFT_FOOT_MM, fl.foot_position_mm)
        hl_pos = np.add(NEUTRAL_HIND_LEFT_FOOT_MM, hl.foot_position_mm)
        fl_eul = np.add(NEUTRAL_FOOT_EULER_RAD, fl.foot_euler_rad)
        hl_eul = np.add(NEUTRAL_FOOT_EULER_RAD, hl.foot_euler_rad)
        fl_elbow = NEUTRAL_FRONT_ELBOW_RAD + fl.elbow_rad
        hl_elbow = NEUTRAL_HIND_ELBOW_RAD + hl.elbow_rad
        mirror_pos = np.array([1.0, -1.0, 1.0])
        mirror_eul = np.array([-1.0, 1.0, -1.0])
        return FootTargets(
            foot_position_m=np.stack([fl_pos, fl_pos * mirror_pos, hl_pos, hl_pos * mirror_pos])
            / 1000.0
            + 0.0,
            foot_euler_rad=np.stack([fl_eul, fl_eul * mirror_eul, hl_eul, hl_eul * mirror_eul])
            + 0.0,
            elbow_rad=np.array([fl_elbow, -fl_elbow, hl_elbow, -hl_elbow]),
            step_height_m=np.array(
                [
                    NEUTRAL_FRONT_STEP_HEIGHT_MM + fl.step_height_mm,
                    NEUTRAL_FRONT_STEP_HEIGHT_MM + fl.step_height_mm,
                    NEUTRAL_HIND_STEP_HEIGHT_MM + hl.step_height_mm,
                    NEUTRAL_HIND_STEP_HEIGHT_MM + hl.step_height_mm,
                ]
            )
            / 1000.0,
            step_length_m=(NEUTRAL_STEP_LENGTH_MM + self.step_length_mm) / 1000.0,
            speed_factor=self.speed_factor,
            buffer_fraction=self.balance_buffer_fraction,
        )


# --------------------------------------------------------------------------------------------
# File validation
# --------------------------------------------------------------------------------------------


class _JsonObject(dict):
    """A JSON object that remembers keys that appeared more than once."""

    duplicates: tuple[str, ...] = ()

    @classmethod
    def from_pairs(cls, pairs: list[tuple[str, Any]]) -> _JsonObject:
        obj = cls()
        dups = []
        for key, value in pairs:
            if key in obj and key not in dups:
                dups.append(key)
            obj[key] = value
        obj.duplicates = tuple(dups)
        return obj


def _join(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key


def _unit_alias(key: str) -> tuple[str, str] | None:
    """If ``key`` is a known quantity in another unit (``foot_position_m``, ``elbow_deg``,
    ``step_height``...), return (expected key, fix)."""
    for base, (expected, units, rule) in _QUANTITIES.items():
        if key == base or key.startswith(base + "_"):
            suffix = key[len(base) + 1 :]
            if suffix in units:
                return expected, f"{rule}: rename to {expected} and {units[suffix]}"
    return None


def _check_keys(
    obj: Mapping[str, Any],
    prefix: str,
    allowed: Sequence[str],
    required: Sequence[str],
    problems: list[str],
) -> None:
    """Missing, misnamed (wrong unit), duplicate and unknown keys of one JSON object."""
    for key in getattr(obj, "duplicates", ()):
        problems.append(f"{_join(prefix, key)}: duplicate key; keep only one")
    aliased: set[str] = set()
    unknown: list[str] = []
    for key in obj:
        if key in allowed:
            continue
        alias = _unit_alias(key) if isinstance(key, str) else None
        if alias is not None and alias[0] in allowed:
            expected, fix = alias
            if expected in obj:
                problems.append(
                    f"{_join(prefix, key)}: {expected} is already given; remove {key} "
                    f"({fix.split(':')[0]})"
                )
            else:
                problems.append(f"{_join(prefix, key)}: {fix}")
                aliased.add(expected)
        elif prefix and key in _TOP_KEYS:
            problems.append(
                f"{_join(prefix, key)}: {key} belongs at the top level, not in {prefix}"
            )
        elif not prefix and key in _LEG_KEYS:
            problems.append(
                f"{key}: {key} belongs inside front_left and hind_left (one value per leg)"
            )
        else:
            unknown.append(key)
    absent = [key for key in allowed if key not in obj and key not in aliased]
    for key in unknown:
        # A misspelt key that stands for a missing one is one problem, not two.
        close = difflib.get_close_matches(str(key), absent, n=1, cutoff=0.75) or (
            difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.75)
        )
        if close and close[0] in absent:
            fix = f"did you mean {close[0]}? (it is missing)"
            aliased.add(close[0])
            absent.remove(close[0])
        elif close:
            fix = f"did you mean {close[0]}? (it is already given: remove {key})"
        else:
            fix = f"remove it; allowed keys: {', '.join(allowed)}"
        problems.append(f"{_join(prefix, str(key))}: unknown key; {fix}")
    for key in required:
        if key not in obj and key not in aliased:
            problems.append(f"{_join(prefix, key)}: missing; {_MISSING_HINTS[key]}")


def _parse_problems(d: Any) -> list[str]:
    """Every problem of a pose file's JSON object (empty list: valid)."""
    if not isinstance(d, Mapping):
        return [
            f'(top level): expected a JSON object with "schema": "{SCHEMA_ID}", got {_json_type(d)}'
        ]
    problems: list[str] = []
    schema = d.get("schema")
    if isinstance(schema, str) and schema.startswith(_SCHEMA_FAMILY) and schema != SCHEMA_ID:
        return [
            f"schema: unknown schema version {schema!r}; this emogait reads only {SCHEMA_ID!r}: "
            "upgrade emogait or convert the file"
        ]
    _check_keys(d, "", _TOP_KEYS, _TOP_REQUIRED, problems)
    if "schema" in d and schema != SCHEMA_ID:
        problems.append(
            f'schema: expected {SCHEMA_ID!r}, got {_json_type(schema)}; set "schema": "{SCHEMA_ID}"'
        )
    if "name" in d:
        _string(d["name"], "name", problems, nonempty=True)
    for key in ("description", "source"):
        if key in d:
            _string(d[key], key, problems)
    values: dict[str, Any] = {}
    for leg in _LEGS:
        if leg not in d:
            continue
        obj = d[leg]
        if not isinstance(obj, Mapping):
            problems.append(
                f"{leg}: expected an object with keys {', '.join(_LEG_KEYS)}, got {_json_type(obj)}"
            )
            continue
        _check_keys(obj, leg, _LEG_KEYS, _LEG_KEYS, problems)
        leg_values: dict[str, Any] = {}
        for key in ("foot_position_mm", "foot_euler_rad"):
            if key in obj:
                leg_values[key] = _vector3(obj[key], f"{leg}.{key}", problems, _AXES[key])
        for key in ("elbow_rad", "step_height_mm"):
            if key in obj:
                leg_values[key] = _number(obj[key], f"{leg}.{key}", problems)
        values[leg] = leg_values
    for key in ("step_length_mm", "speed_factor", "balance_buffer_fraction"):
        if key in d:
            values[key] = _number(d[key], key, problems)
    problems += _range_problems(values)
    return sorted(problems, key=_problem_order)


def _problem_order(problem: str) -> tuple[int, int]:
    """Sort key: problems in file-field order (top-level keys, then leg keys), unknown last."""
    path = problem.split(":", 1)[0]
    head, _, rest = path.partition(".")
    head = head.split("[", 1)[0]
    top = _TOP_KEYS.index(head) if head in _TOP_KEYS else len(_TOP_KEYS)
    sub = rest.split("[", 1)[0]
    if sub and sub not in _LEG_KEYS:
        alias = _unit_alias(sub)
        sub = alias[0] if alias else sub
    return top, (_LEG_KEYS.index(sub) if sub in _LEG_KEYS else len(_LEG_KEYS) if sub else -1)


def validate_dict(d: Any) -> list[str]:
    """Every problem of a pose file's JSON object, without raising (empty list: valid)."""
    return _parse_problems(d)


# --------------------------------------------------------------------------------------------
# Built-in library and file helpers
# --------------------------------------------------------------------------------------------


@lru_cache(maxsize=1)
def _builtin_names() -> tuple[str, ...]:
    names = sorted(p.stem for p in POSES_DIR.glob("*.json"))
    if "neutral" in names:
        names.remove("neutral")
        names.insert(0, "neutral")
    return tuple(names)


@cache
def _load_builtin(name: str) -> Pose:
    return Pose.load(POSES_DIR / f"{name}.json")


def dumps_pretty(obj: Any, indent: int = 0) -> str:
    """JSON with two-space indentation but arrays of scalars on one line (``[1.0, 2.0, 3.0]``).
    Strict: NaN and infinity raise ValueError."""
    pad = "  " * (indent + 1)
    if isinstance(obj, Mapping):
        if not obj:
            return "{}"
        items = [
            f"{pad}{json.dumps(str(k))}: {dumps_pretty(v, indent + 1)}" for k, v in obj.items()
        ]
        return "{\n" + ",\n".join(items) + "\n" + "  " * indent + "}"
    if isinstance(obj, list | tuple):
        if all(not isinstance(x, Mapping | list | tuple) for x in obj):
            return "[" + ", ".join(json.dumps(x, allow_nan=False) for x in obj) + "]"
        items = [pad + dumps_pretty(x, indent + 1) for x in obj]
        return "[\n" + ",\n".join(items) + "\n" + "  " * indent + "]"
    return json.dumps(obj, allow_nan=False, ensure_ascii=False)


def _atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` via a temporary file in the same directory + ``os.replace``."""
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent or ".")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        try:
            mode = path.stat().st_mode & 0o7777
        except FileNotFoundError:
            mode = 0o644
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
