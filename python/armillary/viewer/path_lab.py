"""The Path lab: a Catmull-Rom path through editable control points, and an object on it.

Each control point has a transform gizmo (drag it in the browser); the curve
(:class:`armillary.CatmullRom`, centripetal) is rebuilt from the core whenever one moves.
Moving frames (parallel transport, ``transport_frames``) are drawn along it, and an object
follows it under path-controlled translation and rotation (:class:`armillary.PathMotion`,
constant speed, oriented along the tangent or by parallel transport).
"""

from __future__ import annotations

import threading
from typing import Any

import numpy as np

from armillary._core import Quaternion
from armillary.cli_convert import fmt, fmt_vec
from armillary.conversions import quat_to_matrix
from armillary.interpolation import CatmullRom, PathMotion
from armillary.viewer import _widgets, frames

__all__ = ["CONTROL_POINTS", "PathLab"]

#: The default control points (Unity coordinates).
CONTROL_POINTS = (
    (-5.0, 0.5, -1.0),
    (-2.5, 2.0, 2.0),
    (0.0, 0.5, -1.5),
    (2.5, 2.0, 1.5),
    (5.0, 1.0, -1.0),
)
ORIENTATIONS = ("tangent", "transport")


class PathLab:
    """A Catmull-Rom path with gizmos, moving frames and a follower.

    Examples
    --------
    >>> import viser
    >>> from armillary.viewer.path_lab import PathLab
    >>> server = viser.ViserServer(port=8080)      # doctest: +SKIP
    >>> lab = PathLab(server)   # shown in every tab   # doctest: +SKIP
    >>> lab.move_point(0, (-6.0, 1.0, 0.0)); lab.tick(1.0)   # doctest: +SKIP
    >>> position, rotation = lab.pose()            # doctest: +SKIP
    """

    title = "Path"
    #: What the default view must show (Unity): every control point and the follower
    #: with a margin.
    view_points = _widgets.box_corners((-5.8, 0.0, -2.3), (5.8, 2.8, 2.8))
    #: From the content towards the camera (Unity): in front and above.
    view_direction = (0.0, 0.6, -1.0)

    def __init__(self, target: Any, root: str = "/path") -> None:
        self.target = target
        self.root = root
        self.lock = threading.RLock()
        self.points = np.array(CONTROL_POINTS, dtype=float)
        self.speed = 2.0
        self.orientation = "tangent"
        self.closed = False
        self.time = 0.0
        sc = target.scene
        self.node = sc.add_frame(root, show_axes=False)
        self.controls = []
        for i, p in enumerate(self.points):
            c = sc.add_transform_controls(
                f"{root}/control_{i}", scale=0.7, disable_rotations=True, position=frames.point(p)
            )
            sc.add_icosphere(f"{root}/control_{i}/ball", radius=0.12, color=(240, 200, 0))
            # the name, as in the panel's list (it moves with the point)
            sc.add_label(f"{root}/control_{i}/label", f"P{i}", position=(0.0, 0.4, 0.0))
            c.on_update(lambda e, i=i: self.move_point(i, frames.point_to_unity(e.target.position)))
            self.controls.append(c)
        self.follower = sc.add_frame(f"{root}/follower", show_axes=False)
        _widgets.add_object(sc, f"{root}/follower/mesh", _widgets.pointer(1.0), (60, 170, 220))
        _widgets.add_unity_axes(sc, f"{root}/follower/axes", length=0.8)
        self.curve_line: Any = None
        self.frame_lines: Any = None
        self._build_gui()
        self.rebuild()

    def _build_gui(self) -> None:
        gui = self.target.gui
        self.folder = gui.add_folder("Path lab")
        with self.folder:
            gui.add_markdown(
                "Drag the yellow control points. The follower moves at constant speed "
                "(PathMotion); the small triads are parallel-transport frames."
            )
            self.g_speed = gui.add_slider(
                "Path speed", min=0.1, max=6.0, step=0.1, initial_value=2.0
            )
            self.g_orient = gui.add_dropdown("Orientation", ORIENTATIONS, initial_value="tangent")
            self.g_closed = gui.add_checkbox("Closed loop", initial_value=False)
            self.g_reset = gui.add_button("Reset points")
            self.g_length = _widgets.add_readout(gui, "Path length")
            self.g_dist = _widgets.add_readout(gui, "Distance travelled")
            self.g_pos = _widgets.add_readout(gui, "Follower position")
            self.g_rot = _widgets.add_readout(gui, "Follower rotation (x, y, z, w)")
            self.g_points = gui.add_markdown("")

        @self.g_speed.on_update
        def _(_e: Any) -> None:
            with self.lock:
                self.speed = _widgets.number(self.g_speed, self.speed)  # typed: clamped
                self.rebuild()

        @self.g_orient.on_update
        def _(_e: Any) -> None:
            with self.lock:
                self.orientation = str(self.g_orient.value)
                self.rebuild()

        @self.g_closed.on_update
        def _(_e: Any) -> None:
            with self.lock:
                self.closed = bool(self.g_closed.value)
                self.rebuild()

        @self.g_reset.on_click
        def _(_e: Any) -> None:
            with self.lock:
                self.points = np.array(CONTROL_POINTS, dtype=float)
                for c, p in zip(self.controls, self.points):
                    c.position = frames.point(p)
                self.rebuild()

    def move_point(self, i: int, p: Any) -> None:
        """Move control point ``i`` to ``p`` (Unity coordinates) and rebuild the path."""
        with self.lock:
            self.points[i] = np.asarray(p, dtype=float)
            self.rebuild()

    def rebuild(self) -> None:
        """Rebuild curve, motion, the drawn path and its moving frames from the points."""
        with self.lock, self.target.atomic():
            self.curve = CatmullRom(self.points, "centripetal", closed=self.closed)
            self.motion = PathMotion(
                self.curve, self.speed, orientation=self.orientation, looped=self.closed
            )
            s = np.linspace(0.0, float(self.curve.segments), 40 * self.curve.segments + 1)
            p = frames.points(self.curve.point(s))
            segs = np.stack([p[:-1], p[1:]], axis=1)
            if self.curve_line is not None:
                self.curve_line.remove()
            self.curve_line = self.target.scene.add_line_segments(
                f"{self.root}/curve", segs, (30, 30, 30), thickness=0.04
            )
            stations = np.linspace(0.0, float(self.curve.segments), 4 * self.curve.segments + 1)
            qs = self.curve.transport_frames(stations)
            origins = np.asarray(self.curve.point(stations))
            tri = []
            cols = []
            for o, q in zip(origins, qs):
                m = quat_to_matrix(q)
                for k in range(3):
                    tri.append([o, o + 0.45 * m[:, k]])
                    cols.append([_widgets.AXIS_COLOURS[k]] * 2)
            if self.frame_lines is not None:
                self.frame_lines.remove()
            self.frame_lines = self.target.scene.add_line_segments(
                f"{self.root}/frames",
                frames.points(np.asarray(tri)),
                np.asarray(cols, dtype=np.uint8),
                thickness=0.02,
            )
            self.g_length.value = fmt(self.curve.length, 4)
            self.g_points.content = "Control points (Unity):\n\n" + "\n".join(
                f"- P{i}: {fmt_vec(p, 2)}" for i, p in enumerate(self.points)
            )
            self.update()

    def tick(self, dt: float) -> None:
        """Advance the follower by ``dt`` seconds."""
        with self.lock:
            self.time += dt
            if not self.closed and self.motion.distance(self.time) >= self.curve.length:
                self.time = 0.0  # start over at the beginning
            self.update()

    def pose(self) -> tuple[Any, Quaternion]:
        """The follower's (position, rotation) now, from :class:`armillary.PathMotion`."""
        return self.motion(self.time)

    def update(self) -> None:
        """Place the follower and refresh its readouts."""
        with self.lock:
            pos, rot = self.pose()
            self.follower.position = frames.point(pos)
            self.follower.wxyz = frames.wxyz(rot)
            self.g_dist.value = fmt(self.motion.distance(self.time), 3)
            self.g_pos.value = fmt_vec(pos, 3)
            self.g_rot.value = fmt_vec(rot, 4)

    def set_visible(self, visible: bool) -> None:
        """Show or hide the lab (its 3D root and its GUI folder)."""
        self.node.visible = visible
        self.folder.visible = visible
        for c in self.controls:
            c.visible = visible
