"""A small markdown-to-HTML renderer for the markdown the report embeds.

It covers what the report's sections contain: ATX headings (``#`` .. ``######``), pipe
tables (the ``|---|`` rule line dropped), paragraphs separated by blank lines, and inline
`` `code` ``, ``**bold**`` and ``*emphasis*``. Everything else is escaped text.
"""

from __future__ import annotations

import html
import re
from collections.abc import Iterable

_CODE = re.compile(r"`([^`]+)`")
_BOLD = re.compile(r"\*\*([^*]+)\*\*")
_EM = re.compile(r"(?<![*\w])\*([^*\s][^*]*)\*(?![*\w])")
_HEADING = re.compile(r"^(#{1,6})\s+(.*)$")


def inline(text: str) -> str:
    """Escape ``text`` and render its inline code, bold and emphasis."""
    parts = _CODE.split(text)
    out = []
    for i, part in enumerate(parts):
        if i % 2:
            out.append(f"<code>{html.escape(part)}</code>")
        else:
            esc = html.escape(part)
            esc = _BOLD.sub(r"<b>\1</b>", esc)
            out.append(_EM.sub(r"<i>\1</i>", esc))
    return "".join(out)


def _cells(row: str) -> list[str]:
    body = row.strip()
    if body.startswith("|"):
        body = body[1:]
    if body.endswith("|") and not body.endswith("\\|"):
        body = body[:-1]
    return [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", body)]


def _table(rows: list[str]) -> str:
    body = [r for r in rows if not re.fullmatch(r"\|?\s*:?-+:?\s*(\|\s*:?-+:?\s*)*\|?", r.strip())]
    out = ["<table>"]
    for i, row in enumerate(body):
        tag = "th" if i == 0 else "td"
        out.append("<tr>" + "".join(f"<{tag}>{inline(c)}</{tag}>" for c in _cells(row)) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def markdown_to_html(lines: Iterable[str]) -> str:
    """HTML of markdown ``lines`` (a line may itself hold several lines)."""
    flat = [ln for chunk in lines for ln in chunk.splitlines() or [""]]
    out: list[str] = []
    para: list[str] = []
    table: list[str] = []

    def flush() -> None:
        if para:
            out.append("<p>" + inline(" ".join(para)) + "</p>")
            para.clear()
        if table:
            out.append(_table(table))
            table.clear()

    for line in flat:
        stripped = line.strip()
        heading = _HEADING.match(stripped)
        if stripped.startswith("|"):
            if para:
                flush()
            table.append(stripped)
            continue
        if table:
            flush()
        if not stripped:
            flush()
        elif heading:
            flush()
            level = len(heading.group(1))
            out.append(f"<h{level}>{inline(heading.group(2))}</h{level}>")
        else:
            para.append(stripped)
    flush()
    return "\n".join(out)
