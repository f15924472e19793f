"""Small shared pieces of the labs: read-only GUI readouts, Unity axis triads, markers.

Display glue only: geometry is built in Unity's frame and placed through
:mod:`armillary.viewer.frames`.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from armillary import primitives
from armillary.primitives import Mesh
from armillary.viewer import frames

__all__ = [
    "AXIS_COLOURS",
    "ChoiceButtons",
    "PoseCache",
    "add_object",
    "add_readout",
    "add_unity_axes",
    "box_corners",
    "circle",
    "merge",
    "number",
    "pointer",
    "torus",
    "vector",
]

#: Colours of the x, y, z axes (red, green, blue), as in Unity's gizmos.
AXIS_COLOURS = ((220, 50, 50), (40, 170, 60), (40, 90, 230))


def add_readout(gui: Any, label: str, value: str = "") -> Any:
    """A read-only text field with a fixed label (the browser tests find it by the label)."""
    return gui.add_text(label, initial_value=value, disabled=True)


class ChoiceButtons:
    """A row of mutually exclusive buttons that shows which one is selected.

    viser's button group draws every option alike, so a student cannot see which lab or
    frame is on. Here each option is a full-width button: the selected one is filled in
    ``colour``, the others grey. Clicking one selects it and calls the callbacks given to
    :meth:`on_change` with the new value.

    Parameters
    ----------
    gui : viser GUI API
        ``client.gui`` (or ``server.gui``).
    options : sequence of str
        The button labels (also the values).
    value : str
        The option selected at first.
    colour : str, default "blue"
        A Mantine colour name for the selected button.
    """

    def __init__(self, gui: Any, options: Any, value: str, colour: str = "blue") -> None:
        self.options = tuple(options)
        if value not in self.options:
            raise ValueError(f"value {value!r} is not one of {self.options}")
        self.colour = colour
        self.value = value
        self._callbacks: list[Any] = []
        self.buttons = {
            o: gui.add_button(o, color=colour if o == value else "gray") for o in self.options
        }
        for o, b in self.buttons.items():
            b.on_click(lambda _e, o=o: self._clicked(o))

    def on_change(self, fn: Any) -> Any:
        """Register ``fn(value)``, called after a click selects ``value``."""
        self._callbacks.append(fn)
        return fn

    def _clicked(self, option: str) -> None:
        self.select(option)
        for fn in self._callbacks:
            fn(option)

    def select(self, option: str) -> None:
        """Show ``option`` as selected (no callbacks)."""
        if option not in self.options:
            raise ValueError(f"unknown option {option!r}; expected one of {self.options}")
        self.value = option
        for o, b in self.buttons.items():
            c = self.colour if o == option else "gray"
            if b.color != c:
                b.color = c


def box_corners(lo: Any, hi: Any) -> npt.NDArray[np.float64]:
    """The 8 corners of the axis-aligned box ``[lo, hi]``, shape (8, 3) (for framing)."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    idx = np.array([[i >> 2 & 1, i >> 1 & 1, i & 1] for i in range(8)])
    return np.where(idx == 1, hi, lo)


class PoseCache:
    """Sets node properties only when they change, with a cheap comparison.

    An animated lab sets a dozen positions and rotations per frame for every browser tab;
    viser's own setters compare with ``np.allclose`` (tens of microseconds each), so
    unchanged values (a static object, a rotation that stays put) cost more than they
    should at a class's scale. This keeps the last value sent per (node, property) as a
    tuple of floats and calls the setter only when it differs.
    """

    def __init__(self) -> None:
        self._sent: dict[tuple[int, str], tuple[float, ...]] = {}

    def set(self, handle: Any, attr: str, value: Any) -> None:
        """``setattr(handle, attr, value)`` unless ``value`` is what was sent last."""
        key = (id(handle), attr)
        v = tuple(float(c) for c in np.ravel(value))
        if self._sent.get(key) != v:
            setattr(handle, attr, value)
            self._sent[key] = v


def number(handle: Any, fallback: float, lo: float | None = None, hi: float | None = None) -> float:
    """The value of a number input or slider, made safe: finite and within its range.

    A slider's text box accepts anything typed (500 on a ±180 slider, an empty field, a
    word). The value is clamped to ``[lo, hi]`` (default: the handle's own ``min`` and
    ``max`` where it has them); a value that is not a finite number is replaced by
    ``fallback``. Whatever the handle shows is corrected to the value returned, so the
    field, the slider and the computation always agree.
    """
    lo = getattr(handle, "min", None) if lo is None else lo
    hi = getattr(handle, "max", None) if hi is None else hi
    try:
        x = float(handle.value)
    except (TypeError, ValueError):
        x = float("nan")
    if not np.isfinite(x):
        x = float(fallback)
    if lo is not None:
        x = max(x, float(lo))
    if hi is not None:
        x = min(x, float(hi))
    try:
        if float(handle.value) != x:
            handle.value = x
    except (TypeError, ValueError):
        handle.value = x
    return x


def vector(
    handle: Any, fallback: tuple[float, ...], lo: float | None = None, hi: float | None = None
) -> tuple[float, ...]:
    """The components of a vector input, made safe as :func:`number` makes a number.

    Each component that is not a finite number is replaced by the same component of
    ``fallback``, and each is clamped to ``[lo, hi]`` when given; the field is corrected.
    """
    raw = handle.value
    try:
        vals = [float(c) for c in raw]
    except (TypeError, ValueError):
        vals = [float("nan")] * len(fallback)
    if len(vals) != len(fallback):
        vals = [float("nan")] * len(fallback)
    out = []
    for x, f in zip(vals, fallback):
        if not np.isfinite(x):
            x = float(f)
        if lo is not None:
            x = max(x, float(lo))
        if hi is not None:
            x = min(x, float(hi))
        out.append(x)
    if tuple(vals) != tuple(out):
        handle.value = tuple(out)
    return tuple(out)


def add_unity_axes(
    scene: Any, name: str, length: float = 1.0, handed: str = "left", thickness: float = 0.03
) -> Any:
    """Three segments along the node's local Unity +X, +Y, +Z axes, coloured red, green,
    blue; in the default left-handed view +X is mirrored like everything else, so the
    triad looks left-handed."""
    tips = frames.points(np.eye(3) * length, handed)
    segs = np.stack([np.zeros((3, 3)), tips], axis=1)
    cols = np.repeat(np.asarray(AXIS_COLOURS, dtype=np.uint8)[:, None, :], 2, axis=1)
    return scene.add_line_segments(name, segs, cols, thickness=thickness)


def circle(normal_axis: int, radius: float, n: int = 96) -> npt.NDArray[np.float64]:
    """Segments (n, 2, 3) of a circle about the coordinate axis ``normal_axis`` (0, 1, 2),
    in Unity coordinates."""
    phi = np.linspace(0.0, 2.0 * np.pi, n + 1)
    u, v = [(1, 2), (2, 0), (0, 1)][normal_axis]
    p = np.zeros((n + 1, 3))
    p[:, u] = radius * np.cos(phi)
    p[:, v] = radius * np.sin(phi)
    return np.stack([p[:-1], p[1:]], axis=1)


def torus(normal_axis: int, radius: float, tube: float = 0.035, n: int = 96, m: int = 8) -> Mesh:
    """A thin ring about the coordinate axis ``normal_axis`` (0, 1, 2), in Unity
    coordinates, with Unity's winding (that of :mod:`armillary.primitives`).

    The gimbal's rings are meshes rather than line segments so that their colour can be
    changed reliably at run time (a mesh's colour is one property).
    """
    u, v = [(1, 2), (2, 0), (0, 1)][normal_axis]
    phi = np.linspace(0.0, 2.0 * np.pi, n + 1)[:, None]  # around the ring
    psi = np.linspace(0.0, 2.0 * np.pi, m + 1)[None, :]  # around the tube
    radial = np.zeros((n + 1, m + 1, 3))
    radial[..., u] = np.cos(phi)
    radial[..., v] = np.sin(phi)
    along = np.zeros(3)
    along[normal_axis] = 1.0
    normal = radial * np.cos(psi)[..., None] + along * np.sin(psi)[..., None]
    verts = radial * radius + normal * tube
    tri = primitives._grid_triangles(n, m)
    # match the primitives' winding: the first triangle's normal must point outward
    # exactly as a sphere's does (Unity's clockwise-from-outside order)
    sph = primitives.sphere()
    a, b, c = sph.vertices[sph.triangles[0]]
    sphere_sign = np.sign(np.dot(np.cross(b - a, c - a), a + b + c))
    flat_v = verts.reshape(-1, 3)
    a, b, c = flat_v[tri[0]]
    out = normal.reshape(-1, 3)[tri[0]].sum(axis=0)
    if np.sign(np.dot(np.cross(b - a, c - a), out)) != sphere_sign:
        tri = tri[:, ::-1]
    return Mesh(flat_v, normal.reshape(-1, 3), np.ascontiguousarray(tri, dtype=np.int32), "Ring")


def merge(*meshes: Mesh, name: str = "") -> Mesh:
    """One mesh made of several (vertices stacked, triangle indices shifted)."""
    offsets = np.cumsum([0] + [len(m.vertices) for m in meshes[:-1]])
    return Mesh(
        np.vstack([m.vertices for m in meshes]),
        np.vstack([m.normals for m in meshes]),
        np.vstack([m.triangles + o for m, o in zip(meshes, offsets)]).astype(np.int32),
        name,
    )


def pointer(length: float = 1.2) -> Mesh:
    """A flat box pointing along Unity +Z (its forward) with a nose: an asymmetric object
    whose orientation is easy to read. Built from Unity's cube mesh."""
    body = primitives.cube()
    nose = primitives.cube()
    bv = body.vertices * np.array([0.5, 0.18, length])
    nv = nose.vertices * np.array([0.18, 0.18, 0.3]) + np.array([0.0, 0.09, length / 2 + 0.1])
    return merge(
        Mesh(bv, body.normals, body.triangles),
        Mesh(nv, nose.normals, nose.triangles),
        name="Pointer",
    )


def add_object(
    scene: Any, name: str, mesh: Mesh, colour: tuple[int, int, int], handed: str = "left", **kw: Any
) -> Any:
    """A mesh given in Unity object space, shown through :func:`frames.mesh`."""
    v, f = frames.mesh(mesh, handed)
    return scene.add_mesh_simple(name, v, f, color=colour, **kw)
