"""armillary.viewer.app: a demo per connection, dropped and freed when the tab leaves.

Real websocket connections that speak viser's protocol as a browser tab does (the
versioned subprotocol, then a first camera message, after which viser counts the client
as connected); no browser is needed. The browser tests are test_viewer_demo_browser.py
and test_demo_classroom.py.
"""

from __future__ import annotations

import asyncio
import gc
import time
import weakref

import pytest

viser = pytest.importorskip("viser")
msgspec = pytest.importorskip("msgspec")
websockets = pytest.importorskip("websockets")

from armillary.viewer.app import DemoApp, release_free_memory  # noqa: E402
from armillary.viewer.client_view import ClientView  # noqa: E402
from armillary.viewer.headless_tab import CAMERA_HELLO, open_tab  # noqa: E402


def _wait(fn, timeout=20.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if fn():
            return True
        time.sleep(0.05)
    return False


async def _tabs(url: str, n: int, connected) -> int:
    """Open n tabs, wait until the server built a demo for each, receive frames, leave."""
    frames = 0
    tabs = [await open_tab(url) for _ in range(n)]
    try:
        end = time.monotonic() + 20.0
        while not connected() and time.monotonic() < end:
            await asyncio.sleep(0.05)
        for ws in tabs:
            for _ in range(3):
                await asyncio.wait_for(ws.recv(), 10.0)
                frames += 1
    finally:
        for ws in tabs:
            await ws.close()
    return frames


def test_each_connection_gets_its_own_demo_and_leaving_frees_it():
    app = DemoApp(port=0)
    try:
        url = app.url.replace("http://", "ws://")
        refs: list[weakref.ref[ClientView]] = []
        ids: set[int] = set()

        def connected() -> bool:
            if len(app.views) < 3:
                return False
            views = list(app.views.values())
            refs[:] = [weakref.ref(v) for v in views]
            # The ids are taken while all three views are alive (the views may be freed
            # as soon as the tabs leave, and a freed object's id can be reused).
            ids.update(id(v) for v in views)
            return True

        frames = asyncio.run(_tabs(url, 3, connected))
        assert frames == 9  # every tab was sent its frames
        assert len(refs) == 3 and len(ids) == 3  # three demos, alive at once
        assert _wait(lambda: not app.views)  # dropped on disconnect
        assert _wait(lambda: gc.collect() is not None and all(r() is None for r in refs))
        assert app.errors == 0
    finally:
        app.stop()


def test_release_free_memory_is_safe_to_call():
    assert release_free_memory() in (True, False)
    assert release_free_memory() in (True, False)  # twice: idempotent


def test_headless_tab_speaks_as_a_browser_tab():
    """open_tab's camera message is one viser decodes as a tab's camera, and an http://
    address is accepted."""
    from viser import _messages

    decoded = msgspec.msgpack.decode(msgspec.msgpack.encode(CAMERA_HELLO))
    assert decoded["type"] == "ViewerCameraMessage"
    assert hasattr(_messages, "ViewerCameraMessage")
    app = DemoApp(port=0)
    try:

        async def one() -> int:
            ws = await open_tab(app.url)  # http:// address
            try:
                return len(await asyncio.wait_for(ws.recv(), 20.0))
            finally:
                await ws.close()

        assert asyncio.run(one()) > 0
        assert _wait(lambda: not app.views)
    finally:
        app.stop()


@pytest.mark.parametrize("url", ["localhost:8080", "ftp://x", "ws://", ""])
def test_headless_tab_refuses_what_is_not_a_websocket_address(url):
    with pytest.raises(ValueError, match="url must be a ws://"):
        asyncio.run(open_tab(url))
    with pytest.raises(TypeError, match="url must be a str"):
        asyncio.run(open_tab(8080))  # type: ignore[arg-type]
