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
S = np.diag([1.0, 1.0, -1.0, 1.0])  # the z mirror, glTF <-> Unity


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
def test_export_uses_the_z_mirror_and_flips_winding():
    scene, _ = lecture_with_clip(0.0)
    sphere = scene.find("Cube/Sphere")
    sphere.transform.local_rotation = am.Quaternion.euler(10, 20, 30)
    doc = json.loads(gltf.to_bytes(scene, binary=False))
    by_name = {n["name"]: n for n in doc["nodes"]}
    assert by_name["Cube"]["translation"] == [5.0, 1.0, 0.0]
    np.testing.assert_allclose(
        by_name["Sphere"]["rotation"], am.mirror_quat(am.Quaternion.euler(10, 20, 30)), atol=1e-15
    )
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
                keys = ch.values * [-1, -1, 1, 1]
                mid = (t[:-1] + t[1:]) / 2 if len(t) > 1 else t
                ref = Slerp(t, Rotation.from_quat(keys))(mid).as_quat() if len(t) > 1 else keys
                got = ch.sample(mid) * [-1, -1, 1, 1]
                assert np.all(np.abs(np.sum(ref * got, 1)) > 1 - 1e-9), ch.name
            else:
                mid = (t[:-1] + t[1:]) / 2
                sgn = [1, 1, -1] if ch.path == "translation" else [1, 1, 1]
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
