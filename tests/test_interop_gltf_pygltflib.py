"""glTF against pygltflib, an independent reader and writer: armillary's exported .glb and
.gltf files read by pygltflib give the node TRS, accessors and animation data armillary
wrote (x mirror, glTF 2.0 §3.4), and a file pygltflib writes reads into armillary the same
from .glb and .gltf."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import armillary as am
from armillary import primitives
from armillary.interop import Channel, bake, gltf
from armillary.interop.morph import MorphTargets

pygltflib = pytest.importorskip("pygltflib")

MIRROR = np.array([-1.0, 1.0, 1.0])
Q_MIRROR = np.array([1.0, -1.0, -1.0, 1.0])
_COMPONENTS = {5126: "<f4", 5125: "<u4", 5123: "<u2", 5121: "u1"}
_WIDTH = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def load(path):
    """A file by pygltflib, with its buffer as one binary blob."""
    g = pygltflib.GLTF2().load(str(path))
    if str(path).endswith(".gltf"):
        with warnings.catch_warnings():  # "will leave scene.bin orphaned": it is only read
            warnings.simplefilter("ignore", UserWarning)
            g.convert_buffers(pygltflib.BufferFormat.BINARYBLOB)
    return g


def accessor(g, i: int) -> np.ndarray:
    """Accessor ``i`` decoded from pygltflib's objects (tightly packed, as armillary writes)."""
    a = g.accessors[i]
    bv = g.bufferViews[a.bufferView]
    k = _WIDTH[a.type]
    dt = np.dtype(_COMPONENTS[a.componentType])
    start = (bv.byteOffset or 0) + (a.byteOffset or 0)
    raw = np.frombuffer(g.binary_blob(), dt, a.count * k, start)
    return raw.reshape(a.count, k).astype(float)


def morph_scene():
    scene = am.scene.lecture()
    blob = scene.create("Blob", local_position=(0, 2, 1))
    mesh = primitives.mesh("sphere")
    rng = np.random.default_rng(5)
    targets = MorphTargets(rng.normal(size=(2, len(mesh.vertices), 3)) * 0.1, weights=[0.5, 0])
    clip = bake(scene, 1.0, 10.0, name="Lecture")
    t = np.array([0.0, 0.4, 1.0])
    clip.channels.append(Channel(blob, "weights", t, [[0, 0], [1, 0.5], [0, 1]], "linear"))
    clip.channels.append(
        Channel(
            blob,
            "translation",
            t,
            [[0, 2, 1], [1, 2, 1], [0, 3, 1]],
            "cubic",
            np.ones((3, 3)),
            np.zeros((3, 3)),
        )
    )
    return scene, blob, mesh, targets, clip


@pytest.mark.parametrize("form", ["scene.glb", "scene.gltf"])
def test_pygltflib_reads_what_armillary_wrote(tmp_path, form):
    scene, blob, mesh, targets, clip = morph_scene()
    path = tmp_path / form
    gltf.write(path, scene, [clip], meshes={blob: mesh}, morphs={blob: targets})
    g = load(path)
    objs = list(scene)
    assert [n.name for n in g.nodes] == [o.name for o in objs]  # depth-first, as written
    for n, o in zip(g.nodes, objs):
        t = o.transform
        np.testing.assert_allclose(
            n.translation or [0, 0, 0], np.asarray(t.local_position) * MIRROR, atol=1e-12
        )
        np.testing.assert_allclose(
            n.rotation or [0, 0, 0, 1], np.asarray(t.local_rotation) * Q_MIRROR, atol=1e-12
        )
        np.testing.assert_allclose(n.scale or [1, 1, 1], t.local_scale, atol=1e-12)
    # the extra mesh, its morph targets and default weights
    (node,) = [n for n in g.nodes if n.name == "Blob"]
    m = g.meshes[node.mesh]
    (pr,) = m.primitives
    np.testing.assert_allclose(
        accessor(g, pr.attributes.POSITION), mesh.vertices * MIRROR, atol=1e-6
    )
    np.testing.assert_allclose(accessor(g, pr.attributes.NORMAL), mesh.normals * MIRROR, atol=1e-6)
    tri = accessor(g, pr.indices).reshape(-1, 3).astype(int)
    np.testing.assert_array_equal(tri, mesh.triangles[:, [0, 2, 1]])  # winding reversed
    assert len(pr.targets) == 2 and m.weights == [0.5, 0.0]
    for k, tg in enumerate(pr.targets):
        np.testing.assert_allclose(
            accessor(g, tg["POSITION"]), targets.positions[k] * MIRROR, atol=1e-6
        )
    # animation: every channel's keys and values as the clip holds them (converted)
    (an,) = g.animations
    assert an.name == "Lecture" and len(an.channels) == len(clip.channels)
    by_name = {o.name: k for k, o in enumerate(objs)}
    for ch, c in zip(an.channels, clip.channels):
        assert ch.target.path == c.path and ch.target.node == by_name[c.target.name]
        sm = an.samplers[ch.sampler]
        assert (
            sm.interpolation
            == {"linear": "LINEAR", "cubic": "CUBICSPLINE", "step": "STEP"}[c.interpolation]
        )
        np.testing.assert_allclose(accessor(g, sm.input)[:, 0], c.times, atol=1e-6)
        out = accessor(g, sm.output)
        conv = {"translation": MIRROR, "rotation": Q_MIRROR, "scale": 1.0, "weights": 1.0}[c.path]
        if c.interpolation == "cubic":
            o = out.reshape(len(c.times), 3, -1)
            np.testing.assert_allclose(o[:, 0], c.in_tangents * conv, atol=1e-6)
            np.testing.assert_allclose(o[:, 1], c.values * conv, atol=1e-6)
            np.testing.assert_allclose(o[:, 2], c.out_tangents * conv, atol=1e-6)
        else:
            want = c.values * conv
            if c.path == "rotation":
                want = want / np.linalg.norm(want, axis=1, keepdims=True)
            np.testing.assert_allclose(out.reshape(len(c.times), -1), want, atol=1e-6)


def pygltflib_file(tmp_path, suffix: str):
    """A file pygltflib writes: a rotated, scaled parent; a child triangle; a LINEAR
    translation animation of the child."""
    pos = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    idx = np.array([0, 1, 2], np.uint32)
    times = np.array([0, 1, 2], np.float32)
    vals = np.array([[0, 0, 0], [1, 2, 3], [-1, 0, 2]], np.float32)
    blob = pos.tobytes() + idx.tobytes() + times.tobytes() + vals.tobytes()
    offs = np.cumsum([0, pos.nbytes, idx.nbytes, times.nbytes])
    P = pygltflib
    g = P.GLTF2(
        scene=0,
        scenes=[P.Scene(nodes=[0])],
        nodes=[
            P.Node(name="Parent", children=[1], rotation=[0, 0.6, 0, 0.8], scale=[2, 2, 2]),
            P.Node(name="Child", mesh=0, translation=[1, 2, 3]),
        ],
        meshes=[
            P.Mesh(
                name="Tri", primitives=[P.Primitive(attributes=P.Attributes(POSITION=0), indices=1)]
            )
        ],
        accessors=[
            P.Accessor(
                bufferView=0,
                componentType=P.FLOAT,
                count=3,
                type=P.VEC3,
                min=[0, 0, 0],
                max=[1, 1, 0],
            ),
            P.Accessor(bufferView=1, componentType=P.UNSIGNED_INT, count=3, type=P.SCALAR),
            P.Accessor(
                bufferView=2, componentType=P.FLOAT, count=3, type=P.SCALAR, min=[0], max=[2]
            ),
            P.Accessor(bufferView=3, componentType=P.FLOAT, count=3, type=P.VEC3),
        ],
        bufferViews=[
            P.BufferView(buffer=0, byteOffset=int(offs[i]), byteLength=int(n))
            for i, n in enumerate([pos.nbytes, idx.nbytes, times.nbytes, vals.nbytes])
        ],
        buffers=[P.Buffer(byteLength=len(blob))],
        animations=[
            P.Animation(
                name="Move",
                samplers=[P.AnimationSampler(input=2, output=3, interpolation="LINEAR")],
                channels=[
                    P.AnimationChannel(
                        sampler=0, target=P.AnimationChannelTarget(node=1, path="translation")
                    )
                ],
            )
        ],
    )
    g.set_binary_blob(blob)
    path = tmp_path / f"py{suffix}"
    if suffix == ".gltf":
        g.convert_buffers(pygltflib.BufferFormat.DATAURI)
    g.save(str(path))
    return path, pos, vals


def test_armillary_reads_a_pygltflib_file_the_same_from_glb_and_gltf(tmp_path):
    got = []
    for suffix in (".glb", ".gltf"):
        path, pos, vals = pygltflib_file(tmp_path, suffix)
        a = gltf.read(path)
        assert not a.skipped
        parent, child = a.nodes
        np.testing.assert_allclose(
            parent.transform.local_rotation, np.array([0, 0.6, 0, 0.8]) * Q_MIRROR
        )
        np.testing.assert_allclose(parent.transform.local_scale, [2, 2, 2])
        np.testing.assert_allclose(child.transform.local_position, np.array([1, 2, 3]) * MIRROR)
        (m,) = a.meshes
        np.testing.assert_array_equal(m.vertices, pos * MIRROR)
        np.testing.assert_array_equal(m.triangles, [[0, 2, 1]])
        (ch,) = a.clips[0].channels
        np.testing.assert_array_equal(ch.values, vals * MIRROR)
        np.testing.assert_allclose(ch.sample([0.5])[0], np.array([0.5, 1, 1.5]) * MIRROR)
        got.append((a.scene.world_matrices(), m.vertices, ch.values, ch.times))
    for x, y in zip(*got):
        np.testing.assert_array_equal(x, y)
