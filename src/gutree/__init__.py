"""gutree: the Game-theoretic Utility Tree (GUT).

Cooperative multi-agent decisions in adversarial environments, computed as a tree of
small zero-sum games whose equilibria are chained like a Bayesian network
(Yang & Parasuraman, "A Game-theoretic Utility Network for Cooperative Multi-Agent
Decisions in Adversarial Environments").

Layers, one sub-package each:

- ``gutree.games``: the zero-sum game engine (pure saddle points, exact small games, LP).
- ``gutree.tree``: the domain-free GUT (units, conditional probabilities, MAP decision).
- ``gutree.needs``: needs-based utilities (winning probability, energy and HP costs).
- ``gutree.domain.explore``: the Explore domain simulator (Explorers vs Aliens).
- ``gutree.policies``: the paper's explorer and alien policies and information models.
- ``gutree.experiments``: trials, sweeps, records, tables, figures and reports.
- ``gutree.render``: replays.
- ``gutree.cli``: the ``gutree`` command.
"""

__version__ = "0.1.0"

__all__ = ["__version__"]
