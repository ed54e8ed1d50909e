"""Argument types shared by the sub-commands: each names what it wants in its error."""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable


def _number(text: str, cast: Callable[[str], float], what: str) -> float:
    try:
        value = cast(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not {what}: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
    return value


def in_range(lo: float, hi: float, inclusive: bool = False) -> Callable[[str], float]:
    """A float strictly between ``lo`` and ``hi`` (or within, if inclusive)."""

    def parse(text: str) -> float:
        value = _number(text, float, "a number")
        ok = lo <= value <= hi if inclusive else lo < value < hi
        if not ok:
            raise argparse.ArgumentTypeError(f"must be between {lo:g} and {hi:g}, got {text}")
        return value

    return parse


def positive_float(text: str) -> float:
    """A finite float > 0."""
    value = _number(text, float, "a number")
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
    return value


def whole_number(minimum: int, maximum: int | None = None) -> Callable[[str], int]:
    """An int >= ``minimum`` (and <= ``maximum``)."""

    def parse(text: str) -> int:
        value = int(_number(text, int, "a whole number"))
        if value < minimum or (maximum is not None and value > maximum):
            bound = f"between {minimum} and {maximum}" if maximum is not None else f">= {minimum}"
            raise argparse.ArgumentTypeError(f"must be {bound}, got {text}")
        return value

    return parse


def add_study_server_options(p: argparse.ArgumentParser, port: int, db: str, stimuli: str,
                             what: str) -> None:
    """The options every study server takes: --host, --port, --db, --stimuli, --seconds."""
    from pathlib import Path

    p.add_argument("--host", default="127.0.0.1",
                   help="interface to bind (default 127.0.0.1; use the lab network's address "
                        "to let a subject's machine in)")
    p.add_argument("--port", type=whole_number(1, 65535), default=port,
                   help=f"TCP port (default {port})")
    p.add_argument("--db", type=Path, default=Path(db), help=f"the database (default {db})")
    p.add_argument("--stimuli", default=stimuli,
                   help="comma-separated poses (built-in names or files named after their "
                        f"emotion, optionally @intensity); default {stimuli}")
    p.add_argument("--seconds", type=in_range(0.0, 600.0), default=12.0,
                   help=f"how long each gait is shown before the {what}, s (default 12)")


def parse_stimuli(text: str) -> tuple[str, ...]:
    """The --stimuli list, each checked to name its emotion (a clear error before serving)."""
    from app.study.protocol import intended_emotion

    stimuli = tuple(s.strip() for s in text.split(",") if s.strip())
    for s in stimuli:
        intended_emotion(s)
    return stimuli
