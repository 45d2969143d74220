"""The parameter registry: everything is made from its records, and each is written once.

- A parameter added to a temporary world through the registry alone reaches the config
  (its default, its one-line error), the kernel vector, the calibration box and the docs
  tables, with no other edit.
- For every registered parameter, a value outside its bounds or of the wrong type is one
  error line naming it, through ``ExploreConfig.from_dict`` and through a ``--config``
  file on the command line (hypothesis).
- The generated files (the type stub, the docs tables) are what the registry makes.
- Every default of a world parameter is written once in ``src`` (the registry), and the
  worlds are declarations: a config knows its world because it was made from it.
"""

from __future__ import annotations

import ast
import json
import math
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gutree.domain.explore import ExploreConfig
from gutree.domain.explore.config import config_class
from gutree.domain.explore.registry import REGISTRY, Box, Change, Free, Parameter, Registry, World
from gutree.domain.explore.registry.generate import stale
from gutree.domain.explore.registry.parameter import Ref
from gutree.domain.explore.registry.parameters import PARAMETERS, SIM_DERIVED
from gutree.domain.explore.registry.tables import parameter_tables, scale_tables, stub
from gutree.domain.explore.registry.worlds import DECLARED, EXPLORE_V1
from gutree.domain.explore.sim.params import pack_params
from gutree.errors import ConfigError
from gutree.experiments.calibration.scales import world_scales
from gutree.needs.config import NeedsConfig
from helpers.cli import assert_one_line_error, run_cli

ROOT = Path(__file__).resolve().parents[3]
SRC = ROOT / "src" / "gutree"
REGISTRY_DIR = SRC / "domain" / "explore" / "registry"
DEFAULTS = REGISTRY.values(REGISTRY.default_world)
#: Parameters the cells set: a config file gives them as these keys, not in ``explore``.
CELL_KEYS = {"n_explorers": "explorers", "n_aliens": "aliens", "n_mountains": "mountains"}


def test_the_generated_files_are_what_the_registry_makes() -> None:
    assert stale(ROOT / "docs") == [], "run python -m gutree.domain.explore.registry.generate"


# --------------------------------------------------- a parameter through the registry alone
MISS = Parameter(
    "defend_miss", float, 0.0, "", "Ours: an example (docs/extending.md)", "Rule switches",
    low=0.0, high=1.0, open_high=True, vectors=("sim",), free=Box(0.0, 0.5, digits=3, why="x"),
)  # fmt: skip
TRIAL_WORLD = World(
    "explore_test",
    "explore_v1 with hits that miss in Defend.",
    base=EXPLORE_V1,
    values=(Change("defend_miss", 0.25, "Ours: the example's value"),),
    free=(Free("defend_miss"),),
)


def _with_miss() -> Registry:
    return Registry((*PARAMETERS, MISS), (*DECLARED, TRIAL_WORLD), "explore_v1", SIM_DERIVED)


def test_a_parameter_added_to_the_registry_alone_reaches_everything() -> None:
    registry = _with_miss()
    config = config_class(registry)
    assert config().defend_miss == 0.0  # type: ignore[attr-defined]  # the default world's
    cfg = config.from_world("explore_test")
    assert cfg.world == "explore_test" and cfg.defend_miss == 0.25  # type: ignore[attr-defined]
    assert cfg.differences() == {} and cfg.replace(defend_miss=0.5).differences() == {
        "defend_miss": 0.5
    }
    with pytest.raises(ConfigError, match=r"^ExploreConfig\.defend_miss: must be in \[0, 1\), "
                       r"got 1\.5$"):  # fmt: skip
        config.from_dict({"defend_miss": 1.5})
    with pytest.raises(ConfigError, match=r"^ExploreConfig\.defend_miss: must be a finite"):
        config.from_dict({"defend_miss": "often"})
    slots = registry.slots("sim")
    vector = pack_params(cfg, slots)
    assert vector[slots.index("defend_miss")] == 0.25
    assert vector[slots.index("step_length")] == cfg.step_length
    (scale,) = [s for s in world_scales(TRIAL_WORLD, registry) if s.name == "defend_miss"]
    assert (scale.low, scale.high, scale.default, scale.digits) == (0.0, 0.5, 0.25, 3)
    assert [s.name for s in world_scales(TRIAL_WORLD, registry)] == [
        "step_length", "attack_period", "disengage_fraction", "defend_miss",
    ]  # fmt: skip
    row = next(r for r in parameter_tables(registry).splitlines() if "`defend_miss`" in r)
    assert row.startswith("| `defend_miss` | 0 | 0 | 0 | 0.25 | a number in [0, 1) |")
    assert "Ours: an example" in row and "kernels (sim)" in row
    assert "| `defend_miss` | `defend_miss` | [0, 0.5] | 0.25 |" in scale_tables(registry)
    assert "    defend_miss: float = ..." in stub(registry)
    assert "defend_miss" not in ExploreConfig.__dataclass_fields__  # gutree's own is untouched


def test_the_registry_refuses_a_bad_declaration() -> None:
    cases = [
        ((*PARAMETERS, MISS), (*DECLARED, World("w", "", values=(Change("nope", 1, ""),))),
         "nope is not a parameter"),
        (PARAMETERS, (*DECLARED, World("w", "", values=(Change("bodies", True, ""),))),
         "bodies belongs in its rules"),
        (PARAMETERS, (*DECLARED, World("w", "", values=(Change("step_length", -1.0, ""),))),
         "world w: ExploreConfig.step_length: must be > 0, got -1.0"),
        (PARAMETERS, (*DECLARED, World("w", "", free=(Free("step_length", Box(-1, 1)),))),
         "its box [-1, 1] leaves the parameter's bounds"),
        (PARAMETERS, (*DECLARED, World("w", "", free=(Free("n_aliens"),))), "has no box"),
    ]  # fmt: skip
    for parameters, worlds, message in cases:
        with pytest.raises(TypeError, match=message.replace("[", r"\[").replace("]", r"\]")):
            Registry(parameters, worlds, "explore_v1", SIM_DERIVED)


# ------------------------------------------------------------ bad values, named, one line
def _bound(bound: float | Ref | None) -> float | None:
    return bound.value(DEFAULTS) if isinstance(bound, Ref) else bound


def bad_values(p: Parameter) -> st.SearchStrategy[object]:
    """Values of the wrong type for ``p``, or outside its bounds (in the default world)."""
    words = st.text("abcxyz_ ", min_size=1, max_size=6)
    if p.kind is bool:
        return st.one_of(st.sampled_from([0, 1, 0.5]), words)
    if p.kind is str:
        return st.one_of(
            st.integers(-5, 5), st.booleans(), words.filter(lambda w: w not in p.choices)
        )
    wrong: list[st.SearchStrategy[object]] = [words, st.booleans()]
    if p.kind is int:
        wrong.append(st.floats(-1e6, 1e6).filter(lambda x: not float(x).is_integer()))
    else:
        wrong.append(st.sampled_from([math.nan, math.inf, -math.inf]))
    low, high = _bound(p.low), _bound(p.high)
    if low is not None:
        if p.kind is int:
            wrong.append(st.integers(int(low) - 10**6, int(low) - 1))
        else:
            wrong.append(st.floats(low - 1e6, low, exclude_max=not p.open_low))
    if high is not None:
        if p.kind is int:
            wrong.append(st.integers(int(high) + 1, int(high) + 10**6))
        else:
            wrong.append(st.floats(high, high + 1e6, exclude_min=not p.open_high))
    return st.one_of(*wrong)


def _yaml(value: object) -> str:
    """``value`` as a YAML scalar that reads back as the same type and value."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if not math.isfinite(value):
            return ".nan" if math.isnan(value) else ("-.inf" if value < 0 else ".inf")
        mantissa, e, exponent = repr(value).partition("e")
        return (mantissa if "." in mantissa else mantissa + ".0") + e + exponent
    return json.dumps(value)


ALL = [*PARAMETERS, "world"]


def _ids(p: Parameter | str) -> str:
    return p if isinstance(p, str) else p.name


def _strategy(p: Parameter | str) -> st.SearchStrategy[object]:
    if isinstance(p, str):  # the world's name: one of the declared worlds
        return st.one_of(st.integers(), st.text("abc_v0", max_size=8))
    return bad_values(p)


@pytest.mark.parametrize("parameter", ALL, ids=_ids)
@settings(max_examples=12)
@given(data=st.data())
def test_a_bad_value_is_one_line_naming_it(parameter: Parameter | str, data: st.DataObject) -> None:
    name = _ids(parameter)
    value = data.draw(_strategy(parameter))
    with pytest.raises(ConfigError) as err:
        ExploreConfig.from_dict({name: value})
    message = str(err.value)
    assert "\n" not in message
    assert message.startswith(f"ExploreConfig.{name}: must be "), message
    assert message.endswith(f", got {value!r}"), message


@pytest.mark.slow
@pytest.mark.parametrize("parameter", ALL, ids=_ids)
# capsys is read (and so emptied) by each example's run_cli
@settings(max_examples=4, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_a_bad_value_in_a_config_file_is_one_line_naming_it(
    parameter: Parameter | str, data: st.DataObject, capsys: pytest.CaptureFixture[str]
) -> None:
    name = _ids(parameter)
    value = data.draw(_strategy(parameter))
    key = CELL_KEYS.get(name)
    text = f"{key}: {_yaml(value)}\n" if key else f"explore:\n  {name}: {_yaml(value)}\n"
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "c.yaml"
        path.write_text(text, encoding="utf-8")
        code, _, err = run_cli(["simulate", "--config", str(path)], capsys)
    assert_one_line_error(code, err)
    assert f"ExploreConfig.{name}: must be " in err or f"config key {key}: must be " in err, err


# ----------------------------------------------------------------- each default written once
def _literal(node: ast.AST) -> object:
    try:
        return ast.literal_eval(node)
    except ValueError:
        return None


#: Constructors of a config: a keyword of theirs names a field.
CONFIG_CALLS = {"ExploreConfig", "from_dict", "from_world", "explore_v0", "explore_v1",
                "for_teams", "replace"}  # fmt: skip
#: Parameters whose default is read from a lower layer, where it is written once.
ABILITIES = ("explorer_gamma", "explorer_delta", "alien_gamma", "alien_delta")
BORROWED = {name: getattr(NeedsConfig, name) for name in ABILITIES}


def _bindings(tree: ast.AST, names: set[str]) -> list[tuple[str, ast.AST, int]]:
    """``(name, value node, line)`` of every place a parameter's name is given a value:
    a config constructor's keyword, a dict entry, an assignment, a dataclass field."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            func = node.func
            called = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
            if called in CONFIG_CALLS:
                out += [(k.arg, k.value, node.lineno) for k in node.keywords if k.arg in names]
        elif isinstance(node, ast.Dict):
            out += [(k.value, v, node.lineno) for k, v in zip(node.keys, node.values, strict=True)
                    if isinstance(k, ast.Constant) and k.value in names]  # fmt: skip
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            if node.target.id in names and node.value is not None:
                out.append((node.target.id, node.value, node.lineno))
        elif isinstance(node, ast.Assign):
            out += [(t.id, node.value, node.lineno) for t in node.targets
                    if isinstance(t, ast.Name) and t.id in names]  # fmt: skip
    return out


def test_every_world_value_is_written_once_in_src() -> None:
    names = {p.name for p in PARAMETERS}
    world_values = {n: [w.resolved(PARAMETERS)[n] for w in DECLARED] for n in names}
    registry_files = {REGISTRY_DIR / "parameters.py", REGISTRY_DIR / "worlds.py"}
    restated = []
    for path in sorted(SRC.rglob("*.py")):
        if path in registry_files:
            continue
        for name, node, line in _bindings(ast.parse(path.read_text(encoding="utf-8")), names):
            value = _literal(node)
            same = [v for v in world_values[name] if type(v) is type(value) and v == value]
            if same and not (name in BORROWED and path.name == "config.py"
                             and path.parent.name == "needs"):  # fmt: skip
                restated.append(f"{path.relative_to(SRC)}:{line}: {name} = {value!r}")
    assert restated == []
    # the registry writes each parameter once, and the borrowed ones not at all
    tree = ast.parse((REGISTRY_DIR / "parameters.py").read_text(encoding="utf-8"))
    records = [c for c in ast.walk(tree) if isinstance(c, ast.Call) and c.args
               and getattr(c.func, "id", "") in ("Parameter", "_length")
               and isinstance(c.args[0], ast.Constant)]  # fmt: skip
    written = [_literal(c.args[0]) for c in records]
    assert sorted(written) == sorted(names)  # type: ignore[type-var]
    for call in records:
        if _literal(call.args[0]) in BORROWED:
            assert not isinstance(call.args[2], ast.Constant)
    assert all(REGISTRY.by_name[n].default == v for n, v in BORROWED.items())


def test_a_config_knows_its_world_and_lists_what_differs() -> None:
    v0 = ExploreConfig.from_world("explore_v0", reach="surface", n_explorers=20)
    assert v0.world == "explore_v0" and isinstance(v0.world, str)
    assert v0.differences() == {"n_explorers": 20, "reach": "surface"}
    assert ExploreConfig.from_dict(v0.to_dict()) == v0 and next(iter(v0.to_dict())) == "world"
    for world in REGISTRY.worlds:  # a world made from its declaration differs from it nowhere
        cfg = ExploreConfig.from_world(world.name)
        assert cfg.differences() == {}
        for change in world.changes():
            assert getattr(cfg, change.name) == change.value
    assert ExploreConfig() == ExploreConfig.from_world(REGISTRY.default_world)
    with pytest.raises(ConfigError, match=r"^ExploreConfig.world: must be one of explore_v0, "
                       r"explore_v1, explore_v2, got 'explore_v9'$"):  # fmt: skip
        ExploreConfig.from_world("explore_v9")
