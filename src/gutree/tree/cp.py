"""The conditional-probability (CP) module of a computation unit.

The paper's unit is a game module followed by a CP module: from the unit's equilibrium
``(x, y)`` the probability of situation ``(g, k)`` given the parent situation is
``x_g * y_k``; the joint probability of a path through the tree is the product of the
situation probabilities along it (the paper's joint probability equation).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

__all__ = ["path_probability", "situation_probabilities"]


def situation_probabilities(
    row_strategies: npt.NDArray[np.float64], col_strategies: npt.NDArray[np.float64]
) -> npt.NDArray[np.float64]:
    """``P(g, k | parent) = x_g * y_k``.

    Parameters
    ----------
    row_strategies
        ``(..., l)`` equilibrium strategies of the row player.
    col_strategies
        ``(..., m)`` equilibrium strategies of the column player.

    Returns
    -------
    numpy.ndarray
        ``(..., l, m)`` situation probabilities; each unit's matrix sums to 1.
    """
    x = np.asarray(row_strategies, dtype=np.float64)
    y = np.asarray(col_strategies, dtype=np.float64)
    return x[..., :, None] * y[..., None, :]


def path_probability(situation_probs: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Joint probability of paths: the product over the last axis of ``(..., w)`` factors."""
    out: npt.NDArray[np.float64] = np.prod(np.asarray(situation_probs, dtype=np.float64), axis=-1)
    return out
