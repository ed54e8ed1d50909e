"""The ``emogait`` console: pose check and gait, run as a researcher would (a subprocess)."""

import json
import subprocess
import sys

import numpy as np
import pandas as pd

from robot import LEGS, Pose, robot_fk
from robot.transforms import rpy_to_matrix


def emogait(*args, check=True):
    proc = subprocess.run([sys.executable, "-m", "app.cli", *args], capture_output=True,
                          text=True, timeout=300)
    if check:
        assert proc.returncode == 0, proc.stderr
    return proc


def test_pose_check_json_has_the_documented_keys():
    out = json.loads(emogait("pose", "check", "neutral", "--json").stdout)
    for key in ("reachable", "min_singularity_margin_deg", "stable", "min_margin_mm", "scale",
                "peak_torque_ratio", "problems"):
        assert key in out, key
    assert out["reachable"] and out["stable"] and out["scale"] == 1.0
    assert out["min_singularity_margin_deg"] >= 15 and out["problems"] == []
    assert out["pose_hash"] == Pose.builtin("neutral").content_hash()


def test_pose_check_of_an_unbalanceable_file_reports_a_scale_below_one(tmp_path):
    d = Pose.neutral().to_dict()
    d["name"] = "unbalanceable"
    d["front_left"]["foot_position_mm"] = [-270.0, 0.0, 0.0]
    path = tmp_path / "bad-balance.json"
    path.write_text(json.dumps(d))
    out = json.loads(emogait("pose", "check", str(path), "--json").stdout)
    assert not out["stable"] and 0 < out["scale"] < 1 and out["problems"]
    assert out["at_scale"]["stable"]


def test_a_bad_pose_file_is_a_clear_error_not_a_traceback(tmp_path):
    path = tmp_path / "broken.json"
    path.write_text('{"schema": "emogait.pose/1", "name": "x", "speed_factor": "fast"}')
    for cmd in (["pose", "check", str(path)], ["gait", str(path)]):
        proc = emogait(*cmd, check=False)
        assert proc.returncode == 2
        assert "Traceback" not in proc.stderr
        assert "speed_factor" in proc.stderr and "front_left" in proc.stderr


def test_bad_arguments_exit_2():
    for args in (["gait", "sad", "--rate", "-3"], ["gait", "sad", "--seconds", "nan"],
                 ["gait", "nope-not-a-pose"], ["gait", "sad", "--scale", "-1"]):
        proc = emogait(*args, check=False)
        assert proc.returncode == 2, args
        assert "Traceback" not in proc.stderr


def test_gait_csv_is_what_the_robot_needs(tmp_path):
    csv = tmp_path / "sad.csv"
    out = json.loads(emogait("gait", "sad", "--seconds", "8", "--rate", "50", "--csv", str(csv),
                             "--json").stdout)
    for key in ("duty_factor", "swing_order", "step_length_mm", "step_height_mm",
                "body_velocity_mm_s", "cycle_s", "min_margin_mm", "stable", "scale",
                "peak_torque_ratio"):
        assert key in out, key
    assert out["swing_order"] == ["HR", "FR", "HL", "FL"]
    assert all(abs(v - 0.75) < 1e-9 for v in out["duty_factor"].values())
    assert abs(out["body_velocity_mm_s"] - 20.0) < 1e-6 and out["cycle_s"] == 4.0
    assert out["stable"]
    by_joint = out["peak_torque_ratio_by_joint"]
    assert len(by_joint) == 28 and max(by_joint.values()) == out["peak_torque_ratio"]
    df = pd.read_csv(csv)
    joints = [f"{leg}_j{i}" for leg in LEGS for i in range(1, 8)]
    for col in ["time_s", "body_x_mm", "body_y_mm", "body_z_mm", *joints, "swing_leg",
                "cop_x_mm", "cop_y_mm", "margin_mm", "scale"]:
        assert col in df.columns, col
    assert len(df) == out["samples"] == 400
    assert set(df["swing_leg"]) == set(LEGS)
    assert (df["margin_mm"] > 0).all()
    # the joint angles in the CSV put the stance feet on the ground, where the body says
    q = df[joints].to_numpy().reshape(-1, 4, 7)
    body = df[["body_x_mm", "body_y_mm", "body_z_mm"]].to_numpy() / 1000
    R = rpy_to_matrix(df[["body_roll_rad", "body_pitch_rad", "body_yaw_rad"]].to_numpy()[0])
    feet = body[:, None] + robot_fk(q).T_body_foot[..., :3, 3] @ R.T
    swing = df["swing_leg"].map(LEGS.index).to_numpy()
    stance = np.ones((len(df), 4), dtype=bool)
    stance[np.arange(len(df)), swing] = False
    assert np.abs(feet[..., 2][stance]).max() < 1e-5  # CSV rounding of positions to 1e-6 mm


def test_gait_without_balance_runs_the_bare_cpg():
    out = json.loads(emogait("gait", "neutral", "--seconds", "4", "--no-balance",
                             "--json").stdout)
    assert out["scale"] == 1.0 and out["max_shift_mm"] == 0.0


def test_pose_tune_buffer_saves_the_tuned_pose(tmp_path):
    out_file = tmp_path / "sad-tuned.json"
    out = json.loads(emogait("pose", "tune-buffer", "sad", "--json", "--save",
                             str(out_file)).stdout)
    assert out["best"] is not None and out["saved"] == str(out_file)
    tuned = Pose.load(out_file)
    assert tuned.balance_buffer_fraction == out["best"]
    best = max(r["min_margin_mm"] for r in out["tried"] if r["stable"])
    chosen = next(r for r in out["tried"] if r["fraction"] == out["best"])
    assert chosen["stable"] and chosen["min_margin_mm"] >= best - 1.0
