"""The zero-sum game engine of gutree: exact, batched, deterministic.

See ``docs/games.md`` for the algorithm, the tolerance and the canonical selection rule.
"""

from gutree.games.batch import solve_batch
from gutree.games.checks import maxmin, minmax, regret
from gutree.games.equilibrium import METHODS, BatchEquilibrium, Equilibrium
from gutree.games.game import RTOL, ZeroSumGame, check_game, constant_sum_game, tolerance
from gutree.games.solver import solve

__all__ = [
    "METHODS",
    "RTOL",
    "BatchEquilibrium",
    "Equilibrium",
    "ZeroSumGame",
    "check_game",
    "constant_sum_game",
    "maxmin",
    "minmax",
    "regret",
    "solve",
    "solve_batch",
    "tolerance",
]
