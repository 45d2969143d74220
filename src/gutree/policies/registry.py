"""Registries of the policies and information models, by CLI name (real objects, no
string lookups with getattr). Unknown names raise ValueError listing the allowed ones.

**The factory contract.** An explorer-policy factory is called as
``factory(info=InfoModel, needs_config=NeedsConfig, **options)`` and returns a fresh
:class:`~gutree.domain.explore.contract.ExplorerPolicy`: :func:`make_explorer_policy`
always passes ``info`` (the information model, built fresh for the policy) and
``needs_config``; ``options`` are the policy's own. A policy that uses neither (a
baseline that reads the view's truth) accepts and ignores them. An alien-policy factory
is called as ``factory(**options)``.

:func:`register_explorer_policy` and :func:`register_alien_policy` add a policy under a
new name (tests are parametrised over the registries, and
:func:`gutree.policies.check_explorer_policy` checks any policy), e.g. from a test's
``conftest.py``; the mappings :data:`EXPLORER_POLICIES` and :data:`ALIEN_POLICIES` are
read-only live views.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from functools import partial
from types import MappingProxyType
from typing import Any

from gutree.domain.explore.baselines import NearestExplorers, RushExplorers, SelfInterestedAliens
from gutree.domain.explore.contract import AlienPolicy, ExplorerPolicy
from gutree.needs.config import NeedsConfig
from gutree.policies.aliens import QmixGreedyAliens
from gutree.policies.gut_fc import GutFC
from gutree.policies.gut_nc import GutNC
from gutree.policies.gut_pc import GutPC
from gutree.policies.info import CompleteInfo, InfoModel, PaperRegressor
from gutree.policies.learned import LearnedRegressor
from gutree.policies.qmix_greedy import QmixGreedy

ExplorerFactory = Callable[..., ExplorerPolicy]
AlienFactory = Callable[..., AlienPolicy]


def _baseline(cls: Callable[..., ExplorerPolicy]) -> ExplorerFactory:
    """A baseline's factory: it reads the view's truth, so ``info`` and ``needs_config``
    are accepted and ignored (the factory contract)."""

    def factory(info: Any = None, needs_config: Any = None, **options: Any) -> ExplorerPolicy:
        del info, needs_config
        return cls(**options)

    factory.__name__ = factory.__qualname__ = cls.__name__
    return factory


_EXPLORERS: dict[str, ExplorerFactory] = {
    "gut-nc": GutNC,
    "qmix-greedy": QmixGreedy,
    "gut-pc": GutPC,
    "gut-fc": GutFC,
    "rush": _baseline(RushExplorers),
    "nearest": _baseline(NearestExplorers),
}
_ALIENS: dict[str, AlienFactory] = {"self": SelfInterestedAliens, "qmix-greedy": QmixGreedyAliens}
#: Explorer policies by name (read-only view; add with :func:`register_explorer_policy`).
EXPLORER_POLICIES: Mapping[str, ExplorerFactory] = MappingProxyType(_EXPLORERS)
#: Alien policies by name (read-only view; add with :func:`register_alien_policy`).
ALIEN_POLICIES: Mapping[str, AlienFactory] = MappingProxyType(_ALIENS)
_NAME = re.compile(r"[a-z][a-z0-9]*(-[a-z0-9]+)*")


def _register(kind: str, table: dict[str, Any], name: str, factory: Any, replace: bool) -> None:
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise ValueError(f"{kind} name: must be lower-case words joined by '-' "
                         f"(like 'gut-fc'), got {name!r}")  # fmt: skip
    if not callable(factory):
        raise ValueError(f"{kind} {name!r}: factory must be callable, got {factory!r}")
    if name in table and not replace:
        raise ValueError(f"{kind} {name!r}: already registered (pass replace=True)")
    table[name] = factory


def register_explorer_policy(name: str, factory: ExplorerFactory, *, replace: bool = False) -> None:
    """Add an explorer policy under ``name`` (factory contract: the module docstring)."""
    _register("explorer policy", _EXPLORERS, name, factory, replace)


def register_alien_policy(name: str, factory: AlienFactory, *, replace: bool = False) -> None:
    """Add an alien policy under ``name``; ``factory(**options)`` returns a fresh one."""
    _register("alien policy", _ALIENS, name, factory, replace)


def unregister_policy(name: str, *, side: str = "explorers") -> None:
    """Remove a registered policy (``side`` = ``"explorers"`` or ``"aliens"``)."""
    tables: dict[str, dict[str, Any]] = {"explorers": _EXPLORERS, "aliens": _ALIENS}
    table = tables.get(side)
    if table is None:
        raise ValueError(f"side: must be 'explorers' or 'aliens', got {side!r}")
    if name not in table:
        raise ValueError(f"{side} policy {name!r}: not registered")
    del table[name]


INFO_MODELS: Mapping[str, Callable[..., InfoModel]] = MappingProxyType(
    {
        "complete": CompleteInfo,
        "linear": partial(PaperRegressor, kind="linear"),
        "poly": partial(PaperRegressor, kind="poly"),
        "learned": LearnedRegressor,
    }
)


def _lookup(kind: str, table: Mapping[str, Callable[..., Any]], name: str) -> Callable[..., Any]:
    if not isinstance(name, str) or name not in table:
        raise ValueError(f"{kind}: unknown name {name!r}; allowed: {', '.join(table)}")
    return table[name]


def _build(kind: str, name: str, factory: Callable[..., Any], options: Mapping[str, Any]) -> Any:
    try:
        return factory(**options)
    except TypeError as exc:
        raise ValueError(f"{kind} {name!r}: bad option(s) {sorted(options)}: {exc}") from exc


def make_info_model(name: str, **options: Any) -> InfoModel:
    """A fresh information model (``complete``, ``linear``, ``poly``, ``learned``)."""
    model: InfoModel = _build("info model", name, _lookup("info model", INFO_MODELS, name), options)
    return model


def make_explorer_policy(
    name: str,
    info: str | InfoModel = "complete",
    needs_config: NeedsConfig | None = None,
    info_options: Mapping[str, Any] | None = None,
    **options: Any,
) -> ExplorerPolicy:
    """A fresh explorer policy by registered name (``gut-nc``, ``qmix-greedy``, ...).

    ``info`` is an information model or its name (built with ``info_options``);
    ``options`` go to the policy (``rule``, ``decision_model``; ``attack_threshold`` for
    ``qmix-greedy``; ``graph`` for ``gut-fc``).
    """
    factory = _lookup("explorer policy", EXPLORER_POLICIES, name)
    model = make_info_model(info, **dict(info_options or {})) if isinstance(info, str) else info
    if not isinstance(model, InfoModel):
        raise ValueError(f"info: must be a name or an InfoModel, got {type(info).__name__}")
    kwargs = {"info": model, "needs_config": needs_config or NeedsConfig(), **options}
    policy: ExplorerPolicy = _build("explorer policy", name, factory, kwargs)
    return policy


def make_alien_policy(name: str, **options: Any) -> AlienPolicy:
    """A fresh alien policy by registered name (``self``, ``qmix-greedy``, ...)."""
    policy: AlienPolicy = _build(
        "alien policy", name, _lookup("alien policy", ALIEN_POLICIES, name), options
    )
    return policy


def takes_decision_model(name: str) -> bool:
    """True if the explorer policy ``name`` reads a GUT (accepts ``decision_model``)."""
    from gutree.policies.base import PolicyBase

    return isinstance(make_explorer_policy(name), PolicyBase)
