"""Loading and validating study responses from a CSV file or a study SQLite database.

This module is the one place that knows the response layout; the study app should create its
database with :data:`RESPONSES_SCHEMA_SQL` so that :func:`load_responses` can read it back.
"""

from __future__ import annotations

import sqlite3
from collections.abc import Iterable
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

EMOTIONS: tuple[str, ...] = ("Neutral", "Happy", "Sad", "Angry", "Fear")
"""The five answers of the thesis's form, in its table order (the thesis's "Anger" is Angry)."""

SYNONYMS: dict[str, str] = {
    "neutral": "Neutral",
    "happy": "Happy",
    "happiness": "Happy",
    "sad": "Sad",
    "sadness": "Sad",
    "angry": "Angry",
    "anger": "Angry",
    "fear": "Fear",
    "fearful": "Fear",
    "afraid": "Fear",
    "scared": "Fear",
}
"""Accepted spellings (compared case-insensitively, surrounding blanks ignored) -> emotion."""

REQUIRED_COLUMNS: tuple[str, ...] = ("subject", "block", "position", "stimulus", "response")
"""Columns every response source must have; any further columns are kept."""

RESPONSES_SCHEMA_SQL: str = """\
-- One row per stimulus the study shows: which emotion the gait was designed to express.
CREATE TABLE IF NOT EXISTS stimuli (
    stimulus  TEXT PRIMARY KEY,  -- stimulus id shown to subjects, e.g. 'happy'
    intended  TEXT NOT NULL,     -- designed emotion: Neutral, Happy, Sad, Angry or Fear
    pose_hash TEXT               -- hash of the pose / gait parameters behind the stimulus
);

-- One row per answer a subject gave.
CREATE TABLE IF NOT EXISTS responses (
    id          INTEGER PRIMARY KEY AUTOINCREMENT,
    subject     TEXT    NOT NULL,  -- anonymous subject id
    block       INTEGER NOT NULL,  -- 1-based block (the thesis: 3 blocks of all 5 gaits)
    position    INTEGER NOT NULL,  -- 1-based order of the stimulus inside its block
    stimulus    TEXT    NOT NULL,  -- stimulus id (see table stimuli)
    response    TEXT    NOT NULL,  -- the emotion the subject marked
    intended    TEXT,              -- designed emotion; NULL -> taken from table stimuli
    pose_hash   TEXT,              -- hash of the pose actually shown
    answered_at TEXT,              -- ISO 8601 UTC time of the answer
    UNIQUE (subject, block, position)
);
"""
"""CREATE TABLE statements of a study database (tables ``stimuli`` and ``responses``)."""

_SQLITE_MAGIC = b"SQLite format 3\x00"


class AnalysisInputError(ValueError):
    """Bad study input: the message names the problem and how to fix it."""


@dataclass(frozen=True)
class ResponseSummary:
    """Size of a validated response table."""

    responses: int
    """Number of answers."""
    subjects: int
    """Number of distinct subjects."""
    blocks: tuple[int, ...]
    """Block numbers present, ascending."""
    stimuli: tuple[str, ...]
    """Stimulus ids present, sorted."""


def normalize_emotion(value: object) -> str | None:
    """The canonical emotion for an answer (case and synonyms ignored), None if unknown."""
    if value is None or (isinstance(value, float) and np.isnan(value)):
        return None
    return SYNONYMS.get(str(value).strip().casefold())


def _normalize_column(values: pd.Series, what: str) -> pd.Series:
    mapped = values.map(normalize_emotion)
    bad = values[mapped.isna()]
    if len(bad):
        counts = bad.astype(str).value_counts()
        shown = ", ".join(f"{name!r} ({n}x)" for name, n in counts.head(10).items())
        more = f" and {len(counts) - 10} more" if len(counts) > 10 else ""
        raise AnalysisInputError(
            f"unknown {what} {shown}{more}; use one of {', '.join(EMOTIONS)} "
            f"(accepted synonyms: {', '.join(sorted(SYNONYMS))})"
        )
    return mapped.astype(str)


def _integer_column(values: pd.Series, name: str) -> pd.Series:
    numbers = pd.to_numeric(values, errors="coerce")
    bad = values[numbers.isna() | (numbers != np.round(numbers))]
    if len(bad):
        shown = ", ".join(repr(v) for v in bad.astype(str).unique()[:5])
        raise AnalysisInputError(f"column {name!r} must hold whole numbers, found {shown}")
    return numbers.astype("int64")


def validate_responses(
    frame: pd.DataFrame, intended_by_stimulus: dict[str, str] | None = None
) -> pd.DataFrame:
    """Check and normalise a response table; returns a new frame sorted by subject/block/position.

    The result has the required columns (``subject`` and ``stimulus`` as text, ``block`` and
    ``position`` as integers), ``response`` and ``intended`` as canonical emotions, a boolean
    ``correct`` and every further input column unchanged. The intended emotion comes from a
    non-empty ``intended`` column, else ``intended_by_stimulus``, else the emotion whose name
    equals the stimulus's (case and synonyms ignored).
    """
    if not isinstance(frame, pd.DataFrame):
        raise AnalysisInputError(f"expected a pandas DataFrame of responses, got {type(frame)}")
    frame = frame.rename(columns={c: str(c).strip() for c in frame.columns})
    missing = [c for c in REQUIRED_COLUMNS if c not in frame.columns]
    if missing:
        raise AnalysisInputError(
            f"missing column(s) {', '.join(missing)}; a response table needs the columns "
            f"{', '.join(REQUIRED_COLUMNS)} (optional: intended)"
        )
    if frame.empty:
        raise AnalysisInputError("no responses: the table has a header but no rows")
    out = frame.copy()
    for name in REQUIRED_COLUMNS:
        blank = out[name].isna() | (out[name].astype(str).str.strip() == "")
        if blank.any():
            rows = ", ".join(str(i) for i in out.index[blank][:5])
            raise AnalysisInputError(
                f"empty {name!r} in {int(blank.sum())} row(s) (first: {rows}); fill or drop them"
            )
    out["subject"] = out["subject"].astype(str).str.strip()
    out["stimulus"] = out["stimulus"].astype(str).str.strip()
    out["block"] = _integer_column(out["block"], "block")
    out["position"] = _integer_column(out["position"], "position")
    out["response"] = _normalize_column(out["response"], "answer(s)")

    intended = pd.Series([None] * len(out), index=out.index, dtype=object)
    if "intended" in out.columns:
        given = out["intended"].notna() & (out["intended"].astype(str).str.strip() != "")
        intended[given] = _normalize_column(out.loc[given, "intended"], "intended emotion(s)")
    lookup = {str(k).strip(): v for k, v in (intended_by_stimulus or {}).items()}
    todo = intended.isna()
    if todo.any() and lookup:
        from_table = out.loc[todo, "stimulus"].map(lookup)
        known = from_table.notna()
        intended[from_table.index[known]] = _normalize_column(
            from_table[known], "intended emotion(s) in the stimuli table"
        )
    todo = intended.isna()
    if todo.any():
        intended[todo] = out.loc[todo, "stimulus"].map(normalize_emotion)
    todo = intended.isna()
    if todo.any():
        names = ", ".join(repr(s) for s in sorted(out.loc[todo, "stimulus"].unique())[:10])
        raise AnalysisInputError(
            f"no intended emotion for stimulus {names}; add an 'intended' column (or a stimuli "
            f"table) or name stimuli after the emotion ({', '.join(EMOTIONS)})"
        )
    out["intended"] = intended.astype(str)
    out["correct"] = out["response"] == out["intended"]

    duplicated = out.duplicated(["subject", "block", "position"], keep=False)
    if duplicated.any():
        first = out.loc[duplicated, ["subject", "block", "position"]].iloc[0].tolist()
        raise AnalysisInputError(
            f"{int(duplicated.sum())} rows share a (subject, block, position), first {first}; "
            "each subject answers each position of a block once - drop the duplicates"
        )
    order = ["subject", "block", "position", "stimulus", "response", "intended", "correct"]
    out = out[order + [c for c in out.columns if c not in order]]
    return out.sort_values(["subject", "block", "position"], kind="stable").reset_index(drop=True)


def summarize_responses(responses: pd.DataFrame) -> ResponseSummary:
    """Counts of answers, subjects, blocks and stimuli in a validated response table."""
    return ResponseSummary(
        responses=len(responses),
        subjects=int(responses["subject"].nunique()),
        blocks=tuple(int(b) for b in sorted(responses["block"].unique())),
        stimuli=tuple(sorted(str(s) for s in responses["stimulus"].unique())),
    )


@contextmanager
def read_only_database(path: Path, what: str = ""):
    """An SQLite file opened read-only, with the set of its table names; sqlite errors
    become AnalysisInputError naming ``what`` and the file."""
    try:
        con = sqlite3.connect(f"{path.resolve().as_uri()}?mode=ro", uri=True)
    except sqlite3.Error as exc:
        raise AnalysisInputError(f"cannot open {what}{path}: {exc}") from exc
    try:
        tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        yield con, tables
    except sqlite3.Error as exc:
        raise AnalysisInputError(f"cannot read {what}{path}: {exc}") from exc
    finally:
        con.close()


def _read_sqlite(path: Path) -> pd.DataFrame:
    with read_only_database(path, "study database ") as (con, tables):
        if "responses" not in tables:
            raise AnalysisInputError(
                f"study database {path} has no table 'responses' (tables: "
                f"{', '.join(sorted(tables)) or 'none'}); create it with RESPONSES_SCHEMA_SQL"
            )
        frame = pd.read_sql_query("SELECT * FROM responses", con)
        lookup: dict[str, str] = {}
        if "stimuli" in tables:
            cols = {r[1] for r in con.execute("PRAGMA table_info(stimuli)")}
            if {"stimulus", "intended"} <= cols:
                rows = con.execute("SELECT stimulus, intended FROM stimuli").fetchall()
                lookup = {str(s): i for s, i in rows if s is not None and i is not None}
    frame = frame.drop(columns=["id"], errors="ignore")
    if "intended" in frame.columns and frame["intended"].isna().all():
        frame = frame.drop(columns=["intended"])
    return validate_responses(frame, lookup)


def _read_csv(path: Path) -> pd.DataFrame:
    try:
        frame = pd.read_csv(
            path, dtype=str, keep_default_na=False, na_values=[""], encoding="utf-8-sig"
        )
    except pd.errors.EmptyDataError as exc:
        raise AnalysisInputError(
            f"{path} is empty; expected a CSV with the header {','.join(REQUIRED_COLUMNS)}"
        ) from exc
    except (pd.errors.ParserError, UnicodeDecodeError) as exc:
        raise AnalysisInputError(
            f"cannot parse {path} as CSV ({str(exc).strip()}); "
            "give a UTF-8 CSV or a study SQLite database"
        ) from exc
    return validate_responses(frame)


def load_responses(source: str | Path | pd.DataFrame) -> pd.DataFrame:
    """Read and validate responses from a study SQLite database, a CSV file or a DataFrame.

    A database (recognised by its SQLite header) must hold a ``responses`` table laid out as in
    :data:`RESPONSES_SCHEMA_SQL`; an optional ``stimuli`` table supplies the intended emotion of
    rows whose ``intended`` is NULL. See :func:`validate_responses` for the result.
    """
    if isinstance(source, pd.DataFrame):
        return validate_responses(source)
    path = Path(source)
    if not path.exists():
        raise AnalysisInputError(f"{path} does not exist; give a study database or a CSV file")
    if path.is_dir():
        raise AnalysisInputError(f"{path} is a directory; give a study database or a CSV file")
    try:
        with path.open("rb") as handle:
            head = handle.read(len(_SQLITE_MAGIC))
    except OSError as exc:
        raise AnalysisInputError(f"cannot read {path}: {exc.strerror or exc}") from exc
    if head == _SQLITE_MAGIC:
        return _read_sqlite(path)
    return _read_csv(path)


def create_study_database(
    path: str | Path,
    rows: Iterable[dict] | pd.DataFrame = (),
    stimuli: dict[str, str] | None = None,
) -> Path:
    """Create a study database with :data:`RESPONSES_SCHEMA_SQL`; insert responses and stimuli."""
    path = Path(path)
    frame = rows if isinstance(rows, pd.DataFrame) else pd.DataFrame(list(rows))
    columns = [
        "subject",
        "block",
        "position",
        "stimulus",
        "response",
        "intended",
        "pose_hash",
        "answered_at",
    ]
    present = [c for c in columns if c in frame.columns]
    records = [
        tuple(None if pd.isna(v) else (v.item() if hasattr(v, "item") else v) for v in row)
        for row in frame[present].itertuples(index=False)
    ]
    con = sqlite3.connect(path)
    try:
        with con:
            con.executescript(RESPONSES_SCHEMA_SQL)
            if stimuli:
                con.executemany(
                    "INSERT INTO stimuli (stimulus, intended) VALUES (?, ?)", stimuli.items()
                )
            if records:
                con.executemany(
                    f"INSERT INTO responses ({', '.join(present)}) "
                    f"VALUES ({', '.join('?' * len(present))})",
                    records,
                )
    finally:
        con.close()
    return path
