"""glTF 2.0 export and import (``.gltf`` with embedded or separate buffers, ``.glb``).

Export writes a :class:`~armillary.Scene`'s hierarchy as TRS nodes, each primitive as a
mesh (Unity's default meshes, :mod:`armillary.primitives`) with a plain-colour PBR
material, extra meshes with their morph targets (:class:`~armillary.interop.morph.MorphTargets`),
and :class:`~armillary.interop.Clip` s as animations (STEP, LINEAR, CUBICSPLINE; paths
translation, rotation, scale and weights). Import reads the node hierarchy of one glTF
scene (TRS or ``matrix`` nodes), every translation/rotation/scale/weights animation
channel, the triangle primitives of the meshes the nodes instantiate (positions, normals,
tangents, indices, ``JOINTS_0``/``WEIGHTS_0``, morph targets and their default weights:
:class:`GltfMesh`) and the skins (joints, inverse bind matrices, skeleton root:
:class:`GltfSkin`; skinning by :mod:`armillary.interop.skin`, morphing by
:mod:`armillary.interop.morph`, morph first, then skin); materials and textures are not
read.

Frames. armillary's numbers are in Unity's left-handed frame, glTF's in a right-handed one
(glTF 2.0 specification §3.4 "Coordinate System and Units": +Y up, the asset's front faces
+Z, −X right). The conversion is the x mirror (:data:`armillary.profiles.GLTF_MIRROR`,
``profiles.frame_change("unity", "gltf")``), as Unity's own glTF packages convert (glTFast
4.x, UnityGLTF): points (x, y, z) ↔ (−x, y, z), quaternions (x, y, z, w) ↔ (x, −y, −z, w),
matrices ``S M S`` with ``S = diag(−1, 1, 1)``; triangle winding is reversed so that front
faces stay front faces. ``frame="gltf_z"`` selects the z mirror of older glTFast versions
and UniGLTF/UniVRM instead (docs/conventions-engines.md).

Sampling follows the glTF specification §3.11 "Animations" and Appendix C "Spline
Interpolation": LINEAR rotations slerp, CUBICSPLINE is a Hermite spline whose tangents are
scaled by the key interval, rotations normalised; before the first and after the last key
the end values hold.

Untrusted input: every index, count, offset and stride is checked against the byte
lengths before arrays are made; ``uri`` s may be ``data:`` URIs or relative paths that stay
inside the asset's folder; node cycles and multiple parents are refused; errors are
:class:`~armillary.interop.FormatError` naming the file and the JSON path.
"""

from __future__ import annotations

import base64
import json
import math
import os
import struct
import urllib.parse
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from armillary import primitives, profiles
from armillary._core import Matrix4x4
from armillary.interop.animation import Channel, Clip, FormatError
from armillary.interop.morph import MorphTargets
from armillary.scene import GameObject, Scene

__all__ = ["GltfAsset", "GltfMesh", "GltfSkin", "read", "read_bytes", "write", "to_bytes"]

#: Largest total of decoded buffer bytes and of any accessor (bytes) accepted on import.
MAX_BYTES = 1 << 30
#: Largest accessor without a bufferView (zero-filled, nothing backs its count), in elements.
_MAX_ZERO_ELEMENTS = 1 << 22
_GLB_MAGIC = 0x46546C67
_JSON_CHUNK, _BIN_CHUNK = 0x4E4F534A, 0x004E4942
_COMPONENTS = {5120: ("i1", 1), 5121: ("u1", 1), 5122: ("<i2", 2), 5123: ("<u2", 2)}
_COMPONENTS.update({5125: ("<u4", 4), 5126: ("<f4", 4)})
_TYPES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
_NORMALISE = {5120: 127.0, 5121: 255.0, 5122: 32767.0, 5123: 65535.0}
_INTERP_OUT = {"step": "STEP", "linear": "LINEAR", "cubic": "CUBICSPLINE"}
_INTERP_IN = {v: k for k, v in _INTERP_OUT.items()}
_MESH_COLOUR = (0.9, 0.72, 0.35, 1.0)  # extra meshes (bones): a warm bone colour
_COLOURS = {
    "plane": [0.55, 0.55, 0.55, 1.0],
    "cube": [0.85, 0.25, 0.2, 1.0],
    "sphere": [0.2, 0.45, 0.85, 1.0],
    "capsule": [0.3, 0.7, 0.35, 1.0],
}


def _to_gltf(frame: str) -> Any:
    """Unity → the file's frame (``"gltf"``: the x mirror, ``"gltf_z"``: the z mirror)."""
    if not isinstance(frame, str):
        raise ValueError(f"frame must be a profile name such as 'gltf', got {frame!r}")
    return profiles.frame_change("unity", frame)


# ====================================================================== export
class _Blob:
    """The binary buffer and its bufferViews/accessors while writing."""

    def __init__(self, doc: dict[str, Any]) -> None:
        self.doc = doc
        self.parts: list[bytes] = []
        self.length = 0

    def view(self, data: bytes, target: int | None = None) -> int:
        pad = (-self.length) % 4
        if pad:
            self.parts.append(b"\0" * pad)
            self.length += pad
        bv: dict[str, Any] = {"buffer": 0, "byteOffset": self.length, "byteLength": len(data)}
        if target is not None:
            bv["target"] = target
        self.doc.setdefault("bufferViews", []).append(bv)
        self.parts.append(data)
        self.length += len(data)
        return len(self.doc["bufferViews"]) - 1

    def accessor(
        self, a: npt.NDArray[Any], kind: str, target: int | None = None, minmax: bool = False
    ) -> int:
        if a.dtype == np.uint32:
            ctype = 5125
        else:
            a = a.astype("<f4")
            ctype = 5126
        a = np.ascontiguousarray(a)
        n = a.shape[0]
        acc: dict[str, Any] = {
            "bufferView": self.view(a.tobytes(), target),
            "componentType": ctype,
            "count": int(n),
            "type": kind,
        }
        if minmax:
            flat = a.reshape(n, -1)
            acc["min"] = [float(x) for x in flat.min(axis=0)]
            acc["max"] = [float(x) for x in flat.max(axis=0)]
        self.doc.setdefault("accessors", []).append(acc)
        return len(self.doc["accessors"]) - 1

    def data(self) -> bytes:
        out = b"".join(self.parts)
        return out + b"\0" * ((-len(out)) % 4)


def _mesh(
    blob: _Blob, m: primitives.Mesh, material: int, f: Any, morphs: MorphTargets | None = None
) -> dict[str, Any]:
    """One glTF mesh of ``m`` (Unity's frame and winding) converted by ``f``, with its
    morph targets (glTF 2.0 §3.7.2.2: displacements are directions, converted like
    normals; a target's POSITION accessor must have min and max)."""
    pos = f.points(m.vertices)
    nrm = f.directions(m.normals)
    # the mirror reverses orientation: swap two vertices of each triangle to keep fronts
    tris = m.triangles[:, [0, 2, 1]].astype(np.uint32).reshape(-1)
    prim: dict[str, Any] = {
        "attributes": {
            "POSITION": blob.accessor(pos, "VEC3", 34962, minmax=True),
            "NORMAL": blob.accessor(nrm, "VEC3", 34962),
        },
        "indices": blob.accessor(tris, "SCALAR", 34963),
        "material": material,
        "mode": 4,
    }
    out: dict[str, Any] = {"name": m.name, "primitives": [prim]}
    if morphs is not None:
        targets = []
        for i in range(morphs.count):
            tg = {"POSITION": blob.accessor(f.directions(morphs.positions[i]), "VEC3", 34962, True)}
            if morphs.normals is not None:
                tg["NORMAL"] = blob.accessor(f.directions(morphs.normals[i]), "VEC3", 34962)
            targets.append(tg)
        prim["targets"] = targets
        out["weights"] = [float(x) for x in np.asarray(morphs.weights)]
        if morphs.names:
            out["extras"] = {"targetNames": list(morphs.names)}
    return out


def _channel_arrays(
    c: Channel, bake_fps: float
) -> tuple[npt.NDArray[Any], npt.NDArray[Any], str, Any, Any]:
    """(times, values, interpolation, in, out) in armillary's frame, ready to convert."""
    if c.interpolation != "cubic":
        return c.times, c.values, c.interpolation, None, None
    if c.in_tangents is not None and c.out_tangents is not None:
        return c.times, c.values, "cubic", c.in_tangents, c.out_tangents
    if c.path != "rotation":
        tin, tout = c.track().tangents  # type: ignore[union-attr]
        return c.times, c.values, "cubic", tin, tout
    # squad has no glTF equivalent: bake it to LINEAR samples
    n = max(2, int(math.ceil((c.times[-1] - c.times[0]) * bake_fps)) + 1)
    t = np.linspace(c.times[0], c.times[-1], n)
    return t, c.sample(t), "linear", None, None


def _extra_meshes(scene: Scene, meshes: Any) -> dict[int, primitives.Mesh]:
    """``meshes`` ({GameObject: Mesh}) keyed by transform index, checked."""
    out: dict[int, primitives.Mesh] = {}
    if meshes is None:
        return out
    if not hasattr(meshes, "items"):
        raise ValueError(f"meshes must be a mapping of GameObject to Mesh, got {meshes!r}")
    for go, m in meshes.items():
        if not isinstance(go, GameObject) or go.scene is not scene:
            raise ValueError(f"meshes: {go!r} is not an object of the exported scene")
        if not isinstance(m, primitives.Mesh):
            raise ValueError(f"meshes[{go.name!r}] must be an armillary.primitives.Mesh")
        if go.primitive:
            raise ValueError(f"meshes[{go.name!r}]: the object already draws a {go.primitive}")
        v, tri = np.asarray(m.vertices), np.asarray(m.triangles)
        if v.ndim != 2 or v.shape[1] != 3 or len(v) == 0 or not np.isfinite(v).all():
            raise ValueError(f"meshes[{go.name!r}].vertices must be finite, shape (n, 3)")
        if np.asarray(m.normals).shape != v.shape:
            raise ValueError(f"meshes[{go.name!r}].normals must have the vertices' shape")
        if tri.ndim != 2 or tri.shape[1] != 3 or tri.min() < 0 or tri.max() >= len(v):
            raise ValueError(f"meshes[{go.name!r}].triangles must index the vertices")
        out[go.transform.index] = m
    return out


def _morphs(scene: Scene, morphs: Any, extra: dict[int, primitives.Mesh]) -> dict[int, Any]:
    """``morphs`` ({GameObject: MorphTargets}) keyed by transform index, checked against
    the meshes they displace."""
    out: dict[int, MorphTargets] = {}
    if morphs is None:
        return out
    if not hasattr(morphs, "items"):
        raise ValueError(f"morphs must be a mapping of GameObject to MorphTargets, got {morphs!r}")
    for go, mt in morphs.items():
        if not isinstance(go, GameObject) or go.scene is not scene:
            raise ValueError(f"morphs: {go!r} is not an object of the exported scene")
        if not isinstance(mt, MorphTargets):
            raise ValueError(f"morphs[{go.name!r}] must be an armillary.interop.morph.MorphTargets")
        m = extra.get(go.transform.index)
        if m is None:
            raise ValueError(f"morphs[{go.name!r}]: the object has no mesh in meshes")
        if mt.positions.shape[1] != len(m.vertices):
            raise ValueError(
                f"morphs[{go.name!r}]: {mt.positions.shape[1]} displacements per target for "
                f"mesh {m.name!r}'s {len(m.vertices)} vertices"
            )
        out[go.transform.index] = mt
    return out


def _build(
    scene: Scene,
    clips: list[Clip],
    bake_fps: float,
    frame: str = "gltf",
    extra_meshes: Any = None,
    morphs: Any = None,
) -> tuple[dict[str, Any], _Blob]:
    f = _to_gltf(frame)
    extra = _extra_meshes(scene, extra_meshes)
    morph = _morphs(scene, morphs, extra)
    materials_by_name: dict[str, int] = {}
    doc: dict[str, Any] = {"asset": {"version": "2.0", "generator": "armillary"}}
    blob = _Blob(doc)
    nodes: list[dict[str, Any]] = []
    index: dict[int, int] = {}
    meshes: dict[str, int] = {}
    materials: list[dict[str, Any]] = []
    mesh_list: list[dict[str, Any]] = []

    def add(go: GameObject) -> int:
        t = go.transform
        node: dict[str, Any] = {"name": go.name}
        p = f.points(np.asarray(t.local_position))
        q = f.quats(np.asarray(t.local_rotation))
        s = np.abs(f.basis) @ np.asarray(t.local_scale)
        if np.any(p != 0):
            node["translation"] = [float(x) for x in p]
        if np.any(q != [0, 0, 0, 1]):
            q = q / np.linalg.norm(q)
            node["rotation"] = [float(x) for x in q]
        if np.any(s != 1):
            node["scale"] = [float(x) for x in s]
        if go.primitive:
            if go.primitive not in meshes:
                materials.append(
                    {
                        "name": go.primitive.capitalize(),
                        "pbrMetallicRoughness": {
                            "baseColorFactor": _COLOURS[go.primitive],
                            "metallicFactor": 0.0,
                            "roughnessFactor": 0.8,
                        },
                    }
                )
                mesh_list.append(_mesh(blob, primitives.mesh(go.primitive), len(materials) - 1, f))
                meshes[go.primitive] = len(mesh_list) - 1
            node["mesh"] = meshes[go.primitive]
            node["extras"] = {"armillary": {"primitive": go.primitive}}
        elif t.index in extra:
            if "mesh" not in materials_by_name:
                materials.append(
                    {
                        "name": "Mesh",
                        "pbrMetallicRoughness": {
                            "baseColorFactor": list(_MESH_COLOUR),
                            "metallicFactor": 0.0,
                            "roughnessFactor": 0.7,
                        },
                    }
                )
                materials_by_name["mesh"] = len(materials) - 1
            mesh_list.append(
                _mesh(blob, extra[t.index], materials_by_name["mesh"], f, morph.get(t.index))
            )
            node["mesh"] = len(mesh_list) - 1
        nodes.append(node)
        k = len(nodes) - 1
        index[t.index] = k
        kids = [add(c.game_object) for c in t.children]
        if kids:
            node["children"] = kids
        return k

    roots = [add(r) for r in scene.root_game_objects()]
    doc["scene"] = 0
    doc["scenes"] = [{"name": scene.name, "nodes": roots}]
    doc["nodes"] = nodes
    if mesh_list:
        doc["meshes"] = mesh_list
        doc["materials"] = materials
    anims = []
    for clip in clips:
        samplers: list[dict[str, Any]] = []
        channels: list[dict[str, Any]] = []
        for c in clip.channels:
            ti = c.target.transform.index
            if c.target.scene is not scene or ti not in index:
                raise ValueError(f"channel {c.name!r} targets an object outside the scene")
            if c.path == "weights":
                mt = morph.get(ti)
                if mt is None:
                    # §3.11: a weights channel needs a mesh with morph targets; an imported
                    # scene re-exported without its meshes has none to animate
                    continue
                if c.values.shape[1] != mt.count:
                    raise ValueError(
                        f"channel {c.name!r}: {c.values.shape[1]} weights per key for "
                        f"{mt.count} morph targets"
                    )
            times, vals, interp, tin, tout = _channel_arrays(c, bake_fps)
            conv = {
                "translation": f.points,
                "rotation": f.quats,
                "scale": lambda v: v @ np.abs(f.basis).T,
                "weights": lambda v: v,
            }[c.path]
            vals = conv(np.asarray(vals))
            if interp == "cubic":
                vals = np.stack([conv(np.asarray(tin)), vals, conv(np.asarray(tout))], 1)
                vals = vals.reshape(-1, vals.shape[-1])
            elif c.path == "rotation":
                vals = vals / np.linalg.norm(vals, axis=1, keepdims=True)
            kind = {"rotation": "VEC4", "weights": "SCALAR"}.get(c.path, "VEC3")
            if c.path == "weights":
                # glTF 2.0 §3.11: T scalars per key, key after key (per CUBICSPLINE key:
                # T in-tangents, T values, T out-tangents)
                vals = vals.reshape(-1, 1)
            samplers.append(
                {
                    "input": blob.accessor(np.asarray(times), "SCALAR", minmax=True),
                    "output": blob.accessor(vals, kind),
                    "interpolation": _INTERP_OUT[interp],
                }
            )
            channels.append(
                {"sampler": len(samplers) - 1, "target": {"node": index[ti], "path": c.path}}
            )
        if channels:
            anims.append({"name": clip.name, "samplers": samplers, "channels": channels})
    if anims:
        doc["animations"] = anims
    return doc, blob


def to_bytes(
    scene: Scene,
    clips: Clip | list[Clip] | tuple[Clip, ...] = (),
    *,
    binary: bool = True,
    bake_fps: float = 60.0,
    frame: str = "gltf",
    meshes: Mapping[GameObject, primitives.Mesh] | None = None,
    morphs: Mapping[GameObject, MorphTargets] | None = None,
) -> bytes:
    """The scene (and clips) as a ``.glb`` (``binary=True``) or as a ``.gltf`` JSON with
    the buffer embedded as a base64 data URI (``frame``, ``meshes`` and ``morphs`` as for
    :func:`write`).

    Examples
    --------
    >>> import armillary as am
    >>> from armillary.interop import gltf
    >>> gltf.to_bytes(am.scene.lecture())[:4]
    b'glTF'
    """
    clip_list = [clips] if isinstance(clips, Clip) else list(clips)
    doc, blob = _build(scene, clip_list, bake_fps, frame, meshes, morphs)
    data = blob.data()
    if data:
        doc["buffers"] = [{"byteLength": len(data)}]
    if not binary:
        if data:
            uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
            doc["buffers"][0]["uri"] = uri
        return json.dumps(doc, indent=1).encode()
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * ((-len(js)) % 4)
    chunks = struct.pack("<II", len(js), _JSON_CHUNK) + js
    if data:
        chunks += struct.pack("<II", len(data), _BIN_CHUNK) + data
    return struct.pack("<III", _GLB_MAGIC, 2, 12 + len(chunks)) + chunks


def write(
    path: str | os.PathLike[str],
    scene: Scene,
    clips: Clip | list[Clip] | tuple[Clip, ...] = (),
    *,
    embed: bool = False,
    bake_fps: float = 60.0,
    frame: str = "gltf",
    meshes: Mapping[GameObject, primitives.Mesh] | None = None,
    morphs: Mapping[GameObject, MorphTargets] | None = None,
) -> None:
    """Write ``scene`` and ``clips`` to ``path``.

    Parameters
    ----------
    path : path-like
        ``*.glb`` (binary container) or ``*.gltf`` (JSON; the buffer goes to
        ``<stem>.bin`` beside it unless ``embed=True``, then a base64 data URI).
    scene : Scene
        Objects in Unity's frame; converted to glTF's by the x mirror (``frame``).
    clips : sequence of Clip
        Animations. Cubic rotation channels without tangents (squad) are baked to LINEAR
        at ``bake_fps``; cubic position/scale channels export their tangents
        (CUBICSPLINE).
    embed : bool
        For ``.gltf``: put the buffer in the JSON as a data URI instead of a ``.bin``.
    bake_fps : float
        Sampling rate of baked squad rotation channels, keys per second.
    frame : str
        The profile of the file's numbers: ``"gltf"`` (the default, the x mirror of
        Unity's frame, as glTFast 4.x and UnityGLTF) or ``"gltf_z"`` (the z mirror of older
        glTFast and UniGLTF/UniVRM); see :mod:`armillary.profiles`.
    meshes : mapping of GameObject to primitives.Mesh, optional
        Geometry to draw at objects without a primitive (object space, Unity's frame and
        winding), e.g. :func:`armillary.interop.bvh2gltf.bone_meshes`; one plain-colour
        material is shared by all of them.
    morphs : mapping of GameObject to morph.MorphTargets, optional
        Morph targets of meshes given in ``meshes`` (glTF 2.0 §3.7.2.2: ``targets``,
        ``mesh.weights``, target names as ``mesh.extras.targetNames``); ``"weights"``
        channels of ``clips`` animate them (one weight per target and key). Weights
        channels of objects without morph targets here are left out (a glTF weights
        channel needs a mesh with targets, §3.11).

    Examples
    --------
    >>> import armillary as am, tempfile, os
    >>> from armillary.interop import gltf
    >>> path = os.path.join(tempfile.mkdtemp(), "lecture.gltf")
    >>> gltf.write(path, am.scene.lecture())
    >>> sorted(os.listdir(os.path.dirname(path)))
    ['lecture.bin', 'lecture.gltf']
    """
    path = os.fspath(path)
    if path.lower().endswith(".glb"):
        data = to_bytes(
            scene, clips, binary=True, bake_fps=bake_fps, frame=frame, meshes=meshes, morphs=morphs
        )
    elif path.lower().endswith(".gltf"):
        if embed:
            data = to_bytes(
                scene,
                clips,
                binary=False,
                bake_fps=bake_fps,
                frame=frame,
                meshes=meshes,
                morphs=morphs,
            )
        else:
            clip_list = [clips] if isinstance(clips, Clip) else list(clips)
            doc, blob = _build(scene, clip_list, bake_fps, frame, meshes, morphs)
            raw = blob.data()
            if raw:
                bin_name = os.path.splitext(os.path.basename(path))[0] + ".bin"
                with open(os.path.join(os.path.dirname(path) or ".", bin_name), "wb") as fh:
                    fh.write(raw)
                doc["buffers"] = [{"byteLength": len(raw), "uri": urllib.parse.quote(bin_name)}]
            data = json.dumps(doc, indent=1).encode()
    else:
        raise ValueError(f"path must end in .glb or .gltf, got {path!r}")
    with open(path, "wb") as fh:
        fh.write(data)


# ====================================================================== import
@dataclass
class GltfSkin:
    """A glTF skin (glTF 2.0 §3.7.3), in Unity's frame.

    Attributes
    ----------
    name : str
    joints : list of GameObject
        The joint objects, in the skin's order (``JOINTS_0`` values index this list).
    inverse_bind : ndarray, shape (J, 4, 4)
        The inverse bind matrices (rows), converted like every matrix (``S M S``);
        identities when the file gives none.
    skeleton : GameObject or None
        The ``skeleton`` root node, when given.

    Examples
    --------
    >>> import numpy as np, armillary as am
    >>> from armillary.interop.gltf import GltfSkin
    >>> scene = am.Scene(); hips = scene.create("Hips")
    >>> knee = scene.create("Knee", parent=hips, local_position=(0, -1, 0))
    >>> bind = np.stack([np.eye(4), np.eye(4)]); bind[1, :3, 3] = (0, 1, 0)  # bound at y=-1
    >>> GltfSkin("Legs", [hips, knee], bind).joint_matrices()[1]   # at rest: the identity
    array([[1., 0., 0., 0.],
           [0., 1., 0., 0.],
           [0., 0., 1., 0.],
           [0., 0., 0., 1.]])
    """

    name: str
    joints: list[GameObject]
    inverse_bind: npt.NDArray[np.float64]
    skeleton: GameObject | None = None

    def joint_matrices(self) -> npt.NDArray[np.float64]:
        """``world[j] · inverse_bind[j]`` for the joints' current world matrices (J, 4, 4),
        Unity's frame (glTF 2.0 §3.7.3.1); the core computes both."""
        from armillary.interop import skin

        if not self.joints:
            return np.zeros((0, 4, 4))
        world = self.joints[0].scene.world_matrices()
        w = np.stack([world[j.transform.index] for j in self.joints])
        return skin.joint_matrices(w, self.inverse_bind)


@dataclass
class GltfMesh:
    """One triangle primitive of a glTF mesh, in Unity's frame (positions mirrored like
    every point, triangle winding reversed: :mod:`armillary.primitives`' convention).

    Attributes
    ----------
    name : str
        ``<mesh name>`` or ``<mesh name>/<primitive index>``.
    node : GameObject
        The object whose node instantiates the mesh.
    vertices : ndarray, shape (N, 3)
        ``POSITION``, object space.
    triangles : ndarray of int, shape (M, 3)
        ``indices`` (or ``0 .. N-1``), Unity winding.
    normals : ndarray, shape (N, 3), or None
        ``NORMAL``.
    joints, weights : ndarray, shape (N, 4), or None
        ``JOINTS_0`` (int) and ``WEIGHTS_0`` (normalised to sum 1 where they did not;
        the asset's ``warnings`` say which).
    skin : GltfSkin or None
        The node's skin.
    tangents : ndarray, shape (N, 4), or None
        ``TANGENT`` (xyz mirrored like every direction, w negated: the mirror flips the
        bitangent's handedness).
    morph_positions, morph_normals, morph_tangents : ndarray, shape (T, N, 3), or None
        The ``T`` morph targets' displacements of ``POSITION``, ``NORMAL`` and the
        tangents' xyz (glTF 2.0 §3.7.2.2), Unity's frame; zeros for a target without the
        attribute, None when no target has it.
    morph_weights : ndarray, shape (T,)
        The default weights: ``node.weights``, else ``mesh.weights``, else zeros (empty
        for a mesh without targets).
    target_names : list of str
        ``mesh.extras.targetNames`` when the file gives them, else empty.

    Examples
    --------
    >>> import numpy as np, armillary as am
    >>> from armillary.interop.gltf import GltfMesh
    >>> scene = am.Scene()
    >>> m = GltfMesh("quad", scene.create("q"), np.zeros((3, 3)), np.array([[0, 1, 2]]),
    ...              morph_positions=np.ones((1, 3, 3)), morph_weights=np.zeros(1))
    >>> m.morphed_vertices([0.5])[0]
    array([0.5, 0.5, 0.5])
    """

    name: str
    node: GameObject
    vertices: npt.NDArray[np.float64]
    triangles: npt.NDArray[np.int64]
    normals: npt.NDArray[np.float64] | None = None
    joints: npt.NDArray[np.int64] | None = None
    weights: npt.NDArray[np.float64] | None = None
    skin: GltfSkin | None = None
    tangents: npt.NDArray[np.float64] | None = None
    morph_positions: npt.NDArray[np.float64] | None = None
    morph_normals: npt.NDArray[np.float64] | None = None
    morph_tangents: npt.NDArray[np.float64] | None = None
    morph_weights: npt.NDArray[np.float64] = field(default_factory=lambda: np.zeros(0))
    target_names: list[str] = field(default_factory=list)

    @property
    def n_targets(self) -> int:
        """The number of morph targets ``T`` (0 without)."""
        return len(self.morph_weights)

    def _weights(self, weights: npt.ArrayLike | None) -> npt.NDArray[np.float64]:
        if weights is None:
            return self.morph_weights
        w = np.asarray(weights, dtype=float)
        if w.shape != (self.n_targets,):
            raise ValueError(
                f"weights must have shape ({self.n_targets},) for mesh {self.name!r}'s "
                f"{self.n_targets} morph targets, got {w.shape}"
            )
        return w

    def morphed_vertices(self, weights: npt.ArrayLike | None = None) -> npt.NDArray[np.float64]:
        """``vertices + Σᵢ weights[i] · morph_positions[i]``, object space (N, 3) (glTF 2.0
        §3.7.2.2; :func:`armillary.interop.morph.apply`). ``weights`` (T,) default
        :attr:`morph_weights`; the vertices themselves for a mesh without targets."""
        from armillary.interop import morph

        w = self._weights(weights)
        if self.morph_positions is None:
            return self.vertices
        return morph.apply(self.vertices, self.morph_positions, w)

    def morphed_normals(
        self, weights: npt.ArrayLike | None = None
    ) -> npt.NDArray[np.float64] | None:
        """``normals + Σᵢ weights[i] · morph_normals[i]``, normalised (N, 3); None for a
        mesh without normals."""
        from armillary.interop import morph

        w = self._weights(weights)
        if self.normals is None or self.morph_normals is None:
            return self.normals
        n = morph.apply(self.normals, self.morph_normals, w)
        length = np.linalg.norm(n, axis=1, keepdims=True)
        return np.divide(n, length, out=np.zeros_like(n), where=length > 0)

    def skinned_vertices(
        self, dtype: Any = np.float64, morph_weights: npt.ArrayLike | None = None
    ) -> npt.NDArray[Any]:
        """The vertices morphed (``morph_weights``, default :attr:`morph_weights`), then
        deformed by the skin at the joints' current pose, world space (Unity's frame),
        shape (N, 3); the morphed vertices placed by the node's world matrix when the mesh
        has no skin. glTF 2.0 §3.7.3: a skinned mesh ignores its node's transform, and
        morphing comes first. ``dtype`` float32 or float64 (the core's kernel)."""
        from armillary.interop import skin

        v = self.morphed_vertices(morph_weights)
        if self.skin is None or self.joints is None or self.weights is None:
            m = self.node.scene.world_matrices()[self.node.transform.index][None]
            k = np.zeros((len(v), 1), dtype=np.uint32)
            one = np.ones((len(v), 1))
            return skin.linear_blend_skinning(m, v, k, one, dtype=dtype)
        return skin.linear_blend_skinning(
            self.skin.joint_matrices(), v, self.joints, self.weights, dtype=dtype
        )


@dataclass
class GltfAsset:
    """What :func:`read` returns.

    Attributes
    ----------
    scene : Scene
        The imported hierarchy (Unity's frame).
    clips : list of Clip
        One per glTF animation (translation/rotation/scale/weights channels).
    nodes : list of GameObject or None
        ``nodes[i]`` is the object made from glTF node ``i`` (None for nodes outside the
        imported glTF scene).
    json : dict
        The parsed glTF JSON.
    skipped : list of str
        What was not imported (e.g. ``"meshes[0].primitives[1]: mode 1 (only triangles,
        mode 4, are read)"``).
    meshes : list of GltfMesh
        Every triangle primitive of the meshes the imported nodes instantiate.
    skins : list of GltfSkin
        ``skins[i]`` is glTF skin ``i`` (None when none of its joints was imported).
    warnings : list of str
        What the reader corrected (weights that did not sum to one, normalised).

    Examples
    --------
    >>> import armillary as am
    >>> from armillary.interop import gltf
    >>> asset = gltf.read_bytes(gltf.to_bytes(am.scene.lecture()))
    >>> [go.name for go in asset.nodes], asset.json["asset"]["version"]
    (['Plane', 'Capsule', 'Cube', 'Sphere'], '2.0')
    >>> [m.name for m in asset.meshes], asset.clips, asset.skipped
    (['Plane', 'Capsule', 'Cube', 'Sphere'], [], [])
    """

    scene: Scene
    clips: list[Clip]
    nodes: list[GameObject | None]
    json: dict[str, Any]
    skipped: list[str] = field(default_factory=list)
    meshes: list[GltfMesh] = field(default_factory=list)
    skins: list[GltfSkin | None] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


class _Reader:
    def __init__(self, name: str, folder: str | None) -> None:
        self.name = name
        self.folder = folder
        self.buffers: dict[int, bytes] = {}
        self.total = 0

    def err(self, where: str, what: str) -> FormatError:
        return FormatError(f"{self.name}: {where}: {what}")

    # ---- typed JSON access
    def get(self, obj: Any, key: str, where: str, kind: Any, default: Any = ...) -> Any:
        if not isinstance(obj, dict):
            raise self.err(where, "must be an object")
        if key not in obj:
            if default is ...:
                raise self.err(f"{where}.{key}", "is required")
            return default
        v = obj[key]
        if kind is int:
            ok = isinstance(v, int) and not isinstance(v, bool)
        elif kind is float:
            ok = isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
        else:
            ok = isinstance(v, kind)
        if not ok:
            raise self.err(f"{where}.{key}", f"must be {getattr(kind, '__name__', kind)}")
        return v

    def index(self, obj: Any, key: str, where: str, array: list[Any], default: Any = ...) -> Any:
        i = self.get(obj, key, where, int, default)
        if i is None or i is default:
            return i
        if not 0 <= i < len(array):
            raise self.err(f"{where}.{key}", f"index {i} out of range (0..{len(array) - 1})")
        return i

    def floats(self, obj: Any, key: str, where: str, n: int, default: list[float]) -> Any:
        v = self.get(obj, key, where, list, None)
        if v is None:
            return np.asarray(default, dtype=float)
        if len(v) != n or not all(
            isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in v
        ):
            raise self.err(f"{where}.{key}", f"must be {n} finite numbers")
        return np.asarray(v, dtype=float)

    # ---- buffers
    def buffer(self, doc: dict[str, Any], i: int, glb_bin: bytes | None) -> bytes:
        if i in self.buffers:
            return self.buffers[i]
        where = f"buffers[{i}]"
        b = doc["buffers"][i]
        length = self.get(b, "byteLength", where, int)
        if length < 0:
            raise self.err(f"{where}.byteLength", "must be >= 0")
        uri = self.get(b, "uri", where, str, None)
        if uri is None:
            if i != 0 or glb_bin is None:
                raise self.err(where, "has no uri and there is no GLB binary chunk")
            data = glb_bin
        elif uri.startswith("data:"):
            head, sep, payload = uri.partition(",")
            if not sep or not head.endswith(";base64"):
                raise self.err(f"{where}.uri", "data URIs must be base64")
            if len(payload) > 4 * (MAX_BYTES // 3) + 4:
                raise self.err(f"{where}.uri", "data URI too large")
            try:
                data = base64.b64decode(payload, validate=True)
            except (ValueError, TypeError) as e:
                raise self.err(f"{where}.uri", f"bad base64 ({e})") from None
        else:
            data = self.external(uri, f"{where}.uri", length)
        if len(data) < length:
            raise self.err(where, f"byteLength {length} but only {len(data)} bytes of data")
        self.total += length
        if self.total > MAX_BYTES:
            raise self.err(where, f"buffers exceed {MAX_BYTES} bytes")
        self.buffers[i] = data[:length]
        return self.buffers[i]

    def external(self, uri: str, where: str, length: int) -> bytes:
        if self.folder is None:
            raise self.err(where, "external files cannot be read from bytes without a folder")
        rel = urllib.parse.unquote(uri)
        parsed = urllib.parse.urlparse(uri)
        if parsed.scheme or parsed.netloc or rel.startswith(("/", "\\")) or os.path.isabs(rel):
            raise self.err(where, f"{uri!r} is not a relative path inside the asset's folder")
        parts = rel.replace("\\", "/").split("/")
        if ".." in parts or "\0" in rel:
            raise self.err(where, f"{uri!r} leaves the asset's folder")
        root = os.path.realpath(self.folder)
        full = os.path.realpath(os.path.join(root, *parts))
        if os.path.commonpath([root, full]) != root:
            raise self.err(where, f"{uri!r} resolves outside the asset's folder")
        try:
            size = os.path.getsize(full)
            if size > MAX_BYTES or length > MAX_BYTES:
                raise self.err(where, f"{uri!r} is larger than {MAX_BYTES} bytes")
            with open(full, "rb") as fh:
                return fh.read(length)
        except OSError as e:
            raise self.err(where, f"cannot read {uri!r}: {e.strerror}") from None

    def accessor(self, doc: dict[str, Any], i: int, glb_bin: bytes | None) -> npt.NDArray[Any]:
        """Accessor ``i`` as a float64 array (count, k) (normalised integers scaled)."""
        where = f"accessors[{i}]"
        a = doc["accessors"][i]
        ctype = self.get(a, "componentType", where, int)
        if ctype not in _COMPONENTS:
            raise self.err(f"{where}.componentType", f"unknown component type {ctype}")
        kind = self.get(a, "type", where, str)
        if kind not in _TYPES:
            raise self.err(f"{where}.type", f"unknown type {kind!r}")
        count = self.get(a, "count", where, int)
        if count < 1:
            raise self.err(f"{where}.count", "must be >= 1")
        if "sparse" in a:
            raise self.err(f"{where}.sparse", "sparse accessors are not supported")
        dt, size = _COMPONENTS[ctype]
        k = _TYPES[kind]
        elem = size * k
        if count * elem > MAX_BYTES:
            raise self.err(f"{where}.count", f"{count} elements exceed {MAX_BYTES} bytes")
        norm = self.get(a, "normalized", where, bool, False)
        bvi = self.index(a, "bufferView", where, doc.get("bufferViews") or [], None)
        if bvi is None:
            # zero-filled (glTF specification §3.6.2.3); bounded: no byte length backs the count
            if count * k > _MAX_ZERO_ELEMENTS:
                raise self.err(f"{where}.count", f"{count} elements without a bufferView")
            out = np.zeros((count, k))
        else:
            vw = f"bufferViews[{bvi}]"
            bv = doc["bufferViews"][bvi]
            bi = self.index(bv, "buffer", vw, doc.get("buffers") or [])
            data = self.buffer(doc, bi, glb_bin)
            voff = self.get(bv, "byteOffset", vw, int, 0)
            vlen = self.get(bv, "byteLength", vw, int)
            stride = self.get(bv, "byteStride", vw, int, 0) or elem
            aoff = self.get(a, "byteOffset", where, int, 0)
            if voff < 0 or vlen < 0 or aoff < 0 or voff + vlen > len(data):
                raise self.err(vw, f"[{voff}, {voff}+{vlen}) is outside buffer {bi}")
            if stride < elem or stride > 252 and "byteStride" in bv:
                raise self.err(f"{vw}.byteStride", f"{stride} is invalid for {elem}-byte items")
            need = aoff + stride * (count - 1) + elem
            if need > vlen:
                raise self.err(where, f"needs {need} bytes but bufferView {bvi} has {vlen}")
            if aoff % size or (voff + aoff) % size:
                raise self.err(f"{where}.byteOffset", "is not aligned to the component size")
            raw = np.ndarray(
                (count, k),
                dtype=np.dtype(dt),
                buffer=data,
                offset=voff + aoff,
                strides=(stride, size),
            )
            out = raw.astype(float)
        if norm:
            if ctype not in _NORMALISE:
                raise self.err(f"{where}.normalized", "only integer components can be normalized")
            out = np.maximum(out / _NORMALISE[ctype], -1.0)
        if not np.isfinite(out).all():
            raise self.err(where, "contains NaN or infinity")
        return out


def _read_skins(
    r: _Reader, doc: dict[str, Any], glb_bin: bytes | None, made: list[Any], f: Any
) -> list[GltfSkin | None]:
    out: list[GltfSkin | None] = []
    accs = doc.get("accessors", [])
    nodes = doc.get("nodes", [])
    for si, sk in enumerate(r.get(doc, "skins", "$", list, [])):
        w = f"skins[{si}]"
        js = r.get(sk, "joints", w, list)
        if not js:
            raise r.err(f"{w}.joints", "must list at least one joint")
        idx = []
        for k, j in enumerate(js):
            if not isinstance(j, int) or isinstance(j, bool) or not 0 <= j < len(nodes):
                raise r.err(f"{w}.joints[{k}]", f"{j!r} is not a node index")
            idx.append(j)
        if len(set(idx)) != len(idx):
            raise r.err(f"{w}.joints", "lists a node twice")
        ai = r.index(sk, "inverseBindMatrices", w, accs, None)
        if ai is None:
            ibm = np.tile(np.eye(4), (len(idx), 1, 1))
        else:
            a = r.accessor(doc, ai, glb_bin)
            if accs[ai].get("type") != "MAT4":
                raise r.err(f"{w}.inverseBindMatrices", "must be a MAT4 accessor")
            if len(a) != len(idx):
                raise r.err(
                    f"{w}.inverseBindMatrices",
                    f"{len(a)} matrices for {len(idx)} joints",
                )
            ibm = a.reshape(-1, 4, 4).transpose(0, 2, 1)  # column-major -> rows
            if np.any(np.abs(ibm[:, 3] - [0, 0, 0, 1]) > 1e-6):
                raise r.err(f"{w}.inverseBindMatrices", "are not affine (last row 0 0 0 1)")
            ibm = ibm.copy()
            ibm[:, 3] = [0, 0, 0, 1]
        skel = r.index(sk, "skeleton", w, nodes, None)
        objs = [made[j] for j in idx]
        if any(o is None for o in objs):
            out.append(None)  # joints outside the imported scene
            continue
        out.append(
            GltfSkin(
                r.get(sk, "name", w, str, f"skin{si}"),
                objs,
                f.matrices4(ibm),
                made[skel] if skel is not None else None,
            )
        )
    return out


def _read_meshes(
    r: _Reader,
    doc: dict[str, Any],
    glb_bin: bytes | None,
    made: list[Any],
    skins: list[GltfSkin | None],
    f: Any,
    skipped: list[str],
    warnings: list[str],
) -> list[GltfMesh]:
    from armillary.interop import skin as skin_mod

    out: list[GltfMesh] = []
    meshes_js = r.get(doc, "meshes", "$", list, [])
    accs = doc.get("accessors", [])
    for ni, nd in enumerate(doc.get("nodes", [])):
        if made[ni] is None or "mesh" not in nd:
            continue
        w = f"nodes[{ni}]"
        mi = r.index(nd, "mesh", w, meshes_js)
        si = r.index(nd, "skin", w, skins, None)
        sk = skins[si] if si is not None else None
        mesh = meshes_js[mi]
        mw = f"meshes[{mi}]"
        prims = r.get(mesh, "primitives", mw, list)
        mname = r.get(mesh, "name", mw, str, f"mesh{mi}")
        n_targets, default_w, names = _morph_header(r, mesh, mw, mname, nd, w)
        for pi, pr in enumerate(prims):
            pw = f"{mw}.primitives[{pi}]"
            mode = r.get(pr, "mode", pw, int, 4)
            attrs = r.get(pr, "attributes", pw, dict)
            if mode != 4:
                skipped.append(f"{pw}: mode {mode} (only triangles, mode 4, are read)")
                continue
            if "POSITION" not in attrs:
                skipped.append(f"{pw}: no POSITION")
                continue

            def attr(key: str, k: int, attrs: Any = attrs, pw: str = pw) -> Any:
                ai = r.index(attrs, key, f"{pw}.attributes", accs, None)
                if ai is None:
                    return None
                a = r.accessor(doc, ai, glb_bin)
                if a.shape[1] != k:
                    raise r.err(f"{pw}.attributes.{key}", f"must have {k} components")
                return a

            pos = attr("POSITION", 3)
            n = len(pos)
            nrm = attr("NORMAL", 3)
            if nrm is not None and len(nrm) != n:
                raise r.err(f"{pw}.attributes.NORMAL", f"{len(nrm)} normals for {n} vertices")
            ii = r.index(pr, "indices", pw, accs, None)
            if ii is None:
                if n % 3:
                    raise r.err(pw, f"{n} vertices without indices are not whole triangles")
                tri = np.arange(n).reshape(-1, 3)
            else:
                ia = r.accessor(doc, ii, glb_bin)
                if accs[ii].get("type") != "SCALAR" or accs[ii].get("componentType") not in (
                    5121,
                    5123,
                    5125,
                ):
                    raise r.err(f"{pw}.indices", "must be a SCALAR of unsigned integers")
                if len(ia) % 3:
                    raise r.err(f"{pw}.indices", f"{len(ia)} indices are not whole triangles")
                if len(ia) and ia.max() >= n:
                    raise r.err(f"{pw}.indices", f"index {int(ia.max())} out of range (0..{n - 1})")
                tri = ia.astype(np.int64).reshape(-1, 3)
            joints = weights = None
            if "JOINTS_0" in attrs or "WEIGHTS_0" in attrs:
                joints, weights = attr("JOINTS_0", 4), attr("WEIGHTS_0", 4)
                if joints is None or weights is None:
                    raise r.err(f"{pw}.attributes", "JOINTS_0 and WEIGHTS_0 come together")
                if len(joints) != n or len(weights) != n:
                    raise r.err(
                        f"{pw}.attributes", "JOINTS_0/WEIGHTS_0 counts differ from POSITION"
                    )
                if sk is None and si is None:
                    skipped.append(f"{pw}: JOINTS_0/WEIGHTS_0 on a node without a skin")
                    joints = weights = None
                else:
                    nj = len(sk.joints) if sk is not None else len(doc["skins"][si]["joints"])
                    used = joints[weights > 0]
                    if used.size and used.max() >= nj:
                        raise r.err(
                            f"{pw}.attributes.JOINTS_0",
                            f"joint {int(used.max())} out of range (skin has {nj} joints)",
                        )
                    try:
                        weights, fixed = skin_mod.normalise_weights(weights)
                    except ValueError as e:
                        raise r.err(f"{pw}.attributes.WEIGHTS_0", str(e)) from None
                    if fixed.size:
                        warnings.append(
                            f"{pw}.attributes.WEIGHTS_0: {fixed.size} vertices' weights did "
                            f"not sum to 1 (first: vertex {int(fixed[0])}); normalised"
                        )
                    # a joint with zero weight may hold any index: point it at joint 0
                    joints = np.where(weights > 0, joints, 0).astype(np.int64)
            tan = attr("TANGENT", 4)
            if tan is not None and len(tan) != n:
                raise r.err(f"{pw}.attributes.TANGENT", f"{len(tan)} tangents for {n} vertices")
            if tan is not None:
                # xyz is a direction; w (±1) is the bitangent's sign, cross(N, T)·w: a mirror
                # turns cross(SN, ST) into −S·cross(N, T), so w changes sign
                tan = np.column_stack([f.directions(tan[:, :3]), -tan[:, 3]])
            dp, dn, dt = _read_targets(r, doc, glb_bin, pr, pw, mname, n, n_targets, f)
            out.append(
                GltfMesh(
                    mname if len(prims) == 1 else f"{mname}/{pi}",
                    made[ni],
                    f.points(pos),
                    tri[:, [0, 2, 1]],  # the mirror reverses orientation
                    f.directions(nrm) if nrm is not None else None,
                    joints,
                    weights,
                    sk,
                    tangents=tan,
                    morph_positions=dp,
                    morph_normals=dn,
                    morph_tangents=dt,
                    morph_weights=default_w.copy(),
                    target_names=list(names),
                )
            )
    return out


def _morph_header(
    r: _Reader, mesh: Any, mw: str, mname: str, nd: Any, nw: str
) -> tuple[int, npt.NDArray[np.float64], list[str]]:
    """(target count, default weights, target names) of a mesh instantiated by node ``nd``.

    glTF 2.0 §3.7.2.2 "Morph Targets": all primitives have the same number of targets;
    ``mesh.weights`` and ``node.weights`` (which overrides it) hold one weight per target.
    """
    prims = mesh.get("primitives", [])
    counts = []
    for pi, pr in enumerate(prims):
        tg = r.get(pr, "targets", f"{mw}.primitives[{pi}]", list, [])
        counts.append(len(tg))
    t = counts[0] if counts else 0
    for pi, c in enumerate(counts):
        if c != t:
            raise r.err(
                f"{mw}.primitives[{pi}].targets",
                f"mesh {mname!r}: {c} morph targets, but primitive 0 has {t} (every primitive "
                "of a mesh must have the same number)",
            )
    weights = np.zeros(t)
    for obj, where, whose in ((mesh, mw, "mesh.weights"), (nd, nw, "node.weights")):
        if "weights" not in obj:
            continue
        v = r.get(obj, "weights", where, list)
        if not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v) or not all(
            math.isfinite(x) for x in v
        ):
            raise r.err(f"{where}.weights", f"mesh {mname!r}: must be finite numbers")
        if len(v) != t:
            raise r.err(
                f"{where}.weights",
                f"mesh {mname!r}: {len(v)} weights ({whose}) for {t} morph targets",
            )
        weights = np.asarray(v, dtype=float)
    names: list[str] = []
    extras = mesh.get("extras")
    tn = extras.get("targetNames") if isinstance(extras, dict) else None
    if isinstance(tn, list) and len(tn) == t and all(isinstance(x, str) for x in tn):
        names = list(tn)  # not in the specification; the convention Blender and three.js use
    return t, weights, names


def _read_targets(
    r: _Reader,
    doc: dict[str, Any],
    glb_bin: bytes | None,
    pr: Any,
    pw: str,
    mname: str,
    n: int,
    t: int,
    f: Any,
) -> tuple[Any, Any, Any]:
    """A primitive's morph target displacements (T, N, 3) of POSITION, NORMAL, TANGENT, each
    None when no target has it (zeros for the targets that lack it). glTF 2.0 §3.7.2.2:
    they are VEC3 floats (or normalised integers), one per vertex; tangent displacements
    have no w."""
    if not t:
        return None, None, None
    accs = doc.get("accessors", [])
    out: dict[str, Any] = {}
    for ti, tg in enumerate(pr["targets"]):
        tw = f"{pw}.targets[{ti}]"
        if not isinstance(tg, dict):
            raise r.err(tw, f"mesh {mname!r}: a morph target must be an object")
        for key in ("POSITION", "NORMAL", "TANGENT"):
            ai = r.index(tg, key, tw, accs, None)
            if ai is None:
                continue
            a = r.accessor(doc, ai, glb_bin)
            if a.shape[1] != 3:
                raise r.err(f"{tw}.{key}", f"mesh {mname!r}: must be VEC3 displacements")
            if len(a) != n:
                raise r.err(
                    f"{tw}.{key}",
                    f"mesh {mname!r}: {len(a)} displacements for the primitive's {n} vertices",
                )
            out.setdefault(key, np.zeros((t, n, 3)))[ti] = f.directions(a)
    return out.get("POSITION"), out.get("NORMAL"), out.get("TANGENT")


def _parse_glb(name: str, data: bytes) -> tuple[Any, bytes | None]:
    if len(data) < 20:
        raise FormatError(f"{name}: GLB: shorter than its 12-byte header and a chunk header")
    magic, version, length = struct.unpack_from("<III", data, 0)
    if magic != _GLB_MAGIC:
        raise FormatError(f"{name}: GLB: bad magic")
    if version != 2:
        raise FormatError(f"{name}: GLB: version {version}, expected 2")
    if length > len(data) or length < 20:
        raise FormatError(f"{name}: GLB: header length {length} but file has {len(data)} bytes")
    off, js, binary = 12, None, None
    while off + 8 <= length:
        clen, ctype = struct.unpack_from("<II", data, off)
        off += 8
        if clen > length - off:
            raise FormatError(f"{name}: GLB: chunk at byte {off - 8} runs past the end")
        chunk = data[off : off + clen]
        off += clen
        if ctype == _JSON_CHUNK and js is None:
            js = chunk
        elif ctype == _BIN_CHUNK and binary is None and js is not None:
            binary = chunk
    if js is None:
        raise FormatError(f"{name}: GLB: no JSON chunk")
    return _parse_json(name, js), binary


def _parse_json(name: str, raw: bytes) -> Any:
    try:
        return json.loads(raw.decode("utf-8"))
    except (ValueError, RecursionError) as e:  # JSONDecodeError, bad UTF-8, >4300-digit ints
        raise FormatError(f"{name}: not valid JSON: {e}") from None


def read_bytes(
    data: bytes, name: str = "<bytes>", folder: str | None = None, *, frame: str = "gltf"
) -> GltfAsset:
    """Import glTF from bytes (GLB or JSON). External buffers are read from ``folder``
    (and only from inside it); ``None`` allows data URIs and the GLB chunk only.
    ``frame`` is the profile of the file's numbers (:func:`read`).

    Examples
    --------
    >>> import armillary as am
    >>> from armillary.interop import gltf
    >>> scene = am.Scene("Demo"); scene.create("Box", local_position=(1, 2, 3))
    GameObject(...)
    >>> asset = gltf.read_bytes(gltf.to_bytes(scene, binary=False), name="demo.gltf")
    >>> asset.scene.name, asset.nodes[0].transform.local_position
    ('Demo', Vector3(1.0, 2.0, 3.0))
    """
    f = _to_gltf(frame).inverse()
    if data[:4] == b"glTF":
        doc, glb_bin = _parse_glb(name, data)
    else:
        doc, glb_bin = _parse_json(name, data), None
    r = _Reader(name, folder)
    if not isinstance(doc, dict):
        raise r.err("$", "the top level must be an object")
    asset = r.get(doc, "asset", "$", dict)
    version = r.get(asset, "version", "asset", str)
    if not version.startswith("2."):
        raise r.err("asset.version", f"{version!r} is not glTF 2.x")
    for key in ("nodes", "scenes", "accessors", "bufferViews", "buffers", "animations", "meshes"):
        r.get(doc, key, "$", list, [])
    nodes_js = doc.get("nodes", [])
    n = len(nodes_js)

    # ---- hierarchy: every node has at most one parent; no cycles
    parent = [-1] * n
    children: list[list[int]] = []
    for i, nd in enumerate(nodes_js):
        w = f"nodes[{i}]"
        kids = r.get(nd, "children", w, list, [])
        out = []
        for j, c in enumerate(kids):
            if not isinstance(c, int) or isinstance(c, bool) or not 0 <= c < n:
                raise r.err(f"{w}.children[{j}]", f"{c!r} is not a node index")
            if c == i:
                raise r.err(f"{w}.children[{j}]", "a node cannot be its own child (cycle)")
            if parent[c] != -1:
                raise r.err(f"{w}.children[{j}]", f"node {c} already has parent {parent[c]}")
            parent[c] = i
            out.append(c)
        children.append(out)
    # cycles: nodes whose parent chain never reaches a root
    depth_ok = [False] * n
    for i in range(n):
        chain, seen, j = [], set(), i
        while j != -1 and not depth_ok[j]:
            if j in seen:
                raise r.err(f"nodes[{i}]", "the node graph has a cycle")
            seen.add(j)
            chain.append(j)
            j = parent[j]
        for c in chain:
            depth_ok[c] = True

    scenes = doc.get("scenes", [])
    si = r.index(doc, "scene", "$", scenes, None)
    if si is None and scenes:
        si = 0
    if si is not None:
        roots = []
        for j, x in enumerate(r.get(scenes[si], "nodes", f"scenes[{si}]", list, [])):
            if not isinstance(x, int) or isinstance(x, bool) or not 0 <= x < n:
                raise r.err(f"scenes[{si}].nodes[{j}]", f"{x!r} is not a node index")
            if parent[x] != -1:
                raise r.err(f"scenes[{si}].nodes[{j}]", f"node {x} is not a root")
            roots.append(x)
        scene_name = r.get(scenes[si], "name", f"scenes[{si}]", str, "Scene")
    else:
        roots = [i for i in range(n) if parent[i] == -1]
        scene_name = "Scene"
    # ---- build the scene (Unity frame)
    scene = Scene(scene_name)
    made: list[GameObject | None] = [None] * n

    def local_trs(i: int) -> tuple[Any, Any, Any]:
        w = f"nodes[{i}]"
        nd = nodes_js[i]
        if "matrix" in nd:
            m = r.floats(nd, "matrix", w, 16, [])
            if any(k in nd for k in ("translation", "rotation", "scale")):
                raise r.err(w, "has both matrix and translation/rotation/scale")
            rows = m.reshape(4, 4).T  # glTF stores column-major
            if np.any(rows[3] != [0, 0, 0, 1]):
                raise r.err(f"{w}.matrix", "is not affine (last row must be 0, 0, 0, 1)")
            mu = f.matrices4(rows)
            try:
                d = Matrix4x4.from_rows(mu).decompose()
            except ValueError as e:
                raise r.err(f"{w}.matrix", f"cannot be decomposed: {e}") from None
            t, q, s = np.asarray(d.translation), np.asarray(d.rotation), np.asarray(d.scale)
            if np.abs(np.asarray(d.shear)).max() > 1e-6:
                raise r.err(f"{w}.matrix", "has shear, which a node TRS cannot hold")
            return t, q, s
        t = r.floats(nd, "translation", w, 3, [0, 0, 0])
        q = r.floats(nd, "rotation", w, 4, [0, 0, 0, 1])
        s = r.floats(nd, "scale", w, 3, [1, 1, 1])
        if np.linalg.norm(q) < 1e-6:
            raise r.err(f"{w}.rotation", "is not a unit quaternion")
        return f.points(t), f.quats(q / np.linalg.norm(q)), np.abs(f.basis) @ s

    def build(i: int, par: GameObject | None) -> GameObject:
        w = f"nodes[{i}]"
        nd = nodes_js[i]
        name = r.get(nd, "name", w, str, f"node{i}")
        prim = None
        extras = nd.get("extras")
        if isinstance(extras, dict) and isinstance(extras.get("armillary"), dict):
            p = extras["armillary"].get("primitive")
            if p in _COLOURS:
                prim = p
        t, q, s = local_trs(i)
        return scene.create(
            name, parent=par, primitive=prim, local_position=t, local_rotation=q, local_scale=s
        )

    todo: list[tuple[int, GameObject | None]] = [(x, None) for x in reversed(roots)]
    while todo:  # depth-first, iterative (deep hierarchies must not overflow the stack)
        i, par = todo.pop()
        made[i] = build(i, par)
        todo.extend((c, made[i]) for c in reversed(children[i]))

    # ---- skins and meshes (glTF 2.0 §3.7.2 "Meshes", §3.7.3 "Skins")
    skipped: list[str] = []
    warnings: list[str] = []
    skins = _read_skins(r, doc, glb_bin, made, f)
    meshes = _read_meshes(r, doc, glb_bin, made, skins, f, skipped, warnings)
    targets_of: dict[int, int] = {}  # node -> the morph target count of its mesh
    for ni, nd in enumerate(nodes_js):
        mi = nd.get("mesh") if isinstance(nd, dict) else None
        if made[ni] is not None and isinstance(mi, int) and not isinstance(mi, bool):
            prims = doc["meshes"][mi].get("primitives") or [{}]
            targets_of[ni] = len(prims[0].get("targets") or [])

    # ---- animations
    clips = []
    for ai, an in enumerate(doc.get("animations", [])):
        w = f"animations[{ai}]"
        samplers = r.get(an, "samplers", w, list)
        clip = Clip(r.get(an, "name", w, str, f"animation{ai}"))
        for ci, ch in enumerate(r.get(an, "channels", w, list)):
            cw = f"{w}.channels[{ci}]"
            smi = r.index(ch, "sampler", cw, samplers)
            tgt = r.get(ch, "target", cw, dict)
            path = r.get(tgt, "path", f"{cw}.target", str)
            node = r.index(tgt, "node", f"{cw}.target", nodes_js, None)
            if path not in ("translation", "rotation", "scale", "weights"):
                skipped.append(f"{cw}: path {path!r}")
                continue
            if node is None or made[node] is None:
                skipped.append(f"{cw}: node outside the imported scene")
                continue
            if path == "weights":
                # glTF 2.0 §3.11: the node's mesh must have morph targets, one weight each
                nt = targets_of.get(node, 0)
                if not nt:
                    raise r.err(
                        f"{cw}.target",
                        f"animates the weights of node {node}, whose mesh has no morph targets",
                    )
            sw = f"{w}.samplers[{smi}]"
            sm = samplers[smi]
            accs = doc.get("accessors", [])
            inp = r.accessor(doc, r.index(sm, "input", sw, accs), glb_bin)
            outp = r.accessor(doc, r.index(sm, "output", sw, accs), glb_bin)
            interp = r.get(sm, "interpolation", sw, str, "LINEAR")
            if interp not in _INTERP_IN:
                raise r.err(f"{sw}.interpolation", f"unknown interpolation {interp!r}")
            if inp.shape[1] != 1:
                raise r.err(f"{sw}.input", "must be SCALAR")
            times = inp[:, 0]
            if np.any(np.diff(times) <= 0):
                raise r.err(f"{sw}.input", "key times must be strictly increasing")
            m = 3 if interp == "CUBICSPLINE" else 1
            if path == "weights":
                # §3.11: a SCALAR output of T weights per key (CUBICSPLINE: in-tangents,
                # values, out-tangents, T each, per key), read as (keys·m·T, 1) -> (keys·m, T)
                if outp.shape[1] != 1:
                    raise r.err(f"{sw}.output", "must be SCALAR for weights")
                if outp.shape[0] != m * len(times) * nt:
                    raise r.err(
                        f"{sw}.output",
                        f"{outp.shape[0]} weights for {len(times)} keys of node {node}'s "
                        f"{nt} morph targets ({interp} needs {m * nt} per key)",
                    )
                outp = outp.reshape(m * len(times), nt)
                k = nt
            else:
                k = 4 if path == "rotation" else 3
                if outp.shape[1] != k:
                    raise r.err(f"{sw}.output", f"must have {k} components for {path}")
                if outp.shape[0] != m * len(times):
                    raise r.err(
                        f"{sw}.output",
                        f"{outp.shape[0]} values for {len(times)} keys "
                        f"({interp} needs {m} per key)",
                    )
            conv = {
                "translation": f.points,
                "rotation": f.quats,
                "scale": lambda v: v @ np.abs(f.basis).T,
                "weights": lambda v: v,  # weights are numbers, not geometry: no frame change
            }[path]
            o = outp.reshape(len(times), m, k)
            tin = tout = None
            if m == 3:
                tin, vals, tout = conv(o[:, 0]), conv(o[:, 1]), conv(o[:, 2])
            else:
                vals = conv(o[:, 0])
            if path == "rotation" and np.any(np.linalg.norm(vals, axis=1) < 1e-6):
                raise r.err(f"{sw}.output", "contains a zero quaternion")
            try:
                chan = Channel(made[node], path, times, vals, _INTERP_IN[interp], tin, tout)
                chan.track()
            except ValueError as e:
                raise r.err(sw, str(e)) from None
            clip.channels.append(chan)
        clips.append(clip)
    return GltfAsset(scene, clips, made, doc, skipped, meshes, skins, warnings)


def read(path: str | os.PathLike[str], *, frame: str = "gltf") -> GltfAsset:
    """Import a ``.gltf`` or ``.glb`` file (external buffers from its own folder only).

    Parameters
    ----------
    path : path-like
        The ``.gltf`` or ``.glb`` file.
    frame : str
        The profile of the file's numbers, converted to Unity's frame: ``"gltf"`` (the x
        mirror, glTFast 4.x and UnityGLTF) or ``"gltf_z"`` (the z mirror, older glTFast,
        UniGLTF/UniVRM).

    Returns
    -------
    GltfAsset

    Examples
    --------
    >>> import os, tempfile, armillary as am
    >>> from armillary.interop import gltf
    >>> tmp = tempfile.TemporaryDirectory(); path = os.path.join(tmp.name, "lecture.gltf")
    >>> gltf.write(path, am.scene.lecture())   # lecture.gltf and its lecture.bin
    >>> asset = gltf.read(path); tmp.cleanup()
    >>> [go.name for go in asset.scene.root_game_objects()], len(asset.meshes)
    (['Plane', 'Capsule', 'Cube'], 4)
    """
    path = os.fspath(path)
    try:
        size = os.path.getsize(path)
        if size > MAX_BYTES:
            raise FormatError(f"{path}: larger than {MAX_BYTES} bytes")
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as e:
        raise FormatError(f"{path}: cannot read: {e.strerror}") from None
    return read_bytes(data, name=path, folder=os.path.dirname(os.path.abspath(path)), frame=frame)
