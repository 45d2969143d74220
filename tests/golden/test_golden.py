"""Golden records: whole trials, a trace per world and an env rollout per world and step
mode, pinned bit for bit.

A refactor never changes these. A commit that changes a rule or a fitted value on purpose
regenerates them (``make golden``: ``tests/helpers/golden.py``) and says why. Each case is
its own test, so one can be run alone (``pytest tests/golden -k explore_v1``).
"""

from __future__ import annotations

import json

import pytest

import helpers.golden as gc

EXPECTED = json.loads(gc.GOLDEN.read_text())
ROLLOUTS = json.loads(gc.ENV_GOLDEN.read_text())


@pytest.mark.slow
@pytest.mark.parametrize(("case", "world"), gc.CASES, ids=lambda c: "/".join(map(str, c)))
def test_trial_records_are_unchanged(case: gc.Case, world: str) -> None:
    assert gc.trial_record(case, world) == EXPECTED["trials"][gc.trial_key(case, world)]


@pytest.mark.parametrize("world", sorted(gc.TRACE_CASES))
def test_trace_is_unchanged(world: str) -> None:
    assert gc.trace_record(world) == EXPECTED[gc.trace_key(world)]


@pytest.mark.parametrize("key", sorted(gc.ENV_CASES))
def test_env_rollout_is_unchanged(key: str) -> None:
    got, want = gc.env_rollout(key), ROLLOUTS[key]
    first = next((k for k, (a, b) in enumerate(zip(got, want, strict=False)) if a != b), None)
    assert first is None, f"{key}: the rollout differs from step {first} on"
    assert len(got) == len(want)


def test_every_case_has_its_record() -> None:
    keys = {gc.trial_key(c, w) for c, w in gc.CASES}
    assert keys == set(EXPECTED["trials"])
    assert {gc.trace_key(w) for w in gc.TRACE_CASES} | {"trials"} == set(EXPECTED)
    assert set(ROLLOUTS) == set(gc.ENV_CASES)
