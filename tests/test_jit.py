"""The compiled-code cache is keyed on the sources of every compiled module."""

from __future__ import annotations

from pathlib import Path

from numba.core import caching

from gutree import _jit
from gutree.domain.explore.sim import loop
from gutree.domain.explore.sim.rules import combat


def _tree(root: Path) -> None:
    (root / "pkg").mkdir()
    (root / "pkg" / "kernel.py").write_text("@compiled\ndef f(x):\n    return x\n")
    (root / "pkg" / "plain.py").write_text("def g(x):\n    return x\n")


def test_an_edit_to_any_compiled_module_changes_the_digest(tmp_path: Path) -> None:
    _tree(tmp_path)
    before = _jit.digest_of(tmp_path)
    (tmp_path / "pkg" / "plain.py").write_text("def g(x):\n    return x + 1\n")
    assert _jit.digest_of(tmp_path) == before  # not compiled: no effect
    (tmp_path / "pkg" / "kernel.py").write_text("@compiled\ndef f(x):\n    return x + 1\n")
    assert _jit.digest_of(tmp_path) != before


def test_an_edit_to_a_module_whose_values_kernels_fold_in_changes_the_digest(
    tmp_path: Path,
) -> None:
    _tree(tmp_path)
    (tmp_path / "pkg" / "slots.py").write_text("# jit-folded\nSLOTS = ('a', 'b')\n")
    before = _jit.digest_of(tmp_path)
    (tmp_path / "pkg" / "slots.py").write_text("# jit-folded\nSLOTS = ('a', 'new', 'b')\n")
    assert _jit.digest_of(tmp_path) != before
    registry = _jit.PACKAGE_DIR / "domain" / "explore" / "registry"
    for name in ("parameters.py", "registry.py", "build.py"):  # the kernels' vector slots
        assert b"jit-folded" in (registry / name).read_bytes(), name


def test_gutree_kernels_are_stamped_with_the_digest_of_all_compiled_sources() -> None:
    impl = getattr(caching, "CacheImpl", None) or caching._CacheImpl  # type: ignore[attr-defined]
    ours = [c for c in impl._locator_classes if c.__name__.startswith("Gutree")]
    assert ours  # installed before any numba default locator
    assert impl._locator_classes.index(ours[0]) == 0
    fn = combat.fight.py_func
    locator = next(
        loc for c in ours if (loc := c.from_function(fn, fn.__code__.co_filename)) is not None
    )
    stamp = locator.get_source_stamp()
    assert stamp[1] == _jit.sources_digest() == _jit.digest_of(_jit.PACKAGE_DIR)
    # the tick loop is cached with the same digest, so an edit to a rule it calls
    # (combat.py) invalidates the loop's cache entry too
    loop_fn = loop.run_ticks.py_func
    loop_loc = ours[1].from_function(loop_fn, loop_fn.__code__.co_filename)
    assert loop_loc.get_source_stamp()[1] == stamp[1]


def test_functions_outside_gutree_keep_numba_s_own_locators() -> None:
    for c in (getattr(caching, "CacheImpl", None) or caching._CacheImpl)._locator_classes:  # type: ignore[attr-defined]
        if c.__name__.startswith("Gutree"):
            assert c.from_function(test_functions_outside_gutree_keep_numba_s_own_locators,
                                   __file__) is None  # fmt: skip
