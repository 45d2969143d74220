"""Deprecated path (gutree 0.2): moved to contract, baselines and codes."""

from gutree.domain.explore._moved import moved

moved(
    __name__,
    "gutree.domain.explore.contract",
    "gutree.domain.explore.baselines",
    "gutree.domain.explore.codes",
)
