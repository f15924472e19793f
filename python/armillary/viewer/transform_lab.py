"""The Transformations lab: homogeneous coordinates and the 4x4 matrices of the lecture.

A point p (w = 1) and a direction d (w = 0) go through one matrix ``M``, the product of a
translation T, a rotation R (Unity's ``Quaternion.Euler``: ``R = Ry · Rx · Rz``), a scale S
(negative factors reflect) and a shear H (:meth:`armillary.Matrix4x4.shear`), in one of the
six orders of T, R and S (:data:`ORDERS`; column vectors, so the rightmost factor acts
first; the shear always acts just before the scale, ``S`` standing for ``S · H`` as in
:meth:`armillary.Matrix4x4.compose`). The point's image moves with the translation; the
direction's image ignores it (``multiply_vector``). An asymmetric object is drawn with
``M`` applied to its vertices by the core, so shear and reflection show (a reflected
object's triangle winding is reversed once more so its front faces still face outwards),
next to a wireframe of the untransformed object and Unity's axes.

Readouts: the homogeneous 4-vectors, ``multiply_point``, ``multiply_point3x4``,
``multiply_vector``, ``M * (x, y, z, w)``, ``det(M)`` and whether the handedness flips,
``M⁻¹ · M = I`` (or "singular: no inverse"), and the 4x4 tables of T, R, S, H, M and
``M⁻¹``. Every number comes from the core (:class:`armillary.Matrix4x4`). Presets set up
the lecture's slides: the TRS example (5, 0, 0) → (1.707, 2, −3.707), a reflection, the
shear ``H_xy(θ)`` and "RT vs TR".
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from armillary import batch
from armillary._core import Matrix4x4, Quaternion, Vector4
from armillary.cli_convert import fmt, fmt_matrix, fmt_vec
from armillary.primitives import Mesh
from armillary.viewer import _widgets, frames

__all__ = ["OBJECT_COLOUR", "ORDERS", "PRESETS", "RANGES", "TransformLab"]

#: The six orders of T, R and S; ``"T·R·S"`` is ``M = T · R · S`` (S acts first).
ORDERS = ("T·R·S", "T·S·R", "R·T·S", "R·S·T", "S·T·R", "S·R·T")

#: Allowed range of each control (typed values are clamped to it).
RANGES = {
    "translation": (-10.0, 10.0),
    "rotation": (-180.0, 180.0),
    "scale": (-5.0, 5.0),
    "shear": (-5.0, 5.0),
    "point": (-10.0, 10.0),
    "direction": (-10.0, 10.0),
}

_SHEAR_THETA = 45.0
_V3 = tuple[float, float, float]

#: The presets: every state value of the lab, by name.
PRESETS: dict[str, dict[str, Any]] = {
    "Identity": {
        "translation": (0.0, 0.0, 0.0),
        "rotation": (0.0, 0.0, 0.0),
        "scale": (1.0, 1.0, 1.0),
        "shear": (0.0, 0.0, 0.0),
        "order": "T·R·S",
        "point": (2.0, 1.0, 0.0),
        "direction": (1.0, 1.5, 0.0),
    },
    "Lecture TRS example": {
        "translation": (1.0, 2.0, -3.0),
        "rotation": (0.0, 45.0, 0.0),
        "scale": (0.2, 0.2, 0.2),
        "shear": (0.0, 0.0, 0.0),
        "order": "T·R·S",
        "point": (5.0, 0.0, 0.0),
        "direction": (5.0, 0.0, 0.0),
    },
    "Reflection about yz (Scale(−1, 1, 1))": {
        "translation": (0.0, 0.0, 0.0),
        "rotation": (0.0, 0.0, 0.0),
        "scale": (-1.0, 1.0, 1.0),
        "shear": (0.0, 0.0, 0.0),
        "order": "T·R·S",
        "point": (1.5, 1.0, 0.5),
        "direction": (1.0, 0.0, 1.0),
    },
    "Shear H_xy(θ)": {
        "translation": (0.0, 0.0, 0.0),
        "rotation": (0.0, 0.0, 0.0),
        "scale": (1.0, 1.0, 1.0),
        # x' = x + y cot(theta): the factor is the core's H_xy(theta) entry at row 0, column 1
        "shear": (float(Matrix4x4.shear_xy(_SHEAR_THETA)[0, 1]), 0.0, 0.0),
        "order": "T·R·S",
        "point": (1.0, 2.0, 0.0),
        "direction": (0.0, 2.0, 0.0),
    },
    "RT vs TR": {
        "translation": (1.5, 0.0, 0.0),
        "rotation": (0.0, 0.0, 45.0),
        "scale": (1.0, 1.0, 1.0),
        "shear": (0.0, 0.0, 0.0),
        "order": "R·T·S",
        "point": (0.0, 0.0, 0.0),
        "direction": (1.0, 0.0, 0.0),
    },
}

_PRESET_NOTES = {
    "Identity": "Every factor is the identity: M = I.",
    "Lecture TRS example": (
        "The lecture's TRS example: scale by 1/5, rotate 45° about y, translate by "
        "(1, 2, −3): p = (5, 0, 0) → (1.707, 2, −3.707)."
    ),
    "Reflection about yz (Scale(−1, 1, 1))": (
        "Scale(−1, 1, 1) reflects about the yz plane (det −1: the handedness flips). The "
        "slide's Scale(−1, 0, 0) has det 0 and flattens the object (try it)."
    ),
    "Shear H_xy(θ)": (
        f"H_xy({_SHEAR_THETA:g}°): x' = x + y·cot θ, so the xy factor is "
        f"cot {_SHEAR_THETA:g}° = {fmt(PRESETS['Shear H_xy(θ)']['shear'][0], 4)}."
    ),
    "RT vs TR": (
        "Rz(45) and T(1.5, 0, 0) in the order R·T (translate first, then rotate about the "
        "origin): switch the order to T·R·S to see the other result."
    ),
}

_COLOURS = {
    "object": (230, 200, 70),
    "ghost": (150, 150, 150),
    "point": (240, 130, 20),
    "image_point": (200, 40, 150),
    "direction": (20, 160, 170),
    "image_direction": (110, 60, 210),
    "link": (120, 120, 120),
}
#: The transformed object's colour (the browser tests find it on screen by this).
OBJECT_COLOUR = _COLOURS["object"]


def _order_text(order: str) -> str:
    """``"M = T·R·S: S first, then R, then T"`` for an order of :data:`ORDERS`."""
    a, b, c = order.split("·")
    return f"M = {order}: {c} first, then {b}, then {a}"


def _triple(value: Any, name: str) -> _V3:
    try:
        vals = tuple(float(c) for c in value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be three numbers, got {value!r}") from None
    if len(vals) != 3:
        raise ValueError(f"{name} must be three numbers, got {len(vals)}")
    if not all(np.isfinite(vals)):
        raise ValueError(f"{name} must be finite, got {vals}")
    lo, hi = RANGES[name]
    return tuple(min(max(x, lo), hi) for x in vals)  # type: ignore[return-value]


class TransformLab:
    """A point, a direction and an object under ``M``, the product of T, R, S and H.

    Parameters
    ----------
    target : viser.ClientHandle or viser.ViserServer
        Where the lab lives; only its ``scene``, ``gui`` and ``atomic()`` are used.
    root : str
        Scene-tree name of the lab's root node.

    Attributes
    ----------
    translation, rotation, scale, shear : tuple of 3 floats
        The factors: T's offset, the Unity Euler angles (x, y, z) in degrees, S's diagonal,
        H's factors ``(xy, xz, yz)`` (``x' = x + xy·y + xz·z``, ``y' = y + yz·z``).
    order : str
        One of :data:`ORDERS`.
    point, direction : tuple of 3 floats
        p (w = 1) and d (w = 0), Unity coordinates.
    object_vertices : ndarray, shape (n, 3)
        The object's vertices with ``M`` applied, Unity coordinates.
    drawn_vertices : ndarray, shape (n, 3), float32
        The same in viewer coordinates, as sent to the viewer.
    drawn_faces : ndarray, shape (m, 3), uint32
        The triangles sent with them (winding reversed once more when ``det(M) < 0``).
    readouts : dict of str to handle
        The read-only text fields, by label.

    Examples
    --------
    >>> import viser
    >>> from armillary.viewer.transform_lab import TransformLab
    >>> server = viser.ViserServer(port=8080)      # doctest: +SKIP
    >>> lab = TransformLab(server)   # shown in every tab   # doctest: +SKIP
    >>> lab.preset("Lecture TRS example")          # doctest: +SKIP
    >>> lab.matrices()["M"].multiply_point((1, 0, 0))   # doctest: +SKIP
    Vector3(...)
    """

    title = "Transformations"
    #: What the default view must show (Unity): the origin's object and axes, the
    #: presets' points and images (the lecture's (5, 0, 0) and (1.707, 2, -3.707)).
    view_points = _widgets.box_corners((-1.5, -0.5, -4.2), (5.6, 2.6, 1.6))
    #: From the content towards the camera (Unity).
    view_direction = (-0.45, 0.55, -1.0)

    def __init__(self, target: Any, root: str = "/transform") -> None:
        self.target = target
        self.root = root
        self.lock = threading.RLock()
        self._syncing = False
        start = PRESETS["Identity"]
        self.translation: _V3 = start["translation"]
        self.rotation: _V3 = start["rotation"]
        self.scale: _V3 = start["scale"]
        self.shear: _V3 = start["shear"]
        self.order: str = start["order"]
        self.point: _V3 = start["point"]
        self.direction: _V3 = start["direction"]
        self.mesh: Mesh = _widgets.pointer(1.2)
        self.object_vertices: npt.NDArray[np.float64] = self.mesh.vertices.copy()
        self.drawn_vertices: npt.NDArray[np.float32] = np.zeros((0, 3), np.float32)
        self.drawn_faces: npt.NDArray[np.uint32] = np.zeros((0, 3), np.uint32)
        sc = target.scene
        self.node = sc.add_frame(root, show_axes=False)
        _widgets.add_unity_axes(sc, f"{root}/axes", length=2.0, thickness=0.03)
        for i, tip in enumerate(frames.points(np.eye(3) * 2.25)):
            sc.add_label(f"{root}/axis_label_{i}", "+" + "XYZ"[i], position=tuple(tip))
        _widgets.add_object(sc, f"{root}/ghost", self.mesh, _COLOURS["ghost"], wireframe=True)
        self.object: Any = None
        self.object_axes: Any = None
        self.arrows: dict[str, Any] = {"d": None, "Md": None}
        self.link: Any = None
        self.p_ball = sc.add_icosphere(f"{root}/p", radius=0.09, color=_COLOURS["point"])
        self.mp_ball = sc.add_icosphere(f"{root}/Mp", radius=0.09, color=_COLOURS["image_point"])
        self.labels = {
            k: sc.add_label(f"{root}/label_{k}", text)
            for k, text in (("p", "p"), ("Mp", "M·p"), ("d", "d"), ("Md", "M·d"))
        }
        self._build_gui()
        self.update()

    # ------------------------------------------------------------------ GUI
    def _build_gui(self) -> None:
        gui = self.target.gui
        self.folder = gui.add_folder("Transformations lab")
        self.readouts: dict[str, Any] = {}

        def readout(label: str) -> Any:
            self.readouts[label] = _widgets.add_readout(gui, label)
            return self.readouts[label]

        lo_t, hi_t = RANGES["translation"]
        lo_s, hi_s = RANGES["scale"]
        lo_h, hi_h = RANGES["shear"]
        lo_p, hi_p = RANGES["point"]
        with self.folder:
            gui.add_markdown(
                "A **point** p has w = 1, a **direction** d has w = 0: M·p moves with the "
                "translation, M·d does not. M is the product of T, R, S and the shear H; "
                "the yellow object is drawn with M applied to its vertices, the grey "
                "wireframe is the object before M. Unity's frame: left-handed, +Y up, "
                "column vectors (the rightmost factor acts first)."
            )
            self.g_preset = gui.add_dropdown("Preset", list(PRESETS), initial_value="Identity")
            self.g_apply = gui.add_button("Apply preset")
            self.g_note = gui.add_markdown(_PRESET_NOTES["Identity"])
            self.g_order = gui.add_dropdown("Order", list(ORDERS), initial_value=self.order)
            self.g_order_text = gui.add_markdown("")
            self.g_t = gui.add_vector3(
                "Translation", self.translation, min=(lo_t,) * 3, max=(hi_t,) * 3, step=0.1
            )
            lo_r, hi_r = RANGES["rotation"]
            self.g_rot = [
                gui.add_slider(f"Rotation {c} (deg)", min=lo_r, max=hi_r, step=1.0, initial_value=a)
                for c, a in zip("xyz", self.rotation)
            ]
            gui.add_markdown(
                "R = Matrix4x4.rotate(Quaternion.Euler(x, y, z)): Unity applies **z first, "
                "then x, then y** (about the world axes), R = Ry·Rx·Rz. A positive angle "
                "turns **clockwise** seen from the + end of its axis looking toward the "
                "origin (left-handed frame)."
            )
            self.g_s = gui.add_vector3(
                "Scale", self.scale, min=(lo_s,) * 3, max=(hi_s,) * 3, step=0.05
            )
            self.g_h = gui.add_vector3(
                "Shear (xy, xz, yz)", self.shear, min=(lo_h,) * 3, max=(hi_h,) * 3, step=0.05
            )
            gui.add_markdown(
                "A negative scale reflects (det < 0: the handedness flips); a zero scale "
                "flattens (det = 0: no inverse). Shear H = Matrix4x4.shear(xy, xz, yz): "
                "x' = x + xy·y + xz·z, y' = y + yz·z; it acts just before S."
            )
            self.g_p = gui.add_vector3(
                "Point p", self.point, min=(lo_p,) * 3, max=(hi_p,) * 3, step=0.1
            )
            self.g_d = gui.add_vector3(
                "Direction d", self.direction, min=(lo_p,) * 3, max=(hi_p,) * 3, step=0.1
            )
            self.g_point_h = readout("Point (w = 1)")
            self.g_dir_h = readout("Direction (w = 0)")
            self.g_mp4 = readout("M * p (w = 1)")
            self.g_mp = readout("multiply_point(p)")
            self.g_mp34 = readout("multiply_point3x4(p)")
            self.g_md4 = readout("M * d (w = 0)")
            self.g_mv = readout("multiply_vector(d)")
            self.g_det = readout("det(M)")
            self.g_hand = readout("Handedness")
            self.g_inv = readout("M⁻¹·M = I")
            self.g_matrices = gui.add_markdown("")

        for h in (self.g_t, *self.g_rot, self.g_s, self.g_h, self.g_p, self.g_d, self.g_order):
            h.on_update(self._on_gui)

        @self.g_preset.on_update
        def _(_e: Any) -> None:
            self._on_preset()

        @self.g_apply.on_click
        def _(_e: Any) -> None:
            self._on_preset(force=True)

    def _on_gui(self, _event: Any = None) -> None:
        with self.lock:
            if not self._syncing:  # not an echo of the lab setting its own controls
                self.update_from_gui()

    def _on_preset(self, force: bool = False) -> None:
        with self.lock:
            if self._syncing and not force:
                return
            name = str(self.g_preset.value)
            if name in PRESETS:
                self.preset(name)

    def update_from_gui(self) -> None:
        """Read every control (made safe: clamped, non-numbers reverted) and redraw."""
        with self.lock:
            self._syncing = True
            try:
                self.translation = self._read3(self.g_t, "translation", self.translation)
                self.rotation = tuple(  # type: ignore[assignment]
                    _widgets.number(g, a, *RANGES["rotation"])
                    for g, a in zip(self.g_rot, self.rotation)
                )
                self.scale = self._read3(self.g_s, "scale", self.scale)
                self.shear = self._read3(self.g_h, "shear", self.shear)
                self.point = self._read3(self.g_p, "point", self.point)
                self.direction = self._read3(self.g_d, "direction", self.direction)
                order = str(self.g_order.value)
                if order in ORDERS:
                    self.order = order
                else:
                    self.g_order.value = self.order
            finally:
                self._syncing = False
            self.update()

    @staticmethod
    def _read3(handle: Any, name: str, fallback: _V3) -> _V3:
        return _widgets.vector(handle, fallback, *RANGES[name])  # type: ignore[return-value]

    def _sync_gui(self) -> None:
        """Show the state in the controls (without their callbacks recomputing)."""
        with self.lock:
            self._syncing = True
            try:
                self.g_t.value = self.translation
                for g, a in zip(self.g_rot, self.rotation):
                    g.value = a
                self.g_s.value = self.scale
                self.g_h.value = self.shear
                self.g_p.value = self.point
                self.g_d.value = self.direction
                self.g_order.value = self.order
            finally:
                self._syncing = False

    # ------------------------------------------------------------------ state
    def set_factors(
        self,
        translation: Sequence[float] | None = None,
        rotation: Sequence[float] | None = None,
        scale: Sequence[float] | None = None,
        shear: Sequence[float] | None = None,
        order: str | None = None,
        point: Sequence[float] | None = None,
        direction: Sequence[float] | None = None,
    ) -> None:
        """Set any of the factors (and p, d); ``None`` keeps a value.

        Parameters
        ----------
        translation : sequence of 3 floats, optional
            T = ``Matrix4x4.translate(translation)``.
        rotation : sequence of 3 floats, optional
            Unity Euler angles (x, y, z) in degrees: R = ``Matrix4x4.rotate(Euler(x, y, z))``.
        scale : sequence of 3 floats, optional
            S = ``Matrix4x4.scale(scale)``; negative factors reflect, zero is singular.
        shear : sequence of 3 floats, optional
            ``(xy, xz, yz)``: H = ``Matrix4x4.shear(xy=xy, xz=xz, yz=yz)``.
        order : str, optional
            One of :data:`ORDERS`.
        point, direction : sequence of 3 floats, optional
            p (w = 1) and d (w = 0).

        Values are clamped to :data:`RANGES` (the controls' ranges).

        Raises
        ------
        ValueError
            A value that is not three finite numbers, or an unknown order.
        """
        if order is not None and order not in ORDERS:
            raise ValueError(f"unknown order {order!r}; expected one of {ORDERS}")
        new = {
            name: _triple(v, name)
            for name, v in (
                ("translation", translation),
                ("rotation", rotation),
                ("scale", scale),
                ("shear", shear),
                ("point", point),
                ("direction", direction),
            )
            if v is not None
        }
        with self.lock:
            for name, v in new.items():
                setattr(self, name, v)
            if order is not None:
                self.order = order
            self._sync_gui()
            self.update()

    def set_order(self, order: str) -> None:
        """Choose the order of T, R and S (one of :data:`ORDERS`)."""
        self.set_factors(order=order)

    def set_point(self, point: Sequence[float]) -> None:
        """Move the point p (Unity coordinates)."""
        self.set_factors(point=point)

    def set_direction(self, direction: Sequence[float]) -> None:
        """Set the direction d (Unity coordinates)."""
        self.set_factors(direction=direction)

    def preset(self, name: str) -> None:
        """Load one of :data:`PRESETS` (factors, order, p and d)."""
        if name not in PRESETS:
            raise ValueError(f"unknown preset {name!r}; expected one of {tuple(PRESETS)}")
        with self.lock:
            self._syncing = True
            try:
                self.g_preset.value = name
            finally:
                self._syncing = False
            self.g_note.content = _PRESET_NOTES[name]
            self.set_factors(**PRESETS[name])

    # ------------------------------------------------------------------ math (the core's)
    def matrices(self) -> dict[str, Matrix4x4 | None]:
        """The factors, their product and its inverse, all from the core.

        Returns
        -------
        dict of str to Matrix4x4 or None
            ``"T"``, ``"R"`` (``= Ry·Rx·Rz``), ``"S"``, ``"H"``, ``"SH"`` (``S · H``),
            ``"M"`` (the product in :attr:`order`, with ``S · H`` in the place of S) and
            ``"inverse"`` (``M⁻¹``, or None when ``M`` is singular).
        """
        with self.lock:
            xy, xz, yz = self.shear
            t = Matrix4x4.translate(self.translation)
            r = Matrix4x4.rotate(Quaternion.euler(*self.rotation))
            s = Matrix4x4.scale(self.scale)
            h = Matrix4x4.shear(xy=xy, xz=xz, yz=yz)
            sh = s * h
            factor = {"T": t, "R": r, "S": sh}
            a, b, c = (factor[k] for k in self.order.split("·"))
            m = a * b * c
            inv = m.inverse
            singular = m.determinant == 0.0 or inv.equals(Matrix4x4.zero)
            return {
                "T": t,
                "R": r,
                "S": s,
                "H": h,
                "SH": sh,
                "M": m,
                "inverse": None if singular else inv,
            }

    def transformed_object(self, m: Matrix4x4) -> Mesh:
        """The object with ``m`` applied to its vertices (Unity space, by the core).

        When ``det(m) < 0`` the triangle winding is reversed, so that after the
        conversion to the viewer (:func:`frames.mesh`, which reverses it once itself) the
        front faces still face outwards. The normals are the untransformed ones (the
        viewer computes its own from the faces).

        Parameters
        ----------
        m : Matrix4x4
            An affine matrix (its last row is ignored, as by ``multiply_point3x4``).

        Returns
        -------
        Mesh
            ``vertices`` shape (n, 3): ``m.multiply_point3x4`` of the object's vertices;
            ``triangles`` shape (k, 3): the object's, reversed when ``det(m) < 0``.
        """
        v = batch.transform_points(np.asarray(m), self.mesh.vertices)
        tris = self.mesh.triangles
        if m.determinant < 0:
            tris = tris[:, ::-1].copy()
        return Mesh(np.asarray(v, dtype=float), self.mesh.normals, tris, "Transformed")

    # ------------------------------------------------------------------ drawing
    def update(self) -> None:
        """Recompute M, its readouts and the drawn objects from the state."""
        with self.lock, self.target.atomic():
            mats = self.matrices()
            m = mats["M"]
            assert m is not None
            inv = mats["inverse"]
            det = m.determinant
            p, d = self.point, self.direction
            mp = m.multiply_point(p)
            mv = m.multiply_vector(d)
            self.g_order_text.content = (
                f"**{_order_text(self.order)}** (S stands for S·H: the shear acts first)"
            )
            self.g_point_h.value = fmt_vec(Vector4.point(p), 4)
            self.g_dir_h.value = fmt_vec(Vector4.direction(d), 4)
            self.g_mp4.value = fmt_vec(m * Vector4.point(p), 4)
            self.g_mp.value = fmt_vec(mp, 4)
            self.g_mp34.value = fmt_vec(m.multiply_point3x4(p), 4)
            self.g_md4.value = fmt_vec(m * Vector4.direction(d), 4)
            self.g_mv.value = fmt_vec(mv, 4)
            self.g_det.value = fmt(det, 4)
            if det < 0:
                hand = "handedness flipped (det < 0: a reflection)"
            elif det == 0:
                hand = "singular (det = 0: flattened)"
            else:
                hand = "handedness kept (det > 0)"
            self.g_hand.value = hand
            if inv is None:
                self.g_inv.value = "singular: no inverse"
            else:
                err = float(np.max(np.abs(np.asarray(inv * m) - np.asarray(Matrix4x4.identity))))
                ok = (inv * m).approx_equal(Matrix4x4.identity, 1e-9)
                self.g_inv.value = f"{'yes' if ok else 'no'} (max error {err:.1e})"
            self.g_matrices.content = self.matrices_markdown(mats)
            self._draw(m, mp, mv)

    def matrices_markdown(self, mats: dict[str, Matrix4x4 | None] | None = None) -> str:
        """The 4x4 tables of T, R, S, H, M and M⁻¹ as markdown.

        Parameters
        ----------
        mats : dict, optional
            :meth:`matrices` (computed when not given).

        Returns
        -------
        str
            det(M), then each matrix's rows (``fmt_matrix(np.asarray(m), 4)``) in a code
            block; "singular: no inverse" in the place of M⁻¹ when there is none.
        """
        mats = self.matrices() if mats is None else mats
        m = mats["M"]
        assert m is not None
        det = m.determinant
        x, y, z = (fmt(a, 4) for a in self.rotation)
        xy, xz, yz = (fmt(a, 4) for a in self.shear)

        def table(title: str, mat: Matrix4x4 | None) -> str:
            return f"**{title}**\n\n```\n{fmt_matrix(np.asarray(mat), 4)}\n```"

        status = "handedness flipped" if det < 0 else "singular: no inverse" if det == 0 else "kept"
        parts = [
            f"**det(M) = {fmt(det, 4)}** ({status})",
            table(f"T = translate{fmt_vec(self.translation, 4)}", mats["T"]),
            table(f"R = rotate(Euler({x}, {y}, {z})) = Ry·Rx·Rz", mats["R"]),
            table(f"S = scale{fmt_vec(self.scale, 4)}", mats["S"]),
            table(f"H = shear(xy {xy}, xz {xz}, yz {yz})", mats["H"]),
            table(f"{_order_text(self.order)} (S·H in the place of S)", m),
        ]
        if mats["inverse"] is None:
            parts.append("**M⁻¹**: singular: no inverse")
        else:
            parts.append(table("M⁻¹ (M.inverse)", mats["inverse"]))
        return "\n\n".join(parts)

    def _draw(self, m: Matrix4x4, mp: Any, mv: Any) -> None:
        sc = self.target.scene
        root = self.root
        det = m.determinant
        obj = self.transformed_object(m)
        self.object_vertices = obj.vertices
        v, f = frames.mesh(obj)
        self.drawn_vertices, self.drawn_faces = v, f
        if self.object is not None:
            self.object.remove()
        self.object = sc.add_mesh_simple(
            f"{root}/object",
            v,
            f,
            color=_COLOURS["object"],
            side="double" if det == 0 else "front",  # a flattened object has no inside
        )
        # the object's axes after M: from M·0 to the images of the unit points
        ends = batch.transform_points(np.asarray(m), np.vstack([np.zeros(3), np.eye(3)]))
        segs = frames.points(np.stack([np.repeat(ends[:1], 3, axis=0), ends[1:]], axis=1))
        cols = np.repeat(np.asarray(_widgets.AXIS_COLOURS, dtype=np.uint8)[:, None, :], 2, 1)
        if self.object_axes is not None:
            self.object_axes.remove()
        self.object_axes = sc.add_line_segments(f"{root}/object_axes", segs, cols, thickness=0.035)
        p_view, mp_view = frames.point(self.point), frames.point(mp)
        self.p_ball.position = p_view
        self.mp_ball.position = mp_view
        up = np.array([0.0, 0.25, 0.0])
        self.labels["p"].position = p_view + up
        self.labels["Mp"].position = mp_view + up
        if self.link is not None:
            self.link.remove()
        self.link = sc.add_line_segments(
            f"{root}/link", np.stack([p_view, mp_view])[None], _COLOURS["link"], thickness=0.015
        )
        for key, vec, colour in (
            ("d", self.direction, _COLOURS["direction"]),
            ("Md", mv, _COLOURS["image_direction"]),
        ):
            tip = frames.point(vec)
            if self.arrows[key] is not None:
                self.arrows[key].remove()
                self.arrows[key] = None
            length = float(np.linalg.norm(tip))
            self.labels[key].visible = length > 1e-9
            self.labels[key].position = tip * (1.0 + 0.2 / max(length, 1e-9))
            if length > 1e-9:  # a zero direction has no arrow
                head = min(0.2, 0.4 * length)
                self.arrows[key] = sc.add_arrows(
                    f"{root}/arrow_{key}",
                    np.stack([np.zeros(3), tip])[None],
                    colour,
                    shaft_radius=0.025,
                    head_radius=min(0.07, 0.5 * head),
                    head_length=head,
                )

    def set_visible(self, visible: bool) -> None:
        """Show or hide the lab (its 3D root and its GUI folder)."""
        self.node.visible = visible
        self.folder.visible = visible
