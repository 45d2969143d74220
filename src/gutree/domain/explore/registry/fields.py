"""Made from the registry: ``ExploreConfig``'s fields and the kernels' vectors' names.

- :class:`ConfigFields`: the frozen dataclass of the field ``world`` and every parameter
  (``ExploreConfig`` adds the methods and the checks);
- :class:`Params` / :data:`INDEX`: the slots of the tick loop's vector, a kernel reads
  ``p[I.step_length]`` with ``I = INDEX`` (numba folds the index into a constant);
- :class:`EnvParams` / :data:`Q`: the same for the env's kernels (``q[Q.map_width]``).

Nothing here is written by hand: adding a parameter to the registry adds its field and,
when a kernel reads it, its slot. ``fields.pyi`` spells these out for the type checker;
``python -m gutree.domain.explore.registry.generate`` rewrites it (a test fails when it
is stale). Compiled code folds these indices in: ``gutree._jit`` keys its cache on this
module's sources and the registry's (jit-folded).
"""

from __future__ import annotations

from gutree.domain.explore.registry.build import config_fields, vector_type
from gutree.domain.explore.registry.registry import REGISTRY

ConfigFields = config_fields(
    tuple((p.name, p.kind) for p in REGISTRY.parameters), REGISTRY.default_world, __name__
)
Params = vector_type("Params", REGISTRY.slots("sim"), __name__)
INDEX = Params(*range(len(Params._fields)))
EnvParams = vector_type("EnvParams", REGISTRY.slots("env"), __name__)
Q = EnvParams(*range(len(EnvParams._fields)))

__all__ = ["INDEX", "ConfigFields", "EnvParams", "Params", "Q"]
