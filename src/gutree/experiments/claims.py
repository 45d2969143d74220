"""The paper's claims, judged by one fixed rule.

A claim of a difference ``D`` in a direction (``D > 0`` or ``D < 0``) is *supported* when
the 95% interval of ``D`` excludes 0 in the claimed direction, *contradicted* when it
excludes 0 the other way, and *not resolved* otherwise (including when ``D`` is not
available, e.g. a cost per win of a cell with no win).

The counting claim (the linear predictor closer to complete information than the
polynomial one in at least 4 of the 5 ratios) is judged ratio by ratio with the same rule,
then: supported when at least 4 ratios are supported, contradicted when at least 2 are
contradicted (so 4 can no longer hold), not resolved otherwise.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from gutree.experiments import metrics as m
from gutree.experiments.paper import INFO_LABELS as INFO_ORDER
from gutree.experiments.stats import (
    NA,
    Interval,
    bootstrap_ratio_difference,
    bootstrap_rng,
    newcombe_difference,
)
from gutree.experiments.summary import group_by_cell
from gutree.experiments.trial import Record

SUPPORTED = "supported"
CONTRADICTED = "contradicted"
NOT_RESOLVED = "not resolved"


@dataclass(frozen=True)
class Claim:
    """One judged claim: what it says, the difference measured, and the verdict."""

    claim_id: str
    text: str
    difference: str
    direction: int
    interval: Interval
    verdict: str


def verdict(interval: Interval, direction: int) -> str:
    """The fixed rule; ``direction`` is +1 (claimed ``D > 0``) or -1 (``D < 0``)."""
    if direction not in (1, -1):
        raise ValueError(f"direction: must be +1 or -1, got {direction}")
    side = interval.excludes_zero()
    if side == 0:
        return NOT_RESOLVED
    return SUPPORTED if side == direction else CONTRADICTED


def _find(cells: dict[str, list[Record]], **want: object) -> list[Record] | None:
    for rows in cells.values():
        if all(rows[0].get(k) == v for k, v in want.items()):
            return rows
    return None


def _win_counts(rows: Sequence[Record]) -> tuple[int, int]:
    return int(sum(bool(r[m.WON]) for r in rows)), len(rows)


def _make(cid: str, text: str, diff: str, direction: int, interval: Interval) -> Claim:
    return Claim(cid, text, diff, direction, interval, verdict(interval, direction))


def interaction_claims(records: Sequence[Record], seed: int) -> list[Claim]:
    """GUT (FC) wins more at 20v30; PC and FC lower per-kill costs against NC."""
    cells = {c: r for c, r in group_by_cell(records).items() if c.startswith("interaction/")}
    out: list[Claim] = []
    if not cells:
        return out
    fc = _find(cells, explorers=20, aliens=30, policy="gut-fc")
    for other in ("gut-nc", "qmix-greedy", "gut-pc"):
        rows = _find(cells, explorers=20, aliens=30, policy=other)
        iv = newcombe_difference(*_win_counts(fc), *_win_counts(rows)) if fc and rows else NA
        out.append(
            _make(
                f"fc-wins-more-{other}",
                f"GUT (FC) wins more than {other} at 20v30",
                f"WR(gut-fc) - WR({other})",
                1,
                iv,
            )
        )
    ratios = sorted({(int(r[0]["explorers"]), int(r[0]["aliens"])) for r in cells.values()})
    for e, a in ratios:
        nc = _find(cells, explorers=e, aliens=a, policy="gut-nc")
        for coop in ("gut-pc", "gut-fc"):
            rows = _find(cells, explorers=e, aliens=a, policy=coop)
            for col, what in ((m.HP, "HP cost"), (m.LOST, "explorers lost")):
                label = f"{coop}-{col}-per-kill-{e}v{a}"
                iv = NA
                if nc and rows:
                    iv = bootstrap_ratio_difference(
                        (m.values(rows, col), m.values(rows, m.KILLED)),
                        (m.values(nc, col), m.values(nc, m.KILLED)),
                        bootstrap_rng(seed, label),
                    )
                out.append(
                    _make(
                        label,
                        f"{coop} lowers {what} per alien killed vs gut-nc at {e}v{a}",
                        f"{what}/kill({coop}) - {what}/kill(gut-nc)",
                        -1,
                        iv,
                    )
                )
    return out


def mountain_claims(records: Sequence[Record], seed: int) -> list[Claim]:
    """Mountains (with QMIX-style aliens) raise energy and HP cost per win at 25:25."""
    groups = group_by_cell(records)
    mount = {c: r for c, r in groups.items() if c.startswith("mountains/")}
    info = {c: r for c, r in groups.items() if c.startswith("information/")}
    out: list[Claim] = []
    order = list(INFO_ORDER)

    def rank(rows: list[Record]) -> int:
        name = rows[0]["info"]
        return order.index(name) if name in order else len(order)

    ranked = sorted(mount.values(), key=rank)
    for rows in ranked:
        e, a, name = rows[0]["explorers"], rows[0]["aliens"], rows[0]["info"]
        base = _find(info, explorers=e, aliens=a, info=name)
        for col, what in ((m.ENERGY, "energy"), (m.HP, "HP")):
            label = f"mountains-raise-{col}-per-win-{name}"
            iv = NA
            if base:
                iv = bootstrap_ratio_difference(
                    (m.values(rows, col), m.values(rows, m.WON)),
                    (m.values(base, col), m.values(base, m.WON)),
                    bootstrap_rng(seed, label),
                )
            out.append(
                _make(
                    label,
                    f"mountains raise {what} cost per win ({name}, {e}:{a})",
                    f"C_{what}/w(mountains) - C_{what}/w(none)",
                    1,
                    iv,
                )
            )
    return out


def _closeness_interval(
    lin: Sequence[Record],
    poly: Sequence[Record],
    com: Sequence[Record],
    rng: np.random.Generator,
    n_boot: int = 2000,
) -> Interval:
    """Interval of ``|WR_poly - WR_com| - |WR_lin - WR_com|`` (bootstrap over trials)."""
    w = [np.asarray(m.values(rows, m.WON), dtype=float) for rows in (lin, poly, com)]

    def stat(x: list[NDArray[np.float64]]) -> NDArray[np.float64]:
        lin_r, poly_r, com_r = (np.asarray(v.mean(axis=-1), dtype=float) for v in x)
        out: NDArray[np.float64] = np.abs(poly_r - com_r) - np.abs(lin_r - com_r)
        return out

    est = float(stat(w))
    boots = [v[rng.integers(0, v.size, size=(n_boot, v.size))] for v in w]
    lo, hi = np.quantile(stat(boots), [0.025, 0.975])
    return Interval(est, float(lo), float(hi))


def information_claims(records: Sequence[Record], seed: int) -> list[Claim]:
    """Linear closer to complete than polynomial, per ratio, and the 4-of-5 rule."""
    cells = {c: r for c, r in group_by_cell(records).items() if c.startswith("information/")}
    ratios = sorted(
        {(int(r[0]["explorers"]), int(r[0]["aliens"])) for r in cells.values()},
        key=lambda ea: (ea[0], -ea[1]),  # the paper's order: 20:30, 20:25, 25:25, ...
    )
    out: list[Claim] = []
    for e, a in ratios:
        lin, poly, com = (
            _find(cells, explorers=e, aliens=a, info=i) for i in ("linear", "poly", "complete")
        )
        label = f"linear-closer-{e}:{a}"
        iv = (
            _closeness_interval(lin, poly, com, bootstrap_rng(seed, label))
            if lin and poly and com
            else NA
        )
        out.append(
            _make(
                label,
                f"linear closer to complete than poly at {e}:{a}",
                "|WR_poly - WR_com| - |WR_lin - WR_com|",
                1,
                iv,
            )
        )
    if out:
        sup = sum(c.verdict == SUPPORTED for c in out)
        con = sum(c.verdict == CONTRADICTED for c in out)
        need = 4 if len(out) >= 5 else len(out)
        v = SUPPORTED if sup >= need else CONTRADICTED if con > len(out) - need else NOT_RESOLVED
        out.append(
            Claim(
                "linear-closer-4-of-5",
                f"linear closer to complete than poly in >= {need} of {len(out)} ratios",
                f"{sup} supported, {con} contradicted of {len(out)}",
                1,
                NA,
                v,
            )
        )
    return out


def all_claims(records: Sequence[Record], seed: int) -> list[Claim]:
    """Every claim the records can speak to."""
    m.check_columns(records)
    return (
        interaction_claims(records, seed)
        + mountain_claims(records, seed)
        + information_claims(records, seed)
    )
