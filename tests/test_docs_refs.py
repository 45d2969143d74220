"""Every reference to a page of the docs, and to a section of it, points at something.

A reference is ``docs/PAGE.md`` (the page must exist) or ``docs/PAGE.md, "Section"`` (the
page must have a heading, or a bold or italic lead phrase, holding that text), in the
docs, the README and the sources' docstrings and comments.
"""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGE = re.compile(r"docs/([\w/-]+\.md)")
SECTION = re.compile(r'docs/([\w/-]+\.md)`*,\s*"([^"\n]+)"')
LEAD = re.compile(r"^\s*(?:[-*]\s+|\d+\.\s+)?(\*\*?)([^*]+)\1")


def _sources() -> list[Path]:
    return [
        ROOT / "README.md",
        *sorted((ROOT / "docs").rglob("*.md")),
        *sorted((ROOT / "src").rglob("*.py")),
        *sorted((ROOT / "tests").rglob("*.py")),
        *sorted((ROOT / "benchmarks").glob("*.py")),
        *sorted((ROOT / "examples").glob("*.py")),
    ]


def _titles(page: Path) -> list[str]:
    """The page's headings and the bold or italic phrases that open a line or an item."""
    out = []
    for line in page.read_text(encoding="utf-8").splitlines():
        if line.startswith("#"):
            out.append(line.lstrip("#").strip())
        elif m := LEAD.match(line):
            out.append(m.group(2))
    return out


def broken_references() -> list[str]:
    bad = []
    for path in _sources():
        if path == Path(__file__):
            continue
        text = path.read_text(encoding="utf-8")
        where = path.relative_to(ROOT)
        for page in PAGE.findall(text):
            if not (ROOT / "docs" / page).exists():
                bad.append(f"{where}: docs/{page} does not exist")
        for page, section in SECTION.findall(text):
            target = ROOT / "docs" / page
            if target.exists() and not any(section in t for t in _titles(target)):
                bad.append(f'{where}: docs/{page} has no section "{section}"')
    return bad


def test_every_docs_reference_points_at_a_page_and_a_section() -> None:
    assert broken_references() == []


def test_the_index_lists_every_page() -> None:
    index = (ROOT / "docs" / "README.md").read_text(encoding="utf-8")
    pages = [p.name for p in (ROOT / "docs").glob("*.md") if p.name != "README.md"]
    assert [p for p in pages if f"`{p}`" not in index] == []
