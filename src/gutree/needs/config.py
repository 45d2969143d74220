"""`NeedsConfig`: every coefficient of the needs-based utilities, in one frozen record.

Defaults come from ``docs/reference.md`` (the authors' code and the paper's
appendix "The Definitions in Experiments"); every choice the paper leaves open is listed
in ``docs/needs.md`` with its reason.
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

from gutree.errors import ConfigError, check_known_keys

UtilitySign = Literal["minus", "plus"]
AbilityModel = Literal["energy", "energy-hp"]
WRule = Literal["normalise", "squash", "clip", "raw"]
UtilityForm = Literal["closed", "full"]

#: (upper bound of m/n, a2, a3, a4, a5); a band is (previous upper, upper].
DEFAULT_W_BANDS: tuple[tuple[float, float, float, float, float], ...] = (
    (1 / 5, 1.3, 0.5, 0.8, 1.3),
    (1 / 3, 0.3, 0.5, 1.0, 0.8),
    (4 / 9, 1.1, 0.3, 1.3, 0.8),
    (math.inf, 0.9, 0.7, 1.1, 0.6),
)
#: (upper bound of m/n, scale for 1 group, 2 groups, 3 groups).
DEFAULT_AREA_BANDS: tuple[tuple[float, float, float, float], ...] = (
    (1 / 5, 0.3, 0.5, 1.0),
    (1 / 3, 1.3, 0.5, 0.8),
    (math.inf, 1.0, 1.0, 1.0),
)

_CHOICES: dict[str, tuple[str, ...]] = {
    "utility_sign": ("minus", "plus"),
    "ability_model": ("energy", "energy-hp"),
    "w_rule": ("normalise", "squash", "clip", "raw"),
    "utility_form": ("closed", "full"),
}
#: The values utility_sign had when it shared the decision models' names.
_OLD_SIGNS = {"paper": "minus", "authors-code": "plus"}
_POSITIVE = (
    "explorer_gamma",
    "explorer_delta",
    "alien_gamma",
    "alien_delta",
    "a1",
    "speed",
    "phi_explorer",
    "phi_alien",
    "distance_scale",
    "poisson_tol",
)
_NONNEGATIVE = (
    "b1",
    "b2",
    "b3",
    "b11",
    "b12_explorer",
    "b12_alien",
    "b13",
    "c1",
    "rho_explorer",
    "rho_alien",
)


@dataclass(frozen=True)
class NeedsConfig:
    """Coefficients and options of W, E, H and the needs hierarchy.

    Attributes
    ----------
    utility_sign
        ``"minus"`` (default): explorers' payoff is ``-E`` at level 2 and ``-H`` at level
        3 (the paper calls both costs). ``"plus"``: ``+E`` and ``+H``, maximised as
        written, as the authors' code did. (Values of their own, apart from the decision
        models ``paper`` and ``authors-code``; the old values ``"paper"`` and
        ``"authors-code"`` are still read, with a ``DeprecationWarning``.)
    ability_model
        ``"energy"`` (default): ``t = gamma*e``, ``r = delta*e``. ``"energy-hp"``:
        ``r = delta*hp`` (the authors' later Robotarium port).
    w_rule
        How a winning probability above 1 is handled (see :mod:`gutree.needs.winning`).
    pooled
        If true, level 1 uses one W of the members' average abilities (an approximation:
        W is not linear). Default false: the mean of the members' W (the sum divided by n,
        the same strategies and decisions as the sum).
    utility_form
        ``"closed"`` (default; the exact limit) or ``"full"`` (integral and Poisson sums
        to ``poisson_tol``) for E and H inside the Explore GUT.
    """

    utility_sign: UtilitySign = "minus"
    ability_model: AbilityModel = "energy"
    w_rule: WRule = "normalise"
    pooled: bool = False
    utility_form: UtilityForm = "closed"
    # abilities (docs/reference.md, "Ability as a function of energy")
    explorer_gamma: float = 0.0111
    explorer_delta: float = 0.0222
    alien_gamma: float = 0.0107
    alien_delta: float = 0.0143
    # level 1: W
    a1: float = 0.3
    w_bands: tuple[tuple[float, float, float, float, float], ...] = DEFAULT_W_BANDS
    attack_scale: tuple[float, float] = (4 / 3, 2 / 3)  # (attack, defence) under Attack
    defend_scale: tuple[float, float] = (2 / 3, 4 / 3)  # (attack, defence) under Defend
    # level 2: E
    b0: float = 0.0
    b1: float = 1.0
    b2: float = 1.0
    b3: float = 1.0
    b11: float = 3.0
    b12_explorer: float = 1.0
    b12_alien: float = 3.0
    b13: float = 5.0
    speed: float = 10.0
    distance_scale: float = 1.0
    #: f multiplier indexed [explorers' level-1 strategy][aliens' level-1 strategy].
    f_modulation: tuple[tuple[float, float], tuple[float, float]] = (
        (1.0, 5 / 6),
        (1.0, 7 / 6),
    )
    phi_explorer: float = 3.0
    phi_alien: float = 5.0
    # level 3: H
    c0: float = 0.0
    c1: float = 1.0
    rho_explorer: float = 3.0
    rho_alien: float = 1.0
    area_bands: tuple[tuple[float, float, float, float], ...] = DEFAULT_AREA_BANDS
    # full forms
    poisson_tol: float = 1e-13
    # needs hierarchy (fractions of the 100-point HP and energy scales)
    hp_max: float = 100.0
    energy_max: float = 100.0
    safety_threshold: float = 0.10
    basic_threshold: float = 0.10

    def __post_init__(self) -> None:
        old_sign = _OLD_SIGNS.get(self.utility_sign)
        if old_sign is not None:
            warnings.warn(f"NeedsConfig.utility_sign {self.utility_sign!r} is now "
                          f"{old_sign!r} (the decision models keep the names 'paper' and "
                          "'authors-code')", DeprecationWarning, stacklevel=3)  # fmt: skip
            object.__setattr__(self, "utility_sign", old_sign)
        for name, allowed in _CHOICES.items():
            value = getattr(self, name)
            if value not in allowed:
                raise ConfigError(f"NeedsConfig.{name}: must be one of {allowed}, got {value!r}")
        if not isinstance(self.pooled, bool):
            raise ConfigError(f"NeedsConfig.pooled: must be a bool, got {self.pooled!r}")
        for name in _POSITIVE:
            _check_real(name, getattr(self, name), lower=0.0, strict=True)
        for name in _NONNEGATIVE:
            _check_real(name, getattr(self, name), lower=0.0, strict=False)
        for name in ("b0", "c0"):
            _check_real(name, getattr(self, name), lower=-math.inf, strict=False)
        for name in ("hp_max", "energy_max"):
            _check_real(name, getattr(self, name), lower=0.0, strict=True)
        for name in ("safety_threshold", "basic_threshold"):
            value = getattr(self, name)
            _check_real(name, value, lower=0.0, strict=False)
            if value > 1.0:
                raise ConfigError(f"NeedsConfig.{name}: must be in [0, 1], got {value!r}")
        if self.poisson_tol >= 1e-3:
            raise ConfigError(
                f"NeedsConfig.poisson_tol: must be in (0, 1e-3), got {self.poisson_tol!r}"
            )
        _check_bands("w_bands", self.w_bands, 5)
        _check_bands("area_bands", self.area_bands, 4)
        for name in ("attack_scale", "defend_scale"):
            pair = getattr(self, name)
            if not _is_list(pair) or len(pair) != 2:
                raise ConfigError(f"NeedsConfig.{name}: must be a pair, got {pair!r}")
            for v in pair:
                _check_real(name, v, lower=0.0, strict=True)
        fm = self.f_modulation
        if not _is_list(fm) or len(fm) != 2 or any(not _is_list(r) or len(r) != 2 for r in fm):
            raise ConfigError(f"NeedsConfig.f_modulation: must be 2x2, got {fm!r}")
        for row in fm:
            for v in row:
                _check_real("f_modulation", v, lower=0.0, strict=True)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> NeedsConfig:
        """Build a config from a mapping; an unknown key raises `ConfigError`."""
        if not isinstance(data, Mapping):
            raise ConfigError(f"NeedsConfig: expected a mapping, got {type(data).__name__}")
        check_known_keys("NeedsConfig", data, (f.name for f in dataclasses.fields(cls)))
        kwargs: dict[str, Any] = {}
        for key, value in data.items():
            kwargs[key] = _table(key, value) if key in _TABLES else value
        return cls(**kwargs)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready mapping that `from_dict` accepts (an open band's bound is ``"inf"``)."""
        out: dict[str, Any] = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if isinstance(value, tuple):
                value = _finite(value)
            out[f.name] = value
        return out


def _finite(value: Any) -> Any:
    if isinstance(value, tuple):
        return [_finite(v) for v in value]
    if isinstance(value, float) and math.isinf(value):
        return "inf"
    return value


#: The list-valued fields and their shape in words (for one-line errors).
_TABLES: dict[str, str] = {
    "w_bands": "a list of bands, each [upper bound of m/n or 'inf', a2, a3, a4, a5]",
    "area_bands": "a list of bands, each [upper bound of m/n or 'inf', scale for 1, 2, 3 groups]",
    "f_modulation": "a 2x2 list of numbers > 0",
    "attack_scale": "a pair of numbers > 0 (attack, defence)",
    "defend_scale": "a pair of numbers > 0 (attack, defence)",
}


def _is_list(value: Any) -> bool:
    return isinstance(value, list | tuple)


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _table(key: str, value: Any) -> tuple[Any, ...]:
    """A list-valued field read from a file, as tuples; a wrong shape names the field."""
    bad = ConfigError(f"NeedsConfig.{key}: must be {_TABLES[key]}, got {value!r}")
    if not _is_list(value):
        raise bad
    if key in ("attack_scale", "defend_scale"):
        if not all(_is_number(v) for v in value):
            raise bad
        return tuple(float(v) for v in value)
    if not all(_is_list(row) for row in value):
        raise bad
    if key == "f_modulation":
        if not all(_is_number(v) for row in value for v in row):
            raise bad
        return tuple(tuple(float(v) for v in row) for row in value)
    return tuple(tuple(_band_number(key, v) for v in row) for row in value)


def _band_number(key: str, value: Any) -> float:
    if value == "inf":
        return math.inf
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ConfigError(
            f"NeedsConfig.{key}: band entries must be numbers or 'inf', got {value!r}"
        )
    return float(value)


def _check_real(name: str, value: Any, *, lower: float, strict: bool) -> None:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ConfigError(f"NeedsConfig.{name}: must be a finite number, got {value!r}")
    if (strict and value <= lower) or (not strict and value < lower):
        sign = ">" if strict else ">="
        raise ConfigError(f"NeedsConfig.{name}: must be {sign} {lower:g}, got {value!r}")


def _check_bands(name: str, bands: tuple[tuple[float, ...], ...], width: int) -> None:
    if not _is_list(bands) or len(bands) == 0:
        raise ConfigError(f"NeedsConfig.{name}: must have at least one band, got {bands!r}")
    previous = 0.0
    for band in bands:
        if not _is_list(band) or len(band) != width or not all(_is_number(v) for v in band):
            raise ConfigError(f"NeedsConfig.{name}: each band needs {width} numbers, got {band!r}")
        upper = band[0]
        if not upper > previous:
            raise ConfigError(f"NeedsConfig.{name}: band upper bounds must increase, got {bands!r}")
        previous = upper
        for v in band[1:]:
            if not (math.isfinite(v) and v > 0):
                raise ConfigError(f"NeedsConfig.{name}: coefficients must be > 0, got {band!r}")
    if not math.isinf(previous):
        raise ConfigError(f"NeedsConfig.{name}: the last band must be open (upper bound inf)")
