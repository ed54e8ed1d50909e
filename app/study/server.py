"""The blind study server: each subject's browser gets its own consent page, demographics,
and the gaits in random block orders, with five answer buttons after each.

Subjects never see or reach the editor, the results or which gait they are judging: this is a
separate server with no editor controls, every GUI element and scene node is the subject's
own (per-client), and nothing sent to the browser names the stimulus. An answer is committed
to the SQLite file before the next trial starts; a stale or repeated click is ignored.
"""

from __future__ import annotations

import secrets
import threading
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import viser

from app.scene import RobotView
from app.serving import run_until_interrupted
from app.study.protocol import (
    ANSWERS,
    CONSENT_TEXT,
    StudyProtocol,
    Trial,
    intended_emotion,
    parse_stimulus,
    trial_order,
)
from app.study.store import GENDERS, StudyStore
from robot.balance import BalanceSettings
from robot.pose import Pose
from robot.walk import GaitResult, GaitSettings, check_settings, max_stable_scale, simulate

STUDY_GAIT = GaitSettings(cop_model="full",
                          balance_settings=BalanceSettings(method="zmp", axes="xy"))
"""How the stimuli walk: the full dynamics with the planned sway, which balances the
built-in poses as authored (any pose that is still unstable is shrunk until stable)."""


@dataclass(frozen=True)
class StudyConfig:
    """Where the study serves and what it shows."""

    host: str = "127.0.0.1"
    """Interface to bind (loopback unless told otherwise)."""
    port: int = 8081
    """TCP port (the studio's default is 8080: a different server)."""
    database: Path = Path("study_data/study.sqlite")
    """The study's SQLite file."""
    protocol: StudyProtocol = field(default_factory=StudyProtocol)
    """Blocks, stimuli, timing."""
    frame_rate: float = 30.0
    """Animation frames per second."""
    gait: GaitSettings = STUDY_GAIT
    """How the stimuli walk."""


@dataclass(frozen=True)
class Stimulus:
    """A prepared stimulus: the gait to play and what to record with each answer."""

    name: str
    """Stimulus id (server side only)."""
    intended: str
    """The emotion it is designed to show."""
    pose_hash: str
    """Content hash of the pose actually shown (after any shrinking)."""
    scale: float
    """Scale the pose is shown at."""
    run: GaitResult
    """The gait played."""


def prepare_stimuli(config: StudyConfig) -> dict[str, Stimulus]:
    """Walk every stimulus pose once, shrunk until stable if it needs it."""
    out = {}
    for name in config.protocol.stimuli:
        source, intensity = parse_stimulus(name)
        pose = Pose.resolve(source)
        if intensity != 1.0:
            pose = pose.scaled(intensity)
        scale = max_stable_scale(pose, check_settings(pose, config.gait)).scale
        shown = pose.scaled(scale)
        # two whole cycles (the clip loops on its last cycle; at most a minute) and the
        # stimulus time, at least three samples
        cycle = config.gait.neutral_cycle_s / max(abs(shown.speed_factor), 1e-3)
        seconds = max(config.protocol.stimulus_seconds, min(2 * cycle, 60.0),
                      3.0 / config.frame_rate)
        run = simulate(pose, replace(config.gait, seconds=seconds, rate_hz=config.frame_rate,
                                     torques=False), scale)
        out[name] = Stimulus(name, intended_emotion(name), shown.content_hash(), scale, run)
    return out


@dataclass(eq=False)
class Session:
    """One subject's session (mutable; guarded by ``lock``)."""

    client: viser.ClientHandle
    subject: str
    seed: int
    trials: tuple[Trial, ...]
    index: int = 0
    phase: str = "consent"
    handles: list = field(default_factory=list)
    form: dict = field(default_factory=dict)
    view: RobotView | None = None
    lock: threading.RLock = field(default_factory=threading.RLock)

    @property
    def trial(self) -> Trial | None:
        """The current trial (None when done)."""
        return self.trials[self.index] if self.index < len(self.trials) else None


class SubjectServer:
    """What every study server does for its subjects: a separate Viser server whose GUI and
    scene are per-client, the cover text, age and gender, then each trial's gait followed by
    the subclass's questions (:meth:`_ask`). Subclasses set the texts and the questions."""

    consent_text: str = CONSENT_TEXT
    """The cover text before the study."""
    saved_what: str = "answers"
    """What the thank-you line says was saved."""

    def __init__(self, config: StudyConfig) -> None:
        self.config = config
        self.store = StudyStore(config.database)
        self.stimuli = prepare_stimuli(config)
        for s in self.stimuli.values():
            self.store.register_stimulus(s.name, s.intended, s.pose_hash)
        self.sessions: dict[int, Session] = {}
        self.server = viser.ViserServer(host=config.host, port=config.port, verbose=False)
        self.server.gui.configure_theme(control_width="large", show_logo=False,
                                        show_share_button=False)
        self.server.on_client_connect(self._connect)
        self.server.on_client_disconnect(self._disconnect)

    # ---- sessions ------------------------------------------------------------------------

    def _connect(self, client: viser.ClientHandle) -> None:
        seed = secrets.randbits(32)
        session = Session(client, secrets.token_hex(6), seed,
                          trial_order(self.config.protocol, seed))
        self.sessions[client.client_id] = session
        session.view = RobotView(client, overlays=False)
        client.camera.position = (1.3, -0.6, 0.55)
        client.camera.look_at = (0.0, 0.0, 0.15)
        with session.lock:
            self._add(session, client.gui.add_markdown(self.consent_text))
            agree = self._add(session, client.gui.add_button("I agree"))
        agree.on_click(lambda _e: self._on_consent(session))

    def _disconnect(self, client: viser.ClientHandle) -> None:
        session = self.sessions.pop(client.client_id, None)
        if session is not None:
            with session.lock:
                session.phase = "gone"

    def _clear(self, session: Session) -> None:
        for h in session.handles:
            h.remove()
        session.handles.clear()
        session.form.clear()

    def _add(self, session: Session, handle):
        session.handles.append(handle)
        return handle

    def _on_consent(self, session: Session) -> None:
        with session.lock:
            if session.phase != "consent":
                return
            session.phase = "demographics"
            self._clear(session)
            gui = session.client.gui
            self._add(session, gui.add_markdown("Please tell us your age and gender "
                                                "(both optional)."))
            age = self._add(session, gui.add_number("Age", 0, min=0, max=120, step=1))
            gender = self._add(session, gui.add_dropdown(
                "Gender", ("Not given", *GENDERS), initial_value="Not given"))
            start = self._add(session, gui.add_button("Start"))
        start.on_click(lambda _e: self._on_start(session, age.value, gender.value))

    def _on_start(self, session: Session, age_value, gender_value) -> None:
        with session.lock:
            if session.phase != "demographics":
                return
            try:  # validated here: the browser can send anything
                age = int(age_value) if age_value not in (None, "", 0) else None
            except (TypeError, ValueError, OverflowError):
                age = None
            if age is not None and not 18 <= age <= 120:
                session.client.add_notification("Age", "Please give an age from 18 to 120, "
                                                "or 0 to leave it out.", color="red")
                return
            gender = gender_value if gender_value in GENDERS else None
            try:
                self.store.start_session(session.subject, session.seed, age, gender)
            except Exception as exc:
                session.client.add_notification(
                    "Not saved", f"The session could not be started ({exc}); please tell the "
                    "researcher.", color="red")
                return
            self._next_trial(session)

    # ---- trials --------------------------------------------------------------------------

    def _intro(self, session: Session, trial: Trial) -> str:
        """What the subject reads while the gait plays."""
        return f"**Test {trial.index + 1} of {len(session.trials)}**: watch the robot walk."

    def _next_trial(self, session: Session) -> None:
        self._clear(session)
        trial = session.trial
        gui = session.client.gui
        if trial is None:
            session.phase = "done"
            self.store.finish_session(session.subject)
            self._add(session, gui.add_markdown(
                f"**Thank you!** All {len(session.trials)} {self.saved_what} are saved. You "
                "may close this page."))
            return
        session.phase = "watching"
        self._add(session, gui.add_markdown(self._intro(session, trial)))
        threading.Thread(target=self._play, args=(session, trial.index), daemon=True).start()

    def _play(self, session: Session, index: int) -> None:
        """Animate the trial's gait; after the stimulus time, ask (the robot keeps walking:
        past the clip's end it goes back a whole cycle, so the loop has no jump)."""
        run = self.stimuli[session.trials[index].stimulus].run
        period = 1.0 / self.config.frame_rate
        cycle = max(1, min(len(run.time), int(round(run.cycle_s * self.config.frame_rate))))
        k, asked = 0, False
        t_end = time.perf_counter() + self.config.protocol.stimulus_seconds
        while True:
            with session.lock:
                if session.phase == "gone" or session.index != index:
                    return
                if not asked and time.perf_counter() >= t_end:
                    self._ask(session, index)
                    asked = True
            session.view.show(run, k)
            k += 1
            if k >= len(run.time):
                k -= cycle
            time.sleep(period)

    def _ask(self, session: Session, index: int) -> None:
        """Show the questions of trial ``index`` (session.lock is held)."""
        raise NotImplementedError

    def _save_then_advance(self, session: Session, what: str, write) -> None:
        """Run ``write`` (which commits the trial's answers); only when it succeeded start the
        next trial, else keep this one open and tell the subject."""
        try:
            write()
        except Exception as exc:  # not on disk: keep the trial open
            session.client.add_notification(
                "Not saved", f"Your {what} could not be saved ({exc}); please tell the "
                "researcher.", color="red")
            return
        session.index += 1
        self._next_trial(session)

    def stop(self) -> None:
        """Stop serving (sessions end; their answers are already on disk)."""
        for s in list(self.sessions.values()):
            with s.lock:
                s.phase = "gone"
        self.server.stop()


class StudyServer(SubjectServer):
    """A running blind study: after each gait, the five answers of the thesis's form."""

    def __init__(self, config: StudyConfig = StudyConfig()) -> None:
        super().__init__(config)

    def _ask(self, session: Session, index: int) -> None:
        session.phase = "answering"
        gui = session.client.gui
        self._add(session, gui.add_markdown("Which emotion is the robot trying to show?"))
        for label in ANSWERS:
            b = self._add(session, gui.add_button(label))
            b.on_click(lambda _e, label=label: self._on_answer(session, index, label))

    def _on_answer(self, session: Session, index: int, label: str) -> None:
        with session.lock:
            if session.phase != "answering" or session.index != index or label not in ANSWERS:
                return  # a stale, repeated or forged click
            trial = session.trials[index]
            stim = self.stimuli[trial.stimulus]
            self._save_then_advance(session, "answer", lambda: self.store.record_answer(
                session.subject, trial.block, trial.position, trial.stimulus, label,
                stim.intended, stim.pose_hash))


def serve_until_interrupted(server: SubjectServer, what: str) -> None:
    """Print where ``server`` serves, then block until Ctrl-C and stop it."""
    c = server.config
    run_until_interrupted(f"emogait {what} on http://{c.host}:{c.port}, answers in "
                          f"{c.database}", server.stop)


def serve(config: StudyConfig = StudyConfig()) -> None:
    """Run the blind study until interrupted."""
    serve_until_interrupted(StudyServer(config), "study")
