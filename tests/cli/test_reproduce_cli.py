"""``gutree reproduce`` and ``--config``: outputs, resume, one-line errors.

``run_cli`` (``tests/helpers/cli.py``) runs the commands the way
``gutree.cli.main.main`` does; the trial function is the fake fixture of
``tests/experiments`` selected through ``GUTREE_TRIAL_FN`` (tests only).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from helpers.cli import assert_one_line_error, fake_trials, run_cli  # noqa: F401

pytestmark = pytest.mark.usefixtures("fake_trials")


@pytest.mark.slow
def test_reproduce_quick_writes_everything_and_resumes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "run"
    args = ["reproduce", "--quick", "--workers", "1", "--seed", "3", "--out", str(out), "--quiet"]
    code, stdout, err = run_cli(args, capsys)
    assert code == 0, err
    assert "84 trials run" in stdout and "trials/s" in stdout
    for name in ("trials.parquet", "trials.csv", "report.md", "report.html"):
        assert (out / name).is_file()
    assert list((out / "tables").glob("*.md")) and list((out / "figures").glob("*.svg"))
    code, stdout, _ = run_cli(args, capsys)
    assert code == 0 and "0 trials run" in stdout and "84 already finished" in stdout


@pytest.mark.slow
def test_reproduce_config_file_values_are_used(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    cfg = tmp_path / "run.toml"
    cfg.write_text("seed = 3\nquick = true\n")
    out = tmp_path / "run"
    code, _, err = run_cli(
        [
            "reproduce",
            "--config",
            str(cfg),
            "--seed",
            "4",
            "--out",
            str(out),
            "--trials",
            "1",
            "--workers",
            "1",
            "--quiet",
        ],
        capsys,
    )
    assert code == 0, err
    assert '"root_seed": 4' in (out / "run.json").read_text()  # the command line wins


@pytest.mark.parametrize(
    ("text", "suffix", "needles"),
    [
        ("trails = 10\n", ".toml", ("trails", "unknown", "trials")),
        ("trials = 0\n", ".toml", ("trials", "[1, 100000]", "got 0")),
        ("workers: -2\n", ".yaml", ("workers", "[1, 4096]")),
        ("backend: dask\n", ".yaml", ("backend", "local, ray")),
        ("seed: -1\n", ".yml", ("seed", "[0, 9223372036854775807]")),
        ("quick: maybe\n", ".yaml", ("quick", "true or false")),
        ("explore:\n  sensing: 3\n", ".yaml", ("explore.sensing", "unknown")),
        ("explore:\n  explorer_sensing_range: -1\n", ".yaml", ("explorer_sensing_range", "> 0")),
        ("explore:\n  n_explorers: 3\n", ".yaml", ("explore.n_explorers",)),
        ("[oops\n", ".toml", ("cannot parse",)),
        ("trials: 1\n", ".json", (".yaml", ".toml")),
    ],
)
def test_config_errors_are_one_line(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    text: str,
    suffix: str,
    needles: tuple[str, ...],
) -> None:
    cfg = tmp_path / f"bad{suffix}"
    cfg.write_text(text)
    code, _, err = run_cli(
        ["reproduce", "--config", str(cfg), "--out", str(tmp_path / "o")], capsys
    )
    assert_one_line_error(code, err, *needles)


@pytest.mark.parametrize(
    ("args", "needles"),
    [
        (["reproduce", "--trials", "0"], ("--trials",)),
        (["reproduce", "--trials", "ten"], ("--trials",)),
        (["reproduce", "--seed", "-5"], ("seed",)),
        (["reproduce", "--backend", "dask"], ("backend", "local, ray")),
        (["reproduce", "--address", "auto"], ("address", "ray")),
        (["reproduce", "--config", "missing.yaml"], ("missing.yaml",)),
    ],
)
def test_bad_input_is_one_line(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    args: list[str],
    needles: tuple[str, ...],
) -> None:
    code, _, err = run_cli([*args, "--out", str(tmp_path / "o"), "--quiet"], capsys)
    assert_one_line_error(code, err, *needles)


def test_resume_with_another_seed_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = str(tmp_path / "o")
    base = [
        "sweep",
        "--explorers",
        "20",
        "--aliens",
        "30",
        "--policies",
        "gut-fc",
        "--trials",
        "2",
        "--workers",
        "1",
        "--out",
        out,
        "--quiet",
    ]
    assert run_cli([*base, "--seed", "1"], capsys)[0] == 0
    code, _, err = run_cli([*base, "--seed", "2"], capsys)
    assert_one_line_error(code, err, "seed", "another --out")
