"""Chi-squared tests of a recognition matrix: the thesis's test (table 14) and the textbook one."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats

from .data import AnalysisInputError

DEFAULT_DRAWS = 10_000
"""Monte Carlo draws used unless told otherwise."""
DEFAULT_SEED = 20_111
"""Seed of every Monte Carlo draw unless told otherwise (the thesis form's version, 112011)."""


@dataclass(frozen=True)
class ThesisChi2:
    """The thesis's chi-squared test (table 14): expected count = row total / 5 in every cell."""

    observed: pd.DataFrame
    """Observed counts, emitted by perceived (rows never shown are dropped)."""
    expected: pd.DataFrame
    """Expected counts under the thesis's null: each answer equally likely, row total / columns."""
    cells: pd.DataFrame
    """Cell contributions (O - E)^2 / E."""
    statistic: float
    """Sum of the cells (135.33 for the thesis data)."""
    statistic_rounded_cells: float
    """Sum of the cells each rounded to 2 decimals, as the thesis added them (135.29)."""
    df: int
    """Degrees of freedom the thesis used: (rows - 1) x (columns - 1) = 16."""
    alpha: float
    """Significance level."""
    critical: float
    """Chi-squared quantile 1 - alpha at ``df`` (26.296 for alpha 0.05)."""
    p_value: float
    """Upper tail probability of ``statistic`` at ``df``."""
    reject: bool
    """True if ``statistic`` exceeds ``critical``."""
    df_goodness_of_fit: int
    """Degrees of freedom of this null as a goodness-of-fit test per row: rows x (columns - 1)."""
    critical_goodness_of_fit: float
    """Critical value at ``df_goodness_of_fit``."""
    p_value_goodness_of_fit: float
    """p-value at ``df_goodness_of_fit``."""
    mc_p_value: float
    """Monte Carlo p-value: each row redrawn multinomially with equal probabilities."""
    mc_draws: int
    """Number of Monte Carlo tables drawn."""
    seed: int
    """Seed of the Monte Carlo draws."""


@dataclass(frozen=True)
class IndependenceChi2:
    """Pearson's chi-squared test of independence, expected counts from both margins."""

    expected: pd.DataFrame
    """Expected counts row total x column total / n (empty rows and columns dropped)."""
    statistic: float
    """Pearson's statistic, no continuity correction."""
    df: int
    """(non-empty rows - 1) x (non-empty columns - 1)."""
    alpha: float
    """Significance level."""
    critical: float
    """Chi-squared quantile 1 - alpha at ``df``."""
    p_value: float
    """Asymptotic p-value."""
    reject: bool
    """True if ``p_value`` < ``alpha``."""
    min_expected: float
    """Smallest expected count (the asymptotics want about 5 or more)."""
    share_expected_below_5: float
    """Fraction of cells with expected count below 5."""
    mc_p_value: float
    """Monte Carlo permutation p-value: answers shuffled against stimuli, margins fixed."""
    mc_draws: int
    """Number of permutations drawn."""
    seed: int
    """Seed of the permutations."""


def _nonempty_rows(counts: pd.DataFrame) -> pd.DataFrame:
    kept = counts[counts.sum(axis=1) > 0].astype("int64")
    if kept.empty:
        raise AnalysisInputError("the recognition table is empty; there are no responses")
    return kept


def _mc_p(observed: float, simulated: np.ndarray) -> float:
    # tolerance so that ties with the observed table count as "at least as extreme"
    extreme = np.count_nonzero(simulated >= observed - 1e-9 * max(1.0, abs(observed)))
    return float((extreme + 1) / (len(simulated) + 1))


def thesis_chi2(
    counts: pd.DataFrame,
    alpha: float = 0.05,
    draws: int = DEFAULT_DRAWS,
    seed: int = DEFAULT_SEED,
) -> ThesisChi2:
    """The thesis's test: H0 says every answer is equally likely whatever the gait.

    Expected counts are row total / number of answer columns; the statistic is compared with the
    chi-squared distribution at (r - 1)(c - 1) degrees of freedom as in the thesis. Because that
    null fixes the expected counts instead of estimating them, r(c - 1) degrees of freedom
    (``df_goodness_of_fit``) is the textbook choice; the Monte Carlo p-value needs neither.
    """
    observed = _nonempty_rows(counts)
    o = observed.to_numpy(dtype=float)
    r, c = o.shape
    e = np.repeat(o.sum(axis=1, keepdims=True) / c, c, axis=1)
    cells = (o - e) ** 2 / e
    statistic = float(cells.sum())
    df = (r - 1) * (c - 1)
    df_gof = r * (c - 1)
    simulated = np.zeros(draws)
    rng = np.random.default_rng(seed)
    for total, expect in zip(o.sum(axis=1).astype(int), e[:, 0], strict=True):
        draw = rng.multinomial(total, np.full(c, 1.0 / c), size=draws)
        simulated += ((draw - expect) ** 2 / expect).sum(axis=1)
    return ThesisChi2(
        observed=observed,
        expected=pd.DataFrame(e, index=observed.index, columns=observed.columns),
        cells=pd.DataFrame(cells, index=observed.index, columns=observed.columns),
        statistic=statistic,
        statistic_rounded_cells=float(np.round(np.round(cells, 2).sum(), 2)),
        df=df,
        alpha=alpha,
        critical=float(stats.chi2.ppf(1 - alpha, df)) if df else float("nan"),
        p_value=float(stats.chi2.sf(statistic, df)) if df else float("nan"),
        reject=bool(df and statistic > stats.chi2.ppf(1 - alpha, df)),
        df_goodness_of_fit=df_gof,
        critical_goodness_of_fit=float(stats.chi2.ppf(1 - alpha, df_gof)),
        p_value_goodness_of_fit=float(stats.chi2.sf(statistic, df_gof)),
        mc_p_value=_mc_p(statistic, simulated) if draws else float("nan"),
        mc_draws=draws,
        seed=seed,
    )


def _trimmed(counts: pd.DataFrame) -> pd.DataFrame:
    table = _nonempty_rows(counts)
    return table.loc[:, table.sum(axis=0) > 0]


def permutation_tables(
    counts: pd.DataFrame, draws: int, seed: int = DEFAULT_SEED, chunk: int = 2_000_000
):
    """Yield arrays of count tables with the margins of ``counts``, answers shuffled at random.

    Each yielded array has shape (k, rows, columns); ``draws`` tables in all. The result depends
    only on the table (not on the order of the raw responses), so it is reproducible.
    """
    table = counts.to_numpy(dtype="int64")
    r, c = table.shape
    rows = np.repeat(np.arange(r), table.sum(axis=1))
    cols = np.repeat(np.arange(c), table.sum(axis=0))
    n = len(rows)
    rng = np.random.default_rng(seed)
    per = max(1, chunk // max(n, 1))
    done = 0
    while done < draws:
        k = min(per, draws - done)
        shuffled = rng.permuted(np.broadcast_to(cols, (k, n)), axis=1)
        flat = rows * c + shuffled + (np.arange(k) * r * c)[:, None]
        yield np.bincount(flat.ravel(), minlength=k * r * c).reshape(k, r, c)
        done += k


def independence_chi2(
    counts: pd.DataFrame,
    alpha: float = 0.05,
    draws: int = DEFAULT_DRAWS,
    seed: int = DEFAULT_SEED,
) -> IndependenceChi2:
    """Chi-squared test of independence (scipy ``chi2_contingency``, no Yates correction) plus a
    seeded Monte Carlo permutation p-value. Rows and columns with no answers are dropped."""
    table = _trimmed(counts)
    if min(table.shape) < 2:
        raise AnalysisInputError(
            "the independence test needs at least two emotions shown and two answers given; "
            f"this table has {table.shape[0]} shown and {table.shape[1]} answered"
        )
    res = stats.chi2_contingency(table.to_numpy(), correction=False)
    expected = np.asarray(res.expected_freq)
    simulated = []
    for batch in permutation_tables(table, draws, seed):
        simulated.append(((batch - expected) ** 2 / expected).sum(axis=(1, 2)))
    sim = np.concatenate(simulated) if simulated else np.zeros(0)
    df = int(res.dof)
    return IndependenceChi2(
        expected=pd.DataFrame(expected, index=table.index, columns=table.columns),
        statistic=float(res.statistic),
        df=df,
        alpha=alpha,
        critical=float(stats.chi2.ppf(1 - alpha, df)),
        p_value=float(res.pvalue),
        reject=bool(res.pvalue < alpha),
        min_expected=float(expected.min()),
        share_expected_below_5=float((expected < 5).mean()),
        mc_p_value=_mc_p(float(res.statistic), sim) if draws else float("nan"),
        mc_draws=draws,
        seed=seed,
    )
