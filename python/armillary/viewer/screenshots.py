"""Screenshots of the demo in a real browser (Chromium driven by Playwright).

Used by ``scripts/screenshots`` (the README's and docs' pictures) and by the browser
tests (their artifacts), so both show the same states: every lab at its default view,
the orientation lab at gimbal lock and the transformations lab at the lecture's TRS
example. A headless browser without a GPU renders WebGL in software, and viser then
shows a "Software WebGL rendering detected" notice over the scene: it is dismissed
before any picture is taken.

Playwright's Python client comes from PyPI; the browser is the system's Chromium
(``/usr/bin/chromium`` by default), never one downloaded by Playwright.

Examples
--------
>>> from armillary.viewer.screenshots import capture   # doctest: +SKIP
>>> capture("docs/images")                               # doctest: +SKIP
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

__all__ = ["CHROMIUM", "CHROMIUM_FLAGS", "LAB_SHOTS", "capture", "dismiss_notices", "shoot_labs"]

#: The browser binary (Debian's ``chromium`` package).
CHROMIUM = "/usr/bin/chromium"
#: Flags for a headless Chromium in a container: no sandbox, software WebGL.
CHROMIUM_FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--use-angle=swiftshader",
]


def _orientation_at_lock(view: Any) -> None:
    view.lab("Orientation").set_angles((90.0, 60.0, 45.0))


def _transform_lecture_example(view: Any) -> None:
    view.lab("Transformations").preset("Lecture TRS example")


#: The pictures: file stem, lab, and what to set up before the shot.
LAB_SHOTS: tuple[tuple[str, str, Callable[[Any], None] | None], ...] = (
    ("demo_scene", "Scene", None),
    ("demo_transformations", "Transformations", _transform_lecture_example),
    ("demo_orientation", "Orientation", _orientation_at_lock),
    ("demo_interpolation", "Interpolation", None),
    ("demo_path", "Path", None),
)


def dismiss_notices(page: Any, timeout: float = 5.0) -> int:
    """Close viser's notifications (the software-WebGL notice); return how many.

    The notice appears a moment after the page connects, so this waits up to ``timeout``
    seconds for one before giving up (a browser with a GPU shows none).

    Examples
    --------
    >>> from playwright.sync_api import sync_playwright                # doctest: +SKIP
    >>> from armillary.viewer.app import DemoApp
    >>> from armillary.viewer.screenshots import CHROMIUM, CHROMIUM_FLAGS, dismiss_notices
    >>> app = DemoApp(port=0)                                          # doctest: +SKIP
    >>> with sync_playwright() as p:                                   # doctest: +SKIP
    ...     page = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS).new_page()
    ...     _ = page.goto(app.url)
    ...     print(dismiss_notices(page))   # software WebGL: one notice
    1
    """
    closed = 0
    end = time.monotonic() + timeout
    notices = page.locator(".mantine-Notification-closeButton")
    while time.monotonic() < end:
        n = notices.count()
        for i in range(n):
            try:  # a dispatched click needs no stable layout (the notice slides in)
                notices.nth(i).dispatch_event("click", timeout=2000)
                closed += 1
            except Exception:  # gone meanwhile
                pass
        if closed:
            # wait for the close animation, then make sure no second notice came
            time.sleep(0.6)
            if not page.locator(".mantine-Notification-root").count():
                return closed
        time.sleep(0.25)
    return closed


def shoot_labs(
    page: Any, view: Any, out_dir: str | Path, settle: float = 3.0, suffix: str = ""
) -> list[Path]:
    """Take :data:`LAB_SHOTS` of one connected tab: click each lab's button, set up its
    state on the tab's :class:`~armillary.viewer.client_view.ClientView`, wait ``settle``
    seconds for the software renderer, save ``<stem><suffix>.png``.

    Examples
    --------
    >>> from playwright.sync_api import sync_playwright                # doctest: +SKIP
    >>> from armillary.viewer.app import DemoApp
    >>> from armillary.viewer.screenshots import CHROMIUM, CHROMIUM_FLAGS, shoot_labs
    >>> app = DemoApp(port=0)                                          # doctest: +SKIP
    >>> with sync_playwright() as p:                                   # doctest: +SKIP
    ...     page = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS).new_page()
    ...     _ = page.goto(app.url); page.wait_for_selector("canvas")
    ...     print([f.name for f in shoot_labs(page, app.view(), "shots", settle=1.0)])
    ['demo_scene.png', 'demo_transformations.png', 'demo_orientation.png', ...]
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for stem, lab, setup in LAB_SHOTS:
        page.get_by_role("button", name=lab, exact=True).click(no_wait_after=True)
        end = time.monotonic() + 20.0
        while view.active != lab and time.monotonic() < end:
            time.sleep(0.1)
        if setup is not None:
            setup(view)
        time.sleep(settle)
        path = out / f"{stem}{suffix}.png"
        page.screenshot(path=str(path))
        paths.append(path)
    page.get_by_role("button", name="Scene", exact=True).click(no_wait_after=True)
    return paths


def capture(
    out_dir: str | Path,
    width: int = 1280,
    height: int = 800,
    chromium: str = CHROMIUM,
    settle: float = 3.0,
) -> list[Path]:
    """Start a demo server, open it in headless Chromium and save every lab's picture.

    Parameters
    ----------
    out_dir : str or Path
        Where the PNG files go (created if missing).
    width, height : int
        The browser window, pixels.
    chromium : str
        The Chromium binary.
    settle : float
        Seconds to wait after each change before the shot.

    Returns
    -------
    list of Path
        The files written.

    Examples
    --------
    >>> from armillary.viewer.screenshots import capture
    >>> paths = capture("shots", settle=1.0)   # a server and Chromium  # doctest: +SKIP
    >>> [p.name for p in paths]                                       # doctest: +SKIP
    ['demo_scene.png', 'demo_transformations.png', 'demo_orientation.png',
     'demo_interpolation.png', 'demo_path.png']
    """
    from playwright.sync_api import sync_playwright

    from armillary.viewer.app import DemoApp

    app = DemoApp(port=0)
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium, args=CHROMIUM_FLAGS)
            try:
                page = browser.new_page(viewport={"width": width, "height": height})
                page.goto(app.url)
                page.wait_for_selector("canvas")
                end = time.monotonic() + 30.0
                while not app.views and time.monotonic() < end:
                    time.sleep(0.1)
                view = app.view()
                dismiss_notices(page)
                time.sleep(settle)  # the first frames in software GL
                return shoot_labs(page, view, out_dir, settle)
            finally:
                browser.close()
    finally:
        app.stop()
