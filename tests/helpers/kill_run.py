"""Subprocess body of the SIGKILL test: a sweep with the fake trial function (via env)."""

from __future__ import annotations

import sys
from pathlib import Path

from gutree.experiments.backends import LocalBackend
from gutree.experiments.grids import sweep_cells
from gutree.experiments.runner import run_specs
from gutree.experiments.spec import expand_specs

CELLS = sweep_cells([20, 25], [25], ["gut-fc", "gut-nc"])
TRIALS = 12
SEED = 5


def main(out: str, workers: int) -> None:
    specs = expand_specs(CELLS, TRIALS, SEED)
    run_specs(
        specs,
        Path(out),
        LocalBackend(workers=workers, chunk_size=1),
        {"root_seed": SEED},
        progress=False,
    )


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
