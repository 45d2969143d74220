"""The authors' records shipped inside the package, read by the typed loader."""

from __future__ import annotations

import math
from importlib import resources
from pathlib import Path

import pytest

from gutree.errors import GutreeError
from gutree.experiments.calibration.reference import (
    COLUMNS,
    load_reference,
    parse_reference,
    reference_records,
)


def test_the_shipped_file_and_its_readme_are_package_data() -> None:
    folder = resources.files("gutree.experiments").joinpath("reference")
    readme = folder.joinpath("README.md").read_text("utf-8")
    assert "RickYang2016/Game-theortic-Utility-Tree--SAC2023-IRMAS" in readme
    assert "MIT" in readme and "new_data.zip" in readme
    assert folder.joinpath("interaction-25v25.csv").is_file()


def test_the_reference_cell_has_ten_trials_of_each_policy() -> None:
    trials = load_reference()
    assert len(trials) == 30
    assert {(t.explorers, t.aliens, t.info, t.mountains, t.alien_policy) for t in trials} == {
        (25, 25, "complete", 0, "self")
    }
    for policy in ("gut-fc", "qmix-greedy", "gut-nc"):
        assert [r["trial"] for r in reference_records(policy, trials)] == list(range(1, 11))


def test_the_means_are_the_papers_figures() -> None:
    fc = reference_records("gut-fc")
    # The paper's GUT (FC) 25:25 energy and HP per win: the means over its 10 won trials.
    assert all(r["won"] for r in fc)
    assert math.fsum(r["explorer_energy_spent"] for r in fc) / 10 == pytest.approx(
        1211.09, abs=0.01
    )
    assert math.fsum(r["explorer_hp_spent"] for r in fc) / 10 == pytest.approx(1772.00, abs=0.01)
    assert sum(r["explorers_lost"] for r in fc) == 138
    nc = reference_records("gut-nc")
    assert sum(r["won"] for r in nc) == 9
    shares = [r["attack_orders"] / (r["attack_orders"] + r["defend_orders"]) for r in nc]
    assert sum(shares) / 10 == pytest.approx(0.13, abs=0.005)


def _text(rows: list[str]) -> str:
    return "\n".join([",".join(COLUMNS), *rows]) + "\n"


GOOD = "gut-fc,self,complete,0,25,25,1,True,17,18,1258.1,2034.8,1275,0"


def test_a_row_maps_the_authors_columns_to_record_keys() -> None:
    (trial,) = parse_reference(_text([GOOD]))
    record = trial.to_record()
    assert (record["attack_orders"], record["defend_orders"]) == (1275, 0)
    assert "attacking" not in record and record["won"] is True


@pytest.mark.parametrize(
    ("row", "message"),
    [
        (GOOD.replace("True", "yes"), "line 2, column won: bad value 'yes'"),
        (GOOD.replace(",17,", ",x,"), "line 2, column explorers_lost: bad value 'x'"),
        (GOOD.rsplit(",", 1)[0], "line 2, column defending: bad value None"),
    ],
)
def test_a_bad_value_is_one_error_naming_line_and_column(row: str, message: str) -> None:
    with pytest.raises(GutreeError) as info:
        parse_reference(_text([row]), "r.csv")
    assert str(info.value) == f"r.csv: {message}"


def test_a_bad_header_and_an_unknown_policy_are_errors(tmp_path: Path) -> None:
    path = tmp_path / "r.csv"
    path.write_text("policy,won\ngut-fc,True\n")
    with pytest.raises(GutreeError, match="the header must be policy,alien_policy"):
        load_reference(path)
    with pytest.raises(GutreeError, match="no recorded trials of policy 'gut-pc'"):
        reference_records("gut-pc")
