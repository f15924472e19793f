"""Unity's primitive shapes as triangle meshes, with Unity's default sizes and pivots.

========  =========================================================  ==================
function  shape (object space, +Y up)                                Unity name
========  =========================================================  ==================
plane     10 x 10 units in XZ at y = 0, 10 x 10 quads, normal +Y     ``Plane``
cube      1 x 1 x 1 centred on the origin, 4 vertices per face       ``Cube``
sphere    diameter 1 (radius 0.5) UV sphere centred on the origin    ``Sphere``
capsule   height 2 along Y, radius 0.5, centred (caps at y = ±0.5)   ``Capsule``
========  =========================================================  ==================

Winding. Unity draws the front face of a triangle when its vertices appear **clockwise**
to a viewer outside the mesh, in Unity's left-handed frame (docs/conventions.md). With the
component formula of the cross product this means ``cross(b − a, c − a)`` points
**outward** (along the outward normal): a left-handed frame shows the same numbers
mirrored, so "clockwise seen in a left-handed frame" is the numerical condition
"counter-clockwise in a right-handed frame" (for example Unity's Quad has the triangle
(−½,−½,0), (½,½,0), (½,−½,0), which is clockwise seen from −Z, and the cross product of its
edges is (0, 0, −1), its normal). ``tests/test_primitives.py`` checks both the screen-space
statement (every triangle is clockwise when projected into a left-handed camera looking
at it from outside) and the cross-product statement.

Why Python + NumPy and not Rust: these meshes are data generated once per shape (a few
hundred vertices, vectorised NumPy, no per-frame cost), like I/O; keeping them in
Python makes the geometry easy to read and to change, and nothing in the core needs them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

__all__ = ["Mesh", "capsule", "cube", "mesh", "plane", "sphere"]


@dataclass(frozen=True)
class Mesh:
    """A triangle mesh.

    Attributes
    ----------
    vertices : ndarray, shape (n, 3), float64
        Vertex positions (object space).
    normals : ndarray, shape (n, 3), float64
        Unit outward vertex normals.
    triangles : ndarray, shape (m, 3), int32
        Vertex indices, Unity winding (clockwise seen from outside; see the module docs).
    name : str
        The primitive's name.

    Examples
    --------
    >>> m = cube()
    >>> m.name, m.vertices.shape, m.normals.shape, m.triangles.shape
    ('Cube', (24, 3), (24, 3), (12, 3))
    """

    vertices: npt.NDArray[np.float64]
    normals: npt.NDArray[np.float64]
    triangles: npt.NDArray[np.int32]
    name: str = ""

    def bounds(self) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """The axis-aligned bounding box ``(min, max)``, each shape (3,)."""
        return self.vertices.min(axis=0), self.vertices.max(axis=0)


def _grid_triangles(n_rows: int, n_cols: int) -> npt.NDArray[np.int32]:
    """Two triangles per cell of a (n_rows+1) x (n_cols+1) vertex grid, vertex (j, i) at
    index ``j*(n_cols+1) + i``: triangles (j,i), (j,i+1), (j+1,i) and
    (j,i+1), (j+1,i+1), (j+1,i), so ``cross(b−a, c−a)`` is along ``d(col) × d(row)``
    (the caller orients rows and columns so that this is outward)."""
    j, i = np.meshgrid(np.arange(n_rows), np.arange(n_cols), indexing="ij")
    w = n_cols + 1
    v00 = (j * w + i).ravel()
    v01 = v00 + 1
    v10 = v00 + w
    v11 = v10 + 1
    t = np.stack([np.stack([v00, v01, v10], 1), np.stack([v01, v11, v10], 1)], 1)
    return t.reshape(-1, 3).astype(np.int32)


def plane(size: float = 10.0, subdivisions: int = 10) -> Mesh:
    """Unity's Plane: ``size`` x ``size`` units in XZ at y = 0, centred, normal +Y,
    ``subdivisions`` quads per side (Unity: 10 x 10, 121 vertices, 200 triangles).

    Returns
    -------
    Mesh

    Examples
    --------
    >>> m = plane(size=10.0, subdivisions=10)
    >>> m.vertices.shape, float(m.vertices[:, 0].min()), float(m.vertices[:, 0].max())
    ((121, 3), -5.0, 5.0)
    """
    if subdivisions < 1:
        raise ValueError(f"subdivisions must be >= 1, got {subdivisions}")
    s = np.linspace(-size / 2, size / 2, subdivisions + 1)
    # rows along x, columns along z: d(col) x d(row) = z x x = +y (outward)
    x, z = np.meshgrid(s, s, indexing="ij")
    v = np.stack([x.ravel(), np.zeros(x.size), z.ravel()], 1)
    n = np.tile([0.0, 1.0, 0.0], (len(v), 1))
    return Mesh(v, n, _grid_triangles(subdivisions, subdivisions), "Plane")


def cube(size: float = 1.0) -> Mesh:
    """Unity's Cube: ``size`` units on a side, centred on the origin; 24 vertices (4 per
    face, flat normals) and 12 triangles.

    Returns
    -------
    Mesh

    Examples
    --------
    >>> m = cube(size=2.0)
    >>> float(m.vertices.min()), float(m.vertices.max()), len(m.triangles)
    (-1.0, 1.0, 12)
    """
    verts: list[npt.NDArray[np.float64]] = []
    norms: list[npt.NDArray[np.float64]] = []
    tris: list[Any] = []
    h = size / 2
    # (normal, u, v) with u x v = normal (component cross product)
    faces = [
        ((1, 0, 0), (0, 1, 0), (0, 0, 1)),
        ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
        ((0, 1, 0), (0, 0, 1), (1, 0, 0)),
        ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
        ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
        ((0, 0, -1), (0, 1, 0), (1, 0, 0)),
    ]
    for face in faces:
        n, u, w = (np.asarray(a, dtype=float) for a in face)
        base = len(verts)
        for su, sw in ((-1, -1), (1, -1), (-1, 1), (1, 1)):  # p00, p10, p01, p11
            verts.append(h * (n + su * u + sw * w))
            norms.append(n)
        p00, p10, p01, p11 = range(base, base + 4)
        tris += [(p00, p10, p01), (p10, p11, p01)]  # cross = 4 u x w = +n
    return Mesh(np.array(verts), np.array(norms), np.array(tris, dtype=np.int32), "Cube")


def _revolve(
    radius: npt.NDArray[np.float64],
    height: npt.NDArray[np.float64],
    normal_rz: npt.NDArray[np.float64],
    segments: int,
    name: str,
) -> Mesh:
    """Surface of revolution about +Y: profile ring j at radius ``radius[j]``, height
    ``height[j]`` (top to bottom), with profile normals ``normal_rz[j] = (n_r, n_y)``.
    Ring vertex (j, i) is at angle ``φ = 2π i / segments`` (x = r cos φ, z = r sin φ);
    the seam is duplicated. Degenerate triangles at the poles (r = 0) are dropped."""
    phi = np.linspace(0.0, 2.0 * np.pi, segments + 1)
    c, s = np.cos(phi), np.sin(phi)
    r = radius[:, None]
    v = np.stack([r * c + 0 * c, height[:, None] + 0 * c, r * s + 0 * s], -1)
    n = np.stack(
        [normal_rz[:, :1] * c, normal_rz[:, 1:2] + 0 * c, normal_rz[:, :1] * s], -1
    ).reshape(-1, 3)
    tris = _grid_triangles(len(radius) - 1, segments)
    verts = v.reshape(-1, 3)
    a, b, cc = verts[tris[:, 0]], verts[tris[:, 1]], verts[tris[:, 2]]
    area = np.linalg.norm(np.cross(b - a, cc - a), axis=1)
    tris = tris[area > 1e-12]
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    return Mesh(verts, n, tris.astype(np.int32), name)


def sphere(segments: int = 24, rings: int = 16) -> Mesh:
    """Unity's Sphere: diameter 1 (radius 0.5), centred; a UV sphere with ``segments``
    longitudes and ``rings`` latitude bands (poles on ±Y).

    Returns
    -------
    Mesh

    Examples
    --------
    >>> m = sphere()
    >>> bool(np.allclose(np.linalg.norm(m.vertices, axis=1), 0.5))
    True
    """
    if segments < 3 or rings < 2:
        raise ValueError("sphere needs segments >= 3 and rings >= 2")
    theta = np.linspace(0.0, np.pi, rings + 1)  # polar angle from +Y
    nr, ny = np.sin(theta), np.cos(theta)
    nr[0] = nr[-1] = 0.0
    return _revolve(0.5 * nr, 0.5 * ny, np.stack([nr, ny], 1), segments, "Sphere")


def capsule(segments: int = 24, cap_rings: int = 8) -> Mesh:
    """Unity's Capsule: height 2 along Y, radius 0.5, centred on the origin: two
    hemispheres centred at y = ±0.5 joined by a cylinder.

    Returns
    -------
    Mesh

    Examples
    --------
    >>> m = capsule()
    >>> float(m.vertices[:, 1].min()), float(m.vertices[:, 1].max())
    (-1.0, 1.0)
    """
    if segments < 3 or cap_rings < 1:
        raise ValueError("capsule needs segments >= 3 and cap_rings >= 1")
    top = np.linspace(0.0, np.pi / 2, cap_rings + 1)
    bottom = np.linspace(np.pi / 2, np.pi, cap_rings + 1)
    theta = np.concatenate([top, bottom])
    centre = np.concatenate([np.full(cap_rings + 1, 0.5), np.full(cap_rings + 1, -0.5)])
    nr, ny = np.sin(theta), np.cos(theta)
    nr[0] = nr[-1] = 0.0
    ny[cap_rings] = ny[cap_rings + 1] = 0.0
    return _revolve(0.5 * nr, centre + 0.5 * ny, np.stack([nr, ny], 1), segments, "Capsule")


def mesh(kind: str) -> Mesh:
    """The default mesh of a primitive kind ("plane", "cube", "sphere", "capsule").

    Examples
    --------
    >>> mesh("Cube").name, mesh("sphere").name
    ('Cube', 'Sphere')
    """
    makers: dict[str, Callable[[], Mesh]] = {
        "plane": plane,
        "cube": cube,
        "sphere": sphere,
        "capsule": capsule,
    }
    try:
        return makers[kind.lower()]()
    except KeyError:
        raise ValueError(f"unknown primitive {kind!r}; expected one of {sorted(makers)}") from None
