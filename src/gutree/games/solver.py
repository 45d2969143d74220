"""``solve``: one zero-sum game, by the path chosen in ``method``."""

from __future__ import annotations

import math
from typing import Literal

import numpy as np

from gutree.errors import SolverError
from gutree.games.canonical import certified_unique, first_face
from gutree.games.checks import regret_values
from gutree.games.equilibrium import METHODS, Equilibrium
from gutree.games.game import FloatArray, ZeroSumGame, check_game, tolerance
from gutree.games.lp import solve_lp
from gutree.games.pure import quick
from gutree.games.small import MAX_KERNELS, n_kernels, solve_small

Method = Literal["auto", "pure", "2x2", "support", "lp", "gambit"]
_METHODS = ("auto", "pure", "2x2", "support", "lp", "gambit")
#: Largest enumeration ``method="support"`` accepts, and the canonical rule uses for LP answers.
MAX_FORCED_KERNELS = 20000


def _as_array(game: object) -> FloatArray:
    # The compiled solvers are specialised for writable C arrays only (one compilation);
    # a ZeroSumGame's read-only payoffs are copied (small games: well under a microsecond).
    if isinstance(game, ZeroSumGame):
        return game.payoffs.copy()
    if (
        type(game) is np.ndarray
        and game.dtype == np.float64
        and game.ndim == 2
        and game.size
        and game.flags.c_contiguous
        and game.flags.writeable
        and np.isfinite(game).all()
    ):
        return game
    return check_game(game)


def _small(a: FloatArray) -> tuple[FloatArray, FloatArray, float, int, int]:
    x = np.zeros(a.shape[0])
    y = np.zeros(a.shape[1])
    v, code, status = solve_small(a, x, y)
    return x, y, float(v), int(code), int(status)


def _pack(x: FloatArray, y: FloatArray, v: float, code: int) -> Equilibrium:
    # same is_pure rule as solve_small_batch: a saddle point, or two pure strategies
    if not math.isfinite(v):
        raise SolverError(f"{METHODS[code]}: non-finite value {v}")
    pure = code == 0 or (code != 1 and bool(x.max() == 1.0 and y.max() == 1.0))
    return Equilibrium(x, y, v, pure, METHODS[code])


def canonical_lp(a: FloatArray) -> tuple[FloatArray, FloatArray, float, int]:
    """Pure test, then the LP; then the canonical rule when the LP optimum is not unique.

    When the game is too large to enumerate, each player's canonical strategy is found on
    a reduced game with the same optimal set for that player: the row player's optimal
    strategies all live on the rows ``R`` where the LP's ``y`` is a best response
    (complementary slackness), so ``A[R, :]`` has the row player's optimal set of ``A``;
    likewise ``A[:, C]`` for the column player.
    """
    x0 = np.zeros(a.shape[0])
    y0 = np.zeros(a.shape[1])
    done, v0, code, _, _ = quick(a, x0, y0)
    if done and code == 0:
        return x0, y0, float(v0), 0
    x, y, v = solve_lp(a)
    tol = tolerance(a)
    if certified_unique(a, x, y, tol):
        return x, y, v, 3
    if n_kernels(*a.shape) <= MAX_FORCED_KERNELS:
        xs, ys, vs, _, status = _small(a)
        if status == 0:
            return xs, ys, vs, 3
    rows = np.flatnonzero(a @ y >= v - tol)
    cols = np.flatnonzero(x @ a <= v + tol)
    xc = np.zeros(a.shape[0])
    yc = np.zeros(a.shape[1])
    xc[rows] = _reduced(np.ascontiguousarray(a[rows]), v, row=True)
    yc[cols] = _reduced(np.ascontiguousarray(a[:, cols]), v, row=False)
    if max(regret_values(a, xc, yc)) > tol:  # never observed; keep the valid LP answer
        return x, y, v, 3
    return xc, yc, float(xc @ a @ yc), 3


def _reduced(a: FloatArray, v: float, *, row: bool) -> FloatArray:
    if n_kernels(*a.shape) <= MAX_FORCED_KERNELS:
        xs, ys, _, _, status = _small(a)
        if status == 0:
            return xs if row else ys
    return first_face(a, v) if row else first_face(-a.T, -v)


def solve(game_or_array: ZeroSumGame | object, *, method: Method = "auto") -> Equilibrium:
    """Solve a zero-sum game (row player maximises).

    Parameters
    ----------
    game_or_array
        A :class:`ZeroSumGame` or a 2-D array-like of the row player's payoffs.
    method
        ``"auto"`` (pure saddle point, then 2x2 closed form, then support enumeration when
        the game has at most ``MAX_KERNELS`` square support pairs, else LP), or one path
        forced: ``"pure"`` (fails without a saddle point), ``"2x2"`` (2x2 games only),
        ``"support"``, ``"lp"`` or ``"gambit"`` (needs pygambit).

    Returns
    -------
    Equilibrium
        The canonical equilibrium (see :mod:`gutree.games.canonical`).

    Raises
    ------
    ValueError
        Invalid payoffs or method, or a forced method that does not apply.
    gutree.errors.SolverError
        A backend failed to reach the tolerance.
    """
    a = _as_array(game_or_array)
    if method == "auto":
        if n_kernels(*a.shape) <= MAX_KERNELS:
            x, y, v, code, status = _small(a)
            if status == 0:  # status 1 also flags a non-finite answer: the checked LP
                return _pack(x, y, v, code)
        return _pack(*canonical_lp(a))
    if method not in _METHODS:
        raise ValueError(f"method: must be one of {', '.join(_METHODS)}, got {method!r}")
    return _forced(a, method)


def _forced(a: FloatArray, method: str) -> Equilibrium:
    r, c = a.shape
    if method == "pure":
        lo, hi = float(a.min(axis=1).max()), float(a.max(axis=0).min())
        if hi - lo > tolerance(a):
            raise ValueError(
                f"method 'pure': the game has no saddle point (maxmin {lo:g} < minmax {hi:g})"
            )
        return _pack(*_small(a)[:4])
    if method == "2x2":
        if (r, c) != (2, 2):
            raise ValueError(f"method '2x2': needs a 2x2 game, got {r}x{c}")
        return _pack(*_small(a)[:4])
    if method == "support":
        if n_kernels(r, c) > MAX_FORCED_KERNELS:
            raise ValueError(
                f"method 'support': a {r}x{c} game has {n_kernels(r, c)} support pairs, "
                f"more than {MAX_FORCED_KERNELS}; use 'lp'"
            )
        x, y, v, code, status = _small(a)
        if status == 0:
            return _pack(x, y, v, code)
        return _pack(*canonical_lp(a))
    if method == "lp":
        return _pack(*canonical_lp(a))
    from gutree.games.gambit import solve_gambit

    x, y, v = solve_gambit(a)
    return _pack(x, y, v, 4)
