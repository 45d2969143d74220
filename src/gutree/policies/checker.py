"""Conformance checks for explorer and alien policies, shipped beside the contract.

:func:`check_explorer_policy` (and :func:`check_alien_policy`) play a few short trials
with the policy and check, in small named steps, everything the simulator relies on
(in the spirit of PettingZoo's ``parallel_api_test`` and Gymnasium's ``check_env``):

1. ``check_protocol``: the object implements the protocol and has a non-empty ``name``;
2. ``check_orders``: every decision returns the right orders type, with shapes, dtypes
   and values in range, and engages only aliens (explorers) the view reports alive;
3. ``check_exercised``: the trials called the policy at least once;
4. ``check_determinism``: the same seed gives the same orders and the same result.

A failure raises :class:`PolicyCheckError` naming the check, the trial and the
decision. The tests run the checker over every registered policy.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.contract import (
    AlienOrders,
    AlienPolicy,
    AlienView,
    ExplorerOrders,
    ExplorerPolicy,
    ExplorerView,
)
from gutree.domain.explore.sim import Simulator, TrialResult

#: The worlds a check plays: small teams that meet early, with and without mountains.
CHECK_WORLDS: tuple[dict[str, Any], ...] = (
    {"n_explorers": 8, "n_aliens": 8, "step_limit": 6_000},
    {"n_explorers": 10, "n_aliens": 6, "n_mountains": 2, "step_limit": 6_000},
)


class PolicyCheckError(ValueError):
    """A policy broke the contract; the message names the check and where."""


@dataclass(frozen=True)
class PolicyReport:
    """What a passed check saw: the policy's name, the results and decision counts."""

    name: str
    results: tuple[TrialResult, ...]
    decisions: int


class _Recorder:
    """Wraps a policy: validates every decision with ``validate`` and hashes the orders."""

    def __init__(self, policy: Any, validate: Callable[[Any, Any, int], None]) -> None:
        self.policy = policy
        self.validate = validate
        self.decisions = 0
        self.digest = hashlib.sha256()

    @property
    def name(self) -> str:
        return str(self.policy.name)

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        self.policy.reset(config, rng)

    def decide(self, view: Any, rng: np.random.Generator) -> Any:
        try:
            orders = self.policy.decide(view, rng)
        except Exception as exc:
            raise PolicyCheckError(f"check_orders: decision {self.decisions} raised "
                                   f"{type(exc).__name__}: {exc}") from exc  # fmt: skip
        self.validate(view, orders, self.decisions)
        for value in vars(orders).values():
            self.digest.update(np.ascontiguousarray(value).tobytes())
        self.decisions += 1
        return orders


def check_protocol(policy: object, protocol: type) -> str:
    """The policy implements ``protocol``; returns its name."""
    if not isinstance(policy, protocol):
        raise PolicyCheckError(f"check_protocol: {type(policy).__name__} does not implement "
                               f"{protocol.__name__} (name, reset, decide)")  # fmt: skip
    name = policy.name  # type: ignore[attr-defined]
    if not isinstance(name, str) or not name:
        raise PolicyCheckError(f"check_protocol: name must be a non-empty str, got {name!r}")
    return name


def _check_explorer_orders(view: ExplorerView, orders: object, k: int) -> None:
    where = f"check_orders: decision {k}"
    if not isinstance(orders, ExplorerOrders):
        raise PolicyCheckError(f"{where}: must return ExplorerOrders, got {type(orders).__name__}")
    try:
        orders.validate(view.n_explorers, view.n_aliens)
    except ValueError as exc:
        raise PolicyCheckError(f"{where}: {exc}") from exc
    engaged = view.alive & (orders.target >= 0)
    dead = ~np.asarray(view.alien_alive)[np.maximum(orders.target, 0)]
    if view.retreating is not None:  # a retreat that is not over holds the orders it began
        held = np.asarray(view.retreating, dtype=bool) & (orders.target == view.target)
        dead &= ~held  # with, its target included, though that alien may have died since
    bad = np.flatnonzero(engaged & dead)
    if bad.size:
        i = int(bad[0])
        raise PolicyCheckError(f"{where}: explorer {i} targets alien {int(orders.target[i])}, "
                               "which the view does not show alive")  # fmt: skip


def _check_alien_orders(view: AlienView, orders: object, k: int) -> None:
    where = f"check_orders: decision {k}"
    if not isinstance(orders, AlienOrders):
        raise PolicyCheckError(f"{where}: must return AlienOrders, got {type(orders).__name__}")
    n_e = int(view.explorer_hp.shape[0])
    try:
        orders.validate(int(view.hp.shape[0]), n_e)
    except ValueError as exc:
        raise PolicyCheckError(f"{where}: {exc}") from exc
    engaged = view.alive & (orders.target >= 0)
    dead = ~np.asarray(view.explorer_alive)[np.maximum(orders.target, 0)]
    bad = np.flatnonzero(engaged & dead)
    if bad.size:
        j = int(bad[0])
        raise PolicyCheckError(f"{where}: alien {j} targets dead explorer {int(orders.target[j])}")


def _play(explorers: Any, aliens: Any, seed: int, world: dict[str, Any]) -> TrialResult:
    return Simulator(ExploreConfig.from_dict(world), explorers, aliens, seed).run()


def _run(side: str, policy: Any, other: Any, seed: int) -> tuple[list[TrialResult], _Recorder]:
    validate = _check_explorer_orders if side == "explorers" else _check_alien_orders
    rec = _Recorder(policy, validate)
    results = []
    for t, world in enumerate(CHECK_WORLDS):
        explorers, aliens = (rec, other) if side == "explorers" else (other, rec)
        try:
            results.append(_play(explorers, aliens, seed + t, world))
        except PolicyCheckError as exc:
            raise PolicyCheckError(f"{exc} (trial {t}, seed {seed + t}, world {world})") from None
    return results, rec


def _check(side: str, policy: Any, other: Any, seed: int, protocol: type) -> PolicyReport:
    name = check_protocol(policy, protocol)
    results, rec = _run(side, policy, other, seed)
    if rec.decisions == 0:
        raise PolicyCheckError(f"check_exercised: the {len(CHECK_WORLDS)} check trials never "
                               f"called {name!r}")  # fmt: skip
    again, twin = _run(side, policy, other, seed)
    if again != results or twin.digest.digest() != rec.digest.digest():
        raise PolicyCheckError(f"check_determinism: {name!r} gave different orders or results "
                               f"from the same seed {seed}")  # fmt: skip
    return PolicyReport(name, tuple(results), rec.decisions)


def check_explorer_policy(policy: ExplorerPolicy | str, seed: int = 0) -> PolicyReport:
    """Check an explorer policy against the contract (module docstring), playing it
    against the self-interested aliens; raises :class:`PolicyCheckError`. ``policy`` is
    a policy object or a registered name (an installed entry point's too)."""
    from gutree.domain.explore.baselines import SelfInterestedAliens
    from gutree.policies.registry import make_explorer_policy

    if isinstance(policy, str):
        policy = make_explorer_policy(policy)
    return _check("explorers", policy, SelfInterestedAliens(), seed, ExplorerPolicy)


def check_alien_policy(policy: AlienPolicy | str, seed: int = 0) -> PolicyReport:
    """Check an alien policy against the contract, playing it against the ``nearest``
    explorers; raises :class:`PolicyCheckError`. ``policy`` is a policy object or a
    registered name."""
    from gutree.domain.explore.baselines import NearestExplorers
    from gutree.policies.registry import make_alien_policy

    if isinstance(policy, str):
        policy = make_alien_policy(policy)
    return _check("aliens", policy, NearestExplorers(), seed, AlienPolicy)
