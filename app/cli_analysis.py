"""``emogait analyze`` and ``emogait power``: the study statistics on the command line.

The analysis library is imported when a command runs, so building the parser stays cheap.
"""

from __future__ import annotations

import argparse
import json
import sys

from app.cli_args import in_range, positive_float, whole_number


def register(subparsers) -> None:
    """Add the ``analyze`` and ``power`` sub-commands."""
    analyze = subparsers.add_parser(
        "analyze",
        help="analyse study responses (recognition tables, chi-squared, kappa, hit rates)",
        description="Analyse the responses of an emotive-gait study: a study SQLite database "
        "or a CSV with columns subject, block, position, stimulus, response (optional intended).",
    )
    analyze.add_argument("source", metavar="SOURCE", help="study database (.sqlite) or CSV file")
    analyze.add_argument("--json", action="store_true", help="print one JSON object")
    analyze.add_argument(
        "--out", metavar="DIR", help="write report.md, report.html, PNG figures and CSV tables"
    )
    analyze.add_argument(
        "--alpha",
        type=in_range(0.0, 1.0),
        default=0.05,
        metavar="A",
        help="significance level; intervals are 1 - A (default 0.05)",
    )
    analyze.add_argument(
        "--draws",
        type=whole_number(0),
        default=10_000,
        metavar="N",
        help="Monte Carlo and bootstrap draws (default 10000)",
    )
    analyze.add_argument(
        "--seed", type=int, default=20_111, metavar="S", help="seed of all resampling"
    )
    analyze.set_defaults(func=run_analyze)

    power = subparsers.add_parser(
        "power",
        help="sample size / power of the chi-squared recognition test (thesis chapter 6)",
        description="Observations and subjects a chi-squared recognition test needs "
        "(noncentral chi-squared), and the power of a finished study.",
    )
    power.add_argument(
        "--effect",
        type=positive_float,
        default=0.3,
        metavar="W",
        help="Cohen's w (default 0.3, 'medium')",
    )
    power.add_argument(
        "--alpha", type=in_range(0.0, 1.0), default=0.05, metavar="A", help="significance (0.05)"
    )
    power.add_argument(
        "--power", type=in_range(0.0, 1.0), default=0.8, metavar="P", help="target power (0.8)"
    )
    power.add_argument(
        "--categories",
        type=whole_number(2),
        default=5,
        metavar="K",
        help="answer categories (default 5 emotions): df = K - 1, and (K - 1)^2 for the table",
    )
    power.add_argument(
        "--trials-per-subject",
        type=whole_number(1),
        default=15,
        metavar="T",
        help="answers per subject (default 15 = 3 blocks x 5 gaits)",
    )
    power.add_argument(
        "--achieved-n",
        type=whole_number(1),
        default=75,
        metavar="N",
        help="observations of a finished study to report the power of (default 75, the thesis)",
    )
    power.add_argument("--json", action="store_true", help="print one JSON object")
    power.set_defaults(func=run_power)


def _fmt_table(frame, digits: int = 1) -> str:
    return frame.to_string(float_format=lambda v: f"{v:.{digits}f}")


def run_analyze(args: argparse.Namespace) -> int:
    """Run ``emogait analyze``; raises ValueError (AnalysisInputError) on bad input."""
    from app.analysis import analysis_to_dict, analyze, round_half_up, write_report

    result = analyze(args.source, alpha=args.alpha, draws=args.draws, seed=args.seed)
    files = write_report(result, args.out) if args.out else None
    if args.json:
        print(json.dumps(analysis_to_dict(result), indent=2, allow_nan=False))
        if files:
            print(f"report written to {files.html}", file=sys.stderr)
        return 0
    s, t, ind = result.summary, result.chi2_thesis, result.chi2_independence
    k, v, acc = result.kappa, result.cramers_v, result.subject_accuracy
    level = f"{1 - result.alpha:.0%}"
    lines = [
        f"{s.responses} answers from {s.subjects} subjects, blocks {', '.join(map(str, s.blocks))}",
        "",
        "Recognition, all blocks (row %; rows emitted, columns perceived):",
        _fmt_table(round_half_up(result.recognition.percent, 1)),
        "",
        "Recognition, final block (row %):",
        _fmt_table(round_half_up(result.recognition_final_block.percent, 1)),
        "",
        "Learning effect (hit rate %, points):",
        _fmt_table(result.learning.table),
        "",
        f"Thesis chi-squared (expected = row total / 5): {t.statistic:.2f} "
        f"(rounded cells {t.statistic_rounded_cells:.2f}), df {t.df}, critical "
        f"{t.critical:.3f} at alpha {t.alpha}, p = {t.p_value:.3g} -> "
        f"{'reject' if t.reject else 'do not reject'} H0; Monte Carlo p = {t.mc_p_value:.3g}",
    ]
    if ind is not None:
        lines.append(
            f"Independence chi-squared: {ind.statistic:.2f}, df {ind.df}, p = {ind.p_value:.3g}; "
            f"permutation p = {ind.mc_p_value:.3g}; min expected {ind.min_expected:.2f}"
        )
    lines += [
        f"Cramer's V = {v.value:.3f} (bias-corrected {v.bias_corrected:.3f}); Cohen's kappa = "
        f"{k.kappa:.3f} [{k.ci_low:.3f}, {k.ci_high:.3f}] ({level})",
        "",
        f"Hit rates ({level} Wilson, binomial vs chance, Holm):",
        result.hit_rates.to_string(float_format=lambda x: f"{x:.3g}"),
        "",
        "Unbiased hit rates (Wagner 1993):",
        result.unbiased_hit_rates.to_string(float_format=lambda x: f"{x:.3f}"),
        "",
        f"Accuracy {acc.accuracy:.3f}, {level} subject bootstrap [{acc.ci_low:.3f}, "
        f"{acc.ci_high:.3f}]",
    ]
    if files:
        lines += ["", f"report written to {files.html} and {files.markdown}"]
    print("\n".join(lines))
    return 0


def power_to_dict(result) -> dict:
    """The JSON object of ``emogait power --json``."""
    gof, ind = result.goodness_of_fit, result.independence
    claimed = result.thesis_subjects * gof.trials_per_subject
    return {
        "observations": gof.observations,
        "subjects": gof.subjects,
        "df": gof.df,
        "test": gof.test,
        "effect": gof.effect,
        "alpha": gof.alpha,
        "power": gof.power,
        "categories": gof.df + 1,
        "trials_per_subject": gof.trials_per_subject,
        "observations_exact": gof.observations_exact,
        "critical": gof.critical,
        "achieved_n": gof.achieved_n,
        "achieved_power": gof.achieved_power,
        "independence": {
            "test": ind.test,
            "df": ind.df,
            "observations": ind.observations,
            "subjects": ind.subjects,
            "observations_exact": ind.observations_exact,
            "critical": ind.critical,
            "achieved_power": ind.achieved_power,
        },
        "thesis_claim": {
            "subjects": result.thesis_subjects,
            "observations": claimed,
            "power_goodness_of_fit": result.thesis_power_goodness_of_fit,
            "power_independence": result.thesis_power_independence,
        },
        "method": "scipy.stats.ncx2: power = P(ncx2(df, n w^2) > chi2_(1-alpha)(df))",
    }


def run_power(args: argparse.Namespace) -> int:
    """Run ``emogait power``."""
    from app.analysis import power_analysis

    result = power_analysis(
        effect=args.effect,
        alpha=args.alpha,
        power=args.power,
        categories=args.categories,
        trials_per_subject=args.trials_per_subject,
        achieved_n=args.achieved_n,
    )
    if args.json:
        print(json.dumps(power_to_dict(result), indent=2, allow_nan=False))
        return 0
    lines = []
    for r in (result.goodness_of_fit, result.independence):
        lines.append(
            f"{r.test} (df = {r.df}): {r.observations} observations -> {r.subjects} subjects of "
            f"{r.trials_per_subject} answers (w = {r.effect}, power {r.power}, alpha {r.alpha}; "
            f"exact n = {r.observations_exact:.2f}); {r.achieved_n} observations give power "
            f"{r.achieved_power:.3f}"
        )
    gof = result.goodness_of_fit
    lines.append(
        f"The thesis's {result.thesis_subjects} subjects x {gof.trials_per_subject} answers = "
        f"{result.thesis_subjects * gof.trials_per_subject} observations: power "
        f"{result.thesis_power_goodness_of_fit:.3f} at df = {gof.df}, "
        f"{result.thesis_power_independence:.3f} at df = {result.independence.df}."
    )
    lines.append("Answers of one subject are not independent: treat these as lower bounds.")
    print("\n".join(lines))
    return 0
