"""Domains in which GUT is tested (the Explore domain: :mod:`gutree.domain.explore`)."""
