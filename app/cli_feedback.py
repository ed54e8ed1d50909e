"""``emogait feedback-study`` serves the feedback study; ``emogait feedback`` prints its
summary in the layout of the thesis's table 7. Libraries are imported when a command runs."""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import replace
from pathlib import Path

from app.cli_args import add_study_server_options, parse_stimuli


def register(subparsers) -> None:
    """Add ``feedback-study`` and ``feedback``."""
    p = subparsers.add_parser(
        "feedback-study",
        help="serve the feedback study (subjects are told the emotion and suggest changes)",
        description="Serve the feedback study (the thesis's external pilot study, "
        "quantitative): consent, age and gender, then each gait once in a random order; the "
        "subject is told the emotion and rates each change from -2 to +2 (Same = 0).",
    )
    add_study_server_options(p, 8082, "study_data/feedback.sqlite", "happy,sad,angry,fearful",
                             "form")
    p.set_defaults(func=cmd_feedback_study)

    s = subparsers.add_parser(
        "feedback",
        help="summarise the feedback study as table 7 (the mean suggestion per emotion)",
        description="Per question and told emotion: the word of the scale nearest the mean "
        "rating (the layout of the thesis's table 7), then the means, counts and comments.",
    )
    s.add_argument("db", metavar="DB", type=Path, help="the feedback study's database")
    s.add_argument("--json", action="store_true",
                   help='print {"table": {question: {emotion: word}}, "mean": ..., "n": ...}')
    s.set_defaults(func=cmd_feedback)


def cmd_feedback_study(args: argparse.Namespace) -> int:
    from app.study.feedback_server import FEEDBACK_CONFIG, serve
    from app.study.protocol import StudyProtocol

    protocol = StudyProtocol(stimuli=parse_stimuli(args.stimuli), blocks=1,
                             stimulus_seconds=args.seconds)
    serve(replace(FEEDBACK_CONFIG, host=args.host, port=args.port, database=args.db,
                  protocol=protocol))
    return 0


def _grid(rows: list[list[str]]) -> str:
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip()
                     for r in rows)


def cmd_feedback(args: argparse.Namespace) -> int:
    from app.analysis.feedback import (
        feedback_comments,
        feedback_stats,
        feedback_table,
        feedback_to_dict,
        load_feedback,
    )
    from app.study.feedback import QUESTIONS_BY_KEY

    frame = load_feedback(args.db)
    if args.json:
        print(json.dumps(feedback_to_dict(frame), indent=2))
        return 0
    table = feedback_table(frame)
    emotions = list(table.columns)
    if not emotions:
        print(f"{args.db}: no feedback yet")
        return 0
    stats = feedback_stats(frame)
    subjects = frame["subject"].nunique()
    print(f"Feedback: {subjects} subject(s); nearest word of the mean rating (table 7)\n")
    labels = {k: QUESTIONS_BY_KEY[k].label for k in table.index}
    print(_grid([["", *emotions]] + [[labels[q], *(table.at[q, e] or "-" for e in emotions)]
                                      for q in table.index]))

    def cell(q: str, e: str) -> str:
        m = stats["mean"].at[q, e]
        return "-" if math.isnan(m) else f"{m:+.2f} (n={stats['n'].at[q, e]})"

    print("\nMean rating, -2 .. +2 (answers)\n")
    print(_grid([["", *emotions]] + [[labels[q], *(cell(q, e) for e in emotions)]
                                      for q in table.index]))
    comments = feedback_comments(frame)
    if len(comments):
        print("\nOther comments\n")
        for row in comments.itertuples(index=False):
            print(f"- {row.told_emotion}: {' '.join(row.comment.split())}")
    return 0
