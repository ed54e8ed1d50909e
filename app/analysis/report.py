"""Write an analysis to a directory: Markdown and HTML reports, PNG figures, one CSV per table."""

from __future__ import annotations

from dataclasses import dataclass, fields
from html import escape
from pathlib import Path

import numpy as np
import pandas as pd

from .figures import heatmap_png, heatmap_svg, hit_rate_png, hit_rate_svg, write_png
from .recognition import RecognitionTable
from .study import StudyAnalysis


@dataclass(frozen=True)
class ReportFiles:
    """Paths of everything :func:`write_report` wrote."""

    directory: Path
    """The output directory."""
    markdown: Path
    """``report.md`` (figures linked as PNG files)."""
    html: Path
    """``report.html``, self-contained (figures inline as SVG)."""
    figures: tuple[Path, ...]
    """PNG figures: the recognition heat maps and the hit rates."""
    tables: tuple[Path, ...]
    """One CSV per table."""


def _key_values(obj, skip: tuple[str, ...] = ()) -> pd.DataFrame:
    rows = {
        f.name: getattr(obj, f.name)
        for f in fields(obj)
        if f.name not in skip and not isinstance(getattr(obj, f.name), pd.DataFrame)
    }
    frame = pd.DataFrame({"value": pd.Series(rows, dtype=object)})
    frame.index.name = "quantity"
    return frame


def thesis_layout(result: StudyAnalysis) -> pd.DataFrame:
    """Table 14 as the thesis lays it out: "observed / expected / (cell chi-squared)"."""
    t = result.chi2_thesis
    text = t.observed.copy().astype(object)
    for i in t.observed.index:
        for j in t.observed.columns:
            text.loc[i, j] = (
                f"{t.observed.loc[i, j]} / {t.expected.loc[i, j]:g} / ({t.cells.loc[i, j]:.2f})"
            )
    return text


def report_tables(result: StudyAnalysis) -> dict[str, pd.DataFrame]:
    """Every table of the analysis, keyed by its CSV file stem."""
    tables: dict[str, pd.DataFrame] = {}

    def add_recognition(stem: str, table: RecognitionTable) -> None:
        tables[f"{stem}_counts"] = table.counts
        tables[f"{stem}_percent"] = table.percent

    add_recognition("recognition", result.recognition)
    add_recognition("recognition_final_block", result.recognition_final_block)
    for block, table in result.recognition_by_block.items():
        add_recognition(f"recognition_block_{block}", table)
    tables["learning_effect"] = result.learning.table
    thesis = result.chi2_thesis
    tables["chi2_thesis"] = _key_values(thesis)
    tables["chi2_thesis_observed"] = thesis.observed
    tables["chi2_thesis_expected"] = thesis.expected
    tables["chi2_thesis_cells"] = thesis.cells
    if result.chi2_independence is not None:
        tables["chi2_independence"] = _key_values(result.chi2_independence)
        tables["chi2_independence_expected"] = result.chi2_independence.expected
    agreement = pd.concat(
        [
            _key_values(result.cramers_v).rename(index=lambda k: f"cramers_v.{k}"),
            _key_values(result.kappa).rename(index=lambda k: f"kappa.{k}"),
        ]
    )
    tables["agreement"] = agreement
    tables["hit_rates"] = result.hit_rates
    tables["unbiased_hit_rates"] = result.unbiased_hit_rates
    tables["unbiased_hit_rates_by_subject"] = result.unbiased_hit_rates_by_subject
    tables["subject_accuracy"] = result.subject_accuracy.per_subject
    tables["subject_bootstrap"] = result.subject_accuracy.per_emotion
    tables["responses"] = result.responses
    return tables


def _cell(value, digits: int) -> str:
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        if np.isnan(value):
            return ""
        if value != 0 and (abs(value) < 10**-digits or abs(value) >= 1e7):
            return f"{value:.3g}"
        return f"{value:.{digits}f}"
    return str(value)


def markdown_table(frame: pd.DataFrame, digits: int = 3) -> str:
    """A DataFrame as a GitHub-flavoured Markdown table."""
    head = [str(frame.index.name or "")] + [str(c) for c in frame.columns]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for index, row in frame.iterrows():
        cells = [str(index)] + [_cell(v, digits).replace("|", "\\|") for v in row]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def html_table(frame: pd.DataFrame, digits: int = 3) -> str:
    """A DataFrame as an HTML table."""
    head = [str(frame.index.name or "")] + [str(c) for c in frame.columns]
    out = ["<table>", "<tr>" + "".join(f"<th>{escape(h)}</th>" for h in head) + "</tr>"]
    for index, row in frame.iterrows():
        cells = "".join(f"<td>{escape(_cell(v, digits))}</td>" for v in row)
        out.append(f"<tr><th>{escape(str(index))}</th>{cells}</tr>")
    out.append("</table>")
    return "\n".join(out)


def _sections(result: StudyAnalysis) -> list[tuple[str, str, list]]:
    """(title, text, items); an item is a DataFrame, (DataFrame, decimals) or
    ("figure", png name, svg text)."""
    s, t, ind = result.summary, result.chi2_thesis, result.chi2_independence
    v, k, acc = result.cramers_v, result.kappa, result.subject_accuracy
    level = f"{1 - result.alpha:.0%}"
    chance = float(result.hit_rates["chance"].iloc[0])
    sections: list[tuple[str, str, list]] = [
        (
            "Data",
            f"Source `{result.source}`: {s.responses} answers from {s.subjects} subjects in "
            f"blocks {', '.join(map(str, s.blocks))}; stimuli {', '.join(s.stimuli)}. "
            f"alpha = {result.alpha}; {result.draws} Monte Carlo / bootstrap draws, seed "
            f"{result.seed}.",
            [],
        )
    ]

    def recognition(title: str, table: RecognitionTable, stem: str, note: str = ""):
        svg = heatmap_svg(table.percent, table.counts, f"Recognition (%), {table.label}")
        text = (
            "Rows: emitted (intended) emotion; columns: perceived emotion; row percentages, "
            "then counts. " + note
        )
        items = [(table.percent, 1), table.counts, ("figure", f"{stem}.png", svg)]
        sections.append((title, text, items))

    recognition(
        "Recognition, all blocks (thesis table 12)",
        result.recognition,
        "recognition",
        "The thesis prints whole percentages; it shows 26 for Angry -> Neutral where 4/15 = "
        "26.67 rounds to 27 (its other cells are rounded half up; 26 makes the row add to 100).",
    )
    recognition(
        "Recognition, final block (thesis table 13)",
        result.recognition_final_block,
        "recognition_final_block",
        "Each subject's last block.",
    )
    for block, table in result.recognition_by_block.items():
        sections.append(
            (
                f"Recognition, block {block}",
                "Row percentages, then counts.",
                [(table.percent, 1), table.counts],
            )
        )
    sections.append(("Learning effect", result.learning.note, [result.learning.table]))
    sections.append(
        (
            "The thesis's chi-squared test (thesis table 14)",
            f"H0: every answer equally likely for every gait (expected = row total / 5). "
            f"chi2 = {t.statistic:.2f} (sum of cells rounded to 2 decimals: "
            f"{t.statistic_rounded_cells:.2f}), df = {t.df} as in the thesis, critical value "
            f"{t.critical:.3f} at alpha {t.alpha}, p = {t.p_value:.3g}: "
            f"{'reject' if t.reject else 'do not reject'} H0. With the expected counts fixed "
            f"by H0 the goodness-of-fit df is {t.df_goodness_of_fit} (critical "
            f"{t.critical_goodness_of_fit:.3f}, p = {t.p_value_goodness_of_fit:.3g}). Monte "
            f"Carlo p (multinomial rows, {t.mc_draws} draws) = {t.mc_p_value:.3g}. "
            "Cells: observed / expected / (chi-squared).",
            [thesis_layout(result)],
        )
    )
    if ind is not None:
        sections.append(
            (
                "Chi-squared test of independence",
                f"Expected counts from both margins: chi2 = {ind.statistic:.2f}, df = {ind.df}, "
                f"p = {ind.p_value:.3g}, permutation p ({ind.mc_draws} draws) = "
                f"{ind.mc_p_value:.3g}. Smallest expected count {ind.min_expected:.2f}; "
                f"{ind.share_expected_below_5:.0%} of cells expect fewer than 5, so prefer the "
                "permutation p-value.",
                [ind.expected],
            )
        )
    sections.append(
        (
            "Effect sizes",
            f"Cramer's V = {v.value:.3f} (bias-corrected {v.bias_corrected:.3f}). Cohen's kappa "
            f"= {k.kappa:.3f}, SE {k.se:.3f}, {level} CI [{k.ci_low:.3f}, {k.ci_high:.3f}], "
            f"z = {k.z:.2f}, p = {k.p_value:.3g}.",
            [],
        )
    )
    rates = result.hit_rates
    svg = hit_rate_svg(rates, chance, f"Hit rate with {level} Wilson intervals")
    sections.append(
        (
            "Hit rates",
            f"Hits / answers per emitted emotion, {level} Wilson interval, one-sided binomial "
            f"test against chance {chance:.2f}, Holm-adjusted over the five emotions.",
            [rates, ("figure", "hit_rates.png", svg)],
        )
    )
    sections.append(
        (
            "Unbiased hit rates (Wagner 1993)",
            "Hu = hits^2 / (row total x column total); chance = row total x column total / n^2. "
            "Second table: per emotion, the mean over subjects and a one-sided paired t-test of "
            "arcsin(sqrt(Hu)) against arcsin(sqrt(chance)).",
            [result.unbiased_hit_rates, result.unbiased_hit_rates_by_subject],
        )
    )
    sections.append(
        (
            "Per-subject accuracy",
            f"Pooled accuracy {acc.accuracy:.3f} (mean of subjects {acc.mean_accuracy:.3f}), "
            f"{level} subject-bootstrap interval [{acc.ci_low:.3f}, {acc.ci_high:.3f}] "
            f"({acc.draws} resamples of whole subjects). Second table: per-emotion rates with "
            "subject-bootstrap intervals.",
            [acc.per_subject, acc.per_emotion],
        )
    )
    return sections


def write_report(result: StudyAnalysis, out_dir: str | Path) -> ReportFiles:
    """Write report.md, report.html, PNG figures and one CSV per table into ``out_dir``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    tables = []
    for stem, frame in report_tables(result).items():
        path = out / f"{stem}.csv"
        frame.to_csv(path, index=stem != "responses")
        tables.append(path)
    chance = float(result.hit_rates["chance"].iloc[0])
    figures = [
        write_png(out / "recognition.png", heatmap_png(result.recognition.percent)),
        write_png(
            out / "recognition_final_block.png", heatmap_png(result.recognition_final_block.percent)
        ),
        write_png(out / "hit_rates.png", hit_rate_png(result.hit_rates, chance)),
    ]
    md = ["# Emotive gait study: analysis", ""]
    html = [
        "<!DOCTYPE html>",
        '<html><head><meta charset="utf-8"><title>Emotive gait study: analysis</title>',
        "<style>body{font-family:sans-serif;max-width:60em;margin:auto}"
        "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;"
        "padding:2px 6px;text-align:right}</style></head><body>",
        "<h1>Emotive gait study: analysis</h1>",
    ]
    for title, text, items in _sections(result):
        md += [f"## {title}", "", text, ""]
        html += [f"<h2>{escape(title)}</h2>", f"<p>{escape(text)}</p>"]
        for item in items:
            if isinstance(item, tuple) and isinstance(item[0], str):
                _, png, svg = item
                md += [f"![{title}]({png})", ""]
                html.append(f"<figure>{svg}</figure>")
            else:
                frame, digits = item if isinstance(item, tuple) else (item, 3)
                md += [markdown_table(frame, digits), ""]
                html.append(html_table(frame, digits))
    html.append("</body></html>")
    markdown = out / "report.md"
    markdown.write_text("\n".join(md), encoding="utf-8")
    page = out / "report.html"
    page.write_text("\n".join(html), encoding="utf-8")
    return ReportFiles(
        directory=out, markdown=markdown, html=page, figures=tuple(figures), tables=tuple(tables)
    )
