"""Recognition (confusion) matrices: emitted emotion by perceived emotion (thesis tables 12, 13)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .data import EMOTIONS, AnalysisInputError

OVERALL = "Overall"
"""Row label of the all-emotions line in per-emotion tables."""


@dataclass(frozen=True)
class RecognitionTable:
    """A recognition matrix: one row per emitted (intended) emotion, one column per answer."""

    label: str
    """Which answers it counts, e.g. ``all blocks``, ``block 2``, ``final block``."""
    counts: pd.DataFrame
    """Answer counts; index emitted, columns perceived, both the five emotions in order."""
    percent: pd.DataFrame
    """Row percentages of ``counts`` (NaN in the row of an emotion never shown)."""

    @property
    def total(self) -> int:
        """Number of answers in the table."""
        return int(self.counts.to_numpy().sum())

    def hit_rates(self) -> pd.Series:
        """Percentage of each emitted emotion recognised as itself, plus ``Overall``."""
        counts = self.counts.to_numpy()
        rows = counts.sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            rates = 100.0 * np.diag(counts) / rows
        overall = 100.0 * np.trace(counts) / counts.sum() if counts.sum() else np.nan
        return pd.Series(
            list(rates) + [overall], index=list(self.counts.index) + [OVERALL], name=self.label
        )

    def rounded(self, decimals: int = 0) -> pd.DataFrame:
        """Row percentages rounded half up, as the thesis prints them (87, 13, 73, 7, ...)."""
        return round_half_up(self.percent, decimals)


def round_half_up(values: pd.DataFrame | pd.Series, decimals: int = 0):
    """Round halves away from zero (86.67 -> 87, 6.5 -> 7), not to even as ``round`` does."""
    scale = 10.0**decimals
    # the small epsilon keeps 2.5 written as 2.4999999 from rounding down
    return np.floor(values * scale + 0.5 + 1e-9) / scale


def emotion_codes(values: pd.Series) -> np.ndarray:
    """Index of each canonical emotion in :data:`EMOTIONS` (validated responses only)."""
    codes = np.asarray(pd.Categorical(values, categories=list(EMOTIONS)).codes, dtype="int64")
    if (codes < 0).any():
        raise AnalysisInputError("responses are not validated; pass them through load_responses")
    return codes


def count_array(responses: pd.DataFrame) -> np.ndarray:
    """The 5 x 5 counts (emitted by perceived) as a numpy array."""
    k = len(EMOTIONS)
    flat = emotion_codes(responses["intended"]) * k + emotion_codes(responses["response"])
    return np.bincount(flat, minlength=k * k).reshape(k, k)


def subject_count_arrays(responses: pd.DataFrame) -> tuple[list[str], np.ndarray]:
    """Subject ids (sorted) and their 5 x 5 count tables, shape (subjects, 5, 5)."""
    k = len(EMOTIONS)
    subjects, index = np.unique(responses["subject"].astype(str).to_numpy(), return_inverse=True)
    flat = emotion_codes(responses["intended"]) * k + emotion_codes(responses["response"])
    counts = np.bincount(index * k * k + flat, minlength=len(subjects) * k * k)
    return [str(s) for s in subjects], counts.reshape(len(subjects), k, k)


def confusion_counts(responses: pd.DataFrame) -> pd.DataFrame:
    """Counts of answers: index emitted (``intended``), columns perceived (``response``)."""
    labels = list(EMOTIONS)
    table = pd.DataFrame(count_array(responses), index=labels, columns=labels, dtype="int64")
    table.index.name = "emitted"
    table.columns.name = "perceived"
    return table


def _percent(counts: pd.DataFrame) -> pd.DataFrame:
    rows = counts.sum(axis=1).replace(0, np.nan)
    return counts.div(rows, axis=0) * 100.0


def table_from_counts(counts: pd.DataFrame, label: str = "all blocks") -> RecognitionTable:
    """A :class:`RecognitionTable` from a count matrix (reindexed to the five emotions)."""
    counts = counts.reindex(index=list(EMOTIONS), columns=list(EMOTIONS), fill_value=0)
    counts = counts.astype("int64")
    counts.index.name, counts.columns.name = "emitted", "perceived"
    return RecognitionTable(label=label, counts=counts, percent=_percent(counts))


def select_block(responses: pd.DataFrame, block: int | str | None) -> pd.DataFrame:
    """Rows of one block: an int, ``"first"`` / ``"final"`` (per subject) or None for all."""
    if block is None:
        return responses
    if block in ("first", "final"):
        grouped = responses.groupby("subject")["block"]
        edge = grouped.transform("min" if block == "first" else "max")
        return responses[responses["block"] == edge]
    if isinstance(block, (int, np.integer)):
        chosen = responses[responses["block"] == int(block)]
        if chosen.empty:
            blocks = ", ".join(str(b) for b in sorted(responses["block"].unique()))
            raise AnalysisInputError(f"no responses in block {block}; blocks present: {blocks}")
        return chosen
    raise AnalysisInputError(f"block must be an int, 'first', 'final' or None, not {block!r}")


def recognition_table(responses: pd.DataFrame, block: int | str | None = None) -> RecognitionTable:
    """Recognition matrix of all blocks (thesis table 12), one block, or each subject's
    ``"final"`` block (thesis table 13) or ``"first"`` block."""
    if block is None:
        label = "all blocks"
    elif isinstance(block, str):
        label = f"{block} block"
    else:
        label = f"block {block}"
    return table_from_counts(confusion_counts(select_block(responses, block)), label)


def block_tables(responses: pd.DataFrame) -> dict[int, RecognitionTable]:
    """One recognition matrix per block number, ascending."""
    return {
        int(b): recognition_table(responses, int(b)) for b in sorted(responses["block"].unique())
    }


@dataclass(frozen=True)
class LearningEffect:
    """Change in hit rate between blocks (percentage points), per emotion and overall."""

    table: pd.DataFrame
    """Index the emotions plus ``Overall``; columns ``first_block``, ``final_block`` and
    ``all_blocks`` (hit rates in %), ``final_minus_first`` and ``final_minus_all`` (points)."""

    note: str = (
        "final_minus_first compares each subject's last block with their first; the thesis "
        "compared the final block with all blocks together (final_minus_all: Neutral -7, "
        "Sad +27)."
    )
    """How to read the two differences."""


def learning_effect(responses: pd.DataFrame) -> LearningEffect:
    """Final-block minus first-block hit rates (and final minus all blocks, as the thesis did)."""
    first = recognition_table(responses, "first").hit_rates()
    final = recognition_table(responses, "final").hit_rates()
    every = recognition_table(responses).hit_rates()
    table = pd.DataFrame(
        {
            "first_block": first,
            "final_block": final,
            "all_blocks": every,
            "final_minus_first": final - first,
            "final_minus_all": final - every,
        }
    )
    table.index.name = "emitted"
    return LearningEffect(table=table)


def stimulus_table(responses: pd.DataFrame, alpha: float = 0.05) -> pd.DataFrame:
    """Per stimulus (e.g. ``happy@0.5`` beside ``happy``, the thesis's intensity study): its
    intended emotion, the counts of each answer, the hit rate and its Wilson interval."""
    from .hits import wilson_interval

    counts = pd.crosstab(responses["stimulus"], responses["response"]).reindex(
        columns=list(EMOTIONS), fill_value=0).astype("int64")
    intended = responses.groupby("stimulus")["intended"].first()
    out = counts.copy()
    out.insert(0, "intended", intended.reindex(counts.index))
    n = counts.sum(axis=1)
    hits = np.array([counts.loc[s, intended[s]] for s in counts.index])
    out["n"] = n
    out["hit_rate"] = hits / n.to_numpy()
    out["wilson_low"], out["wilson_high"] = wilson_interval(hits, n.to_numpy(), alpha)
    out.index.name = "stimulus"
    out.columns.name = None
    return out
