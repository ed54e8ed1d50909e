"""Hit rates per emotion: Wilson intervals, binomial tests against chance with Holm's correction,
Wagner's (1993) unbiased hit rate and per-subject accuracy with a subject bootstrap."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats

from .chi2 import DEFAULT_DRAWS, DEFAULT_SEED
from .data import EMOTIONS
from .recognition import OVERALL, subject_count_arrays


def wilson_interval(hits, n, alpha: float = 0.05) -> tuple[np.ndarray, np.ndarray]:
    """Wilson score interval(s) for hits out of n at level 1 - alpha (NaN where n = 0)."""
    k = np.asarray(hits, dtype=float)
    m = np.asarray(n, dtype=float)
    z = stats.norm.ppf(1 - alpha / 2)
    with np.errstate(invalid="ignore", divide="ignore"):
        p = k / m
        denom = 1 + z**2 / m
        centre = (p + z**2 / (2 * m)) / denom
        half = z / denom * np.sqrt(p * (1 - p) / m + z**2 / (4 * m**2))
    # at k = 0 and k = n the exact ends are 0 and 1; round-off would leave 1e-17 off them
    low = np.where(m == 0, np.nan, np.where(k == 0, 0.0, np.clip(centre - half, 0, 1)))
    high = np.where(m == 0, np.nan, np.where(k == m, 1.0, np.clip(centre + half, 0, 1)))
    return low, high


def holm(p_values) -> np.ndarray:
    """Holm's step-down adjusted p-values (NaN entries are left out and stay NaN)."""
    p = np.asarray(p_values, dtype=float)
    out = np.full_like(p, np.nan)
    ok = np.flatnonzero(~np.isnan(p))
    m = len(ok)
    if m == 0:
        return out
    order = ok[np.argsort(p[ok], kind="stable")]
    scaled = (m - np.arange(m)) * p[order]
    out[order] = np.minimum(1.0, np.maximum.accumulate(scaled))
    return out


def hit_rates(
    counts: pd.DataFrame, alpha: float = 0.05, chance: float | None = None
) -> pd.DataFrame:
    """Per emitted emotion: hits, n, rate, Wilson interval, one-sided binomial test of
    rate > chance (default 1 / number of answers) and Holm-adjusted p-values; plus ``Overall``
    (its test is not part of the Holm family)."""
    counts = counts.reindex(index=list(EMOTIONS), columns=list(EMOTIONS), fill_value=0)
    table = counts.to_numpy(dtype="int64")
    chance = 1.0 / table.shape[1] if chance is None else chance
    hits = np.append(np.diag(table), np.trace(table))
    n = np.append(table.sum(axis=1), table.sum())
    low, high = wilson_interval(hits, n, alpha)
    p = np.array(
        [
            stats.binomtest(int(k), int(m), chance, alternative="greater").pvalue if m else np.nan
            for k, m in zip(hits, n, strict=True)
        ]
    )
    adjusted = np.append(holm(p[:-1]), p[-1])
    with np.errstate(invalid="ignore", divide="ignore"):
        rate = hits / n
    frame = pd.DataFrame(
        {
            "hits": hits,
            "n": n,
            "rate": rate,
            "wilson_low": low,
            "wilson_high": high,
            "chance": chance,
            "p_value": p,
            "p_holm": adjusted,
            "significant": adjusted < alpha,
        },
        index=pd.Index(list(EMOTIONS) + [OVERALL], name="emitted"),
    )
    return frame


def unbiased_hit_rates(counts: pd.DataFrame) -> pd.DataFrame:
    """Wagner's (1993) unbiased hit rate Hu = hits^2 / (row total x column total) per emotion,
    with the chance proportion p_c = row total x column total / n^2 it is compared with."""
    counts = counts.reindex(index=list(EMOTIONS), columns=list(EMOTIONS), fill_value=0)
    table = counts.to_numpy(dtype=float)
    n = table.sum()
    hits = np.diag(table)
    rows, cols = table.sum(axis=1), table.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        hu = np.where(hits > 0, hits**2 / (rows * cols), np.where(rows > 0, 0.0, np.nan))
        pc = rows * cols / n**2
    return pd.DataFrame(
        {
            "hits": hits.astype("int64"),
            "row_total": rows.astype("int64"),
            "column_total": cols.astype("int64"),
            "hu": hu,
            "chance": pc,
            "hu_minus_chance": hu - pc,
        },
        index=pd.Index(list(EMOTIONS), name="emitted"),
    )


def subject_unbiased_hit_rates(responses: pd.DataFrame) -> pd.DataFrame:
    """Wagner's test across subjects: per emotion the mean of each subject's Hu and p_c and a
    paired t-test of arcsin(sqrt(Hu)) against arcsin(sqrt(p_c)) (NaN if it cannot be done)."""
    _, tables = subject_count_arrays(responses)
    hits = np.diagonal(tables, axis1=1, axis2=2).astype(float)
    rows, cols = tables.sum(axis=2).astype(float), tables.sum(axis=1).astype(float)
    n = tables.sum(axis=(1, 2)).astype(float)[:, None]
    with np.errstate(invalid="ignore", divide="ignore"):
        hu_all = np.where(hits > 0, hits**2 / (rows * cols), 0.0)
        pc_all = rows * cols / n**2
    out = []
    for e, emotion in enumerate(EMOTIONS):
        seen = rows[:, e] > 0
        # a canonical order of subjects, so that relabelling them cannot change the round-off
        order = np.lexsort((pc_all[seen, e], hu_all[seen, e]))
        hu, pc = hu_all[seen, e][order], pc_all[seen, e][order]
        t = p = np.nan
        if len(hu) >= 2:
            a, b = np.arcsin(np.sqrt(hu)), np.arcsin(np.sqrt(pc))
            if np.ptp(a - b) > 0:
                res = stats.ttest_rel(a, b, alternative="greater")
                t, p = float(res.statistic), float(res.pvalue)
        out.append(
            {
                "emitted": emotion,
                "subjects": len(hu),
                "mean_hu": math.fsum(hu) / len(hu) if len(hu) else np.nan,
                "mean_chance": math.fsum(pc) / len(pc) if len(pc) else np.nan,
                "t": t,
                "p_value": p,
            }
        )
    return pd.DataFrame(out).set_index("emitted")


@dataclass(frozen=True)
class SubjectAccuracy:
    """Per-subject accuracy and a bootstrap over subjects (answers of a subject stay together)."""

    per_subject: pd.DataFrame
    """Index subject; columns ``hits``, ``n``, ``accuracy``."""
    accuracy: float
    """Pooled accuracy: all hits / all answers."""
    mean_accuracy: float
    """Mean of the subjects' accuracies."""
    ci_low: float
    """Lower end of the percentile bootstrap interval of the pooled accuracy."""
    ci_high: float
    """Upper end of the percentile bootstrap interval of the pooled accuracy."""
    per_emotion: pd.DataFrame
    """Index emotions and ``Overall``: ``rate``, subject-bootstrap ``boot_low``, ``boot_high``."""
    alpha: float
    """Level of the intervals."""
    draws: int
    """Bootstrap resamples of the subjects."""
    seed: int
    """Seed of the resampling."""


def subject_accuracy(
    responses: pd.DataFrame,
    alpha: float = 0.05,
    draws: int = DEFAULT_DRAWS,
    seed: int = DEFAULT_SEED,
) -> SubjectAccuracy:
    """Accuracy of each subject, and percentile intervals from resampling whole subjects.

    The resampling is seeded and sees subjects in an order fixed by their answers (not by their
    ids or the row order), so relabelling subjects or shuffling rows gives the same interval.
    """
    subjects, tables = subject_count_arrays(responses)
    hit_e = np.diagonal(tables, axis1=1, axis2=2).astype(float)
    shown_e = tables.sum(axis=2).astype(float)
    per = pd.DataFrame(
        {"hits": hit_e.sum(axis=1).astype("int64"), "n": shown_e.sum(axis=1).astype("int64")},
        index=pd.Index(subjects, name="subject"),
    )
    per["accuracy"] = per["hits"] / per["n"]
    # per subject and emitted emotion: hits and answers, in a canonical order of subjects
    h = np.column_stack([hit_e, hit_e.sum(axis=1)])
    m = np.column_stack([shown_e, shown_e.sum(axis=1)])
    key = np.column_stack([m, h])
    order = np.lexsort(key.T[::-1])
    h, m = h[order], m[order]
    s = len(h)
    rng = np.random.default_rng(seed)
    boot = np.empty((draws, h.shape[1]))
    step = max(1, 1_000_000 // max(s, 1))
    for start in range(0, draws, step):
        k = min(step, draws - start)
        pick = rng.integers(0, s, size=(k, s))
        with np.errstate(invalid="ignore", divide="ignore"):
            boot[start : start + k] = h[pick].sum(axis=1) / m[pick].sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        rate = h.sum(axis=0) / m.sum(axis=0)
    if draws:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # emotions never shown: all NaN
            low = np.nanquantile(boot, alpha / 2, axis=0)
            high = np.nanquantile(boot, 1 - alpha / 2, axis=0)
    else:
        low = high = np.full(h.shape[1], np.nan)
    per_emotion = pd.DataFrame(
        {"rate": rate, "boot_low": low, "boot_high": high},
        index=pd.Index(list(EMOTIONS) + [OVERALL], name="emitted"),
    )
    return SubjectAccuracy(
        per_subject=per,
        accuracy=float(rate[-1]),
        mean_accuracy=math.fsum(per["accuracy"]) / len(per),
        ci_low=float(low[-1]),
        ci_high=float(high[-1]),
        per_emotion=per_emotion,
        alpha=alpha,
        draws=draws,
        seed=seed,
    )
