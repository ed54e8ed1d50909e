"""``emogait studio``: start the authoring studio (Viser) on its embedded defaults."""

from __future__ import annotations

import argparse
from pathlib import Path

from app.cli_args import whole_number


def register(subparsers) -> None:
    """Add ``studio``."""
    p = subparsers.add_parser(
        "studio",
        help="start the browser studio (pose authoring, live gait)",
        description="Serve the emogait studio: the robot walking the pose you edit.",
    )
    p.add_argument("--host", default="127.0.0.1",
                   help="interface to bind (default 127.0.0.1: this machine only)")
    p.add_argument("--port", type=whole_number(1, 65535), default=8080,
                   help="TCP port (default 8080)")
    p.add_argument("--data", type=Path, default=Path("study_data"),
                   help="folder for saved poses and study data (default study_data/)")
    p.set_defaults(func=cmd_studio)


def cmd_studio(args: argparse.Namespace) -> int:
    from app.studio import StudioConfig, serve

    serve(StudioConfig(host=args.host, port=args.port, data_dir=args.data))
    return 0
