"""The flat module paths of gutree 0.1 still import (one release), warn, and hand out the
objects of the new layout."""

from __future__ import annotations

import importlib
import subprocess
import sys

import pytest

from gutree.domain.explore import baselines, codes, contract
from gutree.domain.explore.gut import landscape, summary
from gutree.domain.explore.sim import trace
from gutree.domain.explore.sim.rules import formations

OLD = {
    "policy": {"NearestExplorers": baselines, "ExplorerView": contract, "ATTACK": codes},
    "state": {"ATTACK": codes},
    "summary": {"KnowledgeSummary": summary},
    "landscape": {"write_landscape": landscape},
    "formations": {"assign_groups": formations},
    "trace": {"Trace": trace},
    "decision": {},
    "features": {},
    "mountains": {},
    "env_spaces": {},
    "calibrate": {},
}


@pytest.mark.parametrize("old", sorted(OLD))
def test_old_path_warns_and_reexports(old: str) -> None:
    name = f"gutree.domain.explore.{old}"
    sys.modules.pop(name, None)
    with pytest.warns(DeprecationWarning, match=f"^{name} moved to gutree"):
        module = importlib.import_module(name)
    assert module.__all__
    for attr, home in OLD[old].items():
        assert getattr(module, attr) is getattr(home, attr)


def test_the_old_calibration_command_still_runs() -> None:
    # python -m gutree.domain.explore.calibrate reaches the calibration's entry point
    out = subprocess.run(
        [sys.executable, "-W", "ignore", "-c",
         "import gutree.domain.explore.calibrate as c, gutree.experiments.calibrate as n; "
         "print(c.main is n.main)"],
        capture_output=True, text=True, timeout=120, check=True,
    )  # fmt: skip
    assert out.stdout.strip() == "True"
