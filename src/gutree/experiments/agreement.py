"""Where a run agrees with the paper: one row per (paper cell, statistic).

For every cell of the paper's two tables, the paper's value beside ours with its 95%
interval, and whether the paper's value lies inside that interval. The statistics are the
win rate of every cell (Wilson interval) and, for the system-utility cells, the energy and
HP spent per win (bootstrap intervals). The status of a row is one of:

- ``yes`` / ``no``: the paper's value lies inside / outside our interval (bounds included);
- ``too few wins for an interval``: a bootstrap interval from fewer than 2 won trials or
  with a bound equal to its estimate (:func:`gutree.experiments.stats.too_few_for_interval`),
  which has nothing to test;
- ``n/a (no win)``: our cell has no win, so it has no cost per win;
- ``not run``: the run holds no record of that cell.

Below the table come the counts of the claims' verdicts (:mod:`gutree.experiments.claims`).
"""

from __future__ import annotations

import csv
import io
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from gutree.experiments import paper
from gutree.experiments.claims import CONTRADICTED, NOT_RESOLVED, SUPPORTED, Claim
from gutree.experiments.stats import TOO_FEW_WINS, Interval
from gutree.experiments.summary import CellSummary

INSIDE = "yes"
OUTSIDE = "no"
NO_WIN = "n/a (no win)"
NOT_RUN = "not run"
STATUSES: tuple[str, ...] = (INSIDE, OUTSIDE, TOO_FEW_WINS, NO_WIN, NOT_RUN)

WIN_RATE = "win rate"
ENERGY_PER_WIN = "energy per win (C_se/w)"
HP_PER_WIN = "HP per win (C_shp/w)"


@dataclass(frozen=True)
class Agreement:
    """One paper value against ours."""

    experiment: str
    explorers: int
    aliens: int
    mountains: int
    policy: str
    alien_policy: str
    info: str
    statistic: str
    paper: float
    ours: Interval | None
    trials: int
    wins: int
    status: str

    @property
    def cell(self) -> str:
        """A short name: ``20v30 GUT (FC)`` or ``25:25 m2 Incom L``."""
        if self.experiment == "interaction":
            return f"{self.explorers}v{self.aliens} {paper.POLICY_LABELS[self.policy]}"
        where = f" m{self.mountains}" if self.mountains else ""
        return f"{self.explorers}:{self.aliens}{where} {paper.INFO_LABELS[self.info]}"


def status_of(paper_value: float, ours: Interval | None, bootstrap: bool) -> str:
    """The status rule of the module docstring."""
    if ours is None:
        return NOT_RUN
    if ours.estimate is None:
        return NO_WIN
    if bootstrap and ours.note:
        return ours.note
    assert ours.low is not None and ours.high is not None
    return INSIDE if ours.low <= paper_value <= ours.high else OUTSIDE


def _find(summaries: Sequence[CellSummary], **want: object) -> CellSummary | None:
    for s in summaries:
        if all(getattr(s, k) == v for k, v in want.items()):
            return s
    return None


def _row(
    where: dict[str, int | str], statistic: str, ref: float, s: CellSummary | None
) -> Agreement:
    ours = None
    if s is not None:
        ours = {
            WIN_RATE: s.win_rate,
            ENERGY_PER_WIN: s.energy_per_win,
            HP_PER_WIN: s.hp_per_win,
        }[statistic]
    return Agreement(
        experiment=str(where["experiment"]),
        explorers=int(where["explorers"]),
        aliens=int(where["aliens"]),
        mountains=int(where["mountains"]),
        policy=str(where["policy"]),
        alien_policy=str(where["alien_policy"]),
        info=str(where["info"]),
        statistic=statistic,
        paper=ref,
        ours=ours,
        trials=0 if s is None else s.n,
        wins=0 if s is None else s.wins,
        status=status_of(ref, ours, bootstrap=statistic != WIN_RATE),
    )


def agreements(summaries: Sequence[CellSummary]) -> list[Agreement]:
    """Every paper value, in the paper's order, against the matching cell of ``summaries``."""
    out: list[Agreement] = []
    for (e, a), by_policy in paper.INTERACTION_WIN_RATE.items():
        for policy, ref in by_policy.items():
            where: dict[str, int | str] = dict(
                experiment="interaction", explorers=e, aliens=a, mountains=0,
                policy=policy, alien_policy="self", info="complete",
            )  # fmt: skip
            out.append(_row(where, WIN_RATE, ref, _find(summaries, **where)))
    for (e, a, mtn), by_info in paper.SYSTEM_UTILITY.items():
        experiment = "mountains" if mtn else "information"
        aliens_policy = "qmix-greedy" if mtn else "self"
        for info, values in by_info.items():
            where = dict(
                experiment=experiment, explorers=e, aliens=a, mountains=mtn,
                policy="gut-fc", alien_policy=aliens_policy, info=info,
            )  # fmt: skip
            found = _find(summaries, **where)
            for statistic, ref in zip((WIN_RATE, ENERGY_PER_WIN, HP_PER_WIN), values, strict=True):
                out.append(_row(where, statistic, ref, found))
    return out


def _fmt(row: Agreement) -> tuple[str, str]:
    percent = row.statistic == WIN_RATE
    ref = f"{row.paper * 100:.0f}%" if percent else f"{row.paper:.2f}"
    if row.ours is None:
        return ref, NOT_RUN
    ours = row.ours.format(0 if percent else 2, percent)
    if row.ours.note and row.ours.estimate is not None:
        ours = f"{row.ours.estimate:.2f}"  # the note is the row's status
    return ref, f"{ours} ({row.wins}/{row.trials} won)"


HEADER: tuple[str, ...] = ("cell", "statistic", "paper", "ours [95% CI]", "paper inside?")


def agreement_rows(rows: Sequence[Agreement]) -> list[tuple[str, ...]]:
    """The rows as display strings (``HEADER``'s columns)."""
    return [(r.cell, r.statistic, *_fmt(r), r.status) for r in rows]


def status_counts(rows: Sequence[Agreement]) -> dict[str, int]:
    """How many rows have each status (every status listed, zeros included)."""
    return {s: sum(r.status == s for r in rows) for s in STATUSES}


def claim_counts(claims: Sequence[Claim]) -> dict[str, int]:
    """How many claims are supported, contradicted, not resolved."""
    return {v: sum(c.verdict == v for c in claims) for v in (SUPPORTED, CONTRADICTED, NOT_RESOLVED)}


def summary_lines(rows: Sequence[Agreement], claims: Sequence[Claim]) -> list[str]:
    """The two sentences under the table: cells inside, and the claims' verdicts."""
    counts = status_counts(rows)
    inside = ", ".join(f"{k}: {v}" for k, v in counts.items())
    verdicts = claim_counts(claims)
    judged = ", ".join(f"{v} {k}" for k, v in verdicts.items())
    return [
        f"Paper value inside our 95% interval, over {len(rows)} paper values: {inside}.",
        f'Claims ({len(claims)}): {judged} (see "The paper\'s claims" below).',
    ]


def _num(x: float | None) -> str:
    return "" if x is None else repr(x)


def _cols(iv: Interval | None) -> tuple[str, str, str]:
    if iv is None:
        return "", "", ""
    return _num(iv.estimate), _num(iv.low), _num(iv.high)


def _csv(header: Sequence[str], rows: Iterable[Sequence[object]]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return out.getvalue()


def agreement_csv(rows: Sequence[Agreement]) -> str:
    """``tables/agreement.csv``: one row per paper value, numbers unformatted."""
    header = ("experiment", "explorers", "aliens", "mountains", "policy", "alien_policy",
              "info", "statistic", "paper", "ours", "ours_low", "ours_high", "trials", "wins",
              "status")  # fmt: skip
    return _csv(header, (
        (r.experiment, r.explorers, r.aliens, r.mountains, r.policy, r.alien_policy, r.info,
         r.statistic, repr(r.paper), *_cols(r.ours), r.trials, r.wins, r.status)
        for r in rows
    ))  # fmt: skip


def claims_csv(claims: Sequence[Claim]) -> str:
    """``tables/claims.csv``: every claim, its difference, interval and verdict."""
    header = ("claim_id", "claim", "difference", "direction", "estimate", "low", "high",
              "verdict")  # fmt: skip
    return _csv(header, (
        (c.claim_id, c.text, c.difference, c.direction, *_cols(c.interval), c.verdict)
        for c in claims
    ))  # fmt: skip
