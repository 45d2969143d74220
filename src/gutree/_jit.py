"""``compiled``: gutree's numba decorator, whose on-disk cache cannot go stale.

numba's ``cache=True`` keys a cached function on its own file's timestamp only: after an
edit to a module it *calls* (a rule of the tick loop, say), the cache keeps running the
old code until ``__pycache__/*.nb[ic]`` is deleted by hand. Functions decorated with
:func:`compiled` are cached the same way and in the same places (``__pycache__`` beside
the source, or ``NUMBA_CACHE_DIR``), but their index is stamped with a digest of the
sources of *every* gutree module that compiles code or holds values that compiled code
folds in as constants (the parameter registry's vector slots, the codes, the counters:
such a module says ``jit-folded``) (:func:`sources_digest`), so an edit to any of them
invalidates every entry at the next load. ``python -m
gutree.warmup`` still compiles and stores the kernels once, at install.

The stamp is added by cache locators (numba's ``_CacheLocator`` interface, the one it
uses to find a function's cache directory) that answer only for files inside the
gutree package; numba's own locators keep serving every other function.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from functools import cache
from pathlib import Path
from typing import Any, overload

import numba
from numba.core import caching

PACKAGE_DIR = Path(__file__).resolve().parent
#: Markers of a module whose source the cache is keyed on: one that compiles code (the
#: decorator's name, as used), or one whose values compiled code folds in (say so in it).
_MARKERS = (b"@compiled", b"jit-folded")


def digest_of(root: Path) -> str:
    """sha256 over the path and bytes of every ``*.py`` under ``root`` that uses
    :func:`compiled` or says ``jit-folded`` (other modules do not change compiled code)."""
    h = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        data = path.read_bytes()
        if any(marker in data for marker in _MARKERS):
            h.update(str(path.relative_to(root)).encode())
            h.update(data)
    return h.hexdigest()


@cache
def sources_digest() -> str:
    """:func:`digest_of` the installed gutree package (computed once a process)."""
    return digest_of(PACKAGE_DIR)


def _ours(py_file: str) -> bool:
    try:
        Path(py_file).resolve().relative_to(PACKAGE_DIR)
    except ValueError:
        return False
    return True


def _keyed(base: Any) -> type:
    """A subclass of numba locator ``base`` for gutree files, stamped with the digest."""

    def get_source_stamp(self: Any) -> Any:
        return (base.get_source_stamp(self), sources_digest())

    def from_function(cls: Any, py_func: Any, py_file: str) -> Any:
        if not _ours(py_file):
            return None
        return base.from_function.__func__(cls, py_func, py_file)

    klass = type(
        f"Gutree{base.__name__.lstrip('_')}",
        (base,),
        {"get_source_stamp": get_source_stamp, "from_function": classmethod(from_function)},
    )
    return klass


def _numba(name: str) -> Any:
    # numba >= 0.60 dropped the leading underscore of these names
    return getattr(caching, name, None) or getattr(caching, "_" + name)


@cache
def _install_locators() -> None:
    impl = _numba("CacheImpl")
    bases = [_numba(n) for n in ("UserProvidedCacheLocator", "InTreeCacheLocator",
                                 "UserWideCacheLocator")]  # fmt: skip
    impl._locator_classes[:0] = [_keyed(b) for b in bases]


@overload
def compiled(func: Callable[..., Any]) -> Any: ...
@overload
def compiled(*, inline: str) -> Callable[[Callable[..., Any]], Any]: ...
def compiled(func: Callable[..., Any] | None = None, **options: Any) -> Any:
    """``numba.njit(cache=True, **options)`` with the source-keyed cache.

    Use as ``@compiled`` or ``@compiled(inline="always")``. Like numba's dispatchers, the
    result is typed ``Any`` for mypy.
    """
    _install_locators()
    if func is None:
        return lambda f: numba.njit(cache=True, **options)(f)
    return numba.njit(cache=True, **options)(func)
