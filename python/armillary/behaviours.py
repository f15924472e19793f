"""Built-in behaviours: ``Mover``, ``Orbit``, ``Spin``, ``PathFollower``.

Each is a :class:`armillary.Behaviour`; attach with ``game_object.add_component(...)``
and drive with :meth:`armillary.Scene.step` or :meth:`armillary.Scene.run`. Angles are in
degrees (Unity's API); conventions are in ``docs/conventions.md``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, Union

import numpy as np
import numpy.typing as npt

from armillary._core import Space, Transform, Vector3
from armillary.interpolation import CatmullRom
from armillary.scene import Behaviour

__all__ = ["Mover", "Orbit", "PathFollower", "Spin"]

_Vec3Like = Union[Vector3, Sequence[float], npt.NDArray[Any]]


def _finite(x: float, arg: str, positive: bool = False) -> float:
    x = float(x)
    if not math.isfinite(x) or (positive and x <= 0):
        raise ValueError(f"{arg} must be finite{' and > 0' if positive else ''}, got {x}")
    return x


def _vec3(v: _Vec3Like, arg: str, nonzero: bool = False) -> Vector3:
    """``v`` as a finite Vector3 (``ValueError`` naming ``arg`` otherwise)."""
    a = np.asarray(v, dtype=float)
    if a.shape != (3,) or not np.isfinite(a).all():
        raise ValueError(f"{arg} must be 3 finite numbers, got {v!r}")
    if nonzero and not a.any():
        raise ValueError(f"{arg} must not be zero")
    return Vector3(*a)


class Mover(Behaviour):
    """Moves its object back and forth along an axis, sinusoidally.

    ``local_position = start + axis * amplitude * sin(2π t / period)``, where ``start`` is
    the local position when :meth:`start` runs and ``t`` the time since then (the sum of
    the ``dt`` passed to :meth:`update`). For a root object (the lecture's Cube) the local
    position is the world position; using the local position lets a moving child follow
    its parent as well.

    Parameters
    ----------
    axis : Vector3 or sequence of 3 floats, default Vector3.right (1, 0, 0)
        Direction of motion in the parent's space (not normalised: its length multiplies
        the amplitude).
    amplitude : float, default 1.0
        Largest distance from ``start`` (units).
    period : float, default 2.0
        Seconds for one full back-and-forth cycle; must be > 0.

    Examples
    --------
    >>> from armillary import Scene
    >>> s = Scene()
    >>> _ = s.create("Cube").add_component(Mover, axis=(1, 0, 0), amplitude=2.0, period=4.0)
    >>> s.run(seconds=1.0, fps=10).positions[-1, 0].round(6) + 0.0
    array([2., 0., 0.])
    """

    def __init__(
        self, axis: _Vec3Like = (1.0, 0.0, 0.0), amplitude: float = 1.0, period: float = 2.0
    ) -> None:
        super().__init__()
        self.axis = _vec3(axis, "axis")
        self.amplitude = _finite(amplitude, "amplitude")
        self.period = _finite(period, "period", positive=True)
        self.elapsed = 0.0
        self.start_position = Vector3.zero

    def start(self) -> None:
        self.start_position = self.transform.local_position
        self.elapsed = 0.0

    def update(self, dt: float) -> None:
        self.elapsed += dt
        s = self.amplitude * math.sin(2.0 * math.pi * self.elapsed / self.period)
        self.transform.local_position = self.start_position + self.axis * s


class Orbit(Behaviour):
    """Orbits its object around a centre at a constant angular speed (``rotate_around``).

    Each update calls ``transform.rotate_around(centre, axis, degrees_per_second * dt)``:
    the object's position turns about the world ``axis`` through the centre, and its
    rotation turns by the same amount (Unity's ``RotateAround``). The centre is
    ``target.position`` if a target is given, else the parent's world position (its
    origin), else the world origin.

    Parameters
    ----------
    degrees_per_second : float, default 90.0
        Angular speed (a full turn in 4 s); positive is clockwise seen from the tip of the
        axis in Unity's left-handed frame (see docs/conventions.md).
    axis : Vector3 or sequence of 3 floats, default Vector3.up (0, 1, 0)
        World axis of the orbit.
    target : Transform, optional
        What to orbit instead of the parent.

    Examples
    --------
    >>> from armillary import Scene
    >>> s = Scene()
    >>> _ = s.create("Moon", local_position=(1, 0, 0)).add_component(Orbit, degrees_per_second=90)
    >>> s.run(seconds=1.0, fps=10).positions[-1, 0].round(6) + 0.0
    array([ 0.,  0., -1.])
    """

    def __init__(
        self,
        degrees_per_second: float = 90.0,
        axis: _Vec3Like = (0.0, 1.0, 0.0),
        target: Transform | None = None,
    ) -> None:
        super().__init__()
        self.degrees_per_second = _finite(degrees_per_second, "degrees_per_second")
        self.axis = _vec3(axis, "axis", nonzero=True)
        if target is not None and not isinstance(target, Transform):
            raise TypeError(f"target must be a Transform, not {type(target).__name__}")
        self.target = target

    def centre(self) -> Vector3:
        """The current orbit centre (world space)."""
        if self.target is not None:
            return self.target.position
        parent = self.transform.parent
        return parent.position if parent is not None else Vector3.zero

    def update(self, dt: float) -> None:
        self.transform.rotate_around(self.centre(), self.axis, self.degrees_per_second * dt)


class Spin(Behaviour):
    """Turns its object at a constant angular velocity: ``rotate(axis, speed * dt, space)``.

    Parameters
    ----------
    degrees_per_second : float, default 90.0
        Angular speed.
    axis : Vector3 or sequence of 3 floats, default Vector3.up (0, 1, 0)
        Axis of the spin, in the object's own axes (``Space.SELF``) or the world's.
    space : Space, default Space.SELF
        ``Space.SELF`` spins about the object's own axis, ``Space.WORLD`` about the world
        axis (docs/unity-semantics.md §5.6).

    Examples
    --------
    >>> from armillary import Scene, Vector3
    >>> s = Scene()
    >>> cube = s.create("Cube")
    >>> _ = cube.add_component(Spin, degrees_per_second=90)
    >>> _ = s.run(seconds=1.0, fps=10)
    >>> cube.transform.forward == Vector3.right
    True
    """

    def __init__(
        self,
        degrees_per_second: float = 90.0,
        axis: _Vec3Like = (0.0, 1.0, 0.0),
        space: Space = Space.SELF,
    ) -> None:
        super().__init__()
        self.degrees_per_second = _finite(degrees_per_second, "degrees_per_second")
        self.axis = _vec3(axis, "axis", nonzero=True)
        if not isinstance(space, Space):
            raise TypeError(f"space must be a Space, not {type(space).__name__}")
        self.space = space

    def update(self, dt: float) -> None:
        self.transform.rotate(self.axis, self.degrees_per_second * dt, self.space)


class PathFollower(Behaviour):
    """Moves its object along a polyline of world points at constant speed.

    With ``curve="linear"`` (the default) the path is made of straight segments between
    consecutive points; with ``curve="catmull_rom"`` it is the Catmull-Rom spline through
    the points from :mod:`armillary.interpolation` (``CatmullRom``, default
    parameterisation, arc-length sampled so the speed stays constant). The object starts at
    ``points[0]`` and covers ``speed`` units of arc length per second. At the end it stops,
    or, with ``loop=True``, continues along the closing segment back to ``points[0]`` and
    around again.

    Parameters
    ----------
    points : array_like, shape (n, 3), n >= 2
        World positions of the path's vertices.
    speed : float, default 1.0
        Units per second (> 0).
    loop : bool, default False
        Whether the path is closed.
    curve : {"linear", "catmull_rom"}, default "linear"
        Straight segments, or the Catmull-Rom spline through the points.

    Examples
    --------
    >>> from armillary import Scene
    >>> s = Scene()
    >>> path = [(0, 0, 0), (2, 0, 0), (2, 0, 2)]
    >>> _ = s.create("Cube").add_component(PathFollower, points=path, speed=1.0)
    >>> s.run(seconds=3.0, fps=10).positions[-1, 0].round(6) + 0.0
    array([2., 0., 1.])
    """

    def __init__(
        self,
        points: npt.ArrayLike,
        speed: float = 1.0,
        loop: bool = False,
        curve: str = "linear",
    ) -> None:
        super().__init__()
        if curve not in ("linear", "catmull_rom"):
            raise ValueError(f'curve must be "linear" or "catmull_rom", got {curve!r}')
        pts = np.array(points, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != 3 or pts.shape[0] < 2:
            raise ValueError(f"points must have shape (n, 3) with n >= 2, got {pts.shape}")
        if not np.isfinite(pts).all():
            raise ValueError("points must be finite")
        if loop:
            pts = np.vstack([pts, pts[:1]])
        seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        if seg.sum() == 0:
            raise ValueError("the path has zero length")
        self.points = pts
        self.curve = curve
        self.cumulative = np.concatenate([[0.0], np.cumsum(seg)])
        self._spline = (
            CatmullRom(pts[:-1] if loop else pts, closed=bool(loop))
            if curve == "catmull_rom"
            else None
        )
        self.speed = _finite(speed, "speed", positive=True)
        self.loop = bool(loop)
        self.distance = 0.0

    @property
    def length(self) -> float:
        """Total arc length of the path (including the closing segment if looped)."""
        if self._spline is not None:
            return float(self._spline.length)
        return float(self.cumulative[-1])

    def point_at(self, distance: float) -> Vector3:
        """The point ``distance`` units along the path (wrapped if looped, else clamped)."""
        d = distance % self.length if self.loop else min(max(distance, 0.0), self.length)
        if self._spline is not None:
            return self._spline.point_at_distance(d)
        k = int(np.searchsorted(self.cumulative, d, side="right")) - 1
        k = min(max(k, 0), len(self.points) - 2)
        span = self.cumulative[k + 1] - self.cumulative[k]
        u = 0.0 if span == 0 else (d - self.cumulative[k]) / span
        p = self.points[k] + u * (self.points[k + 1] - self.points[k])
        return Vector3(*p)

    def start(self) -> None:
        self.distance = 0.0
        self.transform.position = self.point_at(0.0)

    def update(self, dt: float) -> None:
        self.distance += self.speed * dt
        self.transform.position = self.point_at(self.distance)
