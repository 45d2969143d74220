"""How the report's work is spread: the replays played longest first, the pages the same
whatever the order."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from pathlib import Path

import pytest

from gutree.experiments.backends import LocalBackend
from gutree.experiments.replay import cell_replays
from gutree.experiments.spec import Cell, TrialSpec
from gutree.experiments.store import load_records
from gutree.experiments.sweep import sweep
from gutree.experiments.trial import Record, TrialFn

pytestmark = pytest.mark.slow

POLICIES = ("gut-nc", "rush", "nearest", "gut-fc")


@pytest.fixture(scope="module")
def real_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Four interaction cells and one information cell of real trials, two trials each."""
    out = tmp_path_factory.mktemp("real")
    mp = pytest.MonkeyPatch()
    mp.delenv("GUTREE_TRIAL_FN", raising=False)  # the real simulator
    try:
        cells = [Cell("interaction", 5, 4, p, "self", "complete", 0) for p in POLICIES]
        cells.append(Cell("information", 5, 4, "gut-fc", "self", "linear", 0))
        sweep(cells, out, trials=2, seed=5, backend=LocalBackend(workers=1), progress=False,
              kind="reproduce")  # fmt: skip
    finally:
        mp.undo()
    return out


class Recording:
    """A one-process backend that notes the specs in the order it is given them."""

    name = "recording"

    def __init__(self) -> None:
        self.specs: list[TrialSpec] = []

    def run(self, specs: Sequence[TrialSpec], trial_fn: TrialFn) -> Iterator[list[Record]]:
        self.specs += specs
        return LocalBackend(workers=1).run(specs, trial_fn)


def test_the_replays_are_played_longest_first_and_listed_by_cell(real_run: Path) -> None:
    """Most decisions first (each is explained on its page), then most ticks: the workers
    end together instead of one playing a long trial taken last. The pages and notes
    come back by cell, as before."""
    records = load_records(real_run)
    stored = {(r["cell"], r["trial"]): r for r in records}
    backend = Recording()
    pages, notes = cell_replays(records, real_run, backend=backend)
    played = [stored[spec.key] for spec in backend.specs]
    assert [spec.trial for spec in backend.specs] == [0] * len(POLICIES)
    assert {spec.cell.split("/")[2] for spec in backend.specs} == set(POLICIES)
    costs = [(-int(r["decisions"]), -int(r["steps"])) for r in played]
    assert costs == sorted(costs)
    assert len({r["decisions"] for r in played}) > 1  # an order to keep
    assert [cell for cell, _ in pages] == sorted(spec.cell for spec in backend.specs)
    assert not notes and all(page.is_file() for _, page in pages)


def _files(root: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()
    }


def test_the_report_is_the_same_bytes_with_one_and_two_workers(
    real_run: Path, tmp_path: Path
) -> None:
    """Tables, figures, replay pages, the landscape and both reports: the same files,
    byte for byte, whether the replays are played and the landscape computed here or on
    two workers (in whatever order they end), and the same list of paths in the same
    order."""
    import shutil

    from gutree.experiments.analysis import analyse

    records = load_records(real_run)
    written = {}
    for workers in (1, 2, 2):
        out = tmp_path / f"w{workers}-{len(written)}"
        shutil.copytree(real_run, out)
        shutil.rmtree(out / "landscape")  # computed again: by a worker, when there are two
        backend = LocalBackend(workers=workers)
        with backend.kept():
            paths = analyse(records, out, 5, "reproduce", replays=True, backend=backend)
        assert any(p.suffix == ".html" and p.parent.name == "replays" for p in paths)
        written[out] = ([p.relative_to(out) for p in paths], _files(out))
    (first_paths, first_files), *others = written.values()
    for paths, files in others:
        assert paths == first_paths
        assert files.keys() == first_files.keys()
        assert [k for k in files if files[k] != first_files[k]] == []
