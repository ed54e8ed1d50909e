"""The external (open feedback) pilot study of the thesis (figure 22), made quantitative as
chapter 6 asks: the subject is told the emotion, watches the gait and rates each change of
the form on a worded 5-point scale from -2 to +2. Pure: no UI.

One submitted form is one transaction: a row per question (``value`` -2..2 and its word) and
one ``comment`` row (``value`` NULL, the stripped free text, possibly empty).
"""

from __future__ import annotations

import sqlite3
import threading
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from app.analysis.data import EMOTIONS
from app.study.store import now_utc as _now

COMMENT_KEY = "comment"
"""The ``question`` of the free-text row of a form."""

COMMENT_MAX_CHARS = 2000
"""Longest comment accepted (after stripping blanks)."""


@dataclass(frozen=True)
class FeedbackQuestion:
    """One change the form asks about, on a worded scale from -2 to +2."""

    key: str
    """Stored id (column ``question``), e.g. ``speed``."""
    label: str
    """The control's label on the form and the row name of table 7."""
    words: tuple[str, str, str, str, str]
    """The scale's words for -2, -1, 0, +1, +2 (0 is always "Same")."""
    pose_effect: str
    """What +1 asks of the pose, in the pose's own terms (for applying the feedback)."""

    def __post_init__(self) -> None:
        if len(self.words) != 5 or self.words[2] != "Same" or len(set(self.words)) != 5:
            raise ValueError(f"question {self.key!r}: give 5 distinct words, 'Same' in the middle")

    def word(self, value: int) -> str:
        """The word of a value -2..2."""
        return self.words[check_value(self.key, value) + 2]

    def value_of(self, word: str) -> int:
        """The value -2..2 of one of the scale's words (ValueError otherwise)."""
        if not isinstance(word, str) or word not in self.words:
            raise ValueError(f"{self.key}: {word!r} is not on the scale; choose one of "
                             f"{', '.join(self.words)}")
        return self.words.index(word) - 2


_FEET_X = ("Much further back", "Further back", "Same", "Further forward",
           "Much further forward")
_FEET_Y = ("Much further in", "Further in", "Same", "Further out", "Much further out")
_ELBOWS = ("Much closer together", "Closer together", "Same", "Farther apart",
           "Much farther apart")
_HEIGHT = ("Much lower", "Lower", "Same", "Higher", "Much higher")

FEEDBACK_QUESTIONS: tuple[FeedbackQuestion, ...] = (
    FeedbackQuestion("speed", "Speed",
                     ("Much slower", "Slower", "Same", "Faster", "Much faster"),
                     "speed_factor up"),
    FeedbackQuestion("step_height", "Step height", _HEIGHT,
                     "front_left/hind_left.step_height_mm up"),
    FeedbackQuestion("step_length", "Step length",
                     ("Much shorter", "Shorter", "Same", "Longer", "Much longer"),
                     "step_length_mm up"),
    FeedbackQuestion("front_elbows", "Front elbows", _ELBOWS,
                     "front knees farther from the body (front_left.elbow_rad)"),
    FeedbackQuestion("rear_elbows", "Rear elbows", _ELBOWS,
                     "hind knees farther from the body (hind_left.elbow_rad)"),
    FeedbackQuestion("front_feet_x", "Front feet forward/back", _FEET_X,
                     "front_left.foot_position_mm x up"),
    FeedbackQuestion("front_feet_y", "Front feet in/out", _FEET_Y,
                     "front_left.foot_position_mm y up (outward)"),
    FeedbackQuestion("rear_feet_x", "Rear feet forward/back", _FEET_X,
                     "hind_left.foot_position_mm x up"),
    FeedbackQuestion("rear_feet_y", "Rear feet in/out", _FEET_Y,
                     "hind_left.foot_position_mm y up (outward)"),
    FeedbackQuestion("body_height", "Body height", _HEIGHT,
                     "all feet' foot_position_mm z down (the body rises)"),
    FeedbackQuestion("body_orientation", "Body orientation",
                     ("Tilt much more backward", "Tilt backward", "Same", "Tilt forward",
                      "Tilt much more forward"),
                     "pitch nose down: front feet' z up or hind feet' z down"),
)
"""The questions of figure 22 in its order; the feet's forward/back and in/out are asked
separately. Positive values are more: faster, higher, longer, apart, forward, out, tilted
forward."""

QUESTIONS_BY_KEY: dict[str, FeedbackQuestion] = {q.key: q for q in FEEDBACK_QUESTIONS}
"""The questions by ``key``."""

TOLD_WORDS: dict[str, str] = {"Neutral": "neutral", "Happy": "happy", "Sad": "sad",
                              "Angry": "angry", "Fear": "scared"}
"""How the form names each emotion to the subject."""

FEEDBACK_CONSENT_TEXT = """**Robot emotions: your suggestions**

A robot will walk several times. Each time we tell you which emotion it is trying to show;
watch it, then tell us how it could show that emotion better (faster or slower, higher steps,
feet further out, ...). Leave **Same** wherever you would change nothing.

Only your age and gender are recorded, with your answers; nothing identifies you. You may stop
at any time. By pressing **I agree** you confirm that you are over 18, have unimpaired (or
corrected) vision, and agree that your answers are used for research."""
"""The short cover text shown before the feedback study."""

FEEDBACK_SCHEMA_SQL = f"""\
-- One row per question of each submitted feedback form, plus one 'comment' row per form.
CREATE TABLE IF NOT EXISTS feedback (
    id           INTEGER PRIMARY KEY AUTOINCREMENT,
    subject      TEXT    NOT NULL,  -- anonymous subject id (table sessions)
    position     INTEGER NOT NULL,  -- 1-based order in which the subject saw the stimulus
    stimulus     TEXT    NOT NULL,  -- stimulus id (never shown to the subject)
    told_emotion TEXT    NOT NULL,  -- the emotion the subject was told: Happy, Sad, ...
    question     TEXT    NOT NULL,  -- a question key, or '{COMMENT_KEY}'
    value        INTEGER CHECK (value BETWEEN -2 AND 2),  -- -2..2; NULL on the comment row
    label        TEXT,              -- the word of the value, as shown
    comment      TEXT,              -- the free text (comment row only; '' when none)
    pose_hash    TEXT,              -- content hash of the pose shown
    answered_at  TEXT    NOT NULL,  -- ISO 8601 UTC time of the submit
    UNIQUE (subject, stimulus, question),
    CHECK ((question = '{COMMENT_KEY}' AND value IS NULL AND label IS NULL
            AND comment IS NOT NULL)
        OR (question <> '{COMMENT_KEY}' AND value IS NOT NULL AND label IS NOT NULL
            AND comment IS NULL))
);
"""
"""CREATE TABLE of the feedback answers."""


@dataclass(frozen=True)
class FeedbackAnswer:
    """One validated answer of a form."""

    question: str
    """Question key."""
    value: int
    """-2..2."""
    label: str
    """The word of ``value`` on the question's scale."""


def check_value(question: str, value: object) -> int:
    """``value`` if it is a whole number -2..2 (not a bool or float), else ValueError."""
    if isinstance(value, bool) or not isinstance(value, int) or not -2 <= value <= 2:
        raise ValueError(f"{question}: value must be a whole number from -2 to 2, "
                         f"got {value!r}")
    return value


def check_comment(comment: object) -> str:
    """The comment stripped of surrounding blanks; ValueError if not text or too long."""
    if not isinstance(comment, str):
        raise ValueError(f"{COMMENT_KEY}: must be text, got {type(comment).__name__}; "
                         "send '' for no comment")
    text = comment.strip()
    if len(text) > COMMENT_MAX_CHARS:
        raise ValueError(f"{COMMENT_KEY}: {len(text)} characters; shorten it to at most "
                         f"{COMMENT_MAX_CHARS}")
    return text


def answer_from_word(question: str, word: str) -> FeedbackAnswer:
    """The answer for a word chosen on the form (ValueError if not on the scale)."""
    q = _question(question)
    value = q.value_of(word)
    return FeedbackAnswer(q.key, value, word)


def validate_form(answers: Mapping[str, tuple[int, str]],
                  comment: object) -> tuple[tuple[FeedbackAnswer, ...], str]:
    """Check one form, ``{question: (value, label)}`` with every question answered, and its
    comment; returns the answers in question order and the stripped comment."""
    if not isinstance(answers, Mapping):
        raise ValueError("answers must map each question key to (value, label)")
    unknown = [k for k in answers if k not in QUESTIONS_BY_KEY]
    if unknown:
        raise ValueError(f"unknown question(s) {', '.join(map(repr, unknown))}; the questions "
                         f"are {', '.join(QUESTIONS_BY_KEY)}")
    missing = [k for k in QUESTIONS_BY_KEY if k not in answers]
    if missing:
        raise ValueError(f"no answer for {', '.join(missing)}; answer every question "
                         "(0 / 'Same' for no change)")
    out = []
    for q in FEEDBACK_QUESTIONS:
        pair = answers[q.key]
        if not (isinstance(pair, tuple | list) and len(pair) == 2):
            raise ValueError(f"{q.key}: give (value, label), got {pair!r}")
        value, label = pair
        value = check_value(q.key, value)
        if label != q.words[value + 2]:
            raise ValueError(f"{q.key}: label {label!r} does not match value {value}; "
                             f"value {value} is {q.words[value + 2]!r}")
        out.append(FeedbackAnswer(q.key, value, label))
    return tuple(out), check_comment(comment)


def _question(key: str) -> FeedbackQuestion:
    try:
        return QUESTIONS_BY_KEY[key]
    except (KeyError, TypeError):
        raise ValueError(f"unknown question {key!r}; the questions are "
                         f"{', '.join(QUESTIONS_BY_KEY)}") from None


def _text(name: str, value: object) -> str:
    if not isinstance(value, str) or not value.strip():
        raise ValueError(f"{name} must be non-empty text, got {value!r}")
    return value


class FeedbackStore:
    """The ``feedback`` table of a study database at ``path`` (created if missing).

    Every form is committed (synchronous=FULL) before :meth:`record_form` returns. One
    short-lived connection per call: safe from any thread.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        with self._connect() as db:
            db.executescript(FEEDBACK_SCHEMA_SQL)

    def _connect(self) -> sqlite3.Connection:
        db = sqlite3.connect(self.path, timeout=10.0)
        db.execute("PRAGMA synchronous=FULL")
        return db

    def record_form(self, subject: str, position: int, stimulus: str, told_emotion: str,
                    pose_hash: str | None, answers: Mapping[str, tuple[int, str]],
                    comment: str) -> tuple[FeedbackAnswer, ...]:
        """Validate one submitted form and write it in one transaction (all rows or none);
        ValueError names the bad field, or says the stimulus was already answered."""
        _text("subject", subject)
        _text("stimulus", stimulus)
        if told_emotion not in EMOTIONS:
            raise ValueError(f"told_emotion must be one of {', '.join(EMOTIONS)}, "
                             f"got {told_emotion!r}")
        if isinstance(position, bool) or not isinstance(position, int) or position < 1:
            raise ValueError(f"position must be a whole number >= 1, got {position!r}")
        if pose_hash is not None and not isinstance(pose_hash, str):
            raise ValueError(f"pose_hash must be text or None, got {pose_hash!r}")
        checked, text = validate_form(answers, comment)
        now = _now()
        rows = [(subject, position, stimulus, told_emotion, a.question, a.value, a.label,
                 None, pose_hash, now) for a in checked]
        rows.append((subject, position, stimulus, told_emotion, COMMENT_KEY, None, None, text,
                     pose_hash, now))
        with self._lock:
            db = self._connect()
            try:
                with db:  # one transaction: commit all rows, or roll back
                    db.executemany(
                        "INSERT INTO feedback (subject, position, stimulus, told_emotion, "
                        "question, value, label, comment, pose_hash, answered_at) "
                        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", rows)
            except sqlite3.IntegrityError:
                raise ValueError(f"subject {subject} already gave feedback on stimulus "
                                 f"{stimulus!r}") from None
            finally:
                db.close()
        return checked

    def count_rows(self, subject: str | None = None) -> int:
        """Rows on disk (of one subject, or all): one per question plus one per form."""
        with self._connect() as db:
            if subject is None:
                return db.execute("SELECT COUNT(*) FROM feedback").fetchone()[0]
            return db.execute("SELECT COUNT(*) FROM feedback WHERE subject = ?",
                              (subject,)).fetchone()[0]

    def count_forms(self, subject: str | None = None) -> int:
        """Forms on disk (of one subject, or all)."""
        with self._connect() as db:
            sql = "SELECT COUNT(*) FROM feedback WHERE question = ?"
            if subject is None:
                return db.execute(sql, (COMMENT_KEY,)).fetchone()[0]
            return db.execute(sql + " AND subject = ?", (COMMENT_KEY, subject)).fetchone()[0]
