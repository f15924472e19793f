"""Convert a BVH capture to glTF: ``python -m armillary.interop.bvh2gltf in.bvh out.glb``.

The skeleton becomes a node hierarchy and the motion one animation (LINEAR keys at the
frame times), converted from the BVH's right-handed +Y-up frame through Unity's to glTF's
(see :mod:`armillary.interop.bvh`). So that the capture shows in any glTF viewer (three.js,
Blender, web viewers draw meshes, not bare nodes), every joint carries a mesh of bones, one
per segment to a child joint or an end site (:func:`bone_meshes`): an elongated octahedron,
Blender's bone shape, from the joint to the child, its width a fixed fraction of its
length. The bones move with the joints; nothing is skinned.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from armillary import _deprecated
from armillary.interop import bvh, gltf
from armillary.interop.animation import FormatError
from armillary.primitives import Mesh
from armillary.scene import GameObject

__all__ = ["BONE_WIDTH", "bone_mesh", "bone_meshes", "bvh_to_gltf", "main"]

#: A bone's widest cross-section (the square ring of the octahedron) as a fraction of its
#: length, and where along the bone it sits.
BONE_WIDTH = 0.1
_RING_AT = 0.2


def bone_mesh(segments: npt.ArrayLike, name: str = "Bones") -> Mesh | None:
    """A mesh of one octahedral bone per segment from the origin to each end point.

    Parameters
    ----------
    segments : array_like, shape (k, 3)
        The bones' end points in the joint's object space (Unity's frame); segments
        shorter than 1e-9 of the longest are skipped.
    name : str
        The mesh's name.

    Returns
    -------
    Mesh or None
        8 flat-shaded triangles (24 vertices) per bone, Unity's winding (``cross(b − a,
        c − a)`` outward, :mod:`armillary.primitives`); None when there is no bone.

    Examples
    --------
    >>> from armillary.interop.bvh2gltf import bone_mesh
    >>> m = bone_mesh([(0, 1, 0), (0.5, 0, 0)], "Hips_Bones")
    >>> m.name, m.vertices.shape, m.triangles.shape
    ('Hips_Bones', (48, 3), (16, 3))
    >>> bone_mesh([(0, 0, 0)]) is None
    True
    """
    ends = np.asarray(segments, dtype=float).reshape(-1, 3)
    if not np.isfinite(ends).all():
        raise ValueError("segments must be finite")
    lengths = np.linalg.norm(ends, axis=1)
    if len(ends) == 0 or lengths.max() == 0:
        return None
    keep = lengths > 1e-9 * lengths.max()
    verts: list[npt.NDArray[np.float64]] = []
    norms: list[npt.NDArray[np.float64]] = []
    tris: list[list[int]] = []
    for d, length in zip(ends[keep], lengths[keep]):
        axis = d / length
        helper = np.eye(3)[int(np.argmin(np.abs(axis)))]
        u = np.cross(axis, helper)
        u /= np.linalg.norm(u)
        v = np.cross(axis, u)
        r = 0.5 * BONE_WIDTH * length
        ring = [_RING_AT * d + r * (c * u + s * v) for c, s in ((1, 0), (0, 1), (-1, 0), (0, -1))]
        centre = _RING_AT * d
        for k in range(4):
            a, b = ring[k], ring[(k + 1) % 4]
            for apex in (np.zeros(3), d):
                face = np.array([apex, a, b])
                n = np.cross(face[1] - face[0], face[2] - face[0])
                if np.dot(n, face.mean(axis=0) - centre) < 0:  # make it point outward
                    face, n = face[[0, 2, 1]], -n
                base = len(verts) * 3
                verts.append(face)
                norms.append(np.tile(n / np.linalg.norm(n), (3, 1)))
                tris.append([base, base + 1, base + 2])
    return Mesh(
        np.concatenate(verts),
        np.concatenate(norms),
        np.asarray(tris, dtype=np.int32),
        name,
    )


def bone_meshes(
    b: bvh.Bvh, objs: Sequence[GameObject], frame: str = "gltf"
) -> dict[GameObject, Mesh]:
    r"""The bones of every joint of ``b``, for :func:`armillary.interop.gltf.write`.

    Parameters
    ----------
    b : Bvh
        The capture.
    objs : sequence of GameObject
        The object of each joint, as :meth:`~armillary.interop.bvh.Bvh.to_scene` returns.
    frame : str
        The profile of the BVH's numbers (as for ``to_scene``).

    Returns
    -------
    dict
        ``{joint object: Mesh}`` for the joints with children or end sites: a bone to
        each child's local position at the first frame (its OFFSET without frames) and
        to each end site.

    Examples
    --------
    >>> from armillary.interop import bvh
    >>> from armillary.interop.bvh2gltf import bone_meshes
    >>> b = bvh.parse("HIERARCHY\nROOT Hips { OFFSET 0 0 0 CHANNELS 1 Zrotation\n"
    ...               "JOINT Knee { OFFSET 0 -1 0 } }\nMOTION\nFrames: 1\nFrame Time: 0.1\n0\n")
    >>> scene, clip, objs = b.to_scene()
    >>> {go.name: m.name for go, m in bone_meshes(b, objs).items()}   # Knee has no child
    {'Hips': 'Hips_Bones'}
    """
    if len(objs) != len(b.joints):
        raise ValueError(f"objs must hold one object per joint ({len(b.joints)}), got {len(objs)}")
    from armillary import profiles

    fc = profiles.frame_change(frame, "unity")
    if b.n_frames:
        local = b.local_translations()[0]
    else:
        local = np.array([j.offset for j in b.joints]).reshape(-1, 3)
    ends: list[list[npt.NDArray[np.float64]]] = [[] for _ in b.joints]
    for ji, j in enumerate(b.joints):
        if j.parent >= 0:
            ends[j.parent].append(fc.points(local[ji]))
        ends[ji].extend(fc.points(e) for e in j.end_sites)
    out: dict[GameObject, Mesh] = {}
    for ji, segs in enumerate(ends):
        m = bone_mesh(segs, f"{b.joints[ji].name}_Bones") if segs else None
        if m is not None:
            out[objs[ji]] = m
    return out


def bvh_to_gltf(src: str, dst: str, *, bones: bool = True, positions: str = "replace") -> None:
    r"""Read the BVH file ``src`` and write ``dst`` (``.glb`` or ``.gltf``).

    Formerly ``convert`` (still works, deprecated).

    Parameters
    ----------
    src : str
        Path of the ``.bvh`` file.
    dst : str
        Path of the output; ``.glb`` writes one binary file, ``.gltf`` JSON with its buffer.
    bones : bool
        Draw the skeleton (:func:`bone_meshes`); False writes the bare nodes.
    positions : {"replace", "add"}
        How the file's position channels are read (:func:`armillary.interop.bvh.parse`).

    Examples
    --------
    >>> import os, tempfile
    >>> from armillary.interop import bvh, bvh2gltf, gltf
    >>> text = ("HIERARCHY\nROOT Hips { OFFSET 0 0 0 CHANNELS 1 Zrotation\n"
    ...         "JOINT Knee { OFFSET 0 -1 0 } }\nMOTION\nFrames: 2\nFrame Time: 0.5\n0\n90\n")
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     src, dst = os.path.join(tmp, "take.bvh"), os.path.join(tmp, "take.glb")
    ...     bvh.parse(text).write(src)
    ...     bvh2gltf.bvh_to_gltf(src, dst)
    ...     a = gltf.read(dst)
    >>> [n.name for n in a.nodes], [m.name for m in a.meshes], a.clips[0].end
    (['Hips', 'Knee'], ['Hips_Bones'], 0.5)
    """
    b = bvh.read(src, positions=positions)
    scene, clip, objs = b.to_scene()
    gltf.write(dst, scene, [clip], meshes=bone_meshes(b, objs) if bones else None)


def main(argv: list[str] | None = None) -> int:
    r"""The command line: ``python -m armillary.interop.bvh2gltf in.bvh out.glb``; 0 on success.

    Examples
    --------
    >>> import os, tempfile
    >>> from armillary.interop import bvh2gltf
    >>> tmp = tempfile.TemporaryDirectory(); src = os.path.join(tmp.name, "take.bvh")
    >>> with open(src, "w") as f:
    ...     _ = f.write("HIERARCHY\nROOT Hips { OFFSET 0 0 0 }\nMOTION\nFrames: 0\n"
    ...                 "Frame Time: 0.1\n")
    >>> bvh2gltf.main([src, os.path.join(tmp.name, "take.gltf"), "--no-bones"])
    0
    >>> sorted(os.listdir(tmp.name)); tmp.cleanup()
    ['take.bvh', 'take.gltf']
    """
    ap = argparse.ArgumentParser(prog="python -m armillary.interop.bvh2gltf", description=__doc__)
    ap.add_argument("src", help="input .bvh")
    ap.add_argument("dst", help="output .glb or .gltf")
    ap.add_argument("--no-bones", action="store_true", help="write the joints without meshes")
    ap.add_argument(
        "--positions",
        choices=bvh.POSITION_MODES,
        default="replace",
        help="position channels replace the OFFSET (Blender, default) or add to it (three.js)",
    )
    a = ap.parse_args(argv)
    try:
        bvh_to_gltf(a.src, a.dst, bones=not a.no_bones, positions=a.positions)
    except (FormatError, ValueError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


__getattr__ = _deprecated.module_getattr(
    __name__, {"convert": ("armillary.interop.bvh2gltf.bvh_to_gltf", lambda: bvh_to_gltf)}
)

if __name__ == "__main__":
    sys.exit(main())
