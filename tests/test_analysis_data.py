"""Loading and validating study responses: CSV, a real SQLite study database, bad input."""

from __future__ import annotations

import sqlite3
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from app.analysis import (
    EMOTIONS,
    RESPONSES_SCHEMA_SQL,
    AnalysisInputError,
    confusion_counts,
    create_study_database,
    load_responses,
    normalize_emotion,
    validate_responses,
)

FIXTURE = Path(__file__).parent / "fixtures" / "thesis_responses.csv"
TABLE14 = [
    [13, 2, 0, 0, 0],
    [2, 11, 1, 0, 1],
    [0, 0, 5, 0, 10],
    [4, 0, 1, 9, 1],
    [1, 0, 5, 0, 9],
]
ROOT = Path(__file__).resolve().parents[1]


def _rows(**extra) -> pd.DataFrame:
    base = {
        "subject": ["a", "a", "b"],
        "block": [1, 1, 1],
        "position": [1, 2, 1],
        "stimulus": ["happy", "sad", "happy"],
        "response": ["Happy", "Fear", "sad"],
    }
    base.update(extra)
    return pd.DataFrame(base)


def test_importing_analysis_does_not_import_viser():
    code = (
        "import sys\n"
        "import app.analysis, app.cli_analysis\n"
        f"app.analysis.analyze({str(FIXTURE)!r}, draws=10)\n"
        "bad = sorted(m for m in sys.modules if m.split('.')[0] in {'viser', 'matplotlib'})\n"
        "assert not bad, bad\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT, timeout=60)


@pytest.mark.parametrize(
    ("spelling", "emotion"),
    [
        ("anger", "Angry"),
        (" ANGRY ", "Angry"),
        ("fear", "Fear"),
        ("Fearful", "Fear"),
        ("afraid", "Fear"),
        ("Scared", "Fear"),
        ("neutral", "Neutral"),
        ("HAPPY", "Happy"),
        ("sad", "Sad"),
        ("surprised", None),
        (None, None),
    ],
)
def test_normalize_emotion(spelling, emotion):
    assert normalize_emotion(spelling) == emotion


def test_csv_fixture_loads_and_intended_comes_from_the_stimulus_name():
    data = load_responses(FIXTURE)
    assert len(data) == 75
    assert set(data["intended"]) == set(EMOTIONS)
    # the thesis's "anger" stimulus maps to the answer Angry through the synonyms
    assert set(data.loc[data["stimulus"] == "anger", "intended"]) == {"Angry"}
    assert confusion_counts(data).to_numpy().tolist() == TABLE14
    assert data["block"].dtype == "int64" and data["position"].dtype == "int64"


def test_intended_column_wins_and_extra_columns_are_kept(tmp_path):
    frame = _rows(intended=["Sad", "", "Happy"], age=["31", "31", "24"])
    path = tmp_path / "r.csv"
    frame.to_csv(path, index=False)
    data = load_responses(path)
    assert data["intended"].tolist() == ["Sad", "Sad", "Happy"]  # '' falls back to the name
    assert data["correct"].tolist() == [False, False, False]
    assert data["age"].tolist() == ["31", "31", "24"]


def _thesis_rows() -> pd.DataFrame:
    return pd.read_csv(FIXTURE, dtype=str)


def test_sqlite_database_with_stimuli_table(tmp_path):
    """A real study database made with sqlite3 and the exported schema, intended via stimuli."""
    ids = {"neutral": "g1", "happy": "g2", "sad": "g3", "anger": "g4", "fear": "g5"}
    intended = {"g1": "Neutral", "g2": "Happy", "g3": "Sad", "g4": "anger", "g5": "afraid"}
    rows = _thesis_rows()
    path = tmp_path / "study.sqlite"
    con = sqlite3.connect(path)
    con.executescript(RESPONSES_SCHEMA_SQL)
    con.executemany(
        "INSERT INTO stimuli (stimulus, intended, pose_hash) VALUES (?, ?, ?)",
        [(s, e, f"hash-{s}") for s, e in intended.items()],
    )
    con.executemany(
        "INSERT INTO responses (subject, block, position, stimulus, response, pose_hash, "
        "answered_at) VALUES (?, ?, ?, ?, ?, ?, ?)",
        [
            (
                r.subject,
                int(r.block),
                int(r.position),
                ids[r.stimulus],
                r.response,
                f"hash-{ids[r.stimulus]}",
                f"2024-05-01T10:{i // 60:02d}:{i % 60:02d}Z",
            )
            for i, r in enumerate(rows.itertuples())
        ],
    )
    con.commit()
    con.close()

    data = load_responses(path)
    assert len(data) == 75
    assert confusion_counts(data).to_numpy().tolist() == TABLE14
    assert {"pose_hash", "answered_at"} <= set(data.columns)
    assert "id" not in data.columns


def test_sqlite_database_with_intended_in_responses(tmp_path):
    rows = _thesis_rows()
    rows["intended"] = rows["stimulus"]
    rows["stimulus"] = "gait-" + rows["stimulus"]  # names no longer give the emotion
    path = create_study_database(tmp_path / "study.db", rows)
    data = load_responses(path)
    assert confusion_counts(data).to_numpy().tolist() == TABLE14


def test_database_without_responses_table(tmp_path):
    path = tmp_path / "empty.sqlite"
    con = sqlite3.connect(path)
    con.execute("CREATE TABLE other (x)")
    con.commit()
    con.close()
    with pytest.raises(AnalysisInputError, match="no table 'responses'.*RESPONSES_SCHEMA_SQL"):
        load_responses(path)


def test_empty_database(tmp_path):
    path = create_study_database(tmp_path / "empty.db")
    with pytest.raises(AnalysisInputError, match="no responses"):
        load_responses(path)


def test_corrupt_database(tmp_path):
    path = tmp_path / "broken.sqlite"
    path.write_bytes(b"SQLite format 3\x00" + b"\xff" * 200)
    with pytest.raises(AnalysisInputError, match="database"):
        load_responses(path)


def test_missing_columns(tmp_path):
    path = tmp_path / "r.csv"
    _rows().drop(columns=["block", "position"]).to_csv(path, index=False)
    with pytest.raises(AnalysisInputError, match="missing column.*block, position"):
        load_responses(path)


def test_unknown_answers_are_named():
    frame = _rows(response=["Happy", "surprised", "Bored"])
    with pytest.raises(AnalysisInputError, match="'surprised'.*'Bored'|'Bored'.*'surprised'"):
        validate_responses(frame)


def test_unknown_intended_and_unnamed_stimuli():
    with pytest.raises(AnalysisInputError, match="intended emotion.*'joy'"):
        validate_responses(_rows(intended=["joy", "Sad", "Happy"]))
    with pytest.raises(AnalysisInputError, match="no intended emotion for stimulus 'gait-7'"):
        validate_responses(_rows(stimulus=["happy", "gait-7", "happy"]))


def test_empty_and_unreadable_sources(tmp_path):
    header = tmp_path / "header.csv"
    header.write_text("subject,block,position,stimulus,response\n")
    with pytest.raises(AnalysisInputError, match="no responses"):
        load_responses(header)
    blank = tmp_path / "blank.csv"
    blank.write_text("")
    with pytest.raises(AnalysisInputError, match="is empty"):
        load_responses(blank)
    binary = tmp_path / "binary.csv"
    binary.write_bytes(bytes(range(256)) * 4)
    with pytest.raises(AnalysisInputError):
        load_responses(binary)
    with pytest.raises(AnalysisInputError, match="does not exist"):
        load_responses(tmp_path / "nope.csv")
    with pytest.raises(AnalysisInputError, match="is a directory"):
        load_responses(tmp_path)


def test_bad_numbers_blanks_and_duplicates():
    with pytest.raises(AnalysisInputError, match="'block' must hold whole numbers"):
        validate_responses(_rows(block=["1", "x", "1"]))
    with pytest.raises(AnalysisInputError, match="empty 'subject'"):
        validate_responses(_rows(subject=["a", None, "b"]))
    with pytest.raises(AnalysisInputError, match="share a \\(subject, block, position\\)"):
        validate_responses(_rows(position=[1, 1, 1]))


def test_errors_are_value_errors():
    assert issubclass(AnalysisInputError, ValueError)
