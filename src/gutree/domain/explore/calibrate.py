"""Deprecated path (gutree 0.2): moved to gutree.experiments.calibrate."""

from gutree.domain.explore._moved import moved

moved(__name__, "gutree.experiments.calibrate")

if __name__ == "__main__":
    main()  # type: ignore[name-defined]  # noqa: F821
