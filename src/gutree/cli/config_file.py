"""``--config FILE`` (YAML or TOML) for every command, validated key by key.

An unknown key or an out-of-range value fails with one line naming the key and the allowed
range. Values given on the command line win over the file; the file wins over defaults.
The optional ``explore`` table holds simulator-config overrides (fields of
``ExploreConfig``), validated by ``ExploreConfig.from_dict``.
"""

from __future__ import annotations

import dataclasses
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gutree.cli.paths import read_text
from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.gut.models import DECISION_MODELS
from gutree.errors import ConfigError
from gutree.experiments.backends import Backend, make_backend
from gutree.limits import ALIENS, EXPLORERS

MAX_SEED = 2**63 - 1
#: Explore fields that come from the cells, not from a config file.
CELL_FIELDS = ("n_explorers", "n_aliens", "n_mountains")


@dataclass(frozen=True)
class Key:
    """The type and range of one config key."""

    kind: str  # int, bool, str, choice, int_list, str_list, matrix, explore
    low: int | None = None
    high: int | None = None
    choices: tuple[str, ...] = ()

    def describe(self) -> str:
        """The allowed range in words."""
        if self.kind in ("int", "int_list"):
            what = "an integer" if self.kind == "int" else "a list of integers"
            if self.high is not None:
                return f"{what} in [{self.low}, {self.high}]"
            return f"{what} >= {self.low}"
        if self.kind == "choice":
            return "one of " + ", ".join(self.choices)
        if self.kind == "str_list":
            return "a list of names" + (f" from {', '.join(self.choices)}" if self.choices else "")
        return {
            "bool": "true or false",
            "str": "a string",
            "matrix": "a non-empty list of equal-length rows of numbers",
            "explore": "a table of ExploreConfig fields",
        }[self.kind]

    def _int(self, value: Any) -> bool:
        if isinstance(value, bool) or not isinstance(value, int):
            return False
        if self.low is not None and value < self.low:
            return False
        return self.high is None or value <= self.high

    def check(self, name: str, value: Any) -> Any:
        """Return the value if it fits, else raise a one-line ConfigError."""
        ok = {
            "int": lambda v: self._int(v),
            "bool": lambda v: isinstance(v, bool),
            "str": lambda v: isinstance(v, str) and v != "",
            "choice": lambda v: v in self.choices,
            "int_list": lambda v: isinstance(v, list) and v != [] and all(self._int(x) for x in v),
            "str_list": lambda v: (
                isinstance(v, list)
                and v != []
                and all(isinstance(x, str) and (not self.choices or x in self.choices) for x in v)
            ),
            "matrix": lambda v: _is_matrix(v),
            "explore": lambda v: isinstance(v, dict),
        }[self.kind](value)
        if not ok:
            raise ConfigError(f"config key {name}: must be {self.describe()}, got {value!r}")
        if self.kind == "explore":
            return check_explore_overrides(value)
        return value


def _is_matrix(value: Any) -> bool:
    if not isinstance(value, list) or not value or not all(isinstance(r, list) for r in value):
        return False
    if len({len(r) for r in value}) != 1 or not value[0]:
        return False
    return all(isinstance(v, int | float) and not isinstance(v, bool) for r in value for v in r)


COMMON: dict[str, Key] = {
    "seed": Key("int", 0, MAX_SEED),
    "explore": Key("explore"),
}
RUN: dict[str, Key] = {
    "trials": Key("int", 1, 100_000),
    "out": Key("str"),
    "workers": Key("int", 1, 4096),
    "backend": Key("choice", choices=("local", "ray")),
    "address": Key("str"),
    "quiet": Key("bool"),
}
REPRODUCE = {**COMMON, **RUN, "quick": Key("bool"), "include_learned": Key("bool")}
SWEEP = {
    **COMMON,
    **RUN,
    "explorers": Key("int_list", EXPLORERS.low, EXPLORERS.high),
    "aliens": Key("int_list", ALIENS.low, ALIENS.high),
    "policies": Key("str_list"),
    "alien_policy": Key("str_list"),
    "info": Key("str_list"),
    "mountains": Key("int_list", 0, 16),
    "decision_model": Key("choice", choices=DECISION_MODELS),
}
SIMULATE = {
    **COMMON,
    "explorers": Key("int", EXPLORERS.low, EXPLORERS.high),
    "aliens": Key("int", ALIENS.low, ALIENS.high),
    "policy": Key("str"),
    "alien_policy": Key("str"),
    "info": Key("str"),
    "mountains": Key("int", 0, 16),
}


SOLVE = {
    "payoffs": Key("matrix"),
    "file": Key("str"),
    "row_labels": Key("str_list"),
    "col_labels": Key("str_list"),
    "method": Key("choice", choices=("auto", "pure", "2x2", "support", "lp", "gambit")),
    "json": Key("bool"),
}


def check_explore_overrides(values: Mapping[str, Any]) -> dict[str, Any]:
    """Validate simulator overrides against ``ExploreConfig`` (unknown key, range)."""
    for name in values:
        if name in CELL_FIELDS:
            raise ConfigError(
                f"config key explore.{name}: set by the cells; use --explorers/--aliens/--mountains"
            )
    cls = ExploreConfig
    known = {f.name for f in dataclasses.fields(cls)}
    for name, value in values.items():
        if name not in known:
            raise ConfigError(
                f"config key explore.{name}: unknown; allowed: the fields of ExploreConfig "
                "(docs/explore-domain.md)"
            )
        if not isinstance(value, bool | int | float | str):
            raise ConfigError(f"config key explore.{name}: must be a scalar, got {value!r}")
    cls.from_dict(dict(values))  # raises ConfigError naming the field and its range
    return dict(values)


def read_file(path: Path) -> dict[str, Any]:
    """Parse a YAML (``.yaml``/``.yml``) or TOML (``.toml``) file into a mapping."""
    text = read_text("--config", path)
    suffix = path.suffix.lower()
    try:
        if suffix == ".toml":
            data: Any = tomllib.loads(text)
        elif suffix in (".yaml", ".yml"):
            import yaml

            data = yaml.safe_load(text)
        else:
            raise ConfigError(f"--config: {path} must end in .yaml, .yml or .toml")
    except (tomllib.TOMLDecodeError, ValueError) as exc:
        if isinstance(exc, ConfigError):
            raise
        raise ConfigError(f"--config: cannot parse {path}: {str(exc).splitlines()[0]}") from exc
    except Exception as exc:  # yaml.YAMLError has no common base with ValueError
        raise ConfigError(f"--config: cannot parse {path}: {str(exc).splitlines()[0]}") from exc
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(f"--config: {path} must hold a table of keys, got {type(data).__name__}")
    return data


def load_config(path: Path | None, schema: Mapping[str, Key]) -> dict[str, Any]:
    """The validated keys of ``path`` (empty when ``path`` is None)."""
    if path is None:
        return {}
    data = read_file(path)
    out: dict[str, Any] = {}
    for name, value in data.items():
        key = schema.get(name)
        if key is None:
            raise ConfigError(
                f"config key {name}: unknown; allowed keys: {', '.join(sorted(schema))}"
            )
        out[name] = key.check(name, value)
    return out


def pick(cli: Any, config: Mapping[str, Any], name: str, default: Any) -> Any:
    """The command-line value if given, else the config file's, else the default."""
    if cli is not None:
        return cli
    return config.get(name, default)


def backend_from(
    config: Mapping[str, Any], backend: str | None, workers: int | None, address: str | None
) -> Backend:
    """The run's backend from the command line, else the config file, else local."""
    return make_backend(
        pick(backend, config, "backend", "local"),
        workers=pick(workers, config, "workers", None),
        address=pick(address, config, "address", None),
    )
