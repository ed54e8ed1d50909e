"""The blind study: its protocol and storage (no browser), then a whole session driven by a
real headless Chromium against the real server and SQLite file."""

import re
import sqlite3
import time

import numpy as np
import pytest

from app.analysis import analyze
from app.study import ANSWERS, StudyProtocol, StudyStore, intended_emotion, trial_order


def test_each_block_shows_every_gait_once_in_its_own_order():
    p = StudyProtocol()
    trials = trial_order(p, seed=7)
    assert len(trials) == p.trials_per_subject == 15
    assert [t.index for t in trials] == list(range(15))
    orders = []
    for b in (1, 2, 3):
        block = [t for t in trials if t.block == b]
        assert sorted(t.stimulus for t in block) == sorted(p.stimuli)
        assert [t.position for t in block] == [1, 2, 3, 4, 5]
        orders.append(tuple(t.stimulus for t in block))
    assert trial_order(p, seed=7) == trials  # seeded
    seeds = {tuple(t.stimulus for t in trial_order(p, seed=s)) for s in range(20)}
    assert len(seeds) > 10  # subjects get different orders


def test_intended_emotions_come_from_the_stimulus_names():
    assert [intended_emotion(s) for s in ("neutral", "happy", "sad", "angry", "fearful")] == [
        "Neutral", "Happy", "Sad", "Angry", "Fear"]
    assert intended_emotion("poses/sad-2.json") == "Sad"
    assert intended_emotion("happy@0.5") == "Happy"
    from app.study import parse_stimulus

    assert parse_stimulus("happy@1.5") == ("happy", 1.5) and parse_stimulus("sad") == ("sad", 1.0)
    for bad in ("happy@loud", "happy@-1", "happy@nan"):
        with pytest.raises(ValueError, match="intensity"):
            parse_stimulus(bad)
    with pytest.raises(ValueError, match="name it after its emotion"):
        intended_emotion("mystery")


def test_intensity_stimuli_show_the_scaled_pose(tmp_path):
    from app.study.server import StudyConfig, prepare_stimuli
    from robot import Pose

    cfg = StudyConfig(database=tmp_path / "x.sqlite", frame_rate=10.0,
                      protocol=StudyProtocol(stimuli=("happy@0.5", "happy"),
                                             stimulus_seconds=0.5))
    stim = prepare_stimuli(cfg)
    half = Pose.builtin("happy").scaled(0.5)
    assert stim["happy@0.5"].pose_hash == half.scaled(stim["happy@0.5"].scale).content_hash()
    assert stim["happy@0.5"].pose_hash != stim["happy"].pose_hash
    assert stim["happy@0.5"].intended == "Happy"


def test_the_store_commits_each_answer_and_rejects_bad_ones(tmp_path):
    db = tmp_path / "s.sqlite"
    store = StudyStore(db)
    store.start_session("abc", 1, 30, "Female")
    store.record_answer("abc", 1, 1, "happy", "Happy", "Happy", "h" * 64)
    # another connection sees it at once: it is on disk
    with sqlite3.connect(db) as other:
        assert other.execute("SELECT response FROM responses").fetchall() == [("Happy",)]
    with pytest.raises(ValueError, match="answer must be one of"):
        store.record_answer("abc", 1, 2, "sad", "Joyful", "Sad", "x")
    with pytest.raises(ValueError, match="already answered"):
        store.record_answer("abc", 1, 1, "happy", "Sad", "Happy", "h" * 64)
    with pytest.raises(ValueError, match="age"):
        store.start_session("def", 2, 7, None)
    assert store.count_answers() == 1


# ---- the whole session in a browser ---------------------------------------------------------

ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    from app.study.server import StudyConfig, StudyServer
    from tests.test_studio_browser import free_port

    db = tmp_path_factory.mktemp("study") / "study.sqlite"
    s = StudyServer(StudyConfig(port=free_port(), database=db, frame_rate=15.0,
                                protocol=StudyProtocol(stimulus_seconds=0.4)))
    yield s
    s.stop()


def test_a_subject_session_end_to_end(study):
    from playwright.sync_api import sync_playwright

    from tests.test_studio_browser import CHROMIUM, wait_for

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        page = browser.new_page(viewport={"width": 1300, "height": 850})
        page.goto(f"http://127.0.0.1:{study.config.port}")
        page.locator("svg.tabler-icon-cloud-check").first.wait_for(timeout=30000)
        page.get_by_role("button", name="I agree", exact=True).click()
        page.get_by_label("Age").fill("31")
        page.get_by_label("Age").press("Tab")
        session = next(iter(study.sessions.values()))
        wait_for(lambda: session.handles and any(
            getattr(h, "label", None) == "Age" and h.value == 31 for h in session.handles),
            what="age on the server")
        page.get_by_role("combobox", name="Gender").click()
        page.get_by_role("option", name="Female", exact=True).click()
        wait_for(lambda: any(getattr(h, "label", None) == "Gender" and h.value == "Female"
                             for h in session.handles), what="gender on the server")
        page.get_by_role("button", name="Start", exact=True).click()

        secret = set(study.config.protocol.stimuli) | {s.pose_hash for s in
                                                       study.stimuli.values()}
        n = study.config.protocol.trials_per_subject
        answers = {}
        for i in range(1, n + 1):
            page.get_by_text(f"Test {i} of {n}").first.wait_for(timeout=20000)
            # every earlier answer is on disk before this trial starts
            assert study.store.count_answers(session.subject) == i - 1
            page.get_by_text("Which emotion is the robot trying to show?").first.wait_for(
                timeout=20000)
            text = page.inner_text("body")
            html = page.content()
            for word in secret:  # nothing on the page names the gait shown
                assert not re.search(rf"\b{re.escape(word)}\b", text), word
                assert word not in html or len(word) < 10, word
            assert "Export pose JSON" not in text and "Front dz" not in text  # no editor
            trial = session.trials[i - 1]
            intended = study.stimuli[trial.stimulus].intended
            # a subject who is right four times in five
            answer = intended if i % 5 else ANSWERS[(ANSWERS.index(intended) + 1) % 5]
            answers[(trial.block, trial.position)] = answer
            button = page.get_by_role("button", name=answer, exact=True)
            button.click()
            if i == 3:  # a double click must not count twice
                try:
                    button.click(timeout=300)
                except Exception:
                    pass
            time.sleep(0.1)
        page.get_by_text("Thank you").first.wait_for(timeout=20000)
        browser.close()

    db = study.config.database
    with sqlite3.connect(db) as con:
        rows = con.execute("SELECT block, position, stimulus, response, intended, pose_hash "
                           "FROM responses WHERE subject = ?", (session.subject,)).fetchall()
        sess = con.execute("SELECT age, gender, finished_at FROM sessions WHERE subject = ?",
                           (session.subject,)).fetchone()
    assert len(rows) == n
    assert {(b, p): r for b, p, _, r, _, _ in rows} == answers
    assert sess[0] == 31 and sess[1] == "Female" and sess[2] is not None
    for b in (1, 2, 3):
        assert sorted(s for bb, _, s, *_ in rows if bb == b) == sorted(study.config.protocol
                                                                       .stimuli)
    assert all(h == study.stimuli[s].pose_hash for _, _, s, _, _, h in rows)
    # the analysis reads the study's own file
    result = analyze(db)
    assert result.summary.responses == n and result.summary.subjects == 1
    hits = np.diag(result.recognition.counts.to_numpy()).sum()
    assert hits == 12


def test_analysis_per_stimulus_separates_intensities(tmp_path):
    from app.analysis import analyze

    db = tmp_path / "intensity.sqlite"
    store = StudyStore(db)
    for s in ("happy", "happy@0.5", "sad"):
        store.register_stimulus(s, intended_emotion(s), s)
    answers = {"happy": ["Happy"] * 5 + ["Neutral"], "happy@0.5": ["Happy", "Neutral", "Neutral"],
               "sad": ["Sad", "Fear", "Fear"]}
    pos = 0
    for stimulus, responses in answers.items():
        for r in responses:
            pos += 1
            store.record_answer("s1", 1, pos, stimulus, r, intended_emotion(stimulus), stimulus)
    table = analyze(db).by_stimulus
    assert table.loc["happy", "hit_rate"] == 5 / 6 and table.loc["happy@0.5", "hit_rate"] == 1 / 3
    assert table.loc["happy@0.5", "intended"] == "Happy" and table.loc["sad", "Fear"] == 2
    assert (table["wilson_low"] <= table["hit_rate"]).all()
    assert (table["hit_rate"] <= table["wilson_high"]).all()
