"""The decision-landscape section of the report.

The landscape (``gutree.tree.landscape``, applied to the Explore GUT by
``gutree.domain.explore.gut.landscape.write_landscape``) shows which decisions the tree
actually varied over a grid of states.
"""

from __future__ import annotations

from pathlib import Path

from gutree.domain.explore.gut.landscape import write_landscape

LANDSCAPE_MODULE = "gutree.domain.explore.gut.landscape"


def landscape_section(out_dir: Path) -> tuple[list[str], list[Path]]:
    """Markdown lines and figure paths of the landscape, written under ``out_dir``."""
    land_dir = out_dir / "landscape"
    if (land_dir / "landscape.md").is_file():  # a resumed run: the landscape is seed-free
        files = sorted(land_dir.iterdir())
    else:
        files = [Path(p) for p in write_landscape(land_dir)["files"]]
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
