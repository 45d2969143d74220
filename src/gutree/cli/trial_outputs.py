"""The files ``gutree simulate`` and ``gutree replay`` write for a trial: ``--render``
(GIF / MP4), ``--html`` (the replay page), ``--trace`` (the trace file).

Every path is checked before the first tick (:meth:`TrialOutputs.checked`), and the
files are written before anything is printed (:meth:`TrialOutputs.write`), so a closed
standard output (``gutree simulate --render r.gif | head -2``) never loses a file.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from gutree.cli.paths import check_out_file
from gutree.errors import ConfigError
from gutree.experiments.replay import (
    GIF_TRACE_EVERY,
    Traced,
    check_replay_path,
    save_trace,
    write_gif,
    write_html,
)
from gutree.render.page import MAX_TRIALS, check_page_path


@dataclass(frozen=True)
class TrialOutputs:
    """The output paths of a command (None: not asked for)."""

    render: Path | None = None
    html: Path | None = None
    trace: Path | None = None

    @classmethod
    def checked(
        cls, render: Path | None, html: Path | None, trace: Path | None, trials: int = 1
    ) -> TrialOutputs:
        """The outputs, each path checked (suffix, directory, writable); a GIF and a
        trace file are of one trial, a page of one or two."""
        if render is not None:
            check_replay_path(render)
            check_out_file("--render", render)
        if html is not None:
            check_page_path("--html", html)
            check_out_file("--html", html)
        if trace is not None:
            if trace.suffix.lower() != ".npz":
                raise ConfigError(f"--trace: must end in .npz, got {trace.name!r}")
            check_out_file("--trace", trace)
        if trials > 1:
            for flag, path in (("--render", render), ("--trace", trace)):
                if path is not None:
                    raise ConfigError(f"{flag}: writes one trial, {trials} are given "
                                      "(--html shows two side by side)")  # fmt: skip
            if html is None:
                raise ConfigError(f"--html: required to show {trials} trials (side by side)")
        if trials > MAX_TRIALS:
            raise ConfigError(f"--html: a page shows 1 or {MAX_TRIALS} trials, got {trials}")
        paths = [p.resolve() for p in (render, html, trace) if p is not None]
        if len(set(paths)) < len(paths):
            raise ConfigError("--render, --html, --trace: must be different files")
        return cls(render, html, trace)

    @property
    def any(self) -> bool:
        """At least one file is asked for (the trial is played with a trace)."""
        return any(p is not None for p in (self.render, self.html, self.trace))

    @property
    def trace_every(self) -> int | None:
        """Ticks between two frames of the trace: a page's when a page is asked for
        (None: ``gutree.experiments.replay.page_every``), else a GIF's."""
        return None if self.html is not None or self.trace is not None else GIF_TRACE_EVERY

    def write(self, traced: Sequence[Traced]) -> list[str]:
        """Write the files; return the lines that say where they went."""
        lines = []
        if self.render is not None:
            lines.append(f"replay written to {write_gif(traced[0], self.render)}")
        if self.html is not None:
            lines.append(f"page written to {write_html(traced, self.html)}")
        if self.trace is not None:
            lines.append(f"trace written to {save_trace(traced[0], self.trace)}")
        return lines
