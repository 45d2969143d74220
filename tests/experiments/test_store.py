"""Durable append, torn-line repair, resume without duplicates, final tables."""

from __future__ import annotations

import csv
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from gutree.errors import ConfigError
from gutree.experiments.grids import sweep_cells
from gutree.experiments.spec import expand_specs
from gutree.experiments.store import TrialStore, load_records, read_log, write_tables
from helpers.fake_trial import fake_trial_record

MANIFEST = {"kind": "test", "root_seed": 3}


def _records(n: int = 6) -> list[dict[str, object]]:
    specs = expand_specs(sweep_cells([20, 25], [25], ["gut-fc"]), n // 2, root_seed=3)
    return [fake_trial_record(s) for s in specs]


def test_append_resume_and_no_duplicates(tmp_path: Path) -> None:
    recs = _records()
    store = TrialStore(tmp_path)
    assert store.open(MANIFEST) == set()
    assert store.append(recs[:4]) == 4
    assert store.append(recs[2:5]) == 1  # two already stored
    again = TrialStore(tmp_path)
    assert len(again.open(MANIFEST)) == 5
    assert again.append(recs) == 1
    assert len(read_log(again.log_path)) == 6


def test_torn_last_line_is_cut(tmp_path: Path) -> None:
    recs = _records()
    store = TrialStore(tmp_path)
    store.open(MANIFEST)
    store.append(recs[:3])
    with open(store.log_path, "ab") as fh:
        fh.write(b'{"cell": "sweep/x", "tri')
    assert len(read_log(store.log_path)) == 3
    again = TrialStore(tmp_path)
    assert len(again.open(MANIFEST)) == 3
    again.append(recs[3:])
    assert [r["trial"] for r in read_log(again.log_path)] == [r["trial"] for r in recs]


def test_resume_with_another_seed_is_refused(tmp_path: Path) -> None:
    TrialStore(tmp_path).open(MANIFEST)
    with pytest.raises(ConfigError, match=r"--out: .* holds a run with seed 3, not 4; .*--force"):
        TrialStore(tmp_path).open({"kind": "test", "root_seed": 4})


@pytest.mark.parametrize(
    ("other", "message"),
    [
        ({"kind": "sweep", "root_seed": 3, "cells": ["a", "b"]}, "a test run, not a sweep run"),
        (
            {"kind": "test", "root_seed": 3, "cells": ["a", "c", "d"]},
            "a run of other cells (2 there, 3 here, 1 in common)",
        ),
        (
            {"kind": "test", "root_seed": 3, "cells": ["a", "b"], "worlds": "other"},
            "a run of another world (the cells' simulator configs differ)",
        ),
    ],
)
def test_another_command_or_grid_is_refused(
    tmp_path: Path, other: dict[str, object], message: str
) -> None:
    TrialStore(tmp_path).open({**MANIFEST, "cells": ["a", "b"], "worlds": "one"})
    with pytest.raises(ConfigError) as info:
        TrialStore(tmp_path).open(other)
    assert str(info.value) == (
        f"--out: {tmp_path} holds {message}; use another --out, or --force to replace it"
    )


def test_same_run_resumes_whatever_the_order_of_cells_and_the_trials(tmp_path: Path) -> None:
    store = TrialStore(tmp_path)
    store.open({**MANIFEST, "cells": ["a", "b"], "trials": 2})
    store.append(_records()[:2])
    again = TrialStore(tmp_path).open({**MANIFEST, "cells": ["b", "a"], "trials": 5})
    assert len(again) == 2


def test_force_replaces_another_run_and_its_outputs(tmp_path: Path) -> None:
    store = TrialStore(tmp_path)
    store.open(MANIFEST)
    store.append(_records()[:2])
    (tmp_path / "tables").mkdir()
    (tmp_path / "tables" / "cells.md").write_text("old")
    (tmp_path / "report.md").write_text("old")
    (tmp_path / "notes.txt").write_text("the user's own")
    fresh = TrialStore(tmp_path)
    assert fresh.open({"kind": "test", "root_seed": 4}, force=True) == set()
    assert not (tmp_path / "tables").exists() and not (tmp_path / "report.md").exists()
    assert (tmp_path / "notes.txt").read_text() == "the user's own"
    assert '"root_seed": 4' in (tmp_path / "run.json").read_text()
    assert TrialStore(tmp_path).open({"kind": "test", "root_seed": 4}) == set()


def test_records_without_a_manifest_are_refused(tmp_path: Path) -> None:
    (tmp_path / "trials.jsonl").write_text("")
    with pytest.raises(ConfigError, match=r"holds trial records \(trials.jsonl\) but no run.json"):
        TrialStore(tmp_path).open(MANIFEST)


def test_final_tables_sorted_and_consistent(tmp_path: Path) -> None:
    recs = _records()
    write_tables(tmp_path, list(reversed(recs)))
    rows = pq.read_table(tmp_path / "trials.parquet").to_pylist()
    assert [(r["cell"], r["trial"]) for r in rows] == sorted((r["cell"], r["trial"]) for r in recs)
    assert rows == load_records(tmp_path)
    assert sorted(rows, key=lambda r: (r["cell"], r["trial"])) == sorted(
        recs,
        key=lambda r: (str(r["cell"]), int(r["trial"])),  # type: ignore[arg-type]
    )
    with open(tmp_path / "trials.csv") as fh:
        table = list(csv.DictReader(fh))
    assert list(table[0])[:11] == [
        "cell",
        "trial",
        "seed",
        "explorers",
        "aliens",
        "policy",
        "alien_policy",
        "info",
        "mountains",
        "won",
        "steps",
    ]
    assert [float(r["explorer_hp_spent"]) for r in table] == [r["explorer_hp_spent"] for r in rows]


def test_the_world_fingerprint_follows_the_simulated_configs() -> None:
    from gutree.domain.explore import ExploreConfig
    from gutree.experiments.sweep import world_fingerprint

    v2 = world_fingerprint([ExploreConfig().to_dict()])
    assert v2 == world_fingerprint([ExploreConfig.explore_v2().to_dict()])
    v1 = world_fingerprint([ExploreConfig.explore_v1().to_dict()])
    assert v1 != v2 and v1 != world_fingerprint([ExploreConfig.explore_v0().to_dict()])
    assert v2 != world_fingerprint([ExploreConfig(step_length=0.1).to_dict()])
