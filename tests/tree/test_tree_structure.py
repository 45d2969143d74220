"""Node counts (the paper's formula), unit paths and the children="row" form."""

from __future__ import annotations

import itertools

import numpy as np
import numpy.typing as npt
import pytest

from gutree.tree import GUT, Level, check_tree, joint_distribution, node_count_formula


def _explicit_count(shapes: list[tuple[int, int]], children: list[str]) -> int:
    """Count units by enumerating the distinct ancestor paths of each level."""
    total = 0
    for i in range(len(shapes)):
        keys = {
            tuple((g, -1 if children[j] == "row" else k) for j, (g, k) in enumerate(prefix))
            for prefix in itertools.product(
                *[itertools.product(range(l_j), range(m_j)) for l_j, m_j in shapes[:i]]
            )
        }
        total += len(keys)
    return total


def test_node_count_matches_paper_formula(kit) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(np.random.SeedSequence(3))
    for _ in range(40):
        shapes = kit.random_shapes(rng, max_nodes=2000)
        gut = kit.make_gut(seed=0, shapes=shapes)
        n = gut.node_count()
        assert (
            n == node_count_formula(shapes) == _explicit_count(shapes, ["situation"] * len(shapes))
        )
        # the paper's equation written out: 1 + l1 m1 + (l1 l2)(m1 m2) + ...
        paper = sum(
            int(np.prod([s[0] for s in shapes[:i]])) * int(np.prod([s[1] for s in shapes[:i]]))
            for i in range(len(shapes))
        )
        assert n == paper
        for i, u_i in enumerate(gut.units_per_level):
            assert gut.unit_paths(i + 1).shape == (u_i, i, 2)  # level i + 1


def test_explore_shape_has_41_units(kit) -> None:  # type: ignore[no-untyped-def]
    shapes = [(2, 2), (3, 3), (3, 2)]
    assert kit.make_gut(0, shapes).node_count() == 41 == 1 + 2 * 2 + (2 * 3) * (2 * 3)
    row = kit.make_gut(0, shapes, children=["row", "row", "row"])
    assert row.node_count() == 1 + 2 + 2 * 3 == _explicit_count(shapes, ["row"] * 3)
    mixed = kit.make_gut(0, shapes, children=["situation", "row", "situation"])
    assert mixed.node_count() == 1 + 4 + 12 == _explicit_count(shapes, ["situation", "row", "x"])


def test_paths_enumerate_children_in_unit_order(kit) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(0, [(2, 3), (2, 2), (2, 2)], children=["situation", "row", "situation"])
    p1, p2 = gut.unit_paths(2), gut.unit_paths(3)
    assert p1.tolist() == [[[g, k]] for g in range(2) for k in range(3)]
    # below a children="row" level the col entry is -1 and there is one child per row
    assert p2.shape == (12, 2, 2)
    assert p2[:, 1, 1].tolist() == [-1] * 12
    assert p2[:, 1, 0].tolist() == [0, 1] * 6
    assert not p2.flags.writeable


def test_row_children_form_decides_and_sums_to_one(kit) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(4, [(2, 2), (3, 2), (2, 3)], children=["row", "row", "situation"])
    check_tree(gut, states=np.zeros(1))
    jd = joint_distribution(gut, np.zeros(1))
    assert jd.probabilities.sum() == pytest.approx(1.0)
    # P(child g reached) = sum_k x_g y_k = x_g: the unit visited at level 2 depends on g only
    for path, units in zip(jd.paths.tolist(), jd.units.tolist(), strict=True):
        assert units[1] == path[0][0]
        assert units[2] == 3 * path[0][0] + path[1][0]
    d = gut.decide_one(np.zeros(1), "map")
    assert d.joint_probability == pytest.approx(jd.probabilities.max())
    assert d.path == jd.most_probable().path


def test_row_children_with_col_dependent_utility_is_rejected() -> None:
    def top(states: object, b: int, paths: npt.NDArray[np.int64]) -> npt.NDArray[np.float64]:
        return np.broadcast_to(np.array([[1.0, 0.0], [0.0, 1.0]]), (b, 1, 2, 2)).copy()

    def cheat(states: object, b: int, paths: npt.NDArray[np.int64]) -> npt.NDArray[np.float64]:
        # reads the col entry of a children="row" level: not allowed
        base = np.array([[2.0, 0.0], [0.0, 1.0]])
        return np.stack([base + p[0, 1] for p in paths])[None].repeat(b, axis=0)

    gut = GUT(
        [
            Level("top", ("a", "b"), ("A", "B"), top, "row"),
            Level("low", ("c", "d"), ("C", "D"), cheat),
        ]
    )
    with pytest.raises(
        ValueError,
        match=r"Level 'low'.utility: payoffs depend on the col entry of level 'top', which has "
        r"children='row' \(they must not\)",
    ):
        check_tree(gut, states=np.zeros(1))


def test_single_level_tree_is_one_game(kit) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(6, [(3, 3)], mixed_bias=1.0)
    assert gut.node_count() == 1
    d = gut.decide_one(np.zeros(1))
    (step,) = d.steps
    jd = joint_distribution(gut, np.zeros(1))
    assert jd.paths.shape == (9, 1, 2)
    assert d.joint_probability == pytest.approx(jd.probabilities.max())
    assert d.joint_probability == pytest.approx(step.row_strategy.max() * step.col_strategy.max())
    g = gut.decide_one(np.zeros(1), "greedy")
    assert g.path == d.path  # one level: MAP and greedy coincide (up to the same tie rule)
