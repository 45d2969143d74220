"""Golden records: whole trials, a trace and 50 env steps, pinned bit for bit.

A refactor never changes these. A commit that changes a rule or a fitted value on purpose
regenerates ``golden.json`` (``python tests/golden/golden_cases.py``) and says why.
"""

from __future__ import annotations

import json

import golden_cases as gc
import pytest

EXPECTED = json.loads(gc.GOLDEN.read_text())


@pytest.mark.slow
@pytest.mark.parametrize("case", gc.TRIAL_CASES, ids=lambda c: "/".join(map(str, c)))
def test_trial_records_are_unchanged(case: tuple[str, str, int, int]) -> None:
    pol, alien, mountains, seed = case
    key = f"{pol}/{alien}/m{mountains}/s{seed}"
    result = gc.run_trial(
        gc._config(mountains), gc._explorer(pol), gc.make_alien_policy(alien), seed
    )
    assert result.to_record() == EXPECTED["trials"][key]


def test_trace_is_unchanged() -> None:
    assert gc.trace_record() == EXPECTED["trace"]


def test_env_rollout_is_unchanged() -> None:
    got = json.loads(json.dumps(gc.env_record()))
    assert got == EXPECTED["env"]
