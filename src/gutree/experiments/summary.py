"""Per-cell summaries of records: win rate (Wilson) and costs (seeded bootstrap)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from gutree.experiments import metrics as m
from gutree.experiments.stats import (
    TOO_FEW_KILLS,
    TOO_FEW_WINS,
    Interval,
    bootstrap_ratio,
    bootstrap_rng,
    mark_thin,
    wilson,
)
from gutree.experiments.trial import Record


@dataclass(frozen=True)
class CellSummary:
    """What the tables show for one cell."""

    cell: str
    experiment: str
    explorers: int
    aliens: int
    policy: str
    alien_policy: str
    info: str
    mountains: int
    n: int
    wins: int
    win_rate: Interval
    energy_per_win: Interval
    hp_per_win: Interval
    lost_per_kill: Interval
    hp_per_kill: Interval

    @property
    def ratio(self) -> str:
        """``E:A``."""
        return f"{self.explorers}:{self.aliens}"


def group_by_cell(records: Sequence[Record]) -> dict[str, list[Record]]:
    """Records grouped by cell id, in first-seen order, trials sorted."""
    groups: dict[str, list[Record]] = {}
    for record in records:
        groups.setdefault(str(record["cell"]), []).append(record)
    return {k: sorted(v, key=lambda r: int(r["trial"])) for k, v in groups.items()}


def experiment_of(cell_id: str) -> str:
    """The experiment prefix of a cell id (``interaction``, ``information``, ...)."""
    return cell_id.split("/", 1)[0]


def summarize_cell(cell_id: str, rows: Sequence[Record], seed: int) -> CellSummary:
    """The summary of one cell; bootstraps seeded by ``(seed, cell id, quantity)``."""
    first = rows[0]
    won = m.values(rows, m.WON)
    kills = m.values(rows, m.KILLED)

    def boot(num: str, den: list[float], what: str) -> Interval:
        """The ratio interval, marked when too thin (:func:`stats.too_few_for_interval`)."""
        iv = bootstrap_ratio(m.values(rows, num), den, bootstrap_rng(seed, f"{cell_id}|{what}"))
        note = TOO_FEW_KILLS if den is kills else TOO_FEW_WINS
        return mark_thin(iv, sum(d > 0 for d in den), note)

    wins = int(sum(won))
    return CellSummary(
        cell=cell_id,
        experiment=experiment_of(cell_id),
        explorers=int(first["explorers"]),
        aliens=int(first["aliens"]),
        policy=str(first["policy"]),
        alien_policy=str(first["alien_policy"]),
        info=str(first["info"]),
        mountains=int(first["mountains"]),
        n=len(rows),
        wins=wins,
        win_rate=wilson(wins, len(rows)),
        energy_per_win=boot(m.ENERGY, won, "energy_per_win"),
        hp_per_win=boot(m.HP, won, "hp_per_win"),
        lost_per_kill=boot(m.LOST, kills, "lost_per_kill"),
        hp_per_kill=boot(m.HP, kills, "hp_per_kill"),
    )


def summarize(records: Sequence[Record], seed: int) -> dict[str, CellSummary]:
    """Summaries of every cell in ``records``."""
    m.check_columns(records)
    return {cid: summarize_cell(cid, rows, seed) for cid, rows in group_by_cell(records).items()}
