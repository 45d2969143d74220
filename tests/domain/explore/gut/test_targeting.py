"""Target-ranking rules: the plain rankers, and the compiled ones pinned against them."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore.targeting import (
    GUT_RULES,
    HIGHEST,
    LOWEST,
    LOWEST_HP,
    NEAREST,
    RULES,
    first_ranked,
    nearest_each,
    pairwise_distances,
    pick,
    rank_targets,
    rank_targets_single,
    ranking,
    rule_code,
    rule_key,
    rule_keys,
)

SEEKERS = np.array([[0.0, 0.0], [2.0, 0.0]])
TARGETS = np.array([[10.0, 0.0], [1.0, 3.0], [-5.0, 0.0], [1.0, -3.0]])
ATTACK = np.array([0.5, 1.0, 0.2, 1.0])
HP = np.array([40.0, 10.0, 90.0, 10.0])


def test_rules_rank_as_defined() -> None:
    # mean distances: 9, sqrt(10), 6, sqrt(10)
    assert rank_targets_single("nearest", SEEKERS, TARGETS, ATTACK, HP).tolist() == [1, 3, 2, 0]
    assert rank_targets_single("lowest", SEEKERS, TARGETS, ATTACK, HP).tolist() == [2, 0, 1, 3]
    assert rank_targets_single("highest", SEEKERS, TARGETS, ATTACK, HP).tolist() == [1, 3, 0, 2]
    assert rank_targets_single("lowest-hp", SEEKERS, TARGETS, ATTACK, HP).tolist() == [1, 3, 0, 2]


def test_nearest_and_lowest_are_distinct_lists() -> None:
    # the authors' code aliased them; here they differ
    a = rank_targets_single("nearest", SEEKERS, TARGETS, ATTACK, HP)
    b = rank_targets_single("lowest", SEEKERS, TARGETS, ATTACK, HP)
    assert a.tolist() != b.tolist()


def test_padded_targets_rank_last_and_padded_seekers_are_ignored() -> None:
    s = np.array([[[0.0, 0.0], [100.0, 100.0]]])
    t = np.array([[[3.0, 0.0], [1.0, 0.0], [0.0, 0.0]]])
    d = pairwise_distances(s, t)
    got = rank_targets(
        "nearest",
        d,
        np.array([[True, False]]),
        np.zeros((1, 3)),
        np.zeros((1, 3)),
        np.array([[True, True, False]]),
    )
    assert got.tolist() == [[1, 0, 2]]
    near = nearest_each(d, np.array([[True, True, False]]))
    assert near.tolist() == [[1, 0]]  # (100, 100) is closer to (3, 0) than to (1, 0)


def test_unknown_rule() -> None:
    with pytest.raises(ValueError, match="rule: must be one of"):
        rank_targets_single("weakest", SEEKERS, TARGETS, ATTACK, HP)


# ---------------------------------------------- compiled rankers pinned to the plain ones
def _random_state(
    rng: np.random.Generator,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, int]:
    """Seekers and targets on a coarse grid with few distinct abilities and HPs, so that
    distances, abilities and HPs tie often; ``count`` present targets, then padding.
    Up to 40 targets: both of :func:`ranking`'s sorts (insertion, argsort) are used."""
    n, size = int(rng.integers(1, 6)), int(rng.integers(1, 41))
    seekers = rng.integers(0, 4, (n, 2)).astype(np.float64)
    targets = rng.integers(0, 4, (size, 2)).astype(np.float64)
    attack = rng.choice([0.0, 0.5, 1.0, 0.1 + 0.2, 0.3], size)
    hp = rng.choice([10.0, 20.0, 30.0], size)
    return seekers, targets, attack, hp, int(rng.integers(0, size + 1))


def _plain(rule: str, seekers, targets, attack, hp, count):  # type: ignore[no-untyped-def]
    d = pairwise_distances(seekers[None], targets[None])
    mask = np.arange(targets.shape[0])[None] < count
    ones = np.ones((1, seekers.shape[0]), dtype=bool)
    order = rank_targets(rule, d, ones, attack[None], hp[None], mask)[0]
    mean_d = rule_keys("nearest", d, ones, attack[None], hp[None])[0]
    return order, mean_d, d[0]


@pytest.mark.parametrize("rule", RULES)
def test_the_compiled_ranking_is_the_plain_ranking(rule: str) -> None:
    rng = np.random.default_rng(np.random.SeedSequence(9))
    ties = 0
    for _ in range(300):
        seekers, targets, attack, hp, count = _random_state(rng)
        want, mean_d, _ = _plain(rule, seekers, targets, attack, hp, count)
        keys = np.full(targets.shape[0], np.nan)
        got = np.full(targets.shape[0], -1, dtype=np.int64)
        ranking(rule_code(rule), mean_d, attack, hp, count, keys, got)
        assert got.tolist() == want.tolist()
        present = rule_keys(rule, mean_d[None, None], np.ones((1, 1), bool), attack[None],
                            hp[None])[0][:count]  # fmt: skip
        ties += np.unique(present).size < count
    assert ties > 100  # the inputs do exercise the tie rule


@pytest.mark.parametrize("rule", RULES)
def test_first_ranked_and_a_pick_scan_give_the_plain_rankings_first(rule: str) -> None:
    rng = np.random.default_rng(np.random.SeedSequence(10))
    code = rule_code(rule)
    for _ in range(300):
        seekers, targets, attack, hp, count = _random_state(rng)
        want, mean_d, _ = _plain(rule, seekers, targets, attack, hp, count)
        first = first_ranked(code, mean_d, attack, hp, count)
        assert first == (want[0] if count else -1)
        # a scan over the present targets in index order, as the env does
        best_key, best = np.inf, -1
        for j in range(count):
            best_key, best = pick(rule_key(code, mean_d[j], attack[j], hp[j]), best_key, best, j)
        assert best == first


def test_first_ranked_nearest_is_each_seekers_own_nearest() -> None:
    rng = np.random.default_rng(np.random.SeedSequence(11))
    for _ in range(300):
        seekers, targets, attack, hp, count = _random_state(rng)
        if count == 0:
            continue
        _, _, d = _plain("nearest", seekers, targets, attack, hp, count)
        want = nearest_each(d[None], (np.arange(targets.shape[0]) < count)[None])[0]
        got = [first_ranked(NEAREST, d[i], attack, hp, count) for i in range(d.shape[0])]
        assert got == want.tolist()


def test_one_list_of_rules_with_codes_and_views() -> None:
    from gutree.domain.explore.env.spaces import RULE_NAMES
    from gutree.domain.explore.gut.features import TARGET_RULES
    from gutree.domain.explore.gut.features_kernel import RANKED_RULES

    assert [rule_code(r) for r in RULES] == list(range(len(RULES)))
    named = ("nearest", "lowest", "highest", "lowest-hp")
    assert tuple(rule_code(r) for r in named) == (NEAREST, LOWEST, HIGHEST, LOWEST_HP)
    assert RULE_NAMES == RULES
    assert TARGET_RULES == GUT_RULES == ("nearest", "lowest", "highest")
    assert RANKED_RULES == (NEAREST, LOWEST, HIGHEST)
    with pytest.raises(ValueError, match=r"rule: must be one of \('nearest'"):
        rule_code("weakest")
