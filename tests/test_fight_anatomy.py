"""examples/fight_anatomy.py: every HP point and every death is filed once, and the same
seed gives the same anatomy."""

from __future__ import annotations

import importlib.util
import math
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

from gutree.domain.explore import ExploreConfig

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "fight_anatomy.py"


def _module() -> ModuleType:
    spec = importlib.util.spec_from_file_location("fight_anatomy", EXAMPLE)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # dataclasses resolve their module by name
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("policy", ["gut-fc", "qmix-greedy"])
def test_hp_and_deaths_are_filed_once(policy: str) -> None:
    mod = _module()
    cfg = ExploreConfig(n_explorers=8, n_aliens=8)
    a = mod.run_anatomy(cfg, policy, trials=2, seed=5)
    assert a.trials == 2 and a.explorers_lost > 0
    assert math.isclose(sum(a.hp_lost.values()), a.explorer_hp_spent, rel_tol=1e-9)
    assert sum(a.deaths.values()) == a.explorers_lost
    assert a.fight_ticks > 0 and 0 < a.hitting <= a.engaged
    assert mod.run_anatomy(cfg, policy, trials=2, seed=5) == a  # same seed, same anatomy


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--explorers", "0"], "--explorers: must be an integer in [1, 5000], got 0"),
        (["--aliens", "5001"], "--aliens: must be an integer in [1, 5000], got 5001"),
        (["--seed", "-1"], "--seed: must be an integer in [0, "),
        (["--trials", "0"], "--trials: must be >= 1, got 0"),
        (["--policy", "bogus"], "argument --policy: invalid choice: 'bogus'"),
    ],
)
def test_bad_input_is_a_clear_error_naming_the_flag(args: list[str], message: str) -> None:
    proc = subprocess.run(
        [sys.executable, str(EXAMPLE), *args],
        capture_output=True, text=True, timeout=120, check=False,
    )  # fmt: skip
    assert proc.returncode == 2
    assert message in proc.stderr and "Traceback" not in proc.stderr
