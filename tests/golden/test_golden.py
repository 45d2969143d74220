"""Golden records: whole trials, a trace and 50 env steps per step mode, pinned bit for bit.

A refactor never changes these. A commit that changes a rule or a fitted value on purpose
regenerates ``golden.json`` (``python tests/golden/golden_cases.py``) and says why.
"""

from __future__ import annotations

import json

import golden_cases as gc
import pytest

EXPECTED = json.loads(gc.GOLDEN.read_text())


CASES = [(c, "explore_v0") for c in gc.TRIAL_CASES] + [(c, "explore_v1") for c in gc.V1_CASES]


@pytest.mark.slow
@pytest.mark.parametrize(("case", "world"), CASES, ids=lambda c: "/".join(map(str, c)))
def test_trial_records_are_unchanged(case: tuple[str, str, int, int], world: str) -> None:
    assert gc.trial_record(case, world) == EXPECTED["trials"][gc.trial_key(case, world)]


def test_trace_is_unchanged() -> None:
    assert gc.trace_record() == EXPECTED["trace"]


@pytest.mark.parametrize(("key", "step_mode"), gc.ENV_CASES.items())
def test_env_rollout_is_unchanged(key: str, step_mode: str) -> None:
    got = json.loads(json.dumps(gc.env_record(step_mode)))
    assert got == EXPECTED[key]
