"""The feedback study's summary, table 7 of the thesis made quantitative: per question and told
emotion, the mean rating (-2..2) and the word of the scale nearest to it. UI-free."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from app.analysis.data import EMOTIONS, AnalysisInputError, read_only_database
from app.study.feedback import COMMENT_KEY, FEEDBACK_QUESTIONS, QUESTIONS_BY_KEY

FEEDBACK_COLUMNS: tuple[str, ...] = ("subject", "position", "stimulus", "told_emotion",
                                     "question", "value", "label", "comment", "pose_hash",
                                     "answered_at")
"""Columns of :func:`load_feedback`'s frame (the ``feedback`` table without ``id``)."""


def load_feedback(db: str | Path) -> pd.DataFrame:
    """Every feedback row of a study database, checked: known questions and emotions, values
    -2..2 whose label is the scale's word. Comment rows have ``value`` NaN."""
    path = Path(db)
    if not path.is_file():
        raise AnalysisInputError(f"{path} is not a file; give the feedback study's database")
    with read_only_database(path) as (con, tables):
        if "feedback" not in tables:
            raise AnalysisInputError(f"{path} has no table 'feedback'; is it the feedback "
                                     "study's database (emogait feedback-study --db)?")
        frame = pd.read_sql_query(
            f"SELECT {', '.join(FEEDBACK_COLUMNS)} FROM feedback ORDER BY subject, position, id",
            con)
    _check(frame, path)
    return frame


def _check(frame: pd.DataFrame, path: Path) -> None:
    unknown = set(frame["question"]) - set(QUESTIONS_BY_KEY) - {COMMENT_KEY}
    if unknown:
        raise AnalysisInputError(f"{path}: unknown question(s) {sorted(unknown)}")
    emotions = set(frame["told_emotion"]) - set(EMOTIONS)
    if emotions:
        raise AnalysisInputError(f"{path}: unknown told emotion(s) {sorted(emotions)}; "
                                 f"expected {', '.join(EMOTIONS)}")
    frame["value"] = pd.to_numeric(frame["value"], errors="coerce").astype(float)
    rated = frame[frame["question"] != COMMENT_KEY]
    words = [QUESTIONS_BY_KEY[q].words for q in rated["question"]]
    for row, scale in zip(rated.itertuples(index=False), words, strict=True):
        value = row.value
        if (math.isnan(value) or value != int(value) or not -2 <= value <= 2
                or row.label != scale[int(value) + 2]):
            raise AnalysisInputError(f"{path}: {row.question} of subject {row.subject} on "
                                     f"{row.stimulus!r} is {value!r} / {row.label!r}, not a "
                                     "value -2..2 with its word")


def _nearest_word(question: str, mean: float) -> str | None:
    """The scale's word nearest to a mean; a tie (x.5) goes toward Same."""
    if mean is None or math.isnan(mean):
        return None
    value = math.copysign(math.ceil(abs(mean) - 0.5), mean)
    return QUESTIONS_BY_KEY[question].words[int(value) + 2]


def _mean_n(frame: pd.DataFrame) -> tuple[pd.DataFrame, pd.DataFrame]:
    rated = frame[frame["question"] != COMMENT_KEY].copy()
    rated["value"] = rated["value"].astype(float)
    emotions = pd.Index([e for e in EMOTIONS if e in set(frame["told_emotion"])],
                        name="told_emotion", dtype=object)
    index = pd.Index([q.key for q in FEEDBACK_QUESTIONS], name="question")
    grouped = rated.groupby(["question", "told_emotion"])["value"]
    mean = grouped.mean().unstack("told_emotion").reindex(index=index, columns=emotions)
    n = (grouped.count().unstack("told_emotion").reindex(index=index, columns=emotions)
         .fillna(0).astype("int64"))
    return mean.astype(float), n


def feedback_stats(frame: pd.DataFrame) -> pd.DataFrame:
    """Mean rating and number of answers: rows the questions (in form order), columns a
    MultiIndex (``mean`` | ``n``, told emotion in table order): ``stats["mean"]``,
    ``stats["n"]`` (no columns at all while there is no feedback)."""
    mean, n = _mean_n(frame)
    return pd.concat({"mean": mean, "n": n}, axis=1, names=["stat", "told_emotion"])


def feedback_table(frame: pd.DataFrame) -> pd.DataFrame:
    """Table 7's layout: rows the questions (keys, in form order), columns the told emotions,
    cells the word of the scale nearest the mean rating (None where nobody answered)."""
    mean, _ = _mean_n(frame)
    table = pd.DataFrame(
        {e: [_nearest_word(q, mean.at[q, e]) for q in mean.index] for e in mean.columns},
        index=mean.index, columns=mean.columns, dtype=object)
    return table


def feedback_comments(frame: pd.DataFrame) -> pd.DataFrame:
    """The non-empty comments: told emotion, subject, stimulus, comment."""
    rows = frame[(frame["question"] == COMMENT_KEY) & (frame["comment"].fillna("") != "")]
    order = {e: i for i, e in enumerate(EMOTIONS)}
    out = rows[["told_emotion", "subject", "stimulus", "comment"]].copy()
    out["_order"] = out["told_emotion"].map(order)
    return (out.sort_values(["_order", "subject"], kind="stable").drop(columns="_order")
            .reset_index(drop=True))


def feedback_to_dict(frame: pd.DataFrame) -> dict:
    """``{"table": {question: {emotion: word}}, "mean": {...}, "n": {...}}`` (NaN -> None)."""
    mean, n = _mean_n(frame)
    table = feedback_table(frame)

    def nested(df: pd.DataFrame, cast) -> dict:
        return {q: {e: (None if pd.isna(df.at[q, e]) else cast(df.at[q, e]))
                    for e in df.columns} for q in df.index}

    return {"table": nested(table, str), "mean": nested(mean, float), "n": nested(n, int)}
