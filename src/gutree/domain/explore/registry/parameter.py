"""One record per world parameter: :class:`Parameter`, and how a value is checked.

A record says everything about one parameter of the Explore domain: its type and default,
what values it may take (bounds, possibly another parameter's value, or a list of
choices), its unit, its source, which of the kernels' vectors hold it, and its
calibration box when it is a free scale. The config's fields, defaults and checks, the
kernels' vectors, the calibration's boxes and the docs tables are all made from these
records (:mod:`.parameters`, ``docs/extending.md``).

Every failed check is one line, ``ExploreConfig.<name>: must be <rule>, got <value>``:
:meth:`Parameter.type_rule` and :meth:`Parameter.range_rule` say what ``<rule>`` is.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

#: A parameter's value.
Value = bool | int | float | str
#: The values of a world, by parameter name.
Values = Mapping[str, Value]
#: A relation a bound cannot say (e.g. "with bodies, at least two body radii"): the rule
#: broken (the text after "must be"), or None when the values keep it.
Check = Callable[[Values], str | None]
#: The vectors of the compiled kernels a parameter can be copied into.
VECTORS = ("sim", "env")
#: The types a parameter can have.
KINDS: tuple[type, ...] = (bool, int, float, str)


@dataclass(frozen=True)
class Ref:
    """A bound that is another parameter's value times ``factor`` (``text`` names it in
    the error, e.g. ``map_height / 2``)."""

    name: str
    factor: float = 1.0
    text: str = ""

    def value(self, values: Values) -> float:
        """The bound, given the other values."""
        return float(values[self.name]) * self.factor

    def describe(self, values: Values | None) -> str:
        """``"map_width = 240.0"``: the bound's name and its value (None: the name)."""
        if values is None:
            return self.text or self.name
        other = values[self.name]
        shown = other if self.factor == 1.0 else float(other) * self.factor
        return f"{self.text or self.name} = {shown}"


Bound = float | Ref | None


@dataclass(frozen=True)
class Box:
    """The calibration box of a free scale (``docs/calibration.md``, "The free scales").

    ``low``, ``high``: the bounds of the fit (inclusive, inside the parameter's own
    bounds); ``grid``: the values an integer scale's outer loop tries (default: the
    world's value alone); ``digits``: decimals a continuous value is rounded to; ``why``:
    why the paper leaves it free.
    """

    low: float
    high: float
    grid: tuple[int, ...] = ()
    digits: int = 4
    why: str = ""


@dataclass(frozen=True)
class Parameter:
    """One parameter of the Explore domain (module docstring).

    Parameters
    ----------
    name
        The config field's name (also its name in the kernels' vectors, the CLI's
        ``--config`` files and the records).
    kind
        ``bool``, ``int``, ``float`` or ``str``; a float also takes an ``int``.
    default
        The value every world has unless it declares another (``worlds.py``). A rule
        switch's default turns its rule off, so a world that does not name a rule does
        not play it.
    unit
        What a value counts (``"map units"``, ``"ticks"``, ...); ``""`` for a flag.
    source
        Where the value comes from: ``P-Exp`` (the paper) ... ``Ours`` (a choice where
        the paper is silent, with its reason); the abbreviations are those of
        ``docs/explore-domain.md``.
    section
        The docs table it is listed in.
    low, high
        Bounds: a number, a :class:`Ref` to an earlier parameter, or None (none).
    open_low, open_high
        Whether a bound is excluded (``> 0``) rather than included (``>= 0``).
    choices
        A ``str`` parameter's allowed values.
    rule
        The text after "must be" in an error, when the one made from the bounds would
        not say enough (e.g. ``"0, 1 or 2 (the paper's scenarios)"``).
    note
        Added in brackets after the rule made from the bounds.
    vectors
        The kernels' vectors that hold it (``"sim"``: the tick loop's, ``"env"``: the
        env's); empty when no kernel reads it.
    read_by
        Who reads it when no kernel does (the docs table's column; a record with neither
        ``vectors`` nor ``read_by`` is refused).
    free
        Its calibration box when it is a free scale of some world.
    switch
        A rule switch: worlds turn it on in their ``rules`` (``worlds.py``).
    layout
        A length of the start layout (scaled together by ``ExploreConfig.for_teams`` and
        by explore_v0's map scale).
    checks
        Relations with other parameters that bounds cannot say.
    """

    name: str
    kind: type
    default: Value
    unit: str
    source: str
    section: str
    low: Bound = None
    high: Bound = None
    open_low: bool = False
    open_high: bool = False
    choices: tuple[str, ...] = ()
    rule: str = ""
    note: str = ""
    vectors: tuple[str, ...] = ()
    read_by: str = ""
    free: Box | None = None
    switch: bool = False
    layout: bool = False
    checks: tuple[Check, ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise TypeError(f"parameter {self.name}: kind must be one of {KINDS}")
        if self.kind is str and not self.choices:
            raise TypeError(f"parameter {self.name}: a str parameter needs its choices")
        if not self.vectors and not self.read_by:
            raise TypeError(f"parameter {self.name}: say who reads it (vectors or read_by)")
        if any(v not in VECTORS for v in self.vectors):
            raise TypeError(f"parameter {self.name}: vectors must be among {VECTORS}")
        if self.vectors and self.kind is str:
            raise TypeError(f"parameter {self.name}: a kernel vector holds numbers only")

    # ------------------------------------------------------------------- the checks
    def type_rule(self) -> str:
        """What a value of the wrong type is told it must be."""
        if self.kind is bool:
            return "true or false"
        if self.kind is str:
            return f"one of {', '.join(self.choices)}"
        if self.kind is int:
            if self.rule:
                return self.rule
            if self.high is not None:
                return self._noted(f"an integer in [{_num(self.low)}, {_num(self.high)}]")
            return f"an integer >= {_num(self.low)}"
        return "a finite number"

    def has_type(self, value: object) -> bool:
        """Whether ``value`` is of the parameter's type (a float also takes an int; a bool
        is never a number; a float must be finite)."""
        if self.kind is bool:
            return isinstance(value, bool)
        if isinstance(value, bool):
            return False
        if self.kind is str:
            return isinstance(value, str) and value in self.choices
        if self.kind is int:
            return isinstance(value, int)
        return isinstance(value, int | float)

    def type_error(self, value: object) -> str | None:
        """The rule ``value`` breaks by its type alone (None if it has the type)."""
        if not self.has_type(value):
            return self.type_rule()
        if isinstance(value, float) and not math.isfinite(value):
            return "finite"
        return None

    def range_rule(self, values: Values | None) -> str:
        """What an out-of-range value is told it must be (the other values give the
        bounds that are :class:`Ref`; None: the bounds by name, for the docs)."""
        if self.rule:
            return self.rule
        if self.kind is int and self.high is not None:
            return self.type_rule()
        low, high = self.low, self.high
        if high is None:
            return self._noted(f"{'>' if self.open_low else '>='} {_show(low, values)}")
        if low is None:
            return self._noted(f"{'<' if self.open_high else '<='} {_show(high, values)}")
        left, right = "(" if self.open_low else "[", ")" if self.open_high else "]"
        return self._noted(f"in {left}{_show(low, values)}, {_show(high, values)}{right}")

    def range_error(self, values: Values) -> str | None:
        """The rule this parameter's value in ``values`` breaks by its bounds (None if
        within them); ``values`` must hold values of the right types."""
        value = float(values[self.name])
        low, high = _bound(self.low, values), _bound(self.high, values)
        below = low is not None and (value <= low if self.open_low else value < low)
        above = high is not None and (value >= high if self.open_high else value > high)
        return self.range_rule(values) if below or above else None

    def relation_error(self, values: Values) -> str | None:
        """The first of its :attr:`checks` that ``values`` break (None if none)."""
        for check in self.checks:
            broken = check(values)
            if broken is not None:
                return broken
        return None

    def _noted(self, text: str) -> str:
        return f"{text} ({self.note})" if self.note else text

    def allowed(self) -> str:
        """The values it may take, in words (the docs tables)."""
        if self.kind in (bool, str) or not self.has_bounds:
            return self.type_rule()
        if self.kind is int:
            return (
                self.type_rule()
                if self.rule or self.high is not None
                else (f"an integer {self.range_rule(None)}")
            )
        return f"a number {self.range_rule(None)}"

    @property
    def has_bounds(self) -> bool:
        """Whether the parameter is a number with a bound."""
        return self.kind in (int, float) and (self.low is not None or self.high is not None)


def _num(x: Bound) -> str:
    return f"{x:g}" if isinstance(x, int | float) else str(x)


def _show(bound: Bound, values: Values | None) -> str:
    return bound.describe(values) if isinstance(bound, Ref) else _num(bound)


def _bound(bound: Bound, values: Values) -> float | None:
    if bound is None:
        return None
    return bound.value(values) if isinstance(bound, Ref) else float(bound)


__all__ = ["KINDS", "VECTORS", "Bound", "Box", "Check", "Parameter", "Ref", "Value", "Values"]
