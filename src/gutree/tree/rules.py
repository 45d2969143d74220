"""Decision rules on arrays: max-product back-up and trace-back (MAP), greedy and sample.

Tie rule (all rules): among entries whose value is within a relative ``TIE_RTOL = 1e-12``
of the maximum (``v >= max - 1e-12 * |max|``), the smallest index wins; for a situation
``(g, k)`` the index is row-major, ``g * m + k``, so the smallest row ``g`` first and then
the smallest column ``k``. The tolerance keeps float noise (products computed in a
different order) from flipping a decision.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from gutree.tree.level import Level

__all__ = ["TIE_RTOL", "first_max", "first_max_list", "map_backup", "sample_flat"]

#: jit-folded: :mod:`gutree.tree.map_kernel`'s compiled trace-back folds this in.
TIE_RTOL = 1e-12
_ONE_MINUS_RTOL = 1.0 - TIE_RTOL


def first_max(
    values: npt.NDArray[np.float64],
) -> tuple[npt.NDArray[np.intp], npt.NDArray[np.float64]]:
    """Argmax over the last axis with the documented tie rule, for non-negative values.

    All the rule's inputs (strategies, probabilities, max-products) are >= 0, so the
    threshold ``max - TIE_RTOL * |max|`` is computed as ``max * (1 - TIE_RTOL)``.

    Returns
    -------
    (index, maximum)
        int and float arrays of shape ``values.shape[:-1]``.
    """
    mx = values.max(axis=-1, keepdims=True)
    idx = np.argmax(values >= mx * _ONE_MINUS_RTOL, axis=-1)
    return idx, mx[..., 0]


def map_backup(
    levels: Sequence[Level], probs: Sequence[npt.NDArray[np.float64]]
) -> tuple[list[npt.NDArray[np.float64]], list[npt.NDArray[np.float64]]]:
    """Max-product variable elimination from the leaves up.

    ``best(unit) = max_{g,k} x_g y_k best(child(g, k))`` (``best = 1`` below the leaves).
    The arg-max is taken only at the visited units, during the trace-back
    (:func:`first_max_list`).

    Parameters
    ----------
    levels
        The tree's levels.
    probs
        Per level ``i`` the situation probabilities ``(B, U_i, l_i, m_i)`` of all its units.

    Returns
    -------
    (q, best)
        Per level: ``q`` the max-products ``x_g y_k best(child)`` ``(B, U_i, l_i, m_i)`` and
        ``best`` their maximum per unit ``(B, U_i)``.
    """
    w = len(levels)
    q: list[npt.NDArray[np.float64]] = [probs[0]] * w
    best: list[npt.NDArray[np.float64]] = [probs[0]] * w
    child_best: npt.NDArray[np.float64] | None = None
    for i in range(w - 1, -1, -1):
        p = probs[i]
        b, u, l_i, m_i = p.shape
        if child_best is None:
            qi = p
        elif levels[i].children == "situation":
            qi = p * child_best.reshape(b, u, l_i, m_i)
        else:
            qi = p * child_best.reshape(b, u, l_i, 1)
        child_best = qi.reshape(b, u, l_i * m_i).max(axis=-1)
        q[i], best[i] = qi, child_best
    return q, best


def first_max_list(values: list[float]) -> int:
    """:func:`first_max` for one list of non-negative floats (same threshold, same rule)."""
    thresh = max(values) * _ONE_MINUS_RTOL
    for j, v in enumerate(values):
        if v >= thresh:
            return j
    raise ValueError("first_max_list: values must be non-empty and not NaN")


def sample_flat(
    probs: npt.NDArray[np.float64], uniforms: npt.NDArray[np.float64]
) -> npt.NDArray[np.int64]:
    """Inverse-CDF draw of a row-major situation index from ``(B, l, m)`` probabilities.

    ``uniforms`` is ``(B,)`` in ``[0, 1)``; the draw is the first index whose cumulative
    probability exceeds ``u * total``. Zero-probability situations are never drawn.
    """
    b = probs.shape[0]
    cdf = np.cumsum(probs.reshape(b, -1), axis=1)
    target = uniforms * cdf[:, -1]
    idx = np.sum(cdf <= target[:, None], axis=1)
    out: npt.NDArray[np.int64] = np.minimum(idx, cdf.shape[1] - 1).astype(np.int64)
    return out
