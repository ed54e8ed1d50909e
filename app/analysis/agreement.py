"""Effect sizes of a recognition matrix: Cramer's V and Cohen's kappa (intended vs perceived)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats

from .data import EMOTIONS


@dataclass(frozen=True)
class CramersV:
    """Cramer's V of the table of emitted by perceived emotion."""

    value: float
    """sqrt(chi2 / (n (min(r, c) - 1))) over non-empty rows and columns; 1 = perfect association."""
    bias_corrected: float
    """Bergsma's (2013) small-sample corrected V."""
    chi2: float
    """Pearson's chi-squared of independence it is computed from."""
    n: int
    """Number of answers."""
    rows: int
    """Non-empty rows (emotions shown)."""
    columns: int
    """Non-empty columns (answers given)."""


@dataclass(frozen=True)
class Kappa:
    """Cohen's kappa between the intended emotion and the answer, with its large-sample SE."""

    kappa: float
    """(p_o - p_e) / (1 - p_e); 1 = every answer correct, 0 = chance agreement."""
    se: float
    """Standard error (Fleiss, Cohen & Everitt 1969), used for the confidence interval."""
    ci_low: float
    """Lower end of the 1 - alpha Wald interval."""
    ci_high: float
    """Upper end of the 1 - alpha Wald interval."""
    se0: float
    """Standard error under H0 kappa = 0, used for the z test."""
    z: float
    """kappa / se0."""
    p_value: float
    """One-sided p-value of z (agreement above chance)."""
    observed_agreement: float
    """p_o: share of correct answers."""
    expected_agreement: float
    """p_e: chance agreement from the margins."""
    n: int
    """Number of answers."""
    alpha: float
    """Level of the interval."""


def _square(counts: pd.DataFrame) -> np.ndarray:
    labels = list(EMOTIONS)
    return counts.reindex(index=labels, columns=labels, fill_value=0).to_numpy(dtype=float)


def cramers_v(counts: pd.DataFrame) -> CramersV:
    """Cramer's V (plain and bias-corrected) of a recognition count matrix."""
    table = counts.to_numpy(dtype=float)
    table = table[table.sum(axis=1) > 0][:, table.sum(axis=0) > 0]
    n = int(table.sum())
    r, c = table.shape
    if n == 0 or min(r, c) < 2:
        nan = float("nan")
        return CramersV(value=nan, bias_corrected=nan, chi2=nan, n=n, rows=r, columns=c)
    expected = np.outer(table.sum(axis=1), table.sum(axis=0)) / n
    chi2 = float(((table - expected) ** 2 / expected).sum())
    phi2 = chi2 / n
    value = float(np.sqrt(phi2 / (min(r, c) - 1)))
    if n > 1:
        phi2c = max(0.0, phi2 - (r - 1) * (c - 1) / (n - 1))
        rc = r - (r - 1) ** 2 / (n - 1)
        cc = c - (c - 1) ** 2 / (n - 1)
        denom = min(rc - 1, cc - 1)
        corrected = float(np.sqrt(phi2c / denom)) if denom > 0 else float("nan")
    else:
        corrected = float("nan")
    return CramersV(value=value, bias_corrected=corrected, chi2=chi2, n=n, rows=r, columns=c)


def cohens_kappa(counts: pd.DataFrame, alpha: float = 0.05) -> Kappa:
    """Cohen's kappa of the square emitted x perceived table, with SE, Wald CI and z test."""
    table = _square(counts)
    n = int(table.sum())
    nan = float("nan")
    if n == 0:
        return Kappa(nan, nan, nan, nan, nan, nan, nan, nan, nan, 0, alpha)
    p = table / n
    rows, cols = p.sum(axis=1), p.sum(axis=0)
    po = float(np.trace(p))
    pe = float(rows @ cols)
    if pe >= 1.0:
        return Kappa(nan, nan, nan, nan, nan, nan, nan, po, pe, n, alpha)
    kappa = (po - pe) / (1 - pe)
    # Fleiss, Cohen & Everitt (1969), large-sample variance of kappa-hat
    diag = np.diag(p)
    a = float((diag * (1 - (rows + cols) * (1 - kappa)) ** 2).sum())
    off = p.copy()
    np.fill_diagonal(off, 0.0)
    b = float((1 - kappa) ** 2 * (off * (cols[:, None] + rows[None, :]) ** 2).sum())
    c = (kappa - pe * (1 - kappa)) ** 2
    var = max(0.0, (a + b - c) / ((1 - pe) ** 2 * n))
    var0 = (pe + pe**2 - float((rows * cols * (rows + cols)).sum())) / ((1 - pe) ** 2 * n)
    se, se0 = float(np.sqrt(var)), float(np.sqrt(max(var0, 0.0)))
    zcrit = float(stats.norm.ppf(1 - alpha / 2))
    z = kappa / se0 if se0 > 0 else nan
    return Kappa(
        kappa=float(kappa),
        se=se,
        ci_low=float(kappa - zcrit * se),
        ci_high=float(kappa + zcrit * se),
        se0=se0,
        z=float(z),
        p_value=float(stats.norm.sf(z)) if se0 > 0 else nan,
        observed_agreement=po,
        expected_agreement=pe,
        n=n,
        alpha=alpha,
    )
