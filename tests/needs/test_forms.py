"""W, E, H: full forms against closed forms, and hand-computed values."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from gutree.needs import (
    NeedsConfig,
    energy_cost_closed,
    energy_cost_full,
    hp_cost_closed,
    hp_cost_full,
    poisson_first_moment,
    winning_probability,
)
from gutree.needs.poisson import normal_expectation_linear, poisson_terms_needed

CFG = NeedsConfig()


def test_poisson_first_moment_large_means_beyond_99_terms() -> None:
    lam = np.array([0.0, 0.5, 7.0, 99.0, 150.0, 420.0, 2500.0])
    got = poisson_first_moment(lam, 1e-13)
    np.testing.assert_allclose(got, lam, rtol=1e-10, atol=0)
    # the authors' 99-term truncation loses most of the mass at lam = 150
    i = np.arange(1, 100)
    from scipy.stats import poisson

    truncated = float(np.sum(i * poisson.pmf(i, 150.0)))
    assert truncated < 0.01 * 150.0


def test_terms_needed_is_minimal_for_the_tolerance() -> None:
    from scipy import special

    for lam in (3.0, 150.0, 1000.0):
        k = poisson_terms_needed(lam, 1e-12)
        assert special.pdtrc(k - 1, lam) <= 1e-12
        assert special.pdtrc(k - 2, lam) > 1e-12


def test_normal_expectation_is_the_mean_times_slope() -> None:
    got = normal_expectation_linear(np.array([3.0, -6.0]), np.array([12.5, 0.3]))
    np.testing.assert_allclose(got, [37.5, -1.8], rtol=1e-13)


@given(
    d=st.floats(0.0, 300.0),
    f=st.floats(1e-4, 0.1),
    q=st.floats(1e-4, 0.1),
    n=st.integers(1, 40),
    m=st.integers(1, 40),
)
def test_energy_full_matches_closed(d: float, f: float, q: float, n: int, m: int) -> None:
    full = energy_cost_full(d, f, q, n, m, CFG)
    closed = energy_cost_closed(d, f, q, n, m, CFG)
    scale = max(1.0, abs(float(closed)))
    assert abs(float(full) - float(closed)) <= 1e-6 * scale


def test_energy_full_matches_closed_with_poisson_means_above_100() -> None:
    # n*phi_e = 40*3 = 120 and m*phi_m = 30*5 = 150, d/v = 1200/10 = 120
    full = energy_cost_full(1200.0, 0.01, 0.03, 40, 30, CFG)
    closed = energy_cost_closed(1200.0, 0.01, 0.03, 40, 30, CFG)
    np.testing.assert_allclose(full, closed, rtol=1e-6)


@given(
    k=st.sampled_from([0.3, 1.0, 2.0, 2.4, 3.0]),
    tre=st.floats(0.0, 5.0),
    g=st.integers(1, 40),
    trm=st.floats(0.0, 5.0),
)
def test_hp_full_matches_closed(k: float, tre: float, g: int, trm: float) -> None:
    full = hp_cost_full(k, tre, g, trm, CFG)
    closed = hp_cost_closed(k, tre, g, trm, CFG)
    assert abs(float(full) - float(closed)) <= 1e-6 * max(1.0, abs(float(closed)))


def test_hp_full_matches_closed_with_large_poisson_means() -> None:
    cfg = NeedsConfig(phi_explorer=130.0, phi_alien=210.0)
    full = hp_cost_full(2.0, 3.33, 25, 2.5, cfg)
    closed = hp_cost_closed(2.0, 3.33, 25, 2.5, cfg)
    np.testing.assert_allclose(full, closed, rtol=1e-6)


def test_energy_hand_computed() -> None:
    # n=4, m=2, d=10, f=0.01, q=0.03, defaults b11=3, b12=(1,3), b13=5, v=10, phi=(3,5):
    # 3*(4-2)*10 + 4*2*(1*0.01*5 - 3*0.03*3) + 5*4*10/10 = 60 + 8*(0.05-0.27) + 20 = 78.24
    assert float(energy_cost_closed(10.0, 0.01, 0.03, 4, 2, CFG)) == pytest.approx(78.24, rel=1e-12)


def test_hp_hand_computed() -> None:
    # k=2, tr_e=3.33, g=3, tr_m=2.5: 3*2*5*3.33 - 1*3*3*2.5 = 99.9 - 22.5 = 77.4
    assert float(hp_cost_closed(2.0, 3.33, 3, 2.5, CFG)) == pytest.approx(77.4, rel=1e-12)


def test_winning_hand_computed() -> None:
    # m/n = 1/2 > 4/9: (a2..a5) = (0.9, 0.7, 1.1, 0.6)
    # t_e=1.11, r_e=2.22, t_m=1.07, r_m=1.43: (0.3*(0.999+1.554)/(1.177+0.858))^0.5
    expected = (0.3 * (0.9 * 1.11 + 0.7 * 2.22) / (1.1 * 1.07 + 0.6 * 1.43)) ** 0.5
    got = winning_probability(1.11, 2.22, 1.07, 1.43, 4, 2, CFG)
    assert float(got) == pytest.approx(expected, rel=1e-12)
    assert float(got) == pytest.approx(0.61348, abs=1e-5)


def test_winning_band_edges_are_closed_above() -> None:
    # m/n = 1/5 exactly uses the first band, just above uses the second
    a = winning_probability(1.0, 1.0, 1.0, 1.0, 5, 1, CFG)
    assert float(a) == pytest.approx((0.3 * 1.8 / 2.1) ** 0.2, rel=1e-12)
    b = winning_probability(1.0, 1.0, 1.0, 1.0, 10, 3, CFG)
    assert float(b) == pytest.approx((0.3 * 0.8 / 1.8) ** 0.3, rel=1e-12)


def test_winning_rejects_bad_input() -> None:
    with pytest.raises(ValueError, match="n and m must be > 0"):
        winning_probability(1.0, 1.0, 1.0, 1.0, 0, 1, CFG)
    with pytest.raises(ValueError, match="aliens' abilities"):
        winning_probability(1.0, 1.0, 0.0, 0.0, 1, 1, CFG)


def test_poisson_rejects_negative_mean() -> None:
    with pytest.raises(ValueError, match="lam must be finite and >= 0"):
        poisson_first_moment(-1.0, 1e-12)
