"""Old import paths of the Explore domain, kept for one release (0.2; removed in 0.3).

Each old flat module (``gutree.domain.explore.policy``, ``.state``, ``.summary``, ...) is a
three-line shim that calls :func:`moved`: the shim warns once (``DeprecationWarning``)
and re-exports the public names of the modules that now hold them. New code imports the
new paths (``docs/architecture.md`` lists them).
"""

from __future__ import annotations

import importlib
import sys
import warnings


def moved(old: str, *new: str) -> None:
    """Fill module ``old`` with the public names of the modules ``new`` and warn."""
    target = sys.modules[old].__dict__
    names: list[str] = []
    for path in new:
        module = importlib.import_module(path)
        public = getattr(module, "__all__", None) or [
            n for n in vars(module) if not n.startswith("_")
        ]
        for name in public:
            target.setdefault(name, getattr(module, name))
            names.append(name)
    target["__all__"] = names
    warnings.warn(
        f"{old} moved to {', '.join(new)}; the old path goes in gutree 0.3",
        DeprecationWarning,
        stacklevel=3,
    )
