"""Every ```python block of README.md and docs/*.md runs as written.

Each block is executed in a fresh namespace, in a temporary working directory (a block
may write a file, e.g. ``replay.gif``). A block that only sketches signatures is fenced as
``text``, not ``python``, so it is not collected here.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
BLOCK = re.compile(r"^```python[ \t]*\n(.*?)^```[ \t]*$", re.S | re.M)


def python_blocks(path: Path) -> list[tuple[int, str]]:
    """``(line of the opening fence, code)`` of each python block of a markdown file."""
    text = path.read_text(encoding="utf-8")
    return [(text[: m.start()].count("\n") + 1, m.group(1)) for m in BLOCK.finditer(text)]


BLOCKS = [
    pytest.param(path, line, code, id=f"{path.relative_to(ROOT).as_posix()}:{line}")
    for path in DOCS
    for line, code in python_blocks(path)
]


def test_blocks_are_found() -> None:
    assert len(BLOCKS) >= 8
    assert any(p.values[0].name == "README.md" for p in BLOCKS)


def test_the_extractor_reads_only_python_fences(tmp_path: Path) -> None:
    md = tmp_path / "x.md"
    md.write_text("a\n```python\nx = 1\n```\n```text\nnot python(\n```\n```python\ny = 2\n```\n")
    assert python_blocks(md) == [(2, "x = 1\n"), (8, "y = 2\n")]


@pytest.mark.parametrize(("path", "line", "code"), BLOCKS)
def test_doc_block_runs(
    path: Path, line: int, code: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    exec(compile(code, f"{path.name}:{line}", "exec"), {"__name__": "__docs__"})
