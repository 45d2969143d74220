"""The authors' recorded trials of the reference cell, shipped inside the package.

``gutree/experiments/reference/interaction-25v25.csv`` (its README credits the source:
the authors' MIT-licensed repository, ``new_data.zip``) holds 10 trials each of GUT (FC),
QMIX and GUT (NC) at 25 vs 25, complete information, no mountains, self-interested
aliens. :func:`load_reference` reads it into frozen :class:`ReferenceTrial` rows;
:meth:`ReferenceTrial.to_record` gives them the record keys of gutree's own trials (the
authors' ``attacking`` / ``defending`` become ``attack_orders`` / ``defend_orders``), so
one objective reads both sides.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from gutree.errors import GutreeError

#: The shipped file, relative to the ``gutree.experiments`` package.
REFERENCE_FILE = "reference/interaction-25v25.csv"
#: The columns of the file, in order.
COLUMNS: tuple[str, ...] = (
    "policy", "alien_policy", "info", "mountains", "explorers", "aliens", "trial", "won",
    "explorers_lost", "aliens_killed", "explorer_energy_spent", "explorer_hp_spent",
    "attacking", "defending",
)  # fmt: skip


@dataclass(frozen=True)
class ReferenceTrial:
    """One of the authors' trials (team sums; HP and energy in percentage points)."""

    policy: str
    alien_policy: str
    info: str
    mountains: int
    explorers: int
    aliens: int
    trial: int
    won: bool
    explorers_lost: int
    aliens_killed: int
    explorer_energy_spent: float
    explorer_hp_spent: float
    attack_orders: int
    defend_orders: int

    def to_record(self) -> dict[str, Any]:
        """The trial as a record with gutree's column names."""
        return asdict(self)


def _bool(text: str) -> bool:
    if text not in ("True", "False"):
        raise ValueError(f"not True or False: {text!r}")
    return text == "True"


_PARSE: dict[str, Callable[[str], Any]] = {
    "policy": str, "alien_policy": str, "info": str, "mountains": int, "explorers": int,
    "aliens": int, "trial": int, "won": _bool, "explorers_lost": int, "aliens_killed": int,
    "explorer_energy_spent": float, "explorer_hp_spent": float, "attacking": int,
    "defending": int,
}  # fmt: skip


def _row(source: str, line: int, row: Mapping[str, str]) -> ReferenceTrial:
    values: dict[str, Any] = {}
    for column in COLUMNS:
        try:
            values[column] = _PARSE[column](row[column])
        except (ValueError, TypeError):
            raise GutreeError(
                f"{source}: line {line}, column {column}: bad value {row[column]!r}"
            ) from None
    values["attack_orders"] = values.pop("attacking")
    values["defend_orders"] = values.pop("defending")
    return ReferenceTrial(**values)


def parse_reference(text: str, source: str = REFERENCE_FILE) -> tuple[ReferenceTrial, ...]:
    """The trials of a reference CSV text; a bad header or value is one error line."""
    reader = csv.DictReader(io.StringIO(text))
    if tuple(reader.fieldnames or ()) != COLUMNS:
        raise GutreeError(f"{source}: the header must be {','.join(COLUMNS)}")
    return tuple(_row(source, n, row) for n, row in enumerate(reader, start=2))


def load_reference(path: Path | None = None) -> tuple[ReferenceTrial, ...]:
    """The authors' trials: the shipped file, or the CSV at ``path``."""
    if path is not None:
        return parse_reference(path.read_text(encoding="utf-8"), str(path))
    text = resources.files("gutree.experiments").joinpath(REFERENCE_FILE).read_text("utf-8")
    return parse_reference(text)


def reference_records(
    policy: str, trials: Sequence[ReferenceTrial] | None = None
) -> list[dict[str, Any]]:
    """The records of one policy's reference trials, in trial order."""
    rows = load_reference() if trials is None else trials
    chosen = sorted((t for t in rows if t.policy == policy), key=lambda t: t.trial)
    if not chosen:
        raise GutreeError(f"reference: no recorded trials of policy {policy!r}")
    return [t.to_record() for t in chosen]
