"""What is made from a registry at run time: the config's fields and the kernels' vectors.

:func:`config_fields` makes the frozen dataclass of every parameter (the base of
``ExploreConfig``), :func:`vector_type` the ``NamedTuple`` that names the slots of a
kernel vector. ``fields.py`` calls them on :data:`~.registry.REGISTRY`; ``fields.pyi``
(written by ``python -m gutree.domain.explore.registry.generate``) spells the result out
for the type checker.
"""

# jit-folded: compiled code folds these values in (gutree._jit keys its cache on this file)
from __future__ import annotations

import collections
import dataclasses
from typing import Any


class _FromWorld:
    """The default of every parameter field: "the value of the config's world"."""

    def __repr__(self) -> str:
        return "<the world's value>"


#: Filled in by ``ExploreConfig.__post_init__`` from the config's world.
FROM_WORLD: Any = _FromWorld()


def config_fields(names: tuple[tuple[str, type], ...], default_world: str, module: str) -> type:
    """A frozen dataclass with the field ``world`` (default ``default_world``) and one field
    per ``(name, kind)``, each defaulting to :data:`FROM_WORLD`."""
    spec: list[tuple[str, type, Any]] = [("world", str, dataclasses.field(default=default_world))]
    spec += [(name, kind, dataclasses.field(default=FROM_WORLD)) for name, kind in names]
    cls = dataclasses.make_dataclass("ConfigFields", spec, frozen=True)
    cls.__module__ = module
    return cls


def vector_type(name: str, slots: tuple[str, ...], module: str) -> type:
    """A ``NamedTuple`` type whose fields name the slots of a kernel vector, in order."""
    cls = collections.namedtuple(name, slots)  # type: ignore[misc]
    cls.__module__ = module
    return cls


__all__ = ["FROM_WORLD", "config_fields", "vector_type"]
