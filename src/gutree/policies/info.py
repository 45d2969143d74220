"""Information models: what the explorers use for an alien's unit attack energy cost
``E_uc`` and energy level ``E_el`` (paper, "Information Prediction"; docs/policies.md).

- :class:`CompleteInfo` (``complete``): the truth, within perception.
- :class:`PaperRegressor` (``linear``, ``poly``): the paper's regressors from the indirect
  observables ``HP_uc`` (HP the explorer lost on a hit from that alien) and ``HP_asc``
  (mean HP lost per explorer so far), with ``eps ~ N(0, 1)`` from the trial's Generator::

      linear: E_uc = HP_uc * b_uc0 + eps         E_el = 100 - HP_asc * b_asc0 + eps
      poly:   E_uc = HP_uc^2 * b_uc2 + HP_uc * b_uc1 + eps
              E_el = 100 - HP_asc^2 * b_asc2 - HP_asc * b_asc1 + eps

  ``b_uc = (0.08, 0.03, 0.0001)``, ``b_asc = (0.03, 0.0003, 0.00001)``; HP and energy in
  percentage points (the paper's units and the simulator's). Estimates are clipped to
  their physical range ``[0, initial_energy]``.
- :class:`~gutree.policies.learned.LearnedRegressor` (``learned``, beyond the paper).

Noise draw order (one call per decision, so tests can reproduce it): ``eps =
rng.standard_normal((2, B, n_a))``; ``eps[0]`` is E_uc's, ``eps[1]`` E_el's noise, row b
for the b-th decider of the decision, column j for alien j.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal, Protocol, runtime_checkable

import numpy as np
import numpy.typing as npt

if TYPE_CHECKING:
    from gutree.domain.explore.config import ExploreConfig
    from gutree.domain.explore.contract import ExplorerView

FloatArray = npt.NDArray[np.float64]
#: The paper's full energy level (percent) in the E_el regressors.
PAPER_FULL_ENERGY = 100.0
#: Regression coefficients (paper, Information Prediction).
B_UC: tuple[float, float, float] = (0.08, 0.03, 0.0001)
B_ASC: tuple[float, float, float] = (0.03, 0.0003, 0.00001)


@dataclass(frozen=True, eq=False)
class AlienEstimates:
    """Per decider b and alien j: ``attack_cost[b, j]`` (E_uc) and ``energy[b, j]``
    (E_el), both ``(B, n_a)``; entries of aliens a decider does not know are unused."""

    attack_cost: FloatArray
    energy: FloatArray


@runtime_checkable
class InfoModel(Protocol):
    """How deciders obtain the aliens' E_uc and E_el (one object per trial and policy)."""

    @property
    def name(self) -> str:
        """Registry name (``complete``, ``linear``, ``poly``, ``learned``)."""

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        """Prepare for a new trial (forget anything learned)."""

    def observe(self, view: ExplorerView) -> None:
        """Take in what this decision reveals (only the learned model uses it)."""

    def estimate(
        self, view: ExplorerView, hp_uc: FloatArray, rng: np.random.Generator
    ) -> AlienEstimates:
        """Estimates for B deciders; ``hp_uc`` is ``(B, n_a)``, each decider's HP_uc."""


def linear_uc(hp_uc: npt.ArrayLike, b: tuple[float, float, float] = B_UC) -> FloatArray:
    """``HP_uc * b_uc0`` (noise-free linear E_uc)."""
    return np.asarray(hp_uc, dtype=np.float64) * b[0]


def linear_el(hp_asc: npt.ArrayLike, b: tuple[float, float, float] = B_ASC) -> FloatArray:
    """``100 - HP_asc * b_asc0`` (noise-free linear E_el)."""
    return PAPER_FULL_ENERGY - np.asarray(hp_asc, dtype=np.float64) * b[0]


def poly_uc(hp_uc: npt.ArrayLike, b: tuple[float, float, float] = B_UC) -> FloatArray:
    """``HP_uc^2 * b_uc2 + HP_uc * b_uc1`` (noise-free polynomial E_uc)."""
    x = np.asarray(hp_uc, dtype=np.float64)
    return x * x * b[2] + x * b[1]


def poly_el(hp_asc: npt.ArrayLike, b: tuple[float, float, float] = B_ASC) -> FloatArray:
    """``100 - HP_asc^2 * b_asc2 - HP_asc * b_asc1`` (noise-free polynomial E_el)."""
    x = np.asarray(hp_asc, dtype=np.float64)
    return PAPER_FULL_ENERGY - x * x * b[2] - x * b[1]


def _check_hp_uc(view: ExplorerView, hp_uc: FloatArray) -> FloatArray:
    arr = np.asarray(hp_uc, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != view.n_aliens:
        raise ValueError(f"hp_uc: must have shape (B, {view.n_aliens}), got {arr.shape}")
    return arr


@dataclass
class CompleteInfo:
    """``complete``: within perception an explorer observes an alien's unit attack energy
    cost and energy level (the view's truth for perceived aliens)."""

    @property
    def name(self) -> str:
        """``"complete"``."""
        return "complete"

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        """Stateless."""
        del config, rng

    def observe(self, view: ExplorerView) -> None:
        """Nothing to learn."""
        del view

    def estimate(
        self, view: ExplorerView, hp_uc: FloatArray, rng: np.random.Generator
    ) -> AlienEstimates:
        """The truth, broadcast to every decider (no random draw)."""
        del rng
        b = _check_hp_uc(view, hp_uc).shape[0]
        shape = (b, view.n_aliens)
        return AlienEstimates(
            np.broadcast_to(np.asarray(view.alien_unit_attack_cost, dtype=np.float64), shape),
            np.broadcast_to(np.asarray(view.alien_energy, dtype=np.float64), shape),
        )


@dataclass
class PaperRegressor:
    """``linear`` or ``poly``: the paper's regressors with N(0, ``noise_std``) noise.

    Parameters
    ----------
    kind
        ``"linear"`` or ``"poly"``.
    b_uc, b_asc
        Coefficients ``(b0, b1, b2)`` (paper defaults).
    noise_std
        Standard deviation of eps (paper: 1).
    """

    kind: Literal["linear", "poly"] = "linear"
    b_uc: tuple[float, float, float] = B_UC
    b_asc: tuple[float, float, float] = B_ASC
    noise_std: float = 1.0
    max_energy: float = PAPER_FULL_ENERGY

    def __post_init__(self) -> None:
        if self.kind not in ("linear", "poly"):
            raise ValueError(f"PaperRegressor.kind: must be 'linear' or 'poly', got {self.kind!r}")
        if not (np.isfinite(self.noise_std) and self.noise_std >= 0):
            raise ValueError(f"PaperRegressor.noise_std: must be >= 0, got {self.noise_std!r}")
        for name in ("b_uc", "b_asc"):
            coef = getattr(self, name)
            if len(coef) != 3 or not all(np.isfinite(c) for c in coef):
                raise ValueError(f"PaperRegressor.{name}: must be 3 finite numbers, got {coef!r}")

    @property
    def name(self) -> str:
        """``"linear"`` or ``"poly"``."""
        return self.kind

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        """Take the physical upper bound of the estimates from the config."""
        del rng
        self.max_energy = float(config.initial_energy)

    def observe(self, view: ExplorerView) -> None:
        """Nothing to learn."""
        del view

    def mean(self, hp_uc: npt.ArrayLike, hp_asc: npt.ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Noise-free ``(E_uc, E_el)`` of the regressor (broadcast, not clipped)."""
        if self.kind == "linear":
            return linear_uc(hp_uc, self.b_uc), linear_el(hp_asc, self.b_asc)
        return poly_uc(hp_uc, self.b_uc), poly_el(hp_asc, self.b_asc)

    def estimate(
        self, view: ExplorerView, hp_uc: FloatArray, rng: np.random.Generator
    ) -> AlienEstimates:
        """The regressor plus one eps per decider, alien and quantity, clipped."""
        x = _check_hp_uc(view, hp_uc)
        eps = rng.standard_normal((2, *x.shape)) * self.noise_std
        uc, el = self.mean(x, view.hp_asc)
        return AlienEstimates(
            np.clip(uc + eps[0], 0.0, self.max_energy),
            np.clip(el + eps[1], 0.0, self.max_energy),
        )
