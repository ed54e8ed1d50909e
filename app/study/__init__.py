"""The studies: the blind recognition study and the feedback study (protocol, storage,
servers). ``protocol``, ``store`` and ``feedback`` are UI-free; ``server`` and
``feedback_server`` serve them.
"""

from app.study.feedback import (
    FEEDBACK_QUESTIONS,
    FEEDBACK_SCHEMA_SQL,
    FeedbackQuestion,
    FeedbackStore,
    validate_form,
)
from app.study.protocol import (
    ANSWERS,
    CONSENT_TEXT,
    StudyProtocol,
    Trial,
    intended_emotion,
    parse_stimulus,
    trial_order,
)
from app.study.store import GENDERS, SESSIONS_SCHEMA_SQL, StudyStore

__all__ = [
    "ANSWERS",
    "FEEDBACK_QUESTIONS",
    "FEEDBACK_SCHEMA_SQL",
    "FeedbackQuestion",
    "FeedbackStore",
    "validate_form",
    "CONSENT_TEXT",
    "GENDERS",
    "SESSIONS_SCHEMA_SQL",
    "StudyProtocol",
    "StudyStore",
    "Trial",
    "intended_emotion",
    "parse_stimulus",
    "trial_order",
]
