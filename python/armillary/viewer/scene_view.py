"""The Scene lab: the lecture's scene (:func:`armillary.scene.lecture`), animated live.

The Mover moves the Cube, the Orbit turns the Sphere around it, and the Sphere follows its
parent. Every frame the world matrices come from the core's scene graph and are placed
through :mod:`armillary.viewer.frames`; a frame gizmo (Unity's axes) sits on every object
(the Plane's, at the world origin, is long enough to stand out of the Capsule and carries
the +X/+Y/+Z legend), a grid lies on the Plane, and a yellow bridge above the objects
joins each child to its parent. Selecting an object (the dropdown, or a click on it)
outlines it and shows its local and world position, rotation (quaternion and Unity
Euler), scale and both matrices, in Unity's numbers.
"""

from __future__ import annotations

import math
import threading
from typing import Any

import numpy as np

from armillary import primitives
from armillary._core import Matrix4x4, Quaternion, Vector3
from armillary.cli_convert import fmt_matrix, fmt_vec
from armillary.scene import GameObject, Scene, lecture
from armillary.viewer import _widgets, frames

__all__ = ["COLOURS", "LABEL_OFFSETS", "LINK_HEIGHT", "SceneView"]

#: Display colour of each primitive kind.
COLOURS = {
    "plane": (185, 190, 195),
    "capsule": (90, 170, 110),
    "cube": (215, 80, 60),
    "sphere": (70, 120, 220),
}

#: Where each object's name is drawn, relative to its origin (Unity, world-aligned
#: offsets): clear of the mesh, of the gizmo and of the other labels.
LABEL_OFFSETS = {
    "Plane": (1.8, 0.02, -2.0),
    "Capsule": (0.0, 1.35, 0.0),
    "Cube": (0.0, 0.8, 0.0),
    "Sphere": (0.0, -0.62, 0.0),
}
#: How far above the parent's origin the parent link's bridge runs.
LINK_HEIGHT = 1.3
_GIZMO_LENGTH = {"Plane": 3.2}
_OUTLINE = (255, 200, 0)
_LINK = (240, 170, 0)


class SceneView:
    """The lecture's scene in the viewer.

    Parameters
    ----------
    target : viser.ClientHandle or viser.ViserServer
        Where the lab lives: one browser tab (a client) or every tab (the server).
    root : str
        Scene-tree name of the lab's root node.

    Attributes
    ----------
    scene : armillary.Scene
        The live scene (its ``time`` is the animation's clock).
    playing : bool
    speed : float
        Simulated seconds per real second.
    selected : str
        Name of the selected object.

    Examples
    --------
    >>> import viser
    >>> from armillary.viewer.scene_view import SceneView
    >>> server = viser.ViserServer(port=8080)      # doctest: +SKIP
    >>> lab = SceneView(server)   # shown in every tab   # doctest: +SKIP
    >>> lab.select("Cube"); lab.tick(0.5)          # doctest: +SKIP
    >>> lab.object("Cube").transform.position      # doctest: +SKIP
    Vector3(...)
    """

    title = "Scene"
    #: What the default view must show (Unity): the Capsule, the Cube's travel, the
    #: Sphere's orbit around it, the labels and the parent link above them.
    view_points = _widgets.box_corners((-0.8, 0.0, -1.6), (7.4, 2.6, 1.6))
    #: From the content towards the camera (Unity): in front, to the left, above.
    view_direction = (-0.35, 0.45, -1.0)

    def __init__(self, target: Any, root: str = "/scene") -> None:
        self.target = target
        self.root = root
        self.lock = threading.RLock()
        self.playing = True
        self.speed = 1.0
        self.scene: Scene = lecture()
        self.selected = "Cube"
        self._readout_clock = 0.0
        self._sent = _widgets.PoseCache()
        self._world: dict[str, tuple[float, ...]] = {}  # the world matrices last drawn
        sc = target.scene
        self.node = sc.add_frame(root, show_axes=False)
        self.meshes: dict[str, Any] = {}
        self.outlines: dict[str, Any] = {}
        self.gizmos: dict[str, Any] = {}
        self.labels: dict[str, Any] = {}
        self.axes: dict[str, list[Any]] = {}
        for obj in self.scene.objects:
            name = obj.name
            kind = obj.primitive or "cube"
            # one frame per object carries its position and rotation; the mesh (with the
            # scale) and the axes are its children, so that a moving object costs one or
            # two messages per frame and tab, not four
            g = sc.add_frame(f"{root}/frames/{name}", show_axes=False)
            path = f"{root}/frames/{name}/mesh"
            mesh = primitives.mesh(kind)
            self.meshes[name] = _widgets.add_object(
                sc, path, mesh, COLOURS.get(kind, (200, 200, 200))
            )
            self.meshes[name].on_click(lambda _e, n=name: self.select(n))
            # the selection outline: a wireframe a little larger than the mesh, a child of
            # the mesh node (so it follows its pose and scale), shown while selected
            grown = primitives.Mesh(mesh.vertices * 1.08, mesh.normals, mesh.triangles)
            self.outlines[name] = _widgets.add_object(
                sc, f"{path}/outline", grown, _OUTLINE, wireframe=True, visible=False
            )
            length = _GIZMO_LENGTH.get(name, 0.9)
            self.axes[name] = [
                _widgets.add_unity_axes(
                    sc, f"{root}/frames/{name}/axes", length=length, thickness=0.04
                )
            ]
            if name == "Plane":  # the Plane's frame is the world's: label its axes
                for i, tip in enumerate(frames.points(np.eye(3) * (length + 0.25))):
                    self.axes[name].append(
                        sc.add_label(f"{root}/frames/{name}/axis_{i}", "+" + "XYZ"[i], position=tip)
                    )
            offset = LABEL_OFFSETS.get(name, (0.0, 0.0, 0.0))
            # the name is a node of its own, moved every frame: viser draws labels as page
            # elements that do not follow a moving parent node
            self.labels[name] = sc.add_label(
                f"{root}/labels/{name}", name, position=frames.point(offset)
            )
            self.gizmos[name] = g
        if self.scene.find("Plane") is not None:
            # a grid on the lecture's Plane (100 x 100 units at y = 0), so that motion and
            # scale can be judged; a hair above it so it is not hidden in the slab
            sc.add_grid(
                f"{root}/plane_grid",
                width=100.0,
                height=100.0,
                plane="xz",
                cell_size=1.0,
                section_size=5.0,
                position=(0.0, 0.01, 0.0),
            )
        # one bridge per child: three unit segments, children of the two objects' frames
        # (the legs turned back upright, the span turned toward the child), placed by pose
        # and scale: moving nodes is cheap, and replacing line geometry every frame made the
        # link lag behind; while the Sphere orbits, only two of the values change per frame
        self.link_parts: dict[str, list[Any]] = {}
        unit = {
            "up": [[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            "across": [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
        }
        for obj in self.scene.objects:
            t = obj.transform
            if t.parent is not None:
                owners = (t.parent.name, t.parent.name, obj.name)
                self.link_parts[obj.name] = [
                    sc.add_line_segments(
                        f"{root}/frames/{owner}/link_{obj.name}_{part}",
                        np.asarray([unit[kind]], dtype=np.float32),
                        _LINK,
                        thickness=0.06,
                    )
                    for owner, (part, kind) in zip(
                        owners, (("parent", "up"), ("across", "across"), ("child", "up"))
                    )
                ]
        self._build_gui()
        self.select(self.selected)
        self.update_view(force_readouts=True)

    # ------------------------------------------------------------------ GUI
    def _build_gui(self) -> None:
        gui = self.target.gui
        self.folder = gui.add_folder("Scene (the lecture's)")
        with self.folder:
            gui.add_markdown(
                "Plane, Capsule, Cube with a **Mover**, Sphere (child of Cube) with an "
                "**Orbit**. Numbers are Unity's: left-handed, +Y up (the labelled axes at "
                "the origin). The yellow bridge joins a child to its parent. Click an object "
                "or choose it below: it is outlined."
            )
            self.g_playing = gui.add_checkbox("Playing", initial_value=True)
            self.g_speed = gui.add_slider("Speed", min=0.0, max=4.0, step=0.05, initial_value=1.0)
            self.g_reset = gui.add_button("Reset")
            self.g_frames = gui.add_checkbox("Show frames", initial_value=True)
            self.g_time = _widgets.add_readout(gui, "Scene time (s)")
            names = [o.name for o in self.scene.objects]
            self.g_select = gui.add_dropdown("Selected object", names, initial_value="Cube")
            self.g_parent = _widgets.add_readout(gui, "Parent")
            self.g_lpos = _widgets.add_readout(gui, "Local position")
            self.g_wpos = _widgets.add_readout(gui, "World position")
            self.g_lrot = _widgets.add_readout(gui, "Local rotation (x, y, z, w)")
            self.g_leul = _widgets.add_readout(gui, "Local Euler (x, y, z)")
            self.g_wrot = _widgets.add_readout(gui, "World rotation (x, y, z, w)")
            self.g_weul = _widgets.add_readout(gui, "World Euler (x, y, z)")
            self.g_lscale = _widgets.add_readout(gui, "Local scale")
            self.g_wscale = _widgets.add_readout(gui, "Lossy scale")
            self.g_matrices = gui.add_markdown("")

        @self.g_playing.on_update
        def _(_e: Any) -> None:
            self.playing = bool(self.g_playing.value)

        @self.g_speed.on_update
        def _(_e: Any) -> None:
            self.speed = float(self.g_speed.value)

        @self.g_reset.on_click
        def _(_e: Any) -> None:
            self.reset()

        @self.g_frames.on_update
        def _(_e: Any) -> None:
            for handles in self.axes.values():
                for h in handles:
                    h.visible = bool(self.g_frames.value)
            for parts in self.link_parts.values():
                for h in parts:
                    h.visible = bool(self.g_frames.value)

        @self.g_select.on_update
        def _(_e: Any) -> None:
            self.select(str(self.g_select.value))

    # ------------------------------------------------------------------ state
    def select(self, name: str) -> None:
        """Select an object by name and show its numbers."""
        with self.lock:
            if self.scene.find(name) is None:
                raise ValueError(f"no object named {name!r}")
            self.selected = name
            if self.g_select.value != name:
                self.g_select.value = name
            for n, outline in self.outlines.items():
                if outline.visible != (n == name):
                    outline.visible = n == name
            self.update_readouts()

    def reset(self) -> None:
        """Back to the scene at time 0."""
        with self.lock:
            self.scene = lecture()
            self.update_view(force_readouts=True)

    def tick(self, dt: float) -> None:
        """Advance by ``dt`` real seconds (times ``speed`` if playing) and redraw."""
        with self.lock:
            if self.playing and self.speed > 0:
                self.scene.step(dt * self.speed)
            self._readout_clock += dt
            self.update_view(force_readouts=self._readout_clock >= 0.1)

    def object(self, name: str) -> GameObject:
        """The scene object called ``name``."""
        go = self.scene.find(name)
        if go is None:
            raise KeyError(name)
        return go

    def update_view(self, force_readouts: bool = False) -> None:
        """Place every mesh and gizmo at its current world pose."""
        with self.lock, self.target.atomic():
            put = self._sent.set
            moved = set()
            for obj in self.scene.objects:
                t = obj.transform
                world = t.local_to_world_matrix
                key = tuple(float(c) for c in np.asarray(world).ravel())  # unmoved: skipped
                if self._world.get(obj.name) == key:
                    continue
                self._world[obj.name] = key
                moved.add(obj.name)
                pose = frames.pose(world)
                m, g = self.meshes[obj.name], self.gizmos[obj.name]
                put(g, "position", pose.position)
                put(g, "wxyz", pose.wxyz)
                put(m, "scale", pose.scale)
                offset = LABEL_OFFSETS.get(obj.name, (0.0, 0.0, 0.0))
                put(self.labels[obj.name], "position", frames.point(np.add(t.position, offset)))
            for name, parts in self.link_parts.items():
                t = self.object(name).transform
                if t.parent is not None and (name in moved or t.parent.name in moved):
                    place_link(parts, t.parent, t, put)
            if force_readouts:
                self.update_readouts()

    def update_readouts(self) -> None:
        """Refresh the selected object's numbers."""
        with self.lock:
            self._readout_clock = 0.0
            self.g_time.value = f"{self.scene.time:.2f}"
            t = self.object(self.selected).transform
            self.g_parent.value = t.parent.name if t.parent is not None else "(none: a root)"
            self.g_lpos.value = fmt_vec(t.local_position, 4)
            self.g_wpos.value = fmt_vec(t.position, 4)
            self.g_lrot.value = fmt_vec(t.local_rotation, 4)
            self.g_leul.value = fmt_vec(t.local_euler_angles, 2)
            self.g_wrot.value = fmt_vec(t.rotation, 4)
            self.g_weul.value = fmt_vec(t.euler_angles, 2)
            self.g_lscale.value = fmt_vec(t.local_scale, 4)
            self.g_wscale.value = fmt_vec(t.lossy_scale, 4)
            self.g_matrices.content = self.matrices_markdown(self.selected)

    def matrices_markdown(self, name: str) -> str:
        """The local (parent ← local TRS) and world (local-to-world) matrices as markdown."""
        t = self.object(name).transform
        local = Matrix4x4.trs(t.local_position, t.local_rotation, t.local_scale)
        world = t.local_to_world_matrix
        return (
            f"**{name}: local matrix** (TRS, parent ← local)\n\n```\n"
            f"{fmt_matrix(np.asarray(local), 4)}\n```\n\n"
            f"**{name}: world matrix** (local_to_world_matrix)\n\n```\n"
            f"{fmt_matrix(np.asarray(world), 4)}\n```"
        )

    def set_visible(self, visible: bool) -> None:
        """Show or hide the lab (its 3D root and its GUI folder)."""
        self.node.visible = visible
        self.folder.visible = visible


def _turn(q: Quaternion) -> tuple[float, float, float, float]:
    """A viewer quaternion as viser's ``(w, x, y, z)``, rounded so that a pose that did not
    change compares equal (the PoseCache then sends nothing)."""
    return tuple(round(c, 9) + 0.0 for c in (q.w, q.x, q.y, q.z))  # type: ignore[return-value]


def place_link(parts: list[Any], parent: Any, child: Any, put: Any = setattr) -> None:
    """Pose the three unit segments of a parent link: up from the parent's origin, across
    above both objects (:data:`LINK_HEIGHT` over the higher one), down to the child's
    origin; the bridge stays visible where a straight link would run inside the meshes.

    ``parts`` are line segments along +Y (the legs) and +X (the span): the parent's leg
    and the span are children of the parent's frame, the child's leg of the child's. All
    in the viewer's frame: each leg is turned back by its object's rotation (so it stands
    upright) and scaled to its height; the span is placed at the parent's leg top, turned
    toward the child's and scaled to the distance. ``parent`` and ``child`` are the two
    transforms (Unity); ``put(handle, name, value)`` sets a property (the lab passes its
    :class:`~armillary.viewer._widgets.PoseCache`).
    """
    p, c = parent.position, child.position
    top = max(p.y, c.y) + LINK_HEIGHT  # heights are the same in both
    # frames (the mirror never touches +Y, the up direction of both)
    d = frames.point((c.x - p.x, 0.0, c.z - p.z))  # the span, viewer frame
    qp = _viewer_rotation(parent)
    qc = _viewer_rotation(child)
    back_p = qp.inverse()
    leg_p, span, leg_c = parts
    put(leg_p, "wxyz", _turn(back_p))
    put(leg_p, "scale", (1.0, round(top - p.y, 9), 1.0))
    put(leg_c, "wxyz", _turn(qc.inverse()))
    put(leg_c, "scale", (1.0, round(top - c.y, 9), 1.0))
    angle = math.atan2(-float(d[2]), float(d[0]))  # +X turned about +Y onto d
    towards = Quaternion(0.0, math.sin(angle / 2), 0.0, math.cos(angle / 2))
    local_top = back_p * Vector3(0.0, top - p.y, 0.0)
    put(span, "position", tuple(round(v, 9) + 0.0 for v in local_top))
    put(span, "wxyz", _turn(back_p * towards))
    put(span, "scale", (round(math.hypot(float(d[0]), float(d[2])), 9), 1.0, 1.0))


def _viewer_rotation(t: Any) -> Quaternion:
    """A transform's world rotation in the viewer's frame, as a core quaternion."""
    w, x, y, z = frames.wxyz(t.rotation)
    return Quaternion(x, y, z, w)
