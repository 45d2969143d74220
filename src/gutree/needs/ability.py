"""Attack and defence abilities (paper eqs. ``t = gamma*e``, ``r = delta*e``).

``ability_model="energy"`` (default; the paper and the authors' code): both abilities are
proportional to the agent's energy. ``ability_model="energy-hp"`` (the authors' later
Robotarium port): attack from energy, defence from HP, ``r = delta*hp``.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gutree.needs.config import NeedsConfig

Side = Literal["explorer", "alien"]


def coefficients(side: Side, config: NeedsConfig) -> tuple[float, float]:
    """Return ``(gamma, delta)`` of a side."""
    if side == "explorer":
        return config.explorer_gamma, config.explorer_delta
    if side == "alien":
        return config.alien_gamma, config.alien_delta
    raise ValueError(f"side: must be 'explorer' or 'alien', got {side!r}")


def abilities(
    energy: ArrayLike, hp: ArrayLike, side: Side, config: NeedsConfig
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Attack ability ``t`` and defence ability ``r`` (arrays of the broadcast shape).

    Parameters
    ----------
    energy, hp
        Current energy and HP (the paper's 0-100 scales); any broadcastable shapes.
    side
        ``"explorer"`` or ``"alien"`` (selects gamma and delta).
    config
        Coefficients and the ability model.
    """
    gamma, delta = coefficients(side, config)
    e = np.asarray(energy, dtype=np.float64)
    h = np.asarray(hp, dtype=np.float64)
    t = gamma * e
    r = delta * (h if config.ability_model == "energy-hp" else e)
    t, r = np.broadcast_arrays(t, r)
    return np.array(t), np.array(r)
