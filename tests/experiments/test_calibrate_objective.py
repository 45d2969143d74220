"""The calibration objective on hand-made records: floors, z, the sum, missing keys."""

from __future__ import annotations

import math
from typing import Any

import pytest

from gutree.experiments.calibration.objective import (
    STATISTICS,
    attack_share,
    fit_table,
    floored_se,
    objective,
    summarise,
)


def rec(
    won: bool, lost: int, killed: int, energy: float, hp: float, **orders: int
) -> dict[str, Any]:
    return {"won": won, "explorers_lost": lost, "aliens_killed": killed,
            "explorer_energy_spent": energy, "explorer_hp_spent": hp, **orders}  # fmt: skip


# Two trials of ours (se = |x1 - x2| / 2 where the SD is above its floor), one of the
# authors' (sd 0, so se = the floor).
OURS = [
    rec(True, 10, 5, 1000.0, 2000.0, attack_orders=3, defend_orders=1),
    rec(False, 14, 5, 1200.0, 2040.0, attack_orders=1, defend_orders=1),
]
AUTHORS = [rec(True, 12, 8, 1000.0, 2000.0, attack_orders=1, defend_orders=0)]

# z**2 of each statistic, worked out by hand:
BY_HAND = {
    # ours 0.5, sd 0.707 > 0.2 -> se 0.5; authors 1, se 0.2
    "win_rate": 0.5**2 / (0.5**2 + 0.2**2),
    # ours 12, se 2; authors 12
    "explorers_lost": 0.0,
    # ours 5, sd 0 -> se 1 / sqrt(2); authors 8, se 1
    "aliens_killed": 3.0**2 / (0.5 + 1.0),
    # ours 1100, se 100; authors 1000, se 50
    "explorer_energy_spent": 100.0**2 / (100.0**2 + 50.0**2),
    # ours 2020, sd 28.3 < 50 -> se 50 / sqrt(2); authors 2000, se 50
    "explorer_hp_spent": 20.0**2 / (50.0**2 / 2 + 50.0**2),
    # ours (0.75 + 0.5) / 2 = 0.625, se 0.125; authors 1.0, se 0.1
    "attack_share": 0.375**2 / (0.125**2 + 0.1**2),
}


def test_the_objective_of_a_small_sample_is_the_hand_computed_sum() -> None:
    table = fit_table({"gut-fc": OURS}, {"gut-fc": AUTHORS})
    assert [r.statistic for r in table.rows] == list(BY_HAND)
    for row in table.rows:
        assert row.z is not None
        assert row.z**2 == pytest.approx(BY_HAND[row.statistic], rel=1e-12), row.statistic
    assert table.objective == pytest.approx(math.fsum(BY_HAND.values()), rel=1e-12)
    assert table.terms == 6
    # |z| <= 2: win rate (0.93), lost (0), energy (0.89), hp (0.33); not killed (2.45),
    # attack share (2.34)
    assert table.agree == 4


def test_the_three_policies_give_eighteen_terms_summed() -> None:
    ours = {p: OURS for p in ("gut-fc", "qmix-greedy", "gut-nc")}
    authors = {p: AUTHORS for p in ours}
    table = fit_table(ours, authors)
    assert table.terms == 18
    assert objective(ours, authors) == pytest.approx(3 * math.fsum(BY_HAND.values()), rel=1e-12)
    assert [r.policy for r in table.rows[::6]] == ["gut-fc", "qmix-greedy", "gut-nc"]


def test_records_without_order_counts_leave_the_attack_share_out() -> None:
    bare = [{k: v for k, v in r.items() if not k.endswith("_orders")} for r in OURS]
    table = fit_table({"gut-fc": bare}, {"gut-fc": AUTHORS})
    share = table.rows[-1]
    assert share.statistic == "attack_share" and share.ours is None and share.z is None
    assert table.terms == 5
    expected = math.fsum(v for k, v in BY_HAND.items() if k != "attack_share")
    assert table.objective == pytest.approx(expected, rel=1e-12)


def test_a_trial_without_any_order_has_no_attack_share() -> None:
    assert attack_share({"attack_orders": 0, "defend_orders": 0}) is None
    assert attack_share({"attack_orders": 3}) is None
    assert attack_share({"attack_orders": 3, "defend_orders": 1}) == 0.75
    stat = STATISTICS[-1]
    mixed = [*OURS, rec(True, 1, 1, 1.0, 1.0, attack_orders=0, defend_orders=0)]
    summary = summarise(stat, mixed)
    assert summary is not None and summary.n == 2 and summary.mean == 0.625


def test_the_floors_are_those_of_acceptance_1() -> None:
    floors = {s.name: s.floor for s in STATISTICS}
    assert floors == {
        "win_rate": 0.2,
        "explorers_lost": 1.0,
        "aliens_killed": 1.0,
        "explorer_energy_spent": 50.0,
        "explorer_hp_spent": 50.0,
        "attack_share": 0.1,
    }


@pytest.mark.parametrize(
    ("sd", "n", "floor", "se"),
    [(0.0, 10, 0.2, 0.2 / math.sqrt(10)), (0.1, 4, 0.2, 0.1), (0.5, 4, 0.2, 0.25),
     (0.0, 1, 50.0, 50.0), (80.0, 16, 50.0, 20.0)],
)  # fmt: skip
def test_the_se_is_the_floored_sd_over_root_n(sd: float, n: int, floor: float, se: float) -> None:
    assert floored_se(sd, n, floor) == pytest.approx(se, rel=1e-12)


def test_each_side_is_floored_separately() -> None:
    # Both sides won every trial: sd 0 on both, each se = 0.2 / sqrt(n) of its own n.
    ours = [rec(True, 1, 1, 1.0, 1.0)] * 40
    authors = [rec(True, 1, 1, 1.0, 1.0)] * 10
    row = fit_table({"gut-fc": ours}, {"gut-fc": authors}).rows[0]
    assert row.ours is not None and row.authors is not None
    assert row.ours.se == pytest.approx(0.2 / math.sqrt(40))
    assert row.authors.se == pytest.approx(0.2 / math.sqrt(10))
    assert row.z == 0.0


def test_a_single_trial_has_sd_zero_and_the_floor() -> None:
    summary = summarise(STATISTICS[3], [rec(True, 1, 1, 700.0, 1.0)])
    assert summary is not None
    assert (summary.n, summary.mean, summary.sd, summary.se) == (1, 700.0, 0.0, 50.0)
    assert summarise(STATISTICS[3], []) is None
    with pytest.raises(ValueError, match="n: must be >= 1"):
        floored_se(1.0, 0, 1.0)


def test_the_count_objective_counts_the_disagreeing_and_caps_the_rest() -> None:
    table = fit_table({"gut-fc": OURS}, {"gut-fc": AUTHORS})
    capped = math.fsum(min(v, 4.0) for v in BY_HAND.values())
    # aliens killed (z^2 6.0) and the attack share (z^2 5.6) disagree
    assert table.agree == 4
    assert table.capped == pytest.approx(capped, rel=1e-12)
    assert table.count_objective == pytest.approx(200.0 + capped, rel=1e-12)
    assert table.value("count") == table.count_objective
    assert table.value("sum-z2") == table.objective
    with pytest.raises(ValueError, match=r"^objective: must be one of sum-z2, count, got 'x'$"):
        table.value("x")


def _shifted(z: list[float]) -> Any:
    """A fit table whose rows have the given z (ours shifted from the authors' means)."""
    from gutree.experiments.calibration.objective import FitRow, FitTable, Summary

    rows = []
    for k, zk in enumerate(z):
        theirs = Summary(n=1, mean=0.0, sd=0.0, se=1.0 / math.sqrt(2.0))
        ours = Summary(n=1, mean=zk, sd=0.0, se=1.0 / math.sqrt(2.0))
        rows.append(FitRow("p", f"s{k}", ours, theirs))
    return FitTable(tuple(rows))


@pytest.mark.parametrize("seed", range(20))
def test_more_agreeing_statistics_always_give_a_smaller_count_objective(seed: int) -> None:
    import numpy as np

    rng = np.random.default_rng(seed)
    a, b = (_shifted(list(rng.normal(0.0, 3.0, size=18))) for _ in range(2))
    if a.agree != b.agree:
        more, fewer = (a, b) if a.agree > b.agree else (b, a)
        assert more.count_objective < fewer.count_objective
    # while the sum of z^2 need not follow the count: a far outlier outweighs it
    outlier = _shifted([0.0] * 17 + [30.0])
    spread = _shifted([2.5] * 18)
    assert outlier.agree > spread.agree
    assert outlier.count_objective < spread.count_objective
    assert outlier.objective > spread.objective
