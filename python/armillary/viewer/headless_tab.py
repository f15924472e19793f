"""A browser tab without a browser: the viser client's first words, for load tests.

A viser client (the browser tab) opens a websocket with the subprotocol
``viser-v<version>`` and announces its camera before anything else; the server counts a
client as connected, and the demo builds that tab's labs, on this first camera message.
:func:`open_tab` does both, so a test or benchmark can open many tabs and read the frames
the server sends them, without Chromium. The camera is what a 1280 x 800 tab reports
(:data:`CAMERA_HELLO`).

Needs the ``viewer`` extra (viser brings ``websockets`` and ``msgspec``).
"""

from __future__ import annotations

from typing import Any

__all__ = ["CAMERA_HELLO", "open_tab"]

#: The camera message a 1280 x 800 browser tab sends when it connects (viser's
#: ``ViewerCameraMessage``; scalar-first quaternion, viewer coordinates).
CAMERA_HELLO: dict[str, Any] = {
    "type": "ViewerCameraMessage",
    "wxyz": (1.0, 0.0, 0.0, 0.0),
    "position": (0.0, 0.0, -10.0),
    "fov": 1.3,
    "near": 0.01,
    "far": 1000.0,
    "image_height": 800,
    "image_width": 1280,
    "look_at": (0.0, 0.0, 0.0),
    "up_direction": (0.0, 1.0, 0.0),
}


async def open_tab(url: str, **connect_options: Any) -> Any:
    """Connect to a viser server as a tab does and announce :data:`CAMERA_HELLO`.

    Parameters
    ----------
    url : str
        The server's websocket address (``ws://host:port``; an ``http://`` (``https://``)
        address is accepted and rewritten to ``ws://`` (``wss://``)). Anything else is a
        ``ValueError``.
    **connect_options
        Passed to ``websockets.connect`` (``compression=None``, …); ``max_size`` defaults
        to no limit, as a scene's first frame can be large.

    Returns
    -------
    websockets client connection
        Open; the caller closes it (``await ws.close()``) or uses it in ``async with``.

    Examples
    --------
    >>> import asyncio
    >>> from armillary.viewer.app import DemoApp
    >>> from armillary.viewer.headless_tab import open_tab
    >>> async def first_frame(url):
    ...     ws = await open_tab(url)
    ...     try:
    ...         return len(await asyncio.wait_for(ws.recv(), 20.0)) > 0
    ...     finally:
    ...         await ws.close()
    >>> app = DemoApp(port=0)  # doctest: +SKIP
    >>> asyncio.run(first_frame(app.url))  # doctest: +SKIP
    True
    """
    import msgspec
    import viser
    import websockets

    if not isinstance(url, str):
        raise TypeError(f"url must be a str, got {type(url).__name__}")
    if url.startswith("http://"):
        url = "ws://" + url[len("http://") :]
    elif url.startswith("https://"):
        url = "wss://" + url[len("https://") :]
    if not url.startswith(("ws://", "wss://")) or len(url.split("://", 1)[1]) == 0:
        raise ValueError(f"url must be a ws://, wss:// or http:// address, got {url!r}")
    options: dict[str, Any] = {"max_size": None, **connect_options}
    protocol: Any = f"viser-v{viser.__version__}"  # websockets types it as a Subprotocol
    ws = await websockets.connect(url, subprotocols=[protocol], **options)
    await ws.send(msgspec.msgpack.encode(CAMERA_HELLO))
    return ws
