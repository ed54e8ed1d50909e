"""The whole analysis of a study in one call, and its JSON form."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .agreement import CramersV, Kappa, cohens_kappa, cramers_v
from .chi2 import (
    DEFAULT_DRAWS,
    DEFAULT_SEED,
    IndependenceChi2,
    ThesisChi2,
    independence_chi2,
    thesis_chi2,
)
from .data import EMOTIONS, AnalysisInputError, ResponseSummary, load_responses, summarize_responses
from .hits import (
    SubjectAccuracy,
    hit_rates,
    subject_accuracy,
    subject_unbiased_hit_rates,
    unbiased_hit_rates,
)
from .recognition import (
    LearningEffect,
    RecognitionTable,
    block_tables,
    learning_effect,
    recognition_table,
    stimulus_table,
)


@dataclass(frozen=True)
class StudyAnalysis:
    """Every table and test of one study's responses."""

    source: str
    """Where the responses came from (a path, or ``DataFrame``)."""
    summary: ResponseSummary
    """Numbers of answers, subjects, blocks and stimuli."""
    responses: pd.DataFrame
    """The validated, normalised responses the analysis used (see ``validate_responses``)."""
    alpha: float
    """Significance level of tests and 1 - confidence of intervals."""
    draws: int
    """Monte Carlo / bootstrap draws of each resampling procedure."""
    seed: int
    """Seed of every resampling procedure."""
    recognition: RecognitionTable
    """All blocks together (thesis table 12)."""
    recognition_final_block: RecognitionTable
    """Each subject's last block (thesis table 13)."""
    recognition_by_block: dict[int, RecognitionTable]
    """One table per block number."""
    learning: LearningEffect
    """Hit rate changes from the first to the final block."""
    chi2_thesis: ThesisChi2
    """The thesis's chi-squared test (table 14)."""
    chi2_independence: IndependenceChi2 | None
    """The test of independence from the margins (None with fewer than 2 rows or columns)."""
    cramers_v: CramersV
    """Cramer's V of the all-blocks table."""
    kappa: Kappa
    """Cohen's kappa between intended emotion and answer."""
    hit_rates: pd.DataFrame
    """Per emotion: rate, Wilson interval, binomial test against chance, Holm."""
    unbiased_hit_rates: pd.DataFrame
    """Per emotion: Wagner's Hu and its chance proportion."""
    unbiased_hit_rates_by_subject: pd.DataFrame
    """Per emotion: subjects' mean Hu and p_c and Wagner's paired t-test."""
    subject_accuracy: SubjectAccuracy
    """Per-subject accuracy and subject-bootstrap intervals."""
    by_stimulus: pd.DataFrame
    """Per stimulus (several may share an emotion, e.g. at other intensities): intended
    emotion, answer counts, hit rate and Wilson interval."""


def analyze(
    source: str | Path | pd.DataFrame,
    alpha: float = 0.05,
    draws: int = DEFAULT_DRAWS,
    seed: int = DEFAULT_SEED,
) -> StudyAnalysis:
    """Load (if needed) and analyse responses: recognition tables, tests, effect sizes."""
    if not 0 < alpha < 1:
        raise AnalysisInputError(f"alpha must be between 0 and 1, got {alpha}")
    if draws < 0:
        raise AnalysisInputError(f"draws must be >= 0, got {draws}")
    responses = load_responses(source)
    overall = recognition_table(responses)
    counts = overall.counts
    try:
        independence = independence_chi2(counts, alpha, draws, seed)
    except AnalysisInputError:
        independence = None
    return StudyAnalysis(
        source="DataFrame" if isinstance(source, pd.DataFrame) else str(source),
        summary=summarize_responses(responses),
        responses=responses,
        alpha=alpha,
        draws=draws,
        seed=seed,
        recognition=overall,
        recognition_final_block=recognition_table(responses, "final"),
        recognition_by_block=block_tables(responses),
        learning=learning_effect(responses),
        chi2_thesis=thesis_chi2(counts, alpha, draws, seed),
        chi2_independence=independence,
        cramers_v=cramers_v(counts),
        kappa=cohens_kappa(counts, alpha),
        hit_rates=hit_rates(counts, alpha),
        unbiased_hit_rates=unbiased_hit_rates(counts),
        unbiased_hit_rates_by_subject=subject_unbiased_hit_rates(responses),
        subject_accuracy=subject_accuracy(responses, alpha, draws, seed),
        by_stimulus=stimulus_table(responses, alpha),
    )


def to_jsonable(value):
    """Plain JSON types: frames become {row: {column: value}}, NaN becomes None."""
    if isinstance(value, pd.DataFrame):
        return {
            str(row): {str(col): to_jsonable(v) for col, v in values.items()}
            for row, values in value.to_dict(orient="index").items()
        }
    if isinstance(value, pd.Series):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: to_jsonable(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, dict):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_jsonable(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return None if math.isnan(value) or math.isinf(value) else float(value)
    return value


def _table(table: RecognitionTable) -> dict:
    return {"percent": to_jsonable(table.percent), "counts": to_jsonable(table.counts)}


def analysis_to_dict(result: StudyAnalysis) -> dict:
    """The JSON object ``emogait analyze --json`` prints (keys: see README.md)."""
    thesis = to_jsonable(result.chi2_thesis)
    return {
        "source": result.source,
        "alpha": result.alpha,
        "draws": result.draws,
        "seed": result.seed,
        "emotions": list(EMOTIONS),
        "n_responses": result.summary.responses,
        "n_subjects": result.summary.subjects,
        "blocks": list(result.summary.blocks),
        "stimuli": list(result.summary.stimuli),
        "recognition": to_jsonable(result.recognition.percent),
        "recognition_counts": to_jsonable(result.recognition.counts),
        "recognition_final_block": to_jsonable(result.recognition_final_block.percent),
        "recognition_final_block_counts": to_jsonable(result.recognition_final_block.counts),
        "recognition_by_block": {str(b): _table(t) for b, t in result.recognition_by_block.items()},
        "learning_effect": to_jsonable(result.learning.table),
        "chi2_thesis": thesis,
        "chi2_independence": to_jsonable(result.chi2_independence),
        "cramers_v": to_jsonable(result.cramers_v),
        "kappa": to_jsonable(result.kappa),
        "hit_rates": to_jsonable(result.hit_rates),
        "unbiased_hit_rates": to_jsonable(result.unbiased_hit_rates),
        "unbiased_hit_rates_by_subject": to_jsonable(result.unbiased_hit_rates_by_subject),
        "subject_accuracy": to_jsonable(result.subject_accuracy),
        "recognition_by_stimulus": to_jsonable(result.by_stimulus),
    }
