"""Analysis of emotive-gait study responses (thesis chapters 4-6).

Pure numpy / scipy / pandas: importing it never imports viser or any UI module. The feedback
study's summary (table 7) is :mod:`app.analysis.feedback` (not imported here: it reads the
questions from :mod:`app.study.feedback`).
"""

from .agreement import CramersV, Kappa, cohens_kappa, cramers_v
from .chi2 import IndependenceChi2, ThesisChi2, independence_chi2, thesis_chi2
from .data import (
    EMOTIONS,
    RESPONSES_SCHEMA_SQL,
    SYNONYMS,
    AnalysisInputError,
    ResponseSummary,
    create_study_database,
    load_responses,
    normalize_emotion,
    validate_responses,
)
from .hits import (
    SubjectAccuracy,
    hit_rates,
    holm,
    subject_accuracy,
    subject_unbiased_hit_rates,
    unbiased_hit_rates,
    wilson_interval,
)
from .power import PowerAnalysis, PowerResult, chi2_power, chi2_sample_size, power_analysis
from .recognition import (
    LearningEffect,
    RecognitionTable,
    block_tables,
    confusion_counts,
    learning_effect,
    recognition_table,
    round_half_up,
    stimulus_table,
    table_from_counts,
)
from .report import ReportFiles, write_report
from .study import StudyAnalysis, analysis_to_dict, analyze

__all__ = [
    "EMOTIONS",
    "RESPONSES_SCHEMA_SQL",
    "SYNONYMS",
    "AnalysisInputError",
    "CramersV",
    "IndependenceChi2",
    "Kappa",
    "LearningEffect",
    "PowerAnalysis",
    "PowerResult",
    "RecognitionTable",
    "ReportFiles",
    "ResponseSummary",
    "StudyAnalysis",
    "SubjectAccuracy",
    "ThesisChi2",
    "analysis_to_dict",
    "analyze",
    "block_tables",
    "chi2_power",
    "chi2_sample_size",
    "cohens_kappa",
    "confusion_counts",
    "cramers_v",
    "create_study_database",
    "hit_rates",
    "holm",
    "independence_chi2",
    "learning_effect",
    "load_responses",
    "normalize_emotion",
    "power_analysis",
    "recognition_table",
    "round_half_up",
    "stimulus_table",
    "subject_accuracy",
    "subject_unbiased_hit_rates",
    "table_from_counts",
    "thesis_chi2",
    "unbiased_hit_rates",
    "validate_responses",
    "wilson_interval",
    "write_report",
]
