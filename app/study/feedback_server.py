"""The feedback study server (the thesis's external pilot study, quantitative): each subject's
browser gets a short cover text, age and gender, then every stimulus once in a random order;
the subject is told the emotion, watches the gait and rates each change of the form.

Like the blind study: a separate server, per-client GUI and scene, nothing sent to the browser
names the stimulus or the pose, every value is validated on the server, each form is committed
to SQLite before the next stimulus starts, and a stale or repeated submit is ignored.
"""

from __future__ import annotations

from pathlib import Path

from app.study.feedback import (
    FEEDBACK_CONSENT_TEXT,
    FEEDBACK_QUESTIONS,
    QUESTIONS_BY_KEY,
    TOLD_WORDS,
    FeedbackStore,
    validate_form,
)
from app.study.protocol import StudyProtocol, Trial
from app.study.server import Session, StudyConfig, SubjectServer, serve_until_interrupted

FEEDBACK_STIMULI: tuple[str, ...] = ("happy", "sad", "angry", "fearful")
"""The default stimuli: the four emotions of table 7."""

FEEDBACK_CONFIG = StudyConfig(port=8082, database=Path("study_data/feedback.sqlite"),
                              protocol=StudyProtocol(stimuli=FEEDBACK_STIMULI, blocks=1))
"""The default feedback study: its own port and database, each stimulus once."""

COMMENT_LABEL = "Other comments"
"""Label of the free-text input."""

_SECTIONS = {"front_elbows": "*Initial elbow position*",
             "front_feet_x": "*Initial feet position*", "body_height": "*Body*"}


def told_text(emotion: str) -> str:
    """What the subject is told: ``The robot is trying to look happy.``"""
    return f"The robot is trying to look **{TOLD_WORDS[emotion]}**."


class FeedbackServer(SubjectServer):
    """A running feedback study (``config.protocol.blocks`` must be 1)."""

    consent_text = FEEDBACK_CONSENT_TEXT
    saved_what = "forms"

    def __init__(self, config: StudyConfig = FEEDBACK_CONFIG) -> None:
        if config.protocol.blocks != 1:
            raise ValueError("the feedback study shows each stimulus once: use "
                             f"StudyProtocol(blocks=1), got blocks={config.protocol.blocks}")
        super().__init__(config)
        self.feedback = FeedbackStore(config.database)

    def _intro(self, session: Session, trial: Trial) -> str:
        told = self.stimuli[trial.stimulus].intended
        return (f"**Walk {trial.index + 1} of {len(session.trials)}**: {told_text(told)} "
                "Watch it walk; the questions follow.")

    def _ask(self, session: Session, index: int) -> None:
        session.phase = "answering"
        gui = session.client.gui
        word = TOLD_WORDS[self.stimuli[session.trials[index].stimulus].intended]
        self._add(session, gui.add_markdown(
            f"How could the robot look more **{word}**? Leave **Same** wherever you would "
            "change nothing."))
        for q in FEEDBACK_QUESTIONS:
            if q.key in _SECTIONS:
                self._add(session, gui.add_markdown(_SECTIONS[q.key]))
            handle = self._add(session, gui.add_dropdown(q.label, q.words, initial_value="Same"))
            handle.on_update(lambda _e: self._on_change(session, index))
            session.form[q.key] = handle
        comment = self._add(session, gui.add_text(COMMENT_LABEL, ""))
        comment.on_update(lambda _e: self._on_change(session, index))
        session.form["comment"] = comment
        session.form["summary"] = self._add(session, gui.add_markdown(self._summary(session)))
        submit = self._add(session, gui.add_button("Submit"))
        submit.on_click(lambda _e: self._on_submit(session, index))

    def _summary(self, session: Session) -> str:
        """The answers as the server has them, shown back to the subject before Submit."""
        changes = [f"{q.label}: {session.form[q.key].value}" for q in FEEDBACK_QUESTIONS
                   if session.form[q.key].value != "Same"]
        text = "; ".join(changes) if changes else "no changes (everything Same)"
        comment = session.form.get("comment")
        if comment is not None and str(comment.value).strip():
            text += "; with a comment"
        return f"**Your suggestions:** {text}."

    def _on_change(self, session: Session, index: int) -> None:
        with session.lock:
            if session.phase != "answering" or session.index != index:
                return
            session.form["summary"].content = self._summary(session)

    def _on_submit(self, session: Session, index: int) -> None:
        with session.lock:
            if session.phase != "answering" or session.index != index:
                return  # a stale, repeated or forged click
            trial = session.trials[index]
            stim = self.stimuli[trial.stimulus]
            comment = session.form["comment"].value
            try:
                answers = {}
                for q in FEEDBACK_QUESTIONS:
                    word = session.form[q.key].value
                    answers[q.key] = (QUESTIONS_BY_KEY[q.key].value_of(word), word)
                validate_form(answers, comment)
            except ValueError as exc:  # a forged value or too long a comment
                session.client.add_notification("Please check your answers", str(exc),
                                                color="red")
                return
            self._save_then_advance(session, "answers", lambda: self.feedback.record_form(
                session.subject, trial.position, trial.stimulus, stim.intended,
                stim.pose_hash, answers, comment))


def serve(config: StudyConfig = FEEDBACK_CONFIG) -> None:
    """Run the feedback study until interrupted."""
    serve_until_interrupted(FeedbackServer(config), "feedback study")
