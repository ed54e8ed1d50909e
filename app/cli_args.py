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
