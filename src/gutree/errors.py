"""Errors shared across gutree.

Every user-facing validation error is a :class:`ValueError` subclass whose message names
the field and the allowed range, so that the CLI can print it as one line.
"""

from __future__ import annotations


class GutreeError(Exception):
    """Base class of gutree's own errors."""


class ConfigError(GutreeError, ValueError):
    """A configuration value is unknown, of the wrong type, or out of its allowed range."""


class SolverError(GutreeError, RuntimeError):
    """A solver could not produce a valid answer (for example, an LP status not optimal)."""


class BackendUnavailableError(GutreeError, ImportError):
    """An optional backend (pygambit, ray, ...) was requested but is not installed."""
