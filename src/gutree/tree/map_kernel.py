"""MAP paths from the units' equilibria in one compiled pass: the CP module, the
max-product back-up and the trace-back of :func:`~gutree.tree.decide.map_paths`.

:func:`map_trace` reads every level's equilibrium strategies, packed one after another
(:func:`pack_strategies`), and writes each state's ``(row, col)`` per level. It does the
float operations of the array code it replaces, in the same order, so its paths are the
same bit for bit: the situation probability ``x_g * y_k`` (:mod:`gutree.tree.cp`), the
max-product ``(x_g * y_k) * best(child)`` (:func:`~gutree.tree.rules.map_backup`; the
leaves' is the probability itself), each unit's maximum, and at the visited units the
first situation within ``TIE_RTOL`` of the maximum (:func:`~gutree.tree.rules.first_max`:
``v >= max * (1 - TIE_RTOL)``, row-major). Products and maxima are exact per operation, so
the order of a maximum's scan does not change it.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from gutree._jit import compiled
from gutree.tree.rules import TIE_RTOL

__all__ = ["META_COLUMNS", "map_trace", "pack_strategies"]

#: The columns of ``meta``, one row a level: units U, rows l, columns m, 1 if its
#: children hang from its rows (``children="row"``) else 0, and the offsets of its
#: strategies in ``xs`` and ``ys``.
META_COLUMNS = ("units", "rows", "cols", "row_children", "x_offset", "y_offset")

_ONE_MINUS_RTOL = 1.0 - TIE_RTOL


def pack_strategies(
    row_strategies: Sequence[npt.NDArray[np.float64]],
    col_strategies: Sequence[npt.NDArray[np.float64]],
    shapes: Sequence[tuple[int, int, int, bool]],
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.int64]]:
    """``(xs, ys, meta)`` for :func:`map_trace`: level ``i``'s strategies ``(B * U_i,
    l_i)`` and ``(B * U_i, m_i)`` (state-major, as ``solve_batch`` returns a level's
    ``(B, U_i)`` games) raveled one level after another; ``shapes[i] = (U_i, l_i, m_i,
    children == "row")``."""
    rows, xo, yo = [], 0, 0
    for (units, l_i, m_i, by_row), x, y in zip(shapes, row_strategies, col_strategies, strict=True):
        rows.append((units, l_i, m_i, int(by_row), xo, yo))
        xo += x.size
        yo += y.size
    xs = np.concatenate([x.reshape(-1) for x in row_strategies])
    ys = np.concatenate([y.reshape(-1) for y in col_strategies])
    return xs, ys, np.array(rows, dtype=np.int64)


@compiled
def _child(unit: int, g: int, k: int, l_i: int, m_i: int, by_row: int) -> int:
    """The index in the next level of ``unit``'s child through ``(g, k)``
    (:func:`~gutree.tree.structure.child_index`)."""
    if by_row:
        return unit * l_i + g
    return unit * (l_i * m_i) + g * m_i + k


@compiled
def map_trace(
    xs: np.ndarray, ys: np.ndarray, meta: np.ndarray, batch_size: int, out: np.ndarray
) -> None:
    """Write into ``out (B, L, 2)`` each state's MAP ``(row, col)`` per level
    (module docstring) from the packed strategies of :func:`pack_strategies`. The
    trace-back computes the max-products again at the ``L`` units it visits (the same
    products, so the same values): cheaper than storing every unit's during the back-up
    (tried: 1.2-2.2x the time of a call on a recorded 25v25 GUT (NC) batch)."""
    w = meta.shape[0]
    best_at = np.zeros(w + 1, dtype=np.int64)  # each level's block of best(unit) values
    for i in range(w):
        best_at[i + 1] = best_at[i] + batch_size * meta[i, 0]
    best = np.empty(best_at[w])
    for i in range(w - 1, -1, -1):
        units, l_i, m_i, by_row, xo, yo = meta[i]
        below = i + 1 < w
        n_next = meta[i + 1, 0] if below else 0
        for b in range(batch_size):
            kids = best_at[i + 1] + b * n_next  # this state's block of the next level
            for u in range(units):
                bu = b * units + u
                top = 0.0
                for g in range(l_i):
                    xg = xs[xo + bu * l_i + g]
                    for k in range(m_i):
                        q = xg * ys[yo + bu * m_i + k]
                        if below:
                            q = q * best[kids + _child(u, g, k, l_i, m_i, by_row)]
                        if (g == 0 and k == 0) or q > top:
                            top = q
                best[best_at[i] + bu] = top
    for b in range(batch_size):
        unit = 0
        for i in range(w):
            units, l_i, m_i, by_row, xo, yo = meta[i]
            below = i + 1 < w
            n_next = meta[i + 1, 0] if below else 0
            bu = b * units + unit
            kids = best_at[i + 1] + b * n_next
            thresh = best[best_at[i] + bu] * _ONE_MINUS_RTOL
            found_g, found_k = 0, 0
            found = False
            for g in range(l_i):
                xg = xs[xo + bu * l_i + g]
                for k in range(m_i):
                    q = xg * ys[yo + bu * m_i + k]
                    if below:
                        q = q * best[kids + _child(unit, g, k, l_i, m_i, by_row)]
                    if q >= thresh:
                        found_g, found_k, found = g, k, True
                        break
                if found:
                    break
            out[b, i, 0] = found_g
            out[b, i, 1] = found_k
            unit = _child(unit, found_g, found_k, l_i, m_i, by_row)
