"""Seeds from one root seed; the paper's cells; sweep grids."""

from __future__ import annotations

import pytest

from gutree.errors import ConfigError
from gutree.experiments.grids import (
    information_cells,
    interaction_cells,
    mountain_cells,
    paper_cells,
    sweep_cells,
)
from gutree.experiments.seeds import trial_rng, trial_seed
from gutree.experiments.spec import Cell, expand_specs


def test_seed_depends_only_on_root_cell_and_trial() -> None:
    cells = paper_cells()
    forward = expand_specs(cells, 3, root_seed=7)
    backward = expand_specs(list(reversed(cells)), 3, root_seed=7)
    assert {s.key: s.seed for s in forward} == {s.key: s.seed for s in backward}
    # A cell's seeds do not change when other cells join or leave the grid.
    alone = expand_specs(cells[5:6], 3, root_seed=7)
    assert [s.seed for s in alone] == [s.seed for s in forward if s.cell == cells[5].cell_id]


def test_seeds_differ_across_trials_cells_and_roots() -> None:
    seeds = [s.seed for s in expand_specs(paper_cells(), 20, root_seed=1)]
    assert len(set(seeds)) == len(seeds)
    assert all(0 <= s < 2**63 for s in seeds)
    assert trial_seed(1, "a", 0) != trial_seed(2, "a", 0)
    assert trial_rng(seeds[0]).random() == trial_rng(seeds[0]).random()


@pytest.mark.parametrize("bad", [-1, 2**63, 1.5, True])
def test_root_seed_out_of_range(bad: object) -> None:
    with pytest.raises(ConfigError, match="seed"):
        trial_seed(bad, "a", 0)  # type: ignore[arg-type]


def test_paper_cells() -> None:
    inter = interaction_cells()
    assert len(inter) == 18  # the paper's 12, and the two baselines at each ratio
    assert {(c.explorers, c.aliens) for c in inter} == {(20, 30), (25, 25), (30, 20)}
    assert {c.policy for c in inter} == {
        "gut-nc", "qmix-greedy", "gut-pc", "gut-fc", "rush", "nearest"
    }  # fmt: skip
    assert all(
        c.info == "complete" and c.mountains == 0 and c.alien_policy == "self" for c in inter
    )
    info = information_cells()
    assert len(info) == 20 and {c.policy for c in info} == {"gut-fc"}
    assert {c.info for c in info} == {"complete", "linear", "poly", "learned"}
    assert len(information_cells(include_learned=False)) == 15
    mount = mountain_cells()
    assert all(
        (c.explorers, c.aliens, c.mountains, c.alien_policy) == (25, 25, 2, "qmix-greedy")
        for c in mount
    )
    ids = [c.cell_id for c in paper_cells()]
    assert len(ids) == len(set(ids)) == 42  # 36 of the paper, 6 of the baselines


def test_sweep_cells_cross_product_and_errors() -> None:
    cells = sweep_cells([15, 20, 25], [30], ["gut-fc", "gut-nc", "qmix-greedy"])
    assert len(cells) == 9
    assert {(c.explorers, c.policy) for c in cells} == {
        (e, p) for e in (15, 20, 25) for p in ("gut-fc", "gut-nc", "qmix-greedy")
    }
    with pytest.raises(ConfigError, match="explorers"):
        sweep_cells([20, 20], [30], ["gut-fc"])
    with pytest.raises(ConfigError, match="policies"):
        sweep_cells([20], [30], [])
    with pytest.raises(ConfigError, match=r"explorers: must be an integer in \[1, 5000\], got 0"):
        Cell("sweep", 0, 30, "gut-fc", "self", "complete")
    with pytest.raises(ConfigError, match="trials"):
        expand_specs(cells, 0, 1)


def test_numpy_integer_root_seeds_are_accepted_and_bools_are_not() -> None:
    import numpy as np

    from gutree.errors import ConfigError
    from gutree.experiments.seeds import check_root_seed, trial_seed

    assert check_root_seed(np.int64(5)) == 5 and type(check_root_seed(np.int64(5))) is int
    assert trial_seed(np.int64(5), "c", 0) == trial_seed(5, "c", 0)  # type: ignore[arg-type]
    for bad in (True, np.bool_(True), 5.0, "5"):
        with pytest.raises(ConfigError, match="seed: must be an integer"):
            check_root_seed(bad)  # type: ignore[arg-type]
