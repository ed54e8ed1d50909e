"""Tests of robot.pose (poses as data) and app.cli_pose (``emogait pose list|show``).

The thesis numbers are typed here a second time, independently of robot/data/poses/*.json, so
that a typo has to be made twice to go unnoticed.
"""

from __future__ import annotations

import argparse
import ast
import contextlib
import copy
import hashlib
import io
import json
import math
import os
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import app.cli_pose
from robot import pose as pose_module
from robot.pose import (
    DEVIATION_VECTOR_LABELS,
    LEG_ORDER,
    NEUTRAL_FOOT_EULER_RAD,
    NEUTRAL_FRONT_ELBOW_RAD,
    NEUTRAL_FRONT_LEFT_FOOT_MM,
    NEUTRAL_FRONT_STEP_HEIGHT_MM,
    NEUTRAL_HIND_ELBOW_RAD,
    NEUTRAL_HIND_LEFT_FOOT_MM,
    NEUTRAL_HIND_STEP_HEIGHT_MM,
    NEUTRAL_SPEED_FACTOR,
    NEUTRAL_STEP_LENGTH_MM,
    POSES_DIR,
    SCHEMA_ID,
    SCHEMA_PATH,
    FootTargets,
    LegDeviation,
    Pose,
    PoseError,
)

# ---------------------------------------------------------------------------------------------
# The thesis tables, typed from the seed text
# ---------------------------------------------------------------------------------------------

# Table 2 (absolute neutral pose, mm / rad) and the CPG section (80 mm step, 40 mm height).
TABLE_2 = {
    "FL_pos": (150, 200, -300),
    "FL_euler": (0, 0, 0),
    "FL_elbow": -math.pi / 2,
    "HL_pos": (-130, 200, -300),
    "HL_euler": (0, 0, 0),
    "HL_elbow": math.pi / 2,
    "speed": 1,
}
NEUTRAL_STEP_LENGTH = 80
NEUTRAL_STEP_HEIGHT = 40

# Tables 3-6: deviations from neutral of the final poses (mm, rad, rad; speed absolute).
TABLES_3_TO_6 = {
    "happy": {  # Table 3
        "FL_pos": (-45.6, 46, 10.3),
        "FL_euler": (1.582, 0.376, 1.795),
        "FL_elbow": -0.371,
        "HL_pos": (-91, 27.4, 161.5),
        "HL_euler": (3.071, 0.929, 2.942),
        "HL_elbow": -1.217,
        "speed": 0.9,
    },
    "sad": {  # Table 4
        "FL_pos": (82.9, -19.8, 108.8),
        "FL_euler": (-1.917, 0.809, -1.949),
        "FL_elbow": 0.961,
        "HL_pos": (8.4, 9.1, 62.3),
        "HL_euler": (-0.463, 0.631, -2.239),
        "HL_elbow": 0.187,
        "speed": 0.5,
    },
    "angry": {  # Table 5 (its hind rows are mislabelled "FL" in the thesis)
        "FL_pos": (-45.3, -2.8, 80.4),
        "FL_euler": (0.942, -0.125, -1.571),
        "FL_elbow": -0.203,
        "HL_pos": (-15.5, 83.9, 66.7),
        "HL_euler": (0, -1.116, -1.571),
        "HL_elbow": -0.986,
        "speed": 1.5,
    },
    "fearful": {  # Table 6 (hind rows mislabelled "FL" too)
        "FL_pos": (-63.4, -45.8, 55.4),
        "FL_euler": (-1.671, -0.287, -1.861),
        "FL_elbow": 0.456,
        "HL_pos": (-55.7, -12.4, 72.4),
        "HL_euler": (2.011, 0.693, -2.025),
        "HL_elbow": 0.137,
        "speed": -0.5,
    },
}

# Tables 8-11: changes from the initial to the final pose (mm, DEGREES, mm).
# Table 8 happy, 9 angry, 10 fearful, 11 sad.
TABLES_8_TO_11 = {
    "happy": {  # Table 8
        "table": 8,
        "FL_pos": (-80, -60, -10),
        "FL_euler_deg": (0, 0, 0),
        "FL_elbow_deg": 25,
        "FL_step": 0,
        "HL_pos": (15, -15, -10),
        "HL_euler_deg": (0, 0, 0),
        "HL_elbow_deg": 0,
        "HL_step": 0,
        "step_length": -10,
    },
    "angry": {  # Table 9
        "table": 9,
        "FL_pos": (-5, 30, 0),
        "FL_euler_deg": (0, 0, 0),
        "FL_elbow_deg": 40,
        "FL_step": 20,
        "HL_pos": (-25, 55, 0),
        "HL_euler_deg": (0, 0, 0),
        "HL_elbow_deg": -10,
        "HL_step": 20,
        "step_length": 20,
    },
    "fearful": {  # Table 10
        "table": 10,
        "FL_pos": (-30, 0, -15),
        "FL_euler_deg": (0, 0, 0),
        "FL_elbow_deg": 0,
        "FL_step": -10,
        "HL_pos": (-30, 0, -25),
        "HL_euler_deg": (0, 0, 0),
        "HL_elbow_deg": 0,
        "HL_step": -10,
        "step_length": 0,
    },
    "sad": {  # Table 11
        "table": 11,
        "FL_pos": (-25, 0, -42.5),
        "FL_euler_deg": (0, 0, 0),
        "FL_elbow_deg": 10,
        "FL_step": 10,
        "HL_pos": (15, 0, 0),
        "HL_euler_deg": (0, 0, 0),
        "HL_elbow_deg": 20,
        "HL_step": 55,
        "step_length": 0,
    },
}
POSE_TABLE = {"happy": 3, "sad": 4, "angry": 5, "fearful": 6}
EMOTIONS = tuple(TABLES_3_TO_6)
BUILTINS = {"neutral", *EMOTIONS, *(f"{e}-initial" for e in EMOTIONS)}
TOL = 1e-9


def _legs(pose: Pose):
    return {"FL": pose.front_left, "HL": pose.hind_left}


# ---------------------------------------------------------------------------------------------
# Neutral constants and the built-in library
# ---------------------------------------------------------------------------------------------


def test_neutral_constants_are_table_2():
    assert NEUTRAL_FRONT_LEFT_FOOT_MM == TABLE_2["FL_pos"]
    assert NEUTRAL_HIND_LEFT_FOOT_MM == TABLE_2["HL_pos"]
    assert NEUTRAL_FOOT_EULER_RAD == TABLE_2["FL_euler"] == TABLE_2["HL_euler"]
    assert NEUTRAL_FRONT_ELBOW_RAD == TABLE_2["FL_elbow"]
    assert NEUTRAL_HIND_ELBOW_RAD == TABLE_2["HL_elbow"]
    assert NEUTRAL_SPEED_FACTOR == TABLE_2["speed"]
    assert NEUTRAL_STEP_LENGTH_MM == NEUTRAL_STEP_LENGTH
    assert NEUTRAL_FRONT_STEP_HEIGHT_MM == NEUTRAL_HIND_STEP_HEIGHT_MM == NEUTRAL_STEP_HEIGHT


def test_leg_order_matches_geometry():
    geometry = pytest.importorskip("robot.geometry")
    assert LEG_ORDER == tuple(geometry.LEGS)


def test_builtin_names_are_the_library():
    names = Pose.builtin_names()
    assert set(names) == BUILTINS
    assert names[0] == "neutral"
    assert {p.stem for p in POSES_DIR.glob("*.json")} == BUILTINS


@pytest.mark.parametrize("name", sorted(BUILTINS))
def test_builtin_file_is_valid_and_named_after_its_file(name):
    path = POSES_DIR / f"{name}.json"
    raw = json.loads(path.read_text(encoding="utf-8"))
    assert raw["schema"] == SCHEMA_ID
    assert pose_module.validate_dict(raw) == []
    pose = Pose.load(path)
    assert pose.name == name
    assert pose == Pose.builtin(name)
    assert pose.balance_buffer_fraction == 0.2
    assert pose.description and pose.source
    # The file is exactly what save() writes (so re-saving a built-in gives no diff).
    assert pose_module.dumps_pretty(pose.to_dict()) + "\n" == path.read_text(encoding="utf-8")


@pytest.mark.parametrize("name", sorted(BUILTINS))
def test_builtin_file_matches_json_schema(name):
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    raw = json.loads((POSES_DIR / f"{name}.json").read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator(schema).validate(raw)


def test_builtin_neutral_is_neutral_and_table_2():
    neutral = Pose.builtin("neutral")
    assert neutral.same_motion(Pose.neutral())
    assert neutral.same_motion(Pose())
    assert not np.any(neutral.deviation_vector())
    assert neutral.speed_factor == 1.0


@pytest.mark.parametrize("emotion", EMOTIONS)
def test_builtin_final_pose_matches_tables(emotion):
    pose = Pose.builtin(emotion)
    table = TABLES_3_TO_6[emotion]
    change = TABLES_8_TO_11[emotion]
    for leg, dev in _legs(pose).items():
        assert dev.foot_position_mm == pytest.approx(table[f"{leg}_pos"], abs=TOL)
        assert dev.foot_euler_rad == pytest.approx(table[f"{leg}_euler"], abs=TOL)
        assert dev.elbow_rad == pytest.approx(table[f"{leg}_elbow"], abs=TOL)
        # Final step heights = neutral + the Table 8-11 change.
        assert dev.step_height_mm == pytest.approx(change[f"{leg}_step"], abs=TOL)
    assert pose.step_length_mm == pytest.approx(change["step_length"], abs=TOL)
    assert pose.speed_factor == table["speed"]
    # The source names both tables, and the right change table for the emotion.
    assert f"Table {POSE_TABLE[emotion]}" in pose.source
    assert f"Table {change['table']}" in pose.source


@pytest.mark.parametrize("emotion", EMOTIONS)
def test_builtin_initial_is_final_minus_table_change(emotion):
    initial = Pose.builtin(f"{emotion}-initial")
    final = Pose.builtin(emotion)
    table = TABLES_3_TO_6[emotion]
    change = TABLES_8_TO_11[emotion]
    for leg in ("FL", "HL"):
        ini, fin = _legs(initial)[leg], _legs(final)[leg]
        # From the typed numbers ...
        expected_pos = np.subtract(table[f"{leg}_pos"], change[f"{leg}_pos"])
        expected_eul = np.subtract(table[f"{leg}_euler"], np.radians(change[f"{leg}_euler_deg"]))
        expected_elbow = table[f"{leg}_elbow"] - math.radians(change[f"{leg}_elbow_deg"])
        assert ini.foot_position_mm == pytest.approx(tuple(expected_pos), abs=TOL)
        assert ini.foot_euler_rad == pytest.approx(tuple(expected_eul), abs=TOL)
        assert ini.elbow_rad == pytest.approx(expected_elbow, abs=TOL)
        # ... and from the final file.
        assert np.subtract(fin.foot_position_mm, ini.foot_position_mm) == pytest.approx(
            change[f"{leg}_pos"], abs=TOL
        )
        assert math.degrees(fin.elbow_rad - ini.elbow_rad) == pytest.approx(
            change[f"{leg}_elbow_deg"], abs=1e-7
        )
        assert ini.step_height_mm == 0.0
        assert fin.step_height_mm - ini.step_height_mm == change[f"{leg}_step"]
    assert initial.step_length_mm == 0.0
    assert final.step_length_mm - initial.step_length_mm == change["step_length"]
    assert initial.speed_factor == final.speed_factor == table["speed"]
    assert f"Table {change['table']}" in initial.source


def test_spot_values_of_initial_poses():
    """A few initial-pose numbers worked out by hand from the tables."""
    happy = Pose.builtin("happy-initial")
    assert happy.front_left.foot_position_mm == pytest.approx((34.4, 106.0, 20.3))
    assert happy.front_left.elbow_rad == pytest.approx(-0.371 - 25 * math.pi / 180)
    sad = Pose.builtin("sad-initial")
    assert sad.front_left.foot_position_mm == pytest.approx((107.9, -19.8, 151.3))
    assert sad.hind_left.elbow_rad == pytest.approx(0.187 - 20 * math.pi / 180)
    angry = Pose.builtin("angry-initial")
    assert angry.hind_left.foot_position_mm == pytest.approx((9.5, 28.9, 66.7))
    assert angry.hind_left.elbow_rad == pytest.approx(-0.986 + 10 * math.pi / 180)
    fearful = Pose.builtin("fearful-initial")
    assert fearful.hind_left.foot_position_mm == pytest.approx((-25.7, -12.4, 97.4))


def test_unknown_builtin_is_a_value_error_listing_names():
    with pytest.raises(ValueError) as info:
        Pose.builtin("joyful")
    assert not isinstance(info.value, KeyError)
    for name in BUILTINS:
        assert name in str(info.value)
    with pytest.raises(ValueError):
        Pose.builtin("../data/pose.schema")


def test_resolve_builtin_and_path(tmp_path):
    assert Pose.resolve("sad") == Pose.builtin("sad")
    path = tmp_path / "mine.json"
    Pose.builtin("angry").save(path)
    assert Pose.resolve(str(path)) == Pose.builtin("angry")
    assert Pose.resolve(path) == Pose.builtin("angry")
    with pytest.raises(ValueError, match="neither a built-in"):
        Pose.resolve("joyful")
    with pytest.raises(PoseError, match="cannot read"):
        Pose.resolve(str(tmp_path / "missing.json"))


# ---------------------------------------------------------------------------------------------
# Strategies
# ---------------------------------------------------------------------------------------------


def _f(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


legs = st.builds(
    LegDeviation,
    foot_position_mm=st.tuples(_f(-300, 300), _f(-300, 300), _f(-300, 300)),
    foot_euler_rad=st.tuples(_f(-3, 3), _f(-3, 3), _f(-3, 3)),
    elbow_rad=_f(-3, 3),
    step_height_mm=_f(-20, 100),
)
poses = st.builds(
    Pose,
    name=st.text(min_size=1, max_size=20).filter(lambda s: s.strip()),
    description=st.text(max_size=40),
    source=st.text(max_size=40),
    front_left=legs,
    hind_left=legs,
    step_length_mm=_f(-40, 100),
    speed_factor=_f(-3, 3),
    balance_buffer_fraction=_f(0, 0.95),
)


# ---------------------------------------------------------------------------------------------
# Round trip and content hash
# ---------------------------------------------------------------------------------------------


@settings(
    max_examples=50, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(pose=poses)
def test_save_load_round_trip(tmp_path, pose):
    path = tmp_path / "pose.json"
    pose.save(path)
    loaded = Pose.load(path)
    assert loaded == pose
    assert loaded.content_hash() == pose.content_hash()
    assert Pose.from_dict(pose.to_dict()) == pose
    assert sorted(os.listdir(tmp_path)) == ["pose.json"]  # no temporary files left behind


@given(pose=poses)
def test_hash_is_a_sha256_of_the_canonical_json(pose):
    canonical = pose.canonical_json()
    assert pose.content_hash() == hashlib.sha256(canonical.encode()).hexdigest()
    assert len(pose.content_hash()) == 64
    assert " " not in canonical  # no whitespace (name/description/source are not in it)
    data = json.loads(canonical)
    assert list(data) == sorted(data)
    assert set(data) == {
        "schema",
        "front_left",
        "hind_left",
        "step_length_mm",
        "speed_factor",
        "balance_buffer_fraction",
    }


def test_hash_of_neutral_is_pinned():
    """The canonical form is part of the format: a study answer cites this hash."""
    canonical = (
        '{"balance_buffer_fraction":0.2,'
        '"front_left":{"elbow_rad":0.0,"foot_euler_rad":[0.0,0.0,0.0],'
        '"foot_position_mm":[0.0,0.0,0.0],"step_height_mm":0.0},'
        '"hind_left":{"elbow_rad":0.0,"foot_euler_rad":[0.0,0.0,0.0],'
        '"foot_position_mm":[0.0,0.0,0.0],"step_height_mm":0.0},'
        '"schema":"emogait.pose/1","speed_factor":1.0,"step_length_mm":0.0}'
    )
    assert Pose.neutral().canonical_json() == canonical
    assert Pose.neutral().content_hash() == hashlib.sha256(canonical.encode()).hexdigest()
    assert Pose.builtin("neutral").content_hash() == Pose.neutral().content_hash()


def test_hash_independent_of_key_order_ints_and_negative_zero():
    d = Pose.builtin("happy").to_dict()
    shuffled = dict(reversed(list(d.items())))
    assert Pose.from_dict(shuffled).content_hash() == Pose.builtin("happy").content_hash()
    a = Pose(front_left=LegDeviation(foot_position_mm=(1, 0, 0)), step_length_mm=2)
    b = Pose(front_left=LegDeviation(foot_position_mm=(1.0, -0.0, 0.0)), step_length_mm=2.0)
    assert a.content_hash() == b.content_hash()
    assert "-0.0" not in b.canonical_json()


@pytest.mark.parametrize("index", range(len(DEVIATION_VECTOR_LABELS)))
def test_hash_changes_with_every_motion_value(index):
    base = Pose.builtin("sad")
    v = base.deviation_vector()
    v[index] += 1e-6
    changed = base.with_deviation_vector(v)
    assert changed.content_hash() != base.content_hash()


def test_hash_changes_with_buffer_but_not_with_metadata():
    base = Pose.builtin("angry")
    assert base.content_hash() != _replace(base, balance_buffer_fraction=0.3).content_hash()
    for key, value in (("description", "other"), ("name", "other"), ("source", "other")):
        assert _replace(base, **{key: value}).content_hash() == base.content_hash()


def _replace(pose: Pose, **changes) -> Pose:
    import dataclasses

    return dataclasses.replace(pose, **changes)


# ---------------------------------------------------------------------------------------------
# Scaling and the deviation vector
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(BUILTINS))
def test_scaled_zero_is_neutral_and_one_is_the_pose(name):
    pose = Pose.builtin(name)
    zero = pose.scaled(0)
    assert zero.same_motion(_replace(Pose.neutral(), balance_buffer_fraction=0.2))
    assert zero.speed_factor == 1.0
    assert not np.any(zero.deviation_vector())
    assert zero.balance_buffer_fraction == pose.balance_buffer_fraction
    assert pose.scaled(1) == pose
    assert pose.scaled(1.0).content_hash() == pose.content_hash()


@given(pose=poses, a=_f(0, 1.5), b=_f(0, 1.5))
def test_scaled_composes(pose, a, b):
    ab = pose.scaled(a).scaled(b)
    direct = pose.scaled(a * b)
    np.testing.assert_allclose(ab.deviation_vector(), direct.deviation_vector(), atol=1e-9)
    assert ab.speed_factor == pytest.approx(1 + a * b * (pose.speed_factor - 1), abs=1e-9)
    assert ab.balance_buffer_fraction == pose.balance_buffer_fraction
    np.testing.assert_allclose(
        pose.scaled(a).deviation_vector(), a * pose.deviation_vector(), atol=1e-9
    )
    assert pose.scaled(a).name == pose.name


def test_scaled_speed_factor_and_more_emphatic():
    happy = Pose.builtin("happy")
    double = happy.scaled(2)
    assert double.speed_factor == pytest.approx(0.8)
    assert double.front_left.foot_position_mm == pytest.approx((-91.2, 92, 20.6))
    assert double.balance_buffer_fraction == 0.2
    fearful = Pose.builtin("fearful")
    assert fearful.scaled(0.5).speed_factor == pytest.approx(0.25)


@pytest.mark.parametrize("alpha", [-0.1, -1, math.nan, math.inf, -math.inf, "1", None, True])
def test_scaled_rejects_bad_alpha(alpha):
    with pytest.raises(ValueError):
        Pose.builtin("happy").scaled(alpha)


def test_scaled_beyond_the_plausible_range_raises():
    # fearful step height deviation -10 mm: alpha 5 asks for a -10 mm step height.
    with pytest.raises(PoseError) as info:
        Pose.builtin("fearful").scaled(5)
    assert any(p.startswith("front_left.step_height_mm") for p in info.value.problems)


@given(pose=poses)
def test_deviation_vector_round_trip(pose):
    v = pose.deviation_vector()
    assert v.shape == (len(DEVIATION_VECTOR_LABELS),) == (18,)
    again = pose.with_deviation_vector(v)
    np.testing.assert_allclose(again.deviation_vector(), v, atol=1e-12)
    assert again.name == pose.name and again.balance_buffer_fraction == pose.balance_buffer_fraction
    assert again.speed_factor == pytest.approx(pose.speed_factor, abs=1e-12)
    other = Pose.from_deviation_vector(v, name="x", balance_buffer_fraction=0.3)
    np.testing.assert_allclose(other.deviation_vector(), v, atol=1e-12)
    assert other.name == "x" and other.balance_buffer_fraction == 0.3


def test_deviation_vector_layout():
    happy = Pose.builtin("happy")
    v = happy.deviation_vector()
    labels = dict(zip(DEVIATION_VECTOR_LABELS, v, strict=True))
    assert labels["front_left.foot_position_mm[0]"] == -45.6
    assert labels["hind_left.foot_euler_rad[2]"] == 2.942
    assert labels["hind_left.elbow_rad"] == -1.217
    assert labels["step_length_mm"] == -10
    assert labels["speed_factor - 1"] == pytest.approx(-0.1)
    with pytest.raises(ValueError):
        happy.with_deviation_vector(v[:-1])
    bad = v.copy()
    bad[3] = math.nan
    with pytest.raises(ValueError, match=r"front_left\.foot_euler_rad\[0\]"):
        happy.with_deviation_vector(bad)


# ---------------------------------------------------------------------------------------------
# Mirroring
# ---------------------------------------------------------------------------------------------


def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _rpy(r, p, y):
    return _rz(y) @ _ry(p) @ _rx(r)


def test_mirrored_neutral_is_table_2_with_right_side_mirrored():
    t = Pose.neutral().mirrored()
    assert isinstance(t, FootTargets)
    fl, hl = np.array(TABLE_2["FL_pos"]) / 1000, np.array(TABLE_2["HL_pos"]) / 1000
    flip = np.array([1, -1, 1])
    np.testing.assert_allclose(t.foot_position_m, [fl, fl * flip, hl, hl * flip], atol=1e-15)
    np.testing.assert_array_equal(t.foot_euler_rad, np.zeros((4, 3)))
    np.testing.assert_allclose(
        t.elbow_rad, [-math.pi / 2, math.pi / 2, math.pi / 2, -math.pi / 2], atol=1e-15
    )
    np.testing.assert_allclose(t.step_height_m, [0.04] * 4)
    assert t.step_length_m == pytest.approx(0.08)
    assert t.speed_factor == 1.0
    assert t.buffer_fraction == 0.2


@given(pose=poses)
def test_mirror_symmetry(pose):
    t = pose.mirrored()
    assert t.foot_position_m.shape == t.foot_euler_rad.shape == (4, 3)
    assert t.elbow_rad.shape == t.step_height_m.shape == (4,)
    M = np.diag([1.0, -1.0, 1.0])
    for left, right in ((0, 1), (2, 3)):
        np.testing.assert_array_equal(
            t.foot_position_m[right], t.foot_position_m[left] * [1, -1, 1]
        )
        np.testing.assert_array_equal(t.foot_euler_rad[right], t.foot_euler_rad[left] * [-1, 1, -1])
        assert t.elbow_rad[right] == -t.elbow_rad[left]
        assert t.step_height_m[right] == t.step_height_m[left]
        # Mirroring the frame across the x-z plane: R_right = M R_left M.
        r_left = _rpy(*t.foot_euler_rad[left])
        np.testing.assert_allclose(_rpy(*t.foot_euler_rad[right]), M @ r_left @ M, atol=1e-12)
    # The left side is neutral + deviation, in metres.
    fl = pose.front_left
    np.testing.assert_allclose(
        t.foot_position_m[0] * 1000,
        np.add(NEUTRAL_FRONT_LEFT_FOOT_MM, fl.foot_position_mm),
        atol=1e-9,
    )
    np.testing.assert_array_equal(t.foot_euler_rad[0], fl.foot_euler_rad)
    assert t.elbow_rad[0] == pytest.approx(NEUTRAL_FRONT_ELBOW_RAD + fl.elbow_rad)
    assert t.elbow_rad[2] == pytest.approx(NEUTRAL_HIND_ELBOW_RAD + pose.hind_left.elbow_rad)
    assert t.step_height_m[2] * 1000 == pytest.approx(40 + pose.hind_left.step_height_mm)
    assert t.step_length_m * 1000 == pytest.approx(80 + pose.step_length_mm)
    assert t.speed_factor == pose.speed_factor


def test_mirrored_arrays_are_read_only_and_json_ready():
    t = Pose.builtin("happy").mirrored()
    with pytest.raises(ValueError):
        t.foot_position_m[0, 0] = 1.0
    d = t.to_dict()
    json.dumps(d, allow_nan=False)
    assert list(d["legs"]) == list(LEG_ORDER)
    assert d["legs"]["FR"]["foot_position_m"][1] == pytest.approx(-(200 + 46) / 1000)
    assert d["legs"]["FR"]["foot_euler_rad"] == pytest.approx([-1.582, 0.376, -1.795])
    assert d["legs"]["HR"]["elbow_rad"] == pytest.approx(-(math.pi / 2 - 1.217))


# ---------------------------------------------------------------------------------------------
# Construction checks
# ---------------------------------------------------------------------------------------------


def test_constructor_normalises_and_validates():
    leg = LegDeviation(foot_position_mm=np.array([1, 2, 3]), foot_euler_rad=[0, 0, 0])
    assert leg.foot_position_mm == (1.0, 2.0, 3.0)
    assert all(type(x) is float for x in leg.foot_position_mm)
    with pytest.raises(PoseError, match=r"foot_position_mm: expected 3 numbers"):
        LegDeviation(foot_position_mm=(1, 2))
    with pytest.raises(PoseError, match="elbow_rad: NaN"):
        LegDeviation(elbow_rad=math.nan)
    with pytest.raises(PoseError) as info:
        Pose(speed_factor=math.inf, balance_buffer_fraction=1.0, name="")
    assert [p.split(":")[0] for p in info.value.problems] == ["name", "speed_factor"]
    with pytest.raises(PoseError, match="balance_buffer_fraction"):
        Pose(balance_buffer_fraction=1.0)
    with pytest.raises(PoseError, match=r"front_left\.foot_euler_rad\[1\]"):
        Pose(front_left=LegDeviation(foot_euler_rad=(0, 90, 0)))
    with pytest.raises(PoseError, match="front_left: expected a LegDeviation"):
        Pose(front_left={"foot_position_mm": [0, 0, 0]})


def test_pose_is_frozen_and_hashable():
    pose = Pose.builtin("happy")
    with pytest.raises(AttributeError):
        pose.speed_factor = 2.0  # type: ignore[misc]
    assert len({pose, Pose.builtin("happy")}) == 1


# ---------------------------------------------------------------------------------------------
# Bad files
# ---------------------------------------------------------------------------------------------


def _good() -> dict:
    return copy.deepcopy(Pose.builtin("happy").to_dict())


def _set(path: str, value):
    def change(d):
        *parents, last = path.split(".")
        for p in parents:
            d = d[p]
        d[last] = value

    return change


def _delete(path: str):
    def change(d):
        *parents, last = path.split(".")
        for p in parents:
            d = d[p]
        del d[last]

    return change


def _rename(path: str, new: str, factor: float = 1.0):
    def change(d):
        *parents, last = path.split(".")
        for p in parents:
            d = d[p]
        v = d.pop(last)
        d[new] = [x * factor for x in v] if isinstance(v, list) else v * factor

    return change


# (id, changes, expected problem paths, a phrase of the fix)
BAD_CASES = [
    ("missing_leg_field", [_delete("front_left.elbow_rad")], ["front_left.elbow_rad"], "missing"),
    ("missing_top_field", [_delete("speed_factor")], ["speed_factor"], "missing"),
    ("missing_leg", [_delete("hind_left")], ["hind_left"], "missing"),
    ("missing_schema", [_delete("schema")], ["schema"], 'add "schema"'),
    ("string_number", [_set("speed_factor", "0.9")], ["speed_factor"], "without quotes"),
    ("bool_number", [_set("front_left.elbow_rad", True)], ["front_left.elbow_rad"], "boolean"),
    ("null_number", [_set("step_length_mm", None)], ["step_length_mm"], "null"),
    (
        "vector_not_array",
        [_set("hind_left.foot_euler_rad", 1.0)],
        ["hind_left.foot_euler_rad"],
        "array of 3",
    ),
    (
        "vector_wrong_length",
        [_set("hind_left.foot_position_mm", [1, 2])],
        ["hind_left.foot_position_mm"],
        "expected 3 numbers",
    ),
    (
        "vector_bad_element",
        [_set("front_left.foot_position_mm", [1, "x", 3])],
        ["front_left.foot_position_mm[1]"],
        "expected a number",
    ),
    ("nan", [_set("front_left.elbow_rad", math.nan)], ["front_left.elbow_rad"], "NaN"),
    ("inf", [_set("speed_factor", math.inf)], ["speed_factor"], "Infinity"),
    (
        "inf_element",
        [_set("front_left.foot_position_mm", [0, 0, -math.inf])],
        ["front_left.foot_position_mm[2]"],
        "Infinity",
    ),
    ("unknown_schema_version", [_set("schema", "emogait.pose/2")], ["schema"], "version"),
    ("foreign_schema", [_set("schema", "other/1")], ["schema"], SCHEMA_ID),
    (
        "position_in_metres",
        [_rename("front_left.foot_position_mm", "foot_position_m", 0.001)],
        ["front_left.foot_position_m"],
        "positions are in millimetres: rename to foot_position_mm and multiply by 1000",
    ),
    (
        "euler_in_degrees",
        [_rename("hind_left.foot_euler_rad", "foot_euler_deg", 180 / math.pi)],
        ["hind_left.foot_euler_deg"],
        "angles are in radians: rename to foot_euler_rad and multiply by pi/180",
    ),
    (
        "elbow_in_degrees",
        [_rename("front_left.elbow_rad", "elbow_deg", 180 / math.pi)],
        ["front_left.elbow_deg"],
        "rename to elbow_rad and multiply by pi/180",
    ),
    (
        "step_height_in_metres",
        [_rename("hind_left.step_height_mm", "step_height_m", 0.001)],
        ["hind_left.step_height_m"],
        "rename to step_height_mm and multiply by 1000",
    ),
    (
        "step_length_in_cm",
        [_rename("step_length_mm", "step_length_cm", 0.1)],
        ["step_length_cm"],
        "rename to step_length_mm and multiply by 10",
    ),
    ("unknown_top_key", [_set("colour", "red")], ["colour"], "remove it"),
    ("unknown_leg_key", [_set("front_left.toe_mm", 1)], ["front_left.toe_mm"], "remove it"),
    (
        "misspelt_key",
        [_rename("speed_factor", "sped_factor")],
        ["sped_factor"],
        "did you mean speed_factor",
    ),
    (
        "misplaced_leg_key",
        [_set("step_height_mm", 10)],
        ["step_height_mm"],
        "inside front_left and hind_left",
    ),
    (
        "position_too_large",
        [_set("front_left.foot_position_mm", [0, 0, 1500])],
        ["front_left.foot_position_mm[2]"],
        "millimetres",
    ),
    (
        "angle_looks_like_degrees",
        [_set("front_left.foot_euler_rad", [90, 0, 0])],
        ["front_left.foot_euler_rad[0]"],
        "multiply by pi/180",
    ),
    (
        "elbow_looks_like_degrees",
        [_set("hind_left.elbow_rad", -70)],
        ["hind_left.elbow_rad"],
        "multiply by pi/180",
    ),
    (
        "negative_step_height",
        [_set("front_left.step_height_mm", -41)],
        ["front_left.step_height_mm"],
        ">= -40",
    ),
    ("negative_step_length", [_set("step_length_mm", -81)], ["step_length_mm"], ">= -80"),
    ("step_length_too_large", [_set("step_length_mm", 5000)], ["step_length_mm"], "implausible"),
    ("speed_too_large", [_set("speed_factor", 50)], ["speed_factor"], "absolute"),
    (
        "buffer_percentage",
        [_set("balance_buffer_fraction", 20)],
        ["balance_buffer_fraction"],
        "divide by 100",
    ),
    (
        "buffer_negative",
        [_set("balance_buffer_fraction", -0.1)],
        ["balance_buffer_fraction"],
        "0 <= f < 1",
    ),
    ("buffer_one", [_set("balance_buffer_fraction", 1.0)], ["balance_buffer_fraction"], "[0, 1)"),
    ("empty_name", [_set("name", " ")], ["name"], "empty"),
    ("name_not_string", [_set("name", 3)], ["name"], "string"),
    ("leg_not_object", [_set("front_left", [1, 2, 3])], ["front_left"], "object"),
    (
        "three_problems",
        [
            _rename("front_left.foot_position_mm", "foot_position_m", 0.001),
            _set("hind_left.elbow_rad", math.nan),
            _set("extra", 1),
        ],
        ["front_left.foot_position_m", "hind_left.elbow_rad", "extra"],
        "",
    ),
]


@pytest.mark.parametrize(
    ("changes", "paths", "fix"), [c[1:] for c in BAD_CASES], ids=[c[0] for c in BAD_CASES]
)
def test_bad_file_gives_one_error_listing_every_problem(tmp_path, changes, paths, fix):
    d = _good()
    for change in changes:
        change(d)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d, indent=2), encoding="utf-8")  # NaN/Infinity as JSON5-ish text
    with pytest.raises(PoseError) as info:
        Pose.load(path)
    err = info.value
    assert isinstance(err, ValueError)
    assert len(err.problems) == len(paths), err.problems
    for problem, expected in zip(sorted(err.problems), sorted(paths), strict=True):
        assert problem.startswith(expected + ":"), (problem, expected)
    assert fix in str(err)
    text = str(err)
    assert text.splitlines()[0].startswith(str(path))
    assert text.splitlines()[1:] == [f"  {p}" for p in err.problems]
    # The same dict without a file gives the same problems.
    with pytest.raises(PoseError) as again:
        Pose.from_dict(json.loads(path.read_text()))
    assert again.value.problems == err.problems


@pytest.mark.parametrize("changes", [c[1] for c in BAD_CASES], ids=[c[0] for c in BAD_CASES])
def test_json_schema_rejects_the_same_bad_files(changes):
    jsonschema = pytest.importorskip("jsonschema")
    d = _good()
    for change in changes:
        change(d)
    schema = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    errors = list(jsonschema.Draft202012Validator(schema).iter_errors(d))
    has_non_finite = "NaN" in json.dumps(d) or "Infinity" in json.dumps(d)
    # JSON Schema has no NaN/Infinity (strict JSON cannot spell them): only require our loader.
    assert errors or has_non_finite


def test_json_schema_limits_match_the_loader():
    schema = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    leg = schema["$defs"]["leg"]["properties"]
    assert leg["foot_position_mm"]["items"]["maximum"] == pose_module.MAX_POSITION_DEVIATION_MM
    assert leg["foot_euler_rad"]["items"]["maximum"] == pose_module.MAX_ANGLE_DEVIATION_RAD
    assert leg["elbow_rad"]["maximum"] == pose_module.MAX_ANGLE_DEVIATION_RAD
    assert leg["step_height_mm"]["minimum"] == -NEUTRAL_FRONT_STEP_HEIGHT_MM
    assert leg["step_height_mm"]["maximum"] == pose_module.MAX_STEP_DEVIATION_MM
    top = schema["properties"]
    assert top["step_length_mm"]["minimum"] == -NEUTRAL_STEP_LENGTH_MM
    assert top["speed_factor"]["maximum"] == pose_module.MAX_ABS_SPEED_FACTOR
    assert top["balance_buffer_fraction"]["default"] == pose_module.DEFAULT_BALANCE_BUFFER_FRACTION
    assert top["schema"]["const"] == SCHEMA_ID
    assert set(top) == set(pose_module._TOP_KEYS)
    assert set(leg) == set(pose_module._LEG_KEYS)
    assert set(schema["required"]) == set(pose_module._TOP_REQUIRED)


def test_optional_fields_take_defaults():
    d = _good()
    for key in ("description", "source", "balance_buffer_fraction"):
        del d[key]
    pose = Pose.from_dict(d)
    assert pose.balance_buffer_fraction == 0.2
    assert pose.description == pose.source == ""


def test_invalid_json_syntax_names_file_and_line(tmp_path):
    path = tmp_path / "broken.json"
    path.write_text('{\n  "schema": "emogait.pose/1",\n  "name": "x",,\n}\n', encoding="utf-8")
    with pytest.raises(PoseError) as info:
        Pose.load(path)
    assert len(info.value.problems) == 1
    assert info.value.problems[0].startswith(f"{path}:3:")
    assert "invalid JSON" in str(info.value)


def test_unreadable_files_are_pose_errors(tmp_path):
    for path in (tmp_path / "missing.json", tmp_path):
        with pytest.raises(PoseError) as info:
            Pose.load(path)
        assert str(path) in str(info.value)
        assert "cannot read" in str(info.value)
    binary = tmp_path / "latin1.json"
    binary.write_bytes(b'{"name": "caf\xe9"}')
    with pytest.raises(PoseError, match="UTF-8"):
        Pose.load(binary)


def test_top_level_must_be_an_object(tmp_path):
    path = tmp_path / "list.json"
    path.write_text("[1, 2, 3]", encoding="utf-8")
    with pytest.raises(PoseError, match=r"\(top level\)"):
        Pose.load(path)


def test_duplicate_keys_are_reported(tmp_path):
    text = (POSES_DIR / "happy.json").read_text(encoding="utf-8")
    text = text.replace('"speed_factor": 0.9', '"speed_factor": 0.9, "speed_factor": 2.0')
    path = tmp_path / "dup.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(PoseError) as info:
        Pose.load(path)
    assert info.value.problems == ["speed_factor: duplicate key; keep only one"]


def test_bad_file_never_half_loads(tmp_path):
    d = _good()
    d["front_left"]["elbow_rad"] = "oops"
    before = copy.deepcopy(d)
    result = None
    with pytest.raises(PoseError):
        result = Pose.from_dict(d)
    assert result is None
    assert d == before  # the input is not modified
    # A bad file at a path that held a good pose does not affect a previously loaded pose.
    path = tmp_path / "p.json"
    Pose.builtin("sad").save(path)
    good = Pose.load(path)
    path.write_text(json.dumps(d), encoding="utf-8")
    with pytest.raises(PoseError):
        Pose.load(path)
    assert good == Pose.builtin("sad")


def test_save_is_atomic(tmp_path, monkeypatch):
    path = tmp_path / "p.json"
    Pose.builtin("sad").save(path)
    original = path.read_bytes()

    def failing_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(pose_module.os, "replace", failing_replace)
    with pytest.raises(OSError, match="disk full"):
        Pose.builtin("angry").save(path)
    monkeypatch.undo()
    assert path.read_bytes() == original
    assert sorted(os.listdir(tmp_path)) == ["p.json"]
    Pose.builtin("angry").save(path)
    assert Pose.load(path) == Pose.builtin("angry")
    assert sorted(os.listdir(tmp_path)) == ["p.json"]


# ---------------------------------------------------------------------------------------------
# Module hygiene
# ---------------------------------------------------------------------------------------------


def test_pose_module_depends_on_numpy_and_stdlib_only():
    tree = ast.parse(Path(pose_module.__file__).read_text(encoding="utf-8"))
    roots = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            roots.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            roots.add(node.module.split(".")[0])
    assert roots - set(sys.stdlib_module_names) - {"__future__"} == {"numpy"}


def test_every_dataclass_field_has_a_docstring():
    import dataclasses

    source = Path(pose_module.__file__).read_text(encoding="utf-8")
    tree = ast.parse(source)
    for cls in (LegDeviation, Pose, FootTargets):
        node = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls.__name__)
        documented = set()
        for stmt, nxt in zip(node.body, node.body[1:], strict=False):
            if isinstance(stmt, ast.AnnAssign) and isinstance(nxt, ast.Expr):
                if isinstance(nxt.value, ast.Constant) and isinstance(nxt.value.value, str):
                    documented.add(stmt.target.id)
        assert {f.name for f in dataclasses.fields(cls)} <= documented, cls


# ---------------------------------------------------------------------------------------------
# CLI
# ---------------------------------------------------------------------------------------------


def _parser():
    p = argparse.ArgumentParser()
    sub = p.add_subparsers(dest="command", required=True)
    nested = app.cli_pose.register(sub)
    return p, nested


def _run(argv):
    p, _ = _parser()
    args = p.parse_args(argv)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        status = args.func(args)
    return status, out.getvalue()


def test_cli_list():
    status, out = _run(["pose", "list"])
    assert status == 0
    lines = out.strip().splitlines()
    assert len(lines) == 1 + len(BUILTINS)
    rows = {line.split()[0]: line.split()[1] for line in lines[1:]}
    assert set(rows) == BUILTINS
    assert float(rows["fearful"]) == -0.5
    assert float(rows["angry"]) == 1.5


def test_cli_show_text():
    status, out = _run(["pose", "show", "happy"])
    assert status == 0
    assert Pose.builtin("happy").content_hash() in out
    for leg in LEG_ORDER:
        assert f"\n  {leg} " in out
    fr = next(line for line in out.splitlines() if line.startswith("  FR "))
    # FR = (150 - 45.6, -(200 + 46), -300 + 10.3) mm, roll -1.582 rad in degrees.
    assert fr.split()[1:5] == ["104.4", "-246.0", "-289.7", f"{-math.degrees(1.582):.1f}"]


def test_cli_show_json_of_a_file(tmp_path):
    path = tmp_path / "mine.json"
    pose = Pose.builtin("fearful").scaled(0.5)
    pose.save(path)
    status, out = _run(["pose", "show", str(path), "--json"])
    assert status == 0
    doc = json.loads(out)
    assert doc["content_hash"] == pose.content_hash()
    assert doc["schema"] == SCHEMA_ID
    mirrored = doc.pop("mirrored")
    del doc["content_hash"]
    assert Pose.from_dict(doc) == pose
    assert list(mirrored["legs"]) == list(LEG_ORDER)
    np.testing.assert_allclose(
        [mirrored["legs"][leg]["foot_position_m"] for leg in LEG_ORDER],
        pose.mirrored().foot_position_m,
    )
    assert mirrored["speed_factor"] == pytest.approx(0.25)


def test_cli_show_errors(tmp_path):
    with pytest.raises(ValueError, match="neither a built-in"):
        _run(["pose", "show", "joyful"])
    bad = tmp_path / "bad.json"
    bad.write_text('{"schema": "emogait.pose/1"}', encoding="utf-8")
    with pytest.raises(PoseError) as info:
        _run(["pose", "show", str(bad)])
    assert len(info.value.problems) == 5  # name, front_left, hind_left, step_length, speed


def test_cli_pose_needs_a_subcommand(capsys):
    p, _ = _parser()
    with pytest.raises(SystemExit):
        p.parse_args(["pose"])


def test_cli_adding_a_subcommand_is_one_function(monkeypatch):
    monkeypatch.setattr(app.cli_pose, "POSE_COMMANDS", list(app.cli_pose.POSE_COMMANDS))

    @app.cli_pose.pose_command
    def add_probe(sub):
        p = sub.add_parser("probe")
        p.add_argument("pose")
        p.set_defaults(func=lambda args: 0 if Pose.resolve(args.pose) else 1)
        return p

    status, _ = _run(["pose", "probe", "sad"])
    assert status == 0
    # register() also hands back the nested sub-parsers object.
    p, nested = _parser()
    extra = nested.add_parser("extra")
    extra.set_defaults(func=lambda args: 7)
    args = p.parse_args(["pose", "extra"])
    assert args.func(args) == 7
