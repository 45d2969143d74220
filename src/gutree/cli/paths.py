"""Checks of the paths a command reads and writes, made before any work starts.

Each failure is one ``ConfigError`` naming the flag (or argument) and the path, so a run
never computes a result it then cannot write. The checks create nothing that stays: a
directory's writability is tried by creating and removing a probe file in it (the
permission bits alone do not tell: root passes them on a read-only file system).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from gutree.errors import ConfigError


def _existing_ancestor(path: Path) -> Path:
    """The nearest ancestor of ``path`` that exists (``.`` for a relative path)."""
    for parent in path.parents:
        if parent.exists() or parent.is_symlink():
            return parent
    return Path(path.anchor or ".")


def _writable(path: Path) -> bool:
    """True if a file can be created in the directory ``path`` (tried, then removed)."""
    if not os.access(path, os.W_OK | os.X_OK):
        return False
    try:
        with tempfile.NamedTemporaryFile(dir=path, prefix=".gutree-probe-"):
            pass
    except OSError:
        return False
    return True


def check_out_dir(flag: str, path: Path) -> Path:
    """``path`` if it is a writable directory, or one that can be created; else an error."""
    if path.exists():
        if not path.is_dir():
            raise ConfigError(f"{flag}: {path} exists and is not a directory")
        if not _writable(path):
            raise ConfigError(f"{flag}: directory {path} is not writable")
        return path
    if path.is_symlink():
        raise ConfigError(f"{flag}: {path} is a broken symbolic link")
    ancestor = _existing_ancestor(path)
    if not ancestor.is_dir():
        raise ConfigError(f"{flag}: cannot create directory {path}: {ancestor} is not a directory")
    if not _writable(ancestor):
        raise ConfigError(f"{flag}: cannot create directory {path}: {ancestor} is not writable")
    return path


def check_out_file(flag: str, path: Path) -> Path:
    """``path`` if a file can be written there (its directory exists and is writable)."""
    if path.is_dir():
        raise ConfigError(f"{flag}: {path} is a directory, not a file name")
    parent = path.parent
    if not parent.exists():
        raise ConfigError(f"{flag}: directory {parent} does not exist")
    if not parent.is_dir():
        raise ConfigError(f"{flag}: {parent} is not a directory")
    if not _writable(parent) or (path.exists() and not os.access(path, os.W_OK)):
        raise ConfigError(f"{flag}: {path} is not writable")
    return path


def check_in_file(name: str, path: Path) -> Path:
    """``path`` if it is a readable regular file; else an error naming ``name``."""
    if not path.exists():
        raise ConfigError(f"{name}: no such file {path}")
    if not path.is_file():
        raise ConfigError(f"{name}: {path} is not a regular file")
    if not os.access(path, os.R_OK):
        raise ConfigError(f"{name}: {path} is not readable")
    return path


def read_text(name: str, path: Path) -> str:
    """The UTF-8 text of the file ``path``; one-line errors naming ``name`` otherwise."""
    check_in_file(name, path)
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise ConfigError(f"{name}: {path} is not UTF-8 text") from None
    except OSError as exc:
        raise ConfigError(f"{name}: cannot read {path}: {exc.strerror}") from None
