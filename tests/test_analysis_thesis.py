"""The thesis's internal pilot study (tables 12-14) reproduced from raw responses, and every other
statistic checked against a second, independent computation (statsmodels or by hand)."""

from __future__ import annotations

import csv
import math
from collections import Counter
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats
from scipy.stats.contingency import association
from statsmodels.stats.contingency_tables import Table
from statsmodels.stats.inter_rater import cohens_kappa as sm_kappa
from statsmodels.stats.multitest import multipletests
from statsmodels.stats.proportion import proportion_confint

from app.analysis import (
    EMOTIONS,
    analyze,
    cohens_kappa,
    cramers_v,
    hit_rates,
    independence_chi2,
    learning_effect,
    load_responses,
    recognition_table,
    subject_accuracy,
    table_from_counts,
    thesis_chi2,
    unbiased_hit_rates,
)
from app.analysis.chi2 import permutation_tables

FIXTURE = Path(__file__).parent / "fixtures" / "thesis_responses.csv"
STIMULUS = {"neutral": "Neutral", "happy": "Happy", "sad": "Sad", "anger": "Angry", "fear": "Fear"}

# Table 14 observed counts: rows emitted Neutral..Fear, columns Neutral, Happy, Sad, Anger, Fear
TABLE14 = {
    "Neutral": [13, 2, 0, 0, 0],
    "Happy": [2, 11, 1, 0, 1],
    "Sad": [0, 0, 5, 0, 10],
    "Angry": [4, 0, 1, 9, 1],
    "Fear": [1, 0, 5, 0, 9],
}
# Table 14's printed cell chi-squared values
TABLE14_CELLS = {
    "Neutral": [33.33, 0.33, 3, 3, 3],
    "Happy": [0.33, 21.33, 1.33, 3, 1.33],
    "Sad": [3, 3, 1.33, 3, 16.33],
    "Angry": [0.33, 3, 1.33, 12, 1.33],
    "Fear": [1.33, 3, 1.33, 3, 12],
}
# Table 12 as printed (blank = 0)
TABLE12 = {
    "Neutral": [87, 13, 0, 0, 0],
    "Happy": [13, 73, 7, 0, 7],
    "Sad": [0, 0, 33, 0, 67],
    "Angry": [26, 0, 7, 60, 7],
    "Fear": [7, 0, 33, 0, 60],
}
# Table 13 as printed: each subject's final block, 5 answers per row
TABLE13 = {
    "Neutral": [80, 20, 0, 0, 0],
    "Happy": [20, 80, 0, 0, 0],
    "Sad": [0, 0, 60, 0, 40],
    "Angry": [20, 0, 0, 60, 20],
    "Fear": [0, 0, 20, 0, 80],
}


def _frame(rows: dict) -> pd.DataFrame:
    return pd.DataFrame.from_dict(rows, orient="index", columns=list(EMOTIONS))


@pytest.fixture(scope="module")
def data() -> pd.DataFrame:
    return load_responses(FIXTURE)


@pytest.fixture(scope="module")
def result():
    return analyze(FIXTURE, draws=2000)


def test_raw_fixture_matches_the_thesis_design_and_tables():
    """Check the raw table itself, with csv and Counter only (no library code)."""
    with FIXTURE.open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert list(rows[0]) == ["subject", "block", "position", "stimulus", "response"]
    assert len(rows) == 75
    subjects = {r["subject"] for r in rows}
    assert len(subjects) == 5
    for s in subjects:
        for b in "123":
            shown = [r for r in rows if r["subject"] == s and r["block"] == b]
            assert sorted(r["position"] for r in shown) == list("12345")
            assert sorted(r["stimulus"] for r in shown) == sorted(STIMULUS)  # each gait once
    every = Counter((STIMULUS[r["stimulus"]], r["response"]) for r in rows)
    final = Counter((STIMULUS[r["stimulus"]], r["response"]) for r in rows if r["block"] == "3")
    for emitted, counts in TABLE14.items():
        assert [every[emitted, p] for p in EMOTIONS] == counts
        assert [final[emitted, p] * 20 for p in EMOTIONS] == TABLE13[emitted]


def test_table14_thesis_chi_squared(data):
    t = thesis_chi2(recognition_table(data).counts, alpha=0.05, draws=2000)
    assert t.observed.to_numpy().tolist() == list(TABLE14.values())
    assert np.all(t.expected.to_numpy() == 3)
    assert t.statistic == pytest.approx(406 / 3)  # 135.33
    assert round(t.statistic, 2) == 135.33
    assert t.statistic_rounded_cells == pytest.approx(135.29)  # what the thesis printed
    np.testing.assert_allclose(t.cells.round(2).to_numpy(), _frame(TABLE14_CELLS).to_numpy())
    assert t.df == 16
    assert round(t.critical, 3) == 26.296
    assert t.reject and t.p_value < 1e-15
    assert t.statistic / t.critical == pytest.approx(5.15, abs=0.01)  # "factor of safety of 5"
    assert t.df_goodness_of_fit == 20
    assert t.mc_p_value == pytest.approx(1 / 2001)  # no simulated table is as extreme


def test_table12_row_percentages(data):
    table = recognition_table(data)
    np.testing.assert_allclose(table.percent.loc["Angry", "Neutral"], 400 / 15)
    ours = table.rounded().astype(int)
    printed = _frame(TABLE12)
    differs = ours != printed
    # the only cell the thesis does not round half up: 4/15 = 26.67 printed as 26
    assert differs.to_numpy().sum() == 1 and differs.loc["Angry", "Neutral"]
    assert ours.loc["Angry", "Neutral"] == 27
    # truncation is not what it did either (13/15 = 86.67 is printed 87) ...
    assert math.floor(1300 / 15) == 86 and printed.loc["Neutral", "Neutral"] == 87
    # ... but with 26 the row adds up to 100, with 27 it would add to 101
    assert printed.loc["Angry"].sum() == 100 and ours.loc["Angry"].sum() == 101
    assert (printed.sum(axis=1) == 100).all()


def test_table13_final_block(data, result):
    final = recognition_table(data, "final")
    assert final.counts.sum(axis=1).tolist() == [5] * 5
    np.testing.assert_allclose(final.percent.to_numpy(), _frame(TABLE13).to_numpy())
    np.testing.assert_allclose(result.recognition_final_block.percent, _frame(TABLE13))
    np.testing.assert_allclose(recognition_table(data, 3).percent, _frame(TABLE13))
    assert result.recognition_by_block[3].counts.equals(final.counts)
    total = sum(t.counts for t in result.recognition_by_block.values())
    assert total.equals(result.recognition.counts)


def test_learning_effect_matches_the_thesis_text(data):
    table = learning_effect(data).table
    # thesis: neutral "reduced by 7%", sadness "increased by 27%", anger "remains the same"
    assert round(table.loc["Neutral", "final_minus_all"]) == -7
    assert round(table.loc["Sad", "final_minus_all"]) == 27
    assert table.loc["Angry", "final_minus_all"] == pytest.approx(0)
    assert (table.loc[["Happy", "Fear"], "final_minus_all"] > 0).all()
    np.testing.assert_allclose(table["final_block"].iloc[:5], [80, 80, 60, 60, 80])
    first = recognition_table(data, "first").hit_rates()
    np.testing.assert_allclose(table["final_minus_first"], table["final_block"] - first)
    assert table.loc["Overall", "final_block"] == pytest.approx(100 * 18 / 25)


def test_independence_against_statsmodels_and_by_hand(data):
    counts = recognition_table(data).counts
    ind = independence_chi2(counts, draws=2000)
    sm = Table(counts.to_numpy(), shift_zeros=False).test_nominal_association()
    assert ind.statistic == pytest.approx(sm.statistic)
    assert ind.df == sm.df == 16
    o = counts.to_numpy(float)
    e = np.outer(o.sum(1), o.sum(0)) / o.sum()
    assert ind.statistic == pytest.approx(((o - e) ** 2 / e).sum())
    assert ind.min_expected == pytest.approx(1.8)


def test_permutation_tables_keep_the_margins(data):
    counts = recognition_table(data).counts
    batch = next(permutation_tables(counts, 50, seed=3))
    assert batch.shape == (50, 5, 5)
    np.testing.assert_array_equal(batch.sum(axis=2), np.tile(counts.sum(axis=1), (50, 1)))
    np.testing.assert_array_equal(batch.sum(axis=1), np.tile(counts.sum(axis=0), (50, 1)))
    again = next(permutation_tables(counts, 50, seed=3))
    np.testing.assert_array_equal(batch, again)


MODERATE = pd.DataFrame(
    [[30, 22, 18, 17, 13], [20, 27, 19, 18, 16], [19, 19, 26, 20, 16], [18, 21, 18, 25, 18]],
    index=list(EMOTIONS[:4]),
    columns=list(EMOTIONS),
)


def test_monte_carlo_p_values_agree_with_the_asymptotics():
    ind = independence_chi2(MODERATE, draws=20_000, seed=5)
    assert ind.mc_p_value == pytest.approx(ind.p_value, abs=0.02)
    assert independence_chi2(MODERATE, draws=20_000, seed=5).mc_p_value == ind.mc_p_value
    t = thesis_chi2(MODERATE, draws=20_000, seed=5)
    # the thesis's null fixes the expected counts: r(c-1) = 16 df here, not (r-1)(c-1) = 12
    assert t.df == 12 and t.df_goodness_of_fit == 16
    assert t.mc_p_value == pytest.approx(t.p_value_goodness_of_fit, abs=0.015)
    assert abs(t.mc_p_value - t.p_value) > 3 * abs(t.mc_p_value - t.p_value_goodness_of_fit)


def test_cramers_v_against_scipy(data):
    counts = recognition_table(data).counts
    v = cramers_v(counts)
    assert v.value == pytest.approx(association(counts.to_numpy(), method="cramer"))
    assert v.value == pytest.approx(math.sqrt(130.81501831501834 / (75 * 4)))
    assert 0 < v.bias_corrected < v.value


def test_kappa_against_statsmodels(data):
    counts = recognition_table(data).counts
    k = cohens_kappa(counts, alpha=0.05)
    sm = sm_kappa(counts.to_numpy())  # its interval is always 95%
    assert k.kappa == pytest.approx(sm.kappa)
    assert k.se == pytest.approx(sm.std_kappa)
    assert k.se0 == pytest.approx(sm.std_kappa0)
    assert (k.ci_low, k.ci_high) == pytest.approx((sm.kappa_low, sm.kappa_upp))
    assert k.p_value == pytest.approx(sm.pvalue_one_sided)
    # by hand: p_o = 47/75, p_e = 1/5 (every row has 15 answers)
    assert k.kappa == pytest.approx((47 / 75 - 0.2) / 0.8)


def test_kappa_on_an_unbalanced_table_against_statsmodels():
    table = pd.DataFrame(
        [[20, 5, 1, 0, 2], [3, 9, 0, 1, 0], [0, 2, 4, 0, 6], [1, 0, 0, 7, 3], [0, 1, 3, 0, 5]],
        index=list(EMOTIONS),
        columns=list(EMOTIONS),
    )
    k = cohens_kappa(table, alpha=0.05)
    sm = sm_kappa(table.to_numpy())
    assert (k.kappa, k.se, k.se0, k.ci_low, k.ci_high, k.z) == pytest.approx(
        (sm.kappa, sm.std_kappa, sm.std_kappa0, sm.kappa_low, sm.kappa_upp, sm.z_value)
    )
    narrow = cohens_kappa(table, alpha=0.1)
    z90 = stats.norm.ppf(0.95)
    assert narrow.ci_high - narrow.ci_low == pytest.approx(2 * z90 * sm.std_kappa)


def test_hit_rates_against_statsmodels_and_by_hand(data):
    counts = recognition_table(data).counts
    rates = hit_rates(counts, alpha=0.05)
    hits = np.array([13, 11, 5, 9, 9])
    assert rates["hits"].tolist() == hits.tolist() + [47]
    low, high = proportion_confint(hits, 15, alpha=0.05, method="wilson")
    np.testing.assert_allclose(rates["wilson_low"].iloc[:5], low)
    np.testing.assert_allclose(rates["wilson_high"].iloc[:5], high)
    by_hand = [sum(math.comb(15, j) * 0.2**j * 0.8 ** (15 - j) for j in range(k, 16)) for k in hits]
    np.testing.assert_allclose(rates["p_value"].iloc[:5], by_hand)
    holm = multipletests(by_hand, alpha=0.05, method="holm")
    np.testing.assert_allclose(rates["p_holm"].iloc[:5], holm[1])
    assert rates["significant"].iloc[:5].tolist() == holm[0].tolist()
    assert rates["significant"].iloc[:5].tolist() == [True, True, False, True, True]
    assert rates.loc["Overall", "rate"] == pytest.approx(47 / 75)


def test_unbiased_hit_rates_by_hand(data):
    hu = unbiased_hit_rates(recognition_table(data).counts)
    assert hu["column_total"].tolist() == [20, 13, 12, 9, 21]
    assert hu.loc["Neutral", "hu"] == pytest.approx(13**2 / (15 * 20))
    assert hu.loc["Sad", "hu"] == pytest.approx(5**2 / (15 * 12))
    assert hu.loc["Angry", "hu"] == pytest.approx(9**2 / (15 * 9))
    assert hu.loc["Fear", "chance"] == pytest.approx(15 * 21 / 75**2)
    assert (hu["hu"] > hu["chance"]).all()


def test_subject_bootstrap(data, result):
    acc = subject_accuracy(data, draws=4000, seed=9)
    assert acc.per_subject["n"].tolist() == [15] * 5
    assert acc.per_subject["hits"].sum() == 47
    assert acc.accuracy == pytest.approx(47 / 75)
    assert acc.mean_accuracy == pytest.approx(acc.per_subject["accuracy"].mean())
    assert acc.ci_low < acc.accuracy < acc.ci_high
    # by hand: with equal n per subject the pooled accuracy of a resample is the mean of the
    # resampled subjects' accuracies, so its bootstrap SD is about sd(subjects)/sqrt(5)
    per = acc.per_subject["accuracy"].to_numpy()
    rng = np.random.default_rng(1)
    manual = per[rng.integers(0, 5, size=(4000, 5))].mean(axis=1)
    assert acc.ci_low == pytest.approx(np.quantile(manual, 0.025), abs=0.04)
    assert acc.ci_high == pytest.approx(np.quantile(manual, 0.975), abs=0.04)
    again = subject_accuracy(data, draws=4000, seed=9)
    assert (again.ci_low, again.ci_high) == (acc.ci_low, acc.ci_high)
    assert result.subject_accuracy.per_emotion.loc["Overall", "rate"] == pytest.approx(47 / 75)


def test_alpha_moves_critical_value_and_intervals(data):
    counts = recognition_table(data).counts
    t01 = thesis_chi2(counts, alpha=0.01, draws=0)
    assert t01.critical == pytest.approx(stats.chi2.ppf(0.99, 16))
    wide = hit_rates(counts, alpha=0.01)
    narrow = hit_rates(counts, alpha=0.05)
    assert (wide["wilson_low"] < narrow["wilson_low"]).all()


def test_table_from_counts_round_trip():
    table = table_from_counts(_frame(TABLE14))
    assert table.total == 75
    assert table.hit_rates()["Overall"] == pytest.approx(100 * 47 / 75)
