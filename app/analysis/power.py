"""Sample size and power of the chi-squared test of a recognition study (thesis chapter 6).

Power of a chi-squared test with effect size Cohen's w after n observations is
P(chi2'(df, n w^2) > chi2_{1-alpha}(df)), the noncentral chi-squared upper tail (scipy ``ncx2``).
It treats every answer as an independent observation, which answers of one subject are not.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from scipy import optimize, stats

from .data import AnalysisInputError

THESIS_SUBJECTS = 15
"""Subjects the thesis (chapter 6) says a study with w = 0.3, power 0.8, alpha 0.05 needs."""


@dataclass(frozen=True)
class PowerResult:
    """Observations and subjects one chi-squared test needs, and the power of a given study."""

    test: str
    """Which test: goodness of fit over K answers, or the K x K independence table."""
    df: int
    """Degrees of freedom of the test."""
    effect: float
    """Cohen's w (0.1 small, 0.3 medium, 0.5 large)."""
    alpha: float
    """Significance level."""
    power: float
    """Target power."""
    critical: float
    """Critical value chi2_{1-alpha}(df)."""
    observations_exact: float
    """n solving power(n) = target exactly (not a whole number)."""
    observations: int
    """Smallest whole number of observations reaching the target power."""
    trials_per_subject: int
    """Answers each subject gives (the thesis: 3 blocks x 5 gaits = 15)."""
    subjects: int
    """ceil(observations / trials_per_subject)."""
    achieved_n: int | None
    """Observations of a finished study whose power is reported (the thesis pilot: 75)."""
    achieved_power: float | None
    """Power of that study to detect ``effect`` at ``alpha``."""


@dataclass(frozen=True)
class PowerAnalysis:
    """The power calculation of thesis chapter 6 under both readings of its test."""

    goodness_of_fit: PowerResult
    """df = K - 1: "five emotions" read as a goodness-of-fit test over the K answers."""
    independence: PowerResult
    """df = (K - 1)^2: the K x K table the thesis actually tested (it used df = 16)."""
    thesis_subjects: int
    """Subjects the thesis recommends (15)."""
    thesis_power_goodness_of_fit: float
    """Power of that many subjects x ``trials_per_subject`` answers at df = K - 1."""
    thesis_power_independence: float
    """Power of that many subjects x ``trials_per_subject`` answers at df = (K - 1)^2."""


def chi2_power(n: float, effect: float, df: int, alpha: float = 0.05) -> float:
    """Power of a chi-squared test with ``df`` degrees of freedom after n observations."""
    critical = stats.chi2.ppf(1 - alpha, df)
    return float(stats.ncx2.sf(critical, df, n * effect**2))


def chi2_sample_size(
    effect: float, df: int, alpha: float = 0.05, power: float = 0.8
) -> tuple[int, float]:
    """Observations needed: (smallest whole n with power >= target, exact real solution)."""
    _check(effect=effect, alpha=alpha, power=power, df=df)
    if power <= alpha:
        return 1, 0.0

    def gap(n: float) -> float:
        return chi2_power(n, effect, df, alpha) - power

    high = 1.0
    while gap(high) < 0:
        high *= 2.0
    exact = float(optimize.brentq(gap, 0.0, high, xtol=1e-10, rtol=1e-12))
    whole = max(1, math.ceil(exact - 1e-9))
    while chi2_power(whole, effect, df, alpha) < power:  # guard against round-off
        whole += 1
    return whole, exact


def _check(**values: float) -> None:
    if "effect" in values and not values["effect"] > 0:
        raise AnalysisInputError(f"effect size w must be > 0, got {values['effect']}")
    for name in ("alpha", "power"):
        if name in values and not 0 < values[name] < 1:
            raise AnalysisInputError(f"{name} must be between 0 and 1, got {values[name]}")
    if "df" in values and not values["df"] >= 1:
        raise AnalysisInputError(f"degrees of freedom must be >= 1, got {values['df']}")


def power_result(
    test: str,
    df: int,
    effect: float = 0.3,
    alpha: float = 0.05,
    power: float = 0.8,
    trials_per_subject: int = 15,
    achieved_n: int | None = None,
) -> PowerResult:
    """Sample size (observations and subjects) and achieved power of one chi-squared test."""
    if trials_per_subject < 1:
        raise AnalysisInputError(f"trials per subject must be >= 1, got {trials_per_subject}")
    if achieved_n is not None and achieved_n < 1:
        raise AnalysisInputError(f"achieved n must be >= 1 observations, got {achieved_n}")
    whole, exact = chi2_sample_size(effect, df, alpha, power)
    return PowerResult(
        test=test,
        df=df,
        effect=effect,
        alpha=alpha,
        power=power,
        critical=float(stats.chi2.ppf(1 - alpha, df)),
        observations_exact=exact,
        observations=whole,
        trials_per_subject=trials_per_subject,
        subjects=math.ceil(whole / trials_per_subject),
        achieved_n=achieved_n,
        achieved_power=None if achieved_n is None else chi2_power(achieved_n, effect, df, alpha),
    )


def power_analysis(
    effect: float = 0.3,
    alpha: float = 0.05,
    power: float = 0.8,
    categories: int = 5,
    trials_per_subject: int = 15,
    achieved_n: int | None = 75,
) -> PowerAnalysis:
    """Thesis chapter 6 redone: w = 0.3, power 0.8, alpha 0.05, K = 5 emotions, T = 15."""
    if categories < 2:
        raise AnalysisInputError(f"need at least 2 answer categories, got {categories}")
    k = categories
    gof = power_result(
        f"goodness of fit over {k} answers",
        k - 1,
        effect,
        alpha,
        power,
        trials_per_subject,
        achieved_n,
    )
    ind = power_result(
        f"{k}x{k} independence table",
        (k - 1) ** 2,
        effect,
        alpha,
        power,
        trials_per_subject,
        achieved_n,
    )
    claimed = THESIS_SUBJECTS * trials_per_subject
    return PowerAnalysis(
        goodness_of_fit=gof,
        independence=ind,
        thesis_subjects=THESIS_SUBJECTS,
        thesis_power_goodness_of_fit=chi2_power(claimed, effect, k - 1, alpha),
        thesis_power_independence=chi2_power(claimed, effect, (k - 1) ** 2, alpha),
    )
