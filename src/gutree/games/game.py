"""Zero-sum games: validation, the tolerance, and the constant-sum helper.

The row player is the maximiser; ``payoffs[i, j]`` is what the row player wins (and the
column player loses) when row ``i`` meets column ``j``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]

#: Relative tolerance factor: every tolerance in the engine is ``RTOL * max(1, max|A|)``.
RTOL = 1e-9
#: A probability below this is treated as zero when a support is read off a solution.
PTOL = 1e-10


def tolerance(payoffs: FloatArray) -> float:
    """Return the absolute tolerance ``1e-9 * max(1, max|A|)`` of a validated payoff matrix."""
    return RTOL * max(1.0, float(np.max(np.abs(payoffs))))


def check_game(payoffs: object) -> FloatArray:
    """Validate a payoff matrix and return it as a C-contiguous float64 array.

    Parameters
    ----------
    payoffs
        Anything ``numpy.asarray`` turns into a 2-D array of real numbers.

    Returns
    -------
    numpy.ndarray
        The matrix, shape ``(r, c)`` with ``r, c >= 1``, all entries finite.

    Raises
    ------
    ValueError
        If the matrix is not 2-D, is empty, holds non-numbers, or holds NaN or inf.
    """
    if isinstance(payoffs, ZeroSumGame):
        return payoffs.payoffs.copy()
    try:
        arr = np.asarray(payoffs, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"payoffs: must be a 2-D array of real numbers ({exc})") from None
    if arr.ndim != 2:
        raise ValueError(f"payoffs: must be 2-D (rows x columns), got {arr.ndim}-D")
    if arr.shape[0] == 0 or arr.shape[1] == 0:
        raise ValueError(f"payoffs: must be non-empty, got shape {arr.shape}")
    if not np.isfinite(arr).all():
        raise ValueError("payoffs: must be finite, got NaN or inf")
    if not arr.flags.writeable or not arr.flags.c_contiguous:
        arr = np.array(arr, order="C")
    return arr


def _check_labels(labels: Sequence[str] | None, n: int, name: str) -> tuple[str, ...] | None:
    if labels is None:
        return None
    if isinstance(labels, str):
        raise ValueError(f"{name}: must be a sequence of strings, got a single string")
    out = tuple(str(s) for s in labels)
    if len(out) != n:
        raise ValueError(f"{name}: expected {n} labels to match the payoffs, got {len(out)}")
    if len(set(out)) != len(out):
        raise ValueError(f"{name}: labels must be distinct, got {list(out)}")
    return out


@dataclass(frozen=True, eq=False)
class ZeroSumGame:
    """A two-player zero-sum game in strategic form (row player maximises).

    Parameters
    ----------
    payoffs
        The row player's payoffs, shape ``(r, c)``; validated by :func:`check_game`.
    row_labels, col_labels
        Optional names of the strategies, ``r`` and ``c`` distinct strings.
    """

    payoffs: FloatArray
    row_labels: tuple[str, ...] | None = None
    col_labels: tuple[str, ...] | None = None
    _tol: float = field(init=False, repr=False)

    def __init__(
        self,
        payoffs: object,
        row_labels: Sequence[str] | None = None,
        col_labels: Sequence[str] | None = None,
    ) -> None:
        arr = check_game(payoffs).copy()
        arr.setflags(write=False)
        object.__setattr__(self, "payoffs", arr)
        object.__setattr__(
            self, "row_labels", _check_labels(row_labels, arr.shape[0], "row_labels")
        )
        object.__setattr__(
            self, "col_labels", _check_labels(col_labels, arr.shape[1], "col_labels")
        )
        object.__setattr__(self, "_tol", tolerance(arr))

    @property
    def shape(self) -> tuple[int, int]:
        """``(r, c)``: the numbers of row and column strategies."""
        r, c = self.payoffs.shape
        return int(r), int(c)

    @property
    def tol(self) -> float:
        """The game's absolute tolerance ``1e-9 * max(1, max|A|)``."""
        return self._tol


def constant_sum_game(
    row_payoffs: object,
    total: float,
    row_labels: Sequence[str] | None = None,
    col_labels: Sequence[str] | None = None,
) -> ZeroSumGame:
    """Turn a constant-sum game (row gets ``W``, column gets ``total - W``) into a zero-sum one.

    The zero-sum game has payoffs ``W - total / 2``: subtracting a constant changes no
    player's best responses, so the optimal strategies are those of the constant-sum game.
    The solved ``value`` is then ``V - total / 2`` where ``V`` is the row player's expected
    payoff in the constant-sum game; add ``total / 2`` back to recover ``V``.

    Raises
    ------
    ValueError
        If ``total`` is not finite, or the payoffs are invalid.
    """
    t = float(total)
    if not np.isfinite(t):
        raise ValueError(f"total: must be finite, got {total}")
    arr = check_game(row_payoffs)
    return ZeroSumGame(arr - t / 2.0, row_labels, col_labels)
