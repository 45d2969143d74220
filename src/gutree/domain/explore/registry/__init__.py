"""The parameter registry and the world declarations of the Explore domain.

- :mod:`.parameter`: :class:`Parameter`, one record per parameter (type, default, bounds,
  unit, source, the kernel vectors that hold it, its calibration box);
- :mod:`.parameters`: the records (:data:`PARAMETERS`), the one place a parameter is
  written;
- :mod:`.world` and :mod:`.worlds`: :class:`World`, and explore_v0 / explore_v1 declared
  over the records;
- :mod:`.registry`: :class:`Registry` (the two checked against each other) and
  :data:`REGISTRY`;
- :mod:`.fields` (made from it at import): ``ExploreConfig``'s fields and the kernels'
  vectors; :mod:`.tables`: the docs tables and the type stub made from it;
  :mod:`.generate`: the command that rewrites those files.

``docs/extending.md`` shows how to add a parameter and a world.
"""

from __future__ import annotations

from gutree.domain.explore.registry.parameter import Box, Parameter, Ref
from gutree.domain.explore.registry.registry import REGISTRY, Registry
from gutree.domain.explore.registry.world import Change, Free, World

__all__ = ["REGISTRY", "Box", "Change", "Free", "Parameter", "Ref", "Registry", "World"]
