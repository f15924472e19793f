"""Driving the demo in a real browser: fixtures and helpers of the browser tests.

Debian's Chromium driven by Playwright (never ``playwright install``); the demo runs
in-process on a free port, and each browser context is a student's own tab with its own
demo (:class:`armillary.viewer.client_view.ClientView`), found on the server by the
client id that appeared when the page connected. Screenshots go to
``artifacts/screenshots/``. Skipped only when Chromium (or Playwright) is missing and
``CI`` is not set; in CI a missing browser fails.
"""

from __future__ import annotations

import io
import os
import time
from pathlib import Path

import numpy as np
import pytest

from armillary.viewer.screenshots import dismiss_notices

SHOTS = Path(__file__).resolve().parent.parent / "artifacts" / "screenshots"
IN_CI = bool(os.environ.get("CI"))


def require(ok: bool, reason: str) -> None:
    if not ok:
        if IN_CI:
            pytest.fail(f"{reason} (CI is set: browser tests must run)")
        pytest.skip(reason)


def poll(fn, timeout: float = 20.0, every: float = 0.2):
    """Call ``fn`` until it returns a truthy value; return it (or fail with the last)."""
    end = time.monotonic() + timeout
    last = None
    while time.monotonic() < end:
        last = fn()
        if last:
            return last
        time.sleep(every)
    raise AssertionError(f"timed out after {timeout} s; last value {last!r}")


def open_tab(browser, demo, width: int = 1280, height: int = 800):
    """A new browser context (a student's own browser) on the demo: ``(context, page,
    view)``, ``view`` being the :class:`ClientView` the server made for it."""
    before = set(demo.views)
    ctx = browser.new_context(viewport={"width": width, "height": height})
    pg = ctx.new_page()
    pg.set_default_timeout(30_000)
    pg.goto(demo.url)
    new = poll(lambda: set(demo.views) - before, 60)  # the server built its demo
    view = demo.views[max(new)]
    poll(lambda: read(pg, "Active lab") == "Scene", 30)
    dismiss_notices(pg)
    return ctx, pg, view


def field(page, label: str):
    """The input in the GUI row labelled ``label`` (viser renders a <label> per row)."""
    return page.locator(
        f"xpath=//label[normalize-space(.)='{label}']"
        "/ancestor::div[contains(@class,'mantine-Flex-root')][1]//input[not(@type='hidden')]"
    ).first


def read(page, label: str) -> str:
    return field(page, label).input_value()


def set_number(page, label: str, value: float) -> None:
    f = field(page, label)
    f.fill(str(value))
    f.press("Enter")


def set_until(page, values: dict[str, float], done, timeout: float = 30.0) -> None:
    """Set the number fields ``values`` and wait until ``done()``. They are set again on
    every try: an Enter lost while the machine is busy, or a last animation frame, must
    not leave a field elsewhere. On a timeout the fields' last values are in the message,
    so that a failure on a loaded machine says where the page was."""

    def attempt():
        for label, value in values.items():
            set_number(page, label, value)
        return done()

    try:
        poll(attempt, timeout, every=0.5)
    except AssertionError as e:
        fields = {label: read(page, label) for label in values}
        raise AssertionError(f"{e}; fields now {fields}") from None


def until_reads(page, label: str, expected: str, timeout: float = 15.0) -> None:
    poll(lambda: read(page, label) == expected, timeout)


def show_lab(page, name: str) -> None:
    # a dispatched click: it needs no idle input pipeline, which a page busy rendering
    # in software WebGL on a loaded machine may not have for a while
    page.get_by_role("button", name=name, exact=True).dispatch_event("click", timeout=60_000)
    until_reads(page, "Active lab", name, 30.0)


def click_checkbox(page, label: str) -> None:
    page.locator(
        f"xpath=//label[normalize-space(.)='{label}']"
        "/ancestor::div[contains(@class,'mantine-Flex-root')][1]//input"
    ).first.click(no_wait_after=True)


def canvas_stats(page) -> tuple[float, int]:
    from PIL import Image

    # a page screenshot (an element screenshot of a live WebGL canvas takes ~15 s here),
    # cropped to the 3D view left of the control panel
    png = page.screenshot()
    a = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int32)
    a = a[:, : int(a.shape[1] * 0.6)]
    colours = len(np.unique(a.reshape(-1, 3) // 8, axis=0))
    return float(a.std()), colours


def colour_pixels(page, rgb, tol: int = 40) -> int:
    """How many pixels of the 3D view (left of the panel) are within ``tol`` of ``rgb``
    in every channel (lit surfaces vary around their colour)."""
    from PIL import Image

    a = np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB"), dtype=np.int32)
    a = a[:, : int(a.shape[1] * 0.6)]
    return int((np.abs(a - np.asarray(rgb)).max(axis=2) <= tol).sum())


def shot(page, name: str) -> None:
    page.screenshot(path=str(SHOTS / f"{name}.png"))


def no_tracebacks(capfd) -> None:
    """Nothing in the server's output (its callbacks run in viser's thread pool, whose
    errors are printed, not raised) says that a callback or the animation failed."""
    out, err = capfd.readouterr()
    text = out + err
    for bad in ("Traceback", "Task failed with exception", "animation error"):
        assert bad not in text, text[-3000:]


def panel_rect(page) -> dict:
    """The control panel's rectangle (viser's floating panel)."""
    return page.locator("label", has_text="Active lab").first.evaluate(
        "l => { const r = l.closest('.mantine-Paper-root').getBoundingClientRect();"
        " return {left: r.left, top: r.top, right: r.right, bottom: r.bottom}; }",
        timeout=30_000,
    )


def button_colour(page, name: str) -> str:
    """A button's background colour with the mouse away from it (hover darkens it)."""
    page.mouse.move(5, 5)
    return page.get_by_role("button", name=name, exact=True).evaluate(
        "e => getComputedStyle(e).backgroundColor"
    )
