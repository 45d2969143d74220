"""``check_tree``: shapes, labels, utility outputs and the CP module's probability axioms.

Built from small checks; each raises ``ValueError`` with a message naming the level and the
problem (the messages are listed in ``docs/tree.md``).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from gutree.tree.evaluate import LevelSolution, compute_payoffs
from gutree.tree.gut import GUT, resolve_batch
from gutree.tree.level import Level, check_labels

__all__ = ["PROB_ATOL", "check_tree"]

PROB_ATOL = 1e-9
"""Absolute tolerance of a strategy's sum; a unit's situation probabilities get twice it
(the product of two sums each within ``PROB_ATOL`` of 1) and the joint ``3 * w`` times."""


def check_tree(
    gut_or_levels: GUT | Sequence[Level], states: object = None, batch_size: int | None = None
) -> GUT:
    """Check a GUT (or the levels of one) and, given states, its utilities and probabilities.

    Parameters
    ----------
    gut_or_levels
        A :class:`GUT` or a sequence of :class:`Level`.
    states
        Optional batch of states; when given, every unit's payoffs are computed and solved.
    batch_size
        Number of states in ``states``; left out, :func:`gutree.tree.gut.batch_size_of`.

    Returns
    -------
    GUT
        The checked tree.

    Raises
    ------
    ValueError
        On the first problem found.
    """
    gut = gut_or_levels if isinstance(gut_or_levels, GUT) else GUT(gut_or_levels)
    for level in gut.levels:
        check_labels(level.name, "row", level.row_labels)
        check_labels(level.name, "col", level.col_labels)
    if states is None:
        return gut
    batch_size = resolve_batch(states, batch_size)
    sols = gut.solve_all(states, batch_size)
    for level, sol in zip(gut.levels, sols, strict=True):
        _check_unit_probabilities(level, sol)
    _check_joint(gut, sols)
    _check_row_children(gut, states, batch_size, sols)
    return gut


def _check_unit_probabilities(level: Level, sol: LevelSolution) -> None:
    for side, strat in (("row", sol.row_strategies), ("col", sol.col_strategies)):
        if (strat < -PROB_ATOL).any():
            raise ValueError(f"Level {level.name!r}: negative {side} strategy probability")
        if (np.abs(strat.sum(axis=-1) - 1.0) > PROB_ATOL).any():
            raise ValueError(f"Level {level.name!r}: {side} strategy does not sum to 1")
    p = sol.probs
    if (p < -PROB_ATOL).any():
        raise ValueError(f"Level {level.name!r}: negative situation probability")
    sums = p.sum(axis=(-2, -1))
    if (np.abs(sums - 1.0) > 2 * PROB_ATOL).any():
        worst = float(sums.flat[int(np.argmax(np.abs(sums - 1.0)))])
        raise ValueError(
            f"Level {level.name!r}: situation probabilities of a unit sum to {worst:.12g}, not 1"
        )


def _check_joint(gut: GUT, sols: Sequence[LevelSolution]) -> None:
    """Sum-product from the leaves: the joint over all complete paths must sum to 1."""
    child: npt.NDArray[np.float64] | None = None
    for level, sol in zip(reversed(gut.levels), reversed(sols), strict=True):
        p = sol.probs
        b, u, l_i, m_i = p.shape
        if child is None:
            tot = p.sum(axis=(-2, -1))
        elif level.children == "situation":
            tot = (p * child.reshape(b, u, l_i, m_i)).sum(axis=(-2, -1))
        else:
            tot = (p * child.reshape(b, u, l_i, 1)).sum(axis=(-2, -1))
        child = tot
    assert child is not None
    err = np.abs(child - 1.0)
    if (err > 3 * len(gut.levels) * PROB_ATOL).any():
        worst = float(child.flat[int(np.argmax(err))])
        raise ValueError(f"GUT: joint probability over all paths sums to {worst:.12g}, not 1")


def _check_row_children(
    gut: GUT, states: object, batch_size: int, sols: Sequence[LevelSolution]
) -> None:
    """Where a level has children='row', its children's payoffs must not depend on col."""
    for i, level in enumerate(gut.levels[:-1]):
        if level.children != "row":
            continue
        below = gut.levels[i + 1]
        paths = np.array(gut.unit_paths(below.name))
        for col in {0, level.shape[1] - 1}:
            paths[:, i, 1] = col
            alt = compute_payoffs(below, states, batch_size, paths)
            if not np.array_equal(alt, sols[i + 1].payoffs):
                raise ValueError(
                    f"Level {below.name!r}.utility: payoffs depend on the col entry of level "
                    f"{level.name!r}, which has children='row' (they must not)"
                )
