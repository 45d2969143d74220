"""Whose HP_uc each policy's regressor reads (incomplete information): GUT (NC) talks to
nobody, so only its own hits; the communicating policies pool their members' hits."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pytest

from gutree.domain.explore import ExplorerView
from gutree.policies import make_explorer_policy
from gutree.policies.info import AlienEstimates, PaperRegressor
from gutree.policies.learned import team_hp_uc


@dataclass
class Recording(PaperRegressor):
    """The paper's linear regressor, keeping every ``hp_uc`` it is asked about."""

    seen: list[np.ndarray] = field(default_factory=list)

    def estimate(
        self, view: ExplorerView, hp_uc: np.ndarray, rng: np.random.Generator
    ) -> AlienEstimates:
        self.seen.append(np.array(hp_uc))
        return super().estimate(view, hp_uc, rng)


# explorers 0, 1, 2 observe one another; explorer 0 perceives alien 0, explorer 2 alien 1;
# only the neighbours were hit, by alien 0 (explorer 1) and alien 1 (explorer 2)
POS = [[50, 80], [56, 80], [62, 80]]
ALIENS = [[36, 80], [76, 80]]
HP_UC = [[0.0, 0.0], [0.4, 0.0], [0.0, 0.2]]


def _seen(make_view, name: str) -> tuple[ExplorerView, np.ndarray]:
    view = make_view(POS, ALIENS, hp_uc=HP_UC)
    assert view.observation[0, 1] and view.observation[0, 2] and view.observation[1, 2]
    assert view.perceived.tolist() == [[True, False], [False, False], [False, True]]
    info = Recording()
    make_explorer_policy(name, info).decide(view, np.random.default_rng(0))
    assert len(info.seen) == 1
    return view, info.seen[0]


def test_gut_nc_reads_only_its_own_hits(make_view) -> None:
    _, seen = _seen(make_view, "gut-nc")
    # deciders 0 and 2 (they perceive an alien); each row its own HP_uc, not its neighbours'
    assert seen.tolist() == [HP_UC[0], HP_UC[2]]


@pytest.mark.parametrize("name", ["gut-pc", "gut-fc", "qmix-greedy"])
def test_communicating_policies_pool_their_members_hits(make_view, name: str) -> None:
    view, seen = _seen(make_view, name)
    team = team_hp_uc(np.asarray(HP_UC), np.ones((1, 3), dtype=bool))[0]
    assert team.tolist() == [0.4, 0.2]  # the mean of the nonzero hits per alien
    assert seen.shape[1] == view.n_aliens and np.all(seen == team)  # all know one another
