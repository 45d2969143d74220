"""The decision-landscape section of the report.

The landscape (built by the tree issue: ``gutree.tree.landscape``, applied to the Explore
GUT by ``gutree.domain.explore.landscape.write_landscape``) shows which decisions the tree
actually varied over a grid of states. When it is not importable, the report says so.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

LANDSCAPE_MODULE = "gutree.domain.explore.landscape"


def landscape_section(out_dir: Path) -> tuple[list[str], list[Path]]:
    """Markdown lines and figure paths of the landscape, written under ``out_dir``."""
    try:
        module = importlib.import_module(LANDSCAPE_MODULE)
    except ImportError as exc:
        return (
            [f"The decision landscape is not included: `{LANDSCAPE_MODULE}` is not importable "
             f"here ({exc})."],
            [],
        )  # fmt: skip
    writer = getattr(module, "write_landscape", None)
    if not callable(writer):
        return ([f"The decision landscape is not included: `{LANDSCAPE_MODULE}` has no "
                 "`write_landscape(out)` entry point."], [])  # fmt: skip
    land_dir = out_dir / "landscape"
    if (land_dir / "landscape.md").is_file():  # a resumed run: the landscape is seed-free
        files = sorted(land_dir.iterdir())
    else:
        result: Any = writer(land_dir)
        files = [Path(p) for p in (result.get("files", []) if isinstance(result, dict) else [])]
    lines = [
        f"From `{LANDSCAPE_MODULE}.write_landscape` (tables and figures under `landscape/`): "
        "which decisions the Explore GUT varied over a grid of states, per level, for the "
        "MAP and greedy rules.",
        "",
    ]
    for path in files:
        if path.suffix == ".md":
            text = path.read_text(encoding="utf-8")
            # Demote the module's own headings below the report's section heading.
            lines.append("\n".join("###" + ln[1:] if ln.startswith("# ") else ln
                                   for ln in text.splitlines()))  # fmt: skip
    return lines, [p for p in files if p.suffix == ".png"]
