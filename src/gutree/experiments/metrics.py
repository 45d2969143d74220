"""Names of the record columns the tables, figures and claims read, and per-trial values.

The paper's costs are the explorers' ("system") costs: energy and HP spent by the explorer
team, explorers lost, aliens killed (``docs/reference.md``).
"""

from __future__ import annotations

from collections.abc import Sequence

from gutree.experiments.trial import Record

WON = "won"
ENERGY = "explorer_energy_spent"
HP = "explorer_hp_spent"
LOST = "explorers_lost"
KILLED = "aliens_killed"

REQUIRED: tuple[str, ...] = (WON, ENERGY, HP, LOST, KILLED)


def check_columns(records: Sequence[Record]) -> None:
    """Raise a one-line error if a record lacks a column the analysis needs."""
    for record in records:
        missing = [c for c in REQUIRED if c not in record]
        if missing:
            raise ValueError(f"records: missing columns {', '.join(missing)}")


def per_explorer(record: Record, column: str) -> float:
    """A team total divided by the team size (e.g. explorer average HP cost)."""
    return float(record[column]) / float(record["explorers"])


def per_kill(record: Record, column: str) -> float | None:
    """A team total per alien killed; ``None`` when the trial killed no alien."""
    killed = float(record[KILLED])
    return float(record[column]) / killed if killed > 0 else None


def values(records: Sequence[Record], column: str) -> list[float]:
    """The column as floats (booleans as 0/1)."""
    return [float(r[column]) for r in records]
