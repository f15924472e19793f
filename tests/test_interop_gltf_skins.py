"""glTF skins and meshes on import: the rigged sample files' skinned vertices at several
animation times against an independent NumPy linear blend skinning (raw accessors, the
glTF 2.0 §3.11 sampler of test_interop_gltf, §3.7.3 joint matrices), float32 and float64;
and the new fields' bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest
from test_interop_gltf import (
    ASSIMP,
    QT3D,
    S,
    _buffers,
    _read_accessor,
    _reference_world_at,
    real_file,
    reference_world,
)

from armillary.interop import FormatError, gltf

RIGGED = [
    ASSIMP / "glTF2/simple_skin/simple_skin.gltf",
    QT3D / "RiggedSimple/RiggedSimple.gltf",
    QT3D / "RiggedFigure/RiggedFigure.gltf",
]


def reference_skinned(doc, bufs, anim, t):
    """Every skinned primitive's world-space vertices in the glTF frame at time t."""
    world = _reference_world_at(doc, bufs, anim, t) if anim is not None else reference_world(doc)
    out = []
    for ni, nd in enumerate(doc["nodes"]):
        if "mesh" not in nd or "skin" not in nd or ni not in world:
            continue
        sk = doc["skins"][nd["skin"]]
        ibm = _read_accessor(doc, bufs, sk["inverseBindMatrices"]).reshape(-1, 4, 4)
        ibm = ibm.transpose(0, 2, 1)  # column-major
        jm = np.stack([world[j] for j in sk["joints"]]) @ ibm
        for pr in doc["meshes"][nd["mesh"]]["primitives"]:
            a = pr["attributes"]
            v = _read_accessor(doc, bufs, a["POSITION"])
            j = _read_accessor(doc, bufs, a["JOINTS_0"]).astype(int)
            w = _read_accessor(doc, bufs, a["WEIGHTS_0"])
            # §3.7.3.3: weights sum to one; those that do not (beyond float32 storage of
            # a few digits, 2e-3) are normalised, the others used as stored
            s = w.sum(axis=1, keepdims=True)
            w = np.where(np.abs(s - 1) > 2e-3, w / s, w)
            vh = np.c_[v, np.ones(len(v))]
            skinned = np.einsum("nk,nkab,nb->na", w, jm[j], vh)[:, :3]
            out.append(skinned)
    return out


@pytest.mark.parametrize("path", RIGGED, ids=lambda p: p.name)
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_rigged_files_skinned_vertices_vs_numpy(path, dtype):
    path = real_file(path)
    asset = gltf.read(path)
    doc, bufs = _buffers(path)
    skinned = [m for m in asset.meshes if m.skin is not None]
    assert skinned and all(m.joints is not None for m in skinned)
    anim = 0 if asset.clips else None
    times = np.unique(np.concatenate([c.times for c in asset.clips[0].channels]))
    times = np.concatenate([times[:3], (times[:-1] + times[1:])[:3] / 2, [times[-1]]])
    tol = 1e-9 if dtype == np.float64 else 2e-5
    checked = 0
    for t in times:
        asset.clips[0].apply(float(t))
        ref = reference_skinned(doc, bufs, anim, float(t))
        assert len(ref) == len(skinned)
        for m, want in zip(skinned, ref):
            got = m.skinned_vertices(dtype=dtype)
            assert got.dtype == dtype
            scale = max(1.0, np.abs(want).max())
            np.testing.assert_allclose(got, want @ S[:3, :3], atol=tol * scale, err_msg=str(t))
            checked += len(got)
    assert checked > 0


def test_meshes_are_read_in_unity_frame_and_winding():
    path = real_file(ASSIMP / "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb")
    asset = gltf.read(path)
    (m,) = asset.meshes
    assert m.skin is None and m.normals is not None and m.triangles.shape == (12, 3)
    # Unity winding: cross(b - a, c - a) points outward (the box is centred on its origin)
    v = m.vertices[m.triangles]
    n = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    assert np.all(np.einsum("ij,ij->i", n, v.mean(axis=1)) > 0)
    # unskinned: the node's world matrix places the vertices
    world = asset.scene.world_matrices()[m.node.transform.index]
    placed = (np.c_[m.vertices, np.ones(len(m.vertices))] @ world.T)[:, :3]
    np.testing.assert_allclose(m.skinned_vertices(), placed, atol=1e-12)


def _skinned_doc():
    """A minimal skinned triangle: two joints, a data-URI buffer."""
    import base64

    pos = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    idx = np.array([0, 1, 2], np.uint16)
    jts = np.array([[0, 1, 0, 0]] * 3, np.uint8)
    wts = np.array([[0.5, 0.5, 0, 0]] * 3, np.float32)
    ibm = np.tile(np.eye(4, dtype=np.float32), (2, 1, 1))
    parts = [pos.tobytes(), idx.tobytes() + b"\0\0", jts.tobytes(), wts.tobytes(), ibm.tobytes()]
    offs = np.cumsum([0] + [len(p) for p in parts])
    data = b"".join(parts)
    views = [
        {"buffer": 0, "byteOffset": int(offs[i]), "byteLength": len(parts[i])} for i in range(5)
    ]
    views[1]["byteLength"] = 6
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0, "skin": 0}, {"children": [2]}, {"translation": [0, 1, 0]}],
        "meshes": [
            {
                "primitives": [
                    {"attributes": {"POSITION": 0, "JOINTS_0": 2, "WEIGHTS_0": 3}, "indices": 1}
                ]
            }
        ],
        "skins": [{"joints": [1, 2], "inverseBindMatrices": 4}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
            {"bufferView": 2, "componentType": 5121, "count": 3, "type": "VEC4"},
            {"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC4"},
            {"bufferView": 4, "componentType": 5126, "count": 2, "type": "MAT4"},
        ],
        "bufferViews": views,
        "buffers": [
            {
                "byteLength": len(data),
                "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode(),
            }
        ],
    }


def _read(doc):
    return gltf.read_bytes(json.dumps(doc).encode(), "skin.gltf")


def test_minimal_skin_reads_and_skins():
    a = _read(_skinned_doc())
    (m,) = a.meshes
    assert [o.name for o in m.skin.joints] == ["node1", "node2"]
    # half on joint 1 (moved 1 up): every vertex moves 0.5 up (Unity: x mirrored, y kept)
    np.testing.assert_allclose(m.skinned_vertices()[:, 1], [0.5, 0.5, 1.5], atol=1e-7)
    np.testing.assert_allclose(m.skinned_vertices()[:, 0], [0, -1, 0], atol=1e-7)
    assert not a.warnings


@pytest.mark.parametrize(
    "change, match",
    [
        (lambda d: d["skins"][0].__setitem__("joints", [1, 9]), r"skins\[0\]\.joints\[1\]"),
        (lambda d: d["skins"][0].__setitem__("joints", [1, 1]), "lists a node twice"),
        (lambda d: d["skins"][0].__setitem__("joints", [1]), "2 matrices for 1 joints"),
        (lambda d: d["skins"][0].__setitem__("joints", []), "at least one joint"),
        (lambda d: d["accessors"][4].__setitem__("type", "VEC4"), "MAT4"),
        (lambda d: d["accessors"][1].__setitem__("count", 2), "not whole triangles"),
        (lambda d: d["accessors"][1].__setitem__("componentType", 5122), "unsigned integers"),
        (lambda d: d["meshes"][0]["primitives"][0]["attributes"].pop("WEIGHTS_0"), "together"),
        (lambda d: d["nodes"][0].__setitem__("mesh", 3), r"nodes\[0\]\.mesh"),
        (lambda d: d["nodes"][0].__setitem__("skin", 2), r"nodes\[0\]\.skin"),
    ],
)
def test_bad_skins_and_meshes_are_refused(change, match):
    d = _skinned_doc()
    change(d)
    with pytest.raises(FormatError, match=match):
        _read(d)


def test_out_of_range_joint_and_index_values_are_refused():
    import base64

    d = _skinned_doc()
    raw = bytearray(base64.b64decode(d["buffers"][0]["uri"].split(",", 1)[1]))
    off = d["bufferViews"][2]["byteOffset"]
    raw[off + 1] = 5  # vertex 0's second joint (weight 0.5): 5 of 2 joints
    d["buffers"][0]["uri"] = "data:," + base64.b64encode(bytes(raw)).decode()
    d["buffers"][0]["uri"] = "data:application/octet-stream;base64," + d["buffers"][0]["uri"][6:]
    with pytest.raises(FormatError, match="joint 5 out of range"):
        _read(d)
    d = _skinned_doc()
    raw = bytearray(base64.b64decode(d["buffers"][0]["uri"].split(",", 1)[1]))
    off = d["bufferViews"][1]["byteOffset"]
    raw[off : off + 2] = np.uint16(7).tobytes()
    d["buffers"][0]["uri"] = (
        "data:application/octet-stream;base64," + base64.b64encode(bytes(raw)).decode()
    )
    with pytest.raises(FormatError, match="index 7 out of range"):
        _read(d)


def test_weights_that_do_not_sum_to_one_are_normalised_and_reported():
    import base64

    d = _skinned_doc()
    raw = bytearray(base64.b64decode(d["buffers"][0]["uri"].split(",", 1)[1]))
    off = d["bufferViews"][3]["byteOffset"]
    raw[off : off + 8] = np.array([1.0, 1.0], np.float32).tobytes()  # vertex 0 sums to 2
    d["buffers"][0]["uri"] = (
        "data:application/octet-stream;base64," + base64.b64encode(bytes(raw)).decode()
    )
    a = _read(d)
    assert len(a.warnings) == 1 and "1 vertices" in a.warnings[0] and "normalised" in a.warnings[0]
    np.testing.assert_allclose(a.meshes[0].weights[0], [0.5, 0.5, 0, 0])
