"""The generated URDF: current, loadable by Pinocchio, yourdfpy and viser, equal to the DH."""

import socket

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

from robot.body import robot_fk
from robot.geometry import DEFAULT_GEOMETRY as G
from robot.geometry import LEGS
from robot.urdf import REPO_URDF_PATH, urdf_path, urdf_string


def test_committed_urdf_is_generated_from_the_geometry():
    assert REPO_URDF_PATH.read_text() == urdf_string(G), (
        "urdf/emogait.urdf is stale: regenerate it with `python -m robot.urdf`"
    )
    assert urdf_path() == REPO_URDF_PATH


@pytest.fixture(scope="module")
def model():
    return pin.buildModelFromUrdf(str(REPO_URDF_PATH))


def q_index(model):
    """Index into Pinocchio's q of each (leg, joint), legs in LEGS order."""
    return np.array(
        [[model.joints[model.getJointId(f"{leg}_j{i}")].idx_q for i in range(1, 8)]
         for leg in LEGS]
    )


def test_pinocchio_loads_28_revolute_joints_with_limits(model):
    assert model.nq == 28 and model.nv == 28
    names = {model.names[i] for i in range(1, model.njoints)}
    assert names == {f"{leg}_j{i}" for leg in LEGS for i in range(1, 8)}
    idx = q_index(model)
    assert np.allclose(model.lowerPositionLimit[idx], np.broadcast_to(G.joint_lower, (4, 7)))
    assert np.allclose(model.upperPositionLimit[idx], np.broadcast_to(G.joint_upper, (4, 7)))
    assert np.allclose(model.effortLimit, G.servo.stall_torque)
    for inertia in model.inertias[1:]:
        assert inertia.mass > 0 and np.all(np.linalg.eigvalsh(inertia.inertia) > 0)
    assert abs(sum(i.mass for i in model.inertias[1:]) - 4 * G.leg_mass) < 1e-12
    for leg in LEGS:
        assert model.existFrame(f"{leg}_foot")


def test_pinocchio_frames_equal_the_dh_kinematics_on_random_angles(model):
    data = model.createData()
    idx = q_index(model)
    rng = np.random.default_rng(0)
    for _ in range(200):
        q4 = rng.uniform(-np.pi, np.pi, (4, 7))
        q = np.zeros(model.nq)
        q[idx] = q4
        pin.framesForwardKinematics(model, data, q)
        fk = robot_fk(q4)
        for li, leg in enumerate(LEGS):
            oMf = data.oMf[model.getFrameId(f"{leg}_foot")]
            assert np.max(np.abs(oMf.homogeneous - fk.T_body_foot[li])) < 1e-9
            # joint i of the URDF sits at DH frame i-1 and turns about its z axis
            for i in range(1, 8):
                oMi = data.oMi[model.getJointId(f"{leg}_j{i}")]
                T_dh = fk.T_body_frames[li, i - 1]
                assert np.max(np.abs(oMi.translation - T_dh[:3, 3])) < 1e-9
                assert np.max(np.abs(oMi.rotation[:, 2] - T_dh[:3, 2])) < 1e-9


def test_yourdfpy_loads_the_same_kinematics():
    urdf = yourdfpy.URDF.load(str(REPO_URDF_PATH))
    assert len(urdf.actuated_joint_names) == 28
    rng = np.random.default_rng(1)
    q4 = rng.uniform(-2, 2, (4, 7))
    urdf.update_cfg({f"{leg}_j{i + 1}": q4[li, i] for li, leg in enumerate(LEGS) for i in range(7)})
    fk = robot_fk(q4)
    for li, leg in enumerate(LEGS):
        T = urdf.get_transform(f"{leg}_foot", "body")
        assert np.max(np.abs(T - fk.T_body_foot[li])) < 1e-9


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_viser_urdf_loads_it_on_a_real_server():
    import viser
    from viser.extras import ViserUrdf

    server = viser.ViserServer(host="127.0.0.1", port=_free_port(), verbose=False)
    try:
        urdf = ViserUrdf(server, REPO_URDF_PATH, root_node_name="/robot")
        names = urdf.get_actuated_joint_names()
        assert len(names) == 28
        urdf.update_cfg(np.zeros(len(names)))
        lo, hi = zip(*urdf.get_actuated_joint_limits().values(), strict=True)
        assert np.all(np.array(lo) < 0) and np.all(np.array(hi) > 0)
    finally:
        server.stop()
