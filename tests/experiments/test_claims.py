"""The fixed claims rule, and the claims on synthetic records."""

from __future__ import annotations

from typing import Any

import pytest

from gutree.experiments.claims import (
    CONTRADICTED,
    NOT_RESOLVED,
    SUPPORTED,
    information_claims,
    interaction_claims,
    mountain_claims,
    verdict,
)
from gutree.experiments.stats import NA, Interval


@pytest.mark.parametrize(
    ("iv", "direction", "expected"),
    [
        (Interval(0.3, 0.1, 0.5), 1, SUPPORTED),
        (Interval(0.3, 0.1, 0.5), -1, CONTRADICTED),
        (Interval(-0.3, -0.5, -0.1), -1, SUPPORTED),
        (Interval(-0.3, -0.5, -0.1), 1, CONTRADICTED),
        (Interval(0.1, -0.1, 0.3), 1, NOT_RESOLVED),
        (Interval(0.0, 0.0, 0.3), 1, NOT_RESOLVED),  # touching 0 does not exclude it
        (NA, 1, NOT_RESOLVED),
    ],
)
def test_rule(iv: Interval, direction: int, expected: str) -> None:
    assert verdict(iv, direction) == expected


def test_rule_rejects_bad_direction() -> None:
    with pytest.raises(ValueError, match="direction"):
        verdict(Interval(1, 0.5, 1.5), 0)


def _rows(cell: str, n: int, wins: int, **fields: Any) -> list[dict[str, Any]]:
    base = {
        "explorers": 20,
        "aliens": 30,
        "policy": "gut-fc",
        "alien_policy": "self",
        "info": "complete",
        "mountains": 0,
        "explorer_energy_spent": 100.0,
        "explorer_hp_spent": 100.0,
        "explorers_lost": 2,
        "aliens_killed": 4,
    }
    base.update(fields)
    return [dict(base, cell=cell, trial=t, seed=t, won=t < wins, steps=1) for t in range(n)]


def _interaction(fc_wins: int, other_wins: int) -> list[dict[str, Any]]:
    recs = _rows("interaction/fc", 100, fc_wins)
    for p in ("gut-nc", "qmix-greedy", "gut-pc"):
        recs += _rows(f"interaction/{p}", 100, other_wins, policy=p)
    return recs


def test_fc_wins_more_supported_contradicted_unresolved() -> None:
    def verdicts(fc: int, other: int) -> set[str]:
        return {
            c.verdict
            for c in interaction_claims(_interaction(fc, other), 1)
            if c.claim_id.startswith("fc-wins-more")
        }

    assert verdicts(90, 30) == {SUPPORTED}
    assert verdicts(30, 90) == {CONTRADICTED}
    assert verdicts(50, 52) == {NOT_RESOLVED}


def test_cooperation_lowers_per_kill_costs() -> None:
    recs = _rows(
        "interaction/nc", 50, 20, policy="gut-nc", explorer_hp_spent=400.0, explorers_lost=8
    )
    recs += _rows("interaction/fc", 50, 20, explorer_hp_spent=100.0, explorers_lost=1)
    claims = [
        c
        for c in interaction_claims(recs, 1)
        if "per-kill" in c.claim_id and "gut-fc" in c.claim_id
    ]
    assert len(claims) == 2 and all(c.verdict == SUPPORTED for c in claims)
    missing_pc = [c for c in interaction_claims(recs, 1) if "gut-pc" in c.claim_id]
    assert missing_pc and all(c.verdict == NOT_RESOLVED for c in missing_pc)


def test_mountains_raise_cost_per_win_and_no_win_is_unresolved() -> None:
    base = dict(explorers=25, aliens=25)
    recs = _rows("information/c", 30, 30, explorer_energy_spent=100.0, **base)
    recs += _rows("mountains/c", 30, 15, mountains=2, explorer_energy_spent=150.0, **base)
    energy = [c for c in mountain_claims(recs, 1) if "energy" in c.claim_id]
    assert [c.verdict for c in energy] == [SUPPORTED]
    recs_no_win = _rows("information/c", 30, 30, **base) + _rows(
        "mountains/c", 30, 0, mountains=2, **base
    )
    assert all(
        c.verdict == NOT_RESOLVED and not c.interval.available
        for c in mountain_claims(recs_no_win, 1)
    )


def _info(wins: dict[tuple[int, int], tuple[int, int, int]]) -> list[dict[str, Any]]:
    recs: list[dict[str, Any]] = []
    for (e, a), (w_com, w_lin, w_poly) in wins.items():
        for info, w in (("complete", w_com), ("linear", w_lin), ("poly", w_poly)):
            recs += _rows(f"information/{e}:{a}/{info}", 100, w, explorers=e, aliens=a, info=info)
    return recs


RATIOS = [(20, 30), (20, 25), (25, 25), (25, 20), (30, 20)]


def test_linear_closer_four_of_five() -> None:
    good = _info({r: (90, 85, 30) for r in RATIOS})
    overall = information_claims(good, 1)[-1]
    assert overall.claim_id == "linear-closer-4-of-5" and overall.verdict == SUPPORTED
    bad = _info({r: (90, 30, 85) for r in RATIOS})
    assert information_claims(bad, 1)[-1].verdict == CONTRADICTED
    mixed = _info({r: (90, 85, 30) if i < 3 else (90, 88, 89) for i, r in enumerate(RATIOS)})
    assert information_claims(mixed, 1)[-1].verdict == NOT_RESOLVED
