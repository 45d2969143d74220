"""Per-state inputs of the Explore GUT's utilities, computed once per batch (vectorised).

:func:`explore_features` turns a :class:`~gutree.domain.explore.gut.summary.BatchedSummary`
into the arrays the three level utilities index (docs/explore-gut.md maps every symbol):

- level 1: ``w (B, 2, 2)``, the team's W per (explorers', aliens') Attack/Defend;
- level 2: ``d (B, 3, 3)`` mean distance of the pairs a (explorers' rule, aliens' rule)
  selects; ``q (B, 3)`` unit attack cost of the alien the explorers' rule selects;
  ``f0 (B,)`` the explorers' mean unit attack cost (modulated per level-1 situation);
- level 3: ``tr_m (B, 3)`` t+r of the alien the explorers' rule selects, ``tr_e (B, 3)``
  mean t+r of the explorers the aliens' rule selects, ``k_eff (B, 3)`` groups x area
  scale, ``g (B, 2)`` aliens attacking at once (m when Independent, 1 when Dependent).

The arithmetic runs in one compiled pass (:mod:`.features_kernel`, in named steps); its
level-1 matrix is tested against :func:`gutree.needs.winning.level1_matrix` and its
level-2/3 inputs against a per-unit oracle.

Rules (:mod:`gutree.domain.explore.targeting`): the explorers rank the aliens as a team
(nearest = smallest mean distance to the known explorers; lowest / highest attack
ability); the aliens, who do not cooperate, each take their own nearest explorer under
"Nearest", and the explorer of lowest / highest attack ability under the other two rules.
Under the decision model ``"authors-code"`` (``merged_lists``) the explorers' "nearest"
and "lowest" rankings are one list (docs/explore-gut.md, "Decision models").
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from gutree.domain.explore.gut.features_kernel import features_kernel, pack_needs
from gutree.domain.explore.gut.summary import BatchedSummary
from gutree.domain.explore.targeting import GUT_RULES
from gutree.needs.config import NeedsConfig

#: The explorers' (and aliens') level-2 rules, in the order of the level's strategies
#: (a view of :data:`gutree.domain.explore.targeting.GUT_RULES`).
TARGET_RULES: tuple[str, str, str] = GUT_RULES

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True, eq=False)
class ExploreFeatures:
    """Inputs of the three levels for B states (see the module docstring)."""

    batch_size: int
    n: FloatArray  # (B,)
    m: FloatArray  # (B,)
    w: FloatArray  # (B, 2, 2)
    d: FloatArray  # (B, 3, 3)
    q: FloatArray  # (B, 3)
    f0: FloatArray  # (B,)
    tr_m: FloatArray  # (B, 3)
    tr_e: FloatArray  # (B, 3)
    k_eff: FloatArray  # (B, 3)
    g: FloatArray  # (B, 2)
    alien_rank: IntArray  # (B, 3, M): aliens ranked by each explorers' rule


def explore_features(
    batch: BatchedSummary, config: NeedsConfig, merged_lists: bool = False
) -> ExploreFeatures:
    """Compute the features of B summaries, each with at least one explorer and alien.

    ``merged_lists`` (the decision model ``"authors-code"``): the explorers' "nearest" and
    "lowest ability" rows use one list, ranked by attack ability, ties by mean distance
    (:func:`~gutree.domain.explore.gut.features_kernel.merged_ranking`).
    """
    c = config
    ex, al = batch.explorers, batch.aliens
    b = batch.batch_size
    status, out = features_kernel(
        ex.xy, ex.hp, ex.energy, ex.attack_cost, ex.mask,
        al.xy, al.hp, al.energy, al.attack_cost, al.mask,
        pack_needs(c, merged_lists), _bands(c.w_bands), _bands(c.area_bands), _scales(c),
    )  # fmt: skip
    if status < 0:
        if -status <= b:
            raise ValueError(
                f"explore_features: summary {-status - 1} of the batch has no alien "
                "(Algorithm 1: patrol; decide_explore handles it without the tree)"
            )
        raise ValueError(
            f"explore_features: summary {-status - b - 1}: the aliens' average abilities "
            "are 0 (every known alien has zero energy), W is undefined"
        )
    n, m, w, d, q, f0, tr_m, tr_e, k_eff, g, alien_rank = out
    return ExploreFeatures(b, n, m, w, d, q, f0, tr_m, tr_e, k_eff, g, alien_rank)


@functools.lru_cache(maxsize=64)
def _bands(bands: tuple[tuple[float, ...], ...]) -> FloatArray:
    return np.asarray(bands, dtype=np.float64)


def _scales(c: NeedsConfig) -> FloatArray:
    return np.array([c.attack_scale, c.defend_scale], dtype=np.float64)
