"""``armillary demo`` in a real browser: Debian's Chromium driven by Playwright.

The demo runs in-process on a free port (its animation thread and viser's server threads);
the page is the real viser client. Screenshots go to ``artifacts/screenshots/``.

Skipped only when Chromium (or Playwright) is missing and ``CI`` is not set; in CI a
missing browser fails.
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
from pathlib import Path

import numpy as np
import pytest

import armillary as am
from armillary.convert import fmt, fmt_matrix, fmt_vec

CHROMIUM = "/usr/bin/chromium"
FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--use-angle=swiftshader",
]
SHOTS = Path(__file__).resolve().parent.parent / "artifacts" / "screenshots"
IN_CI = bool(os.environ.get("CI"))


def _require(ok: bool, reason: str) -> None:
    if not ok:
        if IN_CI:
            pytest.fail(f"{reason} (CI is set: browser tests must run)")
        pytest.skip(reason)


def _poll(fn, timeout: float = 20.0, every: float = 0.2):
    """Call ``fn`` until it returns a truthy value; return it (or fail with the last)."""
    end = time.monotonic() + timeout
    last = None
    while time.monotonic() < end:
        last = fn()
        if last:
            return last
        time.sleep(every)
    raise AssertionError(f"timed out after {timeout} s; last value {last!r}")


@pytest.fixture(scope="module")
def demo():
    pytest.importorskip("viser") if not IN_CI else None
    from armillary.viewer.app import DemoApp

    app = DemoApp(port=0)
    yield app
    app.stop()


@pytest.fixture(scope="module")
def page(demo):
    _require(Path(CHROMIUM).exists(), f"{CHROMIUM} is not installed (apt-get install chromium)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        _require(False, "the playwright client is not installed (pip install playwright)")
    SHOTS.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS, headless=True)
        pg = browser.new_page(viewport={"width": 1100, "height": 760})
        pg.set_default_timeout(30_000)
        pg.goto(demo.url)
        pg.wait_for_selector("canvas")
        yield pg
        browser.close()


def _field(page, label: str):
    """The input in the GUI row labelled ``label`` (viser renders a <label> per row)."""
    return page.locator(
        f"xpath=//label[normalize-space(.)='{label}']"
        "/ancestor::div[contains(@class,'mantine-Flex-root')][1]//input[not(@type='hidden')]"
    ).first


def _read(page, label: str) -> str:
    return _field(page, label).input_value()


def _set_number(page, label: str, value: float) -> None:
    f = _field(page, label)
    f.fill(str(value))
    f.press("Enter")


def _set_until(page, values: dict[str, float], done, timeout: float = 30.0) -> None:
    """Set the number fields ``values`` and wait until ``done()``. They are set again on
    every try: an Enter lost while the machine is busy, or a last animation frame, must
    not leave a field elsewhere (CI runs once timed out waiting for a readout). On a
    timeout the fields' last values are in the message (a CI run of session 4 timed out
    after 15 s here with nothing to go on; the timeout is now 30 s)."""

    def attempt():
        for label, value in values.items():
            _set_number(page, label, value)
        return done()

    try:
        _poll(attempt, timeout, every=0.5)
    except AssertionError as e:
        fields = {label: _read(page, label) for label in values}
        raise AssertionError(f"{e}; fields now {fields}") from None


def _until_reads(page, label: str, expected: str, timeout: float = 15.0) -> None:
    _poll(lambda: _read(page, label) == expected, timeout)


def _lab(page, name: str) -> None:
    page.get_by_role("button", name=name, exact=True).click()
    _until_reads(page, "Active lab", name)


def _canvas_stats(page) -> tuple[float, int]:
    from PIL import Image

    # a page screenshot (an element screenshot of a live WebGL canvas takes ~15 s here),
    # cropped to the 3D view left of the control panel
    png = page.screenshot()
    a = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int32)
    a = a[:, : int(a.shape[1] * 0.6)]
    colours = len(np.unique(a.reshape(-1, 3) // 8, axis=0))
    return float(a.std()), colours


def _shot(page, name: str) -> None:
    page.screenshot(path=str(SHOTS / f"{name}.png"))


def test_canvas_renders_the_scene(page):
    # the first frame can take ~10 s in software GL: poll the pixels
    def rendered():
        std, colours = _canvas_stats(page)
        return (std, colours) if std > 12 and colours > 60 else None

    std, colours = _poll(rendered, 40)
    _shot(page, "scene")
    assert std > 12 and colours > 60


def test_cube_and_sphere_animate(page, demo):
    _lab(page, "Scene")
    _until_reads(page, "Selected object", "Cube")
    a = _poll(lambda: _read(page, "World position"))
    b = _poll(lambda: (v := _read(page, "World position")) != a and v)
    assert a != b  # the Mover moved the Cube
    demo.labs["Scene"].select("Sphere")
    _until_reads(page, "Parent", "Cube")
    s1 = _read(page, "World position")
    s2 = _poll(lambda: (v := _read(page, "World position")) != s1 and v)
    assert s1 != s2  # the Orbit (and its parent) moved the Sphere
    # and the two objects are in different places
    cube = demo.labs["Scene"].object("Cube").transform.position
    sphere = demo.labs["Scene"].object("Sphere").transform.position
    assert (cube - sphere).magnitude > 0.5


def test_selecting_a_node_shows_its_matrices(page, demo):
    _lab(page, "Scene")
    page.locator(
        "xpath=//label[normalize-space(.)='Playing']"
        "/ancestor::div[contains(@class,'mantine-Flex-root')][1]//input"
    ).first.click()
    _poll(lambda: not demo.labs["Scene"].playing)
    # choose the Sphere in the dropdown, through the page
    _field(page, "Selected object").click()
    page.get_by_role("option", name="Sphere", exact=True).click()
    _until_reads(page, "Selected object", "Sphere")
    sv = demo.labs["Scene"]
    t = sv.object("Sphere").transform

    def matrices_shown():
        txt = page.inner_text("body")
        return txt if "Sphere: world matrix" in txt else None

    body = _poll(matrices_shown)

    for m in (
        am.Matrix4x4.trs(t.local_position, t.local_rotation, t.local_scale),
        t.local_to_world_matrix,
    ):
        for row in fmt_matrix(np.asarray(m), 4).splitlines():
            assert row in body
    assert _read(page, "World position") == fmt_vec(t.position, 4)
    assert _read(page, "Lossy scale") == fmt_vec(t.lossy_scale, 4)
    _shot(page, "scene_selected")


def test_orientation_sliders_drive_the_readouts(page, demo):
    _lab(page, "Orientation")
    q = am.Quaternion.euler(30, 60, 45)
    _set_until(
        page,
        {"Angle 1": 30.0, "Angle 2": 60.0, "Angle 3": 45.0},
        lambda: _read(page, "Quaternion (x, y, z, w)") == fmt_vec(q, 6),
    )
    m = am.quat_to_matrix(q)
    for i in range(3):
        assert _read(page, f"Matrix row {i + 1}") == fmt_vec(m[i], 6)
    axis, angle = am.quat_to_axis_angle(q)
    assert _read(page, "Axis / angle (deg)") == f"{fmt_vec(axis, 6)}, {fmt(angle, 4)}"
    assert _read(page, "Rotation vector (rad)") == fmt_vec(am.quat_to_rotvec(q), 6)
    assert _read(page, "Gimbal lock").startswith("free")
    _shot(page, "orientation")
    # x = 90 is Unity's gimbal lock (intrinsic YXZ, middle angle 90)
    _set_until(page, {"Angle 1": 90}, lambda: _read(page, "Gimbal lock").startswith("LOCKED"), 20.0)
    assert "Gimbal lock" in page.inner_text("body")
    assert am.gimbal_lock(am.Quaternion.euler(90, 60, 45), "YXZ").locked
    _shot(page, "orientation_gimbal_lock")
    # the handedness switch
    page.get_by_role("button", name="Right-handed", exact=True).click()
    _until_reads(page, "Shown in", "Right-handed")
    assert demo.labs["Orientation"].handed == "right"
    q = am.Quaternion.euler(90, 60, 45)
    assert _read(page, "Right-handed quaternion") == fmt_vec(am.mirror_quat(q), 6)
    _shot(page, "orientation_right_handed")
    page.get_by_role("button", name="Left-handed (Unity)", exact=True).click()
    _until_reads(page, "Shown in", "Left-handed (Unity)")


def test_interpolation_lab(page, demo):
    _lab(page, "Interpolation")
    page.locator(
        "xpath=//label[normalize-space(.)='Animate']"
        "/ancestor::div[contains(@class,'mantine-Flex-root')][1]//input"
    ).first.click()
    _poll(lambda: not demo.labs["Interpolation"].playing)
    from armillary.viewer.interpolation_lab import KEYS, PITFALL

    a, b = (am.Quaternion.euler(*k) for k in KEYS[:2])
    expected = fmt_vec(am.slerp(a, b, 0.5), 6)
    slerp_reads = lambda: _read(page, "Slerp (x, y, z, w)")  # noqa: E731
    try:
        _set_until(page, {"t": 0.5}, lambda: slerp_reads() == expected)
    except AssertionError as e:
        raise AssertionError(f"{e}; Slerp reads {slerp_reads()!r}, expected {expected!r}") from None
    assert _read(page, "Lerp (x, y, z, w)") == fmt_vec(am.Quaternion.lerp(a, b, 0.5), 6)
    p = am.interpolation.euler_interpolation_pitfall(*PITFALL, t=0.25)
    assert _read(page, "Pitfall disagreement (deg)") == fmt(p.disagreement, 4)
    assert p.disagreement > 1  # the pitfall is visible
    _shot(page, "interpolation")


def test_path_lab(page, demo):
    _lab(page, "Path")
    from armillary.viewer.path_lab import CONTROL_POINTS

    curve = am.CatmullRom(CONTROL_POINTS, "centripetal")
    _until_reads(page, "Path length", fmt(curve.length, 4))
    d1 = _read(page, "Distance travelled")
    _poll(lambda: _read(page, "Distance travelled") != d1)  # the follower moves
    pts = np.array(CONTROL_POINTS)
    pts[2] = (0.0, 3.0, 0.0)
    demo.labs["Path"].move_point(2, pts[2])  # what dragging the gizmo calls
    _until_reads(page, "Path length", fmt(am.CatmullRom(pts, "centripetal").length, 4))
    _shot(page, "path")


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
        html = _poll(lambda: _get(f"http://127.0.0.1:{port}/"), timeout=20)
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
