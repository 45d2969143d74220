"""Registries of the policies and information models, by CLI name (real objects, no
string lookups with getattr). Unknown names raise ValueError listing the allowed ones.

**The factory contract.** An explorer-policy factory is called as
``factory(info=InfoModel, needs_config=NeedsConfig, **options)`` and returns a fresh
:class:`~gutree.domain.explore.contract.ExplorerPolicy`: :func:`make_explorer_policy`
always passes ``info`` (the information model, built fresh for the policy) and
``needs_config``; ``options`` are the policy's own. A policy that uses neither (a
baseline that reads the view's truth) accepts and ignores them. An alien-policy factory
is called as ``factory(**options)``, an information-model factory as
``factory(**options)``.

**Three ways in.** Each registry holds gutree's own names, then:

- *entry points* of installed packages, the Python packaging convention: a distribution
  that declares ``[project.entry-points."gutree.explorer_policies"]`` (or
  ``gutree.alien_policies``, ``gutree.information_models``) ``name = "module:factory"``
  is found by every process that reads the registry (the CLI's ``--policy`` and
  ``--policies``, sweeps on every worker and backend, the checker, ``gutree
  policies``) with nothing imported by hand; the factory's module is imported the first
  time the name is used (``docs/extending.md``);
- :func:`register_explorer_policy` / :func:`register_alien_policy` at run time: the
  running process only (a test's ``conftest.py``, a notebook, ``workers=1``).

The mappings :data:`EXPLORER_POLICIES`, :data:`ALIEN_POLICIES` and :data:`INFO_MODELS`
are read-only live views; :func:`origins` says where each name comes from.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from functools import partial
from importlib import metadata
from typing import Any, TypeVar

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
InfoFactory = Callable[..., InfoModel]
F = TypeVar("F", bound=Callable[..., Any])

#: The entry-point group of each registry (the kind names the errors use).
ENTRY_POINT_GROUPS: dict[str, str] = {
    "explorer policy": "gutree.explorer_policies",
    "alien policy": "gutree.alien_policies",
    "info model": "gutree.information_models",
}
BUILT_IN = "built in"
_NAME = re.compile(r"[a-z][a-z0-9]*(-[a-z0-9]+)*")


def _check_name(kind: str, name: object) -> str:
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise ValueError(f"{kind} name: must be lower-case words joined by '-' "
                         f"(like 'gut-fc'), got {name!r}")  # fmt: skip
    return name


@dataclass(frozen=True)
class Origin:
    """Where a registered name comes from (what ``gutree policies`` prints).

    ``source`` is ``"built in"``, ``"entry point"`` or ``"run time"``; ``where`` the
    distribution and its version, with the entry point's value (``"gutree-first-seen 0.1.0
    (gutree_first_seen:first_seen)"``), or the module of a run-time factory (``"module
    conftest"``); ``problem`` is
    ``None``, or why the name is unusable (its factory cannot be imported, its name is
    taken or malformed).
    """

    kind: str
    name: str
    source: str
    where: str
    problem: str | None = None


class Registry(Mapping[str, F]):
    """One registry: gutree's names, then the entry points, then run-time registrations.

    A read-only :class:`~collections.abc.Mapping` from name to factory. Entry points are
    listed from the installed distributions' metadata on first use, and a factory's
    module is imported only when its name is looked up.
    """

    def __init__(self, kind: str, builtins: Mapping[str, F]) -> None:
        self.kind = kind
        self.group = ENTRY_POINT_GROUPS[kind]
        self._table: dict[str, F] = dict(builtins)
        here = f"gutree {_version()}"
        self._origins = {n: Origin(kind, n, BUILT_IN, here) for n in builtins}
        self._pending: dict[str, metadata.EntryPoint] = {}
        self._rejected: list[Origin] = []
        self._scanned = False

    # ------------------------------------------------------------ entry points
    def _scan(self) -> None:
        """List the group's entry points once (names only; nothing is imported)."""
        if self._scanned:
            return
        self._scanned = True
        for ep in sorted(metadata.entry_points(group=self.group), key=_ep_where):
            where = _ep_where(ep)
            if not _NAME.fullmatch(ep.name):
                problem = "malformed name: must be lower-case words joined by '-'"
                self._rejected.append(Origin(self.kind, ep.name, "entry point", where, problem))
            elif ep.name in self._table or ep.name in self._pending:
                taken = self._origins[ep.name].where
                self._rejected.append(Origin(self.kind, ep.name, "entry point", where,
                                             f"name already taken by {taken}"))  # fmt: skip
            else:
                self._pending[ep.name] = ep
                self._origins[ep.name] = Origin(self.kind, ep.name, "entry point", where)

    def _load(self, name: str) -> F:
        ep = self._pending[name]
        try:
            factory = ep.load()
        except Exception as exc:  # any import failure of a plugin: one line naming it
            raise ValueError(f"{self.kind} {name!r}: cannot load entry point "
                             f"{_ep_where(ep)} ({type(exc).__name__}: {exc})") from exc  # fmt: skip
        if not callable(factory):
            raise ValueError(f"{self.kind} {name!r}: entry point {_ep_where(ep)} is not "
                             f"callable, got {factory!r}")  # fmt: skip
        del self._pending[name]
        self._table[name] = factory
        return factory  # type: ignore[no-any-return]

    # ----------------------------------------------------------------- mapping
    def __getitem__(self, name: str) -> F:
        self._scan()
        if name in self._table:
            return self._table[name]
        if name in self._pending:
            return self._load(name)
        raise KeyError(name)

    def __iter__(self) -> Iterator[str]:
        self._scan()
        return iter([n for n in self._origins if n in self._table or n in self._pending])

    def __len__(self) -> int:
        self._scan()
        return len(self._table) + len(self._pending)

    def __contains__(self, name: object) -> bool:
        self._scan()
        return name in self._table or name in self._pending

    # ------------------------------------------------------------ registering
    def add(self, name: str, factory: F, replace: bool) -> None:
        """Register ``factory`` under ``name`` in this process (``register_*``)."""
        _check_name(self.kind, name)
        if not callable(factory):
            raise ValueError(f"{self.kind} {name!r}: factory must be callable, got {factory!r}")
        if name in self and not replace:
            raise ValueError(f"{self.kind} {name!r}: already registered (pass replace=True)")
        self._pending.pop(name, None)
        self._table[name] = factory
        module = getattr(factory, "__module__", None) or "?"
        self._origins[name] = Origin(self.kind, name, "run time", f"module {module}")

    def remove(self, name: str) -> None:
        """Forget ``name`` (``unregister_policy``)."""
        self._scan()
        self._pending.pop(name, None)
        self._table.pop(name, None)
        self._origins.pop(name, None)

    def origins(self) -> list[Origin]:
        """Every name with its origin, then the rejected entry points; an entry point whose
        factory cannot be imported carries the error as its ``problem``."""
        out = []
        for name in list(self):
            origin = self._origins[name]
            try:
                self[name]
            except ValueError as exc:
                origin = Origin(origin.kind, name, origin.source, origin.where, str(exc))
            out.append(origin)
        return out + list(self._rejected)

    def registered_in_main(self) -> bool:
        """True if a name was registered at run time by the ``__main__`` module."""
        return any(o.where == "module __main__" for o in self._origins.values())


def _version() -> str:
    from gutree import __version__

    return __version__


def _ep_where(ep: metadata.EntryPoint) -> str:
    dist = getattr(ep, "dist", None)
    owner = f"{dist.name} {dist.version}" if dist is not None else "an unknown distribution"
    return f"{owner} ({ep.value})"


def _baseline(cls: Callable[..., ExplorerPolicy]) -> ExplorerFactory:
    """A baseline's factory: it reads the view's truth, so ``info`` and ``needs_config``
    are accepted and ignored (the factory contract)."""

    def factory(info: Any = None, needs_config: Any = None, **options: Any) -> ExplorerPolicy:
        del info, needs_config
        return cls(**options)

    factory.__name__ = factory.__qualname__ = cls.__name__
    return factory


#: Explorer policies by name (read-only; add with :func:`register_explorer_policy` or an
#: entry point of the group ``gutree.explorer_policies``).
EXPLORER_POLICIES: Registry[ExplorerFactory] = Registry(
    "explorer policy",
    {
        "gut-nc": GutNC,
        "qmix-greedy": QmixGreedy,
        "gut-pc": GutPC,
        "gut-fc": GutFC,
        "rush": _baseline(RushExplorers),
        "nearest": _baseline(NearestExplorers),
    },
)
#: Alien policies by name (read-only; add with :func:`register_alien_policy` or an entry
#: point of the group ``gutree.alien_policies``).
ALIEN_POLICIES: Registry[AlienFactory] = Registry(
    "alien policy", {"self": SelfInterestedAliens, "qmix-greedy": QmixGreedyAliens}
)
#: Information models by name (read-only; add with an entry point of the group
#: ``gutree.information_models``).
INFO_MODELS: Registry[InfoFactory] = Registry(
    "info model",
    {
        "complete": CompleteInfo,
        "linear": partial(PaperRegressor, kind="linear"),
        "poly": partial(PaperRegressor, kind="poly"),
        "learned": LearnedRegressor,
    },
)
REGISTRIES: tuple[Registry[Any], ...] = (EXPLORER_POLICIES, ALIEN_POLICIES, INFO_MODELS)


def register_explorer_policy(name: str, factory: ExplorerFactory, *, replace: bool = False) -> None:
    """Add an explorer policy under ``name`` in this process (factory contract: the module
    docstring); an entry point reaches every process."""
    EXPLORER_POLICIES.add(name, factory, replace)


def register_alien_policy(name: str, factory: AlienFactory, *, replace: bool = False) -> None:
    """Add an alien policy under ``name`` in this process; ``factory(**options)`` returns a
    fresh one."""
    ALIEN_POLICIES.add(name, factory, replace)


def unregister_policy(name: str, *, side: str = "explorers") -> None:
    """Remove a registered policy (``side`` = ``"explorers"`` or ``"aliens"``)."""
    tables: dict[str, Registry[Any]] = {"explorers": EXPLORER_POLICIES, "aliens": ALIEN_POLICIES}
    table = tables.get(side)
    if table is None:
        raise ValueError(f"side: must be 'explorers' or 'aliens', got {side!r}")
    if name not in table:
        raise ValueError(f"{side} policy {name!r}: not registered")
    table.remove(name)


def origins() -> list[Origin]:
    """Where every name of the three registries comes from (``gutree policies``)."""
    return [o for r in REGISTRIES for o in r.origins()]


def registered_in_main() -> bool:
    """True if the ``__main__`` module registered a name at run time (worker processes
    then need it: :class:`gutree.experiments.backends.LocalBackend`)."""
    return any(r.registered_in_main() for r in REGISTRIES)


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
