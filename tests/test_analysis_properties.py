"""Property tests: invariances of the analysis and the perfectly recognised study."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from statsmodels.stats.multitest import multipletests
from statsmodels.stats.proportion import proportion_confint

from app.analysis import (
    EMOTIONS,
    analysis_to_dict,
    analyze,
    cohens_kappa,
    cramers_v,
    hit_rates,
    holm,
    recognition_table,
    thesis_chi2,
    unbiased_hit_rates,
    validate_responses,
    wilson_interval,
)

SETTINGS = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@st.composite
def studies(draw, perfect: bool = False) -> pd.DataFrame:
    """A study: each subject sees every stimulus once per block, in a random order."""
    subjects = draw(st.integers(1, 5))
    blocks = draw(st.integers(1, 3))
    shown = draw(
        st.lists(st.sampled_from(EMOTIONS), min_size=2, max_size=5, unique=True)
        if perfect
        else st.just(list(EMOTIONS))
    )
    rows = []
    for s in range(subjects):
        for b in range(1, blocks + 1):
            order = draw(st.permutations(shown))
            for p, stimulus in enumerate(order, 1):
                answer = stimulus if perfect else draw(st.sampled_from(EMOTIONS))
                rows.append((f"P{s:02d}", b, p, stimulus.lower(), answer))
    return pd.DataFrame(rows, columns=["subject", "block", "position", "stimulus", "response"])


def _without_source(result) -> dict:
    out = analysis_to_dict(result)
    out.pop("source")
    return out


@SETTINGS
@given(study=studies(), seed=st.integers(0, 2**32 - 1))
def test_shuffling_rows_changes_nothing(study, seed):
    shuffled = study.sample(frac=1.0, random_state=np.random.RandomState(seed % 2**31))
    a = _without_source(analyze(study, draws=200))
    b = _without_source(analyze(shuffled.reset_index(drop=True), draws=200))
    assert a == b


@SETTINGS
@given(study=studies(), data=st.data())
def test_relabelling_subjects_changes_nothing(study, data):
    old = sorted(study["subject"].unique())
    new = data.draw(st.permutations([f"x{i}" for i in range(len(old))]))
    relabelled = study.assign(subject=study["subject"].map(dict(zip(old, new, strict=True))))
    a = _without_source(analyze(study, draws=200))
    b = _without_source(analyze(relabelled, draws=200))
    per_a = a["subject_accuracy"].pop("per_subject")
    per_b = b["subject_accuracy"].pop("per_subject")
    assert a == b
    assert sorted(map(str, per_a.values())) == sorted(map(str, per_b.values()))


@SETTINGS
@given(study=studies(perfect=True))
def test_perfect_recognition_gives_v_and_kappa_one(study):
    data = validate_responses(study)
    counts = recognition_table(data).counts
    assert cramers_v(counts).value == pytest.approx(1.0)
    k = cohens_kappa(counts)
    assert k.kappa == pytest.approx(1.0)
    assert k.se == pytest.approx(0.0, abs=1e-9)
    shown = counts.sum(axis=1) > 0
    rates = hit_rates(counts)
    assert (rates.loc[shown[shown].index, "rate"] == 1).all()
    hu = unbiased_hit_rates(counts)
    np.testing.assert_allclose(hu.loc[shown, "hu"], 1.0)


@SETTINGS
@given(study=studies())
def test_bounds_on_random_studies(study):
    data = validate_responses(study)
    counts = recognition_table(data).counts
    v = cramers_v(counts).value
    assert np.isnan(v) or 0 <= v <= 1 + 1e-12
    k = cohens_kappa(counts)
    assert np.isnan(k.kappa) or -1 <= k.kappa <= 1 + 1e-12
    t = thesis_chi2(counts, draws=50)
    assert t.statistic >= 0 and 0 < t.mc_p_value <= 1
    hu = unbiased_hit_rates(counts)["hu"]
    assert ((hu >= 0) & (hu <= 1)).all()


@settings(max_examples=60, deadline=None)
@given(n=st.integers(1, 300), data=st.data(), alpha=st.sampled_from([0.01, 0.05, 0.2]))
def test_wilson_matches_statsmodels(n, data, alpha):
    k = data.draw(st.integers(0, n))
    low, high = wilson_interval(k, n, alpha)
    sm_low, sm_high = proportion_confint(k, n, alpha=alpha, method="wilson")
    assert float(low) == pytest.approx(sm_low, abs=1e-12)
    assert float(high) == pytest.approx(sm_high, abs=1e-12)
    assert low <= k / n <= high
    assert np.isnan(wilson_interval(0, 0, alpha)).all()


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0, 1), min_size=1, max_size=12))
def test_holm_matches_statsmodels(p):
    np.testing.assert_allclose(holm(p), multipletests(p, method="holm")[1], atol=1e-12)
