"""MAP equals brute-force enumeration on random trees (issue 3, acceptance 1)."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.tree import GUT, Level, joint_distribution

N_TREES = 500


@pytest.mark.slow
def test_map_equals_brute_force_on_random_trees(kit) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(np.random.SeedSequence(20260313))
    units = mixed = 0
    for t in range(N_TREES):
        shapes = kit.random_shapes(rng)
        # one tree in five uses the authors' simplification on a random non-last level
        children = ["situation"] * len(shapes)
        if t % 5 == 4:
            children[int(rng.integers(0, len(shapes) - 1))] = "row"
        gut = kit.make_gut(seed=t, shapes=shapes, children=children)
        state = float(rng.random())
        paths, probs, n_units, n_mixed = kit.brute_force(gut, state)
        units += n_units
        mixed += n_mixed
        assert n_units == gut.node_count()
        assert probs.sum() == pytest.approx(1.0, abs=1e-9)
        decision = gut.decide(np.array([state]), 1, "map")[0]
        assert decision.path == kit.lexicographic_map(paths, probs), (t, shapes, children)
        assert decision.joint_probability == pytest.approx(probs.max(), rel=1e-9)
        assert decision.map_probability == pytest.approx(probs.max(), rel=1e-9)
        # max-marginals: best complete path through each situation, given the MAP prefix
        for i, step in enumerate(decision.steps):
            assert step.max_marginals is not None
            prefix = decision.path[:i]
            for g, k in np.ndindex(step.max_marginals.shape):
                through = [
                    q for p, q in zip(paths, probs, strict=True) if p[: i + 1] == (*prefix, (g, k))
                ]
                assert step.max_marginals[g, k] == pytest.approx(max(through), rel=1e-9, abs=1e-300)
        # the tree's own enumeration agrees with the oracle path by path
        jd = joint_distribution(gut, np.array([state]))
        assert [tuple(map(tuple, p)) for p in jd.paths.tolist()] == paths
        np.testing.assert_allclose(jd.probabilities, probs, rtol=1e-9, atol=1e-15)
    assert mixed / units >= 0.5, f"only {mixed}/{units} units had mixed equilibria"


def test_compiled_map_paths_are_the_brute_force_and_array_paths(kit) -> None:  # type: ignore[no-untyped-def]
    """``decide_paths`` (the compiled back-up and trace-back of ``tree.map_kernel``) gives,
    state by state, the brute-force MAP path (smallest path among the most probable) and
    the path of ``decide`` (the array code), batched or one state at a time; one tree in
    four has integer payoffs in [-1, 1] (ties and pure saddle points everywhere)."""
    rng = np.random.default_rng(np.random.SeedSequence(20261221))
    ties = 0
    for t in range(60):
        shapes = kit.random_shapes(rng, max_nodes=120)
        children = ["situation"] * len(shapes)
        if t % 3 == 2:
            children[int(rng.integers(0, len(shapes) - 1))] = "row"
        gut = kit.make_gut(seed=t, shapes=shapes, children=children)
        if t % 4 == 3:  # degenerate: the same tree's payoffs cut to -1, 0, 1
            gut = GUT([Level(lv.name, lv.row_labels, lv.col_labels, _rounded(lv.utility),
                             children=lv.children) for lv in gut.levels])  # fmt: skip
        states = rng.random(int(rng.integers(2, 6)))
        batched = gut.decide_paths(states, states.size)
        assert batched.shape == (states.size, len(shapes), 2)
        for b, s in enumerate(states):
            paths, probs, _, _ = kit.brute_force(gut, float(s))
            ties += int(np.sum(probs >= probs.max() * (1 - 1e-12)) > 1)
            expected = kit.lexicographic_map(paths, probs)
            alone = gut.decide_paths(np.array([s]), 1)[0]
            via_decisions = gut.decide(np.array([s]), 1, "map")[0].path
            got = tuple(tuple(int(v) for v in step) for step in batched[b])
            assert got == tuple(tuple(int(v) for v in step) for step in alone) == expected
            assert via_decisions == expected, (t, b)
    assert ties > 0  # the tie rule was exercised


def _rounded(utility):  # type: ignore[no-untyped-def]
    def cut(states, batch_size, paths):  # type: ignore[no-untyped-def]
        return np.clip(np.round(utility(states, batch_size, paths)), -1.0, 1.0)

    return cut
