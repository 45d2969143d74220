"""The registry names the CLI accepts: from ``gutree.policies`` when it is importable,
otherwise the paper's names (the trial then reports what is missing)."""

from __future__ import annotations

import importlib
from collections.abc import Sequence

from gutree.errors import ConfigError

EXPLORER_POLICIES: tuple[str, ...] = ("gut-nc", "qmix-greedy", "gut-pc", "gut-fc")
ALIEN_POLICIES: tuple[str, ...] = ("self", "qmix-greedy")
INFO_MODELS: tuple[str, ...] = ("complete", "linear", "poly", "learned")

_REGISTRY_ATTRS = {
    "policy": ("EXPLORER_POLICIES", EXPLORER_POLICIES),
    "alien_policy": ("ALIEN_POLICIES", ALIEN_POLICIES),
    "info": ("INFO_MODELS", INFO_MODELS),
}


def allowed(kind: str) -> tuple[str, ...]:
    """Names allowed for ``policy``, ``alien_policy`` or ``info``."""
    attr, default = _REGISTRY_ATTRS[kind]
    try:
        module = importlib.import_module("gutree.policies")
    except ImportError:
        return default
    registry = getattr(module, attr, None)
    if registry is None:
        return default
    return tuple(registry)


def check_names(kind: str, values: Sequence[str]) -> None:
    """Raise a one-line :class:`ConfigError` naming ``kind`` and the allowed names."""
    names = allowed(kind)
    for value in values:
        if value not in names:
            raise ConfigError(f"{kind}: must be one of {', '.join(names)}, got {value!r}")
