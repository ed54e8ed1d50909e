"""Sample size and power (thesis chapter 6), scipy's ncx2 cross-checked against statsmodels."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats
from statsmodels.stats.power import GofChisquarePower

from app.analysis import AnalysisInputError, chi2_power, chi2_sample_size, power_analysis


def test_thesis_parameters_df4_give_133_observations():
    n, exact = chi2_sample_size(0.3, df=4, alpha=0.05, power=0.8)
    assert n == 133
    sm = GofChisquarePower().solve_power(
        effect_size=0.3, nobs=None, alpha=0.05, power=0.8, n_bins=5
    )
    assert exact == pytest.approx(sm, rel=1e-6)
    assert math.ceil(sm) == 133
    crit = stats.chi2.ppf(0.95, 4)
    assert stats.ncx2.sf(crit, 4, 133 * 0.09) >= 0.8 > stats.ncx2.sf(crit, 4, 132 * 0.09)


def test_power_analysis_defaults():
    result = power_analysis()
    gof, ind = result.goodness_of_fit, result.independence
    assert (gof.df, gof.observations, gof.subjects) == (4, 133, math.ceil(133 / 15))
    assert gof.subjects == 9
    assert (ind.df, ind.observations, ind.subjects) == (16, 215, 15)
    sm = GofChisquarePower()
    assert ind.observations_exact == pytest.approx(
        sm.solve_power(effect_size=0.3, nobs=None, alpha=0.05, power=0.8, n_bins=17), rel=1e-6
    )
    # the thesis's finished pilot study: 75 observations
    assert gof.achieved_power == pytest.approx(sm.power(0.3, 75, 0.05, n_bins=5))
    assert ind.achieved_power == pytest.approx(sm.power(0.3, 75, 0.05, n_bins=17))
    assert gof.achieved_power == pytest.approx(0.523, abs=1e-3)
    assert ind.achieved_power == pytest.approx(0.293, abs=1e-3)
    # the thesis's 15 subjects x 15 answers
    assert result.thesis_power_goodness_of_fit == pytest.approx(0.966, abs=1e-3)
    assert result.thesis_power_independence == pytest.approx(0.825, abs=1e-3)
    assert gof.critical == pytest.approx(9.488, abs=1e-3)
    assert ind.critical == pytest.approx(26.296, abs=1e-3)


@settings(max_examples=40, deadline=None)
@given(
    w=st.floats(0.1, 1.0),
    df=st.integers(1, 24),
    alpha=st.sampled_from([0.01, 0.05, 0.1]),
    power=st.floats(0.5, 0.95),
)
def test_sample_size_is_the_smallest_n_reaching_the_power(w, df, alpha, power):
    n, exact = chi2_sample_size(w, df, alpha, power)
    assert chi2_power(n, w, df, alpha) >= power
    assert n == 1 or chi2_power(n - 1, w, df, alpha) < power
    sm = GofChisquarePower().power(w, n, alpha, n_bins=df + 1)
    assert chi2_power(n, w, df, alpha) == pytest.approx(sm, rel=1e-9)
    assert n - 1 < exact <= n + 1e-6


def test_bad_parameters():
    with pytest.raises(AnalysisInputError, match="effect"):
        power_analysis(effect=0)
    with pytest.raises(AnalysisInputError, match="alpha"):
        power_analysis(alpha=1.5)
    with pytest.raises(AnalysisInputError, match="categories"):
        power_analysis(categories=1)
    with pytest.raises(AnalysisInputError, match="trials"):
        power_analysis(trials_per_subject=0)
