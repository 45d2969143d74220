"""MAP cross-checked against pgmpy's VariableElimination.map_query on small chains.

The GUT as a Bayesian network: one variable S_i per level whose values are the situations
(g, k) of a level-i unit (row-major, l_i * m_i values); S_i's CPD depends on the situations
above it (the unit is chosen by the whole path), i.e. parents S_1..S_{i-1}.
"""

from __future__ import annotations

import numpy as np
import pytest
from pgmpy.factors.discrete import TabularCPD
from pgmpy.inference import VariableElimination
from pgmpy.models import DiscreteBayesianNetwork

from gutree.tree import GUT


def _network(gut: GUT, state: np.ndarray) -> DiscreteBayesianNetwork:
    sols = gut.solve_all(state, 1)
    cards = [lv.shape[0] * lv.shape[1] for lv in gut.levels]
    names = [f"S{i + 1}" for i in range(len(cards))]
    edges = [(names[j], names[i]) for i in range(len(cards)) for j in range(i)]
    model = DiscreteBayesianNetwork(edges)
    model.add_nodes_from(names)
    for i, sol in enumerate(sols):
        # columns: parent assignments with the last parent varying fastest (pgmpy's order),
        # which is exactly the tree's unit order for children="situation"
        table = sol.probs[0].reshape(sol.probs.shape[1], cards[i]).T
        assert table.shape[1] == int(np.prod(cards[:i]))
        cpd = TabularCPD(
            names[i],
            cards[i],
            table,
            evidence=names[:i] or None,
            evidence_card=cards[:i] or None,
        )
        model.add_cpds(cpd)
    assert model.check_model()
    return model


@pytest.mark.parametrize(
    ("seed", "shapes"),
    [
        (31, [(2, 2), (2, 3)]),
        (32, [(3, 3), (2, 2)]),
        (33, [(2, 2), (3, 3), (2, 2)]),
        (34, [(2, 3), (2, 2), (3, 2)]),
    ],
)
def test_map_matches_pgmpy_map_query(kit, seed: int, shapes: list[tuple[int, int]]) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(seed=seed, shapes=shapes, mixed_bias=1.0)
    state = np.array([0.25])
    model = _network(gut, state)
    names = [f"S{i + 1}" for i in range(len(shapes))]
    result = VariableElimination(model).map_query(variables=names, show_progress=False)
    d = gut.decide_one(state, "map")
    expected = tuple(divmod(int(result[n]), shapes[i][1]) for i, n in enumerate(names))
    assert d.path == expected
    # and the MAP value equals the joint probability of that assignment in pgmpy's CPDs
    joint = 1.0
    for i, n in enumerate(names):
        values = model.get_cpds(n).get_values()
        cards = [shapes[j][0] * shapes[j][1] for j in range(i)]
        column = int(np.ravel_multi_index([int(result[p]) for p in names[:i]], cards)) if i else 0
        joint *= float(values[int(result[n]), column])
    assert d.joint_probability == pytest.approx(joint, rel=1e-9)
    # the chain really has mixed units (otherwise MAP is trivial)
    assert any(not s.is_pure for s in d.steps)
