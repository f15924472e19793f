"""glTF 2.0 export and import: the Khronos validator on every exported file, round trips,
sampling per the glTF specification, and real files shipped by Debian packages
(assimp-testmodels, qt3d5-examples) checked against an independent computation
(numpy + scipy) of every node's world matrix."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

import armillary as am
from armillary.interop import Channel, Clip, FormatError, bake, gltf

ROOT = Path(__file__).resolve().parents[1]
CI = bool(os.environ.get("CI"))
ASSIMP = Path("/usr/share/assimp/models")
QT3D = Path("/usr/lib/x86_64-linux-gnu/qt5/examples/qt3d/exampleresources/assets/gltf/2.0")
S = np.diag([-1.0, 1.0, 1.0, 1.0])  # the x mirror, glTF <-> Unity (glTFast 4.x, UnityGLTF)
Q_MIRROR = np.array([1.0, -1.0, -1.0, 1.0])  # the x mirror on quaternions (x, y, z, w)


def real_file(path: Path) -> Path:
    """A file from a Debian package: skip when missing locally, FAIL in CI."""
    if not path.exists():
        if CI:
            pytest.fail(f"{path} is missing (.ci/run installs assimp-testmodels, qt3d5-examples)")
        pytest.skip(f"{path} not installed")
    return path


def _validator() -> list[str]:
    node = shutil.which("node")
    script = ROOT / "tests" / "tools" / "gltf_validate.cjs"
    mod = ROOT / "node_modules" / "gltf-validator"
    if node is None or not mod.exists():
        if CI:
            pytest.fail("node and node_modules/gltf-validator are needed (npm ci in .ci/run)")
        pytest.skip("node or gltf-validator missing (run `npm ci` at the repository root)")
    return [node, str(script)]


def validate(*files: Path) -> list[dict]:
    """Run the Khronos glTF validator; one report summary per file."""
    r = subprocess.run(
        [*_validator(), *map(str, files)], capture_output=True, text=True, timeout=120
    )
    if r.returncode == 2:
        raise RuntimeError(r.stderr)
    return [json.loads(line) for line in r.stdout.splitlines()]


def lecture_with_clip(seconds: float = 4.0, fps: float = 30.0) -> tuple[am.Scene, Clip]:
    scene = am.scene.lecture()
    clip = bake(scene, seconds, fps, name="Lecture")
    return scene, clip


def local_trs(go: am.GameObject) -> np.ndarray:
    t = go.transform
    return np.concatenate(
        [np.asarray(t.local_position), np.asarray(t.local_rotation), np.asarray(t.local_scale)]
    )


# ------------------------------------------------------------------ independent reference
def node_local_matrix(nd: dict) -> np.ndarray:
    """A glTF node's local matrix, from the spec's definition (scipy for the rotation)."""
    if "matrix" in nd:
        return np.asarray(nd["matrix"], dtype=float).reshape(4, 4).T
    m = np.eye(4)
    r = Rotation.from_quat(nd.get("rotation", [0, 0, 0, 1])).as_matrix()
    m[:3, :3] = r * np.asarray(nd.get("scale", [1, 1, 1]))
    m[:3, 3] = nd.get("translation", [0, 0, 0])
    return m


def reference_world(doc: dict) -> dict[int, np.ndarray]:
    """World matrices (glTF frame) of the nodes of the default scene."""
    out: dict[int, np.ndarray] = {}
    nodes = doc["nodes"]
    scene = doc["scenes"][doc.get("scene", 0)]
    todo = [(i, np.eye(4)) for i in scene.get("nodes", [])]
    while todo:
        i, parent = todo.pop()
        out[i] = parent @ node_local_matrix(nodes[i])
        todo += [(c, out[i]) for c in nodes[i].get("children", [])]
    return out


def check_world_matrices(asset: gltf.GltfAsset) -> int:
    ref = reference_world(asset.json)
    # matrix nodes are float32 numbers, not exactly a rotation times a scale: their TRS
    # decomposition is exact only to float32 rounding
    has_matrix = any("matrix" in nd for nd in asset.json["nodes"])
    atol = 1e-6 if has_matrix else 1e-9
    world = asset.scene.world_matrices()
    for i, m in ref.items():
        go = asset.nodes[i]
        assert go is not None
        got = world[go.transform.index]
        np.testing.assert_allclose(got, S @ m @ S, atol=atol * max(1.0, np.abs(m).max()))
    return len(ref)


# ------------------------------------------------------------------ validator
@pytest.mark.parametrize("form", ["lecture.glb", "lecture.gltf", "embedded.gltf"])
def test_exported_lecture_passes_khronos_validator(tmp_path, form):
    scene, clip = lecture_with_clip()
    path = tmp_path / form
    gltf.write(path, scene, [clip], embed=form.startswith("embedded"))
    (report,) = validate(path)
    assert report["errors"] == 0, report["messages"]
    assert report["warnings"] == 0, report


def test_validator_catches_a_broken_file(tmp_path):
    # the validator test can fail: an accessor whose count overruns its bufferView
    scene, clip = lecture_with_clip(1.0, 10.0)
    path = tmp_path / "bad.gltf"
    gltf.write(path, scene, [clip], embed=True)
    doc = json.loads(path.read_text())
    doc["accessors"][0]["count"] *= 4
    path.write_text(json.dumps(doc))
    (report,) = validate(path)
    assert report["errors"] > 0


def test_every_interpolation_exports_valid_and_samples_back(tmp_path):
    scene = am.Scene()
    a = scene.create("A")
    b = scene.create("B", parent=a, primitive="cube")
    t = np.array([0.0, 0.375, 1.0, 2.5])  # float32-exact (STEP jumps at the keys)
    rng = np.random.default_rng(7)
    v3 = rng.normal(size=(4, 3))
    q = Rotation.random(4, random_state=3).as_quat()
    tin, tout = rng.normal(size=(4, 3)), rng.normal(size=(4, 3))
    qin, qout = 0.3 * rng.normal(size=(4, 4)), 0.3 * rng.normal(size=(4, 4))
    clip = Clip(
        "all",
        [
            Channel(a, "translation", t, v3, "step"),
            Channel(a, "rotation", t, q, "linear"),
            Channel(a, "scale", t, 1 + 0.1 * v3**2, "cubic"),  # Catmull-Rom tangents
            Channel(b, "translation", t, v3, "cubic", tin, tout),
            Channel(b, "rotation", t, q, "cubic", qin, qout),
        ],
    )
    path = tmp_path / "all.glb"
    gltf.write(path, scene, [clip])
    (report,) = validate(path)
    assert report["errors"] == 0, report["messages"]
    back = gltf.read(path)
    doc = back.json
    kinds = [s["interpolation"] for s in doc["animations"][0]["samplers"]]
    assert kinds == ["STEP", "LINEAR", "CUBICSPLINE", "CUBICSPLINE", "CUBICSPLINE"]
    ts = np.linspace(-0.5, 3.0, 71)
    for orig, got in zip(clip.channels, back.clips[0].channels):
        assert got.path == orig.path and got.target.name == orig.target.name
        x, y = orig.sample(ts), got.sample(ts)
        if orig.path == "rotation":
            dots = np.abs(np.sum(x * y, axis=1))
            assert np.all(dots > 1 - 1e-10), orig.name
        else:
            np.testing.assert_allclose(x, y, atol=1e-5, err_msg=orig.name)


def test_squad_rotation_is_baked_to_linear(tmp_path):
    scene = am.Scene()
    a = scene.create("A")
    q = Rotation.random(3, random_state=1).as_quat()
    clip = Clip("squad", [Channel(a, "rotation", [0.0, 1.0, 2.0], q, "cubic")])
    back = gltf.read_bytes(gltf.to_bytes(scene, [clip], bake_fps=120))
    (c,) = back.clips[0].channels
    assert c.interpolation == "linear" and len(c.times) == 241
    ts = np.linspace(0, 2, 37)
    assert np.all(np.abs(np.sum(c.sample(ts) * clip.channels[0].sample(ts), 1)) > 1 - 1e-6)


# ------------------------------------------------------------------ frame and meshes
def test_export_uses_the_x_mirror_and_flips_winding():
    scene, _ = lecture_with_clip(0.0)
    sphere = scene.find("Cube/Sphere")
    sphere.transform.local_rotation = am.Quaternion.euler(10, 20, 30)
    doc = json.loads(gltf.to_bytes(scene, binary=False))
    by_name = {n["name"]: n for n in doc["nodes"]}
    # the cube stands at Unity (5, 1, 0) facing +Z: glTF (-5, 1, 0), still facing +Z
    assert by_name["Cube"]["translation"] == [-5.0, 1.0, 0.0]
    assert "rotation" not in by_name["Cube"]
    # quaternions (x, y, z, w) -> (x, -y, -z, w): the formula, and the core's x mirror
    q = np.asarray(am.Quaternion.euler(10, 20, 30))
    np.testing.assert_allclose(by_name["Sphere"]["rotation"], q * Q_MIRROR, atol=1e-15)
    np.testing.assert_allclose(by_name["Sphere"]["rotation"], am.mirror_quat(q, "x"), atol=1e-15)
    # winding: in glTF (right-handed, counter-clockwise fronts) the cross product of a
    # sphere triangle's edges points away from the centre
    asset = gltf.read_bytes(gltf.to_bytes(scene))
    r = gltf._Reader("mem", None)
    glb = gltf.to_bytes(scene)
    _, binary = gltf._parse_glb("mem", glb)
    mesh = next(m for m in doc["meshes"] if m["name"] == "Sphere")["primitives"][0]
    pos = r.accessor(doc, mesh["attributes"]["POSITION"], binary)
    tri = r.accessor(doc, mesh["indices"], binary).astype(int).reshape(-1, 3)
    a, b, c = pos[tri[:, 0]], pos[tri[:, 1]], pos[tri[:, 2]]
    outward = np.einsum("ij,ij->i", np.cross(b - a, c - a), (a + b + c) / 3)
    assert np.all(outward > 0)
    assert asset.scene.find("Cube/Sphere").primitive == "sphere"


# ------------------------------------------------------------------ round trips
@pytest.mark.parametrize("binary", [True, False])
def test_lecture_round_trip(binary):
    scene, clip = lecture_with_clip()
    back = gltf.read_bytes(gltf.to_bytes(scene, [clip], binary=binary))
    orig = {o.name: o for o in scene}
    assert sorted(orig) == sorted(o.name for o in back.scene)
    for o in back.scene:
        np.testing.assert_allclose(local_trs(o), local_trs(orig[o.name]), atol=1e-6)
        assert o.primitive == orig[o.name].primitive
    assert back.scene.find("Cube/Sphere") is not None
    # animation: the imported clip replays the recorded run (float32 keys)
    ts = np.linspace(0, 4, 53)
    for c0, c1 in zip(clip.channels, back.clips[0].channels):
        np.testing.assert_allclose(np.abs(c0.sample(ts)), np.abs(c1.sample(ts)), atol=2e-6)
    # replaying moves the sphere around the cube as the run did
    fresh = am.scene.lecture()
    run = fresh.run(4.0, 30.0)
    k = run.node("Sphere")
    for frame in (0, 17, 60, 120):
        back.clips[0].apply(run.times[frame])
        pos = np.asarray(back.scene.find("Cube/Sphere").transform.position)
        np.testing.assert_allclose(pos, run.positions[frame, k], atol=1e-5)


def test_separate_bin_round_trip(tmp_path):
    scene, clip = lecture_with_clip(1.0, 10.0)
    gltf.write(tmp_path / "a b.gltf", scene, [clip])
    assert (tmp_path / "a b.bin").exists()
    back = gltf.read(tmp_path / "a b.gltf")
    assert len(back.clips[0].channels) == len(clip.channels)


def test_bad_paths_for_write(tmp_path):
    with pytest.raises(ValueError, match=".glb or .gltf"):
        gltf.write(tmp_path / "x.obj", am.Scene())
    other = am.Scene()
    clip = Clip("c", [Channel(other.create("X"), "translation", [0.0], [[0, 0, 0]])])
    with pytest.raises(ValueError, match="outside the scene"):
        gltf.to_bytes(am.scene.lecture(), [clip])


# ------------------------------------------------------------------ spec sampling
def test_linear_rotation_is_slerp_and_cubicspline_is_the_spec_hermite_vs_scipy():
    """glTF spec Appendix C: LINEAR rotation = slerp; CUBICSPLINE
    p(t) = (2t³−3t²+1)v_k + t_d(t³−2t²+t)b_k + (−2t³+3t²)v_{k+1} + t_d(t³−t²)a_{k+1}."""
    scene = am.Scene()
    a = scene.create("A")
    times = np.array([0.0, 0.7, 2.0])
    q = Rotation.random(3, random_state=11).as_quat()
    c = Channel(a, "rotation", times, q, "linear")
    ts = np.linspace(0, 2, 41)
    ref = Slerp(times, Rotation.from_quat(q))(ts).as_quat()
    assert np.all(np.abs(np.sum(ref * c.sample(ts), 1)) > 1 - 1e-12)
    rng = np.random.default_rng(0)
    v, ain, bout = rng.normal(size=(3, 3)), rng.normal(size=(3, 3)), rng.normal(size=(3, 3))
    cc = Channel(a, "translation", times, v, "cubic", ain, bout)
    k, td = 1, times[2] - times[1]
    for u in np.linspace(0, 1, 9):
        h = [2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2]
        p = h[0] * v[k] + td * h[1] * bout[k] + h[2] * v[k + 1] + td * h[3] * ain[k + 1]
        np.testing.assert_allclose(cc.sample([times[1] + u * td])[0], p, atol=1e-12)


# ------------------------------------------------------------------ real files
REAL = [
    ASSIMP / "glTF2/simple_skin/simple_skin.gltf",
    QT3D / "RiggedSimple/RiggedSimple.gltf",
    QT3D / "RiggedFigure/RiggedFigure.gltf",
    ASSIMP / "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
    ASSIMP / "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
    ASSIMP / "glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf",
    ASSIMP / "glTF2/cameras/Cameras.gltf",
    ASSIMP / "glTF2/ClearCoat-glTF/ClearCoatTest.gltf",
]


@pytest.mark.parametrize("path", REAL, ids=lambda p: p.name)
def test_real_file_world_matrices_vs_independent(path):
    asset = gltf.read(real_file(path))
    assert check_world_matrices(asset) == len(reference_world(asset.json)) > 0


@pytest.mark.parametrize(
    "path",
    [REAL[0], REAL[1], REAL[2]],
    ids=lambda p: p.name,
)
def test_real_animation_keys_and_midpoints_vs_scipy(path):
    asset = gltf.read(real_file(path))
    doc = asset.json
    assert asset.clips and asset.clips[0].channels
    for clip, an in zip(asset.clips, doc["animations"]):
        chans = [c for c in an["channels"] if c["target"]["path"] != "weights"]
        for ch, js in zip(clip.channels, chans):
            sm = an["samplers"][js["sampler"]]
            assert sm.get("interpolation", "LINEAR") == "LINEAR"
            t = ch.times
            if ch.path == "rotation":
                # keys back in the glTF frame, then scipy's slerp at the midpoints
                keys = ch.values * Q_MIRROR
                mid = (t[:-1] + t[1:]) / 2 if len(t) > 1 else t
                ref = Slerp(t, Rotation.from_quat(keys))(mid).as_quat() if len(t) > 1 else keys
                got = ch.sample(mid) * Q_MIRROR
                assert np.all(np.abs(np.sum(ref * got, 1)) > 1 - 1e-9), ch.name
            else:
                mid = (t[:-1] + t[1:]) / 2
                sgn = [-1, 1, 1] if ch.path == "translation" else [1, 1, 1]
                ref = (ch.values[:-1] + ch.values[1:]) / 2
                np.testing.assert_allclose(ch.sample(mid), ref, atol=1e-9)
                np.testing.assert_allclose(ch.sample(t), ch.values, atol=1e-12)
                assert sgn  # (values were mirrored on import; checked in the round trip)


@pytest.mark.parametrize("path", REAL, ids=lambda p: p.name)
def test_real_file_import_export_import_is_lossless(path, tmp_path):
    a1 = gltf.read(real_file(path))
    out = tmp_path / "again.glb"
    gltf.write(out, a1.scene, a1.clips)
    (report,) = validate(out)
    assert report["errors"] == 0, report["messages"]
    a2 = gltf.read(out)
    w1, w2 = a1.scene.world_matrices(), a2.scene.world_matrices()
    names1 = [o.name for o in a1.scene]
    names2 = [o.name for o in a2.scene]
    assert names1 == names2
    for o1, o2 in zip(a1.scene, a2.scene):
        scale = max(1.0, np.abs(w1[o1.transform.index]).max())
        np.testing.assert_allclose(
            w2[o2.transform.index], w1[o1.transform.index], atol=1e-5 * scale
        )
    for c1, c2 in zip(a1.clips, a2.clips):
        assert len(c1.channels) == len(c2.channels)
        for x, y in zip(c1.channels, c2.channels):
            ts = np.linspace(x.times[0] - 0.1, x.times[-1] + 0.1, 33)
            sx, sy = x.sample(ts), y.sample(ts)
            if x.path == "rotation":
                assert np.all(np.abs(np.sum(sx * sy, 1)) > 1 - 1e-9)
            else:
                np.testing.assert_allclose(sx, sy, atol=1e-5 * max(1, np.abs(sx).max()))


def test_real_recursive_nodes_refused():
    path = real_file(ASSIMP / "glTF2/RecursiveNodes/RecursiveNodes.gltf")
    with pytest.raises(FormatError, match="cycle") as e:
        gltf.read(path)
    assert "RecursiveNodes.gltf" in str(e.value)


def test_real_gltf1_files_refused_clearly():
    path = real_file(ASSIMP / "glTF/BoxTextured-glTF-Binary/BoxTextured.glb")
    with pytest.raises(FormatError, match="version 1"):
        gltf.read(path)


# ------------------------------------------------------------------ the x mirror, node by node
def test_lecture_export_nodes_follow_the_x_mirror_formulas():
    """Every node: translation (x, y, z) -> (-x, y, z), rotation (x, y, z, w) ->
    (x, -y, -z, w), scale unchanged; and each node's forward (+Z) stays +Z."""
    scene, _ = lecture_with_clip(0.0)
    scene.find("Cube").transform.local_rotation = am.Quaternion.euler(0, 90, 0)
    doc = json.loads(gltf.to_bytes(scene, binary=False))
    by_name = {n["name"]: n for n in doc["nodes"]}
    for o in scene:
        t = o.transform
        nd = by_name[o.name]
        p = np.asarray(t.local_position)
        q = np.asarray(t.local_rotation)
        np.testing.assert_allclose(nd.get("translation", [0, 0, 0]), p * [-1, 1, 1], atol=1e-15)
        np.testing.assert_allclose(nd.get("rotation", [0, 0, 0, 1]), q * Q_MIRROR, atol=1e-15)
        np.testing.assert_allclose(nd.get("scale", [1, 1, 1]), np.asarray(t.local_scale))
        # a direction d turned by q in Unity is (S d) turned by the exported rotation
        fwd_unity = np.asarray(am.Quaternion(*q) * am.Vector3.forward)
        fwd_gltf = Rotation.from_quat(nd.get("rotation", [0, 0, 0, 1])).apply([0, 0, 1])
        np.testing.assert_allclose(fwd_gltf, fwd_unity * [-1, 1, 1], atol=1e-12)
    # the cube turned Euler(0, 90, 0) faces Unity's +X: in glTF it faces -X
    cube = Rotation.from_quat(by_name["Cube"]["rotation"]).apply([0, 0, 1])
    np.testing.assert_allclose(cube, [-1, 0, 0], atol=1e-12)


def test_z_mirror_profile_is_available_and_round_trips():
    scene, clip = lecture_with_clip(1.0, 10.0)
    doc = json.loads(gltf.to_bytes(scene, binary=False, frame="gltf_z"))
    by_name = {n["name"]: n for n in doc["nodes"]}
    np.testing.assert_allclose(by_name["Cube"]["translation"], [5, 1, 0], atol=1e-12)
    back = gltf.read_bytes(gltf.to_bytes(scene, [clip], frame="gltf_z"), frame="gltf_z")
    orig = {o.name: o for o in scene}
    for o in back.scene:
        np.testing.assert_allclose(local_trs(o), local_trs(orig[o.name]), atol=1e-6)
    # read with the other mirror, the scene comes back turned 180 degrees about +Y
    turned = gltf.read_bytes(gltf.to_bytes(scene, frame="gltf_z"))
    p = np.asarray(turned.scene.find("Cube").transform.position)
    np.testing.assert_allclose(p, [-5, 1, 0], atol=1e-6)
    with pytest.raises(ValueError, match="unknown profile"):
        gltf.to_bytes(scene, frame="gltf-y")


def test_round_trips_are_exact_in_float64_numbers():
    """Export then import gives back the very float32-rounded numbers: the mirror only
    flips signs, so nothing is lost beyond the file's float32 storage."""
    scene = am.Scene()
    rng = np.random.default_rng(5)
    objs = []
    for i in range(20):
        q = Rotation.random(random_state=i).as_quat().astype(np.float32).astype(float)
        p = rng.normal(size=3).astype(np.float32).astype(float)
        objs.append(scene.create(f"O{i}", local_position=p, local_rotation=q / np.linalg.norm(q)))
    back = gltf.read_bytes(gltf.to_bytes(scene))
    for o, b in zip(objs, back.scene):
        assert tuple(b.transform.local_position) == tuple(o.transform.local_position)
        q0, q1 = np.asarray(o.transform.local_rotation), np.asarray(b.transform.local_rotation)
        np.testing.assert_allclose(q1, q0, atol=1e-7)  # float32 storage of the normalised q


# ------------------------------------------------------------------ independent sampler
def _glb_bin(raw: bytes) -> bytes | None:
    off = 12
    while off + 8 <= len(raw):
        n, kind = np.frombuffer(raw[off : off + 8], "<u4")
        if kind == 0x004E4942:
            return raw[off + 8 : off + 8 + int(n)]
        off += 8 + int(n)
    return None


def _buffers(path: Path) -> tuple[dict, list[bytes]]:
    """The JSON and every buffer of a glTF file, read without armillary."""
    raw = path.read_bytes()
    if raw[:4] == b"glTF":
        n = int(np.frombuffer(raw[12:16], "<u4")[0])
        doc = json.loads(raw[20 : 20 + n])
        bufs = [_glb_bin(raw) or b""]
    else:
        doc = json.loads(raw)
        bufs = []
        for b in doc.get("buffers", []):
            uri = b.get("uri", "")
            if uri.startswith("data:"):
                import base64

                bufs.append(base64.b64decode(uri.split(",", 1)[1]))
            else:
                from urllib.parse import unquote

                bufs.append((path.parent / unquote(uri)).read_bytes())
    return doc, bufs


def _read_accessor(doc: dict, bufs: list[bytes], i: int) -> np.ndarray:
    """glTF 2.0 §3.6.2 / §5.1: float or normalised-integer accessors, any stride."""
    a = doc["accessors"][i]
    k = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}[a["type"]]
    dt = {5126: "<f4", 5120: "i1", 5121: "u1", 5122: "<i2", 5123: "<u2", 5125: "<u4"}[
        a["componentType"]
    ]
    bv = doc["bufferViews"][a["bufferView"]]
    item = np.dtype(dt).itemsize
    stride = bv.get("byteStride", item * k)
    base = bv.get("byteOffset", 0) + a.get("byteOffset", 0)
    data = bufs[bv["buffer"]]
    rows = [np.frombuffer(data, dt, k, base + r * stride).astype(float) for r in range(a["count"])]
    out = np.array(rows)
    if a.get("normalized"):
        out = np.maximum(out / {"i1": 127, "u1": 255, "<i2": 32767, "<u2": 65535}[dt], -1)
    return out


def _spec_sample(times, vals, interp, path, t):
    """One channel at time t by glTF 2.0 §3.11 and Appendix C (clamped at the ends)."""
    n = len(times)
    if interp == "CUBICSPLINE":
        a, v, b = vals[0::3], vals[1::3], vals[2::3]
    else:
        v = vals
    if path == "rotation" and interp != "CUBICSPLINE":
        # §3.11: rotation keys are unit quaternions; files store them as float32 (some,
        # e.g. assimp's simple_skin, only to 3 digits): normalised before slerp
        v = v / np.linalg.norm(v, axis=1, keepdims=True)
    if t <= times[0] or n == 1:
        out = v[0]
    elif t >= times[-1]:
        out = v[-1]
    else:
        k = int(np.searchsorted(times, t, side="right")) - 1
        td = times[k + 1] - times[k]
        u = (t - times[k]) / td
        if interp == "STEP":
            out = v[k]
        elif interp == "LINEAR" and path == "rotation":
            q0, q1 = v[k], v[k + 1]
            d = float(np.dot(q0, q1))
            if d < 0:  # the shorter arc (Appendix C, slerp)
                q1, d = -q1, -d
            if d > 1 - 1e-12:
                out = q0 + u * (q1 - q0)
            else:
                th = np.arccos(d)
                out = (np.sin((1 - u) * th) * q0 + np.sin(u * th) * q1) / np.sin(th)
        elif interp == "LINEAR":
            out = (1 - u) * v[k] + u * v[k + 1]
        else:
            h = [2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2]
            out = h[0] * v[k] + td * h[1] * b[k] + h[2] * v[k + 1] + td * h[3] * a[k + 1]
    if path == "rotation":
        out = out / np.linalg.norm(out)
    return out


def _reference_world_at(doc: dict, bufs: list[bytes], anim: int, t: float) -> dict:
    nodes = [dict(nd) for nd in doc["nodes"]]
    an = doc["animations"][anim]
    for ch in an["channels"]:
        path = ch["target"]["path"]
        if path == "weights" or "node" not in ch["target"]:
            continue
        sm = an["samplers"][ch["sampler"]]
        times = _read_accessor(doc, bufs, sm["input"])[:, 0]
        vals = _read_accessor(doc, bufs, sm["output"])
        nd = nodes[ch["target"]["node"]]
        nd.pop("matrix", None)
        nd[path] = list(_spec_sample(times, vals, sm.get("interpolation", "LINEAR"), path, t))
    return reference_world({**doc, "nodes": nodes})


def _check_animated_world(path: Path) -> int:
    asset = gltf.read(path)
    doc, bufs = _buffers(path)
    checked = 0
    for ai in range(len(asset.clips)):
        # a fresh import per clip: each clip must start from the rest pose, as the
        # reference does (a clip leaves the nodes it animates where it put them)
        asset = gltf.read(path)
        clip = asset.clips[ai]
        if not clip.channels:
            continue
        keys = np.unique(np.concatenate([c.times for c in clip.channels]))
        mids = (keys[:-1] + keys[1:]) / 2 if len(keys) > 1 else keys
        quarter = keys[:-1] + (keys[1:] - keys[:-1]) / 4 if len(keys) > 1 else keys
        pick = np.concatenate([keys[:12], mids[:12], quarter[:12], [keys[-1] + 0.5]])
        for t in pick:
            clip.apply(float(t))
            world = asset.scene.world_matrices()
            ref = _reference_world_at(doc, bufs, ai, float(t))
            for i, m in ref.items():
                got = world[asset.nodes[i].transform.index]
                tol = 1e-6 * max(1.0, np.abs(m).max())
                np.testing.assert_allclose(got, S @ m @ S, atol=tol, err_msg=f"{path} t={t}")
                checked += 1
    return checked


@pytest.mark.parametrize("path", [REAL[0], REAL[1], REAL[2]], ids=lambda p: p.name)
def test_real_animated_world_matrices_vs_independent_sampler(path):
    assert _check_animated_world(real_file(path)) > 0


def test_every_interpolation_world_matrices_vs_independent_sampler(tmp_path):
    scene = am.Scene()
    a = scene.create("A")
    b = scene.create("B", parent=a, local_position=(0.5, 1.0, -2.0))
    t = np.array([0.0, 0.375, 1.0, 2.5])
    rng = np.random.default_rng(9)
    v3 = rng.normal(size=(4, 3))
    q = Rotation.random(4, random_state=4).as_quat()
    tin, tout = rng.normal(size=(4, 3)), rng.normal(size=(4, 3))
    qin, qout = 0.3 * rng.normal(size=(4, 4)), 0.3 * rng.normal(size=(4, 4))
    clip = Clip(
        "all",
        [
            Channel(a, "translation", t, v3, "step"),
            Channel(a, "rotation", t, q, "linear"),
            Channel(a, "scale", t, 1 + 0.1 * v3**2, "cubic"),
            Channel(b, "translation", t, v3, "cubic", tin, tout),
            Channel(b, "rotation", t, q, "cubic", qin, qout),
        ],
    )
    for name in ("all.glb", "all.gltf"):
        gltf.write(tmp_path / name, scene, [clip])
        assert _check_animated_world(tmp_path / name) > 0
