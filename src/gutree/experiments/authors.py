"""The report's comparison against the authors' per-trial records of the reference cell.

The reference cell is 25 vs 25, complete information, no mountains, self-interested aliens
(the interaction cells of that ratio). For GUT (FC), QMIX-greedy and GUT (NC), the
calibration's fit table (:mod:`gutree.experiments.calibration.objective`: per-trial means,
floored standard errors, ``z``) sets our records against the authors' shipped ones
(:mod:`gutree.experiments.calibration.reference`). Our records are those of one decision
model (``paper`` by default): cells of another model are never pooled with them. A policy
the run lacks is ``not run``; a statistic without a value on a side (no trial with an
order: no attack share) is ``n/a``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from gutree.experiments.calibration.objective import (
    AGREE_Z,
    FitRow,
    FitTable,
    Summary,
    attack_share,
    fit_table,
)
from gutree.experiments.calibration.reference import ReferenceTrial, reference_records
from gutree.experiments.paper import POLICY_LABELS
from gutree.experiments.summary import experiment_of
from gutree.experiments.tables import NOT_RUN, Table, Value
from gutree.experiments.trial import Record

#: The policies of the authors' records, in the order of the table.
REFERENCE_POLICIES: tuple[str, ...] = ("gut-fc", "qmix-greedy", "gut-nc")
#: The reference cell's record fields (besides the policy; its experiment: interaction).
REFERENCE_CELL: dict[str, object] = {
    "explorers": 25,
    "aliens": 25,
    "alien_policy": "self",
    "info": "complete",
    "mountains": 0,
}
#: The statistics' names in the table, by their name in the fit.
STAT_LABELS: dict[str, str] = {
    "win_rate": "win rate",
    "explorers_lost": "explorers lost",
    "aliens_killed": "aliens killed",
    "explorer_energy_spent": "explorer energy spent",
    "explorer_hp_spent": "explorer HP spent",
    "attack_share": "attack share",
}
HEADER: tuple[str, ...] = (
    "policy", "statistic", "ours mean", "ours SE", "ours n",
    "authors' mean", "authors' SE", "authors' n", "z", "within 2 SE",
)  # fmt: skip
NOTE = (
    "Reference cell: 25v25, complete information, no mountains, self-interested aliens. "
    "Means of per-trial values; the attack share of a trial is attack_orders / "
    "(attack_orders + defend_orders), undefined (left out) when the trial gave no order. "
    "SE = max(SD, floor) / sqrt(n) on each side, floors 0.2 (win rate), 1 (explorers lost, "
    "aliens killed), 50 (energy, HP), 0.1 (attack share); z = (ours - authors') / "
    "sqrt(SE_ours^2 + SE_authors^2). Authors' records: the authors' published trials "
    "(MIT licence), shipped in gutree/experiments/reference/. within 2 SE: yes when "
    "|z| <= 2. not run = the run has no "
    "record of that cell; n/a = a side has no trial with a value."
)


def _in_cell(record: Record, policy: str, decision_model: str) -> bool:
    return (
        str(record["policy"]) == policy
        and str(record.get("decision_model", "paper")) == decision_model
        and experiment_of(str(record["cell"])) == "interaction"
        and all(str(record[k]) == str(v) for k, v in REFERENCE_CELL.items())
    )


def reference_cell_records(
    records: Sequence[Record], policy: str, decision_model: str = "paper"
) -> list[Record]:
    """Our records of ``policy`` in the reference cell (any overrides) under one decision
    model (a record without the column is ``paper``), in trial order."""
    chosen = [r for r in records if _in_cell(r, policy, decision_model)]
    return sorted(chosen, key=lambda r: (str(r["cell"]), int(r["trial"])))


@dataclass(frozen=True)
class AuthorsComparison:
    """The fit table of the run's reference cell and which policies the run has."""

    fit: FitTable
    run: frozenset[str]
    worlds: tuple[str, ...]

    @property
    def total(self) -> int:
        """Every (policy, statistic) pair of the table: 18."""
        return len(self.fit.rows)

    def count_line(self) -> str:
        """``k of 18 statistics within 2 combined standard errors`` (and what is missing)."""
        line = (
            f"{self.fit.agree} of {self.total} statistics within {AGREE_Z:g} combined "
            "standard errors"
        )
        missing = self.total - self.fit.terms
        if missing:
            line += f" ({missing} not available: not run or n/a)"
        return line + "."


def compare(
    records: Sequence[Record],
    reference: Sequence[ReferenceTrial] | None = None,
    decision_model: str = "paper",
) -> AuthorsComparison:
    """Our reference-cell records under ``decision_model`` against the authors' (the
    shipped ones by default)."""
    ours = {p: reference_cell_records(records, p, decision_model) for p in REFERENCE_POLICIES}
    authors = {p: reference_records(p, reference) for p in REFERENCE_POLICIES}
    worlds = sorted({str(r["world"]) for rows in ours.values() for r in rows if "world" in r})
    run = frozenset(p for p, rows in ours.items() if rows)
    return AuthorsComparison(fit_table(ours, authors), run, tuple(worlds))


def _side(summary: Summary | None, run: bool) -> list[Value]:
    if not run:
        return [NOT_RUN, NOT_RUN, NOT_RUN]
    if summary is None:
        return [None, None, 0]
    return [summary.mean, summary.se, summary.n]


def _row(row: FitRow, run: bool) -> tuple[Value, ...]:
    z: Value = row.z if run else NOT_RUN
    within: Value = z if not isinstance(z, float) else ("yes" if abs(z) <= AGREE_Z else "no")
    return (
        POLICY_LABELS.get(row.policy, row.policy),
        STAT_LABELS.get(row.statistic, row.statistic),
        *_side(row.ours, run),
        *_side(row.authors, True),
        z,
        within,
    )


def authors_table(comparison: AuthorsComparison) -> Table:
    """The table "Against the authors' records" (one row per policy and statistic)."""
    rows = tuple(_row(r, r.policy in comparison.run) for r in comparison.fit.rows)
    note = NOTE
    if comparison.worlds:
        note += f" Our world: {', '.join(comparison.worlds)}."
    title = "Reference cell 25v25: ours against the authors' per-trial records"
    return Table("authors", title, HEADER, rows, note=note)


def authors_share_values(
    reference: Sequence[ReferenceTrial] | None = None,
) -> dict[str, list[float]]:
    """The authors' per-trial attack shares of the reference cell, by policy."""
    out: dict[str, list[float]] = {}
    for policy in REFERENCE_POLICIES:
        shares = (attack_share(r) for r in reference_records(policy, reference))
        out[policy] = [s for s in shares if s is not None]
    return out


__all__ = [
    "REFERENCE_POLICIES",
    "AuthorsComparison",
    "authors_share_values",
    "authors_table",
    "compare",
    "reference_cell_records",
]
