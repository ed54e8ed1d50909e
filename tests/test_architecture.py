"""The layering the project promises: robot/ is pure computation, servers bind loopback."""

import subprocess
import sys


def modules_loaded_by(statement: str) -> set[str]:
    code = f"import sys; {statement}; print('\\n'.join(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, timeout=120).stdout
    return set(out.split())


def test_robot_never_imports_viser():
    mods = modules_loaded_by(
        "import robot, robot.walk, robot.balance, robot.dynamics, robot.gait, robot.pose, "
        "robot.urdf, robot.body, robot.kinematics")
    assert not any(m == "viser" or m.startswith("viser.") for m in mods)


def test_the_cli_parser_and_analysis_do_not_import_viser():
    mods = modules_loaded_by("import app.cli; app.cli.build_parser(); import app.analysis")
    assert not any(m == "viser" or m.startswith("viser.") for m in mods)


def test_the_studio_binds_loopback_by_default():
    from app.cli import build_parser
    from app.studio import StudioConfig
    from app.study.server import StudyConfig

    assert StudioConfig().host == "127.0.0.1" and StudyConfig().host == "127.0.0.1"
    for command in ("studio", "study"):
        assert build_parser().parse_args([command]).host == "127.0.0.1"
    # the study is a server of its own: subjects cannot reach the studio's port
    assert StudyConfig().port != StudioConfig().port


def test_study_protocol_and_store_are_ui_free():
    mods = modules_loaded_by("import app.study.protocol, app.study.store")
    assert not any(m == "viser" or m.startswith("viser.") for m in mods)
