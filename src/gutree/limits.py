"""Team-size limits, defined once for ``ExploreConfig``, config files and CLI flags.

A team of more than :data:`MAX_EXPLORERS` explorers (or :data:`MAX_ALIENS` aliens) is
refused everywhere with the same range in the message; ``docs/experiments.md`` ("Bad
input") says where the bound comes from.
"""

from __future__ import annotations

from dataclasses import dataclass

from gutree.errors import ConfigError

MIN_EXPLORERS = 1
MAX_EXPLORERS = 5000
MIN_ALIENS = 1
MAX_ALIENS = 5000


@dataclass(frozen=True)
class Limit:
    """An inclusive integer range ``[low, high]``."""

    low: int
    high: int

    def describe(self) -> str:
        """The range in words, e.g. ``"an integer in [1, 5000]"``."""
        return f"an integer in [{self.low}, {self.high}]"

    def contains(self, value: object) -> bool:
        """True for an ``int`` (not a ``bool``) inside the range."""
        return (
            isinstance(value, int)
            and not isinstance(value, bool)
            and self.low <= value <= self.high
        )

    def check(self, name: str, value: object) -> int:
        """``value`` if it lies in the range, else a one-line ``ConfigError`` naming ``name``."""
        if not self.contains(value):
            raise ConfigError(f"{name}: must be {self.describe()}, got {value!r}")
        return value  # type: ignore[return-value]


EXPLORERS = Limit(MIN_EXPLORERS, MAX_EXPLORERS)
ALIENS = Limit(MIN_ALIENS, MAX_ALIENS)
