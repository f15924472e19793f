"""Default camera views: every lab's content framed left of the control panel.

A lab names the points that must be seen (in Unity coordinates) and the direction it is
looked at from; :func:`frame` finds the camera position and look-at point that put all of
them inside a target window of the screen — the part the floating control panel does not
cover — as close as possible. The projection is a pinhole camera with the viewer's
vertical field of view (:data:`armillary.viewer.client_view.FOV_DEGREES`) and the design
window's aspect ratio.

With the orientation fixed, a point's normalised screen coordinates are
``x = (p − c)·r / ((p − c)·f · tan(fov_x / 2))`` (and likewise ``y`` with ``u`` and
``fov_y``), where ``c`` is the camera position and ``r``, ``u``, ``f`` its right, up and
forward unit vectors. ``lo ≤ x ≤ hi`` is linear in ``c``; writing
``c = c0 + a r + b u − d f`` the x bounds constrain ``a`` and the y bounds ``b`` for a
given distance ``d``, so the smallest feasible ``d`` is found by bisection and ``a``, ``b``
are centred in their feasible intervals.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from armillary.viewer import frames

__all__ = ["DESIGN_ASPECT", "WINDOW_X", "WINDOW_Y", "frame", "project"]

#: The design window (1280 x 800): a laptop screen or a projector's.
DESIGN_ASPECT = 1280.0 / 800.0
#: The horizontal part of the screen (normalised, -1 left to 1 right) for a lab's
#: content: viser's "large" floating panel covers about the right 31% of a 1280-pixel
#: window (x > 0.38), the left margin keeps labels on screen.
WINDOW_X = (-0.90, 0.26)
#: The vertical part (-1 bottom to 1 top).
WINDOW_Y = (-0.82, 0.80)


def _basis(direction: npt.ArrayLike) -> tuple[Any, Any, Any]:
    """Right, up and forward unit vectors (viewer frame) of a camera looking along
    ``-direction`` (``direction`` points from the content towards the camera), up +Y."""
    back = np.asarray(direction, dtype=float)
    f = -back / np.linalg.norm(back)
    r = np.cross(f, (0.0, 1.0, 0.0))
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    return r, u, f


def frame(
    points: npt.ArrayLike,
    direction: npt.ArrayLike,
    fov_degrees: float,
    aspect: float = DESIGN_ASPECT,
    window_x: tuple[float, float] = WINDOW_X,
    window_y: tuple[float, float] = WINDOW_Y,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """The camera that shows ``points`` inside the window, looking along ``-direction``.

    Parameters
    ----------
    points : array_like, shape (n, 3)
        What must be on screen, Unity coordinates.
    direction : array_like, shape (3,)
        From the content towards the camera, Unity coordinates (not parallel to +Y).
    fov_degrees : float
        Vertical field of view.
    aspect : float
        Width / height of the window.
    window_x, window_y : (float, float)
        The target part of the screen in normalised coordinates.

    Returns
    -------
    position, look_at : ndarray, shape (3,)
        Unity coordinates. ``look_at`` is the point on the view axis at the distance of
        the points' centre.

    Examples
    --------
    >>> from armillary.viewer.framing import frame, project
    >>> cube = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    >>> position, look_at = frame(cube, direction=(0, 0, -1), fov_degrees=40)
    >>> x, y = (project(cube, position, look_at, 40, 1280, 800) / (640, 400) - 1).T
    >>> round(float(x.min()), 2), round(float(x.max()), 2)   # inside WINDOW_X = (-0.9, 0.26)
    (-0.81, 0.17)
    """
    p = frames.points(np.asarray(points, dtype=float).reshape(-1, 3))
    r, u, f = _basis(frames.point(direction))
    ty = np.tan(np.radians(fov_degrees) / 2.0)
    tx = ty * aspect
    c0 = p.mean(axis=0)
    pr, pu, pf = (p - c0) @ r, (p - c0) @ u, (p - c0) @ f

    def interval(pa: Any, t: float, lo: float, hi: float, d: float) -> tuple[float, float]:
        # lo <= (pa - a) / ((pf + d) t) <= hi  <=>  pa - hi t (pf + d) <= a <= pa - lo t (pf + d)
        depth = pf + d
        return float(np.max(pa - hi * t * depth)), float(np.min(pa - lo * t * depth))

    def feasible(d: float) -> bool:
        if np.any(pf + d <= 0.1):
            return False
        ax = interval(pr, tx, *window_x, d)
        ay = interval(pu, ty, *window_y, d)
        return ax[0] <= ax[1] and ay[0] <= ay[1]

    lo, hi = 0.0, 1.0
    while not feasible(hi):
        hi *= 2.0
        if hi > 1e6:
            raise ValueError("cannot frame these points")
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if feasible(mid) else (mid, hi)
    d = hi * 1.03  # a little air
    a = float(np.mean(interval(pr, tx, *window_x, d)))
    b = float(np.mean(interval(pu, ty, *window_y, d)))
    cam = c0 + a * r + b * u - d * f
    look = cam + f * float(np.mean((p - cam) @ f))
    return frames.point_to_unity(cam), frames.point_to_unity(look)


def project(
    points: npt.ArrayLike,
    position: npt.ArrayLike,
    look_at: npt.ArrayLike,
    fov_degrees: float,
    width: float,
    height: float,
) -> npt.NDArray[np.float64]:
    """Pixel coordinates ``(x right, y down)`` of Unity points seen by a camera at
    ``position`` looking at ``look_at`` (up +Y), shape (n, 2).

    Examples
    --------
    >>> from armillary.viewer.framing import project
    >>> project([(0, 0, 0), (1, 1, 0)], position=(0, 0, -10), look_at=(0, 0, 0),
    ...         fov_degrees=90, width=800, height=600)   # +X is right, +Y up (y pixels down)
    array([[400., 300.],
           [430., 270.]])
    """
    p = frames.points(np.asarray(points, dtype=float).reshape(-1, 3))
    cam, look = frames.point(position), frames.point(look_at)
    r, u, f = _basis(cam - look)
    q = p - cam
    z = q @ f
    fy = (height / 2.0) / np.tan(np.radians(fov_degrees) / 2.0)
    return np.stack([width / 2.0 + fy * (q @ r) / z, height / 2.0 - fy * (q @ u) / z], axis=1)
