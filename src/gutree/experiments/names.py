"""The registry names the CLI accepts, read from the registries of ``gutree.policies``."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from gutree.errors import ConfigError
from gutree.policies import ALIEN_POLICIES, EXPLORER_POLICIES, INFO_MODELS

_REGISTRIES: dict[str, Mapping[str, object]] = {
    "policy": EXPLORER_POLICIES,
    "alien_policy": ALIEN_POLICIES,
    "info": INFO_MODELS,
}


def allowed(kind: str) -> tuple[str, ...]:
    """Names allowed for ``policy``, ``alien_policy`` or ``info``."""
    return tuple(_REGISTRIES[kind])


def check_names(kind: str, values: Sequence[str], label: str | None = None) -> None:
    """Raise a one-line :class:`ConfigError` naming ``label`` (the flag or config key the
    values came from; default ``kind``) and the allowed names."""
    names = allowed(kind)
    for value in values:
        if value not in names:
            raise ConfigError(f"{label or kind}: must be one of {', '.join(names)}, got {value!r}")
