"""``report.md`` and a self-contained ``report.html`` (figures embedded as base64).

It opens with where the run agrees with the paper (:mod:`gutree.experiments.agreement`):
a picture of every paper value beside ours with its interval, cell by cell, and the counts
of the claims' verdicts (the table of the same values opens the tables below); then a
replay page of one trial of each interaction cell (``replays/``); then the reference
cell against the authors' per-trial records (:mod:`gutree.experiments.authors`) with the
attack-share figure.
Every table is shown with the paper's numbers beside ours; every figure beside the paper's
original (the authors' figures shipped in ``paper_figures/``, copied into
``figures/paper/``), with a note on what its labels mean; every claim with its difference,
interval and verdict; and the decision landscape of ``gutree.tree.landscape``.
"""

from __future__ import annotations

import base64
import html
import os
import shutil
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from gutree.experiments import paper
from gutree.experiments.claims import Claim
from gutree.experiments.mdhtml import inline, markdown_to_html
from gutree.experiments.tables import Table

REFERENCE_ENV = "GUTREE_REFERENCE_FIGURES"


#: The paper's result figures shipped with gutree (authors' repository, MIT licence).
PACKAGED_FIGURES = Path(__file__).resolve().parent / "paper_figures"


def reference_figures_dir() -> Path | None:
    """The paper's figures: ``$GUTREE_REFERENCE_FIGURES`` if set, else the copies shipped
    in ``gutree/experiments/paper_figures``; ``None`` when neither exists."""
    env = os.environ.get(REFERENCE_ENV)
    candidates = [Path(env)] if env else []
    candidates.append(PACKAGED_FIGURES)
    for c in candidates:
        if c.is_dir():
            return c
    return None


@dataclass
class Report:
    """The content of a report, rendered to markdown and HTML."""

    title: str
    intro: list[str] = field(default_factory=list)
    tables: list[Table] = field(default_factory=list)
    figures: list[Path] = field(default_factory=list)
    claims: list[Claim] = field(default_factory=list)
    landscape: list[str] = field(default_factory=list)
    landscape_figures: list[Path] = field(default_factory=list)
    agreement: Table | None = None
    agreement_notes: list[str] = field(default_factory=list)
    agreement_figures: list[Path] = field(default_factory=list)
    replays: list[tuple[str, Path]] = field(default_factory=list)
    replay_notes: list[str] = field(default_factory=list)
    authors: Table | None = None
    authors_notes: list[str] = field(default_factory=list)
    authors_figures: list[Path] = field(default_factory=list)
    footer: list[str] = field(default_factory=list)


AGREEMENT_HEADING = "Where this run agrees with the paper"


AGREEMENT_CAPTION = (
    "One row a paper value: ours a dot with its 95% interval (Wilson for win rates, "
    "bootstrap for costs per win), the paper's a diamond, green when it lies inside our "
    "interval, red outside, grey when there is nothing to test (too few wins, no win, not "
    "run). The same values as a table open the tables below."
)
REPLAYS_HEADING = "Replays: one trial of each interaction cell"
REPLAYS_NOTE = (
    "Each page plays trial 0 of its cell again (the same record) and explains every "
    "decision; it opens from disk with no network (docs/render.md)."
)


def _agreement_md(report: Report, out_dir: Path) -> list[str]:
    if report.agreement is None:
        return []
    lines = [f"## {AGREEMENT_HEADING}", ""]
    for png in _pngs(report.agreement_figures):
        lines += [
            f"![{png.stem}]({png.relative_to(out_dir).as_posix()})",
            "",
            AGREEMENT_CAPTION,
            "",
        ]
    lines += [*report.agreement_notes, "", "(CSV: `tables/agreement.csv`, `tables/claims.csv`)", ""]
    return lines


def _replays_md(report: Report, out_dir: Path) -> list[str]:
    if not report.replays and not report.replay_notes:
        return []
    lines = [f"## {REPLAYS_HEADING}", "", REPLAYS_NOTE, ""]
    lines += [
        f"- [{cell}]({page.relative_to(out_dir).as_posix()})" for cell, page in report.replays
    ]
    return [*lines, *report.replay_notes, ""]


def _replays_html(report: Report, out_dir: Path) -> list[str]:
    if not report.replays and not report.replay_notes:
        return []
    items = "".join(
        f'<li><a href="{html.escape(page.relative_to(out_dir).as_posix())}">'
        f"{html.escape(cell)}</a></li>"
        for cell, page in report.replays
    )
    parts = [f"<h2>{html.escape(REPLAYS_HEADING)}</h2>", f"<p>{html.escape(REPLAYS_NOTE)}</p>"]
    parts += [f"<ul>{items}</ul>"] if items else []
    return parts + [f"<p>{html.escape(n)}</p>" for n in report.replay_notes]


def _section_html(heading: str, table: Table, notes: list[str]) -> list[str]:
    """A report section as HTML: its heading, its table, its notes in bold."""
    parts = [f"<h2>{html.escape(heading)}</h2>", _table_html(table)]
    return parts + [f"<p><b>{html.escape(p)}</b></p>" for p in notes]


def _agreement_html(report: Report) -> list[str]:
    if report.agreement is None:
        return []
    parts = [f"<h2>{html.escape(AGREEMENT_HEADING)}</h2>"]
    for png in _pngs(report.agreement_figures):
        parts.append(f"<div>{_img(png, png.stem, '100%')}</div>")
        parts.append(f"<p><small>{html.escape(AGREEMENT_CAPTION)}</small></p>")
    return parts + [f"<p><b>{html.escape(p)}</b></p>" for p in report.agreement_notes]


AUTHORS_HEADING = "Against the authors' records"
SHARE_HEADING = "Attack share per policy and cell"
SHARE_CAPTION = (
    "Per-trial attack share = attack_orders / (attack_orders + defend_orders): the orders "
    "that gave a living explorer a target, by formation, over the trial's decisions. One "
    "box a policy, one panel an interaction ratio; n under each box = the trials with at "
    "least one order. A policy that gives no order (`rush`) has no share: its box is empty "
    "and marked n/a (not 0). Hatched boxes in the 25e vs 25a panel, marked (authors'): the "
    "authors' recorded trials of the reference cell, beside ours."
)


def _authors_md(report: Report, out_dir: Path) -> list[str]:
    if report.authors is None:
        return []
    lines = [f"## {AUTHORS_HEADING}", "", report.authors.markdown()]
    lines += [f"**{n}**" for n in report.authors_notes]
    lines += ["", "(CSV: `tables/authors.csv`)", ""]
    for png in _pngs(report.authors_figures):
        rel = png.relative_to(out_dir).as_posix()
        lines += [f"### {SHARE_HEADING}", "", f"![{png.stem}]({rel})", "", SHARE_CAPTION, ""]
    return lines


def _authors_html(report: Report) -> list[str]:
    if report.authors is None:
        return []
    parts = _section_html(AUTHORS_HEADING, report.authors, report.authors_notes)
    for png in _pngs(report.authors_figures):
        parts += [f"<h3>{html.escape(SHARE_HEADING)}</h3><div>{_img(png, png.stem)}</div>"]
        parts.append(f"<p><small>{inline(SHARE_CAPTION)}</small></p>")
    return parts


def _paper_figure(name: str, out_dir: Path) -> Path | None:
    ref_name = paper.REFERENCE_FIGURES.get(name)
    src_dir = reference_figures_dir()
    if ref_name is None or src_dir is None or not (src_dir / ref_name).exists():
        return None
    dest = out_dir / "figures" / "paper" / ref_name
    dest.parent.mkdir(parents=True, exist_ok=True)
    if not dest.exists():
        shutil.copyfile(src_dir / ref_name, dest)
    return dest


def duplicate_note(ref_name: str, src_dir: Path | None = None) -> str | None:
    """The note shown instead of a paper figure that is a byte copy of another one."""
    src = src_dir or reference_figures_dir()
    twin = paper.DUPLICATE_FIGURES.get(ref_name)
    if src is None or twin is None or not (src / ref_name).is_file() or not (src / twin).is_file():
        return None
    if (src / ref_name).read_bytes() != (src / twin).read_bytes():
        return None
    return (
        f"The paper's `{ref_name}` is byte-identical to `{twin}` (the authors' own mislabel: "
        "it is the HP-cost-per-alien-killed plot), so the paper's figure for this quantity "
        "is not available and none is shown here."
    )


def _paper_side(stem: str, out_dir: Path) -> tuple[Path | None, str]:
    """The paper's figure for ``stem`` (or ``None``) and the caption under ours."""
    notes = [paper.figure_note(stem)]
    ref_name = paper.REFERENCE_FIGURES.get(stem)
    dup = duplicate_note(ref_name) if ref_name else None
    if dup is not None:
        return None, " ".join([dup, *notes]).strip()
    ref = _paper_figure(stem, out_dir)
    if ref is None and ref_name is not None:
        notes.insert(0, f"Paper's figure: `{ref_name}` (not found here).")
    return ref, " ".join(notes).strip()


def _claims_md(claims: Sequence[Claim]) -> list[str]:
    lines = ["| claim | difference | estimate [95% CI] | verdict |", "|---|---|---|---|"]
    for c in claims:
        cells = (c.text, c.difference, c.interval.format(3), f"**{c.verdict}**")
        lines.append("| " + " | ".join(x.replace("|", "\\|") for x in cells) + " |")
    return lines


RULE = (
    "Rule: a claimed difference is *supported* when its 95% interval excludes 0 in the claimed "
    "direction, *contradicted* when it excludes 0 the other way, *not resolved* otherwise "
    "(also when a value is n/a). Win-rate differences: Newcombe hybrid score intervals; cost "
    "differences: independent bootstrap of the two cells (2000 resamples, seeded)."
)


def _pngs(paths: Sequence[Path]) -> list[Path]:
    return [p for p in paths if p.suffix == ".png"]


def render_markdown(report: Report, out_dir: Path) -> str:
    """The report as markdown with relative image links."""
    lines = [f"# {report.title}", "", *report.intro, ""]
    lines += _agreement_md(report, out_dir)
    lines += _replays_md(report, out_dir)
    lines += _authors_md(report, out_dir)
    lines += ["## Tables", ""]
    if report.agreement is not None:
        lines += [report.agreement.markdown(), "(CSV: `tables/agreement.csv`)", ""]
    for table in report.tables:
        lines += [table.markdown(), f"(CSV: `tables/{table.name}.csv`)", ""]
    lines += ["## Figures", ""]
    for png in _pngs(report.figures):
        rel = png.relative_to(out_dir).as_posix()
        lines += [f"### {png.stem}", "", f"![{png.stem}]({rel})"]
        ref, caption = _paper_side(png.stem, out_dir)
        if ref is not None:
            lines += [
                "",
                f"Paper's figure: ![paper {png.stem}]({ref.relative_to(out_dir).as_posix()})",
            ]
        if caption:
            lines += ["", caption]
        lines.append("")
    if report.claims:
        lines += ["## The paper's claims", "", RULE, "", *_claims_md(report.claims), ""]
    if report.landscape:
        lines += ["## Decision landscape", "", *report.landscape, ""]
    for png in _pngs(report.landscape_figures):
        lines += [f"![{png.stem}]({png.relative_to(out_dir).as_posix()})", ""]
    if report.footer:
        lines += ["---", "", "## Provenance", "", *[f"- {x}" for x in report.footer], ""]
    return "\n".join(lines)


def _img(path: Path, alt: str, width: str = "48%") -> str:
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return (
        f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{data}" '
        f'style="max-width:{width}">'
    )


def _table_html(table: Table) -> str:
    md = table.markdown().splitlines()
    rows = [line for line in md if line.startswith("|") and not line.startswith("|---")]
    out = [f"<h3>{html.escape(table.title)}</h3>", "<table>"]
    for i, row in enumerate(rows):
        tag = "th" if i == 0 else "td"
        cells = [c.strip() for c in row.strip("|").split(" | ")]
        out.append("<tr>" + "".join(f"<{tag}>{html.escape(c)}</{tag}>" for c in cells) + "</tr>")
    out.append("</table>")
    if table.note:
        out.append(f"<p><small>{html.escape(table.note)}</small></p>")
    return "\n".join(out)


def render_html(report: Report, out_dir: Path) -> str:
    """The report as one HTML file with every image embedded (no external files)."""
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'>",
        f"<title>{html.escape(report.title)}</title>",
        "<style>body{font-family:sans-serif;max-width:1200px;margin:auto}"
        "table{border-collapse:collapse;font-size:12px}td,th{border:1px solid #999;padding:3px}"
        "</style></head><body>",
        f"<h1>{html.escape(report.title)}</h1>",
    ]
    parts += [f"<p>{html.escape(p)}</p>" for p in report.intro if p]
    parts += _agreement_html(report)
    parts += _replays_html(report, out_dir)
    parts += _authors_html(report)
    parts.append("<h2>Tables</h2>")
    if report.agreement is not None:
        parts.append(_table_html(report.agreement))
    parts += [_table_html(t) for t in report.tables]
    parts.append("<h2>Figures</h2>")
    for png in _pngs(report.figures):
        parts.append(f"<h3>{html.escape(png.stem)}</h3><div>{_img(png, png.stem)}")
        ref, caption = _paper_side(png.stem, out_dir)
        if ref is not None:
            parts.append(_img(ref, "paper " + png.stem))
        parts.append("</div>")
        if caption:
            parts.append(f"<p><small>{inline(caption)}</small></p>")
    if report.claims:
        parts += [
            "<h2>The paper's claims</h2>",
            f"<p>{html.escape(RULE)}</p>",
            "<table>",
            "<tr><th>claim</th><th>difference</th><th>estimate [95% CI]</th><th>verdict</th></tr>",
        ]
        for c in report.claims:
            parts.append(
                "<tr>"
                + "".join(
                    f"<td>{html.escape(x)}</td>"
                    for x in (c.text, c.difference, c.interval.format(3), c.verdict)
                )
                + "</tr>"
            )
        parts.append("</table>")
    if report.landscape:
        parts.append("<h2>Decision landscape</h2>")
        parts.append(markdown_to_html(report.landscape))
    parts += [_img(p, p.stem) for p in _pngs(report.landscape_figures)]
    if report.footer:
        items = "".join(f"<li>{html.escape(x)}</li>" for x in report.footer)
        parts.append(f"<footer><hr><h2>Provenance</h2><ul>{items}</ul></footer>")
    parts.append("</body></html>")
    return "\n".join(parts)


def write_report(report: Report, out_dir: Path) -> tuple[Path, Path]:
    """Write ``report.md`` and ``report.html`` into ``out_dir``."""
    md_path, html_path = out_dir / "report.md", out_dir / "report.html"
    md_path.write_text(render_markdown(report, out_dir), encoding="utf-8")
    html_path.write_text(render_html(report, out_dir), encoding="utf-8")
    return md_path, html_path
