"""Evaluate the units of one level: utility (payoffs), game module and CP module.

All requested units of a level, over the whole batch of states, are solved in one
``gutree.games.solve_batch`` call.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from gutree.games.batch import solve_valid_batch
from gutree.tree.cp import situation_probabilities
from gutree.tree.decision import read_only
from gutree.tree.level import Level

__all__ = ["LevelSolution", "compute_payoffs", "solve_units"]


@dataclass(frozen=True, eq=False)
class LevelSolution:
    """Equilibria and situation probabilities of ``(B, U)`` units of one level (every
    array read-only, and so every view of it a decision's steps hold)."""

    payoffs: npt.NDArray[np.float64]  # (B, U, l, m)
    row_strategies: npt.NDArray[np.float64]  # (B, U, l)
    col_strategies: npt.NDArray[np.float64]  # (B, U, m)
    values: npt.NDArray[np.float64]  # (B, U)
    is_pure: npt.NDArray[np.bool_]  # (B, U)
    probs: npt.NDArray[np.float64]  # (B, U, l, m)


def compute_payoffs(
    level: Level, states: object, batch_size: int, paths: npt.NDArray[np.int64]
) -> npt.NDArray[np.float64]:
    """Call the level's utility and check its output.

    Raises
    ------
    ValueError
        ``Level 'NAME'.utility: returned shape (...), expected (B, U, l, m)`` or
        ``Level 'NAME'.utility: returned non-finite payoffs (NaN or inf)``.
    """
    out = level.utility(states, batch_size, paths)
    arr = np.asarray(out, dtype=np.float64)
    expected = (batch_size, paths.shape[0], *level.shape)
    if arr.shape != expected:
        raise ValueError(
            f"Level {level.name!r}.utility: returned shape {arr.shape}, expected {expected} "
            "(batch_size, units, rows, cols)"
        )
    if not np.isfinite(arr).all():
        raise ValueError(f"Level {level.name!r}.utility: returned non-finite payoffs (NaN or inf)")
    return arr


def solve_units(payoffs: npt.NDArray[np.float64]) -> LevelSolution:
    """Solve ``(B, U, l, m)`` unit games in one batch and apply the CP module."""
    b, u, l_i, m_i = payoffs.shape
    # compute_payoffs has checked the shape and finiteness: no second check here
    eq = solve_valid_batch(payoffs.reshape(b * u, l_i, m_i))
    x = np.asarray(eq.row_strategies, dtype=np.float64).reshape(b, u, l_i)
    y = np.asarray(eq.col_strategies, dtype=np.float64).reshape(b, u, m_i)
    return LevelSolution(
        payoffs=read_only(payoffs),
        row_strategies=read_only(x),
        col_strategies=read_only(y),
        values=read_only(np.asarray(eq.values, dtype=np.float64).reshape(b, u)),
        is_pure=read_only(np.asarray(eq.is_pure, dtype=np.bool_).reshape(b, u)),
        probs=read_only(situation_probabilities(x, y)),
    )
