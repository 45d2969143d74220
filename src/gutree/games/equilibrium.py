"""Result records of the zero-sum solvers."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]

#: The methods, in the order of their integer codes in :class:`BatchEquilibrium`.
METHODS: tuple[str, ...] = ("pure", "2x2", "support", "lp", "gambit")


@dataclass(frozen=True, eq=False)
class Equilibrium:
    """A Nash equilibrium (pair of optimal strategies) of a zero-sum game.

    Attributes
    ----------
    row_strategy
        Probability vector of the row player (maximiser), shape ``(r,)``.
    col_strategy
        Probability vector of the column player (minimiser), shape ``(c,)``.
    value
        The value of the game: the row player's expected payoff ``x @ A @ y``.
    is_pure
        True when both strategies are pure (a saddle point).
    method
        The path that produced it: ``"pure"``, ``"2x2"``, ``"support"``, ``"lp"`` or
        ``"gambit"``.
    """

    row_strategy: FloatArray
    col_strategy: FloatArray
    value: float
    is_pure: bool
    method: str


@dataclass(frozen=True, eq=False)
class BatchEquilibrium:
    """Equilibria of ``N`` games of one shape, as arrays.

    Attributes
    ----------
    row_strategies
        Shape ``(N, r)``.
    col_strategies
        Shape ``(N, c)``.
    values
        Shape ``(N,)``.
    is_pure
        Shape ``(N,)``, bool.
    method_codes
        Shape ``(N,)``, int8 index into :data:`METHODS`.
    """

    row_strategies: FloatArray
    col_strategies: FloatArray
    values: FloatArray
    is_pure: npt.NDArray[np.bool_]
    method_codes: npt.NDArray[np.int8]

    @property
    def methods(self) -> tuple[str, ...]:
        """The method name of each game."""
        return tuple(METHODS[int(k)] for k in self.method_codes)

    def __len__(self) -> int:
        return int(self.values.shape[0])

    def __getitem__(self, k: int) -> Equilibrium:
        """The ``k``-th game's equilibrium as an :class:`Equilibrium`."""
        return Equilibrium(
            row_strategy=self.row_strategies[k].copy(),
            col_strategy=self.col_strategies[k].copy(),
            value=float(self.values[k]),
            is_pure=bool(self.is_pure[k]),
            method=METHODS[int(self.method_codes[k])],
        )
