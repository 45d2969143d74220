"""The README's figures are quoted from the outputs they cite, not typed.

In the README's sections "What the runs show" and "Speed", every paragraph or list item
that holds a figure names its sources as ``figures from `PATH`[, section "HEADING"][, and
`PATH` ...]`` (committed files: ``docs/findings.md`` records the last ``make run``,
``benchmarks/results/*.csv`` the benchmarks). A section narrows a source to the part under
the ``## HEADING`` line (a findings page keeps older runs below the current one). Each
figure must be in one of the sources, at the precision the README writes (``0.665``
matches ``0.665069``). Names with digits (``explore_v1``, ``20v30``), code spans and links
are not figures.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
SECTIONS = ("## What the runs show", "## Speed")
SOURCES = re.compile(r'figures from ((?:`[^`]+`(?:,? section "[^"]+")?(?:[,\s]|and)*)+)')
SOURCE = re.compile(r'`([^`]+)`(?:,? section "([^"]+)")?')
NUMBER = re.compile(
    r"(?<![\w.])\d{1,3}(?:,\d{3})+(?:\.\d+)?(?![\w])|(?<![\w.,])\d+(?:\.\d+)?(?![\w])"
)


def _not_figures(text: str) -> str:
    text = re.sub(r"(\d)x\b", r"\1 x", text)  # a ratio 0.67x is the figure 0.67
    text = re.sub(r"`[^`]*`", " ", text)  # code spans
    text = re.sub(r"\]\([^)]*\)", "]", text)  # link targets
    return re.sub(r"\b\w*(?:[A-Za-z_]\d|\d[A-Za-z_])\w*\b", " ", text)  # explore_v1, 20v30


def figures(text: str) -> list[str]:
    """The figures of a block of text, as written (commas removed)."""
    return [m.group(0).replace(",", "") for m in NUMBER.finditer(_not_figures(text))]


def blocks(markdown: str) -> list[tuple[str, str]]:
    """``(section heading, block)``: the paragraphs and list items of the checked sections."""
    out, section, current = [], None, []
    for line in [*markdown.splitlines(), ""]:
        starts = line.startswith(("## ", "- ")) or not line.strip()
        if starts and current:
            if section is not None:
                out.append((section, " ".join(current)))
            current = []
        if line.startswith("## "):
            section = next((s for s in SECTIONS if line.startswith(s)), None)
            continue
        if line.strip():
            current.append(line.strip())
    return out


def section_text(text: str, heading: str) -> str:
    """The part of a markdown text under ``## HEADING`` (to the next ``## ``), or ''."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.strip() == f"## {heading}":
            rest = lines[i + 1 :]
            end = next((j for j, x in enumerate(rest) if x.startswith("## ")), len(rest))
            return "\n".join(rest[:end])
    return ""


def _source_numbers(path: Path, heading: str | None) -> list[float]:
    """Every number of a cited file (or of its section): a CSV's cells, or the figures of
    a text."""
    text = path.read_text(encoding="utf-8")
    if heading:
        text = section_text(text, heading)
        assert text, f"{path.relative_to(ROOT)} has no section '## {heading}'"
    if path.suffix == ".csv":
        return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", text)]
    return [float(x) for x in figures(text)]


def _found(figure: str, numbers: list[float]) -> bool:
    places = len(figure.partition(".")[2])
    value = float(figure)
    return any(abs(round(n, places) - value) < 10 ** -(places + 3) for n in numbers)


BLOCKS = blocks(README.read_text(encoding="utf-8"))


def test_the_checked_sections_are_there() -> None:
    found = {section for section, _ in BLOCKS}
    assert found == set(SECTIONS)
    assert sum(bool(figures(b)) for _, b in BLOCKS) >= 6


def test_the_extractor() -> None:
    assert figures("at 20v30 GUT (NC) 45%, 24,028.7 steps, 0.665x, `explore_v1` 12 of 18") == [
        "45", "24028.7", "0.665", "12", "18"
    ]  # fmt: skip
    assert _found("0.665", [0.665069]) and _found("24028.7", [24028.7])
    assert _found("0.67", [0.665069]) and not _found("0.66", [0.665069])
    assert not _found("45", [44.0])
    assert section_text("## A\nx 1\n## B\ny 2\n## C\n", "B") == "y 2"
    cited = SOURCES.search('(figures from `a.md`, section "S 1", and `b.csv`)')
    assert cited and SOURCE.findall(cited.group(1)) == [("a.md", "S 1"), ("b.csv", "")]
    assert blocks("## Speed\n\nintro 1\n- a 2\n  b 3\n- c\n## Other\n- d 4\n") == [
        ("## Speed", "intro 1"), ("## Speed", "- a 2 b 3"), ("## Speed", "- c")
    ]  # fmt: skip


@pytest.mark.parametrize(("section", "block"), BLOCKS, ids=lambda x: x[:40])
def test_every_quoted_figure_is_in_the_output_it_cites(section: str, block: str) -> None:
    numbers = figures(block)
    if not numbers:
        return
    cited = SOURCES.search(block)
    assert cited, f"{section}: figures {numbers} without 'figures from `PATH`': {block[:120]}"
    sources = [(ROOT / p, h or None) for p, h in SOURCE.findall(cited.group(1))]
    for path, _ in sources:
        assert path.is_file(), f"{section}: cites {path.relative_to(ROOT)}, which is missing"
    source = [n for path, heading in sources for n in _source_numbers(path, heading)]
    missing = [x for x in numbers if not _found(x, source)]
    cited_names = ", ".join(str(p.relative_to(ROOT)) for p, _ in sources)
    assert not missing, f"{section}: {missing} are not in {cited_names}: {block[:120]}"
