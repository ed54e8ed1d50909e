"""``emogait study``: serve the blind recognition study to subjects."""

from __future__ import annotations

import argparse
from pathlib import Path

from app.cli_args import in_range, whole_number


def register(subparsers) -> None:
    """Add ``study``."""
    p = subparsers.add_parser(
        "study",
        help="serve the blind study (subjects judge gaits; answers go to SQLite)",
        description="Serve the blind recognition study: consent, age and gender, then each "
        "gait once per block in a random order, one answer of five after each. A separate "
        "server from the studio: subjects cannot reach the editor or the results.",
    )
    p.add_argument("--host", default="127.0.0.1",
                   help="interface to bind (default 127.0.0.1; use the lab network's address "
                        "to let a subject's machine in)")
    p.add_argument("--port", type=whole_number(1, 65535), default=8081,
                   help="TCP port (default 8081)")
    p.add_argument("--db", type=Path, default=Path("study_data/study.sqlite"),
                   help="the study database (default study_data/study.sqlite)")
    p.add_argument("--stimuli", default="neutral,happy,sad,angry,fearful",
                   help="comma-separated poses (built-in names or files named after their "
                        "emotion); default the five final poses")
    p.add_argument("--blocks", type=whole_number(1, 20), default=3,
                   help="blocks per subject (default 3)")
    p.add_argument("--seconds", type=in_range(0.0, 600.0), default=12.0,
                   help="how long each gait is shown before the question, s (default 12)")
    p.set_defaults(func=cmd_study)


def cmd_study(args: argparse.Namespace) -> int:
    from app.study.protocol import StudyProtocol, intended_emotion
    from app.study.server import StudyConfig, serve

    stimuli = tuple(s.strip() for s in args.stimuli.split(",") if s.strip())
    for s in stimuli:
        intended_emotion(s)  # a clear error before anything starts
    protocol = StudyProtocol(stimuli=stimuli, blocks=args.blocks, stimulus_seconds=args.seconds)
    serve(StudyConfig(host=args.host, port=args.port, database=args.db, protocol=protocol))
    return 0
