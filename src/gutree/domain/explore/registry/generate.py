"""``python -m gutree.domain.explore.registry.generate [--check] [--docs DIR]``.

Rewrites what is made from the registry as text: the type stub ``fields.pyi`` (beside
``fields.py``) and the generated blocks of the docs pages (``tables.BLOCKS``) under
``--docs`` (default ``docs``, from the repository's root). With ``--check`` it writes
nothing and exits 1 naming every stale file (the tests run the same comparison).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from gutree.domain.explore.registry.registry import REGISTRY, Registry
from gutree.domain.explore.registry.tables import BLOCKS, fill, stub

#: The type stub of ``fields.py``.
STUB = Path(__file__).with_name("fields.pyi")


def expected(docs: Path, registry: Registry = REGISTRY) -> dict[Path, str]:
    """Every generated file and the text it must hold."""
    out = {STUB: stub(registry)}
    for (page, name), make in BLOCKS.items():
        path = docs / page
        out[path] = fill(out.get(path) or path.read_text(encoding="utf-8"), name, make(registry))
    return out


def stale(docs: Path, registry: Registry = REGISTRY) -> list[Path]:
    """The generated files whose text is not what the registry makes."""
    return [
        path
        for path, text in expected(docs, registry).items()
        if not path.exists() or path.read_text(encoding="utf-8") != text
    ]


def main(argv: list[str] | None = None) -> int:
    """The command (module docstring); returns the exit status."""
    parser = argparse.ArgumentParser(prog="python -m gutree.domain.explore.registry.generate")
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 if stale")
    parser.add_argument("--docs", type=Path, default=Path("docs"), help="the docs directory")
    args = parser.parse_args(argv)
    old = stale(args.docs)
    if args.check:
        for path in old:
            print(f"stale: {path} (run {parser.prog})", file=sys.stderr)
        return 1 if old else 0
    for path, text in expected(args.docs).items():
        if path in old:
            path.write_text(text, encoding="utf-8")
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
