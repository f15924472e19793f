"""``armillary demo`` in a real browser, one tab: every lab's readouts against the core.

The fixtures and helpers (Chromium through Playwright, the demo in-process) are in
``demo_pages.py``; the tests with several tabs at once are in ``test_demo_classroom.py``.
"""

from __future__ import annotations

import io
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.request

import numpy as np
import pytest

import armillary as am
from armillary.cli_convert import fmt, fmt_matrix, fmt_vec
from armillary.viewer import frames
from armillary.viewer.screenshots import shoot_labs
from demo_pages import (
    SHOTS,
    button_colour,
    canvas_stats,
    click_checkbox,
    colour_pixels,
    field,
    open_tab,
    poll,
    read,
    set_until,
    shot,
    show_lab,
    until_reads,
)

IN_CI = bool(os.environ.get("CI"))


@pytest.fixture(scope="module")
def tab(browser, demo):
    ctx, pg, view = open_tab(browser, demo)
    yield pg, view
    ctx.close()


@pytest.fixture(scope="module")
def page(tab):
    return tab[0]


@pytest.fixture(scope="module")
def view(tab):
    return tab[1]


def test_canvas_renders_the_scene(page):
    # the first frame can take ~10 s in software GL: poll the pixels
    def rendered():
        std, colours = canvas_stats(page)
        return (std, colours) if std > 12 and colours > 60 else None

    std, colours = poll(rendered, 40)
    shot(page, "scene")
    assert std > 12 and colours > 60


def test_cube_and_sphere_animate(page, view):
    show_lab(page, "Scene")
    until_reads(page, "Selected object", "Cube")
    a = poll(lambda: read(page, "World position"))
    b = poll(lambda: (v := read(page, "World position")) != a and v)
    assert a != b  # the Mover moved the Cube
    view.labs["Scene"].select("Sphere")
    until_reads(page, "Parent", "Cube")
    s1 = read(page, "World position")
    s2 = poll(lambda: (v := read(page, "World position")) != s1 and v)
    assert s1 != s2  # the Orbit (and its parent) moved the Sphere
    # and the two objects are in different places
    cube = view.labs["Scene"].object("Cube").transform.position
    sphere = view.labs["Scene"].object("Sphere").transform.position
    assert (cube - sphere).magnitude > 0.5


def test_selecting_a_node_shows_its_matrices(page, view):
    show_lab(page, "Scene")
    click_checkbox(page, "Playing")
    poll(lambda: not view.labs["Scene"].playing)
    # choose the Sphere in the dropdown, through the page
    field(page, "Selected object").click(no_wait_after=True)
    page.get_by_role("option", name="Sphere", exact=True).click(no_wait_after=True)
    until_reads(page, "Selected object", "Sphere")
    sv = view.labs["Scene"]
    t = sv.object("Sphere").transform

    def matrices_shown():
        txt = page.inner_text("body")
        return txt if "Sphere: world matrix" in txt else None

    body = poll(matrices_shown)

    for m in (
        am.Matrix4x4.trs(t.local_position, t.local_rotation, t.local_scale),
        t.local_to_world_matrix,
    ):
        for row in fmt_matrix(np.asarray(m), 4).splitlines():
            assert row in body
    assert read(page, "World position") == fmt_vec(t.position, 4)
    assert read(page, "Lossy scale") == fmt_vec(t.lossy_scale, 4)
    shot(page, "scene_selected")


def test_orientation_sliders_drive_the_readouts(page, view):
    show_lab(page, "Orientation")
    q = am.Quaternion.euler(30, 60, 45)
    set_until(
        page,
        {"Angle 1": 30.0, "Angle 2": 60.0, "Angle 3": 45.0},
        lambda: read(page, "Quaternion (x, y, z, w)") == fmt_vec(q, 6),
    )
    m = am.quat_to_matrix(q)
    for i in range(3):
        assert read(page, f"Matrix row {i + 1}") == fmt_vec(m[i], 6)
    axis, angle = am.conversions.quat_to_axis_angle(q, degrees=True)
    assert read(page, "Axis / angle (deg)") == f"{fmt_vec(axis, 6)}, {fmt(angle, 4)}"
    assert read(page, "Rotation vector (rad)") == fmt_vec(am.quat_to_rotvec(q), 6)
    assert read(page, "Gimbal lock").startswith("free")
    shot(page, "orientation")
    # x = 90 is Unity's gimbal lock (intrinsic YXZ, middle angle 90)
    set_until(page, {"Angle 1": 90}, lambda: read(page, "Gimbal lock").startswith("LOCKED"), 20.0)
    body = page.inner_text("body")
    assert "Gimbal lock" in body
    assert am.gimbal_lock(am.Quaternion.euler(90, 60, 45), "YXZ").locked
    # Unity's order: the outer ring is y (Angle 2), the inner z (Angle 3); the read-back
    # zeroes z and gives y the combined turn: (90, 15, 0) for sliders (90, 60, 45)
    assert "the outer Y ring (Angle 2) and the inner Z ring (Angle 3)" in body
    back = fmt_vec(am.Quaternion.euler(90, 60, 45).euler_angles, 1).replace("-0.0", "0.0")
    assert back == "(90.0, 15.0, 0.0)"
    assert "Read back from the rotation: (90.0, 15.0, 0.0)" in body
    assert "Angle 3 is set to 0 and Angle 2 carries" in body
    assert "magenta" in body and "orange" not in body
    shot(page, "orientation_gimbal_lock")
    # the handedness switch
    page.get_by_role("button", name="Right-handed", exact=True).click(no_wait_after=True)
    until_reads(page, "Shown in", "Right-handed")
    assert view.labs["Orientation"].handed == "right"
    q = am.Quaternion.euler(90, 60, 45)
    assert read(page, "Right-handed quaternion") == fmt_vec(am.mirror_quat(q, frames.MIRROR), 6)
    # the rings keep their colours in the right-handed view (they once turned grey):
    # at the lock two rings are magenta and the middle one is the x ring's red
    poll(lambda: colour_pixels(page, (230, 40, 220)) > 300, 20)
    poll(lambda: colour_pixels(page, (220, 50, 50)) > 300, 20)
    shot(page, "orientation_right_handed")
    view.labs["Orientation"].set_angles((30.0, 60.0, 45.0))
    for rgb in ((220, 50, 50), (40, 170, 60), (40, 90, 230)):  # x, y and z rings
        poll(lambda rgb=rgb: colour_pixels(page, rgb) > 300, 20)
    page.get_by_role("button", name="Left-handed (Unity)", exact=True).click(no_wait_after=True)
    until_reads(page, "Shown in", "Left-handed (Unity)")


def test_interpolation_lab(page, view):
    show_lab(page, "Interpolation")
    click_checkbox(page, "Animate")
    poll(lambda: not view.labs["Interpolation"].playing)
    from armillary.viewer.interpolation_lab import KEYS, PITFALL

    a, b = (am.Quaternion.euler(*k) for k in KEYS[:2])
    expected = fmt_vec(am.slerp(a, b, 0.5), 6)
    slerp_reads = lambda: read(page, "Slerp (x, y, z, w)")  # noqa: E731
    try:
        set_until(page, {"t": 0.5}, lambda: slerp_reads() == expected)
    except AssertionError as e:
        raise AssertionError(f"{e}; Slerp reads {slerp_reads()!r}, expected {expected!r}") from None
    assert read(page, "Lerp (x, y, z, w)") == fmt_vec(am.Quaternion.lerp(a, b, 0.5), 6)
    p = am.interpolation.euler_interpolation_pitfall(*PITFALL, t=0.25)
    assert read(page, "Pitfall disagreement (deg)") == fmt(p.disagreement, 4)
    assert p.disagreement > 1  # the pitfall is visible
    # at t = 1 (the blend halfway): the slide's blended triple and, separately, the
    # read-back of the same orientation
    set_until(page, {"t": 1.0}, lambda: read(page, "Euler blend from (180,0,180)") != "")
    poll(lambda: read(page, "Euler blend from (180,0,180)") == "(90.00, 0.00, 90.00)")
    half = am.interpolation.euler_interpolation_pitfall(*PITFALL, t=0.5)
    assert read(page, "… read back (180,0,180 blend)") == fmt_vec(half.halfway_b.euler_angles, 2)
    assert read(page, "Euler blend from (0,180,0)") == "(0.00, 90.00, 0.00)"
    shot(page, "interpolation")


def test_path_lab(page, view):
    show_lab(page, "Path")
    from armillary.viewer.path_lab import CONTROL_POINTS

    curve = am.CatmullRom(CONTROL_POINTS, "centripetal")
    until_reads(page, "Path length", fmt(curve.length, 4))
    d1 = read(page, "Distance travelled")
    poll(lambda: read(page, "Distance travelled") != d1)  # the follower moves
    pts = np.array(CONTROL_POINTS)
    pts[2] = (0.0, 3.0, 0.0)
    view.labs["Path"].move_point(2, pts[2])  # what dragging the gizmo calls
    until_reads(page, "Path length", fmt(am.CatmullRom(pts, "centripetal").length, 4))
    shot(page, "path")


def test_frame_buttons_show_the_selected_frame(page, view):
    show_lab(page, "Orientation")
    colour = lambda n: button_colour(page, n)  # noqa: E731
    left, right = colour("Left-handed (Unity)"), colour("Right-handed")
    assert left != right and view.labs["Orientation"].handed == "left"
    page.get_by_role("button", name="Right-handed", exact=True).click(no_wait_after=True)
    until_reads(page, "Shown in", "Right-handed")
    poll(lambda: colour("Right-handed") == left and colour("Left-handed (Unity)") == right)
    page.get_by_role("button", name="Left-handed (Unity)", exact=True).click(no_wait_after=True)
    until_reads(page, "Shown in", "Left-handed (Unity)")


def test_gimbal_banner_names_the_rings_of_an_intrinsic_sequence(page, view):
    show_lab(page, "Orientation")
    lab = view.labs["Orientation"]
    lab.set_sequence("XYZ")
    lab.set_angles((30.0, 90.0, 45.0))
    poll(lambda: read(page, "Gimbal lock").startswith("LOCKED"))
    body = poll(lambda: _body_with(page, "Read back"))
    # intrinsic XYZ: the outer ring is X (Angle 1), the middle Y (Angle 2), inner Z (3)
    assert "The middle ring, Y ring (Angle 2), is at 90.0°" in body
    assert "the outer X ring (Angle 1) and the inner Z ring (Angle 3)" in body
    back = am.conversions.quat_to_euler(
        am.conversions.euler_to_quat((30, 90, 45), "XYZ", degrees=True), "XYZ", degrees=True
    )
    assert f"({back[0]:.1f}, {back[1]:.1f}, {back[2] + 0.0:.1f})" == "(75.0, 90.0, 0.0)"
    assert "Read back from the rotation: (75.0, 90.0, 0.0)" in body
    assert "Angle 3 is set to 0 and Angle 1 carries" in body
    shot(page, "orientation_xyz_lock")
    lab.set_sequence("unity")
    lab.set_angles((0.0, 0.0, 0.0))


def _yellow_pixels_in_box(page, view, lo, hi) -> int:
    """Outline-yellow pixels inside the screen box of the Unity box ``[lo, hi]``, seen by
    the tab's camera as the browser reports it."""
    from PIL import Image

    from armillary.viewer import frames
    from armillary.viewer._widgets import box_corners
    from armillary.viewer.framing import project

    cam = view.client.camera
    a = np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB"), dtype=np.int32)
    h, w = a.shape[:2]
    px = project(
        box_corners(lo, hi),
        frames.point_to_unity(cam.position),
        frames.point_to_unity(cam.look_at),
        np.degrees(cam.fov),
        w,
        h,
    )
    x0, y0 = np.clip(px.min(axis=0).astype(int), 0, [w, h])
    x1, y1 = np.clip(px.max(axis=0).astype(int) + 1, 0, [w, h])
    box = a[y0:y1, x0:x1]
    r, g, b = box[..., 0], box[..., 1], box[..., 2]
    return int(((r > 190) & (g > 140) & (g < 225) & (b < 120)).sum())


def test_selecting_from_the_dropdown_outlines_the_object(page, view):
    show_lab(page, "Scene")
    sv = view.labs["Scene"]
    capsule = ((-0.6, 0.0, -0.6), (0.6, 2.1, 0.6))
    field(page, "Selected object").click(no_wait_after=True)
    page.get_by_role("option", name="Capsule", exact=True).click(no_wait_after=True)
    until_reads(page, "Selected object", "Capsule")
    poll(lambda: sv.outlines["Capsule"].visible)
    assert [n for n, o in sv.outlines.items() if o.visible] == ["Capsule"]
    # the outline is drawn around the Capsule on screen, and gone when the Cube is chosen
    poll(lambda: _yellow_pixels_in_box(page, view, *capsule) > 150, 20)
    shot(page, "scene_capsule_selected")
    field(page, "Selected object").click(no_wait_after=True)
    page.get_by_role("option", name="Cube", exact=True).click(no_wait_after=True)
    until_reads(page, "Selected object", "Cube")
    poll(lambda: _yellow_pixels_in_box(page, view, *capsule) < 30, 20)


# ---------------------------------------------------------------- the Transformations lab


def _factor(kind: str, lab) -> am.Matrix4x4:
    """One factor from the core, independent of the lab's own composition code."""
    if kind == "T":
        return am.Matrix4x4.translate(lab.translation)
    if kind == "R":
        return am.Matrix4x4.rotate(am.Quaternion.euler(*lab.rotation))
    return am.Matrix4x4.scale(lab.scale) * am.Matrix4x4.shear(*_shear_args(lab.shear))


def _shear_args(shear):
    xy, xz, yz = shear
    return (xy, xz, 0.0, yz, 0.0, 0.0)


def test_transformations_lab_readouts_equal_the_core_for_every_order(page, view):
    from armillary.viewer.transform_lab import ORDERS

    show_lab(page, "Transformations")
    lab = view.labs["Transformations"]
    # the lecture's worked example, through the page's preset control
    field(page, "Preset").click(no_wait_after=True)
    page.get_by_role("option", name="Lecture TRS example", exact=True).click(no_wait_after=True)
    page.get_by_role("button", name="Apply preset", exact=True).click(no_wait_after=True)
    until_reads(page, "multiply_point(p)", "(1.7071, 2.0000, -3.7071)")
    shot(page, "transformations_lecture_trs")
    settings = [
        dict(translation=(1.0, 2.0, -3.0), rotation=(0.0, 0.0, 45.0), scale=(0.5, 2.0, 1.0)),
        dict(translation=(-2.0, 0.5, 1.0), rotation=(30.0, 60.0, 45.0), scale=(1.0, 1.0, 1.0)),
    ]
    for setting in settings:
        for order in ORDERS:
            lab.set_factors(
                **setting, shear=(0.0, 0.0, 0.0), order=order, point=(5, 0, 0), direction=(0, 1, 1)
            )
            m = am.Matrix4x4.identity
            for k in order.split("·"):
                m = m * _factor(k, lab)
            p, d = am.Vector3(5, 0, 0), am.Vector3(0, 1, 1)
            until_reads(page, "multiply_point(p)", fmt_vec(m.multiply_point(p), 4))
            assert read(page, "multiply_point3x4(p)") == fmt_vec(m.multiply_point3x4(p), 4)
            assert read(page, "multiply_vector(d)") == fmt_vec(m.multiply_vector(d), 4)
            assert read(page, "det(M)") == fmt(m.determinant, 4)
            body = page.inner_text("body")
            for mat in (m, m.inverse, *(_factor(k, lab) for k in "TRS")):
                for row in fmt_matrix(np.asarray(mat), 4).splitlines():
                    assert row in body, (order, row)
            assert read(page, "M⁻¹·M = I").startswith("yes")


def _body_with(page, text: str) -> str | None:
    """The page's text once it contains ``text`` (else None, for :func:`_poll`)."""
    body = page.inner_text("body")
    return body if text in body else None


def _object_seen(page, rgb):
    """:func:`_object_centroid` once the object is on screen (else None)."""
    c = _object_centroid(page, rgb)
    return c if c[2] else None


def _object_centroid(page, rgb, tol=45):
    from PIL import Image

    a = np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB"), dtype=np.int32)
    a = a[:, : int(a.shape[1] * 0.6)]
    ys, xs = np.nonzero(np.abs(a - np.asarray(rgb)).max(axis=2) <= tol)
    return (float(xs.mean()), float(ys.mean()), len(xs)) if len(xs) else (0.0, 0.0, 0)


def test_transformations_order_moves_the_object_and_reflections_render(page, view):
    from armillary.viewer.transform_lab import OBJECT_COLOUR

    show_lab(page, "Transformations")
    lab = view.labs["Transformations"]
    base = dict(translation=(3.0, 0.0, 0.0), rotation=(0.0, 0.0, 90.0), scale=(1.0, 1.0, 1.0))
    spots = {}
    for order in ("T·R·S", "R·T·S"):  # Rz(90) after T moves the object up to (0, 3, 0)
        lab.set_factors(**base, shear=(0.0, 0.0, 0.0), order=order)
        time.sleep(2.5)
        spots[order] = poll(lambda: _object_seen(page, OBJECT_COLOUR))
    (x1, y1, _), (x2, y2, _) = spots.values()
    assert np.hypot(x1 - x2, y1 - y2) > 40, spots  # a different place on the screen
    shot(page, "transformations_order")
    # a reflection (det < 0): the object still renders, with as many pixels as unreflected
    lab.set_factors(scale=(1.0, 1.0, 1.0), order="T·R·S")
    time.sleep(2.5)
    plain = poll(lambda: _object_seen(page, OBJECT_COLOUR))
    lab.set_factors(scale=(-1.0, 1.0, 1.0))
    assert lab.matrices()["M"].determinant < 0
    time.sleep(2.5)
    mirrored = poll(lambda: _object_seen(page, OBJECT_COLOUR))
    assert mirrored[2] > 0.5 * plain[2], (plain, mirrored)
    assert "flipped" in read(page, "Handedness")
    shot(page, "transformations_reflected")
    lab.preset("Identity")


# ---------------------------------------------------------------- pictures of every lab


def test_screenshots_of_every_lab(page, view):
    paths = shoot_labs(page, view, SHOTS, settle=2.5, suffix="_lab")
    for path in paths:
        from PIL import Image

        a = np.asarray(Image.open(path).convert("RGB"), dtype=np.int32)[:, :700]
        assert a.std() > 8, path  # not blank
        # no notice left over the scene (its orange bar sits top-left)
        assert _colour_pixels_in(a[:160, :330], (253, 126, 20)) < 50, path


def _colour_pixels_in(a, rgb, tol=30) -> int:
    return int((np.abs(a - np.asarray(rgb)).max(axis=2) <= tol).sum())


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _default_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_demo_command_prints_url_serves_and_stops_on_interrupt():
    pytest.importorskip("viser") if not IN_CI else None
    port = _free_port()
    # faulthandler: if the demo does not stop, SIGABRT makes it print every thread's stack.
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "PYTHONFAULTHANDLER": "1"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "armillary.cli", "demo", "--port", str(port)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        # As at a terminal: a CI runner that started us in the background passes SIGINT
        # down as ignored, and Python then never raises KeyboardInterrupt in the child.
        preexec_fn=_default_sigint,
    )
    try:
        lines = []
        while not any("armillary demo: open" in ln for ln in lines) and len(lines) < 40:
            lines.append(proc.stdout.readline())  # viser prints its own banner too
        assert f"open http://127.0.0.1:{port} in a browser" in lines[-1]
        html = poll(lambda: _get(f"http://127.0.0.1:{port}/"), timeout=20)
        assert "<html" in html.lower()
        proc.send_signal(signal.SIGINT)
        # communicate() drains both pipes (an undrained pipe can block the child's last
        # writes); generous timeout for a loaded CI machine.
        try:
            out, err = proc.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            proc.send_signal(signal.SIGABRT)
            out, err = proc.communicate(timeout=30)
            pytest.fail(f"the demo did not stop within 60 s of SIGINT; its threads:\n{err[-6000:]}")
        assert proc.returncode == 0, err[-2000:]
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def _get(url: str) -> str | None:
    try:
        with urllib.request.urlopen(url, timeout=2) as r:
            return r.read().decode("utf-8", "replace")
    except OSError:
        return None
