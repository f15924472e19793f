"""Static figures with matplotlib (``armillary plot``), for docs and notebooks.

Needs the ``plot`` extra (``pip install 'armillary[plot]'``). Every number is the core's;
the figures are drawn in Unity's coordinates. Unity's frame is left-handed with +Y up,
matplotlib's 3D axes are right-handed with the third axis up: the 3D figures put Unity's
``(x, z, y)`` on matplotlib's ``(x, y, z)`` axes (labelled with Unity's names). Swapping y
and z is the one change of handedness needed, so the picture is the one Unity shows (x to
the right, y up, z into the page) and not its mirror image.

==================  ==========================================================
figure              what it shows
==================  ==========================================================
``handedness``      Unity's left-handed frame beside a right-handed one, and
                    the same rotation drawn in both
``slerp_vs_lerp``   angle from the start key vs t: Slerp is linear (constant
                    angular speed), Lerp (normalised) is not; and the speed
``path_frames``     a Catmull-Rom path with parallel-transport frames
``gimbal_lock``     the orientation lab's gimbal at Unity's lock, Euler(90, y, z)
==================  ==========================================================

Each figure has a function that builds it and returns the matplotlib ``Figure``
(``*_figure``) and one that writes it as a PNG file and returns the path. Files are
written at :data:`SAVE_DPI`, twice the figures' :data:`DPI`, so that they stay sharp on
high-density screens.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt

from armillary import conversions
from armillary._core import Quaternion, Vector3
from armillary.interpolation import CatmullRom, slerp

__all__ = [
    "DPI",
    "FIGURES",
    "SAVE_DPI",
    "GimbalRing",
    "draw_gimbal",
    "gimbal_lock",
    "gimbal_lock_figure",
    "handedness",
    "handedness_figure",
    "path_frames",
    "path_frames_figure",
    "slerp_vs_lerp",
    "slerp_vs_lerp_figure",
    "write_all",
]

#: Resolution of the figures on screen (dots per inch).
DPI = 100
#: Resolution of the PNG files: twice :data:`DPI`.
SAVE_DPI = 2 * DPI

#: Colours of Unity's x, y, z axes (red, green, blue), as in its gizmos and the viewer.
_AXIS_COLOURS = ("#dc3232", "#28aa3c", "#285ae6")


def _plt() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _xzy(p: Any) -> npt.NDArray[np.float64]:
    """Unity points (..., 3) as matplotlib 3D coordinates: Unity's (x, z, y)."""
    return np.asarray(p, dtype=float)[..., [0, 2, 1]]


def _label_3d_axes(ax: Any) -> None:
    ax.set_xlabel("x")
    ax.set_ylabel("z (into the page)")
    ax.set_zlabel("y (up)")


def slerp_vs_lerp_figure(a: Any = (0, 0, 0), b: Any = (0, 170, 0)) -> Any:
    """Angle from key ``a`` along Slerp and normalised Lerp to key ``b``, and its rate.

    Parameters
    ----------
    a, b : sequence of 3 float
        Unity Euler angles ``(x, y, z)`` in degrees of the two keys.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels: the angle from ``a`` against t, and the angular speed against t.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig = slerp_vs_lerp_figure(b=(0, 120, 0))
    >>> len(fig.axes) > 0
    True
    >>> plt.close(fig)
    """
    plt = _plt()
    qa, qb = Quaternion.euler(*a), Quaternion.euler(*b)
    t = np.linspace(0.0, 1.0, 201)
    ang_s = np.array([Quaternion.angle(qa, slerp(qa, qb, float(x))) for x in t])
    ang_l = np.array([Quaternion.angle(qa, Quaternion.lerp(qa, qb, float(x))) for x in t])
    tm = 0.5 * (t[1:] + t[:-1])
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(8, 3.6), dpi=DPI, layout="constrained")
    styles = {
        "Slerp": {"color": "tab:blue", "ls": "-"},
        "Lerp (normalised)": {"color": "tab:orange", "ls": "--"},
    }
    for (name, st), ang in zip(styles.items(), (ang_s, ang_l)):
        ax1.plot(t, ang, lw=2, label=name, **st)
        ax2.plot(tm, np.diff(ang) / np.diff(t), lw=2, **st)
    ax1.set(xlabel="t", ylabel="angle from key A (deg)", title="angle from A")
    ax2.set(xlabel="t", ylabel="angular speed (deg per unit t)", title="angular speed")
    for ax in (ax1, ax2):
        ax.set_xlim(0.0, 1.0)
        ax.grid(alpha=0.3)
    fig.suptitle(f"Unity keys A = Euler{tuple(a)}, B = Euler{tuple(b)}")
    fig.legend(loc="outside lower center", ncols=2, frameon=False)
    return fig


def slerp_vs_lerp(path: str | Path, a: Any = (0, 0, 0), b: Any = (0, 170, 0)) -> Path:
    """Write :func:`slerp_vs_lerp_figure` as a PNG file.

    Parameters
    ----------
    path : str or Path
        The PNG file to write (its directory is created).
    a, b : sequence of 3 float
        Unity Euler angles ``(x, y, z)`` in degrees of the two keys.

    Returns
    -------
    Path
        ``path``.

    Examples
    --------
    >>> import tempfile, os
    >>> path = slerp_vs_lerp(os.path.join(tempfile.mkdtemp(), "slerp.png"))
    >>> path.name, path.stat().st_size > 0
    ('slerp.png', True)
    """
    return _save(slerp_vs_lerp_figure(a, b), path)


def path_frames_figure(points: Any = None, frames: int = 13, frame_size: float = 0.75) -> Any:
    """The path lab's Catmull-Rom curve (centripetal) with parallel-transport frames.

    The 3D box has the data's proportions (one unit is as long on every axis).

    Parameters
    ----------
    points : array_like (n, 3), optional
        Control points in Unity coordinates; default the path lab's.
    frames : int, default 13
        How many frames to draw, evenly spaced in the curve parameter.
    frame_size : float, default 0.75
        Length of a frame's axes.

    Returns
    -------
    matplotlib.figure.Figure
        One 3D axes.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig = path_frames_figure(frames=5)
    >>> len(fig.axes) > 0
    True
    >>> plt.close(fig)
    """
    plt = _plt()
    from matplotlib.lines import Line2D

    from armillary.viewer.path_lab import CONTROL_POINTS

    pts = np.asarray(CONTROL_POINTS if points is None else points, dtype=float)
    curve = CatmullRom(pts, "centripetal")
    s = np.linspace(0.0, float(curve.segments), 400)
    p = _xzy(curve.point(s))
    cp = _xzy(pts)
    st = np.linspace(0.0, float(curve.segments), frames)
    origins = np.asarray(curve.point(st))
    tips: list[npt.NDArray[np.float64]] = []
    width, height = 9.0, 4.2
    fig = plt.figure(figsize=(width, height), dpi=DPI)
    # A 3D axes is always square: make it as wide as the figure (taller than the figure,
    # centred a little above the legend) so that the flat box of the path fills the width.
    side = width / height
    ax = fig.add_axes((0.0, 0.53 - side / 2, 1.0, side), projection="3d")
    ax.plot(p[:, 0], p[:, 1], p[:, 2], color="k", lw=2, zorder=1)
    for o, q in zip(origins, curve.transport_frames(st)):
        m = conversions.quat_to_matrix(q)
        for k in range(3):
            seg = _xzy(np.array([o, o + frame_size * m[:, k]]))
            tips.append(seg[1])
            ax.plot(seg[:, 0], seg[:, 1], seg[:, 2], color=_AXIS_COLOURS[k], lw=2.2)
    ax.scatter(cp[:, 0], cp[:, 1], cp[:, 2], color="gold", edgecolor="k", s=60, depthshade=False)
    # Labels above each control point, lifted clear of the frames drawn there.
    lift = 0.35 + frame_size
    for i, c in enumerate(cp):
        ax.text(
            c[0],
            c[1],
            c[2] + lift,
            f"P{i}",
            ha="center",
            va="bottom",
            fontsize=11,
            fontweight="bold",
            bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "0.6", "alpha": 0.85},
        )
        ax.plot([c[0], c[0]], [c[1], c[1]], [c[2], c[2] + lift], color="0.5", lw=0.8, ls=":")
    everything = np.vstack([p, cp, np.array(tips), cp + [0.0, 0.0, lift + 0.3]])
    lo, hi = everything.min(axis=0), everything.max(axis=0)
    pad = 0.05 * float(np.max(hi - lo))
    lo, hi = lo - pad, hi + pad
    ax.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), zlim=(lo[2], hi[2]))
    ax.set_box_aspect(tuple(hi - lo), zoom=0.7)
    ax.view_init(elev=22, azim=-72)
    _label_3d_axes(ax)
    ax.xaxis.set_major_locator(plt.MultipleLocator(2.0))
    for axis in (ax.yaxis, ax.zaxis):
        axis.set_major_locator(plt.MultipleLocator(1.0))
    ax.tick_params(labelsize=8, pad=0)
    ax.xaxis.labelpad = 8
    fig.suptitle(
        f"Centripetal Catmull-Rom path through P0…P{len(pts) - 1} (length {curve.length:.3f}) "
        "with parallel-transport frames",
        fontsize=11,
    )
    handles = [
        Line2D([], [], color=_AXIS_COLOURS[0], lw=2.2, label="frame x (right)"),
        Line2D([], [], color=_AXIS_COLOURS[1], lw=2.2, label="frame y (up, transported)"),
        Line2D([], [], color=_AXIS_COLOURS[2], lw=2.2, label="frame z (forward = tangent)"),
        Line2D([], [], color="k", lw=2, label="path"),
        Line2D([], [], color="gold", marker="o", mec="k", ls="", ms=8, label="control point"),
    ]
    fig.legend(
        handles=handles,
        loc="lower center",
        ncols=5,
        fontsize=9,
        frameon=False,
        bbox_to_anchor=(0.5, 0.0),
    )
    return fig


def path_frames(path: str | Path, points: Any = None) -> Path:
    """Write :func:`path_frames_figure` as a PNG file.

    Parameters
    ----------
    path : str or Path
        The PNG file to write (its directory is created).
    points : array_like (n, 3), optional
        Control points in Unity coordinates; default the path lab's.

    Returns
    -------
    Path
        ``path``.

    Examples
    --------
    >>> import tempfile, os
    >>> path = path_frames(os.path.join(tempfile.mkdtemp(), "frames.png"))
    >>> path.name, path.stat().st_size > 0
    ('frames.png', True)
    """
    return _save(path_frames_figure(points), path)


#: Line styles of the gimbal's rings, outer first: two rings about the same axis (a
#: proper Euler sequence) or lying in one plane (at lock) still look different.
_RING_STYLES = ("-", (0, (1.2, 1.2)), (0, (5, 2)))
_RING_NAMES = ("outer", "middle", "inner")


class GimbalRing(NamedTuple):
    """One ring drawn by :func:`draw_gimbal`, outer ring first.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> rings = draw_gimbal(plt.figure().add_subplot(projection="3d"), "ZXY", (30, 90, 20))
    >>> [(r.axis, r.angle) for r in rings]
    [(2, 30.0), (0, 90.0), (1, 20.0)]
    >>> plt.close("all")
    """

    axis: int
    """The coordinate axis (0, 1, 2 for x, y, z) the ring turns about."""
    angle: float
    """Its angle in degrees."""
    style: dict[str, Any]
    """The matplotlib line style it was drawn with (colour, line style, width)."""
    matrix: npt.NDArray[np.float64]
    """(3, 3), the rotation carrying the ring: the product of its own and the outer rings'."""


def _three_positive(values: Sequence[float], name: str) -> tuple[float, float, float]:
    """``values`` as three finite positive floats, or a ValueError naming ``name``."""
    try:
        a = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be 3 numbers, got {values!r}") from None
    if a.shape != (3,):
        raise ValueError(f"{name} must be 3 numbers (outer ring first), got shape {a.shape}")
    if not (np.isfinite(a).all() and (a > 0).all()):
        raise ValueError(f"{name} must be finite and positive, got {a.tolist()}")
    return (float(a[0]), float(a[1]), float(a[2]))


def draw_gimbal(
    ax: Any,
    seq: str,
    angles: Sequence[float],
    *,
    radii: Sequence[float] = (1.0, 0.82, 0.64),
    lw: float = 2.0,
    forward: float | None = 1.0,
    ring_axes: Sequence[float] | None = None,
) -> list[GimbalRing]:
    """Draw the three nested rings of an Euler sequence on a matplotlib 3D axes.

    The outer ring turns about the sequence's first (intrinsic) axis, the middle one,
    carried by it, about the second, the inner one, carried by both, about the third.
    Ring ``i`` is drawn rotated by ``R₁ ⋯ Rᵢ`` (a ring is unchanged by its own turn), in
    Unity's coordinates on matplotlib's axes (module docstring).

    Parameters
    ----------
    ax : matplotlib 3D axes
    seq : str
        ``"unity"`` (``Quaternion.Euler(x, y, z)``: intrinsic YXZ of (y, x, z)), an
        intrinsic sequence (``"XYZ"``) or an extrinsic one (``"xyz"``, drawn as the
        intrinsic sequence of reversed letters and angles).
    angles : sequence of 3 float
        Degrees, in the order of ``seq`` (Unity's (x, y, z) for ``"unity"``).
    radii : sequence of 3 float, default (1.0, 0.82, 0.64)
        Ring radii, outer first.
    lw : float, default 2.0
        Line width of the rings.
    forward : float or None, default 1.0
        Length of a black arrow along the object's forward axis (+z), or None for none.
    ring_axes : sequence of 3 float or None
        Lengths of an arrow along each ring's own axis (in its colour), or None for none.

    Returns
    -------
    list of GimbalRing
        The three rings, outer first.

    Raises
    ------
    ValueError
        If ``radii`` or ``ring_axes`` is not three finite positive numbers, or ``seq`` is
        not a sequence (its message).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> ax = plt.figure().add_subplot(projection="3d")
    >>> rings = draw_gimbal(ax, "ZXY", (30, 90, 20))
    >>> len(rings), rings[0].matrix.shape
    (3, (3, 3))
    >>> plt.close("all")
    """
    from armillary.viewer.orientation_lab import gimbal_axes

    radii = _three_positive(radii, "radii")
    if ring_axes is not None:
        ring_axes = _three_positive(ring_axes, "ring_axes")
    rot = Quaternion.identity
    rings = []
    for i, (axis, angle) in enumerate(gimbal_axes(seq, tuple(angles))):  # type: ignore[arg-type]
        rot = rot * conversions.axis_angle_to_quat(np.eye(3)[axis], angle, degrees=True)
        m = np.asarray(conversions.quat_to_matrix(rot), dtype=float)
        t = np.linspace(0.0, 2.0 * np.pi, 97)
        u, w = np.eye(3)[(axis + 1) % 3], np.eye(3)[(axis + 2) % 3]
        circle = radii[i] * (np.outer(np.cos(t), u) + np.outer(np.sin(t), w))
        ring = _xzy(circle @ m.T)
        style: dict[str, Any] = {"color": _AXIS_COLOURS[axis], "ls": _RING_STYLES[i], "lw": lw}
        ax.plot(ring[:, 0], ring[:, 1], ring[:, 2], **style)
        if ring_axes is not None:
            tip = _xzy(m[:, axis] * ring_axes[i])
            ax.quiver(0, 0, 0, *tip, color=style["color"], lw=lw, arrow_length_ratio=0.1)
        rings.append(GimbalRing(axis, angle, style, m))
    if forward is not None:
        fwd = _xzy(np.asarray(rot * Vector3.forward, dtype=float) * forward)
        ax.quiver(0, 0, 0, *fwd, color="k", lw=lw + 0.5, arrow_length_ratio=0.2)
    return rings


def gimbal_lock_figure(angles: Sequence[float] = (90.0, 30.0, 20.0)) -> Any:
    """The gimbal of Unity's ``Quaternion.Euler(x, y, z)``, locked when x = ±90.

    Unity's Euler angles are intrinsic Y, X, Z: the outer ring turns about y, the middle
    about x, the inner about z. At x = ±90 the inner ring lies in the outer ring's plane,
    so y and z turn the object about the same (vertical) axis and one degree of freedom is
    lost.

    Parameters
    ----------
    angles : sequence of 3 float, default (90, 30, 20)
        Unity Euler angles ``(x, y, z)`` in degrees.

    Returns
    -------
    matplotlib.figure.Figure
        One 3D axes and a legend beside it naming every ring.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig = gimbal_lock_figure(angles=(90, 30, 20))
    >>> len(fig.axes) > 0
    True
    >>> plt.close(fig)
    """
    plt = _plt()
    from matplotlib.lines import Line2D

    x, y, z = (float(a) for a in angles)
    g = conversions.gimbal_lock(Quaternion.euler(x, y, z), "YXZ")
    fig = plt.figure(figsize=(8.2, 5.0), dpi=DPI)
    ax = fig.add_axes((0.0, 0.05, 0.54, 0.81), projection="3d")
    handles = []
    rings = draw_gimbal(ax, "unity", (x, y, z), radii=(2.0, 1.72, 1.44), lw=3, forward=1.0)
    for i, r in enumerate(rings):
        note = f", locked with ring {3 - i}" if g.locked and i != 1 else ""
        label = f"ring {i + 1}, {_RING_NAMES[i]}: {'xyz'[r.axis]} = {r.angle:g}°{note}"
        handles.append(Line2D([], [], label=label, **r.style))
    handles.append(Line2D([], [], color="k", lw=3.5, label="object forward (+z)"))
    ax.set(xlim=(-2, 2), ylim=(-2, 2), zlim=(-2, 2))
    ax.set_box_aspect((1, 1, 1), zoom=1.0)
    _label_3d_axes(ax)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_ticks([-1, 0, 1])
    ax.tick_params(labelsize=9, pad=1)
    ax.view_init(elev=20, azim=-60)
    head = f"Unity Quaternion.Euler({x:g}, {y:g}, {z:g})"
    if g.locked:
        title = (
            f"{head}: gimbal LOCKED\n"
            f"x = {x:g}° locks y and z: rings 1 (y) and 3 (z) turn about one axis"
        )
    else:
        title = f"{head}: gimbal free\nx is {g.margin_degrees:.1f}° from the lock at ±90°"
    fig.suptitle(title, fontsize=11)
    fig.legend(
        handles=handles,
        loc="center left",
        bbox_to_anchor=(0.585, 0.45),
        fontsize=9,
        title="rings (outer to inner)",
        title_fontsize=9,
    )
    return fig


def gimbal_lock(path: str | Path, angles: Sequence[float] = (90.0, 30.0, 20.0)) -> Path:
    """Write :func:`gimbal_lock_figure` as a PNG file.

    Parameters
    ----------
    path : str or Path
        The PNG file to write (its directory is created).
    angles : sequence of 3 float, default (90, 30, 20)
        Unity Euler angles ``(x, y, z)`` in degrees.

    Returns
    -------
    Path
        ``path``.

    Examples
    --------
    >>> import tempfile, os
    >>> path = gimbal_lock(os.path.join(tempfile.mkdtemp(), "gimbal.png"))
    >>> path.name, path.stat().st_size > 0
    ('gimbal.png', True)
    """
    return _save(gimbal_lock_figure(angles), path)


def handedness_figure() -> Any:
    """Unity's left-handed frame beside a right-handed one, and one rotation in both.

    Left: Unity, +X right, +Y up, +Z forward (into the page). Right: a right-handed frame
    with +Y up (glTF, OpenGL, three.js as a viewer facing a model's front sees them), +Z
    toward the viewer. The black arc is +X turned by ``Quaternion.euler(0, a, 0)`` for
    ``a`` from 0 to 90: the same numbers, ``(1, 0, 0) → (0, 0, −1)``, in both; clockwise
    seen from +Y in Unity's frame, counter-clockwise in the other (docs/conventions.md,
    "Frame and handedness"). Unity's ``(x, y, z)`` is drawn on matplotlib's ``(x, z, y)``
    (module docstring), the right-handed frame's on ``(x, −z, y)``.

    Returns
    -------
    matplotlib.figure.Figure
        Two 3D axes.

    Examples
    --------
    >>> fig = handedness_figure()
    >>> [ax.get_title().splitlines()[0] for ax in fig.axes]
    ['Unity: left-handed, +Z forward', 'right-handed (glTF, OpenGL): +Z toward you']
    """
    plt = _plt()

    def unity(p: Any) -> npt.NDArray[np.float64]:
        return _xzy(p)

    def right_handed(p: Any) -> npt.NDArray[np.float64]:
        a = np.asarray(p, dtype=float)
        return np.stack([a[..., 0], -a[..., 2], a[..., 1]], axis=-1)

    arc = np.array(
        [np.asarray(Quaternion.euler(0, a, 0) * Vector3.right) for a in np.linspace(0, 90, 46)]
    )
    fig = plt.figure(figsize=(9.0, 4.6), dpi=DPI, layout="constrained")
    panels = (
        ("Unity: left-handed, +Z forward", unity, "clockwise seen from +Y"),
        ("right-handed (glTF, OpenGL): +Z toward you", right_handed, "counter-clockwise"),
    )
    for i, (title, draw, sense) in enumerate(panels):
        ax = fig.add_subplot(1, 2, i + 1, projection="3d")
        for k, name in enumerate("XYZ"):
            tip = draw(np.eye(3)[k] * 1.2)
            ax.quiver(0, 0, 0, *tip, color=_AXIS_COLOURS[k], lw=2.5, arrow_length_ratio=0.12)
            ax.text(*(tip * 1.12), f"+{name}", color=_AXIS_COLOURS[k], fontsize=12,
                    fontweight="bold")  # fmt: skip
        a = draw(arc * 0.8)
        ax.plot(a[:, 0], a[:, 1], a[:, 2], color="k", lw=2)
        ax.quiver(*a[-2], *(a[-1] - a[-2]) * 4, color="k", lw=2, arrow_length_ratio=1.0)
        ax.set(xlim=(-1.2, 1.2), ylim=(-1.2, 1.2), zlim=(-1.2, 1.2))
        ax.set(xticks=[], yticks=[], zticks=[])
        ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=22, azim=-60)
        ax.set_title(f"{title}\nEuler(0, 90, 0): x → (0, 0, −1), {sense}", fontsize=10)
    return fig


def handedness(path: str | Path) -> Path:
    """Write :func:`handedness_figure` as a PNG file.

    Parameters
    ----------
    path : str or Path
        The PNG file to write (its directory is created).

    Returns
    -------
    Path
        ``path``.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> handedness(pathlib.Path(tempfile.mkdtemp()) / "h.png").name
    'h.png'
    """
    return _save(handedness_figure(), path)


def _save(fig: Any, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=SAVE_DPI)
    import matplotlib.pyplot as plt

    plt.close(fig)
    return path


#: Figure name -> function(path).
FIGURES: dict[str, Callable[[str | Path], Path]] = {
    "handedness": handedness,
    "slerp_vs_lerp": slerp_vs_lerp,
    "path_frames": path_frames,
    "gimbal_lock": gimbal_lock,
}


def write_all(out: str | Path, names: Sequence[str] | None = None) -> list[Path]:
    """Write the figures (all, or ``names``) as ``<out>/<name>.png``.

    Parameters
    ----------
    out : str or Path
        Directory for the files (created if missing).
    names : sequence of str, optional
        A subset of :data:`FIGURES`; default all.

    Returns
    -------
    list of Path
        The files written.

    Examples
    --------
    >>> import tempfile
    >>> [p.name for p in write_all(tempfile.mkdtemp(), names=["slerp_vs_lerp"])]
    ['slerp_vs_lerp.png']
    """
    names = list(FIGURES) if names is None else list(names)
    unknown = [n for n in names if n not in FIGURES]
    if unknown:
        raise ValueError(f"unknown figure {unknown[0]!r}; expected one of {list(FIGURES)}")
    return [FIGURES[n](Path(out) / f"{n}.png") for n in names]
