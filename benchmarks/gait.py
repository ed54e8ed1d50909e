"""Real-time factor of the gait and the time of ``pose check``'s shrink search.

Run by hand: ``python benchmarks/gait.py``. Prints, with the machine's core count:
- simulated seconds per compute second of 60 s of gait at 100 Hz with balance, the swing
  leg's Newton-Euler dynamics and all 28 joint torques (target: at least 100), beside a
  baseline measured in the same run: the same gait without balance and torques;
- for each built-in pose (and three at twice their deviation, which need shrinking), the
  wall time of the shrink search of ``pose check`` (target: under 2 s), beside the time of
  one gait evaluation of that pose.
"""

from __future__ import annotations

import os
import time

from robot import Pose
from robot.walk import GaitSettings, check_settings, max_stable_scale, simulate


def best_of(fn, repeats=3):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    print(f"cores: {os.cpu_count()}")
    pose = Pose.builtin("neutral")
    simulate(pose, GaitSettings(seconds=1.0))  # warm caches (URDF, Pinocchio model)
    full = GaitSettings(seconds=60.0, rate_hz=100.0)
    bare = GaitSettings(seconds=60.0, rate_hz=100.0, balance=False, torques=False)
    t_full = best_of(lambda: simulate(pose, full))
    t_bare = best_of(lambda: simulate(pose, bare))
    print(f"gait 60 s @ 100 Hz, balance + dynamics + torques: {t_full:.3f} s  "
          f"real-time factor {60.0 / t_full:.0f}")
    print(f"baseline, no balance, no torques:                 {t_bare:.3f} s  "
          f"real-time factor {60.0 / t_bare:.0f}  (full / baseline = {t_full / t_bare:.2f})")
    from robot.balance import BalanceSettings

    zmp = GaitSettings(seconds=60.0, rate_hz=100.0, cop_model="full",
                       balance_settings=BalanceSettings(method="zmp", axes="xy"))
    t_zmp = best_of(lambda: simulate(pose, zmp))
    print(f"full dynamics + ZMP-planned xy sway + torques:    {t_zmp:.3f} s  "
          f"real-time factor {60.0 / t_zmp:.0f}")
    poses = [(n, Pose.builtin(n)) for n in Pose.builtin_names()]
    # and emphatic poses (twice the deviation) that the search has to shrink
    poses += [(f"{n}x2", Pose.builtin(n).scaled(2.0)) for n in ("happy", "angry", "fearful")]
    for name, p in poses:
        settings = check_settings(p)
        t_one = best_of(lambda p=p, s=settings: simulate(p, s))
        result = None

        def search(p=p, s=settings):
            nonlocal result
            result = max_stable_scale(p, s)

        t_check = best_of(search)
        print(f"pose check {name:16s}: {t_check:.2f} s ({result.evaluations} gait runs, scale "
              f"{result.scale:.2f}); one run {t_one:.3f} s, ratio {t_check / t_one:.1f}")


if __name__ == "__main__":
    main()
