"""Morph targets (glTF 2.0 §3.7.2.2) and weights animations (§3.11, Appendix C): a
hand-built two-target triangle whose morphed positions at known weights are worked out by
hand, weights sampled at and between keys for STEP/LINEAR/CUBICSPLINE against hand-computed
values, morph-then-skin, the Khronos AnimatedMorphCube sample against raw accessors, an
export/import round trip through the Khronos validator, and bad files refused by name."""

from __future__ import annotations

import base64
import json

import numpy as np
import pytest
from test_interop_gltf import ASSIMP, _buffers, _read_accessor, real_file, validate

import armillary as am
from armillary import primitives
from armillary.interop import Channel, Clip, FormatError, gltf, morph
from armillary.interop.animation import WeightsTrack
from armillary.interop.morph import MorphTargets

MORPH_CUBE = ASSIMP / "glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf"
MIRROR = np.array([-1.0, 1.0, 1.0])  # glTF -> Unity on points and directions (x mirror)

# the triangle (glTF frame) and its two targets
BASE = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
D0 = np.array([[0, 0, 1], [0, 0, 0], [0, 0, 0]], np.float32)  # lifts vertex 0 along +z
D1 = np.array([[0, 0, 0], [1, 0, 0], [0, 2, 0]], np.float32)  # stretches vertices 1 and 2
N0 = np.array([[0, 1, 0], [0, 0, 0], [0, 0, 0]], np.float32)  # tips vertex 0's normal
TIMES = np.array([0.0, 1.0, 3.0], np.float32)
KEYS = np.array([[0, 0], [1, 0.5], [0, 1]], np.float32)
# CUBICSPLINE: per key (in-tangent, value, out-tangent), two weights each
CUBIC = np.array(
    [[[9, 9], [0, 0], [2, 0]], [[0, 1], [1, 0.5], [1, 0]], [[0, 0], [0, 1], [9, 9]]], np.float32
)


def morph_doc(interp: str = "LINEAR", skin: bool = False) -> dict:
    """A triangle with two morph targets and a weights animation, in a data-URI buffer."""
    out = CUBIC.reshape(-1) if interp == "CUBICSPLINE" else KEYS.reshape(-1)
    arrays = [
        (BASE, "VEC3"),
        (D0, "VEC3"),
        (N0, "VEC3"),
        (D1, "VEC3"),
        (np.array([[0, 0, 1]] * 3, np.float32), "VEC3"),  # base normals
        (TIMES, "SCALAR"),
        (out.astype(np.float32), "SCALAR"),
    ]
    if skin:
        arrays += [
            (np.zeros((3, 4), np.uint8), "VEC4"),  # JOINTS_0: all on joint 0
            (np.array([[1, 0, 0, 0]] * 3, np.float32), "VEC4"),
        ]
    data, views, accs = b"", [], []
    for a, kind in arrays:
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": a.nbytes})
        ctype = 5121 if a.dtype == np.uint8 else 5126
        accs.append(
            {"bufferView": len(views) - 1, "componentType": ctype, "count": len(a), "type": kind}
        )
        data += a.tobytes() + b"\0" * ((-a.nbytes) % 4)
    attrs = {"POSITION": 0, "NORMAL": 4}
    if skin:
        attrs.update({"JOINTS_0": 7, "WEIGHTS_0": 8})
    node: dict = {"name": "Tri", "mesh": 0, "weights": [0.25, 1.0]}
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1] if skin else [0]}],
        "nodes": [node],
        "meshes": [
            {
                "name": "Tri",
                "primitives": [
                    {
                        "attributes": attrs,
                        "targets": [{"POSITION": 1, "NORMAL": 2}, {"POSITION": 3}],
                    }
                ],
                "weights": [0.5, 0.25],
                "extras": {"targetNames": ["lift", "stretch"]},
            }
        ],
        "animations": [
            {
                "name": "Morph",
                "samplers": [{"input": 5, "output": 6, "interpolation": interp}],
                "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}],
            }
        ],
        "accessors": accs,
        "bufferViews": views,
        "buffers": [
            {
                "byteLength": len(data),
                "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode(),
            }
        ],
    }
    if skin:
        node["skin"] = 0
        doc["nodes"].append({"name": "Joint", "translation": [0, 1, 0]})
        doc["skins"] = [{"joints": [1]}]  # identity inverse bind matrix
    return doc


def read(doc: dict) -> gltf.GltfAsset:
    return gltf.read_bytes(json.dumps(doc).encode(), "morph.gltf")


# ------------------------------------------------------------------ morphed positions
def test_two_targets_morph_to_hand_derived_positions():
    a = read(morph_doc())
    (m,) = a.meshes
    assert m.n_targets == 2 and m.target_names == ["lift", "stretch"]
    np.testing.assert_array_equal(m.morph_weights, [0.25, 1.0])  # node.weights overrides mesh
    # w = (0.5, 0.25), by hand in glTF's frame: v0 = (0, 0, 0.5), v1 = (1.25, 0, 0),
    # v2 = (0, 1.5, 0); Unity's frame mirrors x
    want = np.array([[0, 0, 0.5], [1.25, 0, 0], [0, 1.5, 0]]) * MIRROR
    np.testing.assert_allclose(m.morphed_vertices([0.5, 0.25]), want, atol=0)
    # default weights (0.25, 1): v0 = (0, 0, 0.25), v1 = (2, 0, 0), v2 = (0, 3, 0)
    want = np.array([[0, 0, 0.25], [2, 0, 0], [0, 3, 0]]) * MIRROR
    np.testing.assert_allclose(m.morphed_vertices(), want, atol=0)
    np.testing.assert_allclose(m.morphed_vertices([0, 0]), BASE * MIRROR, atol=0)
    # normals: (0, 0, 1) + 1 * (0, 1, 0) at vertex 0, normalised; target 1 has no NORMAL
    nrm = m.morphed_normals([1.0, 0.5])
    np.testing.assert_allclose(nrm[0], [0, 1 / np.sqrt(2), 1 / np.sqrt(2)], atol=1e-15)
    np.testing.assert_allclose(nrm[1:], [[0, 0, 1], [0, 0, 1]], atol=0)
    assert m.morph_tangents is None
    # placed by the node's (identity) world matrix when there is no skin
    np.testing.assert_allclose(m.skinned_vertices(morph_weights=[0.5, 0.25])[1], [-1.25, 0, 0])
    with pytest.raises(ValueError, match=r"shape \(2,\) for mesh 'Tri'"):
        m.morphed_vertices([1.0])


def test_morph_comes_before_skin():
    a = read(morph_doc(skin=True))
    (m,) = a.meshes
    assert m.skin is not None
    # every vertex on the one joint, moved 1 up: morphed positions + (0, 1, 0)
    want = np.array([[0, 0, 0.5], [1.25, 0, 0], [0, 1.5, 0]]) * MIRROR + [0, 1, 0]
    np.testing.assert_allclose(m.skinned_vertices(morph_weights=[0.5, 0.25]), want, atol=1e-12)
    got32 = m.skinned_vertices(np.float32, morph_weights=[0.5, 0.25])
    assert got32.dtype == np.float32
    np.testing.assert_allclose(got32, want, atol=1e-6)


def test_apply_checks_and_batches():
    base = np.zeros((3, 3))
    d = np.stack([D0, D1]).astype(float)
    frames = morph.apply(base, d, [[0, 0], [1, 0], [0.5, 0.25]])
    assert frames.shape == (3, 3, 3)
    np.testing.assert_array_equal(frames[1], D0)
    np.testing.assert_allclose(frames[2], 0.5 * D0 + 0.25 * D1)
    with pytest.raises(ValueError, match="weights must have shape"):
        morph.apply(base, d, [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="deltas must have shape"):
        morph.apply(base, d[:, :2], [1.0, 2.0])
    with pytest.raises(ValueError, match="base must have shape"):
        morph.apply(np.zeros(3), d, [1.0, 2.0])
    with pytest.raises(ValueError, match="weights must be finite"):
        morph.apply(base, d, [np.nan, 0.0])
    with pytest.raises(ValueError, match="positions must have shape"):
        MorphTargets(np.zeros((4, 3)))
    with pytest.raises(ValueError, match=r"weights must have shape \(2,\)"):
        MorphTargets(np.zeros((2, 4, 3)), weights=[1.0])
    with pytest.raises(ValueError, match="names must be 2 strings"):
        MorphTargets(np.zeros((2, 4, 3)), names=["a"])


# ------------------------------------------------------------------ weights animation
# (t, weights) worked out by hand; ends hold outside the keys
LINEAR_CASES = [(0.0, [0, 0]), (0.5, [0.5, 0.25]), (1.0, [1, 0.5]), (2.0, [0.5, 0.75]),
                (3.0, [0, 1]), (-1.0, [0, 0]), (5.0, [0, 1])]  # fmt: skip
STEP_CASES = [(0.0, [0, 0]), (0.5, [0, 0]), (1.0, [1, 0.5]), (2.9, [1, 0.5]), (3.0, [0, 1]),
              (4.0, [0, 1])]  # fmt: skip
# Hermite p(s) = h00 v0 + h10 td m0 + h01 v1 + h11 td m1 at s = 1/2: h = (1/2, 1/8, 1/2, -1/8).
# [0, 1] (td 1): m0 = out(key 0) = (2, 0), m1 = in(key 1) = (0, 1)
#   w0 = 1/8·2 + 1/2·1 = 0.75, w1 = 1/2·0.5 − 1/8·1 = 0.125
# [1, 3] (td 2): m0 = out(key 1) = (1, 0), m1 = in(key 2) = (0, 0)
#   w0 = 1/2·1 + 1/8·2·1 = 0.75, w1 = 1/2·0.5 + 1/2·1 = 0.75
CUBIC_CASES = [(0.0, [0, 0]), (0.5, [0.75, 0.125]), (1.0, [1, 0.5]), (2.0, [0.75, 0.75]),
               (3.0, [0, 1]), (-2.0, [0, 0]), (7.0, [0, 1])]  # fmt: skip


@pytest.mark.parametrize(
    "interp, cases",
    [("LINEAR", LINEAR_CASES), ("STEP", STEP_CASES), ("CUBICSPLINE", CUBIC_CASES)],
)
def test_weights_animation_samples_hand_computed_values(interp, cases):
    a = read(morph_doc(interp))
    (clip,) = a.clips
    (ch,) = clip.channels
    assert ch.path == "weights" and ch.values.shape == (3, 2)
    tri = a.nodes[0]
    for t, want in cases:
        np.testing.assert_allclose(ch.sample([t])[0], want, atol=1e-12, err_msg=f"t={t}")
        np.testing.assert_allclose(clip.sample_weights(t)[tri], want, atol=1e-12)
    # apply() leaves transforms alone for weights channels, and the mesh takes the weights
    clip.apply(0.5)
    (m,) = a.meshes
    w = clip.sample_weights(0.5)[m.node]
    np.testing.assert_allclose(m.morphed_vertices(w), m.morphed_vertices(cases[1][1]), atol=1e-12)


def test_weights_track_many_targets_and_bad_input():
    # seven weights: three core tracks, the last padded
    times = [0.0, 2.0]
    vals = np.arange(14.0).reshape(2, 7)
    tr = WeightsTrack(times, vals, "linear")
    np.testing.assert_allclose(tr([1.0]), [vals.mean(axis=0)])
    assert tr.tangents[0].shape == (2, 7)
    with pytest.raises(ValueError, match="values must have shape"):
        WeightsTrack(times, [1.0, 2.0])
    with pytest.raises(ValueError, match="come together"):
        WeightsTrack(times, vals, "cubic", in_tangents=vals)
    with pytest.raises(ValueError, match="weights values must be"):
        Channel(am.Scene().create("x"), "weights", times, np.zeros(5))


# ------------------------------------------------------------------ bad files
def _two_primitives(d):
    pr = dict(d["meshes"][0]["primitives"][0])
    pr["targets"] = pr["targets"][:1]
    d["meshes"][0]["primitives"].append(pr)


def _short_target(d):
    d["accessors"].append(dict(d["accessors"][3], count=2))
    d["meshes"][0]["primitives"][0]["targets"][1]["POSITION"] = len(d["accessors"]) - 1


@pytest.mark.parametrize(
    "change, match",
    [
        (_two_primitives, r"meshes\[0\]\.primitives\[1\]\.targets: mesh 'Tri': 1 morph targets"),
        (
            lambda d: d["meshes"][0].__setitem__("weights", [1.0, 0, 0]),
            r"meshes\[0\]\.weights: mesh 'Tri': 3 weights \(mesh.weights\) for 2 morph targets",
        ),
        (
            lambda d: d["nodes"][0].__setitem__("weights", [1.0]),
            r"nodes\[0\]\.weights: mesh 'Tri': 1 weights \(node.weights\) for 2",
        ),
        (
            lambda d: d["nodes"][0].__setitem__("weights", [1.0, "x"]),
            "mesh 'Tri': must be finite numbers",
        ),
        (
            _short_target,
            r"primitives\[0\]\.targets\[1\]\.POSITION: mesh 'Tri': 2 displacements for the "
            r"primitive's 3 vertices",
        ),
        (
            lambda d: d["accessors"][1].__setitem__("type", "SCALAR"),
            r"targets\[0\]\.POSITION: mesh 'Tri': must be VEC3",
        ),
        (
            lambda d: d["accessors"][6].__setitem__("count", 5),
            r"samplers\[0\]\.output: 5 weights for 3 keys of node 0's 2 morph targets",
        ),
        (
            lambda d: d["meshes"][0]["primitives"][0].pop("targets"),
            r"2 weights \(mesh.weights\) for 0 morph targets",
        ),
    ],
)
def test_bad_morph_files_are_refused_naming_the_mesh(change, match):
    d = morph_doc()
    change(d)
    with pytest.raises(FormatError, match=match):
        read(d)


def test_weights_channel_on_a_mesh_without_targets_is_refused():
    d = morph_doc()
    d["meshes"][0]["primitives"][0].pop("targets")
    d["meshes"][0].pop("weights")
    d["nodes"][0].pop("weights")
    with pytest.raises(FormatError, match="whose mesh has no morph targets"):
        read(d)


# ------------------------------------------------------------------ the Khronos sample
def test_animated_morph_cube_vs_raw_accessors():
    path = real_file(MORPH_CUBE)
    a = gltf.read(path)
    doc, bufs = _buffers(path)
    assert not a.skipped
    (m,) = a.meshes
    pr = doc["meshes"][0]["primitives"][0]
    base = _read_accessor(doc, bufs, pr["attributes"]["POSITION"])
    deltas = np.stack([_read_accessor(doc, bufs, t["POSITION"]) for t in pr["targets"]])
    tan = np.stack([_read_accessor(doc, bufs, t["TANGENT"]) for t in pr["targets"]])
    np.testing.assert_array_equal(m.morph_positions, deltas * MIRROR)
    np.testing.assert_array_equal(m.morph_tangents, tan * MIRROR)
    np.testing.assert_array_equal(m.morph_weights, [0, 0])
    sm = doc["animations"][0]["samplers"][0]
    times = _read_accessor(doc, bufs, sm["input"])[:, 0]
    keys = _read_accessor(doc, bufs, sm["output"]).reshape(len(times), 2)
    (ch,) = a.clips[0].channels
    mids = (times[:-1] + times[1:]) / 2
    for t in np.concatenate([times, mids]):
        k = min(np.searchsorted(times, t, side="right") - 1, len(times) - 2)
        s = (t - times[k]) / (times[k + 1] - times[k])
        want = (1 - s) * keys[k] + s * keys[k + 1]  # §3.11 LINEAR, by hand
        got = ch.sample([t])[0]
        np.testing.assert_allclose(got, want, atol=1e-7)
        # morphed, object space: base + Σ w Δ in glTF's frame, then the x mirror
        ref = (base + np.tensordot(want, deltas, 1)) * MIRROR
        np.testing.assert_allclose(m.morphed_vertices(got), ref, atol=1e-9)


# ------------------------------------------------------------------ export
def _morph_scene():
    scene = am.Scene("Morphs")
    go = scene.create("Blob", local_position=(1, 0, 0))
    mesh = primitives.mesh("cube")
    n = len(mesh.vertices)
    rng = np.random.default_rng(3)
    targets = MorphTargets(
        rng.normal(size=(2, n, 3)) * 0.1,
        rng.normal(size=(2, n, 3)) * 0.05,
        weights=[0.25, 0.5],
        names=["grow", "twist"],
    )
    t = np.array([0.0, 0.5, 1.5])
    w = np.array([[0, 0], [1, 0.5], [0.25, 1]])
    clips = [
        Clip("linear", [Channel(go, "weights", t, w, "linear")]),
        Clip("step", [Channel(go, "weights", t, w, "step")]),
        Clip("cubic", [Channel(go, "weights", t, w, "cubic", w * 2, -w)]),
        Clip("catmull-rom", [Channel(go, "weights", t, w, "cubic")]),
    ]
    return scene, go, mesh, targets, clips


@pytest.mark.parametrize("form", ["m.glb", "m.gltf"])
def test_export_round_trip_and_khronos_validator(tmp_path, form):
    scene, go, mesh, targets, clips = _morph_scene()
    path = tmp_path / form
    gltf.write(path, scene, clips, meshes={go: mesh}, morphs={go: targets})
    (report,) = validate(path)
    assert report["errors"] == 0, report["messages"]
    assert report["warnings"] == 0, report["messages"]
    a = gltf.read(path)
    (m,) = a.meshes
    assert m.target_names == ["grow", "twist"]
    np.testing.assert_array_equal(m.morph_weights, [0.25, 0.5])
    f32 = 1e-7  # float32 storage
    np.testing.assert_allclose(m.morph_positions, targets.positions, atol=f32)
    np.testing.assert_allclose(m.morph_normals, targets.normals, atol=f32)
    np.testing.assert_allclose(
        m.morphed_vertices([0.3, -0.2]),
        morph.apply(mesh.vertices, targets.positions, [0.3, -0.2]),
        atol=1e-6,
    )
    ts = np.linspace(-0.2, 1.7, 39)
    for clip, back in zip(clips, a.clips):
        assert back.name == clip.name
        (c0,), (c1,) = clip.channels, back.channels
        assert c1.path == "weights" and c1.interpolation == c0.interpolation
        np.testing.assert_allclose(c1.sample(ts), c0.sample(ts), atol=1e-6, err_msg=clip.name)


def test_export_refuses_bad_morphs():
    scene, go, mesh, targets, clips = _morph_scene()
    other = scene.create("Other")
    with pytest.raises(ValueError, match="'Blob'.*no mesh in meshes"):
        gltf.to_bytes(scene, morphs={go: targets})
    short = MorphTargets(targets.positions[:, :5])
    with pytest.raises(ValueError, match="5 displacements per target for mesh 'Cube'"):
        gltf.to_bytes(scene, meshes={go: mesh}, morphs={go: short})
    # a weights channel of an object without morph targets is left out (nothing to animate)
    lone = Clip("x", [Channel(other, "weights", [0.0, 1.0], [[0, 0], [1, 1]])])
    doc = json.loads(gltf.to_bytes(scene, lone, binary=False, meshes={go: mesh}))
    assert "animations" not in doc
    bad = Clip("x", [Channel(go, "weights", [0.0, 1.0], [[0, 0, 0], [1, 1, 1]])])
    with pytest.raises(ValueError, match="3 weights per key for 2 morph targets"):
        gltf.to_bytes(scene, bad, meshes={go: mesh}, morphs={go: targets})
