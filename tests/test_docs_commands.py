"""Every ``gutree calibrate --evaluate`` / ``--start`` value written in README.md and
docs/*.md names the scales of its world, within their bounds (a stale scale name in a doc
is a command that fails as written)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from gutree.domain.explore.registry import REGISTRY
from gutree.experiments.calibration.scales import fitted_world, parse_scales

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
VALUE = re.compile(r"gutree calibrate\b.*?(--evaluate|--start) (\S+)")
WORLD = re.compile(r"--world (\S+)")


def calibrate_values(path: Path) -> list[tuple[int, str, str, str]]:
    """``(line, flag, value, world)`` of each written calibrate value (not placeholders)."""
    out = []
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        for m in VALUE.finditer(line):
            if "..." in m.group(2):
                continue
            world = WORLD.search(line)
            default = REGISTRY.default_world  # what calibrate plays without --world
            out.append((n, m.group(1), m.group(2), world.group(1) if world else default))
    return out


CASES = [
    pytest.param(flag, value, world, id=f"{path.relative_to(ROOT).as_posix()}:{line}")
    for path in DOCS
    for line, flag, value, world in calibrate_values(path)
]


def test_the_docs_write_calibrate_values() -> None:
    assert len(CASES) >= 6


@pytest.mark.parametrize(("flag", "value", "world"), CASES)
def test_a_written_calibrate_value_parses_in_its_world(flag: str, value: str, world: str) -> None:
    parse_scales(value, fitted_world(world).scales, flag)
