"""Errors shared across gutree.

Every user-facing validation error is a :class:`ValueError` subclass whose message names
the field and the allowed range, so that the CLI can print it as one line.
"""

from __future__ import annotations

from collections.abc import Iterable


class GutreeError(Exception):
    """Base class of gutree's own errors."""


class ConfigError(GutreeError, ValueError):
    """A configuration value is unknown, of the wrong type, or out of its allowed range."""


class SolverError(GutreeError, RuntimeError):
    """A solver could not produce a valid answer (for example, an LP status not optimal)."""


class BackendUnavailableError(GutreeError, ImportError):
    """An optional backend (pygambit, ray, ...) was requested but is not installed."""


def check_known_keys(owner: str, keys: Iterable[str], allowed: Iterable[str]) -> None:
    """Raise :class:`ConfigError` if ``keys`` holds a key not in ``allowed``.

    The one rule of every frozen config's ``from_dict``: an unknown key is an error, never
    a warning; the message names the keys and lists the allowed ones.
    """
    known = set(allowed)
    unknown = sorted(set(keys) - known, key=str)
    if unknown:
        raise ConfigError(f"{owner}: unknown key(s) {unknown}; allowed keys are {sorted(known)}")
