"""Every ExploreConfig field is documented in docs/explore-domain.md."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

from gutree.domain.explore import ExploreConfig

DOC = Path(__file__).resolve().parents[3] / "docs" / "explore-domain.md"


def documented_fields() -> set[str]:
    """Names in the first column of the tables of the "## Configuration" section."""
    names = set()
    section = False
    for line in DOC.read_text(encoding="utf-8").splitlines():
        if line.startswith("## "):
            section = line.strip() == "## Configuration"
        if not section:
            continue
        m = re.match(r"^\|\s*`([a-z_0-9]+)`\s*\|", line)
        if m:
            names.add(m.group(1))
    return names


def test_every_config_field_is_in_the_doc() -> None:
    fields = {f.name for f in dataclasses.fields(ExploreConfig)}
    missing = sorted(fields - documented_fields())
    assert not missing, f"fields missing from {DOC.name}: {missing}"


def test_the_doc_lists_no_field_that_does_not_exist() -> None:
    fields = {f.name for f in dataclasses.fields(ExploreConfig)}
    extra = sorted(documented_fields() - fields)
    assert not extra, f"{DOC.name} documents unknown fields: {extra}"
