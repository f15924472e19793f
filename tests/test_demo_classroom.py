"""``armillary demo`` as a classroom uses it: several tabs on one server at once.

Each browser context is a student's own browser: its own demo, unaffected by the others;
a reload starts fresh; a tab that leaves mid-update leaves the others running; the
default views keep every lab clear of the control panel at 1280x800 and 1920x1080. In a
module of their own so that no other tab renders (in software WebGL) meanwhile.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from armillary.viewer.screenshots import dismiss_notices
from demo_pages import (
    button_colour,
    click_checkbox,
    field,
    no_tracebacks,
    open_tab,
    panel_rect,
    poll,
    read,
    set_number,
    set_until,
    shot,
    show_lab,
    until_reads,
)


def test_two_tabs_have_their_own_labs_and_a_reload_starts_fresh(browser, demo, capfd):
    ctx_a, a, view_a = open_tab(browser, demo)
    ctx_b, b, view_b = open_tab(browser, demo)
    try:
        assert view_a is not view_b and view_a.client.client_id != view_b.client.client_id
        # switching lab in B leaves A on the Scene
        show_lab(b, "Orientation")
        assert view_b.active == "Orientation" and view_a.active == "Scene"
        time.sleep(1.0)
        assert read(a, "Active lab") == "Scene"
        # a slider in B moves B's rotation only
        set_until(b, {"Angle 1": 25.0}, lambda: view_b.labs["Orientation"].angles[0] == 25.0)
        show_lab(a, "Orientation")
        assert view_a.labs["Orientation"].angles == (0.0, 0.0, 0.0)
        assert read(a, "Angle 1") in ("0", "0.0")
        # pausing the scene in A leaves B's scene playing
        show_lab(a, "Scene")
        show_lab(b, "Scene")
        click_checkbox(a, "Playing")
        poll(lambda: not view_a.labs["Scene"].playing)
        t_b = view_b.labs["Scene"].scene.time
        poll(lambda: view_b.labs["Scene"].scene.time > t_b + 0.3)
        t_a = view_a.labs["Scene"].scene.time
        time.sleep(0.5)
        assert view_a.labs["Scene"].scene.time == t_a  # still paused
        # B goes to the Path lab and types 500 for Angle 1 first; a reload starts fresh
        show_lab(b, "Orientation")
        set_number(b, "Angle 1", 500)
        poll(lambda: read(b, "Angle 1") == "180")  # clamped as the slider is
        assert view_b.labs["Orientation"].angles[0] == 180.0
        old = view_b.client.client_id
        b.reload()
        dismiss_notices(b)
        poll(lambda: old not in demo.views)  # the old tab's demo is dropped
        poll(lambda: read(b, "Active lab") == "Scene", 30)
        fresh = demo.views[max(demo.views)]
        assert fresh.client.client_id != old and fresh.active == "Scene"
        assert "Orientation" not in fresh.labs  # built on first use only
        show_lab(b, "Orientation")
        assert fresh.labs["Orientation"].angles == (0.0, 0.0, 0.0)
        assert view_a.labs["Scene"].playing is False  # A untouched by B's reload
    finally:
        ctx_b.close()
        ctx_a.close()
    assert demo.errors == 0
    no_tracebacks(capfd)


def test_a_tab_that_leaves_mid_update_leaves_the_others_running(browser, demo, capfd):
    ctx_a, a, view_a = open_tab(browser, demo)
    ctxs = [open_tab(browser, demo)]
    try:
        ids = [t[2].client.client_id for t in ctxs]
        for t in ctxs:
            show_lab(t[1], "Interpolation")  # animating labs, updated every frame
        for t in ctxs:
            t[0].close()  # gone in the middle of the animation
        poll(lambda: not any(i in demo.views for i in ids))
        t = view_a.labs["Scene"].scene.time
        poll(lambda: view_a.labs["Scene"].scene.time > t + 0.5)
        w1 = read(a, "World position")
        poll(lambda: read(a, "World position") != w1)  # A's page still updates
    finally:
        ctx_a.close()
    assert demo.errors == 0
    no_tracebacks(capfd)


def test_rapid_clicks_between_labs_settle_on_the_last(browser, demo, capfd):
    ctx, pg, view = open_tab(browser, demo)
    try:
        order = ["Orientation", "Path", "Transformations", "Interpolation", "Scene"] * 3
        for name in order + ["Path"]:
            pg.get_by_role("button", name=name, exact=True).click(delay=0, no_wait_after=True)
        until_reads(pg, "Active lab", "Path")
        assert view.active == "Path"
        # every lab is built once and only the active one is visible
        assert set(view.labs) == set(order)
        assert [n for n, lab in view.labs.items() if lab.folder.visible] == ["Path"]
        # bad typed values: a word and an empty field in a number box are refused
        show_lab(pg, "Orientation")
        f = field(pg, "Angle 2")
        for bad in ("abc", ""):
            f.fill(bad)
            f.press("Enter")
        set_until(pg, {"Angle 2": 33.0}, lambda: view.labs["Orientation"].angles[1] == 33.0)
    finally:
        ctx.close()
    assert demo.errors == 0
    no_tracebacks(capfd)


# ---------------------------------------------------------------- what the viewer shows


@pytest.mark.parametrize("size", [(1280, 800), (1920, 1080)])
def test_default_views_keep_every_lab_clear_of_the_panel(browser, demo, size):
    from armillary.viewer import frames
    from armillary.viewer.client_view import FOV_DEGREES, LAB_CLASSES, default_camera
    from armillary.viewer.framing import project

    ctx, pg, view = open_tab(browser, demo, *size)
    try:
        for name, cls in LAB_CLASSES.items():
            show_lab(pg, name)
            cam = view.client.camera
            want = frames.point(default_camera(cls)[1])
            # the camera the browser reports: aimed at the lab, with the demo's lens
            poll(lambda cam=cam, want=want: np.allclose(cam.look_at, want, atol=1e-3), 15)
            assert abs(np.degrees(cam.fov) - FOV_DEGREES) < 0.5
            panel = panel_rect(pg)
            w, h = size
            pos = frames.point_to_unity(cam.position)  # as the browser reports it
            look = frames.point_to_unity(cam.look_at)
            px = project(cls.view_points, pos, look, np.degrees(cam.fov), w, h)
            assert px[:, 0].min() > 0 and px[:, 1].min() > 0 and px[:, 1].max() < h, name
            assert px[:, 0].max() < panel["left"] - 5, (name, px[:, 0].max(), panel)
            shot(pg, f"default_{name.lower()}_{w}x{h}")
        # the selected lab's button looks selected, the others do not
        colour = lambda n: button_colour(pg, n)  # noqa: E731
        selected, others = colour("Path"), {colour(n) for n in LAB_CLASSES if n != "Path"}
        assert len(others) == 1 and selected not in others
    finally:
        ctx.close()
