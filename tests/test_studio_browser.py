"""The studio driven by a real headless Chromium (Playwright) against the real Viser server."""

import json
import re
import shutil
import socket
import time

import numpy as np
import pytest

from app.studio import Studio, StudioConfig
from robot import Pose

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    assert shutil.which("chromium"), "Debian's chromium is needed: bash scripts/test.sh installs it"
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        yield b
        b.close()


@pytest.fixture()
def studio(tmp_path):
    s = Studio(StudioConfig(port=free_port(), data_dir=tmp_path, frame_rate=20.0))
    yield s
    s.stop()


def wait_for(cond, timeout=20.0, what="condition"):
    t0 = time.time()
    while time.time() - t0 < timeout:
        if cond():
            return
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {what}")


def open_page(browser, studio):
    page = browser.new_page(viewport={"width": 1400, "height": 900}, accept_downloads=True)
    page.goto(f"http://127.0.0.1:{studio.config.port}")
    page.locator("svg.tabler-icon-cloud-check").first.wait_for(timeout=30000)
    page.get_by_text("Pose name").first.wait_for(timeout=30000)
    wait_for(lambda: len(studio.server.get_clients()) > 0, what="client connect")
    return page


def row(page, label):
    label_re = re.compile(rf"^\s*{re.escape(label)}\s*$")
    return page.locator("label").filter(has_text=label_re).locator(
        "xpath=ancestor::div[contains(concat(' ',normalize-space(@class),' '),"
        "' mantine-Flex-root ')][1]").first


def test_choose_a_pose_edit_a_mirrored_slider_and_export(browser, studio):
    page = open_page(browser, studio)
    page.get_by_role("combobox", name="Pose").click()
    page.get_by_role("option", name="sad", exact=True).click()
    wait_for(lambda: studio.live.pose.name == "sad", what="pose sad on the server")
    time.sleep(0.5)  # the sliders' echoes of the new pose must not edit it
    assert studio.live.pose.content_hash() == Pose.builtin("sad").content_hash()
    # the slider shows the sad pose's front dz (108.8 mm)
    box = row(page, "Front dz (mm)").locator("input.mantine-NumberInput-input")
    wait_for(lambda: abs(float(box.input_value() or "nan") - 108.8) < 0.06, what="slider value")
    # the author types a new value: the server's pose changes, the right side mirrors it
    box.fill("50")
    box.press("Enter")
    wait_for(lambda: abs(studio.live.pose.front_left.foot_position_mm[2] - 50.0) < 1e-9,
             what="front dz 50 on the server")
    ft = studio.live.pose.mirrored()
    assert np.allclose(ft.foot_position_m[1], ft.foot_position_m[0] * [1, -1, 1])
    # the gait runs with the new pose
    wait_for(lambda: studio.live.run is not None and studio.live.pose.front_left
             .foot_position_mm[2] == 50.0 and not studio.live.dirty, what="gait rebuilt")
    with page.expect_download() as dl:
        page.get_by_role("button", name="Export pose JSON", exact=True).click()
    exported = Pose.from_dict(json.loads(open(dl.value.path()).read()))
    assert exported.same_motion(studio.current_pose())
    page.close()


def test_a_bad_pose_file_is_rejected_and_the_studio_keeps_running(browser, studio, tmp_path):
    page = open_page(browser, studio)
    before = studio.live.pose.content_hash()
    bad = tmp_path / "bad.json"
    bad.write_text('{"schema": "emogait.pose/1", "name": "x", "speed_factor": NaN}')
    with page.expect_file_chooser() as fc:
        page.get_by_role("button", name="Load pose file", exact=True).click()
    fc.value.set_files(str(bad))
    page.get_by_text("Pose file rejected").first.wait_for(timeout=20000)
    assert studio.live.pose.content_hash() == before
    # a good file loads
    good = tmp_path / "good.json"
    Pose.builtin("angry").save(good)
    with page.expect_file_chooser() as fc:
        page.get_by_role("button", name="Load pose file", exact=True).click()
    fc.value.set_files(str(good))
    wait_for(lambda: studio.live.pose.name == "angry", what="uploaded pose")
    page.close()


def test_the_robot_is_rendered(browser, studio):
    page = open_page(browser, studio)
    client = next(iter(studio.server.get_clients().values()))
    # the browser renders a frame and sends it back: the robot is on it
    img = None
    for _ in range(30):
        img = client.camera.get_render(height=240, width=320)
        if img is not None and np.asarray(img).std() > 5:
            break
        time.sleep(0.5)
    assert img is not None and np.asarray(img).std() > 5
    page.close()
