"""``emogait study``: serve the blind recognition study to subjects."""

from __future__ import annotations

import argparse

from app.cli_args import add_study_server_options, parse_stimuli, whole_number


def register(subparsers) -> None:
    """Add ``study``."""
    p = subparsers.add_parser(
        "study",
        help="serve the blind study (subjects judge gaits; answers go to SQLite)",
        description="Serve the blind recognition study: consent, age and gender, then each "
        "gait once per block in a random order, one answer of five after each. A separate "
        "server from the studio: subjects cannot reach the editor or the results.",
    )
    add_study_server_options(p, 8081, "study_data/study.sqlite",
                             "neutral,happy,sad,angry,fearful", "question")
    p.add_argument("--blocks", type=whole_number(1, 20), default=3,
                   help="blocks per subject (default 3)")
    p.set_defaults(func=cmd_study)


def cmd_study(args: argparse.Namespace) -> int:
    from app.study.protocol import StudyProtocol
    from app.study.server import StudyConfig, serve

    protocol = StudyProtocol(stimuli=parse_stimuli(args.stimuli), blocks=args.blocks,
                             stimulus_seconds=args.seconds)
    serve(StudyConfig(host=args.host, port=args.port, database=args.db, protocol=protocol))
    return 0
