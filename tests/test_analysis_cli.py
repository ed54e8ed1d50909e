"""``emogait analyze`` / ``emogait power`` through a parser built here, the report files, the
PNG writer, and the error path of app.cli.main."""

from __future__ import annotations

import argparse
import json
import struct
import subprocess
import sys
import zlib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import app.cli
from app import cli_analysis
from app.analysis.figures import png_bytes

FIXTURE = Path(__file__).parent / "fixtures" / "thesis_responses.csv"
ROOT = Path(__file__).resolve().parents[1]
JSON_KEYS = {
    "source", "alpha", "draws", "seed", "emotions", "n_responses", "n_subjects", "blocks",
    "stimuli", "recognition", "recognition_counts", "recognition_final_block",
    "recognition_final_block_counts", "recognition_by_block", "learning_effect", "chi2_thesis",
    "chi2_independence", "cramers_v", "kappa", "hit_rates", "unbiased_hit_rates",
    "unbiased_hit_rates_by_subject", "subject_accuracy", "recognition_by_stimulus",
}  # fmt: skip


def _run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="emogait")
    sub = parser.add_subparsers(dest="command", required=True)
    cli_analysis.register(sub)
    args = parser.parse_args(argv)
    return args.func(args)


def test_analyze_json(capsys):
    assert _run(["analyze", str(FIXTURE), "--json", "--draws", "500"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) == JSON_KEYS
    t = out["chi2_thesis"]
    assert round(t["statistic"], 2) == 135.33 and t["df"] == 16 and t["reject"] is True
    assert round(t["critical"], 3) == 26.296 and t["statistic_rounded_cells"] == 135.29
    assert {"observed", "expected", "cells", "p_value", "mc_p_value"} <= set(t)
    assert t["observed"]["Angry"]["Neutral"] == 4 and t["cells"]["Neutral"]["Neutral"] > 33
    assert out["recognition"]["Neutral"]["Neutral"] == pytest.approx(1300 / 15)
    assert out["recognition_counts"]["Sad"]["Fear"] == 10
    assert out["recognition_final_block"]["Sad"]["Fear"] == pytest.approx(40)
    assert out["recognition_by_block"]["3"]["counts"]["Fear"]["Fear"] == 4
    assert out["learning_effect"]["Sad"]["final_minus_all"] == pytest.approx(80 / 3)
    assert out["chi2_independence"]["df"] == 16
    assert 0 < out["cramers_v"]["value"] < 1
    assert out["kappa"]["kappa"] == pytest.approx((47 / 75 - 0.2) / 0.8)
    assert out["hit_rates"]["Sad"]["significant"] is False
    assert out["unbiased_hit_rates"]["Neutral"]["hu"] == pytest.approx(169 / 300)
    assert set(out["subject_accuracy"]["per_subject"]) == {"S1", "S2", "S3", "S4", "S5"}


def test_analyze_text_and_alpha(capsys):
    assert _run(["analyze", str(FIXTURE), "--alpha", "0.01", "--draws", "100"]) == 0
    text = capsys.readouterr().out
    assert "135.33" in text and "df 16" in text and "alpha 0.01" in text and "99%" in text


def _png_pixels(data: bytes) -> np.ndarray:
    """Decode our own PNGs (8-bit RGB, filter 0) independently, checking every CRC."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, chunks = 8, {}
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind, body = data[pos + 4 : pos + 8], data[pos + 8 : pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length : pos + 12 + length])
        assert crc == zlib.crc32(kind + body)
        chunks[kind] = chunks.get(kind, b"") + body
        pos += 12 + length
    w, h, depth, colour = struct.unpack(">IIBB", chunks[b"IHDR"][:10])
    assert (depth, colour) == (8, 2) and b"IEND" in chunks
    raw = np.frombuffer(zlib.decompress(chunks[b"IDAT"]), np.uint8).reshape(h, 1 + 3 * w)
    assert (raw[:, 0] == 0).all()
    return raw[:, 1:].reshape(h, w, 3)


def test_png_writer_round_trip():
    image = np.random.default_rng(0).integers(0, 256, size=(7, 11, 3), dtype=np.uint8)
    np.testing.assert_array_equal(_png_pixels(png_bytes(image)), image)


def test_analyze_out_writes_report_csvs_and_figures(tmp_path, capsys):
    out = tmp_path / "report"
    assert _run(["analyze", str(FIXTURE), "--out", str(out), "--draws", "200"]) == 0
    assert "report written" in capsys.readouterr().out
    for name in (
        "report.md",
        "report.html",
        "recognition.png",
        "hit_rates.png",
        "recognition_final_block.png",
    ):
        assert (out / name).stat().st_size > 0
    md = (out / "report.md").read_text()
    assert "thesis table 14" in md and "135.33" in md and "](recognition.png)" in md
    html = (out / "report.html").read_text()
    assert html.count("<svg") == 3 and "http" not in html
    heat = _png_pixels((out / "recognition.png").read_bytes())
    assert heat.shape[2] == 3 and len(np.unique(heat.reshape(-1, 3), axis=0)) > 5
    counts = pd.read_csv(out / "recognition_counts.csv", index_col=0)
    assert counts.loc["Sad"].tolist() == [0, 0, 5, 0, 10]
    cells = pd.read_csv(out / "chi2_thesis_cells.csv", index_col=0)
    assert cells.to_numpy().sum() == pytest.approx(406 / 3)
    for name in (
        "recognition_final_block_percent",
        "recognition_block_1_counts",
        "learning_effect",
        "chi2_thesis",
        "chi2_independence",
        "agreement",
        "hit_rates",
        "unbiased_hit_rates",
        "unbiased_hit_rates_by_subject",
        "subject_accuracy",
        "subject_bootstrap",
        "responses",
    ):
        assert (out / f"{name}.csv").exists(), name
    assert len(pd.read_csv(out / "responses.csv")) == 75


def test_power_json(capsys):
    assert _run(["power", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert (out["observations"], out["subjects"], out["df"]) == (133, 9, 4)
    assert (out["independence"]["observations"], out["independence"]["subjects"]) == (215, 15)
    assert out["achieved_n"] == 75 and out["achieved_power"] == pytest.approx(0.523, abs=1e-3)
    assert out["thesis_claim"]["subjects"] == 15


def test_power_options(capsys):
    argv = [
        "power",
        "--effect",
        "0.5",
        "--alpha",
        "0.01",
        "--power",
        "0.9",
        "--categories",
        "4",
        "--trials-per-subject",
        "10",
        "--achieved-n",
        "40",
    ]
    assert _run(argv) == 0
    text = capsys.readouterr().out
    assert "df = 3" in text and "df = 9" in text and "40 observations give power" in text
    with pytest.raises(SystemExit):
        _run(["power", "--alpha", "2"])


def test_main_reports_bad_input_and_exits_2(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(app.cli, "COMMAND_MODULES", ("app.cli_analysis",))
    bad = tmp_path / "bad.csv"
    bad.write_text("subject,block,position,stimulus,response\nS1,1,1,happy,joyful\n")
    assert app.cli.main(["analyze", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("emogait analyze: error: unknown answer(s) 'joyful'")
    assert app.cli.main(["analyze", str(tmp_path / "missing.csv")]) == 2
    assert "does not exist" in capsys.readouterr().err


@pytest.mark.skipif(
    "app.cli_analysis" not in app.cli.COMMAND_MODULES,
    reason="app.cli_analysis is not yet in app.cli.COMMAND_MODULES",
)
def test_real_console():
    run = subprocess.run(
        [sys.executable, "-m", "app.cli", "power", "--json"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    assert json.loads(run.stdout)["observations"] == 133


def test_partial_study_gives_valid_json(tmp_path, capsys):
    path = tmp_path / "partial.csv"
    path.write_text(
        "subject,block,position,stimulus,response\n"
        "a,1,1,happy,Happy\na,1,2,sad,happy\nb,1,1,happy,HAPPY\nb,1,2,sad,Sad\n"
    )
    assert _run(["analyze", str(path), "--json", "--draws", "0"]) == 0
    out = json.loads(capsys.readouterr().out)  # NaN would not parse: it must be null
    assert out["hit_rates"]["Neutral"]["rate"] is None
    assert out["recognition"]["Neutral"]["Neutral"] is None
    assert out["chi2_thesis"]["df"] == 4  # two emotions shown: (2 - 1) x (5 - 1)
    assert out["chi2_independence"]["df"] == 1
    assert _run(["analyze", str(path), "--out", str(tmp_path / "r"), "--draws", "10"]) == 0
