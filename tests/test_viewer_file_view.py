"""``armillary view FILE`` (armillary.viewer.file_view): what a file becomes for viewing,
and in a real browser the animated model (its pixels move over time) and the clip
selector, for a .glb and a .bvh."""

from __future__ import annotations

import io
import time

import numpy as np
import pytest
from test_interop_bvh import six_channel

import armillary as am
from armillary.interop import Channel, Clip, FormatError, gltf
from armillary.viewer.screenshots import dismiss_notices
from demo_pages import field, poll, read, shot

pytest.importorskip("viser")
from armillary.viewer import file_view  # noqa: E402


def lecture_glb(tmp_path):
    """A cube with an orbiting sphere and two clips: a run along +X and a spin."""
    scene = am.Scene("Two clips")
    cube = scene.create("Cube", primitive="cube", local_position=(0, 0.5, 0))
    sphere = scene.create("Sphere", parent=cube, primitive="sphere", local_position=(1.5, 0, 0))
    t = [0.0, 1.0, 2.0]
    run = Clip(
        "Run",
        [
            Channel(cube, "translation", t, [[-2, 0.5, 0], [0, 1.5, 0], [2, 0.5, 0]]),
            Channel(sphere, "translation", t, [[1.5, 0, 0], [0, 1.5, 0], [-1.5, 0, 0]]),
        ],
    )
    qs = [am.Quaternion.euler(0, a, 0) for a in (0, 120, 240, 359)]
    spin = Clip("Spin", [Channel(cube, "rotation", [0.0, 1.0, 2.0, 3.0], qs)])
    path = tmp_path / "two_clips.glb"
    gltf.write(path, scene, [run, spin])
    return path


def test_load_reads_meshes_bones_and_clips(tmp_path):
    g = file_view.load(lecture_glb(tmp_path))
    assert [c.name for c in g.clips] == ["Run", "Spin"]
    assert len(g.static) == 2 and not g.skinned  # Cube, Sphere
    b_path = tmp_path / "six.bvh"
    b_path.write_text(six_channel())
    b = file_view.load(b_path)
    assert len(b.clips) == 1 and len(b.static) == 5  # one bone mesh per joint
    # the extent holds the rest pose: every joint is inside it
    world = b.scene.world_matrices()
    lo, hi = b.extent.min(axis=0), b.extent.max(axis=0)
    for o in b.scene:
        p = world[o.transform.index][:3, 3]
        assert np.all(p >= lo - 1e-9) and np.all(p <= hi + 1e-9)
    # posing goes through the shared, locked scene
    w0, _ = b.pose_at(0, 0.0)
    w1, _ = b.pose_at(0, 0.1)
    assert not np.allclose(w0, w1)
    with pytest.raises(FormatError, match="opens .gltf, .glb and .bvh"):
        file_view.load(tmp_path / "x.obj")


def test_load_deforms_morph_targets_by_the_weights_channel():
    from test_interop_gltf import real_file
    from test_interop_morph import MORPH_CUBE

    g = file_view.load(real_file(MORPH_CUBE))
    (m,) = g.skinned  # a mesh with morph targets is deformed every frame, like a skinned one
    assert m.n_targets == 2 and not g.static
    world = g.scene.world_matrices()[m.node.transform.index]
    for t in (0.0, 1.0, 3.3):
        _, (v,) = g.pose_at(0, t)
        w = g.clips[0].sample_weights(t)[m.node]
        want = m.morphed_vertices(w) @ world[:3, :3].T + world[:3, 3]
        np.testing.assert_allclose(v, want, rtol=1e-5, atol=1e-5)
    _, (v0,) = g.pose_at(0, 0.0)
    _, (v1,) = g.pose_at(0, 1.0)
    assert np.abs(v1 - v0).max() > 0.1  # the cube changes shape


def _view_pixels(page) -> np.ndarray:
    from PIL import Image

    a = np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB"), dtype=np.int32)
    return a[:, : int(a.shape[1] * 0.6)]


def _moving(page, what: str) -> int:
    """Pixels of the 3D view that change over 0.6 s of playing (a few frames)."""
    a = _view_pixels(page)
    time.sleep(0.6)
    b = _view_pixels(page)
    changed = int((np.abs(a - b).max(axis=2) > 30).sum())
    shot(page, f"view_{what}")
    return changed


def _open(browser, app):
    ctx = browser.new_context(viewport={"width": 1280, "height": 800})
    page = ctx.new_page()
    page.set_default_timeout(30_000)
    page.goto(app.url)
    poll(lambda: app.views, 60)
    poll(lambda: read(page, "Shown") != "", 30)
    dismiss_notices(page)
    return ctx, page, app.view()


@pytest.mark.parametrize("kind", ["glb", "bvh", "skinned"])
def test_view_plays_the_file_and_the_clip_selector_works(browser, tmp_path, kind):
    if kind == "glb":
        path = lecture_glb(tmp_path)
    elif kind == "skinned":  # a skinned mesh, deformed every frame by the core's kernel
        from test_interop_gltf_skins import RIGGED, real_file

        path = real_file(RIGGED[1])  # RiggedSimple.gltf
    else:
        path = tmp_path / "six.bvh"
        path.write_text(six_channel(frames=60))
    app = file_view.serve(path, port=0)
    try:
        ctx, page, view = _open(browser, app)
        try:
            # a tab opens with the first clip that moves: RiggedSimple's first holds its
            # joint still, so it opens with its second
            assert view.playing and view.clip == (1 if kind == "skinned" else 0)
            if kind == "skinned":
                view.select("animation0")
                assert view.clip == 0
                view.select("animation1")
                assert view.clip == 1
            t0 = view.t
            poll(lambda: view.t != t0, 10)  # the clock runs
            assert poll(lambda: _moving(page, kind) > 200, 60)  # the model moves on screen
            # pause: the picture holds still
            page.get_by_text("Playing", exact=True).click(no_wait_after=True)
            poll(lambda: not view.playing, 10)
            time.sleep(0.5)
            # the picture comes to rest (frames already sent may still be drawing)
            assert poll(lambda: _moving(page, f"{kind}_paused") < 50, 15)
            # scrub: the time slider's value poses the model
            view.g_time.value = 0.5 * view.duration
            poll(lambda: abs(view.t - 0.5 * view.duration) < 1e-2, 10)
            if kind == "glb":
                field(page, "Clip").click(no_wait_after=True)
                page.get_by_role("option", name="Spin", exact=True).click(no_wait_after=True)
                poll(lambda: view.clip == 1, 10)
                poll(lambda: read(page, "Shown").startswith("Spin at"), 10)
                assert view.duration == pytest.approx(3.0)
        finally:
            ctx.close()
    finally:
        app.stop()


def test_riggedsimple_second_clip_bends_the_skin_and_the_first_holds_it():
    """What the browser test relies on: the skinned mesh moves in clip 1 (the first clip of
    RiggedSimple keeps its joint at one pose), so pixels that change are the model's."""
    from test_interop_gltf_skins import RIGGED, real_file

    g = file_view.load(real_file(RIGGED[1]))
    (v0,), (v1,) = g.pose_at(1, 0.4)[1], g.pose_at(1, 1.0)[1]
    assert np.abs(v1 - v0).max() > 0.5
    (s0,), (s1,) = g.pose_at(0, 0.4)[1], g.pose_at(0, 1.0)[1]
    assert np.abs(s1 - s0).max() < 1e-6


def test_a_tab_opens_with_the_first_clip_that_moves():
    """load's first_clip: RiggedSimple's second clip (its first holds the pose); a file
    whose only clip moves opens with it; a file whose clips all hold still, with the first."""
    from test_interop_gltf_skins import RIGGED, real_file

    assert file_view.load(real_file(RIGGED[1])).first_clip == 1
    import pathlib
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        moving = pathlib.Path(tmp, "moving.bvh")
        moving.write_text(
            "HIERARCHY\nROOT Hips { OFFSET 0 0 0 CHANNELS 1 Zrotation\n"
            "JOINT Knee { OFFSET 0 -1 0 } }\nMOTION\nFrames: 2\nFrame Time: 0.5\n0\n90\n"
        )
        assert file_view.load(moving).first_clip == 0
        still = pathlib.Path(tmp, "still.bvh")
        still.write_text(moving.read_text().replace("\n90\n", "\n0\n"))
        assert file_view.load(still).first_clip == 0
