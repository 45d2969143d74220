"""``gutree simulate``: one trial, ``--json`` is one record row; bad input is one line."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from helpers.cli import assert_one_line_error, fake_trials, run_cli  # noqa: F401

pytestmark = pytest.mark.usefixtures("fake_trials")

COLUMNS = [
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


def test_simulate_json_is_a_record_row(capsys: pytest.CaptureFixture[str]) -> None:
    args = [
        "simulate",
        "--explorers",
        "25",
        "--aliens",
        "25",
        "--policy",
        "gut-fc",
        "--alien-policy",
        "self",
        "--info",
        "complete",
        "--mountains",
        "0",
        "--seed",
        "7",
        "--json",
    ]
    code, out, err = run_cli(args, capsys)
    assert code == 0, err
    record = json.loads(out)
    assert list(record)[: len(COLUMNS)] == COLUMNS
    assert record["seed"] == 7 and record["explorers"] == 25 and record["policy"] == "gut-fc"
    assert run_cli(args, capsys)[1] == out  # same seed, same record


def test_simulate_text_output(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(["simulate", "--seed", "3"], capsys)
    assert code == 0
    assert any(line.split()[:2] == ["seed", "3"] for line in out.splitlines())


def test_simulate_config(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cfg = tmp_path / "one.toml"
    cfg.write_text('explorers = 20\naliens = 30\npolicy = "gut-nc"\n')
    code, out, _ = run_cli(["simulate", "--config", str(cfg), "--json"], capsys)
    record = json.loads(out)
    assert code == 0 and (record["explorers"], record["aliens"], record["policy"]) == (
        20,
        30,
        "gut-nc",
    )


@pytest.mark.parametrize(
    ("args", "needles"),
    [
        (["--explorers", "0"], ("--explorers", "[1, 5000]")),
        (["--policy", "gut-xx"], ("policy", "gut-fc")),
        (["--alien-policy", "friendly"], ("alien_policy", "self")),
        (["--info", "psychic"], ("info", "linear")),
        (["--seed", "-1"], ("seed",)),
        (["--render", "replay.png"], ("--render", ".gif")),
    ],
)
def test_simulate_bad_input(
    capsys: pytest.CaptureFixture[str], args: list[str], needles: tuple[str, ...]
) -> None:
    code, _, err = run_cli(["simulate", *args], capsys)
    assert_one_line_error(code, err, *needles)


@pytest.mark.slow
def test_simulate_render_writes_a_watchable_gif(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from PIL import Image

    gif = tmp_path / "replay.gif"
    args = ["simulate", "--explorers", "8", "--aliens", "6", "--seed", "2", "--render", str(gif)]
    code, out, err = run_cli(args, capsys)
    assert code == 0, err
    assert f"replay written to {gif}" in out
    with Image.open(gif) as im:
        assert im.format == "GIF" and im.n_frames > 5
        im.seek(im.n_frames // 2)
        frame = im.convert("RGB")
        assert frame.width > 100 and frame.height > 100
        assert len(frame.getcolors(maxcolors=1 << 16) or ()) > 3  # not a blank frame
