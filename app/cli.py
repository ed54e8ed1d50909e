"""The ``emogait`` command line: one sub-command module per concept.

Each module in ``COMMAND_MODULES`` has ``register(subparsers)`` which adds its sub-commands and
sets ``func`` on their parsers; ``func(args) -> int`` is the exit status.
Bad input (a ValueError or OSError from the library) prints one clear message and exits 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys

COMMAND_MODULES: tuple[str, ...] = (
    "app.cli_pose",
    "app.cli_gait",
    "app.cli_analysis",
    "app.cli_studio",
    "app.cli_study",
    "app.cli_feedback",
)


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser with every sub-command registered."""
    parser = argparse.ArgumentParser(
        prog="emogait", description="Author, run and evaluate emotive quadruped gaits."
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``emogait`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except (ValueError, OSError) as exc:
        print(f"emogait {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
