"""Target-ranking rules."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore.targeting import (
    nearest_each,
    pairwise_distances,
    rank_targets,
    rank_targets_single,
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
