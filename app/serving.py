"""Running a server in the foreground until Ctrl-C (the studio and the study servers)."""

from __future__ import annotations

import time
from collections.abc import Callable


def run_until_interrupted(message: str, stop: Callable[[], None]) -> None:
    """Print ``message``, block until Ctrl-C, then call ``stop``."""
    print(f"{message} (Ctrl-C stops)")
    try:
        while True:
            time.sleep(1.0)
    except KeyboardInterrupt:
        pass
    finally:
        stop()
