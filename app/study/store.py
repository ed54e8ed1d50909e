"""The study's SQLite file: the analysis's responses layout plus the sessions.

Every answer is committed (synchronous=FULL) before the call returns, so it is on disk before
the next trial starts. One short-lived connection per call: safe from any thread.
"""

from __future__ import annotations

import sqlite3
import threading
from datetime import UTC, datetime
from pathlib import Path

from app.analysis.data import RESPONSES_SCHEMA_SQL
from app.study.protocol import ANSWERS

SESSIONS_SCHEMA_SQL = """\
CREATE TABLE IF NOT EXISTS sessions (
    subject     TEXT PRIMARY KEY,  -- random id; nothing identifies the person
    seed        INTEGER NOT NULL,  -- of the block orders
    age         INTEGER,
    gender      TEXT,
    started_at  TEXT NOT NULL,     -- ISO 8601 UTC
    finished_at TEXT
);
"""
"""The table of subjects' sessions (beside the analysis's stimuli and responses)."""

GENDERS = ("Male", "Female", "Other", "Prefer not to say")
"""The gender choices of the form."""


def now_utc() -> str:
    """The current time as ISO 8601 UTC with milliseconds (the answers' time stamps)."""
    return datetime.now(UTC).isoformat(timespec="milliseconds")


class StudyStore:
    """A study database at ``path`` (created if missing)."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        with self._connect() as db:
            db.executescript(RESPONSES_SCHEMA_SQL + SESSIONS_SCHEMA_SQL)

    def _connect(self) -> sqlite3.Connection:
        db = sqlite3.connect(self.path, timeout=10.0)
        db.execute("PRAGMA synchronous=FULL")
        return db

    def register_stimulus(self, stimulus: str, intended: str, pose_hash: str) -> None:
        """Record what a stimulus is (its intended emotion and the exact pose shown)."""
        with self._lock, self._connect() as db:
            db.execute(
                "INSERT INTO stimuli (stimulus, intended, pose_hash) VALUES (?, ?, ?) "
                "ON CONFLICT(stimulus) DO UPDATE SET intended = excluded.intended, "
                "pose_hash = excluded.pose_hash",
                (stimulus, intended, pose_hash),
            )

    def start_session(self, subject: str, seed: int, age: int | None, gender: str | None) -> None:
        """Record a new subject's session (validated: age 18-120, one of GENDERS)."""
        if age is not None and not (isinstance(age, int) and 18 <= age <= 120):
            raise ValueError("age must be a whole number from 18 to 120")
        if gender is not None and gender not in GENDERS:
            raise ValueError(f"gender must be one of {GENDERS}")
        with self._lock, self._connect() as db:
            db.execute(
                "INSERT INTO sessions (subject, seed, age, gender, started_at) "
                "VALUES (?, ?, ?, ?, ?)",
                (subject, seed, age, gender, now_utc()),
            )

    def record_answer(self, subject: str, block: int, position: int, stimulus: str,
                      response: str, intended: str, pose_hash: str) -> None:
        """Write one answer and commit it; raises ValueError for an answer not on the form
        or a trial already answered."""
        if response not in ANSWERS:
            raise ValueError(f"answer must be one of {ANSWERS}, got {response!r}")
        with self._lock, self._connect() as db:
            try:
                db.execute(
                    "INSERT INTO responses (subject, block, position, stimulus, response, "
                    "intended, pose_hash, answered_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                    (subject, block, position, stimulus, response, intended, pose_hash, now_utc()),
                )
            except sqlite3.IntegrityError:
                raise ValueError(
                    f"subject {subject} already answered block {block} position {position}"
                ) from None

    def finish_session(self, subject: str) -> None:
        """Mark a session complete."""
        with self._lock, self._connect() as db:
            db.execute("UPDATE sessions SET finished_at = ? WHERE subject = ?",
                       (now_utc(), subject))

    def count_answers(self, subject: str | None = None) -> int:
        """Answers on disk (of one subject, or all)."""
        with self._connect() as db:
            if subject is None:
                return db.execute("SELECT COUNT(*) FROM responses").fetchone()[0]
            return db.execute("SELECT COUNT(*) FROM responses WHERE subject = ?",
                              (subject,)).fetchone()[0]
