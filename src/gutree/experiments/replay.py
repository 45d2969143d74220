"""Replays of one trial: the simulator's trace (same trial as the record) drawn by
``gutree.render`` as a GIF / MP4 or as an interactive page; and the replay of a trial
stored in a run directory, checked against its stored record (``gutree replay``).

A traced trial (:func:`traced_trial`) plays exactly the trial :func:`run_trial_record`
plays (same config, policies and Generator; a trace only watches), so its record is the
record, and one traced run gives the record, the GIF, the page and the trace file.
"""

from __future__ import annotations

import dataclasses
import difflib
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gutree.domain.explore import ExploreConfig, ExplorerPolicy, Simulator, Trace
from gutree.errors import BackendUnavailableError, ConfigError, GutreeError
from gutree.experiments.backends import Backend, LocalBackend
from gutree.experiments.runinfo import read_run_json
from gutree.experiments.seeds import trial_rng
from gutree.experiments.spec import TrialSpec, freeze_overrides
from gutree.experiments.store import LOG_NAME, read_log, record_key
from gutree.experiments.trial import WATCH_TICKS, Record, make_record, trial_parts
from gutree.policies.base import PolicyBase
from gutree.render import render_replay as render_trace
from gutree.render.explain import Explainer
from gutree.render.page import PageTrial, check_trace, write_page
from gutree.render.replay import require_ffmpeg

REPLAY_SUFFIXES = (".gif", ".mp4")
#: Spec fields a cell's trials share (``run.json`` ``configs[cell]["spec"]``).
SPEC_FIELDS = ("explorers", "aliens", "policy", "alien_policy", "info", "mountains")
#: Spec fields with a default (older run.json files lack them).
SPEC_DEFAULTS = {"decision_model": "paper"}
#: Agents per tick of frame a page trace records: one frame a tick up to 200 agents, then
#: one every ``ceil(agents / 200)`` ticks (1,000 v 1,000: every 10 ticks, about 1,000
#: frames), which the page interpolates.
AGENTS_PER_FRAME_TICK = 200
#: The ticks between two frames of a GIF's trace (the GIF keeps 300 frames at most).
GIF_TRACE_EVERY = 20
#: The folder of a run directory that holds the report's replay pages.
REPLAYS_DIR = "replays"
#: What a trace file's meta data holds (``gutree simulate --trace``).
TRACE_KIND = "gutree-trial-trace/1"
Progress = Callable[[Simulator, float], None]


class ReplayMismatch(GutreeError):
    """A replayed trial's record differs from the stored one."""


def check_replay_path(path: Path) -> None:
    """A replay path must end in ``.gif`` or ``.mp4`` (and ``.mp4`` needs its writer)."""
    if path.suffix.lower() not in REPLAY_SUFFIXES:
        raise ConfigError(f"--render: must end in .gif or .mp4, got {path.name!r}")
    if path.suffix.lower() == ".mp4":
        try:
            require_ffmpeg()
        except BackendUnavailableError as exc:
            raise ConfigError(f"--render: {exc}") from None


def page_every(config: ExploreConfig) -> int:
    """Ticks between two frames of a page's trace (:data:`AGENTS_PER_FRAME_TICK`)."""
    return max(1, -(-config.n_agents // AGENTS_PER_FRAME_TICK))


@dataclass(frozen=True)
class Traced:
    """A trial played with a trace: its spec, world, record and trace."""

    spec: TrialSpec
    config: ExploreConfig
    record: Record
    trace: Trace
    explainer: Explainer | None

    @property
    def caption(self) -> str:
        """One line: the policies, the information model, the seed and the outcome."""
        s, r = self.spec, self.record
        outcome = "won" if r["won"] else "lost"
        return (f"{s.policy} vs {s.alien_policy} aliens ({s.info}), {s.explorers}v{s.aliens}, "
                f"seed {s.seed}: {outcome} at tick {r['steps']}")  # fmt: skip


def _explainer(spec: TrialSpec, policy: ExplorerPolicy, trace: Trace) -> Explainer | None:
    """How the policy decided, when its trace holds what its deciders knew (a GUT
    policy); None for a policy that decides on no knowledge summary."""
    if (
        trace.details is None
        or not trace.details.has_knowledge
        or not isinstance(policy, PolicyBase)
    ):
        return None
    return Explainer(spec.info, policy.rule, spec.decision_model, policy.needs_config)


def traced_trial(
    spec: TrialSpec,
    trace_every: int | None = None,
    on_progress: Progress | None = None,
    progress_every: float = 10.0,
) -> Traced:
    """Play the spec's trial with a trace every ``trace_every`` ticks (None: a page's,
    :func:`page_every`), calling ``on_progress(sim, elapsed)`` every ``progress_every``
    seconds of a long trial."""
    config, explorer_policy, alien_policy = trial_parts(spec)
    every = page_every(config) if trace_every is None else trace_every
    sim = Simulator(config, explorer_policy, alien_policy, trial_rng(spec.seed), every)
    start = last = time.perf_counter()
    while not sim.done:
        sim.step(WATCH_TICKS)
        now = time.perf_counter()
        if on_progress is not None and now - last >= progress_every and not sim.done:
            on_progress(sim, now - start)
            last = now
    trace = sim.trace()
    assert trace is not None
    record = make_record(spec, sim.result().to_record())
    return Traced(spec, config, record, trace, _explainer(spec, explorer_policy, trace))


def page_trial(traced: Traced) -> PageTrial:
    """The page's view of a traced trial (its record row as the facts)."""
    return PageTrial(traced.trace, traced.config, traced.caption, traced.record,
                     traced.explainer)  # fmt: skip


def write_html(traced: Sequence[Traced], path: Path) -> Path:
    """Write the page of one traced trial, or of two side by side."""
    return write_page([page_trial(t) for t in traced], path)


def write_gif(traced: Traced, path: Path, fps: float = 12.0, max_frames: int = 300) -> Path:
    """Write the traced trial's GIF (or MP4) replay."""
    return Path(render_trace(traced.trace, path, fps=fps, max_frames=max_frames,
                             caption=traced.caption))  # fmt: skip


def spec_dict(spec: TrialSpec) -> dict[str, Any]:
    """A spec as JSON-ready data (:func:`spec_from_dict` reads it back)."""
    out = dataclasses.asdict(spec)
    out["overrides"] = [list(pair) for pair in spec.overrides]
    return out


def spec_from_dict(data: Mapping[str, Any]) -> TrialSpec:
    """Inverse of :func:`spec_dict`."""
    values = dict(data)
    values["overrides"] = freeze_overrides(dict(values.get("overrides") or []))
    return TrialSpec(**values)


def save_trace(traced: Traced, path: Path) -> Path:
    """Write the trace with its spec and record (``gutree replay TRACE.npz --html``)."""
    meta = {"kind": TRACE_KIND, "spec": spec_dict(traced.spec), "record": traced.record}
    traced.trace.save(path, meta)
    return path


def load_traced(path: Path, name: str = "TRACE") -> Traced:
    """A trace file written by :func:`save_trace`, with its world and policy rebuilt from
    its spec; one-line errors for a file that is not one or has no decision data."""
    try:
        meta = Trace.load_meta(path)
        trace = Trace.load(path)
    except (OSError, ValueError, KeyError) as exc:
        raise ConfigError(f"{name}: {path} is not a gutree trace file ({exc})") from None
    if not meta or meta.get("kind") != TRACE_KIND:
        raise ConfigError(f"{name}: {path} holds no trial spec (not written by gutree "
                          "simulate --trace)")  # fmt: skip
    check_trace(trace, f"{name}: {path}")
    spec = spec_from_dict(meta["spec"])
    config, explorer_policy, _ = trial_parts(spec)
    explainer = _explainer(spec, explorer_policy, trace)
    return Traced(spec, config, dict(meta["record"]), trace, explainer)


def replay_trial(
    spec: TrialSpec, path: Path, trace_every: int = GIF_TRACE_EVERY, fps: float = 12.0,
    max_frames: int = 300,
) -> tuple[Path, Record]:  # fmt: skip
    """Play the spec's trial with a trace every ``trace_every`` ticks and write its GIF /
    MP4 replay; return the path and the traced trial's record."""
    check_replay_path(path)
    traced = traced_trial(spec, trace_every)
    return write_gif(traced, path, fps, max_frames), traced.record


def render_replay(
    spec: TrialSpec, path: Path, trace_every: int = GIF_TRACE_EVERY, fps: float = 12.0,
    max_frames: int = 300,
) -> Path:  # fmt: skip
    """:func:`replay_trial`, returning the path only."""
    return replay_trial(spec, path, trace_every, fps, max_frames)[0]


def _unknown_cell(cell: str, cells: list[str], out_dir: Path) -> ConfigError:
    close = difflib.get_close_matches(cell, cells, n=1, cutoff=0.6)
    hint = f"did you mean {close[0]!r}?" if close else f"its cells are listed in {out_dir}/run.json"
    return ConfigError(f"--cell: no cell {cell!r} in {out_dir} ({len(cells)} cells); {hint}")


def _ranges(values: list[int]) -> str:
    parts: list[str] = []
    for v in sorted(values):
        if parts and parts[-1].split("-")[-1] == str(v - 1):
            parts[-1] = parts[-1].split("-")[0] + f"-{v}"
        else:
            parts.append(str(v))
    return ", ".join(parts) if parts else "none"


def _spec_of(cell: str, trial: int, stored: Record, config: Mapping[str, Any] | None) -> TrialSpec:
    """The stored trial's spec: the cell's spec fields from ``run.json`` (or, for a run
    directory made before ``run.json`` held configs, the record's identity columns) and
    the recorded seed."""
    if config is not None and isinstance(config.get("spec"), Mapping):
        fields: Mapping[str, Any] = config["spec"]
        overrides = freeze_overrides(dict(fields.get("overrides") or {}))
    elif cell.count("/") == 5:  # no overrides in the cell id
        fields, overrides = stored, ()
    else:
        raise ConfigError(f"--cell: {cell!r} has overrides but run.json holds no configs")
    values: dict[str, Any] = {name: fields[name] for name in SPEC_FIELDS}
    values.update({k: fields.get(k, v) for k, v in SPEC_DEFAULTS.items()})
    return TrialSpec(
        cell=cell, trial=trial, seed=int(stored["seed"]), overrides=overrides, **values
    )


def stored_trial(out_dir: Path, cell: str, trial: int) -> tuple[TrialSpec, Record]:
    """The spec and the stored record of trial ``trial`` of ``cell`` in ``out_dir``."""
    run = read_run_json(out_dir)
    if run is None:
        raise ConfigError(f"DIR: {out_dir} holds no run.json (not a gutree run directory)")
    configs = run.get("configs") or {}
    cells = list(run.get("cells") or configs)
    if cell not in cells:
        raise _unknown_cell(cell, cells, out_dir)
    records = {record_key(r): r for r in read_log(out_dir / LOG_NAME)}
    stored = records.get((cell, trial))
    if stored is None:
        have = [t for c, t in records if c == cell]
        raise ConfigError(
            f"--trial: cell {cell!r} has no stored trial {trial}; stored trials: {_ranges(have)}"
        )
    return _spec_of(cell, trial, stored, configs.get(cell)), stored


def check_same(stored: Record, new: Record, what: str) -> None:
    """Raise :class:`ReplayMismatch` naming every column that differs."""
    diffs = [
        f"{k} (stored {stored.get(k, '<missing>')!r}, now {new.get(k, '<missing>')!r})"
        for k in dict.fromkeys([*stored, *new])
        if stored.get(k, ...) != new.get(k, ...)
    ]
    if diffs:
        raise ReplayMismatch(f"{what} differs from the stored record in: {'; '.join(diffs)}")


def replay_page_name(cell: str) -> str:
    """The file name of a cell's replay page in ``replays/`` (the cell id, ``/`` as ``_``)."""
    return cell.replace("/", "_").replace("=", "-").replace(",", "+") + ".html"


@dataclass(frozen=True)
class CellReplay:
    """A trial function for a backend (picklable): play a stored trial again with a trace,
    check it against ``stored[(cell, trial)]`` and write its page into ``out_dir``'s
    ``replays/``; return ``{"cell", "trial", "page", "note"}`` (``page`` empty and
    ``note`` why when the record came out otherwise)."""

    out_dir: str
    stored: Mapping[tuple[str, int], Record]

    def __call__(self, spec: TrialSpec) -> Record:
        traced = traced_trial(spec)
        out: Record = {"cell": spec.cell, "trial": spec.trial, "page": "", "note": ""}
        try:
            check_same(self.stored[spec.key], traced.record, f"trial {spec.trial} of {spec.cell}")
        except ReplayMismatch as exc:
            out["note"] = f"No replay: {exc}"
            return out
        path = Path(self.out_dir) / REPLAYS_DIR / replay_page_name(spec.cell)
        path.parent.mkdir(parents=True, exist_ok=True)
        out["page"] = str(write_html([traced], path))
        return out


def _longest_first(found: tuple[TrialSpec, Record]) -> tuple[int, int, str]:
    """The order the replays are played in: the most decisions first (each is explained on
    its page), then the most ticks; the workers take them in turn, so a long trial is not
    left to the end while the other workers have nothing to do."""
    spec, stored = found
    return -int(stored.get("decisions", 0)), -int(stored.get("steps", 0)), spec.cell


def cell_replays(
    records: Sequence[Record],
    out_dir: Path,
    experiment: str = "interaction",
    backend: Backend | None = None,
) -> tuple[list[tuple[str, Path]], list[str]]:
    """A replay page of the first stored trial of each cell of ``experiment`` in
    ``out_dir/replays/`` (:class:`CellReplay`, on ``backend``: default one local process):
    the (cell, page) pairs written, by cell, and a note for each cell whose trial came out
    otherwise than its record."""
    first: dict[str, int] = {}
    for r in records:
        cell, trial = record_key(r)
        if cell.split("/", 1)[0] == experiment:
            first[cell] = min(trial, first.get(cell, trial))
    found = [stored_trial(out_dir, cell, first[cell]) for cell in sorted(first)]
    replay = CellReplay(str(out_dir), {spec.key: stored for spec, stored in found})
    runner = backend or LocalBackend(workers=1)
    specs = [spec for spec, _ in sorted(found, key=_longest_first)]
    done = sorted((r for chunk in runner.run(specs, replay) for r in chunk),
                  key=lambda r: str(r["cell"]))  # fmt: skip
    pages = [(str(r["cell"]), Path(r["page"])) for r in done if r["page"]]
    return pages, [str(r["note"]) for r in done if r["note"]]
