"""``python -m gutree.warmup`` compiles the kernels a trial needs."""

from __future__ import annotations

from gutree.domain.explore.gut import features_kernel
from gutree.domain.explore.sim import loop
from gutree.domain.explore.sim.rules import units
from gutree.games import small
from gutree.warmup import warm_up


def test_warm_up_compiles_the_trial_kernels() -> None:
    assert warm_up() >= 0.0
    for dispatcher in (
        loop.run_ticks,
        features_kernel.features_kernel,
        units.formation_units,
        small.solve_small_batch,
        small.solve_small,
    ):
        assert dispatcher.signatures, f"{dispatcher.__name__} was not compiled"
