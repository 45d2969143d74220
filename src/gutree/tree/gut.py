"""The Game-theoretic Utility Tree: a sequence of levels of computation units."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from gutree.tree.decide import decide_map, decide_path, map_paths, rule_paths
from gutree.tree.decision import Decision
from gutree.tree.evaluate import LevelSolution, compute_payoffs, solve_units
from gutree.tree.level import Level
from gutree.tree.structure import level_paths, units_per_level

__all__ = ["GUT", "RULES"]

RULES: tuple[str, ...] = ("map", "greedy", "sample")


class GUT:
    """A Game-theoretic Utility Tree.

    Parameters
    ----------
    levels
        One or more :class:`~gutree.tree.level.Level`, top first, with unique names.
    """

    def __init__(self, levels: Sequence[Level]) -> None:
        levels = tuple(levels)
        if len(levels) == 0:
            raise ValueError("GUT.levels: must contain at least one Level, got 0")
        for n, level in enumerate(levels):
            if not isinstance(level, Level):
                raise ValueError(
                    f"GUT.levels: item {n} must be a Level, got {type(level).__name__}"
                )
        names = [lv.name for lv in levels]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise ValueError(f"GUT.levels: level names must be unique, duplicated {dup}")
        self._levels = levels
        self._units = units_per_level(levels)
        self._paths = level_paths(levels)

    @property
    def levels(self) -> tuple[Level, ...]:
        """The levels, top first."""
        return self._levels

    @property
    def units_per_level(self) -> tuple[int, ...]:
        """``U_i``: the number of units of each level in the full tree."""
        return self._units

    def paths(self, level: int) -> npt.NDArray[np.int64]:
        """Situation paths ``(U_i, i, 2)`` of all units of level ``level`` (read-only)."""
        return self._paths[level]

    def node_count(self) -> int:
        """Total number of computation units ``N`` (the paper's node-count equation)."""
        return int(sum(self._units))

    def solve_all(self, states: object, batch_size: int = 1) -> list[LevelSolution]:
        """Payoffs, equilibria and situation probabilities of every unit of the tree."""
        _check_batch(batch_size)
        out = []
        for level, paths in zip(self._levels, self._paths, strict=True):
            out.append(solve_units(compute_payoffs(level, states, batch_size, paths)))
        return out

    def decide(
        self,
        states: object,
        batch_size: int = 1,
        rule: str = "map",
        rng: np.random.Generator | None = None,
    ) -> list[Decision]:
        """Decide for each of the ``batch_size`` states in ``states``.

        Parameters
        ----------
        states
            The batch of states, passed to every level's utility unchanged.
        batch_size
            B >= 1.
        rule
            ``"map"`` (default), ``"greedy"`` or ``"sample"``.
        rng
            Required for ``"sample"`` (ignored otherwise).

        Returns
        -------
        list of Decision
            One per state, in batch order.
        """
        _check_call(batch_size, rule, rng)
        if rule == "map":
            return decide_map(self, states, batch_size)
        return decide_path(self, states, batch_size, rule, rng)

    def decide_paths(
        self,
        states: object,
        batch_size: int = 1,
        rule: str = "map",
        rng: np.random.Generator | None = None,
    ) -> npt.NDArray[np.int64]:
        """The chosen ``(row, col)`` of each state at each level, ``(B, L, 2)``: the
        paths of :meth:`decide` (same choices, same random draws), without building
        one :class:`~gutree.tree.Decision` a state (for large batches)."""
        _check_call(batch_size, rule, rng)
        if rule == "map":
            return map_paths(self, states, batch_size)
        return rule_paths(self, states, batch_size, rule, rng)

    def decide_one(
        self, state: object, rule: str = "map", rng: np.random.Generator | None = None
    ) -> Decision:
        """``decide(state, batch_size=1, ...)[0]``: for a batch holding one state."""
        return self.decide(state, 1, rule, rng)[0]


def _check_call(batch_size: int, rule: str, rng: np.random.Generator | None) -> None:
    """The arguments of :meth:`GUT.decide` and :meth:`GUT.decide_paths`."""
    _check_batch(batch_size)
    if rule not in RULES:
        raise ValueError(f"rule: must be one of 'map', 'greedy', 'sample', got {rule!r}")
    if rule == "sample" and not isinstance(rng, np.random.Generator):
        got = "None" if rng is None else type(rng).__name__
        raise ValueError(f"rng: rule 'sample' requires a numpy.random.Generator, got {got}")


def _check_batch(batch_size: int) -> None:
    if (
        isinstance(batch_size, bool)
        or not isinstance(batch_size, int | np.integer)
        or batch_size < 1
    ):
        raise ValueError(f"batch_size: must be an integer >= 1, got {batch_size!r}")
