"""``emogait gait``: run a pose's gait and write what the physical robot needs (CSV, JSON).

Also the gait options shared with ``emogait pose check``.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import tempfile
from pathlib import Path

import numpy as np

from app.cli_args import positive_float
from robot.balance import BalanceSettings
from robot.gait import SWING_TIMINGS
from robot.geometry import LEGS
from robot.pose import Pose
from robot.walk import (
    COP_MODELS,
    GaitResult,
    GaitSettings,
    check_settings,
    gait_summary,
    max_stable_scale,
    simulate,
)


def add_gait_options(p: argparse.ArgumentParser) -> None:
    """The options that shape how a gait is run and judged."""
    p.add_argument("--cop-model", choices=COP_MODELS, default="thesis",
                   help="centre of pressure: the thesis's (static + swing leg) or the full "
                        "dynamics (default: thesis)")
    p.add_argument("--balance-method", choices=("thesis", "zmp"), default="thesis",
                   help="the thesis's reactive shift toward the buffered diagonal, or a sway "
                        "planned so the zero-moment point stays in the buffered polygons "
                        "(default: thesis)")
    p.add_argument("--balance-axes", choices=("y", "xy"), default="y",
                   help="shift the body in y only (the thesis) or in x and y (default: y)")
    p.add_argument("--swing-timing", choices=SWING_TIMINGS, default="cycloid",
                   help="how the swing foot moves along its half sine (default: cycloid)")
    p.add_argument("--torque-limits", action="store_true",
                   help="count joint torques above the servo limit as unstable")


def settings_from_args(args: argparse.Namespace, seconds: float = 10.0,
                       rate: float = 100.0, balance: bool = True) -> GaitSettings:
    """GaitSettings from parsed options."""
    return GaitSettings(
        seconds=seconds,
        rate_hz=rate,
        swing_timing=args.swing_timing,
        balance=balance,
        balance_settings=BalanceSettings(method=args.balance_method, axes=args.balance_axes),
        cop_model=args.cop_model,
        torque_limits_count=args.torque_limits,
    )


def register(subparsers) -> None:
    """Add ``gait``."""
    p = subparsers.add_parser(
        "gait",
        help="run a pose's crawl and write joint trajectories",
        description="Run the crawl of POSE (a built-in name or a pose file). With balance "
        "(the default) the pose is shrunk toward neutral until its gait is stable, unless "
        "--scale is given.",
    )
    p.add_argument("pose", metavar="POSE")
    p.add_argument("--seconds", type=positive_float, default=10.0,
                   help="time span, s (default 10)")
    p.add_argument("--rate", type=positive_float, default=100.0,
                   help="sample rate, Hz (default 100)")
    p.add_argument("--no-balance", action="store_true",
                   help="the bare CPG: no balance shift and no shrinking")
    p.add_argument("--scale", type=float, default=None,
                   help="run the pose at this intensity (0 neutral, 1 as authored, >1 more "
                        "emphatic) instead of searching the largest stable one")
    p.add_argument("--csv", metavar="FILE", help="write the trajectory as CSV")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    add_gait_options(p)
    p.set_defaults(func=cmd_gait)


def run_gait(args: argparse.Namespace) -> GaitResult:
    """The gait the arguments ask for (shrunk to stable with balance unless --scale)."""
    pose = Pose.resolve(args.pose)
    settings = settings_from_args(args, args.seconds, args.rate, balance=not args.no_balance)
    if args.scale is not None:
        if not (math.isfinite(args.scale) and args.scale >= 0):
            raise ValueError(f"--scale must be a finite number >= 0, got {args.scale}")
        scale = args.scale
    elif args.no_balance:
        scale = 1.0
    else:
        scale = max_stable_scale(pose, check_settings(pose, settings)).scale
    return simulate(pose, settings, scale)


def csv_columns() -> list[str]:
    """Column names of the gait CSV."""
    joints = [f"{leg}_j{i}" for leg in LEGS for i in range(1, 8)]
    return (["time_s", "body_x_mm", "body_y_mm", "body_z_mm", "body_roll_rad", "body_pitch_rad",
             "body_yaw_rad"] + joints
            + ["swing_leg", "cop_x_mm", "cop_y_mm", "margin_mm", "scale"])


def write_csv(result: GaitResult, path: str | os.PathLike) -> Path:
    """Write the trajectory CSV atomically (joint angles in rad, positions in mm)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".gait-", suffix=".tmp")
    q = result.q.reshape(len(result.time), 28)
    with os.fdopen(fd, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(csv_columns())
        rpy = [repr(float(x)) for x in result.rpy_world_body]
        for k in range(len(result.time)):
            w.writerow(
                [f"{result.time[k]:.6f}"]
                + [f"{x * 1000:.6f}" for x in result.p_world_body[k]]
                + rpy
                + [repr(float(x)) for x in q[k]]
                + [LEGS[result.swing_leg[k]]]
                + [f"{x * 1000:.6f}" for x in result.cop[k]]
                + [f"{result.margin[k] * 1000:.6f}", f"{result.scale:g}"]
            )
    os.replace(tmp, path)
    return path


def cmd_gait(args: argparse.Namespace) -> int:
    result = run_gait(args)
    summary = gait_summary(result)
    if args.csv:
        summary["csv"] = str(write_csv(result, args.csv))
    if args.json:
        print(json.dumps(summary, indent=2, default=_jsonable))
    else:
        print(summary_text(summary))
    return 0


def _jsonable(x):
    if isinstance(x, np.generic):
        return x.item()
    raise TypeError(f"not JSON serialisable: {type(x).__name__}")


def summary_text(s: dict) -> str:
    """A readable summary of :func:`robot.walk.gait_summary`."""
    lines = [
        f"pose {s['pose']} at scale {s['scale']:.2f} ({s['pose_hash'][:12]}), "
        f"{s['duration_s']:.2f} s, {s['samples']} samples",
        f"  cycle {s['cycle_s']:.2f} s, body {s['body_velocity_mm_s']:.1f} mm/s, height "
        f"{s['body_height_mm']:.0f} mm, pitch {s['body_pitch_deg']:.1f} deg",
        "  duty factor " + ", ".join(f"{k} {v:.3f}" for k, v in s["duty_factor"].items()),
        f"  swing order {' '.join(s['swing_order'])}, step {s['step_length_mm']:.1f} mm, "
        "heights " + ", ".join(f"{k} {v:.0f}" for k, v in s["step_height_mm"].items()) + " mm",
        f"  {'stable' if s['stable'] else 'NOT stable'}: min margin {s['min_margin_mm']:.1f} mm, "
        f"max shift {s['max_shift_mm']:.0f} mm, peak torque {s['peak_torque_ratio']:.0%} of "
        f"limit, singularity margin {s['min_singularity_margin_deg']:.0f} deg",
    ]
    lines += [f"  problem: {p}" for p in s["problems"]]
    if "csv" in s:
        lines.append(f"  wrote {s['csv']}")
    return "\n".join(lines)

