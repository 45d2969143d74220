"""``gutree simulate --html / --trace / --versus`` and ``gutree replay ... --html``: the
files, two trials on one page, bad input as one line before any work, and a closed
standard output that loses no file."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from PIL import Image

from gutree.cli.simulate import simulate_spec
from gutree.experiments.trial import run_trial_record
from gutree.render.pack import decode, unpack
from helpers.cli import assert_one_line_error, fake_trials, real_run, run_cli  # noqa: F401

SMALL = ["simulate", "--explorers", "6", "--aliens", "5", "--seed", "4"]


def _page_trials(path: Path) -> list[dict[str, object]]:
    text = path.read_text()
    header, _ = unpack(decode(text.split('id="gutree-data">', 1)[1].split("<", 1)[0]))
    trials: list[dict[str, object]] = header["trials"]
    return trials


def _no_work(monkeypatch: pytest.MonkeyPatch) -> None:
    """Any trial run fails the test: bad input must be refused before the first tick."""

    def fail(*_: object, **__: object) -> None:
        raise AssertionError("a trial ran")

    for where in ("gutree.cli.simulate.traced_trial", "gutree.cli.simulate._run",
                  "gutree.cli.replay.traced_trial",
                  "gutree.cli.replay.default_trial_fn"):  # fmt: skip
        monkeypatch.setattr(where, fail)


@pytest.mark.slow
def test_simulate_writes_the_page_and_the_trace_and_prints_the_record(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    page, trace = tmp_path / "p.html", tmp_path / "t.npz"
    code, out, err = run_cli([*SMALL, "--json", "--html", str(page), "--trace", str(trace)], capsys)
    assert code == 0, err
    record = json.loads(out)
    assert record == run_trial_record(simulate_spec(6, 5, "gut-fc", "self", "complete", 0, 4))
    (t,) = _page_trials(page)
    assert t["facts"] == record and t["decisions"]
    again = tmp_path / "again.html"
    code, out, err = run_cli(["replay", str(trace), "--html", str(again)], capsys)
    assert code == 0, err
    assert out.strip() == f"page written to {again}"
    assert _page_trials(again) == _page_trials(page)  # the same trial, not run again


@pytest.mark.slow
def test_versus_puts_a_second_trial_on_the_same_page(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    page = tmp_path / "two.html"
    args = [*SMALL, "--html", str(page), "--versus", "policy=gut-nc,world=explore_v0"]
    code, out, err = run_cli(args, capsys)
    assert code == 0, err
    first, second = _page_trials(page)
    assert first["facts"]["policy"] == "gut-fc" and second["facts"]["policy"] == "gut-nc"  # type: ignore[index]
    assert (first["scene"]["world"], second["scene"]["world"]) == ("explore_v2", "explore_v0")  # type: ignore[index]
    assert first["facts"]["seed"] == second["facts"]["seed"] == 4  # type: ignore[index]
    assert out.count("\nseed ") == 2 and f"page written to {page}" in out


@pytest.mark.parametrize(
    ("args", "needles"),
    [
        (["--html", "p.png"], ("--html", ".html")),
        (["--html", "/proc/p.html"], ("--html", "/proc/p.html is not writable")),
        (["--render", "/proc/r.gif"], ("--render", "is not writable")),
        (["--trace", "/proc/t.npz"], ("--trace", "is not writable")),
        (["--trace", "t.txt"], ("--trace", ".npz")),
        (["--html", "nodir/p.html"], ("--html", "directory nodir does not exist")),
        (["--versus", "policy=gut-nc"], ("--html", "required to show 2 trials")),
        (["--html", "p.html", "--versus", "colour=red"], ("--versus", "unknown key 'colour'")),
        (["--html", "p.html", "--versus", "world=v9"], ("--versus", "explore_v0")),
        (["--html", "p.html", "--versus", "policy"], ("--versus", "KEY=VALUE")),
        (["--html", "p.html", "--versus", "aliens=0"], ("aliens", "[1, 5000]")),
        (["--html", "p.html", "--render", "r.gif", "--versus", "seed=5"],
         ("--render", "one trial")),
        (["--html", "p.html", "--trace", "p.html"], ("--trace", ".npz")),
    ],
)  # fmt: skip
def test_bad_output_or_versus_is_one_line_before_any_work(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
    args: list[str], needles: tuple[str, ...],
) -> None:  # fmt: skip
    monkeypatch.chdir(tmp_path)
    _no_work(monkeypatch)
    code, _, err = run_cli([*SMALL, *args], capsys)
    assert_one_line_error(code, err, *needles)
    assert not list(tmp_path.iterdir())  # nothing written


def test_an_unwritable_out_is_one_line_before_any_work(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    _no_work(monkeypatch)
    sweep = ["sweep", "--explorers", "5", "--aliens", "5", "--policies", "gut-fc"]
    for command in (sweep, ["reproduce", "--quick"]):
        code, _, err = run_cli([*command, "--out", "/proc/gutree-run"], capsys)
        assert_one_line_error(code, err, "--out", "/proc is not writable")


@pytest.mark.usefixtures("fake_trials")
def test_replay_bad_input_is_one_line_before_any_work(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "run"
    sweep = ["sweep", "--explorers", "5", "--aliens", "4", "--policies", "gut-fc", "--trials",
             "2", "--workers", "1", "--quiet", "--out", str(out)]  # fmt: skip
    assert run_cli(sweep, capsys)[0] == 0
    cell = "sweep/5v4/gut-fc/self/complete/m0"
    _no_work(monkeypatch)
    not_a_trace = tmp_path / "x.npz"
    not_a_trace.write_bytes(b"not a zip")
    cases = [
        (["--cell", cell, "--trial", "7", "--html", "p.html"], ("--trial", "no stored trial 7")),
        (["--cell", cell, "--trial", "0", "--html", "/proc/p.html"], ("--html", "not writable")),
        (["--cell", cell, "--trial", "0", "--trial", "1", "--render", "r.gif"],
         ("--render", "one trial")),
        (["--cell", cell, "--trial", "0", "--trial", "1", "--trial", "0", "--html", "p.html"],
         ("--trial", "give it once, or twice")),
    ]  # fmt: skip
    for args, needles in cases:
        code, _, err = run_cli(["replay", str(out), *args], capsys)
        assert_one_line_error(code, err, *needles)
    code, _, err = run_cli(["replay", str(not_a_trace), "--html", "p.html"], capsys)
    assert_one_line_error(code, err, "TRACE", "not a gutree trace file")


def test_a_trace_without_decision_data_is_one_line(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import dataclasses

    from gutree.experiments.replay import save_trace, traced_trial

    traced = traced_trial(simulate_spec(4, 3, "gut-fc", "self", "complete", 0, 1))
    old = dataclasses.replace(traced, trace=dataclasses.replace(traced.trace, details=None))
    save_trace(old, tmp_path / "old.npz")  # as a trace saved before the details existed
    traced.trace.save(tmp_path / "bare.npz")  # no spec in it
    _no_work(monkeypatch)
    code, _, err = run_cli(["replay", str(tmp_path / "old.npz"), "--html", "p.html"], capsys)
    assert_one_line_error(code, err, "old.npz", "holds no decision data")
    code, _, err = run_cli(["replay", str(tmp_path / "bare.npz"), "--html", "p.html"], capsys)
    assert_one_line_error(code, err, "bare.npz", "holds no trial spec")
    code, _, err = run_cli(["replay", str(tmp_path / "old.npz"), "--render", "r.gif"], capsys)
    assert_one_line_error(code, err, "--html", "a trace file gives a page")


@pytest.mark.slow
@pytest.mark.parametrize("reader", ["head -2", "true"])
def test_a_closed_stdout_loses_no_file(tmp_path: Path, reader: str) -> None:
    """``head -2`` leaves after two lines, ``true`` at once: the files are written before
    anything is printed, so the closed pipe (EPIPE) comes too late to lose them."""
    gif, page = tmp_path / "y.gif", tmp_path / "y.html"
    gutree = Path(sys.executable).with_name("gutree")
    cmd = f"'{gutree}' {' '.join(SMALL)} --render '{gif}' --html '{page}' | {reader}"
    done = subprocess.run(["bash", "-c", cmd], capture_output=True, text=True, timeout=600)
    assert len(done.stdout.splitlines()) == (2 if reader == "head -2" else 0)
    assert "Traceback" not in done.stderr
    with Image.open(gif) as im:  # a whole GIF
        assert im.format == "GIF" and im.n_frames > 5
        im.seek(im.n_frames - 1)
    (t,) = _page_trials(page)  # a whole page
    assert t["decisions"]


@pytest.mark.slow
def test_replay_writes_the_page_of_two_stored_trials(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("GUTREE_TRIAL_FN", raising=False)  # the real simulator
    out = tmp_path / "real"
    real_run(out, "gut-nc,gut-fc", capsys)
    page = tmp_path / "pair.html"
    cells = ["sweep/5v4/gut-nc/self/complete/m0", "sweep/5v4/gut-fc/self/complete/m0"]
    code, stdout, err = run_cli(
        ["replay", str(out), "--cell", cells[0], "--cell", cells[1], "--trial", "1",
         "--html", str(page)], capsys,
    )  # fmt: skip
    assert code == 0, err
    assert stdout.count("the new record equals the stored one") == 2
    assert f"page written to {page}" in stdout
    assert [t["facts"]["cell"] for t in _page_trials(page)] == cells  # type: ignore[index]
