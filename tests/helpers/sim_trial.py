"""A test fixture: the real Explore simulator with its own default policies.

``sim_default_trial_record`` ignores the spec's policy names (it always plays the
simulator's ``NearestExplorers`` against ``SelfInterestedAliens``): it exercises the record
pipeline with real ``TrialResult`` metrics. It is not a paper policy and is used by tests
only; the paper's policies come from ``gutree.policies`` through ``run_trial_record``.
"""

from __future__ import annotations

from typing import Any

from gutree.domain.explore import ExploreConfig, NearestExplorers, SelfInterestedAliens, run_trial
from gutree.experiments.seeds import trial_rng
from gutree.experiments.spec import TrialSpec
from gutree.experiments.trial import make_record


def sim_default_trial_record(spec: TrialSpec) -> dict[str, Any]:
    """One real trial with the simulator's default policies."""
    values: dict[str, Any] = dict(spec.overrides)
    values.update(n_explorers=spec.explorers, n_aliens=spec.aliens, n_mountains=spec.mountains)
    config = ExploreConfig.from_dict(values)
    result = run_trial(config, NearestExplorers(), SelfInterestedAliens(), trial_rng(spec.seed))
    return make_record(spec, result.to_record())
