"""The robot in a Viser scene: the URDF posed from a gait run, shared by the studio and the
study (a server's scene, or one client's own)."""

from __future__ import annotations

import numpy as np
import viser
from viser.extras import ViserUrdf

from robot.geometry import LEGS
from robot.transforms import rpy_to_matrix
from robot.urdf import urdf_path
from robot.walk import GaitResult


class RobotView:
    """The URDF robot under ``/robot`` of ``target``'s scene, with optional balance overlays
    (the support triangle, green while the centre of pressure is inside, and the centre of
    pressure). Node names say nothing about the pose shown."""

    def __init__(self, target: viser.ViserServer | viser.ClientHandle, overlays: bool) -> None:
        self.scene = target.scene
        self.overlays = overlays
        self.scene.set_up_direction("+z")
        self.scene.add_grid("/ground", width=4.0, height=4.0, cell_size=0.1, plane="xy")
        self.frame = self.scene.add_frame("/robot", show_axes=False)
        self.urdf = ViserUrdf(target, urdf_path(), root_node_name="/robot")
        names = list(self.urdf.get_actuated_joint_names())
        self._index = [(LEGS.index(n[:2]), int(n.split("_j")[1]) - 1) for n in names]

    def show(self, run: GaitResult, k: int) -> None:
        """Pose the robot as sample ``k`` of ``run``, on a treadmill: the body's mean travel
        is taken out, so the robot walks on the spot while the ground slides back."""
        x_offset = run.velocity * run.time[k]
        q = run.q[k]
        self.urdf.update_cfg(np.array([q[leg, j] for leg, j in self._index]))
        self.frame.position = run.p_world_body[k] - [x_offset, 0.0, 0.0]
        self.frame.wxyz = viser.transforms.SO3.from_matrix(rpy_to_matrix(run.rpy_world_body)).wxyz
        if not self.overlays:
            return
        tri = np.concatenate([run.support[k], np.zeros((3, 1))], axis=1) - [x_offset, 0, 0]
        seg = np.stack([tri, np.roll(tri, -1, axis=0)], axis=1) + [0, 0, 0.002]
        colour = (40, 180, 60) if run.margin[k] >= 0 else (220, 40, 40)
        self.scene.add_line_segments("/support", seg, colors=colour, thickness=3.0,
                                     thickness_units="screen")
        cop = np.array([*run.cop[k], 0.004]) - [x_offset, 0, 0]
        self.scene.add_icosphere("/cop", radius=0.012, color=colour, position=cop)
