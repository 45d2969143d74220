"""The examples run from the public API alone (issue 3, acceptance 5)."""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "pursuit_evasion.py"


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, str(EXAMPLE), *args],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def test_pursuit_evasion_prints_a_decision() -> None:
    proc = _run()
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout
    assert "pursuit-evasion GUT: 5 units, 3 scenes" in out
    assert "GUT decision: " in out
    assert "Level 1 'approach'" in out and "Level 2 'commit'" in out
    assert "equilibrium (mixed)" in out
    assert out.count("scene ") == 3


def test_pursuit_evasion_json_round_trips() -> None:
    from gutree.tree import Decision

    proc = _run("--json")
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)
    assert len(data) == 3
    for d in data:
        assert Decision.from_dict(d).to_dict() == d
        assert [s["level"] for s in d["steps"]] == ["approach", "commit"]


def test_pursuit_evasion_uses_only_the_public_api() -> None:
    tree = ast.parse(EXAMPLE.read_text())
    gutree_imports = [
        node.module
        for node in ast.walk(tree)
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("gutree")
    ]
    assert gutree_imports == ["gutree.tree"]
    assert not any(
        isinstance(node, ast.Import) and any(a.name.startswith("gutree") for a in node.names)
        for node in ast.walk(tree)
    )
