"""``emogait pose``: inspect emotive poses (``pose list``, ``pose show POSE [--json]``).

Each sub-command is one function decorated with :func:`pose_command`; it receives the nested
sub-parsers object, adds its parser and sets ``func(args) -> int``. Errors are raised
(:class:`robot.pose.PoseError` / ValueError); ``app.cli`` prints them and exits 2.
"""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Callable

from robot.pose import (
    LEG_ORDER,
    NEUTRAL_STEP_LENGTH_MM,
    Pose,
    dumps_pretty,
)

SubParsers = argparse._SubParsersAction  # argparse has no public name for this type
PoseCommand = Callable[[SubParsers], argparse.ArgumentParser]

POSE_COMMANDS: list[PoseCommand] = []
"""The ``pose`` sub-commands, in help order; :func:`register` adds each of them."""


def pose_command(adder: PoseCommand) -> PoseCommand:
    """Decorator: register ``adder(subparsers) -> parser`` as a ``pose`` sub-command."""
    POSE_COMMANDS.append(adder)
    return adder


def register(subparsers: SubParsers) -> SubParsers:
    """Add the ``pose`` command and its sub-commands; returns the nested sub-parsers object."""
    parser = subparsers.add_parser(
        "pose",
        help="list and inspect emotive poses",
        description="Emotive poses: deviations from the neutral pose (left side; the right side "
        "is mirrored).",
    )
    nested = parser.add_subparsers(dest="pose_command", required=True, metavar="POSE_COMMAND")
    for adder in POSE_COMMANDS:
        adder(nested)
    return nested


# ---- pose list -----------------------------------------------------------------------------


@pose_command
def add_list(sub: SubParsers) -> argparse.ArgumentParser:
    """``pose list``: one line per built-in pose."""
    p = sub.add_parser("list", help="list the built-in poses", description="List built-in poses.")
    p.set_defaults(func=cmd_list)
    return p


def _short(text: str, width: int = 72) -> str:
    first = text.strip().split(". ")[0].rstrip(".")
    return first if len(first) <= width else first[: width - 1].rstrip() + "…"


def cmd_list(args: argparse.Namespace) -> int:
    """Print ``name  speed  description`` for every built-in pose."""
    names = Pose.builtin_names()
    width = max(len(n) for n in names)
    print(f"{'name':<{width}}  {'speed':>6}  description")
    for name in names:
        pose = Pose.builtin(name)
        print(f"{name:<{width}}  {pose.speed_factor:>6.2f}  {_short(pose.description)}")
    return 0


# ---- pose show -----------------------------------------------------------------------------


@pose_command
def add_show(sub: SubParsers) -> argparse.ArgumentParser:
    """``pose show POSE [--json]``."""
    p = sub.add_parser(
        "show",
        help="show a pose's deviations and its absolute four-leg targets",
        description="Show a pose: the deviations from neutral and the absolute, mirrored targets "
        "of all four feet.",
    )
    p.add_argument("pose", metavar="POSE", help="built-in pose name or path to a pose .json file")
    p.add_argument(
        "--json",
        action="store_true",
        help="print the pose file JSON plus content_hash and the mirrored absolute targets (SI)",
    )
    p.set_defaults(func=cmd_show)
    return p


def show_json(pose: Pose) -> dict:
    """The ``pose show --json`` document: the pose file's keys, ``content_hash`` and
    ``mirrored`` (absolute four-leg targets in metres and radians)."""
    return {
        **pose.to_dict(),
        "content_hash": pose.content_hash(),
        "mirrored": pose.mirrored().to_dict(),
    }


def _f(x: float, nd: int = 1) -> str:
    return f"{x + 0.0:.{nd}f}"


def show_text(pose: Pose) -> str:
    """The human-readable ``pose show`` text (mm and degrees)."""
    deg = math.degrees
    lines = [
        f"pose:         {pose.name}",
        f"description:  {pose.description}",
        f"source:       {pose.source}",
        f"content hash: {pose.content_hash()}",
        f"speed factor: {pose.speed_factor:g} (absolute; 1 = neutral, negative walks backward)",
        f"balance buffer fraction: {pose.balance_buffer_fraction:g} (absolute)",
        "",
        "Deviations from neutral (left side; mm and deg):",
        f"  {'leg':<10} {'dx':>7} {'dy':>7} {'dz':>7}  {'droll':>7} {'dpitch':>7} {'dyaw':>7}"
        f"  {'delbow':>7}  {'dstep h':>7}",
    ]
    for name in ("front_left", "hind_left"):
        leg = getattr(pose, name)
        pos = " ".join(f"{_f(v):>7}" for v in leg.foot_position_mm)
        eul = " ".join(f"{_f(deg(v)):>7}" for v in leg.foot_euler_rad)
        lines.append(
            f"  {name:<10} {pos}  {eul}  {_f(deg(leg.elbow_rad)):>7}  {_f(leg.step_height_mm):>7}"
        )
    lines.append(f"  step length {_f(pose.step_length_mm)} mm")
    t = pose.mirrored()
    lines += [
        "",
        "Absolute targets, body frame (x forward, y left, z up; mm and deg; right side mirrored):",
        f"  {'leg':<4} {'x':>7} {'y':>7} {'z':>7}  {'roll':>7} {'pitch':>7} {'yaw':>7}"
        f"  {'elbow':>7}  {'step h':>7}",
    ]
    for i, leg in enumerate(LEG_ORDER):
        pos = " ".join(f"{_f(v * 1000):>7}" for v in t.foot_position_m[i])
        eul = " ".join(f"{_f(deg(v)):>7}" for v in t.foot_euler_rad[i])
        lines.append(
            f"  {leg:<4} {pos}  {eul}  {_f(deg(t.elbow_rad[i])):>7}"
            f"  {_f(t.step_height_m[i] * 1000):>7}"
        )
    lines.append(
        f"  step length {_f(t.step_length_m * 1000)} mm (neutral {NEUTRAL_STEP_LENGTH_MM:g} mm)"
    )
    return "\n".join(lines)


def cmd_show(args: argparse.Namespace) -> int:
    """Print one pose (text or ``--json``)."""
    pose = Pose.resolve(args.pose)
    if args.json:
        print(dumps_pretty(show_json(pose)))
    else:
        print(show_text(pose))
    return 0


__all__ = [
    "POSE_COMMANDS",
    "add_list",
    "add_show",
    "cmd_list",
    "cmd_show",
    "pose_command",
    "register",
    "show_json",
    "show_text",
]


# ---- pose check ----------------------------------------------------------------------------


@pose_command
def add_check(sub: SubParsers) -> argparse.ArgumentParser:
    """``pose check POSE [--json]``: reachability, singularities, balance, the shrink scale."""
    from app.cli_gait import add_gait_options

    p = sub.add_parser(
        "check",
        help="check a pose's gait: reach, singularities, balance, torque; find its stable scale",
        description="Walk POSE for two cycles with balance, and shrink it toward neutral "
        "until its gait is stable (the thesis's rule); report both.",
    )
    p.add_argument("pose", metavar="POSE", help="a built-in name or a pose file")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--search", choices=("bisect", "scan"), default="bisect",
                   help="bisect the scale (fast) or scan down from 1 in 0.01 steps (exhaustive)")
    add_gait_options(p)
    p.set_defaults(func=cmd_check)
    return p


def check_report(pose: Pose, args: argparse.Namespace) -> dict:
    """The ``pose check`` figures of the authored pose, with the shrink result beside them."""
    from app.cli_gait import settings_from_args
    from robot.walk import check_settings, gait_summary, max_stable_scale

    settings = check_settings(pose, settings_from_args(args))
    result = max_stable_scale(pose, settings, method=args.search)
    authored = gait_summary(result.authored)
    keys = ("reachable", "min_singularity_margin_deg", "stable", "min_margin_mm",
            "peak_torque_ratio", "within_joint_limits", "min_leg_clearance_mm",
            "peak_joint_speed_rad_s", "problems")
    out = {"pose": pose.name, "pose_hash": pose.content_hash()}
    out.update({k: authored[k] for k in keys})
    out["scale"] = result.scale
    out["at_scale"] = gait_summary(result.stable) if result.stable is not None else None
    out["evaluations"] = result.evaluations
    return out


def cmd_check(args: argparse.Namespace) -> int:
    """Print the check report (text or JSON)."""
    report = check_report(Pose.resolve(args.pose), args)
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    print(f"pose {report['pose']} ({report['pose_hash'][:12]}) as authored:")
    print(f"  reachable: {report['reachable']}, joint limits: {report['within_joint_limits']}, "
          f"singularity margin {report['min_singularity_margin_deg']:.1f} deg, leg clearance "
          f"{report['min_leg_clearance_mm']:.0f} mm, peak joint speed "
          f"{report['peak_joint_speed_rad_s']:.1f} rad/s")
    print(f"  stable: {report['stable']}, min margin {report['min_margin_mm']:.1f} mm, "
          f"peak torque {report['peak_torque_ratio']:.0%} of limit")
    for problem in report["problems"]:
        print(f"  problem: {problem}")
    at = report["at_scale"]
    if at is None:
        print("  not stable even at scale 0 (neutral)")
    elif report["scale"] < 1:
        print(f"largest stable scale {report['scale']:.2f}: min margin {at['min_margin_mm']:.1f} "
              f"mm, peak torque {at['peak_torque_ratio']:.0%} of limit")
    return 0


# ---- pose tune-buffer ----------------------------------------------------------------------


@pose_command
def add_tune_buffer(sub: SubParsers) -> argparse.ArgumentParser:
    """``pose tune-buffer POSE [--json] [--save FILE]``."""
    from app.cli_gait import add_gait_options

    p = sub.add_parser(
        "tune-buffer",
        help="tune a pose's balance buffer (the thesis tuned it by hand per emotion)",
        description="Walk POSE with buffer fractions 0 to 0.7 and pick the stable one whose "
        "gait keeps the largest margin (ties go to the smaller buffer).",
    )
    p.add_argument("pose", metavar="POSE", help="a built-in name or a pose file")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--save", metavar="FILE", help="write the pose with the tuned buffer")
    add_gait_options(p)
    p.set_defaults(func=cmd_tune_buffer)
    return p


def cmd_tune_buffer(args: argparse.Namespace) -> int:
    """Print the tuning (text or JSON) and optionally save the tuned pose."""
    from app.cli_gait import settings_from_args
    from robot.walk import tune_buffer

    pose = Pose.resolve(args.pose)
    t = tune_buffer(pose, settings_from_args(args))
    rows = [{"fraction": float(f), "min_margin_mm": float(m * 1000),
             "max_shift_mm": float(s * 1000), "stable": bool(ok)}
            for f, m, s, ok in zip(t.fractions, t.min_margin, t.max_shift, t.stable, strict=True)]
    saved = None
    if args.save and t.best is not None:
        tuned = Pose.from_dict({**pose.to_dict(), "balance_buffer_fraction": t.best})
        tuned.save(args.save)
        saved = args.save
    if args.json:
        print(json.dumps({"pose": pose.name, "best": t.best, "tried": rows, "saved": saved},
                         indent=2))
        return 0
    print(f"pose {pose.name}: buffer fraction, min margin, max shift")
    for r in rows:
        mark = " <- best" if r["fraction"] == t.best else ""
        print(f"  {r['fraction']:.2f}  {r['min_margin_mm']:7.1f} mm  {r['max_shift_mm']:6.1f} mm"
              f"  {'stable' if r['stable'] else 'NOT stable'}{mark}")
    if t.best is None:
        print("  no buffer fraction gives a stable gait: shrink the pose (pose check)")
    if saved:
        print(f"wrote {saved}")
    return 0
