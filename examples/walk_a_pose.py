"""Walk the sad pose for one cycle, shrink it if needed, and save the joint trajectory."""

from app.cli_gait import write_csv
from robot import Pose
from robot.walk import GaitSettings, check_settings, gait_summary, max_stable_scale, simulate

pose = Pose.builtin("sad")
scale = max_stable_scale(pose, check_settings(pose)).scale
run = simulate(pose, GaitSettings(seconds=8.0, rate_hz=100.0), scale)
summary = gait_summary(run)
print(f"{pose.name}: scale {scale:.2f}, min margin {summary['min_margin_mm']:.1f} mm, "
      f"peak torque {summary['peak_torque_ratio']:.0%} of stall")
write_csv(run, "sad_gait.csv")
