"""The feedback study (the thesis's external pilot study, quantitative): the questions, the
server-side validation, table 7, the command line, and a whole subject session driven by a real
headless Chromium against the real server and SQLite file."""

import argparse
import json
import re
import sqlite3
import time

import pandas as pd
import pytest

from app.analysis.feedback import (
    feedback_comments,
    feedback_stats,
    feedback_table,
    feedback_to_dict,
    load_feedback,
)
from app.study.feedback import (
    COMMENT_KEY,
    COMMENT_MAX_CHARS,
    FEEDBACK_QUESTIONS,
    QUESTIONS_BY_KEY,
    TOLD_WORDS,
    FeedbackStore,
    answer_from_word,
    validate_form,
)
from tests.test_architecture import modules_loaded_by

N_ROWS = len(FEEDBACK_QUESTIONS) + 1  # a row per question and the comment row


def same_form(**changes: int) -> dict:
    """A form answering Same everywhere except ``changes`` (question -> value)."""
    return {q.key: (changes.get(q.key, 0), q.words[changes.get(q.key, 0) + 2])
            for q in FEEDBACK_QUESTIONS}


# ---- the questions and the validation -------------------------------------------------------

def test_the_questions_follow_figure_22_on_worded_scales():
    assert [q.key for q in FEEDBACK_QUESTIONS] == [
        "speed", "step_height", "step_length", "front_elbows", "rear_elbows", "front_feet_x",
        "front_feet_y", "rear_feet_x", "rear_feet_y", "body_height", "body_orientation"]
    assert len({q.label for q in FEEDBACK_QUESTIONS}) == len(FEEDBACK_QUESTIONS)
    q = QUESTIONS_BY_KEY
    assert q["speed"].words == ("Much slower", "Slower", "Same", "Faster", "Much faster")
    assert q["front_elbows"].words[0] == "Much closer together"
    assert q["rear_feet_y"].words[-1] == "Much further out"
    assert q["body_orientation"].words[1] == "Tilt backward"
    for question in FEEDBACK_QUESTIONS:
        assert question.words[2] == "Same"
        for v in range(-2, 3):
            assert question.value_of(question.word(v)) == v
    assert answer_from_word("step_height", "Much higher").value == 2
    assert TOLD_WORDS["Fear"] == "scared"


@pytest.mark.parametrize("answers, comment, match", [
    ({**same_form(), "wag": (1, "More")}, "", r"unknown question.*'wag'"),
    ({k: v for k, v in same_form().items() if k != "speed"}, "", r"no answer for speed"),
    ({**same_form(), "speed": (3, "Much faster")}, "", r"speed: value must be a whole number"),
    ({**same_form(), "speed": (1.0, "Faster")}, "", r"speed: value must be a whole number"),
    ({**same_form(), "speed": (True, "Faster")}, "", r"speed: value must be a whole number"),
    ({**same_form(), "speed": ("1", "Faster")}, "", r"speed: value must be a whole number"),
    ({**same_form(), "speed": (1, "Slower")}, "", r"speed: label 'Slower' does not match"),
    ({**same_form(), "speed": 1}, "", r"speed: give \(value, label\)"),
    (same_form(), "x" * (COMMENT_MAX_CHARS + 1), r"comment: 2001 characters; shorten"),
    (same_form(), None, r"comment: must be text"),
])
def test_a_bad_form_names_the_field_and_writes_nothing(tmp_path, answers, comment, match):
    with pytest.raises(ValueError, match=match):
        validate_form(answers, comment)
    store = FeedbackStore(tmp_path / "f.sqlite")
    with pytest.raises(ValueError, match=match):
        store.record_form("s1", 1, "happy", "Happy", "h", answers, comment)
    assert store.count_rows() == 0


def test_a_form_is_one_committed_transaction(tmp_path):
    db = tmp_path / "f.sqlite"
    store = FeedbackStore(db)
    pad = "  " + "y" * COMMENT_MAX_CHARS + "\n"  # stripped first: exactly the limit
    store.record_form("s1", 1, "happy", "Happy", "h" * 64, same_form(speed=2), pad)
    with sqlite3.connect(db) as other:  # another connection sees it: it is on disk
        rows = dict(other.execute("SELECT question, value FROM feedback").fetchall())
        comment = other.execute("SELECT comment FROM feedback WHERE question = ?",
                                (COMMENT_KEY,)).fetchone()[0]
    assert rows["speed"] == 2 and rows["step_height"] == 0 and rows[COMMENT_KEY] is None
    assert comment == "y" * COMMENT_MAX_CHARS
    assert store.count_rows("s1") == N_ROWS and store.count_forms("s1") == 1
    with pytest.raises(ValueError, match="already gave feedback"):
        store.record_form("s1", 2, "happy", "Happy", "h", same_form(), "")
    # a clash on the 9th row rolls back the 8 before it
    with sqlite3.connect(db) as other:
        other.execute("INSERT INTO feedback (subject, position, stimulus, told_emotion, "
                      "question, value, label, pose_hash, answered_at) VALUES "
                      "('s1', 2, 'sad', 'Sad', 'rear_feet_y', 0, 'Same', 'h', 'now')")
    with pytest.raises(ValueError, match="already gave feedback on stimulus 'sad'"):
        store.record_form("s1", 2, "sad", "Sad", "h", same_form(speed=-1), "")
    assert store.count_rows("s1") == N_ROWS + 1
    with pytest.raises(ValueError, match="told_emotion"):
        store.record_form("s1", 3, "angry", "Furious", "h", same_form(), "")
    with pytest.raises(ValueError, match="position"):
        store.record_form("s1", 0, "angry", "Angry", "h", same_form(), "")
    # the schema itself refuses values off the scale
    with sqlite3.connect(db) as other, pytest.raises(sqlite3.IntegrityError):
        other.execute("INSERT INTO feedback (subject, position, stimulus, told_emotion, "
                      "question, value, label, answered_at) VALUES "
                      "('s2', 1, 'sad', 'Sad', 'speed', 3, 'x', 'now')")


# ---- table 7 --------------------------------------------------------------------------------

def fill(store, forms):
    """forms: (subject, stimulus, emotion, {question: value}, comment)."""
    for pos, (subject, stimulus, emotion, changes, comment) in enumerate(forms, start=1):
        store.record_form(subject, pos, stimulus, emotion, "h", same_form(**changes), comment)


def test_table_7_is_the_nearest_word_of_the_mean(tmp_path):
    db = tmp_path / "f.sqlite"
    fill(FeedbackStore(db), [
        ("a", "happy", "Happy", {"speed": 2, "step_length": 1}, " wag "),
        ("b", "happy", "Happy", {"speed": 1, "step_length": 0}, ""),
        ("c", "happy", "Happy", {"speed": 1, "step_length": 0}, ""),
        ("a", "sad", "Sad", {"speed": -2, "front_elbows": -1}, ""),
        ("b", "sad", "Sad", {"speed": -1, "front_elbows": 0}, "slower still"),
        ("a", "fearful", "Fear", {"body_orientation": 1}, ""),
    ])
    frame = load_feedback(db)
    table = feedback_table(frame)
    assert list(table.columns) == ["Happy", "Sad", "Fear"]  # table order, only those shown
    assert list(table.index) == [q.key for q in FEEDBACK_QUESTIONS]
    assert table.at["speed", "Happy"] == "Faster"  # 4/3
    assert table.at["step_length", "Happy"] == "Same"  # 1/3
    assert table.at["speed", "Sad"] == "Slower"  # -1.5: a tie goes toward Same
    assert table.at["front_elbows", "Sad"] == "Same"  # -0.5
    assert table.at["body_orientation", "Fear"] == "Tilt forward"
    assert table.at["rear_elbows", "Happy"] == "Same"
    stats = feedback_stats(frame)
    assert stats["mean"].at["speed", "Happy"] == pytest.approx(4 / 3)
    assert stats["n"].at["speed", "Happy"] == 3 and stats["n"].at["speed", "Fear"] == 1
    as_dict = feedback_to_dict(frame)
    assert set(as_dict) == {"table", "mean", "n"}
    assert as_dict["table"]["speed"] == {"Happy": "Faster", "Sad": "Slower", "Fear": "Same"}
    assert as_dict["mean"]["speed"]["Sad"] == -1.5 and as_dict["n"]["speed"]["Sad"] == 2
    assert feedback_comments(frame)["comment"].tolist() == ["wag", "slower still"]
    # an emotion nobody answered a question for shows None
    rows = frame[~((frame["told_emotion"] == "Fear") & (frame["question"] == "speed"))]
    assert feedback_table(rows).at["speed", "Fear"] is None
    assert feedback_to_dict(rows)["mean"]["speed"]["Fear"] is None


def cli(argv):
    from app.cli_feedback import register

    parser = argparse.ArgumentParser(prog="emogait")
    register(parser.add_subparsers(dest="command", required=True))
    return parser.parse_args(argv)


def test_the_command_line_prints_table_7_and_json(tmp_path, capsys):
    db = tmp_path / "f.sqlite"
    fill(FeedbackStore(db), [("a", "angry", "Angry", {"step_height": 2}, "stomp"),
                             ("a", "happy", "Happy", {"front_feet_y": -1}, "")])
    args = cli(["feedback", str(db)])
    assert args.func(args) == 0
    out = capsys.readouterr().out
    assert re.search(r"Step height\s+Same\s+Much higher", out)
    assert re.search(r"Front feet in/out\s+Further in\s+Same", out)
    assert "- Angry: stomp" in out
    args = cli(["feedback", str(db), "--json"])
    assert args.func(args) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["table"]["step_height"] == {"Happy": "Same", "Angry": "Much higher"}
    assert data["mean"]["step_height"]["Angry"] == 2.0 and data["n"]["speed"]["Happy"] == 1
    serve = cli(["feedback-study"])
    assert (serve.host, serve.port, str(serve.db)) == ("127.0.0.1", 8082,
                                                        "study_data/feedback.sqlite")
    assert cli(["feedback-study", "--seconds", "5", "--stimuli", "sad"]).seconds == 5.0
    empty = tmp_path / "empty.sqlite"
    FeedbackStore(empty)
    args = cli(["feedback", str(empty)])
    assert args.func(args) == 0 and "no feedback yet" in capsys.readouterr().out
    assert feedback_table(load_feedback(empty)).empty
    assert feedback_to_dict(load_feedback(empty))["n"]["speed"] == {}
    from app.analysis.data import AnalysisInputError

    other = tmp_path / "other.sqlite"
    sqlite3.connect(other).close()
    with pytest.raises(AnalysisInputError, match="no table 'feedback'"):
        load_feedback(other)


def test_the_pure_modules_do_not_import_viser():
    mods = modules_loaded_by("import app.study.feedback, app.analysis.feedback, app.cli_feedback")
    assert not any(m == "viser" or m.startswith("viser.") for m in mods)


def test_the_server_shows_each_stimulus_once(tmp_path):
    from app.study.feedback_server import FEEDBACK_CONFIG, FeedbackServer
    from app.study.protocol import StudyProtocol
    from app.study.server import StudyConfig

    assert FEEDBACK_CONFIG.host == "127.0.0.1" and FEEDBACK_CONFIG.protocol.blocks == 1
    assert FEEDBACK_CONFIG.port not in (8080, 8081)
    with pytest.raises(ValueError, match="blocks=1"):
        FeedbackServer(StudyConfig(database=tmp_path / "f.sqlite",
                                   protocol=StudyProtocol(stimuli=("sad",), blocks=3)))


# ---- the whole session in a browser ---------------------------------------------------------

@pytest.fixture(scope="module")
def study(tmp_path_factory):
    from app.study.feedback_server import FeedbackServer
    from app.study.protocol import StudyProtocol
    from app.study.server import StudyConfig
    from tests.test_studio_browser import free_port

    db = tmp_path_factory.mktemp("feedback") / "feedback.sqlite"
    s = FeedbackServer(StudyConfig(
        port=free_port(), database=db, frame_rate=10.0,  # light on a 2-core CI box
        protocol=StudyProtocol(stimuli=("happy", "sad", "angry"), blocks=1,
                               stimulus_seconds=0.4)))
    yield s
    s.stop()


def text_row(page, label):
    label_re = re.compile(rf"^\s*{re.escape(label)}\s*$")
    return page.locator("label").filter(has_text=label_re).locator(
        "xpath=ancestor::div[contains(concat(' ',normalize-space(@class),' '),"
        "' mantine-Flex-root ')][1]").first.locator("input:not([type=hidden])")


# what the subject suggests at the 1st, 2nd, 3rd stimulus shown
CHOICES = [
    {"speed": "Much faster", "front_feet_y": "Further out", "body_orientation": "Tilt forward"},
    {"step_height": "Lower", "body_orientation": "Tilt much more backward"},
    {"rear_elbows": "Closer together", "body_height": "Much higher", "step_length": "Shorter"},
]


def test_a_subject_session_end_to_end(study, monkeypatch):
    from playwright.sync_api import sync_playwright

    from app.study.feedback_server import COMMENT_LABEL
    from tests.test_studio_browser import ARGS, CHROMIUM, wait_for

    def choose(session, label, key, word):
        page.get_by_role("combobox", name=label, exact=True).click()
        page.get_by_role("option", name=word, exact=True).click()
        time.sleep(0.1)  # pitfall 1: one throttled sender; and the server must have it
        wait_for(lambda: session.form[key].value == word, what=f"{key} = {word} on the server")

    def comment(session, text):
        box = text_row(page, COMMENT_LABEL)
        box.fill(text)
        box.press("Tab")
        time.sleep(0.1)
        wait_for(lambda: session.form["comment"].value == text, what="comment on the server")

    store = study.feedback
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        page = browser.new_page(viewport={"width": 900, "height": 1000})
        page.goto(f"http://127.0.0.1:{study.config.port}")
        page.locator("svg.tabler-icon-cloud-check").first.wait_for(timeout=30000)
        page.get_by_role("button", name="I agree", exact=True).click()
        page.get_by_label("Age").fill("40")
        page.get_by_label("Age").press("Tab")
        session = next(iter(study.sessions.values()))
        wait_for(lambda: any(getattr(h, "label", None) == "Age" and h.value == 40
                             for h in session.handles), what="age on the server")
        page.get_by_role("combobox", name="Gender").click()
        page.get_by_role("option", name="Male", exact=True).click()
        wait_for(lambda: any(getattr(h, "label", None) == "Gender" and h.value == "Male"
                             for h in session.handles), what="gender on the server")
        page.get_by_role("button", name="Start", exact=True).click()

        n = len(study.config.protocol.stimuli)
        hashes = {s.pose_hash for s in study.stimuli.values()}
        for i in range(1, n + 1):
            page.get_by_text(f"Walk {i} of {n}").first.wait_for(timeout=20000)
            # every answer of the stimuli before is on disk when this one starts
            assert store.count_rows(session.subject) == (i - 1) * N_ROWS
            assert store.count_forms(session.subject) == i - 1
            told = study.stimuli[session.trials[i - 1].stimulus].intended
            assert f"The robot is trying to look {TOLD_WORDS[told]}" in page.inner_text("body")
            submit = page.get_by_role("button", name="Submit", exact=True)
            submit.wait_for(timeout=20000)
            assert not any(h in page.content() for h in hashes)  # nothing names the pose
            for key, word in CHOICES[i - 1].items():
                choose(session, QUESTIONS_BY_KEY[key].label, key, word)
            first = next(iter(CHOICES[i - 1]))
            # the server shows back what it has
            summary = f"{QUESTIONS_BY_KEY[first].label}: {CHOICES[i - 1][first]}"
            page.get_by_text(summary).first.wait_for(timeout=5000)
            if i == 1:
                comment(session, "   Wag a tail, if it had one  ")
            if i == 2:
                # a database failure keeps the form open, with a red notification
                def broken(*_a, **_k):
                    raise sqlite3.OperationalError("disk I/O error")

                monkeypatch.setattr(store, "record_form", broken)
                submit.click()
                page.get_by_text("Not saved").first.wait_for(timeout=10000)
                monkeypatch.undo()
                assert session.phase == "answering" and session.index == 1
                assert store.count_forms(session.subject) == 1
                # too long a comment is refused on the server, the form stays
                comment(session, "z" * (COMMENT_MAX_CHARS + 1))
                submit.click()
                page.get_by_text("Please check your answers").first.wait_for(timeout=10000)
                assert session.index == 1 and store.count_forms(session.subject) == 1
                comment(session, "")
            submit.click()
            if i == 3:  # a double click must not count twice
                try:
                    submit.click(timeout=300)
                except Exception:
                    pass
            time.sleep(0.1)
        page.get_by_text("Thank you").first.wait_for(timeout=20000)
        browser.close()

    db = study.config.database
    with sqlite3.connect(db) as con:
        rows = con.execute("SELECT position, stimulus, told_emotion, question, value, label, "
                           "comment, pose_hash FROM feedback WHERE subject = ?",
                           (session.subject,)).fetchall()
        sess = con.execute("SELECT seed, age, gender, finished_at FROM sessions "
                           "WHERE subject = ?", (session.subject,)).fetchone()
    assert len(rows) == n * N_ROWS
    assert sess[0] == session.seed and sess[1:3] == (40, "Male") and sess[3] is not None
    for k, trial in enumerate(session.trials):
        stim = study.stimuli[trial.stimulus]
        mine = [r for r in rows if r[1] == trial.stimulus]
        assert {r[0] for r in mine} == {trial.position} == {k + 1}
        assert {r[2] for r in mine} == {stim.intended} and {r[7] for r in mine} == {stim.pose_hash}
        answers = {r[3]: (r[4], r[5]) for r in mine if r[3] != COMMENT_KEY}
        expected = {q.key: CHOICES[k].get(q.key, "Same") for q in FEEDBACK_QUESTIONS}
        assert {key: label for key, (_, label) in answers.items()} == expected
        assert all(QUESTIONS_BY_KEY[key].word(v) == label for key, (v, label) in answers.items())
        note = [r[6] for r in mine if r[3] == COMMENT_KEY]
        assert note == (["Wag a tail, if it had one"] if k == 0 else [""])
    # table 7 gives back the words chosen
    table = feedback_table(load_feedback(db))
    for k, trial in enumerate(session.trials):
        column = table[study.stimuli[trial.stimulus].intended]
        assert column.to_dict() == {q.key: CHOICES[k].get(q.key, "Same")
                                    for q in FEEDBACK_QUESTIONS}
    assert isinstance(table, pd.DataFrame)
