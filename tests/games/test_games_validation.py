"""Bad inputs raise ValueError with the exact message; constant-sum helper."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.errors import BackendUnavailableError
from gutree.games import (
    ZeroSumGame,
    check_game,
    constant_sum_game,
    maxmin,
    minmax,
    regret,
    solve,
    solve_batch,
)


@pytest.mark.parametrize(
    ("payoffs", "message"),
    [
        ([1.0, 2.0], r"payoffs: must be 2-D \(rows x columns\), got 1-D"),
        (np.zeros((2, 2, 2)), r"payoffs: must be 2-D \(rows x columns\), got 3-D"),
        (np.zeros((0, 3)), r"payoffs: must be non-empty, got shape \(0, 3\)"),
        ([[1.0, np.nan]], r"payoffs: must be finite, got NaN or inf"),
        ([[1.0, np.inf]], r"payoffs: must be finite, got NaN or inf"),
        ([["a", 1]], r"payoffs: must be a 2-D array of real numbers"),
        ([[1, 2], [3]], r"payoffs: must be a 2-D array of real numbers"),
    ],
)
def test_bad_payoffs(payoffs: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        check_game(payoffs)
    with pytest.raises(ValueError, match=message):
        ZeroSumGame(payoffs)
    with pytest.raises(ValueError, match=message):
        solve(payoffs)


def test_bad_labels() -> None:
    with pytest.raises(
        ValueError, match=r"row_labels: expected 2 labels to match the payoffs, got 1"
    ):
        ZeroSumGame([[1, 2], [3, 4]], row_labels=["a"])
    with pytest.raises(ValueError, match=r"col_labels: labels must be distinct"):
        ZeroSumGame([[1, 2], [3, 4]], col_labels=["x", "x"])
    with pytest.raises(ValueError, match=r"row_labels: must be a sequence of strings"):
        ZeroSumGame([[1, 2], [3, 4]], row_labels="ab")


def test_game_is_frozen_and_copied() -> None:
    a = np.array([[1.0, 2.0], [3.0, 4.0]])
    g = ZeroSumGame(a, row_labels=["A", "B"], col_labels=["X", "Y"])
    a[0, 0] = 99.0
    assert g.payoffs[0, 0] == 1.0
    assert g.shape == (2, 2)
    assert g.tol == pytest.approx(4e-9)
    with pytest.raises(ValueError, match="read-only"):
        g.payoffs[0, 0] = 5.0
    with pytest.raises(AttributeError):
        g.row_labels = ("C", "D")  # type: ignore[misc]


def test_bad_method_and_forced_methods() -> None:
    with pytest.raises(ValueError, match=r"method: must be one of auto, pure, 2x2"):
        solve([[1.0]], method="simplex")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"method 'pure': the game has no saddle point"):
        solve([[1, -1], [-1, 1]], method="pure")
    with pytest.raises(ValueError, match=r"method '2x2': needs a 2x2 game, got 3x3"):
        solve(np.eye(3), method="2x2")
    with pytest.raises(ValueError, match=r"method 'support': a 10x10 game has 184655 support"):
        solve(np.eye(10), method="support")


def test_bad_batch() -> None:
    with pytest.raises(ValueError, match=r"payoffs: must be 3-D \(N, rows, columns\), got 2-D"):
        solve_batch(np.zeros((2, 2)))
    p = np.zeros((3, 2, 2))
    p[2, 1, 1] = np.nan
    with pytest.raises(ValueError, match=r"payoffs: must be finite, got NaN or inf in game 2"):
        solve_batch(p)
    with pytest.raises(ValueError, match=r"payoffs: each game must be non-empty"):
        solve_batch(np.zeros((3, 0, 2)))


def test_bad_strategies_in_regret() -> None:
    a = [[1.0, 0.0], [0.0, 1.0]]
    with pytest.raises(ValueError, match=r"row strategy: expected shape \(2,\), got \(3,\)"):
        regret(a, [1, 0, 0], [1, 0])
    with pytest.raises(ValueError, match=r"col strategy: must be a probability vector"):
        regret(a, [1, 0], [0.7, 0.7])


def test_constant_sum_game_has_same_strategies() -> None:
    w = np.array([[700.0, 200.0], [300.0, 600.0]])
    g = constant_sum_game(w, 1000.0)
    np.testing.assert_allclose(g.payoffs, w - 500.0)
    eq_shift = solve(g)
    eq_raw = solve(w)
    np.testing.assert_allclose(eq_shift.row_strategy, eq_raw.row_strategy)
    np.testing.assert_allclose(eq_shift.col_strategy, eq_raw.col_strategy)
    assert eq_shift.value + 500.0 == pytest.approx(eq_raw.value)
    with pytest.raises(ValueError, match=r"total: must be finite, got inf"):
        constant_sum_game(w, float("inf"))


def test_security_values() -> None:
    a = [[3.0, -1.0], [-2.0, 4.0]]
    assert maxmin(a) == -1.0
    assert minmax(a) == 3.0


def test_gambit_missing_is_clear(monkeypatch: pytest.MonkeyPatch) -> None:
    import builtins

    real_import = builtins.__import__

    def fake_import(name: str, *args: object, **kwargs: object) -> object:
        if name == "pygambit" or name.startswith("pygambit."):
            raise ImportError("no pygambit")
        return real_import(name, *args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(builtins, "__import__", fake_import)
    with pytest.raises(BackendUnavailableError, match=r"method 'gambit' needs pygambit"):
        solve([[1.0, -1.0], [-1.0, 1.0]], method="gambit")
