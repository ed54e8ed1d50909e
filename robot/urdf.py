"""The URDF of the robot, generated from :class:`robot.geometry.RobotGeometry`.

Link and joint names: ``body``; per leg ``{leg}_link1`` ... ``{leg}_link7`` moved by the
revolute joints ``{leg}_j1`` ... ``{leg}_j7`` and the foot (sole) frame ``{leg}_foot`` on the
fixed joint ``{leg}_foot_joint``. URDF joint i sits at DH frame i-1 and turns about its z
axis; the constant part ``Tz(d_i) Rx(alpha_i)`` of DH row i is the origin of joint i+1.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from robot.geometry import DEFAULT_GEOMETRY, LEGS, LinkSpec, RobotGeometry
from robot.kinematics import DH_ALPHA
from robot.transforms import matrix_to_rpy

URDF_NAME = "emogait.urdf"
"""File name of the generated URDF."""

REPO_URDF_PATH = Path(__file__).resolve().parent.parent / "urdf" / URDF_NAME
"""Where the committed URDF lives in a source checkout."""

LEG_COLORS = {
    "FL": (0.85, 0.20, 0.20),
    "FR": (0.20, 0.70, 0.25),
    "HL": (0.20, 0.40, 0.90),
    "HR": (0.95, 0.60, 0.10),
}
"""RGB colour of each leg's links, so a viewer can tell the legs apart."""


def _f(x: float) -> str:
    return repr(float(x)) if x != 0 else "0"


def _vec(v) -> str:
    return " ".join(_f(x) for x in v)


def _origin(T: np.ndarray) -> str:
    return f'<origin xyz="{_vec(T[:3, 3])}" rpy="{_vec(matrix_to_rpy(T[:3, :3]))}"/>'


def _inertia(spec: LinkSpec) -> tuple[float, float, float]:
    m = spec.mass
    if spec.shape == "box":
        x, y, z = spec.size
        return m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12
    r, length = spec.size
    ixx = m * (3 * r * r + length * length) / 12
    return ixx, ixx, m * r * r / 2


def _geometry_xml(spec: LinkSpec) -> str:
    if spec.shape == "box":
        return f'<box size="{_vec(spec.size)}"/>'
    r, length = spec.size
    return f'<cylinder radius="{_f(r)}" length="{_f(length)}"/>'


def _link(name: str, spec: LinkSpec, material: str) -> str:
    ixx, iyy, izz = _inertia(spec)
    off = _vec(spec.offset)
    geo = _geometry_xml(spec)
    return f"""  <link name="{name}">
    <inertial>
      <origin xyz="{off}" rpy="0 0 0"/>
      <mass value="{_f(spec.mass)}"/>
      <inertia ixx="{_f(ixx)}" ixy="0" ixz="0" iyy="{_f(iyy)}" iyz="0" izz="{_f(izz)}"/>
    </inertial>
    <visual>
      <origin xyz="{off}" rpy="0 0 0"/>
      <geometry>{geo}</geometry>
      <material name="{material}"/>
    </visual>
    <collision>
      <origin xyz="{off}" rpy="0 0 0"/>
      <geometry>{geo}</geometry>
    </collision>
  </link>
"""


def urdf_string(geometry: RobotGeometry = DEFAULT_GEOMETRY) -> str:
    """The URDF text of ``geometry`` (deterministic: the same geometry gives the same bytes)."""
    g = geometry
    parts = ['<?xml version="1.0"?>\n', '<robot name="emogait_quadruped">\n']
    parts.append('  <material name="body"><color rgba="0.55 0.55 0.6 1"/></material>\n')
    for leg, rgb in LEG_COLORS.items():
        parts.append(f'  <material name="{leg}"><color rgba="{_vec(rgb)} 1"/></material>\n')
    body = LinkSpec(g.body_mass, "box", (g.body_length, g.body_width, g.body_thickness),
                    (0.0, 0.0, 0.0))
    parts.append(_link("body", body, "body"))
    d = [0.0, 0.0, g.d3, 0.0, g.d5, 0.0, 0.0]
    effort, velocity = g.servo.stall_torque, g.servo.max_speed
    for leg in LEGS:
        parent = "body"
        for i in range(7):
            if i == 0:
                T = g.T_body_base(leg)
            else:
                T = np.eye(4)
                T[2, 3] = d[i - 1]
                a = DH_ALPHA[i - 1]
                T[1:3, 1:3] = [[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]
            child = f"{leg}_link{i + 1}"
            parts.append(_link(child, g.links[i], leg))
            parts.append(
                f'  <joint name="{leg}_j{i + 1}" type="revolute">\n'
                f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
                f"    {_origin(T)}\n"
                '    <axis xyz="0 0 1"/>\n'
                f'    <limit lower="{_f(g.joint_lower[i])}" upper="{_f(g.joint_upper[i])}" '
                f'effort="{_f(effort)}" velocity="{_f(velocity)}"/>\n'
                "  </joint>\n"
            )
            parent = child
        # DH row 7 has d7 = 0 and alpha7 = 0: the foot frame is just ^ankle T_foot.
        parts.append(f'  <link name="{leg}_foot"/>\n')
        parts.append(
            f'  <joint name="{leg}_foot_joint" type="fixed">\n'
            f'    <parent link="{parent}"/>\n    <child link="{leg}_foot"/>\n'
            f"    {_origin(g.T_ankle_foot(leg))}\n"
            "  </joint>\n"
        )
    parts.append("</robot>\n")
    return "".join(parts)


def write_urdf(path: str | os.PathLike, geometry: RobotGeometry = DEFAULT_GEOMETRY) -> Path:
    """Write the URDF of ``geometry`` to ``path`` atomically; returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".urdf-", suffix=".tmp")
    with os.fdopen(fd, "w") as fh:
        fh.write(urdf_string(geometry))
    os.replace(tmp, path)
    return path


def urdf_path(geometry: RobotGeometry = DEFAULT_GEOMETRY) -> Path:
    """A URDF file of ``geometry`` on disk: the committed one when it is current, else a
    freshly generated copy in the temporary directory."""
    text = urdf_string(geometry)
    if geometry == DEFAULT_GEOMETRY and REPO_URDF_PATH.exists():
        if REPO_URDF_PATH.read_text() == text:
            return REPO_URDF_PATH
    out = Path(tempfile.gettempdir()) / f"emogait-{abs(hash(text)) % 10**12}" / URDF_NAME
    if not out.exists() or out.read_text() != text:
        write_urdf(out, geometry)
    return out


if __name__ == "__main__":
    print(write_urdf(REPO_URDF_PATH))
