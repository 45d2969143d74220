"""Text made from a registry: the docs' parameter, world and free-scale tables, and the
type stub of ``fields.py``.

Each docs table is a *block* of a docs page, between the lines
``<!-- generated: NAME -->`` and ``<!-- end: NAME -->``; :func:`fill` puts a block's text
there. :data:`BLOCKS` says which page holds which block. ``python -m
gutree.domain.explore.registry.generate`` rewrites them all (and the stub), and
``tests/domain/explore/test_registry.py`` fails when one is stale.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from fractions import Fraction

from gutree.domain.explore.registry.parameter import Parameter, Value
from gutree.domain.explore.registry.parameters import SECTIONS
from gutree.domain.explore.registry.registry import Registry
from gutree.domain.explore.registry.world import Free, World

GENERATE = "python -m gutree.domain.explore.registry.generate"


def show(value: Value) -> str:
    """A value as the docs write it (``true``, ``centre``, ``240``, ``0.2964``, ``4/3``)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return value
    if isinstance(value, int) or float(value).is_integer():
        return str(int(value))
    text = repr(float(value))
    fraction = Fraction(value).limit_denominator(12)
    if len(text) > 8 and float(fraction) == value:
        return f"{fraction.numerator}/{fraction.denominator}"
    return text


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def _read_by(p: Parameter) -> str:
    kernels = f"kernels ({', '.join(p.vectors)})" if p.vectors else ""
    return "; ".join(t for t in (kernels, p.read_by) if t)


def parameter_tables(registry: Registry) -> str:
    """One table per section: every parameter, its value in each world, what it may be,
    its unit, who reads it and its source."""
    worlds = registry.worlds
    head = " | ".join(
        f"{w.name}{' (default)' if w.name == registry.default_world else ''}" for w in worlds
    )
    lines: list[str] = []
    for section in SECTIONS:
        members = [p for p in registry.parameters if p.section == section]
        if not members:
            continue
        lines += [f"### {section}", "", f"| field | {head} | allowed | unit | read by | source / "
                  "reason |", "|---" * (len(worlds) + 5) + "|"]  # fmt: skip
        if section == SECTIONS[0]:
            names = ", ".join(w.name for w in worlds)
            lines.append(f"| `world` | {' | '.join(w.name for w in worlds)} | one of {names} | "
                         "| the config | the world the other fields come from (\"World "
                         "versions\") |")  # fmt: skip
        for p in members:
            values = " | ".join(show(w.resolved(registry.parameters)[p.name]) for w in worlds)
            lines.append(f"| `{p.name}` | {values} | {_cell(p.allowed())} | {p.unit} | "
                         f"{_cell(_read_by(p))} | {_cell(p.source)} |")  # fmt: skip
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"


def _world_section(world: World, registry: Registry) -> list[str]:
    default = " (the default)" if world.name == registry.default_world else ""
    base = "the registry's defaults" if world.base is None else world.base.name
    lines = [f"#### {world.name}{default}", "", f"{world.card} Base: {base}.", ""]
    lines += ["| change | value | why |", "|---|---|---|"]
    for change in world.own_changes():
        lines.append(f"| `{change.name}` | {show(change.value)} | {_cell(change.why)} |")
    names = ", ".join(f"`{s.name}`" for s in world.free_scales())
    lines += ["", f"Free scales: {names} (`docs/calibration.md`).", ""]
    return lines


def world_tables(registry: Registry) -> str:
    """Each world: its card, its base and every change it declares, with its reason."""
    lines: list[str] = []
    for world in registry.worlds:
        lines += _world_section(world, registry)
    return "\n".join(lines).rstrip() + "\n"


def _scale_row(scale: Free, world: World, registry: Registry) -> str:
    box = registry.box(scale)
    assert box is not None  # the registry checks every free scale has one
    values = world.resolved(registry.parameters)
    if scale.per_unit:
        sets = (
            ", ".join(f"`{n}`" for n, _ in scale.per_unit) + " = their lengths at scale 1 "
            "times the scale"
        )
        first, unit = scale.per_unit[0]
        value = show(round(float(values[first]) / unit, box.digits))
        kind = f"continuous, {box.digits} decimals"
    else:
        p = registry.by_name[scale.name]
        sets = f"`{p.name}` ({p.unit})" if p.unit else f"`{p.name}`"
        value = show(values[p.name])
        kind = "integer" if p.kind is int else f"continuous, {box.digits} decimals"
    bounds = f"[{show(box.low)}, {show(box.high)}]"
    if box.grid:
        bounds += f"; grid {', '.join(map(str, box.grid))}"
    return f"| `{scale.name}` | {sets} | {bounds} | {value} | {kind} | {_cell(box.why)} |"


def scale_tables(registry: Registry) -> str:
    """Each world's free scales: what each sets, its box, its value in the world, its
    kind and why the paper leaves it free."""
    lines: list[str] = []
    for world in registry.worlds:
        scales = world.free_scales()
        if not scales:
            continue
        default = " (the default world)" if world.name == registry.default_world else ""
        lines += [f"### {world.name}{default}", "", "| scale | sets | box | value | kind | "
                  "why it is free |", "|---|---|---|---|---|---|"]  # fmt: skip
        lines += [_scale_row(s, world, registry) for s in scales]
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"


def stub(registry: Registry) -> str:
    """The type stub of ``fields.py`` (what mypy reads for the generated classes)."""
    fields = "\n".join(f"    {p.name}: {p.kind.__name__} = ..." for p in registry.parameters)
    sim = "\n".join(f"    {s}: float" for s in registry.slots("sim"))
    env = "\n".join(f"    {s}: float" for s in registry.slots("env"))
    return f"""# Generated from the registry by `{GENERATE}`: do not edit.
from dataclasses import dataclass
from typing import NamedTuple

@dataclass(frozen=True)
class ConfigFields:
    world: str = ...
{fields}

class Params(NamedTuple):
{sim}

class EnvParams(NamedTuple):
{env}

INDEX: Params
Q: EnvParams
"""


#: (docs page, block name) -> the function that makes the block's text.
BLOCKS: dict[tuple[str, str], Callable[[Registry], str]] = {
    ("explore-domain.md", "parameters"): parameter_tables,
    ("explore-domain.md", "worlds"): world_tables,
    ("calibration.md", "free-scales"): scale_tables,
}


def fill(page: str, name: str, text: str) -> str:
    """``page`` with block ``name`` holding ``text`` (a ValueError if the page has no
    such block)."""
    pattern = re.compile(
        rf"(<!-- generated: {re.escape(name)} .*?-->\n)(.*?)(<!-- end: {re.escape(name)} -->)",
        re.DOTALL,
    )
    if not pattern.search(page):
        raise ValueError(f"no generated block {name!r} in the page")
    return pattern.sub(lambda m: m.group(1) + "\n" + text + "\n" + m.group(3), page, count=1)


def block_marker(name: str) -> str:
    """The lines that open and close an empty block ``name`` (to add one to a page)."""
    return f"<!-- generated: {name} ({GENERATE}) -->\n<!-- end: {name} -->"


__all__ = ["BLOCKS", "GENERATE", "block_marker", "fill", "parameter_tables", "scale_tables",
           "show", "stub", "world_tables"]  # fmt: skip
