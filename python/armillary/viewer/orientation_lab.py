"""The Orientation lab: three Euler angles drive an object and a gimbal (an armillary).

Sliders give the three angles of a chosen sequence (Unity's ``Quaternion.Euler`` or any of
the 24 scipy sequences, docs/conventions.md). The gimbal has one ring per angle, nested in
the order the rotations are applied to the object's own axes (intrinsic order: the first
letter's ring is the outer one; an extrinsic sequence is the intrinsic one with reversed
letters). Ring *i* is the circle about its rotation axis, turned by the rotations of the
rings outside it and its own: ``G_i = R_1 ⋯ R_i`` (quaternion products), so the inner
ring's frame is the object's rotation. When the middle angle reaches its singular value
(:func:`armillary.gimbal_lock`) the outer and inner rings lie in one plane: two angles turn
about the same axis and one degree of freedom is lost — the indicator says so.

Readouts: quaternion, rotation matrix, axis/angle, rotation vector, all from the core. The
handedness switch shows the same numbers in Unity's left-handed frame (converted, as Unity
draws it) or applied unconverted in a right-handed frame (the mirror image), with the
quaternion that would give Unity's picture there (:func:`armillary.mirror_quat`).
"""

from __future__ import annotations

import threading
from typing import Any

import numpy as np

from armillary import conversions, primitives
from armillary._core import Quaternion
from armillary.cli_convert import SEQUENCES, fmt, fmt_vec
from armillary.primitives import Mesh
from armillary.viewer import _widgets, frames

__all__ = [
    "HANDEDNESS",
    "LOCK_COLOUR",
    "LOCK_COLOUR_NAME",
    "OrientationLab",
    "gimbal_axes",
    "lock_banner",
    "read_back",
    "ring_angles",
]

#: The handedness switch's options.
HANDEDNESS = ("Left-handed (Unity)", "Right-handed")

#: The colour of the two aligned rings at gimbal lock, and its name in the banner (distinct
#: from the yellow object and from the red, green and blue axis colours).
LOCK_COLOUR = (230, 40, 220)
LOCK_COLOUR_NAME = "magenta"

_RADII = (2.0, 1.72, 1.44)
_LABEL_ANGLES = (35.0, 155.0, 275.0)  # degrees around each ring, from the ring's notch


def gimbal_axes(seq: str, angles: tuple[float, float, float]) -> list[tuple[int, float]]:
    """The rings of a sequence, outer first: ``[(axis index, angle in degrees), ...]``.

    ``"unity"`` takes ``angles`` as (x, y, z) and is intrinsic ``YXZ`` with (y, x, z);
    an extrinsic sequence is the intrinsic one with reversed letters and angles.

    Examples
    --------
    >>> from armillary.viewer.orientation_lab import gimbal_axes
    >>> gimbal_axes("unity", (10, 20, 30))   # outer ring y, then x, then z
    [(1, 20.0), (0, 10.0), (2, 30.0)]
    >>> gimbal_axes("zyx", (10, 20, 30))
    [(0, 30.0), (1, 20.0), (2, 10.0)]
    """
    if seq == "unity":
        x, y, z = angles
        letters, vals = "YXZ", [y, x, z]
    elif seq.isupper():
        letters, vals = seq, list(angles)
    else:
        letters, vals = seq[::-1].upper(), list(angles)[::-1]
    return [("XYZ".index(c), float(a)) for c, a in zip(letters, vals)]


def ring_angles(seq: str) -> tuple[int, int, int]:
    """Which slider (1, 2 or 3) turns each ring, outer ring first.

    ``"unity"``: (2, 1, 3) — the outer ring is y (Angle 2), then x (Angle 1), then z
    (Angle 3); an intrinsic (upper-case) sequence: (1, 2, 3); an extrinsic (lower-case)
    one: (3, 2, 1), its last letter being the outer ring.

    Examples
    --------
    >>> from armillary.viewer.orientation_lab import ring_angles
    >>> ring_angles("unity"), ring_angles("ZXY"), ring_angles("zxy")
    ((2, 1, 3), (1, 2, 3), (3, 2, 1))
    """
    if seq == "unity":
        return (2, 1, 3)
    return (1, 2, 3) if seq.isupper() else (3, 2, 1)


def read_back(q: Quaternion, seq: str) -> tuple[float, float, float]:
    """The three angles the core reads back from ``q`` (degrees, slider order).

    ``"unity"``: :attr:`Quaternion.euler_angles` (x, y, z); otherwise
    :func:`armillary.conversions.quat_to_euler` in the letters' order. At gimbal lock both set the
    third value (z for Unity, the last letter otherwise) to 0 and let the first of the
    two aligned angles carry the whole turn.

    Examples
    --------
    >>> import numpy as np
    >>> from armillary import Quaternion
    >>> from armillary.viewer.orientation_lab import read_back
    >>> np.round(read_back(Quaternion.euler(30, 60, 45), "unity"), 4)
    array([30., 60., 45.])
    >>> np.round(read_back(Quaternion.euler(90, 60, 45), "unity"), 4)   # gimbal lock
    array([90., 15.,  0.])
    """
    if seq == "unity":
        return tuple(float(c) for c in q.euler_angles)  # type: ignore[return-value]
    return tuple(float(c) for c in conversions.quat_to_euler(q, seq, degrees=True))  # type: ignore[return-value]


def lock_banner(seq: str, angles: tuple[float, float, float], q: Quaternion) -> str:
    """The gimbal-lock explanation for ``seq`` at ``angles``, naming rings and sliders.

    The middle ring's angle is at its singular value, so the outer and inner rings turn
    about one axis. Reading the rotation back (:func:`read_back`) sets the angle of the
    *third* value to 0 and puts the combined turn into the other aligned angle; the banner
    gives those numbers next to the sliders', so a student can see which slider "lost"
    its meaning.

    Examples
    --------
    >>> from armillary import Quaternion
    >>> from armillary.viewer.orientation_lab import lock_banner
    >>> print(lock_banner("unity", (90.0, 60.0, 45.0), Quaternion.euler(90, 60, 45)))
    ### ⚠ Gimbal lock
    The middle ring, X ring (Angle 1), is at 90.0°: the outer Y ring (Angle 2) and the inner
    Z ring (Angle 3) now turn about the same axis (both drawn magenta), and one degree of
    freedom is lost.
    ...Sliders: (90.0, 60.0, 45.0). Read back from the rotation: (90.0, 15.0, 0.0) — Angle 3
    is set to 0 and Angle 2 carries the combined turn: the same orientation, other numbers.
    """
    rings = gimbal_axes(seq, angles)
    nums = ring_angles(seq)
    names = [f"{'XYZ'[a]} ring (Angle {n})" for (a, _), n in zip(rings, nums)]
    back = read_back(q, seq)
    zeroed = 3  # both read-backs zero their third value: z for Unity, the last letter else
    carrier = 2 if seq == "unity" else 1
    shown = ", ".join(f"{round(a, 1) + 0.0:.1f}" for a in angles)  # + 0.0: no "-0.0"
    got = ", ".join(f"{round(a, 1) + 0.0:.1f}" for a in back)
    return (
        "### ⚠ Gimbal lock\n"
        f"The middle ring, {names[1]}, is at {angles[nums[1] - 1]:.1f}°: the outer "
        f"{names[0]} and the inner {names[2]} now turn about the same axis (both drawn "
        f"{LOCK_COLOUR_NAME}), and one degree of freedom is lost.\n\n"
        f"Sliders: ({shown}). Read back from the rotation: ({got}) — Angle {zeroed} is set "
        f"to 0 and Angle {carrier} carries the combined turn: the same orientation, other "
        "numbers."
    )


class OrientationLab:
    """Euler angles, a gimbal, the representations, gimbal lock and handedness.

    Examples
    --------
    >>> import viser
    >>> from armillary.viewer.orientation_lab import OrientationLab
    >>> server = viser.ViserServer(port=8080)          # doctest: +SKIP
    >>> lab = OrientationLab(server)   # shown in every tab   # doctest: +SKIP
    >>> lab.set_sequence("ZYX"); lab.set_angles((30.0, 90.0, 0.0))   # doctest: +SKIP
    >>> lab.rotation()                                 # doctest: +SKIP
    Quaternion(...)
    """

    title = "Orientation"
    #: What the default view must show (Unity): the gimbal and the axis labels.
    view_points = np.vstack(
        [
            2.2 * _widgets.box_corners(-1, 1) / np.sqrt(3.0),
            2.2 * np.vstack([np.eye(3), -np.eye(3)]),
            2.95 * np.eye(3),  # the +X, +Y, +Z labels
            [(0.0, -2.6, 0.0)],  # the frame's label
        ]
    )
    #: From the content towards the camera (Unity).
    view_direction = (0.55, 0.45, -1.0)

    def __init__(self, target: Any, root: str = "/orientation") -> None:
        self.target = target
        self.root = root
        self.lock = threading.RLock()
        self.seq = "unity"
        self.angles = (0.0, 0.0, 0.0)
        self.handed = "left"
        sc = target.scene
        self.node = sc.add_frame(root, show_axes=False)
        # both handedness versions exist; the switch toggles which one is visible
        self.views: dict[str, dict[str, Any]] = {}
        for handed in ("left", "right"):
            base = f"{root}/{handed}"
            v: dict[str, Any] = {"node": sc.add_frame(base, show_axes=False)}
            v["world_axes"] = _widgets.add_unity_axes(
                sc, f"{base}/world_axes", length=2.6, handed=handed, thickness=0.02
            )
            for i, tip in enumerate(frames.points(np.eye(3) * 2.8, handed)):
                sc.add_label(f"{base}/axis_label_{i}", "+" + "XYZ"[i], position=tuple(tip))
            sc.add_label(
                f"{base}/frame_label",
                "world axes: Unity, left-handed"
                if handed == "left"
                else "world axes: right-handed",
                position=tuple(frames.point((0.0, -2.45, 0.0), handed)),
            )
            v["object"] = sc.add_frame(f"{base}/object", show_axes=False)
            _widgets.add_object(
                sc, f"{base}/object/mesh", _widgets.pointer(1.1), (230, 200, 70), handed
            )
            _widgets.add_unity_axes(
                sc, f"{base}/object/axes", length=0.9, handed=handed, thickness=0.035
            )
            v["rings"] = [sc.add_frame(f"{base}/ring{i}", show_axes=False) for i in range(3)]
            v["rings_drawn"] = [None, None, None]
            v["ring_labels"] = [None, None, None]
            self.views[handed] = v
        self._ring_colour: dict[tuple[str, int], tuple[int, int, int]] = {}
        self._build_gui()
        self._rebuild_rings()
        self.update()

    # ------------------------------------------------------------------ GUI
    def _build_gui(self) -> None:
        gui = self.target.gui
        self.folder = gui.add_folder("Orientation lab")
        with self.folder:
            self.g_seq = gui.add_dropdown("Sequence", list(SEQUENCES), initial_value="unity")
            self.g_axes = gui.add_markdown("")
            self.g_angles = [
                gui.add_slider(f"Angle {i + 1}", min=-180.0, max=180.0, step=0.5, initial_value=0.0)
                for i in range(3)
            ]
            gui.add_markdown("**Frame**")
            self.g_hand = _widgets.ChoiceButtons(gui, HANDEDNESS, HANDEDNESS[0])
            self.g_handed = _widgets.add_readout(gui, "Shown in", HANDEDNESS[0])
            self.g_lock = _widgets.add_readout(gui, "Gimbal lock")
            self.g_lock_banner = gui.add_markdown("")
            self.g_quat = _widgets.add_readout(gui, "Quaternion (x, y, z, w)")
            self.g_rows = [_widgets.add_readout(gui, f"Matrix row {i + 1}") for i in range(3)]
            self.g_axis_angle = _widgets.add_readout(gui, "Axis / angle (deg)")
            self.g_rotvec = _widgets.add_readout(gui, "Rotation vector (rad)")
            self.g_mirror = _widgets.add_readout(gui, "Right-handed quaternion")

        @self.g_seq.on_update
        def _(_e: Any) -> None:
            self.set_sequence(str(self.g_seq.value))

        for s in self.g_angles:

            @s.on_update
            def _(_e: Any) -> None:
                # read all three (a typed value is clamped to the slider's range: typing
                # 500 gives 180) and never write the sliders back from here: handlers of
                # quick successive edits run in other threads, and a stale write-back
                # would undo the newer value on the server while the page shows it
                with self.lock:
                    angles = [_widgets.number(g, a) for g, a in zip(self.g_angles, self.angles)]
                    self.angles = tuple(angles)  # type: ignore[assignment]
                    self.update()

        @self.g_hand.on_change
        def _(value: str) -> None:
            self.set_handedness("right" if value == HANDEDNESS[1] else "left")

    # ------------------------------------------------------------------ state
    def set_sequence(self, seq: str) -> None:
        """Choose the Euler sequence (``"unity"`` or one of the 24 scipy strings)."""
        if seq not in SEQUENCES:
            raise ValueError(f"unknown sequence {seq!r}")
        with self.lock:
            self.seq = seq
            self._rebuild_rings()
            self.update()

    def set_angles(self, angles: tuple[float, float, float]) -> None:
        """Set the three slider angles (degrees, in the order of the sequence's letters;
        for ``"unity"``: x, y, z)."""
        with self.lock:
            given = [float(x) for x in angles]
            if len(given) != 3 or not all(np.isfinite(given)):
                raise ValueError(f"angles must be three finite numbers, got {angles!r}")
            x, y, z = (min(max(x, -180.0), 180.0) for x in given)
            self.angles = (x, y, z)
            for g, a in zip(self.g_angles, self.angles):
                if float(g.value) != a:  # keep the sliders in step when set from Python
                    g.value = a
            self.update()

    def set_handedness(self, handed: str) -> None:
        """``"left"``: Unity's frame (converted); ``"right"``: the numbers unconverted."""
        if handed not in ("left", "right"):
            raise ValueError(f'handed must be "left" or "right", got {handed!r}')
        with self.lock:
            self.handed = handed
            self.g_hand.select(HANDEDNESS[0 if handed == "left" else 1])
            self.update()

    def rotation(self) -> Quaternion:
        """The rotation of the current angles, from the core."""
        if self.seq == "unity":
            return Quaternion.euler(*self.angles)
        return conversions.euler_to_quat(self.angles, self.seq, degrees=True)

    def ring_rotations(self) -> list[Quaternion]:
        """``G_1, G_2, G_3``: each ring's rotation, outer first (``G_3`` is the object's)."""
        g = Quaternion.identity
        out = []
        for axis, angle in gimbal_axes(self.seq, self.angles):
            g = g * conversions.axis_angle_to_quat(np.eye(3)[axis], angle, degrees=True)
            out.append(g)
        return out

    def _rebuild_rings(self) -> None:
        sc = self.target.scene
        rings = gimbal_axes(self.seq, self.angles)
        nums = ring_angles(self.seq)
        self._ring_colour.clear()
        for handed, v in self.views.items():
            for i, (axis, _a) in enumerate(rings):
                if v["rings_drawn"][i] is not None:
                    v["rings_drawn"][i].remove()
                    v["ring_labels"][i].remove()
                bead = np.zeros(3)
                bead[(axis + 1) % 3] = _RADII[i]
                # a ring (a thin torus mesh: its colour is one property, reliably updated)
                # with a notch across it that shows the ring's turn
                notch = primitives.cube()
                size = np.full(3, 0.07)
                size[axis] = 0.5
                ring = _widgets.merge(
                    _widgets.torus(axis, _RADII[i]),
                    Mesh(notch.vertices * size + bead, notch.normals, notch.triangles),
                )
                v["rings_drawn"][i] = _widgets.add_object(
                    sc,
                    f"{self.root}/{handed}/ring{i}/line",
                    ring,
                    _widgets.AXIS_COLOURS[axis],
                    handed,
                )
                # the label sits just outside the ring and turns with it; each ring's at
                # another angle, so that the labels stay apart when rings align (the lock)
                phi = np.radians(_LABEL_ANGLES[i])
                u, w = (axis + 1) % 3, (axis + 2) % 3
                tag = np.zeros(3)
                tag[u], tag[w] = np.cos(phi), np.sin(phi)
                tag *= _RADII[i] + 0.12
                v["ring_labels"][i] = sc.add_label(
                    f"{self.root}/{handed}/ring{i}/label",
                    f"{'XYZ'[axis]} ring · Angle {nums[i]}",
                    position=tuple(frames.point(tag, handed)),
                )
        names = [f"{'XYZ'[a]}" for a, _ in rings]
        if self.seq == "unity":
            about = (
                "Unity: Angle 1 = x, Angle 2 = y, Angle 3 = z "
                "(applied z, x, y about the world axes)"
            )
        else:
            kind = "intrinsic (rotating axes)" if self.seq.isupper() else "extrinsic (fixed axes)"
            about = f"{self.seq}: {kind}; angles in the order of the letters"
        self.g_axes.content = f"{about}. Rings, outer to inner: {', '.join(names)}."

    def update(self) -> None:
        """Recompute everything from the angles and redraw."""
        with self.lock, self.target.atomic():
            q = self.rotation()
            gl = conversions.gimbal_lock(q, "YXZ" if self.seq == "unity" else self.seq)
            for handed, v in self.views.items():
                v["node"].visible = handed == self.handed
            v = self.views[self.handed]
            v["object"].wxyz = frames.wxyz(q, self.handed)
            rings = gimbal_axes(self.seq, self.angles)
            for i, g in enumerate(self.ring_rotations()):
                v["rings"][i].wxyz = frames.wxyz(g, self.handed)
                locked_ring = gl.locked and i != 1  # the outer and inner rings align
                colour = LOCK_COLOUR if locked_ring else _widgets.AXIS_COLOURS[rings[i][0]]
                if self._ring_colour.get((self.handed, i)) != colour:
                    v["rings_drawn"][i].color = colour
                    self._ring_colour[(self.handed, i)] = colour
            self.g_handed.value = HANDEDNESS[0 if self.handed == "left" else 1]
            if gl.locked:
                self.g_lock.value = f"LOCKED (margin {fmt(gl.margin_degrees, 3)} deg)"
                self.g_lock_banner.content = lock_banner(self.seq, self.angles, q)
            else:
                self.g_lock.value = f"free (margin {fmt(gl.margin_degrees, 3)} deg)"
                self.g_lock_banner.content = ""
            self.g_quat.value = fmt_vec(q, 6)
            m = conversions.quat_to_matrix(q)
            for i, g in enumerate(self.g_rows):
                g.value = fmt_vec(m[i], 6)
            axis, angle = conversions.quat_to_axis_angle(q, degrees=True)
            self.g_axis_angle.value = f"{fmt_vec(axis, 6)}, {fmt(angle, 4)}"
            self.g_rotvec.value = fmt_vec(conversions.quat_to_rotvec(q), 6)
            self.g_mirror.value = fmt_vec(conversions.mirror_quat(q, frames.MIRROR), 6)

    def set_visible(self, visible: bool) -> None:
        """Show or hide the lab (its 3D root and its GUI folder)."""
        self.node.visible = visible
        self.folder.visible = visible
