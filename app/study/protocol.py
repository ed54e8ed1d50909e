"""The blind study of the thesis (internal pilot study): blocks of every gait in a random
order, one answer per gait out of five emotions. Pure: no UI, no storage."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.analysis.data import EMOTIONS, normalize_emotion

ANSWERS: tuple[str, ...] = ("Happy", "Angry", "Sad", "Fear", "Neutral")
"""The answers in the order of the thesis's form (figure 24)."""

CONSENT_TEXT = """**Robot emotions**

This study explores whether a robot can show emotions through the way it walks. The robot
will walk several times, each time trying to show one emotion. After each walk, mark the
emotion you think it is trying to show; you may mark the same emotion more than once. The
walks are shown in blocks, in a different order each block.

Only your age and gender are recorded, with your answers; nothing identifies you. You may stop
at any time. By pressing **I agree** you confirm that you are over 18, have unimpaired
(or corrected) vision, and agree that your answers are used for research."""
"""The cover letter shown before the study (after the thesis's figure 23)."""


@dataclass(frozen=True)
class StudyProtocol:
    """What a blind session shows and asks."""

    stimuli: tuple[str, ...] = ("neutral", "happy", "sad", "angry", "fearful")
    """Stimulus ids: built-in pose names or pose files, each shown once per block, optionally
    at an intensity (``happy@0.5``, ``happy@1.5``)."""
    blocks: int = 3
    """Number of blocks (the thesis: 3)."""
    stimulus_seconds: float = 12.0
    """How long each gait is shown before the answer buttons appear, s."""

    def __post_init__(self) -> None:
        if not self.stimuli or len(set(self.stimuli)) != len(self.stimuli):
            raise ValueError("stimuli must be a non-empty list of distinct names")
        if not 1 <= self.blocks <= 20:
            raise ValueError(f"blocks must be between 1 and 20, got {self.blocks}")
        if not (0 < self.stimulus_seconds <= 600):
            raise ValueError("stimulus_seconds must be between 0 and 600 seconds")

    @property
    def trials_per_subject(self) -> int:
        """Answers each subject gives."""
        return self.blocks * len(self.stimuli)


@dataclass(frozen=True)
class Trial:
    """One gait shown to one subject."""

    index: int
    """0-based position in the session."""
    block: int
    """Block number, 1-based."""
    position: int
    """Position within the block, 1-based."""
    stimulus: str
    """Stimulus id (never shown to the subject)."""


def trial_order(protocol: StudyProtocol, seed: int) -> tuple[Trial, ...]:
    """Every stimulus once per block, each block in its own random order (seeded)."""
    rng = np.random.default_rng(seed)
    trials, k = [], 0
    for block in range(1, protocol.blocks + 1):
        for pos, i in enumerate(rng.permutation(len(protocol.stimuli)), start=1):
            trials.append(Trial(k, block, pos, protocol.stimuli[int(i)]))
            k += 1
    return tuple(trials)


def parse_stimulus(stimulus: str) -> tuple[str, float]:
    """``pose[@intensity]`` -> (pose name or file, intensity): ``happy@0.5`` is the happy pose
    at half its deviation from neutral (the thesis's subtle and emphatic displays)."""
    pose, _, tail = stimulus.partition("@")
    if not tail:
        return pose, 1.0
    try:
        intensity = float(tail)
    except ValueError:
        raise ValueError(f"stimulus {stimulus!r}: the intensity after @ must be a number, "
                         "e.g. happy@0.5") from None
    if not (np.isfinite(intensity) and 0 <= intensity <= 3):
        raise ValueError(f"stimulus {stimulus!r}: the intensity must be between 0 and 3")
    return pose, intensity


def intended_emotion(stimulus: str) -> str:
    """The emotion a stimulus is designed to show, from its name (``fearful`` -> Fear)."""
    name = parse_stimulus(stimulus)[0].rsplit("/", 1)[-1].removesuffix(".json").split("-")[0]
    emotion = normalize_emotion(name)
    if emotion is None:
        raise ValueError(f"cannot tell which of {EMOTIONS} the stimulus {stimulus!r} shows; "
                         "name it after its emotion (e.g. happy, sad-2.json)")
    return emotion
