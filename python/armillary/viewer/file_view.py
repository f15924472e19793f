"""``armillary view FILE``: a glTF (``.gltf``, ``.glb``) or BVH file in the browser viewer.

The file is read once (:func:`load`); every browser tab gets its own :class:`FileView`
(its own clip, time, play/pause), like the demo. Meshes are drawn at their objects (glTF
meshes without a skin, a BVH's bones from :func:`armillary.interop.bvh2gltf.bone_meshes`);
skinned glTF meshes are deformed by the core's linear blend skinning at every frame, and
meshes with morph targets by the clip's ``weights`` channels (morph first, then skin,
glTF 2.0 §3.7.2.2; the file's default weights without a clip). The
scene is in Unity's frame (the readers convert), shown through :mod:`armillary.viewer.frames`
like everything in the viewer, with the world axes labelled at the origin.

Examples
--------
>>> from armillary.viewer.file_view import serve          # doctest: +SKIP
>>> app = serve("capture.bvh", port=0); app.serve_forever()  # doctest: +SKIP
"""

from __future__ import annotations

import os
import threading
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from armillary._core import Matrix4x4
from armillary.interop import bvh, bvh2gltf, gltf
from armillary.interop.animation import Clip, FormatError
from armillary.primitives import Mesh
from armillary.scene import GameObject, Scene
from armillary.viewer import _widgets, frames, framing

__all__ = ["FileView", "Loaded", "load", "serve"]

#: Mesh colour (RGB 0-255): glTF meshes and BVH bones.
MESH_COLOUR = (222, 184, 120)
#: From the content towards the camera (Unity): where Unity's default camera stands,
#: behind (−Z), a little left and above, so that +X is to the right as in Unity.
VIEW_DIRECTION = (-0.45, 0.5, -1.0)
_NO_CLIP = "(no animation)"


@dataclass
class Loaded:
    r"""A file read for viewing (shared by every tab; ``lock`` guards the scene).

    Attributes
    ----------
    name : str
        The file's name.
    scene : Scene
        Unity's frame.
    clips : list of Clip
        The animations with channels.
    static : list of (GameObject, Mesh)
        Meshes drawn at objects (object space).
    skinned : list of GltfMesh
        Skinned meshes and meshes with morph targets (deformed every frame).
    extent : ndarray, shape (8, 3)
        The corners of the bounding box (Unity) of the rest pose and of 9 times of each
        clip, for the camera.
    first_clip : int or None
        The clip a tab opens with: the first that moves anything at those 9 times (a file's
        first clip may hold a pose), else the first; None without clips.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from armillary.viewer.file_view import load
    >>> tmp = tempfile.TemporaryDirectory(); path = pathlib.Path(tmp.name, "take.bvh")
    >>> _ = path.write_text("HIERARCHY\nROOT Hips { OFFSET 0 0 0 CHANNELS 1 Zrotation\n"
    ...     "JOINT Knee { OFFSET 0 -1 0 } }\nMOTION\nFrames: 2\nFrame Time: 0.5\n0\n90\n")
    >>> world, skinned = load(path).pose_at(0, 0.5); tmp.cleanup()
    >>> world[:, :3, 3].round(6) + 0.0, skinned   # the Hips turned: the Knee at x = -1 (Unity)
    (array([[ 0.,  0.,  0.],
           [-1.,  0.,  0.]]), [])
    """

    name: str
    scene: Scene
    clips: list[Clip]
    static: list[tuple[GameObject, Mesh]]
    skinned: list[gltf.GltfMesh]
    extent: npt.NDArray[np.float64]
    first_clip: int | None = None
    lock: threading.RLock = field(default_factory=threading.RLock)

    def pose_at(self, clip: int | None, t: float) -> tuple[Any, list[npt.NDArray[Any]]]:
        """World matrices (n, 4, 4) and the skinned meshes' vertices at time ``t``."""
        with self.lock:
            weights = {}
            if clip is not None:
                self.clips[clip].apply(t)
                weights = self.clips[clip].sample_weights(t)
            world = self.scene.world_matrices()
            skinned = [
                m.skinned_vertices(np.float32, morph_weights=weights.get(m.node))
                for m in self.skinned
            ]
        return world, skinned


def _box(points: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    lo, hi = points.min(axis=0), points.max(axis=0)
    pad = np.maximum(hi - lo, 1e-3 * max(1.0, float(np.abs(points).max()))) * 0.05
    lo, hi = lo - pad, hi + pad
    return np.array(
        [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    )


def load(path: str | os.PathLike[str]) -> Loaded:
    r"""Read ``path`` (``.gltf``, ``.glb`` or ``.bvh``) for viewing.

    Raises
    ------
    FormatError
        An unreadable file, or another extension.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from armillary.viewer.file_view import load
    >>> tmp = tempfile.TemporaryDirectory(); path = pathlib.Path(tmp.name, "take.bvh")
    >>> _ = path.write_text("HIERARCHY\nROOT Hips { OFFSET 0 0 0 CHANNELS 1 Zrotation\n"
    ...     "JOINT Knee { OFFSET 0 -1 0 } }\nMOTION\nFrames: 2\nFrame Time: 0.5\n0\n90\n")
    >>> loaded = load(path); tmp.cleanup()
    >>> loaded.name, [c.name for c in loaded.clips], [m.name for _, m in loaded.static]
    ('take.bvh', ['take'], ['Hips_Bones'])
    """
    path = os.fspath(path)
    name = os.path.basename(path)
    ext = os.path.splitext(path)[1].lower()
    if ext == ".bvh":
        b = bvh.read(path)
        scene, clip, objs = b.to_scene(name=os.path.splitext(name)[0])
        static = list(bvh2gltf.bone_meshes(b, objs).items())
        clips = [clip] if clip.channels else []
        skinned: list[gltf.GltfMesh] = []
    elif ext in (".gltf", ".glb"):
        a = gltf.read(path)
        scene = a.scene
        clips = [c for c in a.clips if c.channels]
        static = []
        for m in a.meshes:
            if m.skin is None and not m.n_targets:
                nrm = m.normals if m.normals is not None else np.zeros_like(m.vertices)
                static.append((m.node, Mesh(m.vertices, nrm, m.triangles.astype(np.int32), m.name)))
        skinned = [m for m in a.meshes if m.skin is not None or m.n_targets]
    else:
        raise FormatError(f"{path}: armillary view opens .gltf, .glb and .bvh files")
    # what the camera must hold: the meshes and objects at the rest pose and at 9 times of
    # every clip (a capture may walk across the room)
    pts = [np.zeros((1, 3))]
    poses: list[tuple[int | None, float]] = [(None, 0.0)]  # (clip index, time)
    for i, clip in enumerate(clips):
        end = max(float(ch.times[-1]) for ch in clip.channels)
        poses += [(i, float(t)) for t in np.linspace(0.0, end, 9)]
    moves = [False] * len(clips)  # whether a clip's poses at those times differ
    first_pose: dict[int, list[npt.NDArray[Any]]] = {}
    for k, t in poses:
        weights = {}
        if k is not None:
            clips[k].apply(t)
            weights = clips[k].sample_weights(t)
        world = scene.world_matrices()
        shown = [world[:, :3, 3], world[:, :3, :3]]
        for go, mesh in static:
            w = world[go.transform.index]
            pts.append(mesh.vertices @ w[:3, :3].T + w[:3, 3])
        for m in skinned:
            v = m.skinned_vertices(morph_weights=weights.get(m.node))
            pts.append(v)
            shown.append(v)
        pts.append(world[:, :3, 3])
        if k is not None:
            ref = first_pose.setdefault(k, shown)
            moves[k] = moves[k] or any(
                not np.allclose(a, b, rtol=0, atol=1e-9) for a, b in zip(ref, shown)
            )
    first = (moves.index(True) if any(moves) else 0) if clips else None
    if first is not None:
        clips[first].apply(0.0)
    return Loaded(name, scene, clips, static, skinned, _box(np.concatenate(pts)), first)


class FileView:
    """One browser tab viewing a :class:`Loaded` file.

    Parameters
    ----------
    client : viser.ClientHandle
    loaded : Loaded

    Attributes
    ----------
    clip : int or None
        The selected animation.
    t : float
        Its time (seconds).
    playing : bool

    Examples
    --------
    >>> from armillary.viewer.app import DemoApp
    >>> from armillary.viewer.file_view import FileView, load
    >>> loaded = load("capture.bvh")                                   # doctest: +SKIP
    >>> app = DemoApp(port=0, view_factory=lambda c: FileView(c, loaded))  # doctest: +SKIP
    >>> view = app.view(); view.select(loaded.clips[0].name)  # a tab is open  # doctest: +SKIP
    >>> view.duration                                                  # doctest: +SKIP
    """

    def __init__(self, client: Any, loaded: Loaded) -> None:
        self.client, self.loaded = client, loaded
        self.lock = threading.RLock()
        self.clip: int | None = loaded.first_clip
        self.t = 0.0
        self.playing = True
        sc, gui = client.scene, client.gui
        sc.set_up_direction("+y")
        size = float(np.ptp(loaded.extent, axis=0).max())
        cell = float(10.0 ** np.floor(np.log10(max(size, 1e-6) / 2)))
        sc.add_grid("/grid", width=40 * cell, height=40 * cell, plane="xz", cell_size=cell)
        axis = 0.25 * size
        _widgets.add_unity_axes(sc, "/axes", length=axis, thickness=0.01 * size)
        for i, tip in enumerate(frames.points(np.eye(3) * axis * 1.1)):
            sc.add_label(f"/axes/label_{i}", "+" + "XYZ"[i], position=tuple(tip))
        gui.configure_theme(control_width="large", show_logo=False, show_share_button=False)
        gui.add_markdown(
            f"**armillary view** — {loaded.name}. Unity's frame: left-handed, +Y up "
            "(the labelled axes at the origin)."
        )
        names = [c.name for c in loaded.clips] or [_NO_CLIP]
        initial = names[self.clip] if self.clip is not None else names[0]
        self.g_clip = gui.add_dropdown("Clip", tuple(names), initial_value=initial)
        self.g_playing = gui.add_checkbox("Playing", self.clip is not None)
        self.g_time = gui.add_slider("Time (s)", 0.0, max(self.duration, 1e-3), 1e-3, 0.0)
        self.g_shown = _widgets.add_readout(gui, "Shown", "")
        self.nodes: list[tuple[Any, Any, int]] = []
        for k, (go, mesh) in enumerate(loaded.static):
            node = sc.add_frame(f"/file/static_{k}", show_axes=False)
            v, f = frames.mesh(mesh)
            m = sc.add_mesh_simple(f"/file/static_{k}/mesh", v, f, color=MESH_COLOUR)
            self.nodes.append((node, m, go.transform.index))
        self.skins = [
            sc.add_mesh_simple(f"/file/skinned_{k}", *frames.mesh(self._mesh(m)), color=MESH_COLOUR)
            for k, m in enumerate(loaded.skinned)
        ]
        self._echo = False
        self.g_clip.on_update(lambda _: self.select(self.g_clip.value))
        self.g_playing.on_update(lambda _: self._set_playing(bool(self.g_playing.value)))
        self.g_time.on_update(lambda _: self._scrub(float(self.g_time.value)))
        self.playing = self.clip is not None
        pos, look = framing.frame(loaded.extent, VIEW_DIRECTION, 40.0)
        client.camera.fov = np.radians(40.0)
        client.camera.position = frames.point(pos)
        client.camera.look_at = frames.point(look)
        self.show()

    @staticmethod
    def _mesh(m: gltf.GltfMesh) -> Mesh:
        nrm = m.normals if m.normals is not None else np.zeros_like(m.vertices)
        return Mesh(m.skinned_vertices(), nrm, m.triangles.astype(np.int32), m.name)

    @property
    def duration(self) -> float:
        """The selected clip's last key time (0 without a clip)."""
        if self.clip is None:
            return 0.0
        ends = [float(c.times[-1]) for c in self.loaded.clips[self.clip].channels]
        return max(ends) if ends else 0.0

    def select(self, name: str) -> None:
        """Show the clip called ``name`` from its start."""
        with self.lock:
            names = [c.name for c in self.loaded.clips]
            self.clip = names.index(name) if name in names else None
            self.t = 0.0
            with self.client.atomic():
                self.g_time.max = max(self.duration, 1e-3)
                self._set_slider(0.0)
            self.show()

    def _set_playing(self, on: bool) -> None:
        with self.lock:
            self.playing = on and self.clip is not None

    def _set_slider(self, t: float) -> None:
        self._echo = True
        try:
            self.g_time.value = round(t, 3)
        finally:
            self._echo = False

    def _scrub(self, t: float) -> None:
        if self._echo:
            return
        with self.lock:
            self.t = min(max(t, 0.0), self.duration)
            self.show()

    def tick(self, dt: float) -> None:
        """Advance the clip by ``dt`` seconds when playing (it loops)."""
        with self.lock:
            if not self.playing or self.clip is None:
                return
            d = self.duration
            self.t = (self.t + dt) % d if d > 0 else 0.0
            self._set_slider(self.t)
            self.show()

    def show(self) -> None:
        """Pose every drawn mesh at the current clip and time."""
        with self.lock:
            world, skinned = self.loaded.pose_at(self.clip, self.t)
            with self.client.atomic():
                for node, mesh, idx in self.nodes:
                    p = frames.pose(Matrix4x4.from_rows(world[idx]))
                    node.position, node.wxyz = p.position, p.wxyz
                    mesh.scale = p.scale
                for h, v in zip(self.skins, skinned):
                    h.vertices = frames.points(v).astype(np.float32)
                clip = "none" if self.clip is None else self.loaded.clips[self.clip].name
                self.g_shown.value = f"{clip} at {self.t:.2f} s"


def serve(path: str | os.PathLike[str], host: str = "127.0.0.1", port: int = 8080) -> Any:
    """A viewer server for ``path``: every tab that connects gets its :class:`FileView`,
    playing the file's first clip that moves (:attr:`Loaded.first_clip`; the ``Clip``
    dropdown picks another).

    Returns
    -------
    armillary.viewer.app.DemoApp
        Started (its ``views`` are the tabs' FileViews; ``serve_forever()`` blocks).

    Examples
    --------
    >>> from armillary.viewer.file_view import serve
    >>> app = serve("capture.bvh", port=0)      # doctest: +SKIP
    >>> print(app.url)                          # doctest: +SKIP
    http://127.0.0.1:...
    >>> app.serve_forever()   # until Ctrl-C    # doctest: +SKIP
    """
    from armillary.viewer.app import DemoApp

    loaded = load(path)
    return DemoApp(host, port, view_factory=lambda client: FileView(client, loaded))
