"""BVH → glTF with a visible skeleton: every joint segment is a bone mesh sized from its
length, the Khronos validator reports 0 errors and 0 warnings, and three.js's GLTFLoader
in headless Chromium draws the capture and shows it moving."""

from __future__ import annotations

import base64
import functools
import http.server
import os
import shutil
import threading
from pathlib import Path

import numpy as np
import pytest
from test_interop_bvh import BVH_DIR, real_file, six_channel, synthetic
from test_interop_gltf import validate

from armillary import profiles
from armillary.interop import bvh, bvh2gltf, gltf
from demo_pages import SHOTS, require

ROOT = Path(__file__).resolve().parents[1]
W, H = 320, 240


def _bones_of(doc: dict) -> dict[str, int]:
    """Triangles per node mesh, by node name."""
    acc = doc["accessors"]
    out = {}
    for nd in doc["nodes"]:
        if "mesh" in nd:
            prim = doc["meshes"][nd["mesh"]]["primitives"][0]
            out[nd["name"]] = acc[prim["indices"]]["count"] // 3
    return out


@pytest.mark.parametrize("name", ["01_01.bvh", "Boxing_Toes.bvh"])
def test_real_capture_glb_draws_every_segment_and_validates_clean(name, tmp_path):
    src = real_file(BVH_DIR / name)
    out = tmp_path / "capture.glb"
    assert bvh2gltf.main([str(src), str(out)]) == 0
    (report,) = validate(out)
    assert (report["errors"], report["warnings"]) == (0, 0), report["messages"]
    b = bvh.read(src)
    doc = gltf.read(out).json
    tris = _bones_of(doc)
    local = b.local_translations()[0]
    drawn = 0
    for ji, j in enumerate(b.joints):
        segs = [local[k] for k, c in enumerate(b.joints) if c.parent == ji] + j.end_sites
        lengths = np.linalg.norm(np.reshape(segs, (-1, 3)), axis=1)
        bones = int((lengths > 1e-9 * lengths.max()).sum()) if len(segs) and lengths.max() else 0
        assert tris.get(j.name, 0) == 8 * bones, j.name  # 8 triangles per bone
        drawn += bones
    # nearly every segment has a length (CMU's hip links start at the Hips: zero)
    assert drawn > 0.8 * len(b.joints)


def test_bones_reach_each_child_and_are_sized_from_the_segment(tmp_path):
    b = bvh.parse(six_channel(), "six.bvh")
    scene, clip, objs = b.to_scene()
    meshes = bvh2gltf.bone_meshes(b, objs)
    fc = profiles.frame_change("gltf", "unity")
    for ji, j in enumerate(b.joints):
        m = meshes[objs[ji]]
        ends = [fc.points(k.offset) for k in b.joints if k.parent == ji]
        ends += [fc.points(e) for e in j.end_sites]
        assert len(m.triangles) == 8 * len(ends)
        for k, end in enumerate(ends):
            bone = m.vertices[24 * k : 24 * (k + 1)]
            length = np.linalg.norm(end)
            far = bone[np.argmax(np.linalg.norm(bone, axis=1))]
            np.testing.assert_allclose(far, end, atol=1e-12)  # the tip is the child
            # the widest section is BONE_WIDTH x length across, off the bone's axis
            axis = end / length
            radial = bone - np.outer(bone @ axis, axis)
            width = 2 * np.linalg.norm(radial, axis=1).max()
            assert width == pytest.approx(bvh2gltf.BONE_WIDTH * length, rel=1e-12)
        # Unity winding: cross(b - a, c - a) points out of the bone
        v = m.vertices[m.triangles]
        n = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
        centre = v.mean(axis=1)
        for k, end in enumerate(ends):
            sl = slice(8 * k, 8 * (k + 1))
            mid = bvh2gltf._RING_AT * end
            assert np.all(np.einsum("ij,ij->i", n[sl], centre[sl] - mid) > 0)
    path = tmp_path / "six.glb"
    gltf.write(path, scene, [clip], meshes=meshes)
    (report,) = validate(path)
    assert (report["errors"], report["warnings"]) == (0, 0), report["messages"]


def test_bone_mesh_and_meshes_argument_bad_input():
    assert bvh2gltf.bone_mesh(np.zeros((0, 3))) is None
    assert bvh2gltf.bone_mesh([[0, 0, 0]]) is None
    with pytest.raises(ValueError, match="finite"):
        bvh2gltf.bone_mesh([[np.nan, 0, 0]])
    b = bvh.parse(synthetic(0))
    scene, clip, objs = b.to_scene()
    with pytest.raises(ValueError, match="one object per joint"):
        bvh2gltf.bone_meshes(b, objs[:-1])
    m = bvh2gltf.bone_mesh([[0, 1, 0]])
    other = bvh.parse(synthetic(0)).to_scene()[0]
    with pytest.raises(ValueError, match="meshes: .* not an object of the exported scene"):
        gltf.to_bytes(scene, meshes={next(iter(other)): m})
    with pytest.raises(ValueError, match="must be a mapping"):
        gltf.to_bytes(scene, meshes=[m])
    with pytest.raises(ValueError, match="primitives.Mesh"):
        gltf.to_bytes(scene, meshes={objs[0]: "bone"})
    prim = scene.create("P", primitive="cube")
    with pytest.raises(ValueError, match="already draws a cube"):
        gltf.to_bytes(scene, meshes={prim: m})
    bad = bvh2gltf.Mesh(m.vertices, m.normals, m.triangles + 100, "bad")
    with pytest.raises(ValueError, match="triangles must index"):
        gltf.to_bytes(scene, meshes={objs[0]: bad})


def test_no_bones_and_positions_options(tmp_path):
    src = tmp_path / "six.bvh"
    src.write_text(six_channel())
    bare, add = tmp_path / "bare.glb", tmp_path / "add.glb"
    assert bvh2gltf.main([str(src), str(bare), "--no-bones"]) == 0
    assert "meshes" not in gltf.read(bare).json
    assert bvh2gltf.main([str(src), str(add), "--positions", "add"]) == 0
    b_add = bvh.parse(six_channel(), positions="add")
    a = gltf.read(add)
    p = np.asarray(a.scene.find(b_add.joints[1].name).transform.local_position)
    # the additive reading: the first frame's local translation is twice the OFFSET
    want = profiles.frame_change("gltf", "unity").points(2 * b_add.joints[1].offset)
    np.testing.assert_allclose(p, want, rtol=1e-6)


# ------------------------------------------------------------------ three.js in Chromium
class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args: object) -> None:
        pass


@pytest.fixture
def served(tmp_path):
    """A folder served over HTTP with three.js (node_modules) and the page beside it."""
    three = ROOT / "node_modules" / "three"
    require(three.exists(), "node_modules/three is missing (run `npm ci`)")
    site = tmp_path / "site"
    site.mkdir()
    os.symlink(three, site / "three")
    shutil.copy(ROOT / "tests" / "tools" / "three_render.html", site / "index.html")
    handler = functools.partial(_Quiet, directory=str(site))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    yield site, f"http://127.0.0.1:{httpd.server_address[1]}/index.html"
    httpd.shutdown()
    httpd.server_close()


def _render(browser, url: str, times: list[float]) -> tuple[dict, list[np.ndarray]]:
    page = browser.new_page(viewport={"width": W, "height": H})
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    try:
        page.goto(url)
        page.wait_for_function("window.loaded !== undefined", timeout=60_000)
        info = page.evaluate("window.loaded")
        imgs = []
        for t in times:
            raw = base64.b64decode(page.evaluate(f"window.renderAt({t})"))
            imgs.append(np.frombuffer(raw, np.uint8).reshape(H, W, 4)[::-1])
        assert not errors, errors
        return info, imgs
    finally:
        page.close()


def _save(img: np.ndarray, name: str) -> None:
    try:
        from PIL import Image
    except ImportError:
        return
    SHOTS.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.ascontiguousarray(img[..., :3])).save(SHOTS / name)


def test_three_js_draws_the_capture_and_it_moves(browser, served):
    site, url = served
    src = real_file(BVH_DIR / "01_01.bvh")
    assert bvh2gltf.main([str(src), str(site / "model.glb")]) == 0
    b = bvh.read(src)
    late = 0.5 * b.n_frames * b.frame_time
    info, (first, mid) = _render(browser, url, [0.0, late])
    assert info["animations"] == 1 and info["meshes"] >= len(b.joints) - 5
    _save(first, "bvh_threejs_t0.png")
    _save(mid, "bvh_threejs_mid.png")
    lit = [int((im[..., :3].max(axis=2) > 40).sum()) for im in (first, mid)]
    assert min(lit) > 300, lit  # the skeleton is drawn (not an empty scene)
    moved = (np.abs(first[..., :3].astype(int) - mid[..., :3].astype(int)).max(axis=2) > 40).sum()
    assert moved > 100, (lit, int(moved))  # and it plays: pixels change between the times
    # without bones three.js shows nothing: the test can tell
    assert bvh2gltf.main([str(src), str(site / "model.glb"), "--no-bones"]) == 0
    _, (bare,) = _render(browser, url, [0.0])
    assert int((bare[..., :3].max(axis=2) > 40).sum()) == 0
