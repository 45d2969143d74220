"""``python -m gutree.warmup`` compiles the kernels a trial needs."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from gutree import warmup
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
    assert warmup.cached()  # what warm_up compiled is in the cache


def test_the_warm_up_plays_every_policy_and_information_model_of_the_paper() -> None:
    from gutree.experiments.grids import paper_cells

    cells = paper_cells()
    assert {(c.policy, c.info) for c in cells} <= set(warmup.EXPLORERS)
    assert {c.alien_policy for c in cells} <= set(warmup.ALIENS)


#: In a fresh interpreter: every gutree kernel signature after the parallel groups, and
#: the ones the in-process warm-up adds to them (none if the groups cover make run).
_COVERAGE = """
import json, sys
import numba
from gutree import warmup

def signatures():
    out = set()
    for name, module in list(sys.modules.items()):
        if not name.startswith("gutree"):
            continue
        for attr, value in vars(module).items():
            if isinstance(value, numba.core.registry.CPUDispatcher):
                out |= {f"{name}.{attr}{sig}" for sig in value.signatures}
    return out

for chain in warmup.CHAINS:
    warmup.run_chain(chain)
before = signatures()
warmup.warm_up()
print(json.dumps(sorted(signatures() - before)))
"""


@pytest.mark.slow
def test_the_parallel_groups_compile_everything_the_trials_of_make_run_need() -> None:
    done = subprocess.run([sys.executable, "-c", _COVERAGE], capture_output=True, text=True,
                          check=True)  # fmt: skip
    missing = json.loads(done.stdout.splitlines()[-1])
    assert missing == [], f"compiled only by the in-process warm-up: {missing}"


def test_a_bad_argument_is_one_error_line(capsys: pytest.CaptureFixture[str]) -> None:
    assert warmup.main(["--chain", "nope"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert err[0].startswith("error: usage: python -m gutree.warmup [--chain {simulator,")
