"""The Explore GUT (paper: Tables 1-3 and Algorithm 1), built on :mod:`gutree.tree`.

Three levels, explorers as rows (maximiser), aliens as columns; the paper's tables print
the aliens as rows, gutree transposes them (docs/explore-gut.md):

=====  ==========================================  =========================  ======
level  explorers (rows)                            aliens (columns)           payoff
=====  ==========================================  =========================  ======
what   Attack, Defend                              Attack, Defend             W
whom   Nearest, Lowest ability, Highest ability    the same, over explorers   -E
how    One group, Two groups, Three groups         Independent, Dependent     -H
=====  ==========================================  =========================  ======

Every situation has its own child unit: 1 + 4 + 36 = 41 units. The payoff signs of levels
2 and 3 follow ``NeedsConfig.utility_sign``.

``decision_model="authors-code"`` (:mod:`.models`) decides as the authors' code did: level 1
is ``floor(1000 W)`` transposed, the "nearest" row ranks as "lowest", the descent follows
pure equilibria only and level 3 is ``+H``.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from gutree.domain.explore.gut.decision import ExploreDecision, patrol_decision, to_explore_decision
from gutree.domain.explore.gut.features import ExploreFeatures, explore_features
from gutree.domain.explore.gut.models import (
    W_SCALE,
    check_decision_model,
    decide_pure,
    pure_paths,
)
from gutree.domain.explore.gut.payoff_kernel import how_payoffs, whom_payoffs
from gutree.domain.explore.gut.summary import (
    DECISIONS_FORMAT,
    BatchedSummary,
    KnowledgeSummary,
    stack,
)
from gutree.needs.config import NeedsConfig
from gutree.needs.energy import energy_cost
from gutree.needs.hierarchy import needs_levels
from gutree.needs.hp import hp_cost
from gutree.tree import GUT, Level
from gutree.tree.gut import RULES as TREE_RULES

LEVEL1_LABELS = ("Attack", "Defend")
LEVEL2_LABELS = ("Nearest", "Lowest ability", "Highest ability")
LEVEL3_ROWS = ("One group", "Two groups", "Three groups")
LEVEL3_COLS = ("Independent", "Dependent")

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


def _features(states: object) -> ExploreFeatures:
    if not isinstance(states, ExploreFeatures):
        raise ValueError(
            f"Explore GUT: states must be ExploreFeatures, got {type(states).__name__}"
        )
    return states


class _What:
    """Level 1: W per (explorers', aliens') Attack/Defend; with ``transposed`` (the
    authors' code) ``floor(1000 W)`` with the aliens' modifiers on the rows."""

    def __init__(self, transposed: bool = False) -> None:
        self._transposed = transposed

    def __call__(self, states: object, batch_size: int, paths: npt.NDArray[np.int64]) -> FloatArray:
        w = _features(states).w
        if self._transposed:
            w = np.floor(W_SCALE * w).transpose(0, 2, 1)
        w = w[:, None]  # (B, 1, 2, 2): level 1 has one unit
        return w if paths.shape[0] == 1 else np.repeat(w, paths.shape[0], axis=1)


class _Whom:
    """Level 2: -E (paper sign) per (explorers' rule, aliens' rule)."""

    def __init__(self, config: NeedsConfig) -> None:
        c = config
        self._config = config
        self._fmod = np.asarray(config.f_modulation, dtype=np.float64)
        self._sign = -1.0 if config.utility_sign == "minus" else 1.0
        self._closed = config.utility_form == "closed"
        # closed form: E = b0 + (b1 b11 (n-m) + b3 b13 n / v) d
        #                  + b2 n m (b12e phi_m f - b12a phi_e q)
        self._fe = c.b12_explorer * c.phi_alien
        self._qe = c.b12_alien * c.phi_explorer

    def __call__(self, states: object, batch_size: int, paths: npt.NDArray[np.int64]) -> FloatArray:
        f = _features(states)
        c = self._config
        fmod = self._fmod[paths[:, 0, 0], paths[:, 0, 1]]  # (U,)
        if not self._closed:
            unit_f = f.f0[:, None] * fmod[None, :]  # (B, U)
            e = energy_cost(
                f.d[:, None, :, :],
                unit_f[:, :, None, None],
                f.q[:, None, :, None],
                f.n[:, None, None, None],
                f.m[:, None, None, None],
                c,
            )
            return self._sign * e
        # compiled (payoff_kernel.whom_payoffs), the same operations as the arrays'
        #   unit_f = f.f0[:, None] * fmod[None, :]  # (B, U)
        #   slope = c.b1 * c.b11 * (f.n - f.m) + c.b3 * c.b13 * f.n / c.speed  # (B,)
        #   nm = c.b2 * f.n * f.m  # (B,)
        #   attack = self._fe * unit_f[:, :, None] - self._qe * f.q[:, None, :]  # (B, U, 3)
        #   e = c.b0 + slope[:, None, None, None] * f.d[:, None, :, :]
        #       + (nm[:, None, None] * attack)[:, :, :, None]
        #   return self._sign * e
        out: FloatArray = whom_payoffs(
            f.n, f.m, f.d, f.q, f.f0, fmod, c.b0, c.b1 * c.b11, c.b3 * c.b13, c.speed, c.b2,
            self._fe, self._qe, self._sign,
        )  # fmt: skip
        return out


class _How:
    """Level 3: -H (paper sign) per (groups, alien coordination); ``+H`` with ``plus``
    (the authors' code) whatever the config's sign."""

    def __init__(self, config: NeedsConfig, plus: bool = False) -> None:
        c = config
        self._config = config
        self._sign = -1.0 if config.utility_sign == "minus" and not plus else 1.0
        self._closed = config.utility_form == "closed"
        # closed form: H = c0 + c1 rho_e phi_m k tr_e - c1 rho_a phi_e g tr_m
        self._ke = self._sign * c.c1 * c.rho_explorer * c.phi_alien
        self._ga = self._sign * c.c1 * c.rho_alien * c.phi_explorer

    def __call__(self, states: object, batch_size: int, paths: npt.NDArray[np.int64]) -> FloatArray:
        f = _features(states)
        if self._closed:
            # compiled (payoff_kernel.how_payoffs), the same operations as the arrays'
            #   explorers = (self._ke * tr_e)[:, :, None] * f.k_eff[:, None, :]  # (B, U, 3)
            #   aliens = (self._ga * tr_m)[:, :, None] * f.g[:, None, :]  # (B, U, 2)
            #   out = explorers[:, :, :, None] - aliens[:, :, None, :]
            #   if c0 != 0.0: out += self._sign * c0
            out: FloatArray = how_payoffs(
                f.tr_m, f.tr_e, paths[:, 1, 0], paths[:, 1, 1], f.k_eff, f.g, self._ke,
                self._ga, self._sign * self._config.c0,
            )  # fmt: skip
            return out
        tr_m = f.tr_m[:, paths[:, 1, 0]]  # (B, U): the explorers' level-2 target alien
        tr_e = f.tr_e[:, paths[:, 1, 1]]  # (B, U): the aliens' level-2 target explorers
        h = hp_cost(
            f.k_eff[:, None, :, None],
            tr_e[:, :, None, None],
            f.g[:, None, None, :],
            tr_m[:, :, None, None],
            self._config,
        )
        return np.asarray(self._sign * h, dtype=np.float64)


#: The default coefficients, built (and validated) once: configs are frozen.
DEFAULT_CONFIG = NeedsConfig()


@functools.lru_cache(maxsize=32)
def build_explore_gut(config: NeedsConfig | None = None, decision_model: str = "paper") -> GUT:
    """The three-level Explore GUT for ``config`` and ``decision_model`` (cached: configs
    are frozen). Under ``"authors-code"`` level 1 is transposed and cut to integers and
    level 3 is ``+H`` (:mod:`.models`)."""
    cfg = DEFAULT_CONFIG if config is None else config
    authors = check_decision_model(decision_model) == "authors-code"
    return GUT(
        [
            Level("what", LEVEL1_LABELS, LEVEL1_LABELS, _What(authors)),
            Level("whom", LEVEL2_LABELS, LEVEL2_LABELS, _Whom(cfg)),
            Level("how", LEVEL3_ROWS, LEVEL3_COLS, _How(cfg, authors)),
        ]
    )


def _tree_inputs(
    batch: BatchedSummary, cfg: NeedsConfig, model: str, rule: str
) -> tuple[ExploreFeatures, GUT, bool]:
    """The features of ``batch``, the GUT of ``model`` and whether it is the authors'
    code (decided by pure strategies, so ``rule`` is checked here; the paper's model
    checks it in :meth:`GUT.decide`)."""
    authors = model == "authors-code"
    if authors and rule not in TREE_RULES:
        raise ValueError(f"rule: must be one of {TREE_RULES}, got {rule!r}")
    feats = explore_features(batch, cfg, merged_lists=authors)
    return feats, build_explore_gut(cfg, model), authors


def decide_explore(
    summaries: KnowledgeSummary | Sequence[KnowledgeSummary],
    config: NeedsConfig | None = None,
    rule: str = "map",
    rng: np.random.Generator | None = None,
    decision_model: str = "paper",
) -> list[ExploreDecision]:
    """Decide for each summary, all summaries with a known alien in ONE batched tree call.

    A summary without any known alien gives Patrol with one group and no tree call
    (Algorithm 1, last lines). ``decision_model`` is ``"paper"`` (default: ``rule``
    decides) or ``"authors-code"`` (:mod:`.models`: the authors' pure descent, which
    ``rule`` does not change: every unit of this tree is pure).
    """
    model = check_decision_model(decision_model)
    cfg = DEFAULT_CONFIG if config is None else config
    items = [summaries] if isinstance(summaries, KnowledgeSummary) else list(summaries)
    for i, s in enumerate(items):
        if not isinstance(s, KnowledgeSummary):
            raise ValueError(f"summaries[{i}]: must be a KnowledgeSummary, got {type(s).__name__}")
    if not items:
        return []
    everyone = stack(items)
    ex = everyone.explorers
    codes = needs_levels(ex.hp, ex.energy, cfg).tolist()  # (B, N) padded, sliced below
    levels = [codes[i][: s.n] for i, s in enumerate(items)]
    engaged = [i for i, s in enumerate(items) if s.m > 0]
    out: list[ExploreDecision | None] = [None] * len(items)
    if engaged:
        batch = everyone if len(engaged) == len(items) else stack([items[i] for i in engaged])
        feats, gut, authors = _tree_inputs(batch, cfg, model, rule)
        n = len(engaged)
        tree = decide_pure(gut, feats, n) if authors else gut.decide(feats, n, rule, rng)
        for j, i in enumerate(engaged):
            out[i] = to_explore_decision(items[i], tree[j], feats, j, cfg, levels[i], model)
    return [
        d if d is not None else patrol_decision(items[i], cfg, levels[i], model)
        for i, d in enumerate(out)
    ]


def decide_document(
    summaries: Sequence[KnowledgeSummary],
    config: NeedsConfig | None = None,
    rule: str = "map",
    rng: np.random.Generator | None = None,
    decision_model: str = "paper",
) -> dict[str, Any]:
    """What ``gutree decide --json`` prints for ``summaries`` (as data): a
    ``gutree-decisions/1`` document, ``{"format": DECISIONS_FORMAT, "summaries": [...],
    "decisions": [ExploreDecision.to_dict(), ...]}`` of :func:`decide_explore`, which
    ``gutree decide`` reads back (the summaries beside the decisions). The replay page
    explains a recorded decision with it, so both give the same numbers."""
    decisions = decide_explore(summaries, config, rule=rule, rng=rng,
                               decision_model=decision_model)  # fmt: skip
    return {
        "format": DECISIONS_FORMAT,
        "summaries": [s.to_dict() for s in summaries],
        "decisions": [d.to_dict() for d in decisions],
    }


@dataclass(frozen=True, eq=False)
class BatchChoices:
    """The explorers' choices of :func:`decide_batch` for B states, as arrays.

    ``formation (B,)``: 0 Attack, 1 Defend (:data:`.decision.FORMATIONS`);
    ``target_rule (B,)``: index into :data:`.features.TARGET_RULES`; ``groups (B,)``:
    1 to 3; ``group_targets (B, 3)``: the alien (an index into the state's aliens, in
    the order of the batch) group i engages, -1 for i >= groups; ``path (B, 3, 2)``: the
    tree's ``(row, col)`` per level."""

    formation: IntArray
    target_rule: IntArray
    groups: IntArray
    group_targets: IntArray
    path: IntArray


def decide_batch(
    batch: BatchedSummary,
    config: NeedsConfig | None = None,
    rule: str = "map",
    rng: np.random.Generator | None = None,
    decision_model: str = "paper",
) -> BatchChoices:
    """:func:`decide_explore` for B states stacked in ``batch``, each with at least one
    alien: the same choices (and random draws) as arrays, in one batched tree call,
    without one :class:`ExploreDecision` a state (for large teams)."""
    model = check_decision_model(decision_model)
    cfg = DEFAULT_CONFIG if config is None else config
    b = batch.batch_size
    feats, gut, authors = _tree_inputs(batch, cfg, model, rule)
    path = pure_paths(gut, feats, b) if authors else gut.decide_paths(feats, b, rule, rng)
    r_row = path[:, 1, 0]
    groups = path[:, 2, 0] + 1
    m = feats.m.astype(np.int64)
    slot = np.arange(3)[None, :] % m[:, None]
    ranked = feats.alien_rank[np.arange(b)[:, None], r_row[:, None], slot]
    targets = np.where(np.arange(3)[None, :] < groups[:, None], ranked, -1)
    return BatchChoices(path[:, 0, 0].copy(), r_row.copy(), groups, targets, path)
