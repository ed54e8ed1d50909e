"""The authoring studio: a Viser server with the robot walking the pose being edited.

Mirrored-symmetry sliders edit the left legs' deviations from neutral (the right legs follow
as their mirror image), the gait runs live with balance and live shrinking, poses are checked,
exported as JSON, saved to the library under the data folder and loaded from files. Every
value that comes from the browser is validated here (a browser can send anything); a bad
pose file is reported to the author and changes nothing.
"""

from __future__ import annotations

import json
import math
import threading
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import viser

from app.scene import RobotView
from app.serving import run_until_interrupted
from robot.pose import Pose, PoseError
from robot.walk import (
    COP_MODELS,
    GaitResult,
    GaitSettings,
    LiveShrink,
    check_settings,
    live_shrink_step,
    max_stable_scale,
    simulate,
)


@dataclass(frozen=True)
class StudioConfig:
    """Where and how the studio serves."""

    host: str = "127.0.0.1"
    """Interface to bind (loopback unless told otherwise)."""
    port: int = 8080
    """TCP port."""
    data_dir: Path = Path("study_data")
    """Folder for saved poses (``poses/``) and study data."""
    frame_rate: float = 30.0
    """Animation frames per second."""


@dataclass(frozen=True)
class Slider:
    """One mirrored-symmetry slider: a pose field in display units."""

    label: str
    """Label in the GUI."""
    path: tuple
    """Where the value lives in the pose's JSON dict (key, key, index)."""
    lo: float
    """Smallest value (display units)."""
    hi: float
    """Largest value (display units)."""
    step: float
    """Slider step (display units)."""
    to_file: float = 1.0
    """Display unit -> file unit factor (degrees -> radians for angles)."""


def _leg_sliders(prefix: str, key: str) -> list[Slider]:
    d = math.pi / 180
    return [
        Slider(f"{prefix} dx (mm)", (key, "foot_position_mm", 0), -150, 150, 0.1),
        Slider(f"{prefix} dy (mm)", (key, "foot_position_mm", 1), -150, 150, 0.1),
        Slider(f"{prefix} dz (mm)", (key, "foot_position_mm", 2), -150, 250, 0.1),
        Slider(f"{prefix} roll (deg)", (key, "foot_euler_rad", 0), -180, 180, 0.1, d),
        Slider(f"{prefix} pitch (deg)", (key, "foot_euler_rad", 1), -180, 180, 0.1, d),
        Slider(f"{prefix} yaw (deg)", (key, "foot_euler_rad", 2), -180, 180, 0.1, d),
        Slider(f"{prefix} elbow (deg)", (key, "elbow_rad"), -120, 120, 0.1, d),
        Slider(f"{prefix} step height (mm)", (key, "step_height_mm"), -40, 100, 0.1),
    ]


SLIDERS: tuple[Slider, ...] = (
    *_leg_sliders("Front", "front_left"),
    *_leg_sliders("Hind", "hind_left"),
    Slider("Step length (mm)", ("step_length_mm",), -70, 80, 0.1),
    Slider("Speed factor", ("speed_factor",), -2.0, 2.0, 0.05),
    Slider("Balance buffer", ("balance_buffer_fraction",), 0.0, 0.9, 0.01),
)
"""The pose's editable fields; the right legs mirror the left ones."""


def _get(d: dict, path: tuple) -> float:
    for k in path:
        d = d[k]
    return float(d)


def _set(d: dict, path: tuple, value: float) -> None:
    for k in path[:-1]:
        d = d[k]
    d[path[-1]] = value


def clean_number(value, lo: float, hi: float) -> float:
    """A browser value as a finite float within [lo, hi] (ValueError otherwise)."""
    if isinstance(value, bool):
        raise ValueError("expected a number")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError("expected a finite number")
    return min(max(x, lo), hi)


@dataclass
class _Live:
    """The animation's mutable state (guarded by Studio.lock)."""

    pose: Pose
    intensity: float = 1.0
    shrink: LiveShrink = field(default_factory=lambda: LiveShrink.start(1.0))
    run: GaitResult | None = None
    frame: int = 0
    dirty: bool = True


class Studio:
    """One studio server: the scene, the GUI and the animation thread."""

    def __init__(self, config: StudioConfig = StudioConfig()) -> None:
        self.config = config
        self.lock = threading.RLock()
        self.server = viser.ViserServer(host=config.host, port=config.port, verbose=False)
        self.server.gui.configure_theme(control_width="large")
        self.live = _Live(pose=Pose.builtin("neutral"))
        self._stop = threading.Event()
        self.view = RobotView(self.server, overlays=True)
        self._build_gui()
        self._thread = threading.Thread(target=self._animate, daemon=True)
        self._thread.start()

    # ---- scene ---------------------------------------------------------------------------

    # ---- GUI -----------------------------------------------------------------------------

    def _build_gui(self) -> None:
        gui = self.server.gui
        gui.add_markdown("**emogait studio**: author an emotive crawl (left legs; the right "
                         "legs mirror them).")
        self.pose_menu = gui.add_dropdown("Pose", options=Pose.builtin_names(),
                                          initial_value="neutral")
        self.name_box = gui.add_text("Pose name", initial_value="neutral")
        self.intensity = gui.add_slider("Intensity", 0.0, 2.0, 0.01, 1.0,
                                        hint="0 neutral, 1 as authored, above 1 more emphatic")
        self.sliders = {}
        folders = {"Front": "Front legs (mirrored)", "Hind": "Hind legs (mirrored)"}
        for group, title in (*folders.items(), ("Gait", "Gait")):
            with gui.add_folder(title):
                for s in SLIDERS:
                    in_group = s.label.startswith(group) if group != "Gait" else not any(
                        s.label.startswith(g) for g in folders)
                    if in_group:
                        h = gui.add_slider(s.label, s.lo, s.hi, s.step, s.lo)
                        h.on_update(lambda _e, s=s: self._on_slider(s))
                        self.sliders[s.label] = h
        with gui.add_folder("Run"):
            self.play = gui.add_checkbox("Play", True)
            self.balance = gui.add_checkbox("Balance", True)
            self.live_shrink = gui.add_checkbox("Live shrinking", True)
            self.cop_model = gui.add_dropdown("COP model", ("thesis", "full"),
                                              initial_value="thesis")
            self.axes = gui.add_dropdown("Balance axes", ("y", "xy"), initial_value="y")
            self.method = gui.add_dropdown("Balance method", ("thesis", "zmp"),
                                           initial_value="thesis")
        with gui.add_folder("Status"):
            self.scale_box = gui.add_number("Scale in force", 1.0, disabled=True)
            self.margin_box = gui.add_number("Min margin (mm)", 0.0, disabled=True)
            self.status = gui.add_markdown("")
        self.check_button = gui.add_button("Check pose")
        self.export_button = gui.add_button("Export pose JSON")
        self.save_button = gui.add_button("Save to library")
        self.upload = gui.add_upload_button("Load pose file", mime_type="application/json")

        self.pose_menu.on_update(lambda e: self._on_pose_menu(e.client))
        self.intensity.on_update(lambda e: self._on_intensity(e.client))
        for h in (self.balance, self.live_shrink, self.cop_model, self.axes, self.method):
            h.on_update(lambda _e: self._mark_dirty())
        self.check_button.on_click(lambda e: self._on_check(e.client))
        self.export_button.on_click(lambda e: self._on_export(e.client))
        self.save_button.on_click(lambda e: self._on_save(e.client))
        self.upload.on_upload(lambda e: self._on_upload(e.client))
        self._load_into_gui(self.live.pose)

    def _notify(self, client, title: str, body: str, error: bool = False) -> None:
        if client is not None:
            client.add_notification(title, body, color="red" if error else "green",
                                    auto_close_seconds=8.0)

    def _load_into_gui(self, pose: Pose) -> None:
        d = pose.to_dict()
        with self.lock:
            self._syncing = True
            try:
                for s in SLIDERS:
                    self.sliders[s.label].value = _get(d, s.path) / s.to_file
                self.name_box.value = pose.name
            finally:
                self._syncing = False

    def _set_pose(self, pose: Pose) -> None:
        with self.lock:
            self.live.pose = pose
            self._mark_dirty()

    def _mark_dirty(self) -> None:
        with self.lock:
            self.live.shrink = LiveShrink.start(self.live.intensity)
            self.live.dirty = True

    def _on_pose_menu(self, client) -> None:
        name = str(self.pose_menu.value)
        if name not in Pose.builtin_names():
            self._notify(client, "Unknown pose", f"{name!r} is not a built-in pose", True)
            return
        pose = Pose.builtin(name)
        self._load_into_gui(pose)
        self._set_pose(pose)

    def _on_intensity(self, client) -> None:
        try:
            value = clean_number(self.intensity.value, 0.0, 2.0)
        except (TypeError, ValueError) as exc:
            self._notify(client, "Intensity", str(exc), True)
            return
        with self.lock:
            self.live.intensity = value
        self._mark_dirty()

    def _on_slider(self, s: Slider) -> None:
        if getattr(self, "_syncing", False):
            return
        h = self.sliders[s.label]
        try:
            value = clean_number(h.value, s.lo, s.hi)
        except (TypeError, ValueError):
            return
        d = self.live.pose.to_dict()
        if abs(value - _get(d, s.path) / s.to_file) < s.step / 2:
            return  # the slider only shows the pose's value (rounded to its step): no edit
        _set(d, s.path, value * s.to_file)
        d["name"] = self._clean_name(self.name_box.value) or self.live.pose.name
        try:
            pose = Pose.from_dict(d)
        except PoseError as exc:
            for client in self.server.get_clients().values():
                self._notify(client, "Pose not changed", str(exc), True)
            return
        self._set_pose(pose)

    @staticmethod
    def _clean_name(text) -> str:
        name = "".join(c for c in str(text) if c.isalnum() or c in "-_ ").strip()
        return name[:60]

    def current_pose(self) -> Pose:
        """The pose being edited, named from the name box."""
        d = self.live.pose.to_dict()
        d["name"] = self._clean_name(self.name_box.value) or self.live.pose.name
        return Pose.from_dict(d)

    def _on_check(self, client) -> None:
        pose = self.current_pose()
        result = max_stable_scale(pose, check_settings(pose, self._settings(10.0)))
        problems = "; ".join(result.authored.problems) or "none"
        self._notify(client, f"{pose.name}: largest stable scale {result.scale:.2f}",
                     f"as authored: {'stable' if result.authored.stable else 'not stable'}; "
                     f"problems: {problems}")

    def _on_export(self, client) -> None:
        pose = self.current_pose()
        data = json.dumps(pose.to_dict(), indent=2).encode()
        client.send_file_download(f"{pose.name}.json", data, save_immediately=True)

    def _on_save(self, client) -> None:
        pose = self.current_pose()
        folder = Path(self.config.data_dir) / "poses"
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / f"{pose.name.replace(' ', '_')}.json"
        pose.save(path)
        self._notify(client, "Saved", f"{path} ({pose.content_hash()[:12]})")

    def _on_upload(self, client) -> None:
        f = self.upload.value
        try:
            if len(f.content) > 1_000_000:
                raise PoseError([f"{f.name}: the file is over 1 MB; a pose file is a few kB"])
            try:
                d = json.loads(f.content.decode("utf-8"))
            except (UnicodeDecodeError, json.JSONDecodeError) as exc:
                raise PoseError([f"{f.name}: not a JSON file ({exc})"]) from None
            pose = Pose.from_dict(d, source=f.name)
        except PoseError as exc:
            self._notify(client, "Pose file rejected", str(exc), True)
            return
        self._load_into_gui(pose)
        self._set_pose(pose)
        self._notify(client, "Pose loaded", f"{pose.name} ({pose.content_hash()[:12]})")

    # ---- animation -----------------------------------------------------------------------

    def _settings(self, seconds: float) -> GaitSettings:
        from robot.balance import BalanceSettings

        # the browser can send anything: keep only the offered choices
        axes = self.axes.value if self.axes.value in ("y", "xy") else "y"
        model = self.cop_model.value if self.cop_model.value in COP_MODELS else "thesis"
        method = self.method.value if self.method.value in ("thesis", "zmp") else "thesis"
        return GaitSettings(seconds=seconds, rate_hz=self.config.frame_rate,
                            balance=self.balance.value is True,
                            balance_settings=BalanceSettings(method=method, axes=axes),
                            cop_model=model)

    def _next_cycle(self) -> None:
        """Run two cycles at the scale in force; the second (settled) one is played."""
        with self.lock:
            live = self.live
            pose, shrink = live.pose, live.shrink
            shrinking = self.live_shrink.value is True
            if live.run is not None and not live.dirty and shrinking:
                shrink = live_shrink_step(shrink, bool(live.run.stable))
            elif not shrinking:
                shrink = replace(shrink, scale=live.intensity)
            settings = self._settings(2 * 2.0 / max(abs(pose.speed_factor), 1e-3))
        run = simulate(pose, settings, shrink.scale)
        with self.lock:
            if self.live.pose is pose:
                self.live = replace(self.live, shrink=shrink, run=run, dirty=False,
                                    frame=len(run.time) // 2)
                self.scale_box.value = round(shrink.scale, 3)
                self.margin_box.value = round(run.min_margin * 1000, 1)
                state = "stable" if run.stable else "**not stable**: " + "; ".join(run.problems)
                self.status.content = f"{pose.name} at scale {shrink.scale:.2f}: {state}"

    def _animate(self) -> None:
        period = 1.0 / self.config.frame_rate
        while not self._stop.is_set():
            t0 = time.perf_counter()
            try:
                with self.lock:
                    # a new pose or setting, or the end of the cycle being played (after an
                    # error nothing is retried until the author changes something)
                    need = self.live.dirty or (
                        self.live.run is not None and self.live.frame >= len(self.live.run.time))
                if need:
                    self._next_cycle()
                with self.lock:
                    run, k = self.live.run, self.live.frame
                    if self.play.value is True:
                        self.live.frame += 1
                if run is not None and k < len(run.time):
                    self.view.show(run, k)
            except Exception as exc:  # keep the studio alive; report to the authors
                for client in self.server.get_clients().values():
                    self._notify(client, "Gait error", str(exc), True)
                with self.lock:
                    self.live.dirty = False
                    self.live.run = None
                    self.status.content = f"**cannot walk this pose**: {exc}"
            time.sleep(max(0.0, period - (time.perf_counter() - t0)))

    def stop(self) -> None:
        """Stop the animation and the server."""
        self._stop.set()
        self._thread.join(timeout=5)
        self.server.stop()


def serve(config: StudioConfig = StudioConfig()) -> None:
    """Run the studio until interrupted."""
    studio = Studio(config)
    run_until_interrupted(f"emogait studio on http://{config.host}:{config.port}", studio.stop)
