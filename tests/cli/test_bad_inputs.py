"""Every bad input at the command-line boundary: one ``error:`` line, exit 2, no trial run.

Each case is ``(argv, files, message)``: the files are written into ``tmp_path`` (the
working directory), then ``gutree ARGV`` runs in-process through ``gutree.cli.main.main``.
The whole of stderr must be the one line ``error: MESSAGE``. No trial may run: the trial
function of ``simulate``, ``sweep`` and ``reproduce`` fails the test if it is called, so a
path or flag that cannot work is refused before any work starts. A case whose ``setup``
is given first runs that command (with the fake trials of ``tests/experiments``) to leave
a finished run in ``o/``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import pytest

from gutree.experiments.spec import TrialSpec
from helpers.cli import fake_trials, run_cli  # noqa: F401

SUMMARY = Path(__file__).resolve().parents[2] / "examples" / "summary.json"
SWEEP = ["sweep", "--aliens", "5", "--policies", "gut-fc", "--trials", "1", "--workers", "1"]
SWEEP_ONE = [*SWEEP, "--explorers", "5", "--quiet"]
QUIET = ["--workers", "1", "--quiet"]


@dataclass(frozen=True)
class Case:
    """One bad input: the command, the files it needs and the exact error message."""

    argv: list[str]
    message: str
    files: dict[str, str | bytes] = field(default_factory=dict)
    setup: list[str] | None = None


PAIR = "must be a pair of numbers > 0 (attack, defence)"
BANDS = "must be a list of bands, each [upper bound of m/n or 'inf', a2, a3, a4, a5]"
TEAM = "must be an integer in [1, 5000]"
REUSE = "use another --out, or --force to replace it"

CASES: dict[str, Case] = {
    # NeedsConfig files of decide and landscape (YAML and TOML)
    "decide attack_scale scalar yaml": Case(
        ["decide", "SUMMARY", "--config", "n.yaml"],
        f"NeedsConfig.attack_scale: {PAIR}, got 5.0",
        {"n.yaml": "attack_scale: 5.0\n"},
    ),
    "decide attack_scale scalar toml": Case(
        ["decide", "SUMMARY", "--config", "n.toml"],
        f"NeedsConfig.attack_scale: {PAIR}, got 5.0",
        {"n.toml": "attack_scale = 5.0\n"},
    ),
    "decide w_bands scalar yaml": Case(
        ["decide", "SUMMARY", "--config", "n.yaml"],
        f"NeedsConfig.w_bands: {BANDS}, got 3",
        {"n.yaml": "w_bands: 3\n"},
    ),
    "decide w_bands scalar toml": Case(
        ["decide", "SUMMARY", "--config", "n.toml"],
        f"NeedsConfig.w_bands: {BANDS}, got 3",
        {"n.toml": "w_bands = 3\n"},
    ),
    "decide attack_scale strings": Case(
        ["decide", "SUMMARY", "--config", "n.yaml"],
        f"NeedsConfig.attack_scale: {PAIR}, got ['a', 'b']",
        {"n.yaml": 'attack_scale: ["a", "b"]\n'},
    ),
    "decide f_modulation scalar": Case(
        ["decide", "SUMMARY", "--config", "n.yaml"],
        "NeedsConfig.f_modulation: must be a 2x2 list of numbers > 0, got 1",
        {"n.yaml": "f_modulation: 1\n"},
    ),
    "landscape attack_scale scalar yaml": Case(
        ["landscape", "--out", "L", "--config", "n.yaml"],
        f"NeedsConfig.attack_scale: {PAIR}, got 5.0",
        {"n.yaml": "attack_scale: 5.0\n"},
    ),
    "landscape w_bands scalar toml": Case(
        ["landscape", "--out", "L", "--config", "n.toml"],
        f"NeedsConfig.w_bands: {BANDS}, got 3",
        {"n.toml": "w_bands = 3\n"},
    ),
    "landscape attack_scale strings": Case(
        ["landscape", "--out", "L", "--config", "n.yaml"],
        f"NeedsConfig.attack_scale: {PAIR}, got ['a', 'b']",
        {"n.yaml": 'attack_scale: ["a", "b"]\n'},
    ),
    "decide config not utf-8": Case(
        ["decide", "SUMMARY", "--config", "n.yaml"],
        "--config: n.yaml is not UTF-8 text",
        {"n.yaml": b"attack_scale: \xff\xfe\n"},
    ),
    # files to read
    "decide missing summary": Case(
        ["decide", "missing.json"], "SUMMARY: no such file missing.json"
    ),
    "decide summary is a directory": Case(
        ["decide", "adir"], "SUMMARY: adir is not a regular file", {"adir/keep": ""}
    ),
    "decide summary not json": Case(
        ["decide", "s.json"],
        "SUMMARY: s.json is not valid JSON (Expecting property name enclosed in double quotes "
        "at line 1)",
        {"s.json": "{bad"},
    ),
    "decide missing config": Case(
        ["decide", "SUMMARY", "--config", "missing.yaml"], "--config: no such file missing.yaml"
    ),
    "simulate missing config": Case(
        ["simulate", "--config", "missing.toml"], "--config: no such file missing.toml"
    ),
    # files and directories to write
    "simulate render into a missing directory": Case(
        ["simulate", "--render", "nodir/replay.gif"], "--render: directory nodir does not exist"
    ),
    "simulate render under a regular file": Case(
        ["simulate", "--render", "afile/replay.gif"],
        "--render: afile is not a directory",
        {"afile": ""},
    ),
    "simulate render onto a directory": Case(
        ["simulate", "--render", "adir.gif"],
        "--render: adir.gif is a directory, not a file name",
        {"adir.gif/keep": ""},
    ),
    "sweep out is a regular file": Case(
        [*SWEEP_ONE, "--out", "afile"], "--out: afile exists and is not a directory", {"afile": ""}
    ),
    "sweep out under a regular file": Case(
        [*SWEEP_ONE, "--out", "afile/run"],
        "--out: cannot create directory afile/run: afile is not a directory",
        {"afile": ""},
    ),
    "landscape out is a regular file": Case(
        ["landscape", "--out", "afile"], "--out: afile exists and is not a directory", {"afile": ""}
    ),
    "landscape out under a regular file": Case(
        ["landscape", "--out", "afile/a/b"],
        "--out: cannot create directory afile/a/b: afile is not a directory",
        {"afile": ""},
    ),
    "reproduce out is a regular file": Case(
        ["reproduce", "--quick", "--out", "afile", *QUIET],
        "--out: afile exists and is not a directory",
        {"afile": ""},
    ),
    "reproduce out under a regular file": Case(
        ["reproduce", "--quick", "--out", "afile/run", *QUIET],
        "--out: cannot create directory afile/run: afile is not a directory",
        {"afile": ""},
    ),
    # team-size limits (gutree.limits), flags and config files alike
    "simulate explorers above the limit": Case(
        ["simulate", "--explorers", "5001"], f"--explorers: {TEAM}, got 5001"
    ),
    "simulate aliens above the limit": Case(
        ["simulate", "--aliens", "5001"], f"--aliens: {TEAM}, got 5001"
    ),
    "simulate explorers zero": Case(
        ["simulate", "--explorers", "0"], f"--explorers: {TEAM}, got 0"
    ),
    "simulate config explorers above the limit": Case(
        ["simulate", "--config", "c.yaml"],
        f"config key explorers: {TEAM}, got 5001",
        {"c.yaml": "explorers: 5001\n"},
    ),
    "sweep explorers above the limit": Case(
        [*SWEEP, "--explorers", "20,5001", "--out", "o"],
        "--explorers: must be comma-separated integers in [1, 5000], got '20,5001'",
    ),
    "sweep config aliens above the limit": Case(
        ["sweep", "--config", "c.toml", "--out", "o"],
        "config key aliens: must be a list of integers in [1, 5000], got [5, 5001]",
        {"c.toml": 'explorers = [5]\naliens = [5, 5001]\npolicies = ["gut-fc"]\n'},
    ),
    "sweep empty item": Case(
        [*SWEEP, "--explorers", "15,,20", "--out", "o"],
        "--explorers: empty item in '15,,20'; must be comma-separated integers in [1, 5000]",
    ),
    "sweep trailing comma": Case(
        [*SWEEP, "--explorers", "15", "--mountains", "0,", "--out", "o"],
        "--mountains: empty item in '0,'; must be comma-separated integers >= 0",
    ),
    "sweep empty name": Case(
        [*SWEEP, "--explorers", "15", "--info", "complete,,linear", "--out", "o"],
        "--info: empty item in 'complete,,linear'; must be comma-separated names",
    ),
    # conflicting flags
    "reproduce quick and trials": Case(
        ["reproduce", "--quick", "--trials", "5", "--out", "o", *QUIET],
        "--quick and --trials: give one of them (--quick means 2 trials per cell)",
    ),
    "reproduce config quick and trials": Case(
        ["reproduce", "--config", "r.toml", "--out", "o", *QUIET],
        "config keys quick and trials: give one of them (quick means 2 trials per cell)",
        {"r.toml": "quick = true\ntrials = 5\n"},
    ),
    "decide seed without rule sample": Case(
        ["decide", "SUMMARY", "--seed", "3"],
        "--seed: only --rule sample uses a seed, not --rule map",
    ),
    # an --out directory that holds another run
    "sweep reuses another seed": Case(
        [*SWEEP_ONE, "--out", "o", "--seed", "2"],
        f"--out: o holds a run with seed 1, not 2; {REUSE}",
        setup=[*SWEEP_ONE, "--out", "o", "--seed", "1"],
    ),
    "sweep reuses another grid": Case(
        [*SWEEP, "--explorers", "5,6", "--out", "o", "--quiet"],
        f"--out: o holds a run of other cells (1 there, 2 here, 1 in common); {REUSE}",
        setup=[*SWEEP_ONE, "--out", "o"],
    ),
    "sweep reuses another overrides": Case(
        [*SWEEP_ONE, "--out", "o", "--config", "c.yaml"],
        f"--out: o holds a run of other cells (1 there, 1 here, 0 in common); {REUSE}",
        {"c.yaml": "explore:\n  explorer_sensing_range: 9.0\n"},
        setup=[*SWEEP_ONE, "--out", "o"],
    ),
    "reproduce reuses a sweep": Case(
        ["reproduce", "--quick", "--out", "o", *QUIET],
        f"--out: o holds a sweep run, not a reproduce run; {REUSE}",
        setup=[*SWEEP_ONE, "--out", "o"],
    ),
}


def _write(root: Path, files: dict[str, str | bytes]) -> None:
    for name, content in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content)


def _no_trial(spec: TrialSpec) -> dict[str, object]:
    raise AssertionError(f"a trial ran before the bad input was refused: {spec.key}")


@pytest.mark.usefixtures("fake_trials")
@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_input_is_one_error_line_and_exit_2(
    name: str,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    case = CASES[name]
    monkeypatch.chdir(tmp_path)
    if case.setup is not None:
        code, _, err = run_cli(case.setup, capsys)
        assert code == 0, err
    _write(tmp_path, case.files)
    monkeypatch.setattr("gutree.cli.simulate.default_trial_fn", lambda: _no_trial)
    monkeypatch.setattr("gutree.experiments.runner.default_trial_fn", lambda: _no_trial)
    argv = [str(SUMMARY) if a == "SUMMARY" else a for a in case.argv]
    code, _, err = run_cli(argv, capsys)
    assert "Traceback" not in err
    assert err == f"error: {case.message}\n"
    assert code == 2


def test_the_issue_cases_are_all_in_the_table() -> None:
    commands = {c.argv[0] for c in CASES.values()}
    assert commands == {"decide", "landscape", "simulate", "sweep", "reproduce"}
    flags = {a for c in CASES.values() for a in c.argv if a.startswith("--")}
    assert {"--config", "--render", "--out", "--explorers", "--aliens", "--seed"} <= flags
    assert {"--quick", "--trials"} <= flags


@pytest.mark.usefixtures("fake_trials")
def test_a_late_render_failure_keeps_the_printed_record(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from gutree.errors import GutreeError

    def fail(*_: object) -> None:
        raise GutreeError("render: the writer failed")

    monkeypatch.setattr("gutree.cli.trial_outputs.write_gif", fail)
    argv = ["simulate", "--explorers", "3", "--aliens", "2", "--json", "--render"]
    code, out, err = run_cli([*argv, str(tmp_path / "r.gif")], capsys)
    assert (code, err) == (2, "error: render: the writer failed\n")
    assert '"explorers": 3' in out  # the trial's record was printed before the render


@pytest.mark.usefixtures("fake_trials")
def test_force_replaces_another_run_and_resume_keeps_working(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(tmp_path)
    assert run_cli([*SWEEP_ONE, "--out", "o"], capsys)[0] == 0
    assert (tmp_path / "o" / "tables" / "cells.md").read_text().count("sweep/5v5") == 1
    other = [*SWEEP, "--explorers", "6", "--out", "o", "--quiet", "--force"]
    code, stdout, err = run_cli(other, capsys)
    assert code == 0, err
    assert "1 trials run" in stdout and "0 already finished" in stdout
    cells = (tmp_path / "o" / "tables" / "cells.md").read_text()
    assert "sweep/6v5" in cells and "sweep/5v5" not in cells  # nothing stale mixes in
    code, stdout, _ = run_cli(other[:-1], capsys)  # the same run again: resumes
    assert code == 0 and "0 trials run" in stdout and "1 already finished" in stdout


@pytest.mark.parametrize(
    ("argv", "files"),
    [
        (["simulate", "--explorers", "5000", "--aliens", "5000"], {}),
        (["simulate", "--config", "c.yaml"], {"c.yaml": "explorers: 5000\naliens: 5000\n"}),
    ],
)
def test_the_team_size_limit_itself_is_accepted(
    argv: list[str],
    files: dict[str, str | bytes],
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    """5000 a side passes every check and reaches the trial (a stand-in: a real trial at
    that size is slow), with the note that the map was scaled (sqrt(5000 / 25))."""
    seen: list[TrialSpec] = []

    def record(spec: TrialSpec) -> dict[str, object]:
        seen.append(spec)
        return {"explorers": spec.explorers, "aliens": spec.aliens}

    monkeypatch.chdir(tmp_path)
    _write(tmp_path, files)
    monkeypatch.setattr("gutree.cli.simulate.default_trial_fn", lambda: record)
    code, out, err = run_cli(argv, capsys)
    assert code == 0, err
    assert [(s.explorers, s.aliens) for s in seen] == [(5000, 5000)]
    note = "note: 5000 explorers vs 5000 aliens outgrow the default map: ExploreConfig"
    assert err == f"{note}.for_teams scales it by 14.14 with Patrol arrows of ten\n"
    assert "5000" in out
