"""``lazy_names``: a package's ``__getattr__`` that imports some public names on first use.

Used where importing a name at once would be costly (the env pulls in PettingZoo) or
would run an import the package's own modules must not wait for (``domain.explore.sim``).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any


def lazy_names(package: str, homes: Mapping[str, str]) -> Callable[[str], Any]:
    """A module ``__getattr__`` for ``package``: ``name`` in ``homes`` is imported from the
    module ``homes[name]``; any other name is an AttributeError, as for a plain module."""

    def __getattr__(name: str) -> Any:
        if name in homes:
            return getattr(importlib.import_module(homes[name]), name)
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    return __getattr__


__all__ = ["lazy_names"]
