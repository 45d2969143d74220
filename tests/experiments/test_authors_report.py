"""The report's table against the authors' records and the attack-share figure, on
hand-made records with z worked out by hand."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any

import pytest

from gutree.experiments.analysis import write_authors
from gutree.experiments.authors import authors_table, compare, reference_cell_records
from gutree.experiments.calibration.reference import ReferenceTrial
from gutree.experiments.figures import attack_share_figure, attack_share_groups, authors_label
from gutree.experiments.summary import group_by_cell
from gutree.experiments.tables import NOT_RUN

PNG = b"\x89PNG\r\n\x1a\n"


def record(
    trial: int, policy: str = "gut-fc", experiment: str = "interaction", **values: Any
) -> dict[str, Any]:
    """One of our records at 25v25 (complete, no mountains, self aliens) unless overridden."""
    base: dict[str, Any] = {
        "explorers": 25, "aliens": 25, "alien_policy": "self", "info": "complete",
        "mountains": 0, "trial": trial, "policy": policy, "world": "explore_v0",
        "won": True, "explorers_lost": 10, "aliens_killed": 12,
        "explorer_energy_spent": 1000.0, "explorer_hp_spent": 500.0,
        "attack_orders": 9, "defend_orders": 1,
    }  # fmt: skip
    base.update(values)
    e, a = base["explorers"], base["aliens"]
    base["cell"] = (
        f"{experiment}/{e}v{a}/{policy}/{base['alien_policy']}/{base['info']}/m{base['mountains']}"
    )
    return base


def authors_trial(policy: str, trial: int, **values: Any) -> ReferenceTrial:
    fields: dict[str, Any] = {
        "policy": policy, "alien_policy": "self", "info": "complete", "mountains": 0,
        "explorers": 25, "aliens": 25, "trial": trial, "won": True, "explorers_lost": 13,
        "aliens_killed": 11, "explorer_energy_spent": 1100.0, "explorer_hp_spent": 500.0,
        "attack_orders": 1, "defend_orders": 0,
    }  # fmt: skip
    fields.update(values)
    return ReferenceTrial(**fields)


#: Four authors' trials a policy, all alike: every SD is 0, so every SE is floor / 2.
REFERENCE = tuple(
    authors_trial(p, t) for p in ("gut-fc", "qmix-greedy", "gut-nc") for t in range(1, 5)
)

#: Our GUT (FC) at 25v25: won 1, 1, 0, 0; aliens killed 10, 14, 10, 14; the last trial
#: gave no order (no attack share); plus records outside the reference cell.
OURS = [
    record(1, aliens_killed=10),
    record(2, aliens_killed=14),
    record(3, won=False, aliens_killed=10),
    record(4, won=False, aliens_killed=14, attack_orders=0, defend_orders=0),
    record(1, experiment="information", won=False),
    record(1, explorers=20, aliens=30, won=False),
    record(1, mountains=2, won=False),
]

#: z by hand, (ours - authors') / sqrt(se_ours^2 + se_authors^2), se = max(sd, floor) / sqrt(n):
EXPECTED_Z = {
    # ours 0.5, sd sqrt(4 * 0.25 / 3) = sqrt(1/3), se sqrt(1/3) / 2; authors 1, se 0.2 / 2
    "win rate": (0.5 - 1.0) / math.sqrt(1 / 12 + 0.1**2),
    # 10 vs 13, both sd 0 < floor 1: se 0.5 each
    "explorers lost": (10 - 13) / math.sqrt(0.5**2 + 0.5**2),
    # ours 12, sd sqrt(16 / 3), se sqrt(16 / 3) / 2 = sqrt(4 / 3); authors 11, se 0.5
    "aliens killed": (12 - 11) / math.sqrt(4 / 3 + 0.5**2),
    # 1000 vs 1100, both sd 0 < floor 50: se 25 each
    "explorer energy spent": (1000 - 1100) / math.sqrt(25**2 + 25**2),
    "explorer HP spent": 0.0,
    # ours 0.9 over 3 trials (se 0.1 / sqrt(3)), authors 1.0 over 4 (se 0.1 / 2)
    "attack share": (0.9 - 1.0) / math.sqrt(0.01 / 3 + 0.05**2),
}
EXPECTED_WITHIN = {
    "win rate": "yes", "explorers lost": "no", "aliens killed": "yes",
    "explorer energy spent": "no", "explorer HP spent": "yes", "attack share": "yes",
}  # fmt: skip


def test_only_the_interaction_cell_25v25_is_ours() -> None:
    chosen = reference_cell_records(OURS, "gut-fc")
    assert [r["trial"] for r in chosen] == [1, 2, 3, 4]
    assert all(r["cell"].startswith("interaction/25v25/") for r in chosen)


def test_decision_models_are_never_pooled() -> None:
    other = record(5, won=False, decision_model="authors-code")
    assert reference_cell_records([*OURS, other], "gut-fc") == reference_cell_records(
        OURS, "gut-fc"
    )
    assert reference_cell_records([*OURS, other], "gut-fc", "authors-code") == [other]


def test_the_table_on_hand_made_records() -> None:
    table = authors_table(compare(OURS, REFERENCE))
    fc = {row[1]: row for row in table.rows if row[0] == "GUT (FC)"}
    assert list(fc) == list(EXPECTED_Z)
    for stat, z in EXPECTED_Z.items():
        row = dict(zip(table.header, fc[stat], strict=True))
        assert row["z"] == pytest.approx(z, abs=1e-12), stat
        assert row["within 2 SE"] == EXPECTED_WITHIN[stat], stat
        assert row["authors' n"] == 4
    assert dict(zip(table.header, fc["attack share"], strict=True))["ours n"] == 3
    assert fc["win rate"][2:5] == (0.5, pytest.approx(math.sqrt(1 / 3) / 2), 4)


def test_policies_not_run_say_not_run_and_the_count_line() -> None:
    comparison = compare(OURS, REFERENCE)
    table = authors_table(comparison)
    others = [row for row in table.rows if row[0] != "GUT (FC)"]
    assert len(table.rows) == 18 and len(others) == 12
    for row in others:
        cells = dict(zip(table.header, row, strict=True))
        assert cells["ours mean"] == cells["ours n"] == cells["z"] == NOT_RUN
        assert cells["within 2 SE"] == NOT_RUN and cells["authors' n"] == 4
    assert comparison.count_line() == (
        "4 of 18 statistics within 2 combined standard errors (12 not available: not run or n/a)."
    )


def test_a_run_without_the_reference_cell(tmp_path: Path) -> None:
    table, notes, files = write_authors([record(1, explorers=20, aliens=30)], tmp_path)
    assert notes == [
        "0 of 18 statistics within 2 combined standard errors (18 not available: not run or n/a)."
    ]
    assert [f.name for f in files] == ["authors.md", "authors.csv"]
    rows = list(csv.DictReader((tmp_path / "tables" / "authors.csv").open()))
    assert len(rows) == 18 and {r["z"] for r in rows} == {NOT_RUN}
    md = (tmp_path / "tables" / "authors.md").read_text()
    assert "| GUT (NC) | attack share | not run | not run | not run | 0.13 |" in md
    assert notes[0] in md and table.name == "authors"


def test_the_csv_holds_the_z_in_full(tmp_path: Path) -> None:
    write_authors(OURS, tmp_path)  # against the shipped records
    rows = list(csv.DictReader((tmp_path / "tables" / "authors.csv").open()))
    fc = next(r for r in rows if (r["policy"], r["statistic"]) == ("GUT (FC)", "win rate"))
    # the authors' FC won 10 of 10: se 0.2 / sqrt(10)
    expected = (0.5 - 1.0) / math.sqrt(1 / 12 + 0.04 / 10)
    assert float(fc["z"]) == pytest.approx(expected, abs=1e-12)


def test_the_figure_marks_rush_na_and_puts_the_authors_beside_ours(tmp_path: Path) -> None:
    ours = [*OURS, record(1, "rush", attack_orders=0, defend_orders=0), record(1, "gut-nc")]
    authors = {"gut-fc": [1.0, 0.9], "qmix-greedy": [0.8]}
    cells = [rows for c, rows in group_by_cell(ours).items() if c.startswith("interaction/25v25")]
    cells = [rows for rows in cells if rows[0]["mountains"] == 0]
    by_label = attack_share_groups([[record(9, decision_model="authors-code")], *cells], authors)
    labels = [label for label, _ in by_label]
    fc = labels.index("GUT (FC)")
    assert labels[fc + 1 : fc + 3] == [authors_label("gut-fc"), "GUT (FC)\nauthors-code"]
    assert labels[-1] == authors_label("qmix-greedy")  # not run by us: last
    assert dict(by_label)["rush"] == []  # no order: no share (n/a), not 0
    paths = attack_share_figure(ours, authors, tmp_path)
    png = tmp_path / "attack_share.png"
    assert png in paths and png.read_bytes()[:8] == PNG and png.stat().st_size > 1000


def test_the_report_opens_with_its_world_and_the_agreement_with_the_records() -> None:
    from gutree.experiments.analysis import world_lines

    first, second = world_lines(OURS, "reproduce")
    assert first == "World: `explore_v0`; its rules and values: docs/explore-domain.md."
    assert second.endswith(compare(OURS).count_line())
    assert second.startswith("Against the authors' records of the reference cell (25v25")
    default = [record(1, world="explore_v2"), record(2, world="explore_v2")]
    assert world_lines(default, "sweep") == [
        "World: `explore_v2` (the default world); its rules and values: docs/explore-domain.md."
    ]
    assert world_lines([{"cell": "x"}], "reproduce") == []  # records that name no world
