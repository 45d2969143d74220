"""Extensions through entry points: the example package ``examples/gutree-first-seen``,
installed with pip, is found by ``--policy`` / ``--policies``, by sweeps on local worker
processes and on Ray, by the checker and by ``gutree policies``; a script needs no
``__main__`` guard for worker processes. Plus the registry's own rules, on fake entry
points."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from importlib import metadata
from pathlib import Path

import pytest

from gutree.policies import registry
from gutree.policies.registry import Registry

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "gutree-first-seen"
WHERE = "gutree-first-seen 0.1.0"


@pytest.fixture(scope="session")
def plugin_env(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    """The example package installed by pip from its local path (no index, no network),
    and the environment of a process that has it on its path, as an installed package."""
    target = tmp_path_factory.mktemp("site")
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
         "--no-build-isolation", "--no-index", "--target", str(target), str(EXAMPLE)],
        capture_output=True, text=True, timeout=300, check=False,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert (target / "gutree_first_seen").is_dir()
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(target), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    env.pop("GUTREE_TRIAL_FN", None)
    return env


def _run(
    env: dict[str, str], *args: str, cwd: Path | None = None
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        list(args), capture_output=True, text=True, timeout=600, check=False, env=env, cwd=cwd
    )


def _gutree(env: dict[str, str], *args: str) -> subprocess.CompletedProcess[str]:
    return _run(env, sys.executable, "-m", "gutree.cli.main", *args)


def test_gutree_policies_lists_the_installed_package(plugin_env: dict[str, str]) -> None:
    proc = _gutree(plugin_env, "policies")
    assert proc.returncode == 0, proc.stderr
    lines = [x for x in proc.stdout.splitlines() if x.strip()]
    for name, value in (("first-seen", "gutree_first_seen:first_seen"),
                        ("all-dependent", "gutree_first_seen:all_dependent"),
                        ("full-energy", "gutree_first_seen:FullEnergy")):  # fmt: skip
        (line,) = [x for x in lines if x.split()[0] == name]
        assert f"entry point, {WHERE} ({value})" in line
    assert any(x.split()[0] == "gut-fc" and "built in, gutree" in x for x in lines)
    rows = json.loads(_gutree(plugin_env, "policies", "--json").stdout)
    (row,) = [r for r in rows if r["name"] == "first-seen"]
    assert row == {"kind": "explorer policy", "name": "first-seen", "source": "entry point",
                   "where": f"{WHERE} (gutree_first_seen:first_seen)", "problem": None}  # fmt: skip


def test_simulate_plays_the_installed_policy(plugin_env: dict[str, str]) -> None:
    proc = _gutree(plugin_env, "simulate", "--policy", "first-seen", "--alien-policy",
                   "all-dependent", "--info", "full-energy", "--explorers", "8", "--aliens",
                   "8", "--seed", "3", "--json")  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    record = json.loads(proc.stdout)
    assert (record["policy"], record["alien_policy"], record["info"]) == (
        "first-seen",
        "all-dependent",
        "full-energy",
    )
    assert record["decisions"] > 0


def _sweep(env: dict[str, str], out: Path, *extra: str) -> list[dict[str, object]]:
    proc = _gutree(env, "sweep", "--policies", "first-seen,gut-fc", "--explorers", "6",
                   "--aliens", "6", "--trials", "3", "--seed", "11", "--out", str(out),
                   "--quiet", *extra)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    return [json.loads(line) for line in (out / "trials.jsonl").read_text().splitlines()]


def _key(record: dict[str, object]) -> tuple[str, int]:
    return str(record["cell"]), int(record["trial"])  # type: ignore[call-overload]


@pytest.mark.slow
def test_sweep_finds_the_installed_policy_on_every_worker(
    plugin_env: dict[str, str], tmp_path: Path
) -> None:
    two = _sweep(plugin_env, tmp_path / "two", "--workers", "2")
    assert {r["policy"] for r in two} == {"first-seen", "gut-fc"} and len(two) == 6
    one = _sweep(plugin_env, tmp_path / "one", "--workers", "1")
    assert sorted(two, key=_key) == sorted(one, key=_key)  # same records, any worker count


@pytest.mark.slow
@pytest.mark.ray
def test_sweep_finds_the_installed_policy_on_ray(
    plugin_env: dict[str, str], tmp_path: Path
) -> None:
    ray = _sweep(plugin_env, tmp_path / "ray", "--backend", "ray", "--workers", "2")
    local = _sweep(plugin_env, tmp_path / "local", "--workers", "1")
    assert sorted(ray, key=_key) == sorted(local, key=_key)


def test_the_checker_takes_the_installed_names(plugin_env: dict[str, str]) -> None:
    code = textwrap.dedent(
        """
        from gutree.policies import check_alien_policy, check_explorer_policy
        report = check_explorer_policy("first-seen", seed=0)
        assert report.name == "first-seen" and report.decisions > 0, report
        assert check_alien_policy("all-dependent", seed=0).name == "all-dependent"
        print("checked")
        """
    )
    proc = _run(plugin_env, sys.executable, "-c", code)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "checked"


@pytest.mark.slow
def test_a_script_without_a_main_guard_runs_a_sweep_on_two_workers(
    plugin_env: dict[str, str], tmp_path: Path
) -> None:
    """The script's top level would run again in every spawned worker if the workers
    imported it; they do not (``backends.main_hidden``)."""
    script = tmp_path / "no_guard.py"
    script.write_text(textwrap.dedent(
        f"""
        from gutree.cli.main import main
        out = {str(tmp_path / "o")!r}
        code = main(["sweep", "--policies", "first-seen", "--explorers", "6", "--aliens", "6",
                     "--trials", "4", "--workers", "2", "--quiet", "--out", out])
        print("exit", code)
        """
    ))  # fmt: skip
    proc = _run(plugin_env, sys.executable, str(script), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.count("exit 0") == 1, proc.stdout  # the top level ran once
    assert len((tmp_path / "o" / "trials.jsonl").read_text().splitlines()) == 4


@pytest.mark.slow
def test_a_policy_registered_by_a_guarded_script_still_reaches_the_workers(
    plugin_env: dict[str, str], tmp_path: Path
) -> None:
    """A run-time registration in ``__main__``: the workers import the script (Python's
    spawn rule), so its top-level registration runs there too."""
    script = tmp_path / "guarded.py"
    script.write_text(textwrap.dedent(
        f"""
        from gutree.domain.explore import RushExplorers
        from gutree.policies import register_explorer_policy

        def rushing(info=None, needs_config=None):
            return RushExplorers()

        register_explorer_policy("my-rush", rushing)
        if __name__ == "__main__":
            from gutree.cli.main import main
            raise SystemExit(main(["sweep", "--policies", "my-rush", "--explorers", "6",
                                   "--aliens", "6", "--trials", "4", "--workers", "2",
                                   "--quiet", "--out", {str(tmp_path / "o")!r}]))
        """
    ))  # fmt: skip
    proc = _run(plugin_env, sys.executable, str(script), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    records = (tmp_path / "o" / "trials.jsonl").read_text().splitlines()
    assert len(records) == 4 and all('"policy": "my-rush"' in r for r in records)


# ------------------------------------------------------------ the registry's own rules
def _fake_registry(monkeypatch: pytest.MonkeyPatch, *points: tuple[str, str]) -> Registry:  # type: ignore[type-arg]
    eps = [metadata.EntryPoint(name, value, "gutree.explorer_policies") for name, value in points]

    def entry_points(*, group: str) -> list[metadata.EntryPoint]:
        return eps if group == "gutree.explorer_policies" else []

    monkeypatch.setattr(registry.metadata, "entry_points", entry_points)
    return Registry("explorer policy", {"gut-fc": registry.EXPLORER_POLICIES["gut-fc"]})


def test_entry_points_are_listed_without_importing_and_loaded_on_use(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    table = _fake_registry(monkeypatch, ("lazy-one", "gutree.domain.explore:RushExplorers"),
                           ("broken", "no_such_module_here:factory"))  # fmt: skip
    assert list(table) == ["gut-fc", "lazy-one", "broken"]  # listing imports nothing
    assert "lazy-one" in table and len(table) == 3
    assert table["lazy-one"].__name__ == "RushExplorers"
    with pytest.raises(ValueError) as err:
        table["broken"]
    message = str(err.value)
    assert "\n" not in message
    assert message.startswith("explorer policy 'broken': cannot load entry point ")
    assert "no_such_module_here:factory" in message and "ModuleNotFoundError" in message


def test_bad_entry_points_are_reported_not_registered(monkeypatch: pytest.MonkeyPatch) -> None:
    table = _fake_registry(monkeypatch, ("gut-fc", "x:y"), ("Bad_Name", "x:y"),
                           ("broken", "no_such_module_here:factory"))  # fmt: skip
    assert list(table) == ["gut-fc", "broken"]
    found = {(o.name, o.source): o.problem for o in table.origins()}
    assert found[("gut-fc", "built in")] is None
    assert found[("gut-fc", "entry point")] == "name already taken by gutree 0.1.0"
    assert "malformed name" in str(found[("Bad_Name", "entry point")])
    assert "cannot load entry point" in str(found[("broken", "entry point")])


def test_run_time_registrations_say_their_module() -> None:
    def factory(info: object = None, needs_config: object = None) -> object:
        return registry.EXPLORER_POLICIES["rush"]()

    registry.register_explorer_policy("here-only", factory)  # type: ignore[arg-type]
    try:
        (origin,) = [o for o in registry.origins() if o.name == "here-only"]
        assert (origin.source, origin.where) == ("run time", f"module {__name__}")
        assert not registry.registered_in_main()
    finally:
        registry.unregister_policy("here-only")


def test_docs_extending_shows_the_examples_entry_points() -> None:
    import tomllib

    project = tomllib.loads((EXAMPLE / "pyproject.toml").read_text())["project"]
    docs = (ROOT / "docs" / "extending.md").read_text()
    groups = project["entry-points"]
    assert set(groups) == set(registry.ENTRY_POINT_GROUPS.values())
    for group, points in groups.items():
        assert f'[project.entry-points."{group}"]' in docs
        for name, value in points.items():
            assert f'{name} = "{value}"' in docs
