"""``method="gambit"``: delegate to pygambit's LP (rational arithmetic) when installed."""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np

from gutree.errors import BackendUnavailableError, SolverError
from gutree.games.game import FloatArray


def _import_gambit() -> Any:
    try:
        import pygambit
    except ImportError:
        raise BackendUnavailableError(
            "method 'gambit' needs pygambit, which is not installed (pip install 'gutree[gambit]')"
        ) from None
    return pygambit


def gambit_lp(a: FloatArray, rational: bool = True) -> tuple[FloatArray, FloatArray, float]:
    """Solve with ``pygambit.nash.lp_solve``; entries are converted exactly to fractions."""
    gb = _import_gambit()
    if rational:
        m = np.array([[Fraction(float(v)) for v in row] for row in a], dtype=object)
    else:
        m = np.asarray(a, dtype=np.float64)
    g = gb.StrategicGame.from_arrays(m, -m)
    res = gb.nash.lp_solve(g, rational=rational)
    if not res.success:
        raise SolverError("method 'gambit': pygambit lp_solve did not succeed")
    eq = res.equilibrium
    p1, p2 = list(g.players)
    x = np.array([float(q) for _, q in eq[p1]], dtype=np.float64)
    y = np.array([float(q) for _, q in eq[p2]], dtype=np.float64)
    return x, y, float(eq.payoffs[p1])


def solve_gambit(a: FloatArray) -> tuple[FloatArray, FloatArray, float]:
    """The rational pygambit LP answer (not canonicalised: pygambit's own vertex)."""
    return gambit_lp(a, rational=True)
