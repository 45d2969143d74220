"""``solve_batch``: many games of one shape in one call."""

from __future__ import annotations

import numpy as np

from gutree.errors import SolverError
from gutree.games.equilibrium import BatchEquilibrium
from gutree.games.small import MAX_KERNELS, n_kernels, solve_small_batch
from gutree.games.solver import canonical_lp


def check_batch(payoffs: object) -> np.ndarray:
    """Validate an ``(N, r, c)`` stack of payoff matrices; return it as float64."""
    try:
        p = np.asarray(payoffs, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"payoffs: must be an (N, r, c) array of real numbers ({exc})") from None
    if p.ndim != 3:
        raise ValueError(f"payoffs: must be 3-D (N, rows, columns), got {p.ndim}-D")
    if p.shape[1] == 0 or p.shape[2] == 0:
        raise ValueError(f"payoffs: each game must be non-empty, got shape {p.shape}")
    if not np.isfinite(p).all():
        bad = int(np.flatnonzero(~np.isfinite(p).reshape(p.shape[0], -1).all(axis=1))[0])
        raise ValueError(f"payoffs: must be finite, got NaN or inf in game {bad}")
    return p


def solve_batch(payoffs: object) -> BatchEquilibrium:
    """Solve ``N`` zero-sum games of one shape; equal to :func:`solve` game by game.

    Parameters
    ----------
    payoffs
        Array-like of shape ``(N, r, c)``: the row player's payoffs of each game.

    Returns
    -------
    BatchEquilibrium
        Strategies ``(N, r)``, ``(N, c)``, values ``(N,)``, ``is_pure`` and method codes.
    """
    return solve_valid_batch(check_batch(payoffs))


def solve_valid_batch(payoffs: np.ndarray) -> BatchEquilibrium:
    """:func:`solve_batch` for a stack already validated: a float64 ``(N, r, c)`` array of
    finite numbers (what :func:`check_batch` returns). The tree calls it on payoffs whose
    utility output it has checked, so the finiteness test is not paid twice a level."""
    p = payoffs
    if not p.flags.writeable or not p.flags.c_contiguous:
        p = np.array(p, order="C")
    n, r, c = p.shape
    xs = np.empty((n, r))
    ys = np.empty((n, c))
    vs = np.empty(n)
    codes = np.empty(n, dtype=np.int8)
    if n_kernels(r, c) <= MAX_KERNELS:
        # the compiled path returns only finite answers (status 1 routes a game to the LP)
        status, pure = solve_small_batch(p, xs, ys, vs, codes)
        todo = np.flatnonzero(status) if status.any() else ()
    else:
        pure = np.zeros(n, dtype=np.bool_)
        todo = np.arange(n)
    for k in todo:
        x, y, v, code = canonical_lp(p[k])
        if not (np.isfinite(v) and np.isfinite(x).all() and np.isfinite(y).all()):
            raise SolverError(f"solve_batch: a non-finite result in game {k} (please report it)")
        xs[k], ys[k], vs[k], codes[k] = x, y, v, code
        pure[k] = code == 0 or (x.max() == 1.0 and y.max() == 1.0)
    return BatchEquilibrium(xs, ys, vs, pure, codes)
