"""``learned``: an online least-squares predictor of E_uc and E_el (beyond the paper; its
"future work": predictive models whose parameters adapt to the scenario).

Each quantity has the polynomial model ``y = th0 + th1 * s + th2 * s^2`` of a scaled
regressor ``s`` (``s = HP_uc`` for E_uc; ``s = HP_asc / 100`` for E_el), fitted by ridge
regression towards the prior coefficients of the paper's *linear* regressor (E_uc:
``(0, 0.08, 0)``; E_el: ``(100, -3, 0)`` in ``s`` units) with strength ``ridge``::

    theta = (ridge * I + X^T X)^-1 (ridge * theta_prior + X^T y)

kept as sufficient statistics (``X^T X``, ``X^T y``, sample count), so memory and time
per update are O(1).

Truth is revealed **within a short inspection range**: at each decision, every perceived
living alien within ``inspection_range`` of a living explorer reveals its unit attack cost
and energy level; it gives one E_uc sample (regressor: the team's HP_uc of that alien, the
mean of the explorers' nonzero ``hp_uc``, 0 if it never hit anyone) and one E_el sample
(regressor: HP_asc). Death is *not* a revelation here: the simulator's view carries no
state of dead aliens (docs/policies.md).

Until a quantity has ``min_samples`` samples its prediction is exactly the paper's linear
regressor with its N(0, 1) noise (the prior); afterwards it is the ridge fit's point
estimate (no added noise). Estimates are clipped to ``[0, initial_energy]``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from gutree.policies.info import AlienEstimates, PaperRegressor

if TYPE_CHECKING:
    from gutree.domain.explore.config import ExploreConfig
    from gutree.domain.explore.contract import ExplorerView

FloatArray = npt.NDArray[np.float64]
#: Scale of the E_el regressor (HP_asc / 100 keeps the normal equations well conditioned).
EL_SCALE = 100.0


def _design(s: npt.ArrayLike) -> FloatArray:
    x = np.asarray(s, dtype=np.float64).reshape(-1)
    return np.stack([np.ones_like(x), x, x * x], axis=1)


@dataclass
class OnlineRidge:
    """Ridge regression on ``(1, s, s^2)`` towards ``prior``, updated one batch at a time."""

    prior: tuple[float, float, float]
    ridge: float = 1e-3
    xtx: FloatArray = field(default_factory=lambda: np.zeros((3, 3)))
    xty: FloatArray = field(default_factory=lambda: np.zeros(3))
    count: int = 0

    def clear(self) -> None:
        """Forget every sample."""
        self.xtx = np.zeros((3, 3))
        self.xty = np.zeros(3)
        self.count = 0

    def update(self, s: npt.ArrayLike, y: npt.ArrayLike) -> None:
        """Add samples ``(s_k, y_k)``."""
        x = _design(s)
        yy = np.asarray(y, dtype=np.float64).reshape(-1)
        self.xtx = self.xtx + x.T @ x
        self.xty = self.xty + x.T @ yy
        self.count += int(yy.shape[0])

    def coefficients(self) -> FloatArray:
        """``theta`` of the module docstring."""
        p = np.asarray(self.prior, dtype=np.float64)
        a = self.ridge * np.eye(3) + self.xtx
        return np.asarray(np.linalg.solve(a, self.ridge * p + self.xty), dtype=np.float64)

    def predict(self, s: npt.ArrayLike) -> FloatArray:
        """Point predictions at ``s`` (any shape)."""
        arr = np.asarray(s, dtype=np.float64)
        th = self.coefficients()
        return np.asarray(th[0] + th[1] * arr + th[2] * arr * arr, dtype=np.float64)


def revealed_aliens(view: ExplorerView, inspection_range: float) -> npt.NDArray[np.int64]:
    """Perceived living aliens within ``inspection_range`` of a living explorer."""
    live = np.flatnonzero(view.alive)
    cand = np.flatnonzero(view.alien_alive)
    if live.size == 0 or cand.size == 0:
        return np.zeros(0, dtype=np.int64)
    diff = view.positions[live][:, None, :] - view.alien_positions[cand][None, :, :]
    near = (np.einsum("eak,eak->ea", diff, diff) <= inspection_range**2).any(axis=0)
    out: npt.NDArray[np.int64] = cand[near].astype(np.int64)
    return out


def team_hp_uc(hp_uc: FloatArray, members: npt.NDArray[np.bool_]) -> FloatArray:
    """``(B, n_a)``: per decider (row of ``members``, ``(B, n_e)``) and alien, the mean of
    the members' nonzero HP_uc (0 when no member was hit by that alien)."""
    m = np.asarray(members, dtype=np.float64)
    hit = (hp_uc > 0).astype(np.float64)
    total = m @ hp_uc
    count = m @ hit
    return np.asarray(np.where(count > 0, total / np.maximum(count, 1.0), 0.0), dtype=np.float64)


@dataclass
class LearnedRegressor:
    """``learned``: see the module docstring.

    Parameters
    ----------
    inspection_range
        Map units within which an alien's state is revealed (default 10: just beyond the
        attack formation's front stand-off, ``0.75 * 12 = 9``).
    min_samples
        Samples of a quantity before its fit replaces the prior (default 10).
    ridge
        Strength of the pull towards the prior coefficients (default 1e-3).
    """

    inspection_range: float = 10.0
    min_samples: int = 10
    ridge: float = 1e-3
    prior: PaperRegressor = field(default_factory=PaperRegressor)
    uc: OnlineRidge = field(init=False)
    el: OnlineRidge = field(init=False)
    max_energy: float = 100.0

    def __post_init__(self) -> None:
        if not (np.isfinite(self.inspection_range) and self.inspection_range >= 0):
            raise ValueError(
                f"LearnedRegressor.inspection_range: must be >= 0, got {self.inspection_range!r}"
            )
        if isinstance(self.min_samples, bool) or self.min_samples < 1:
            raise ValueError(
                f"LearnedRegressor.min_samples: must be >= 1, got {self.min_samples!r}"
            )
        if not (np.isfinite(self.ridge) and self.ridge > 0):
            raise ValueError(f"LearnedRegressor.ridge: must be > 0, got {self.ridge!r}")
        b_uc, b_asc = self.prior.b_uc, self.prior.b_asc
        self.uc = OnlineRidge((0.0, b_uc[0], 0.0), self.ridge)
        self.el = OnlineRidge((100.0, -b_asc[0] * EL_SCALE, 0.0), self.ridge)

    @property
    def name(self) -> str:
        """``"learned"``."""
        return "learned"

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        """Forget every sample; take the physical bound from the config."""
        self.prior.reset(config, rng)
        self.max_energy = float(config.initial_energy)
        self.uc.clear()
        self.el.clear()

    def observe(self, view: ExplorerView) -> None:
        """Add the samples this decision reveals (module docstring)."""
        rev = revealed_aliens(view, self.inspection_range)
        if rev.size == 0:
            return
        live = np.asarray(view.alive, dtype=bool)[None, :]
        x_uc = team_hp_uc(np.asarray(view.hp_uc), live)[0, rev]
        self.uc.update(x_uc, np.asarray(view.alien_unit_attack_cost)[rev])
        self.el.update(
            np.full(rev.size, view.hp_asc / EL_SCALE), np.asarray(view.alien_energy)[rev]
        )

    def estimate(
        self, view: ExplorerView, hp_uc: FloatArray, rng: np.random.Generator
    ) -> AlienEstimates:
        """Prior (with its noise) until ``min_samples``, then the fit (clipped)."""
        prior = self.prior.estimate(view, hp_uc, rng)  # always draws: same stream length
        x = np.asarray(hp_uc, dtype=np.float64)
        uc = prior.attack_cost
        el = prior.energy
        if self.uc.count >= self.min_samples:
            uc = np.clip(self.uc.predict(x), 0.0, self.max_energy)
        if self.el.count >= self.min_samples:
            fit = self.el.predict(np.full(x.shape, view.hp_asc / EL_SCALE))
            el = np.clip(fit, 0.0, self.max_energy)
        return AlienEstimates(uc, el)
