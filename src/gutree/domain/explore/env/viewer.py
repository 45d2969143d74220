"""``render_mode="human"``: the env's frames in a matplotlib window, without blocking.

The window is created at the first frame and updated in place (``set_data``, then the
canvas' ``draw_idle`` and ``flush_events``: the GUI processes its events and control
returns at once; nothing sleeps). matplotlib picks its backend as usual (``MPLBACKEND``
or the default); without a display it falls back to the non-interactive Agg backend, on
which the same calls draw into memory and show nothing, so headless runs and tests work
unchanged.
"""

from __future__ import annotations

from typing import Any

import numpy as np


class HumanViewer:
    """One matplotlib figure that shows successive RGB frames."""

    def __init__(self, title: str) -> None:
        self.title = title
        self._fig: Any = None
        self._image: Any = None

    @property
    def figure(self) -> Any:
        """The matplotlib figure (``None`` before the first frame or after close)."""
        return self._fig

    def show(self, frame: np.ndarray) -> None:
        """Show ``frame`` (``(H, W, 3)`` uint8) and return without blocking."""
        import matplotlib.pyplot as plt  # lazy: only the human mode needs pyplot

        if self._fig is None:
            self._fig, ax = plt.subplots(num=self.title)
            ax.set_axis_off()
            self._image = ax.imshow(frame)
            self._fig.tight_layout(pad=0)
            self._fig.show(warn=False)  # no warning on a non-interactive backend
        else:
            self._image.set_data(frame)
        self._fig.canvas.draw_idle()
        self._fig.canvas.flush_events()

    def close(self) -> None:
        """Close the window."""
        if self._fig is not None:
            import matplotlib.pyplot as plt

            plt.close(self._fig)
        self._fig = None
        self._image = None


__all__ = ["HumanViewer"]
