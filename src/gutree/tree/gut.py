"""The Game-theoretic Utility Tree: a sequence of levels of computation units.

Levels are numbered 1..w, top first, wherever a level has a number: the paper, ``explain()``,
:meth:`GUT.unit_paths` and the docs. Python sequences hold level ``n`` at position
``n - 1`` (``gut.levels``, ``decision.steps``, ``solve_all()``, axis 1 of a paths array).

``states`` is always a batch. With ``batch_size`` left out, the tree takes B from the
batch (:func:`batch_size_of`) or fails with one line; it never decides for a batch of one
when the states hold more.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from gutree.tree.decide import decide_map, decide_path, map_paths, rule_paths
from gutree.tree.decision import Decision
from gutree.tree.evaluate import LevelSolution, compute_payoffs, solve_units
from gutree.tree.level import Level
from gutree.tree.structure import level_paths, units_per_level

__all__ = ["GUT", "RULES", "batch_size_of"]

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

    def level_number(self, level: int | str) -> int:
        """The number ``1..w`` of a level given by its number or its name."""
        if isinstance(level, str):
            for n, lv in enumerate(self._levels, start=1):
                if lv.name == level:
                    return n
            names = ", ".join(repr(lv.name) for lv in self._levels)
            raise ValueError(f"level: no level named {level!r}; the levels are {names}")
        w = len(self._levels)
        if (
            isinstance(level, bool)
            or not isinstance(level, int | np.integer)
            or not 1 <= level <= w
        ):
            raise ValueError(f"level: must be a level number in [1, {w}] (levels are numbered "
                             f"from 1, top first) or a level's name, got {level!r}")  # fmt: skip
        return int(level)

    def unit_paths(self, level: int | str) -> npt.NDArray[np.int64]:
        """Situation paths ``(U_n, n - 1, 2)`` of all units of level ``n`` (its number
        ``1..w`` or its name), in unit order, read-only: ``[u, j - 1]`` is the ``(row,
        col)`` situation that unit ``u``'s path takes at level ``j < n``."""
        return self._paths[self.level_number(level) - 1]

    def paths(self, level: int) -> npt.NDArray[np.int64]:
        """Deprecated: :meth:`unit_paths`, which numbers levels from 1 like everything
        else; this counts from 0 (``paths(i) == unit_paths(i + 1)``)."""
        warnings.warn(
            "GUT.paths(i) counts levels from 0; use GUT.unit_paths(n) (levels numbered "
            "from 1, or by name): paths(i) == unit_paths(i + 1)",
            DeprecationWarning,
            stacklevel=2,
        )
        return self.unit_paths(level + 1)

    def node_count(self) -> int:
        """Total number of computation units ``N`` (the paper's node-count equation)."""
        return int(sum(self._units))

    def solve_all(self, states: object, batch_size: int | None = None) -> list[LevelSolution]:
        """Payoffs, equilibria and situation probabilities of every unit of the tree, one
        :class:`LevelSolution` a level (level ``n`` at position ``n - 1``); ``batch_size``
        left out: :func:`batch_size_of` ``(states)``."""
        batch_size = resolve_batch(states, batch_size)
        out = []
        for level, paths in zip(self._levels, self._paths, strict=True):
            out.append(solve_units(compute_payoffs(level, states, batch_size, paths)))
        return out

    def decide(
        self,
        states: object,
        batch_size: int | None = None,
        rule: str = "map",
        rng: np.random.Generator | None = None,
    ) -> list[Decision]:
        """Decide for each of the ``batch_size`` states in ``states``.

        Parameters
        ----------
        states
            The batch of states, passed to every level's utility unchanged.
        batch_size
            B >= 1; left out, :func:`batch_size_of` ``(states)`` (the batch's own
            ``batch_size``, or its length), else a one-line ``ValueError``. For one state
            that is not a batch, use :meth:`decide_one`.
        rule
            ``"map"`` (default), ``"greedy"`` or ``"sample"``.
        rng
            Required for ``"sample"`` (ignored otherwise).

        Returns
        -------
        list of Decision
            One per state, in batch order.
        """
        batch_size = resolve_batch(states, batch_size)
        _check_call(batch_size, rule, rng)
        if rule == "map":
            return decide_map(self, states, batch_size)
        return decide_path(self, states, batch_size, rule, rng)

    def decide_paths(
        self,
        states: object,
        batch_size: int | None = None,
        rule: str = "map",
        rng: np.random.Generator | None = None,
    ) -> npt.NDArray[np.int64]:
        """The chosen ``(row, col)`` of each state at each level, ``(B, L, 2)``: the
        paths of :meth:`decide` (same choices, same random draws), without building
        one :class:`~gutree.tree.Decision` a state (for large batches)."""
        batch_size = resolve_batch(states, batch_size)
        _check_call(batch_size, rule, rng)
        if rule == "map":
            return map_paths(self, states, batch_size)
        return rule_paths(self, states, batch_size, rule, rng)

    def decide_one(
        self, state: object, rule: str = "map", rng: np.random.Generator | None = None
    ) -> Decision:
        """``decide(state, batch_size=1, ...)[0]``: ``state`` is handed to the utilities
        as a batch of one, whatever its shape."""
        return self.decide(state, 1, rule, rng)[0]


def _check_call(batch_size: int, rule: str, rng: np.random.Generator | None) -> None:
    """The arguments of :meth:`GUT.decide` and :meth:`GUT.decide_paths`."""
    _check_batch(batch_size)
    if rule not in RULES:
        raise ValueError(f"rule: must be one of 'map', 'greedy', 'sample', got {rule!r}")
    if rule == "sample" and not isinstance(rng, np.random.Generator):
        got = "None" if rng is None else type(rng).__name__
        raise ValueError(f"rng: rule 'sample' requires a numpy.random.Generator, got {got}")


def batch_size_of(states: object) -> int:
    """B of a batch of states whose size was not given.

    ``states.batch_size`` if the batch has one (an int), else ``len(states)`` for a numpy
    array (its first axis), a list or a tuple. Anything else (a scalar, a mapping, an
    opaque object) raises a one-line ``ValueError``: pass ``batch_size``, or use
    ``decide_one`` for a single state.
    """
    size = getattr(states, "batch_size", None)
    if isinstance(size, int | np.integer) and not isinstance(size, bool):
        n = int(size)
    elif (isinstance(states, np.ndarray) and states.ndim >= 1) or isinstance(states, list | tuple):
        n = len(states)
    else:
        raise ValueError(
            f"batch_size: not given, and a {type(states).__name__} does not say how many "
            "states it holds (no batch_size attribute; not an array, list or tuple); pass "
            "batch_size=B, or decide_one(state) for one state"
        )
    if n < 1:
        raise ValueError(f"batch_size: not given, and the batch of states is empty ({n})")
    return n


def resolve_batch(states: object, batch_size: int | None) -> int:
    """``batch_size`` checked, or inferred from ``states`` when it is ``None``."""
    if batch_size is None:
        return batch_size_of(states)
    _check_batch(batch_size)
    return int(batch_size)


def _check_batch(batch_size: int) -> None:
    if (
        isinstance(batch_size, bool)
        or not isinstance(batch_size, int | np.integer)
        or batch_size < 1
    ):
        raise ValueError(f"batch_size: must be an integer >= 1, got {batch_size!r}")
