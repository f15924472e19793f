"""The demo server: one viser server, a demo per browser tab, one animation thread.

``DemoApp(host, port)`` starts a viser server. Every browser tab that connects gets its
own :class:`~armillary.viewer.client_view.ClientView` (its own GUI, 3D scene and labs:
Scene, Transformations, Orientation, Interpolation, Path), built when it connects and
dropped when it disconnects, so a class of students can share one server without
touching each other's controls. One background thread advances every tab's visible lab
in real time. The world's up direction is +Y, as in Unity; everything is placed through
:mod:`armillary.viewer.frames`.

Examples
--------
>>> app = DemoApp(port=0)            # doctest: +SKIP
>>> print(app.url); app.serve_forever()  # doctest: +SKIP
"""

from __future__ import annotations

import ctypes
import gc
import sys
import threading
import time
import warnings
from typing import Any

import viser

from armillary.viewer.client_view import LABS, ClientView

__all__ = ["LABS", "DemoApp", "release_free_memory"]


class DemoApp:
    """The ``armillary demo`` viewer.

    Parameters
    ----------
    host : str, default "127.0.0.1"
        Address to bind.
    port : int, default 8080
        Port; 0 picks a free one.
    fps : float, default 30
        Animation rate of the background thread (frames per second, for every tab).
    start : bool, default True
        Start the animation thread now.
    view_factory : callable, optional
        ``view_factory(client)`` makes a tab's view (anything with ``tick(dt)``); the
        default is :class:`ClientView`, the demo (``armillary view`` passes its
        :class:`~armillary.viewer.file_view.FileView`).

    Attributes
    ----------
    server : viser.ViserServer
    views : dict of int to ClientView
        The connected tabs' demos, by viser client id.

    Examples
    --------
    >>> from armillary.viewer.app import DemoApp
    >>> app = DemoApp(port=0)                        # doctest: +SKIP
    >>> app.url                                      # doctest: +SKIP
    'http://127.0.0.1:...'
    >>> app.view().show("Orientation")   # the newest tab, once one is open  # doctest: +SKIP
    >>> app.stop()                                   # doctest: +SKIP
    """

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = 8080,
        fps: float = 30.0,
        start: bool = True,
        view_factory: Any = None,
    ) -> None:
        if port == 0:
            port = _free_port(host)
        self.server = viser.ViserServer(host=host, port=port, label="armillary", verbose=False)
        self.server.scene.set_up_direction("+y")
        # A tab that closes while its frame is being sent makes viser warn about messages
        # queued on the closed connection; that is a normal end of a tab, not a problem.
        warnings.filterwarnings(
            "ignore", message=r"Queued a \w+ on a closed connection", category=UserWarning
        )
        self.fps = float(fps)
        self.views: dict[int, Any] = {}
        factory = ClientView if view_factory is None else view_factory
        self._views_lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._release_timer: threading.Timer | None = None
        self.errors = 0

        @self.server.on_client_connect
        def _(client: Any) -> None:
            view = factory(client)
            with self._views_lock:
                self.views[client.client_id] = view

        @self.server.on_client_disconnect
        def _(client: Any) -> None:
            with self._views_lock:
                self.views.pop(client.client_id, None)
            self._release_soon()

        if start:
            self.start()

    @property
    def url(self) -> str:
        """The address to open in a browser."""
        host = self.server.get_host()
        return f"http://{'127.0.0.1' if host in ('0.0.0.0', '') else host}:{self.server.get_port()}"

    def view(self, client_id: int | None = None) -> ClientView:
        """A connected tab's demo: by client id, or the only (else newest) one."""
        with self._views_lock:
            if not self.views:
                raise LookupError("no browser tab is connected")
            if client_id is None:
                return self.views[max(self.views)]
            return self.views[client_id]

    def tick(self, dt: float) -> None:
        """Advance every tab's visible lab by ``dt`` seconds (the thread calls this).

        A tab that fails (for example one that disconnects in the middle of an update)
        does not stop the others.
        """
        with self._views_lock:
            views = list(self.views.items())
        for cid, view in views:
            try:
                view.tick(dt)
            except Exception as e:
                with self._views_lock:
                    gone = cid not in self.views
                if not gone:
                    self.errors += 1
                    if self.errors <= 5:  # keep serving; do not flood the log
                        print(f"armillary demo: animation error in tab {cid}: {e!r}")

    def _loop(self) -> None:
        # A fixed-rate clock: the wait shrinks by the time the ticks took, so the rate stays
        # at fps while the work fits in a period. Past that (many tabs on a small machine)
        # the thread still waits half as long as it worked: the frames it queued are sent
        # by viser's event loop, which needs the interpreter too, and a loop that never
        # waits would starve it (every tab's updates then collapse to a few per second).
        # So the frame rate degrades evenly across the tabs instead.
        period = 1.0 / self.fps
        last = time.perf_counter()
        deadline = last + period
        wait = period
        while not self._stop.wait(wait):
            now = time.perf_counter()
            try:
                self.tick(min(now - last, 0.25))
            except Exception as e:  # keep serving
                print(f"armillary demo: animation error: {e!r}")
            last = now
            done = time.perf_counter()
            deadline = max(deadline + period, now)
            wait = max(deadline - done, 0.5 * (done - now))

    def _release_soon(self) -> None:
        """After tabs leave, collect their demos and give freed memory back to the system
        (once per second at most, so that a class leaving at once costs one pass)."""
        with self._views_lock:
            if self._release_timer is not None:
                return
            self._release_timer = threading.Timer(1.0, self._release)
            self._release_timer.daemon = True
            self._release_timer.start()

    def _release(self) -> None:
        with self._views_lock:
            self._release_timer = None
        gc.collect()
        release_free_memory()

    def start(self) -> None:
        """Start the animation thread (idempotent)."""
        if self._thread is None:
            self._thread = threading.Thread(target=self._loop, name="armillary-demo", daemon=True)
            self._thread.start()

    def serve_forever(self) -> None:
        """Block until interrupted (Ctrl-C raises KeyboardInterrupt here)."""
        self.start()
        while not self._stop.wait(0.5):
            pass

    def stop(self) -> None:
        """Stop the animation and the server."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
        self.server.stop()


def release_free_memory() -> bool:
    """Give memory that Python has freed back to the system (glibc's ``malloc_trim``).

    A demo's objects are freed when its tab leaves, but the C allocator keeps the pages
    for reuse, so the process's resident size would stay at its peak. Returns whether
    the call was made (False where glibc is not the allocator).

    Examples
    --------
    >>> import sys
    >>> from armillary.viewer.app import release_free_memory
    >>> release_free_memory() == sys.platform.startswith("linux")   # glibc's malloc_trim
    True
    """
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL("libc.so.6")
        libc.malloc_trim(0)
    except (OSError, AttributeError):
        return False
    return True


def _free_port(host: str) -> int:
    import socket

    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((host if host not in ("", "0.0.0.0") else "127.0.0.1", 0))
        return int(s.getsockname()[1])
