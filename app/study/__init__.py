"""The studies: the blind recognition study (protocol, storage, server).

``app.study.protocol`` and ``app.study.store`` are UI-free; ``app.study.server`` serves it.
"""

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
