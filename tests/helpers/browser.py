"""A headless Chromium for the replay page's tests (and ``benchmarks/bench_render.py``).

Debian's Chromium (``/usr/bin/chromium``; ``make test`` installs it where it is missing),
driven by Playwright for Python with ``executable_path`` (``playwright install`` is never
run), with the launch flags known to work as root on a 2-core machine and the network
off: the context is offline and every request whose address is not a ``file:`` one is
aborted and recorded, so a test can assert that the page asked for nothing.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from playwright.sync_api import Browser, Page, Playwright, Route, sync_playwright

CHROMIUM = Path("/usr/bin/chromium")
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
)
VIEWPORT = {"width": 1400, "height": 1000}


def launch(pw: Playwright) -> Browser:
    """Debian's Chromium, headless (a fresh profile: Playwright gives each launch one)."""
    if not CHROMIUM.exists():
        raise RuntimeError(f"{CHROMIUM} is missing: run make test (it installs chromium)")
    return pw.chromium.launch(executable_path=str(CHROMIUM), args=list(FLAGS), headless=True)


@contextmanager
def chromium() -> Iterator[Browser]:
    """A browser for a ``with`` block."""
    with sync_playwright() as pw:
        browser = launch(pw)
        try:
            yield browser
        finally:
            browser.close()


@dataclass
class Opened:
    """A page opened from disk: the page, the console errors and the blocked requests."""

    page: Page
    errors: list[str] = field(default_factory=list)
    requests: list[str] = field(default_factory=list)

    def gutree(self, expression: str) -> Any:
        """Evaluate ``window.gutree.<expression>`` in the page."""
        return self.page.evaluate(f"window.gutree.{expression}")


@contextmanager
def open_page(browser: Browser, path: Path, fragment: str = "") -> Iterator[Opened]:
    """Open ``path`` (a replay page) in a fresh offline context, wait until it has
    started (``window.gutree.ready``), and close the context after the block."""
    context = browser.new_context(viewport=VIEWPORT, device_scale_factor=1, offline=True,
                                  accept_downloads=True)  # fmt: skip
    try:
        page = context.new_page()
        opened = Opened(page)

        def block(route: Route) -> None:
            url = route.request.url
            if url.startswith(("file:", "data:", "blob:")):
                route.continue_()
            else:
                opened.requests.append(url)
                route.abort()

        page.route("**/*", block)
        page.on("console", lambda m: opened.errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: opened.errors.append(str(e)))
        page.goto(path.resolve().as_uri() + fragment)
        page.wait_for_function("window.gutree && window.gutree.ready", timeout=60_000)
        yield opened
    finally:
        context.close()
