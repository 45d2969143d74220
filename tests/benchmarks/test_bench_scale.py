"""``benchmarks/bench_scale.py --quick`` runs with or without MAgent2 and writes its table.

No speed is asserted (speed is never measured by a test): the columns, positive
measurements, the arithmetic linking them, and MAgent2's exact team sizes.
"""

from __future__ import annotations

import csv
import importlib.util
import math
import os
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

from gutree.domain.explore import ExploreConfig
from gutree.domain.explore.registry import REGISTRY

SCRIPT = Path(__file__).resolve().parents[2] / "benchmarks" / "bench_scale.py"
COLUMNS = [
    "engine", "agents_per_side", "agents_total", "map_width", "map_height", "ticks_window",
    "rounds", "world_steps_per_s", "ns_per_agent_tick", "speed_ratio", "trial_finished",
    "trial_ticks", "trial_seconds", "trial_steps_per_s", "build_seconds", "peak_rss_mb",
    "base_rss_mb", "rss_delta_mb", "py_peak_mb", "world", "date", "machine",
]  # fmt: skip
POSITIVE = ("world_steps_per_s", "ns_per_agent_tick", "peak_rss_mb", "base_rss_mb",
            "py_peak_mb", "map_width", "map_height")  # fmt: skip


def _bench() -> ModuleType:
    spec = importlib.util.spec_from_file_location("bench_scale", SCRIPT)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _run(out: Path, *args: str, env: dict[str, str] | None = None) -> tuple[str, list[dict]]:
    proc = subprocess.run([sys.executable, str(SCRIPT), "--quick", "--out", str(out), *args],
                          capture_output=True, text=True, timeout=600, check=False,
                          env=env)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    with (out / "scale.csv").open(newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        assert reader.fieldnames == COLUMNS
        rows = list(reader)
    assert (out / "scale.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return proc.stdout, rows


def _check_row(row: dict[str, str]) -> None:
    n = int(row["agents_per_side"])
    assert int(row["agents_total"]) == 2 * n and int(row["ticks_window"]) == 20
    for key in POSITIVE:
        assert float(row[key]) > 0, (row["engine"], n, key)
    expected = 1e9 / (float(row["world_steps_per_s"]) * 2 * n)
    assert math.isclose(float(row["ns_per_agent_tick"]), expected, rel_tol=1e-4)
    assert row["date"] and row["machine"]


@pytest.mark.slow
def test_quick_mode_measures_every_engine_it_can(tmp_path: Path) -> None:
    stdout, rows = _run(tmp_path)
    has_magent = importlib.util.find_spec("magent2") is not None
    engines = ["gutree-raw", "gutree-gut-fc"] + (["magent2"] if has_magent else [])
    assert [(r["engine"], int(r["agents_per_side"])) for r in rows] == [
        (e, n) for n in (25, 100) for e in engines
    ]
    for row in rows:
        _check_row(row)
        assert row["world"] == ("" if row["engine"] == "magent2" else REGISTRY.default_world)
    if not has_magent:
        assert "MAgent2 is not available" in stdout
        return
    magent = {r["agents_per_side"]: float(r["world_steps_per_s"]) for r in rows
              if r["engine"] == "magent2"}  # fmt: skip
    for row in rows:
        if row["engine"] != "magent2":
            ratio = float(row["world_steps_per_s"]) / magent[row["agents_per_side"]]
            assert math.isclose(float(row["speed_ratio"]), ratio, rel_tol=1e-4)
    assert magent.keys() == {"25", "100"}


@pytest.mark.slow
def test_without_magent2_it_says_so_and_measures_gutree(tmp_path: Path) -> None:
    fake = tmp_path / "fake" / "magent2"
    fake.mkdir(parents=True)
    (fake / "__init__.py").write_text("raise ImportError('hidden for the test')\n")
    path = os.pathsep.join(filter(None, [str(fake.parent), os.environ.get("PYTHONPATH")]))
    env = {**os.environ, "PYTHONPATH": path}
    stdout, rows = _run(tmp_path / "out", "--sizes", "25", "--trial-seconds", "0",
                        "--world", "explore_v0", env=env)  # fmt: skip
    assert "MAgent2 is not available (ImportError: hidden for the test)" in stdout
    assert [r["engine"] for r in rows] == ["gutree-raw", "gutree-gut-fc"]
    v0 = ExploreConfig.explore_v0()
    for row in rows:
        _check_row(row)
        assert row["speed_ratio"] == "" and row["trial_steps_per_s"] == ""
        assert row["world"] == "explore_v0"
        assert (float(row["map_width"]), float(row["map_height"])) == (v0.map_width,
                                                                       v0.map_height)  # fmt: skip


@pytest.mark.parametrize("n", [1, 25, 100, 250, 1000, 5000])
def test_magent2_gets_exactly_n_a_side_at_the_25v25_density(n: int) -> None:
    bench = _bench()
    size = bench.magent_map_size(n)
    assert abs(size - max(12.0, 28 * math.sqrt(n / 25))) <= 0.5
    left, right = bench.magent_positions(n, size)
    for block in (left, right):
        assert len(block) == n and len({(x, y) for x, y, _ in block}) == n
        assert all(0 < x < size - 1 and 0 < y < size - 1 and x % 2 == block[0][0] % 2
                   for x, y, _ in block)  # fmt: skip
    centre = size // 2
    assert max(x for x, _, _ in left) < centre - 3 and min(x for x, _, _ in right) >= centre + 3


def test_magent2_blocks_match_battle_generate_map_at_28() -> None:
    """25 a side on 28: the same cells as battle's own generate_map (its formula)."""
    bench = _bench()
    side = int(math.sqrt(28 * 28 * 0.04)) * 2
    want_left = [[x, y, 0] for x in range(14 - 3 - side, 14 - 3, 2)
                 for y in range((28 - side) // 2, (28 - side) // 2 + side, 2)]  # fmt: skip
    want_right = [[x, y, 0] for x in range(14 + 3, 14 + 3 + side, 2)
                  for y in range((28 - side) // 2, (28 - side) // 2 + side, 2)]  # fmt: skip
    assert bench.magent_positions(25, 28) == (want_left, want_right)
