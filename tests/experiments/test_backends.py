"""Same root seed: identical records with 1 and 2 workers, and with Ray."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

from gutree.errors import BackendUnavailableError, ConfigError
from gutree.experiments.backends import LocalBackend, auto_chunk_size, chunked, make_backend
from gutree.experiments.grids import sweep_cells
from gutree.experiments.runner import run_specs
from gutree.experiments.spec import expand_specs
from helpers.fake_trial import fake_trial_record

SPECS = expand_specs(sweep_cells([20, 25], [25, 30], ["gut-fc", "gut-nc"]), 5, root_seed=11)


def _run(tmp: Path, backend: object) -> list[dict[str, object]]:
    records, stats = run_specs(
        SPECS,
        tmp,
        backend,
        {"root_seed": 11},
        fake_trial_record,  # type: ignore[arg-type]
        progress=False,
    )
    assert stats.ran == len(SPECS) and stats.skipped == 0
    return records


def test_one_and_two_workers_identical(tmp_path: Path) -> None:
    one = _run(tmp_path / "one", LocalBackend(workers=1))
    two = _run(tmp_path / "two", LocalBackend(workers=2, chunk_size=3))
    assert one == two
    assert len({(r["cell"], r["trial"]) for r in two}) == len(SPECS)
    assert (tmp_path / "one" / "trials.parquet").read_bytes() == (
        tmp_path / "two" / "trials.parquet"
    ).read_bytes()


def test_chunking() -> None:
    assert [len(c) for c in chunked(SPECS[:10], 4)] == [4, 4, 2]
    assert [s for c in chunked(SPECS, 3) for s in c] == SPECS
    assert 1 <= auto_chunk_size(3600, 2) <= 4
    with pytest.raises(ConfigError, match="workers"):
        LocalBackend(workers=0)
    with pytest.raises(ConfigError, match="backend: must be one of local, ray"):
        make_backend("dask")
    with pytest.raises(ConfigError, match="address"):
        make_backend("local", address="auto")


def test_missing_ray_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)
    with pytest.raises(BackendUnavailableError, match="ray"):
        make_backend("ray")


@pytest.mark.slow
@pytest.mark.ray
def test_ray_identical_to_local(tmp_path: Path) -> None:
    from gutree.experiments.backends import RayBackend

    local = _run(tmp_path / "local", LocalBackend(workers=1))
    env = {"env_vars": {"PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}}
    ray_records = _run(tmp_path / "ray", RayBackend(num_cpus=2, chunk_size=4, runtime_env=env))
    assert ray_records == local


def _pids(backend: LocalBackend, fn: object = None) -> set[int]:
    from helpers.pid_trial import pid_record

    chunks = backend.run(SPECS[:8], fn or pid_record)  # type: ignore[arg-type]
    return {int(r["pid"]) for chunk in chunks for r in chunk}


def test_kept_pool_serves_every_run_of_its_block() -> None:
    """Within ``kept()`` two runs are served by the same worker processes (started once:
    a sweep's trials and its replays); outside it each run starts its own; at the block's
    end the workers are gone; a failing run stops them and the next starts new ones."""
    from helpers.pid_trial import failing_record

    backend = LocalBackend(workers=2, chunk_size=1)
    apart = _pids(backend) & _pids(backend)
    assert not apart and os.getpid() not in apart
    with backend.kept():
        first = _pids(backend)
        assert backend._kept is not None
        workers = set(backend._kept[0]._processes)  # the pool's worker pids
        assert first <= workers and os.getpid() not in workers
        assert _pids(backend) <= workers  # the same workers, none started
        assert set(backend._kept[0]._processes) == workers
        with pytest.raises(RuntimeError, match="trial 1 fails"):
            _pids(backend, failing_record)
        assert backend._kept is None  # the failed run stopped them
        assert not (_pids(backend) & workers)  # new workers
        assert backend._kept is not None
        pool = backend._kept[0]
    assert backend._kept is None
    assert pool._shutdown_thread  # shut down at the block's end
