"""Registries of the policies and information models, by CLI name (real objects, no
string lookups with getattr). Unknown names raise ValueError listing the allowed ones."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from functools import partial
from types import MappingProxyType
from typing import Any

from gutree.domain.explore.baselines import SelfInterestedAliens
from gutree.domain.explore.contract import AlienPolicy, ExplorerPolicy
from gutree.needs.config import NeedsConfig
from gutree.policies.aliens import QmixGreedyAliens
from gutree.policies.gut_fc import GutFC
from gutree.policies.gut_nc import GutNC
from gutree.policies.gut_pc import GutPC
from gutree.policies.info import CompleteInfo, InfoModel, PaperRegressor
from gutree.policies.learned import LearnedRegressor
from gutree.policies.qmix_greedy import QmixGreedy

EXPLORER_POLICIES: Mapping[str, Callable[..., ExplorerPolicy]] = MappingProxyType(
    {"gut-nc": GutNC, "qmix-greedy": QmixGreedy, "gut-pc": GutPC, "gut-fc": GutFC}
)
ALIEN_POLICIES: Mapping[str, Callable[..., AlienPolicy]] = MappingProxyType(
    {"self": SelfInterestedAliens, "qmix-greedy": QmixGreedyAliens}
)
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
    """A fresh explorer policy (``gut-nc``, ``qmix-greedy``, ``gut-pc``, ``gut-fc``).

    ``info`` is an information model or its name (built with ``info_options``);
    ``options`` go to the policy (``rule``; ``attack_threshold`` for ``qmix-greedy``;
    ``graph`` for ``gut-fc``).
    """
    factory = _lookup("explorer policy", EXPLORER_POLICIES, name)
    model = make_info_model(info, **dict(info_options or {})) if isinstance(info, str) else info
    if not isinstance(model, InfoModel):
        raise ValueError(f"info: must be a name or an InfoModel, got {type(info).__name__}")
    kwargs = {"info": model, "needs_config": needs_config or NeedsConfig(), **options}
    policy: ExplorerPolicy = _build("explorer policy", name, factory, kwargs)
    return policy


def make_alien_policy(name: str, **options: Any) -> AlienPolicy:
    """A fresh alien policy (``self``, ``qmix-greedy``)."""
    policy: AlienPolicy = _build(
        "alien policy", name, _lookup("alien policy", ALIEN_POLICIES, name), options
    )
    return policy
