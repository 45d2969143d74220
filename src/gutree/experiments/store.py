"""Crash-safe incremental storage of trial records, resume, and the final tables.

Each finished chunk of trials is appended to ``trials.jsonl`` (one JSON object a line)
and made durable with ``flush`` + ``os.fsync`` before the runner goes on. A run killed at
any moment leaves at most a torn last line, which :meth:`TrialStore.open` cuts off; every
complete line is a finished trial. Rerunning on the same directory skips the trials whose
``(cell, trial)`` is already in the log, and the store never appends a key twice. The
final ``trials.parquet`` and ``trials.csv`` (sorted by ``(cell, trial)``) are written to a
temporary name and renamed into place, so they are either absent, old or complete.

One writer per run directory (:class:`RunLock`): a run holds an exclusive ``fcntl.flock``
on ``.gutree.lock`` in its directory, with its process id written in the file; a second
run on the same directory is refused with one line naming that process. The kernel
drops the lock when the holding process ends, however it ends (a SIGKILL too), so a
killed run never leaves the directory locked; the file itself stays, and says nothing
once unlocked.
"""

from __future__ import annotations

import csv
import datetime as _dt
import fcntl
import json
import os
import shutil
import sys
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from gutree.errors import ConfigError, GutreeError
from gutree.experiments.trial import Record

LOG_NAME = "trials.jsonl"
MANIFEST_NAME = "run.json"
PARQUET_NAME = "trials.parquet"
CSV_NAME = "trials.csv"
#: What a run writes into its directory; ``--force`` deletes these before another run.
RUN_OUTPUTS = (
    LOG_NAME, MANIFEST_NAME, PARQUET_NAME, CSV_NAME, "tables", "figures", "report.md",
    "report.html", "replays",
)  # fmt: skip

Key = tuple[str, int]
#: The lock file of a run directory (:class:`RunLock`); not a run output.
LOCK_NAME = ".gutree.lock"


class RunLock:
    """The exclusive lock of a run directory, for a ``with`` block (module docstring).

    ``flag`` names the directory's option in the refusal (``--out``). The directory is
    created if it does not exist.
    """

    def __init__(self, out_dir: Path | str, flag: str = "--out") -> None:
        self.out_dir = Path(out_dir)
        self.path = self.out_dir / LOCK_NAME
        self.flag = flag
        self._fd: int | None = None

    def __enter__(self) -> RunLock:
        self.out_dir.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = _holder(fd)
            os.close(fd)
            raise ConfigError(
                f"{self.flag}: {self.out_dir} is being written by {holder}; wait for it to "
                f"end, or use another {self.flag}"
            ) from None
        stamp = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
        note = {"pid": os.getpid(), "command": " ".join(sys.argv[:2]), "since": stamp}
        os.ftruncate(fd, 0)
        os.pwrite(fd, (json.dumps(note) + "\n").encode("utf-8"), 0)
        os.fsync(fd)
        self._fd = fd
        return self

    def __exit__(self, *exc: object) -> None:
        fd, self._fd = self._fd, None
        if fd is None:
            return
        try:
            os.ftruncate(fd, 0)  # unlocked: the file names nobody
        finally:
            fcntl.flock(fd, fcntl.LOCK_UN)
            os.close(fd)


def _holder(fd: int) -> str:
    """Who holds a run lock, from its file: ``process 123 (gutree sweep, since ...)``."""
    try:
        note = json.loads(os.pread(fd, 4096, 0).decode("utf-8") or "{}")
    except (OSError, ValueError):
        note = {}
    if not isinstance(note, dict) or "pid" not in note:
        return "another process (it has not written its id yet)"
    return f"process {note['pid']} ({note.get('command') or 'gutree'}, since {note.get('since')})"


def record_key(record: Record) -> Key:
    """``(cell, trial)`` of a record."""
    return (str(record["cell"]), int(record["trial"]))


def sort_records(records: Iterable[Record]) -> list[Record]:
    """Records sorted by ``(cell, trial)``."""
    return sorted(records, key=record_key)


def _fsync_dir(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def write_atomic(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` via a temporary file, fsync and rename."""
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
    _fsync_dir(path.parent)


def read_log(path: Path, repair: bool = False) -> list[Record]:
    """The complete records of a log; a torn last line is ignored (or cut, with ``repair``)."""
    if not path.exists():
        return []
    data = path.read_bytes()
    records: list[Record] = []
    good_end = 0
    pos = 0
    while pos < len(data):
        nl = data.find(b"\n", pos)
        if nl < 0:
            break  # torn tail: no newline, never fsynced as a whole line
        line = data[pos:nl]
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError as exc:
            if data.find(b"\n", nl + 1) >= 0:
                raise GutreeError(f"{path}: corrupt record on a middle line: {exc}") from exc
            break
        pos = good_end = nl + 1
    if repair and good_end < len(data):
        with open(path, "r+b") as fh:
            fh.truncate(good_end)
            fh.flush()
            os.fsync(fh.fileno())
    return records


class TrialStore:
    """The records of one run directory (``trials.jsonl`` plus a ``run.json`` manifest)."""

    def __init__(self, out_dir: Path | str) -> None:
        self.out_dir = Path(out_dir)
        self.log_path = self.out_dir / LOG_NAME
        self._done: dict[Key, Record] = {}

    def open(self, manifest: dict[str, Any], force: bool = False) -> set[Key]:
        """Create or resume the run; return the keys already finished.

        A directory that holds another run (:func:`run_difference`: another kind, seed or
        set of cells) is refused with a :class:`ConfigError` naming the difference, unless
        ``force``: then that run's records and outputs (:data:`RUN_OUTPUTS`) are deleted
        first. The same run resumes; ``trials`` may change (trial ``k`` of a cell has the
        same seed whatever the count), so a rerun with more trials extends the run.
        """
        self.out_dir.mkdir(parents=True, exist_ok=True)
        manifest_path = self.out_dir / MANIFEST_NAME
        difference = self._difference(manifest_path, manifest)
        if difference is not None:
            if not force:
                raise ConfigError(
                    f"--out: {self.out_dir} holds {difference}; use another --out, "
                    "or --force to replace it"
                )
            clear_run(self.out_dir)
        write_atomic(manifest_path, (json.dumps(manifest, indent=2) + "\n").encode())
        self._done = {}
        for record in read_log(self.log_path, repair=True):
            self._done.setdefault(record_key(record), record)
        return set(self._done)

    def _difference(self, manifest_path: Path, manifest: dict[str, Any]) -> str | None:
        if not manifest_path.exists():
            if self.log_path.exists():
                return f"trial records ({LOG_NAME}) but no {MANIFEST_NAME}"
            return None
        try:
            old = json.loads(manifest_path.read_text(encoding="utf-8"))
        except (ValueError, OSError):
            return f"an unreadable {MANIFEST_NAME}"
        if not isinstance(old, dict):
            return f"an unreadable {MANIFEST_NAME}"
        return run_difference(old, manifest)

    @property
    def done(self) -> set[Key]:
        """Keys of the finished trials."""
        return set(self._done)

    def append(self, records: Sequence[Record]) -> int:
        """Append the new records durably; return how many were new."""
        fresh = []
        for record in records:
            key = record_key(record)
            if key not in self._done:
                self._done[key] = record
                fresh.append(record)
        if not fresh:
            return 0
        payload = "".join(json.dumps(r, allow_nan=False) + "\n" for r in fresh)
        with open(self.log_path, "a", encoding="utf-8") as fh:
            fh.write(payload)
            fh.flush()
            os.fsync(fh.fileno())
        return len(fresh)

    def records(self, keys: Iterable[Key] | None = None) -> list[Record]:
        """The stored records (of ``keys`` if given), sorted by ``(cell, trial)``."""
        if keys is None:
            return sort_records(self._done.values())
        return sort_records(self._done[k] for k in keys if k in self._done)


def run_difference(old: dict[str, Any], new: dict[str, Any]) -> str | None:
    """Why the manifests ``old`` and ``new`` describe different runs (None: the same run).

    A run is its kind (the command), its root seed, its set of cells (a cell id holds
    the team sizes, policies, information model, mountains and config overrides) and the
    worlds its cells simulate (``worlds``: a fingerprint of their configs, defaults
    included; a manifest written before it existed matches any).
    """
    if old.get("kind") != new.get("kind"):
        return f"a {old.get('kind')} run, not a {new.get('kind')} run"
    if old.get("root_seed") != new.get("root_seed"):
        return f"a run with seed {old.get('root_seed')}, not {new.get('root_seed')}"
    before, after = set(old.get("cells") or ()), set(new.get("cells") or ())
    if before != after:
        return (
            f"a run of other cells ({len(before)} there, {len(after)} here, "
            f"{len(before & after)} in common)"
        )
    if "worlds" in old and old.get("worlds") != new.get("worlds"):
        return "a run of another world (the cells' simulator configs differ)"
    return None


def clear_run(out_dir: Path) -> None:
    """Delete the records and outputs of the run in ``out_dir`` (:data:`RUN_OUTPUTS`)."""
    for name in RUN_OUTPUTS:
        path = out_dir / name
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path)
        elif path.exists() or path.is_symlink():
            path.unlink()


def columns_of(records: Sequence[Record]) -> list[str]:
    """Column names in first-seen order over all records."""
    columns: dict[str, None] = {}
    for record in records:
        for name in record:
            columns.setdefault(name, None)
    return list(columns)


def write_tables(out_dir: Path, records: Sequence[Record]) -> tuple[Path, Path]:
    """Write ``trials.parquet`` and ``trials.csv`` (sorted by cell, trial) atomically."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    rows = sort_records(records)
    columns = columns_of(rows)
    table = pa.table({c: [r.get(c) for r in rows] for c in columns})
    parquet_path = out_dir / PARQUET_NAME
    tmp = parquet_path.with_name(PARQUET_NAME + ".tmp")
    pq.write_table(table, tmp)
    with open(tmp, "rb") as fh:
        os.fsync(fh.fileno())
    os.replace(tmp, parquet_path)
    csv_path = out_dir / CSV_NAME
    lines: list[list[str]] = [columns]
    lines += [["" if r.get(c) is None else str(r.get(c)) for c in columns] for r in rows]
    buf = _csv_text(lines)
    write_atomic(csv_path, buf.encode("utf-8"))
    return parquet_path, csv_path


def _csv_text(lines: list[list[str]]) -> str:
    import io

    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerows(lines)
    return out.getvalue()


def load_records(path: Path | str) -> list[Record]:
    """Records of a run directory or a ``trials.parquet``/``trials.jsonl`` file."""
    path = Path(path)
    if path.is_dir():
        path = path / PARQUET_NAME if (path / PARQUET_NAME).exists() else path / LOG_NAME
    if not path.exists():
        raise FileNotFoundError(f"no trial records at {path}")
    if path.suffix == ".parquet":
        import pyarrow.parquet as pq

        rows: list[Record] = pq.read_table(path).to_pylist()
        return sort_records(rows)
    return sort_records(read_log(path))
