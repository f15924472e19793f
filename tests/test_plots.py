"""``armillary plot``: the static figures are written as PNG files, and they are legible."""

from __future__ import annotations

import itertools
import struct
from typing import Any

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from matplotlib.colors import to_rgba  # noqa: E402
from mpl_toolkits.mplot3d import proj3d  # noqa: E402

from armillary import plots  # noqa: E402
from armillary.cli import main  # noqa: E402


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


def test_plot_command_writes_every_figure(tmp_path, capsys):
    assert main(["plot", "--out", str(tmp_path)]) == 0
    for name in plots.FIGURES:
        f = tmp_path / f"{name}.png"
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and f.stat().st_size > 5000
    assert str(tmp_path) in capsys.readouterr().out


def test_plot_unknown_figure_is_a_one_line_error(tmp_path, capsys):
    assert main(["plot", "--out", str(tmp_path), "--only", "nope"]) == 1
    err = capsys.readouterr().err
    assert "unknown figure 'nope'" in err and len(err.strip().splitlines()) == 1


def _png_size(path) -> tuple[int, int]:
    data = path.read_bytes()[:24]
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


_BUILDERS = {
    "handedness": plots.handedness_figure,
    "slerp_vs_lerp": plots.slerp_vs_lerp_figure,
    "path_frames": plots.path_frames_figure,
    "gimbal_lock": plots.gimbal_lock_figure,
}


@pytest.mark.parametrize("name", list(plots.FIGURES))
def test_png_is_saved_at_twice_the_figure_dpi_and_stays_small(tmp_path, name):
    fig = _BUILDERS[name]()
    w_in, h_in = fig.get_size_inches()
    f = plots.FIGURES[name](tmp_path / f"{name}.png")
    w, h = _png_size(f)
    assert plots.SAVE_DPI == 2 * plots.DPI
    assert (w, h) == (round(w_in * plots.SAVE_DPI), round(h_in * plots.SAVE_DPI))
    assert 1200 <= w <= 2400 and 600 <= h <= 1400
    assert 1.2 <= w / h <= 2.6
    assert f.stat().st_size < 250_000


def _drawn(fig: Any) -> Any:
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def _extent(artist: Any, renderer: Any) -> Any:
    return artist.get_window_extent(renderer)


def _visible_texts(texts: Any) -> list[Any]:
    return [t for t in texts if t.get_visible() and t.get_text().strip()]


def _overlap(a: Any, b: Any) -> bool:
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


def _inside(inner: Any, outer: Any) -> bool:
    return (
        inner.x0 >= outer.x0 - 0.5
        and inner.y0 >= outer.y0 - 0.5
        and inner.x1 <= outer.x1 + 0.5
        and inner.y1 <= outer.y1 + 0.5
    )


def _text3d_extent(ax: Any, t: Any, renderer: Any) -> Any:
    """A 3D text's extent on the canvas (``get_window_extent`` ignores the projection)."""
    x, y, z = t.get_position_3d()
    px, py, _ = proj3d.proj_transform(x, y, z, ax.get_proj())
    shift = ax.transData.transform((px, py)) - ax.transData.transform(t.get_position())
    return t.get_window_extent(renderer).translated(*shift)


def _tick_label_extents(axis: Any, renderer: Any) -> list[Any]:
    """Extents of the tick labels a 3D axis drew, read after ``canvas.draw()``.

    ``get_ticklabels`` would reset the labels to unprojected positions, so the drawn ticks
    (those inside the view interval) are read directly.
    """
    lo, hi = sorted(axis.get_view_interval())
    out = []
    for loc, tick in zip(axis.get_majorticklocs(), axis.majorTicks):
        label = tick.label1
        if lo <= loc <= hi and label.get_visible() and label.get_text().strip():
            out.append(label.get_window_extent(renderer))
    return out


def _handle_styles(legend: Any) -> list[tuple[tuple[float, ...], str]]:
    out = []
    for h in legend.legend_handles:
        colour = h.get_color() if hasattr(h, "get_color") else h.get_facecolor()
        out.append((tuple(np.round(to_rgba(colour), 3)), str(h.get_linestyle())))
    return out


def test_gimbal_legend_is_clear_of_ticks_and_names_every_ring_distinctly():
    fig = plots.gimbal_lock_figure((90.0, 30.0, 20.0))
    r = _drawn(fig)
    (ax,) = fig.axes
    (legend,) = fig.legends
    leg = _extent(legend, r)
    assert _inside(leg, fig.bbox)
    ticks = []
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        boxes = _tick_label_extents(axis, r)
        assert 2 <= len(boxes) <= 5
        # Tick labels of one axis do not run together.
        for a, b in itertools.combinations(boxes, 2):
            assert not _overlap(a, b)
        ticks += boxes
    for b in ticks + [_extent(t, r) for t in (ax.xaxis.label, ax.yaxis.label, ax.zaxis.label)]:
        assert _inside(b, fig.bbox)
        assert not _overlap(leg, b)
    styles = _handle_styles(legend)
    assert len(styles) == 4  # three rings and the object's forward
    assert len(set(styles)) == len(styles)
    ring_colours = [c for c, _ in styles[:3]]
    assert len(set(ring_colours)) == 3
    # The two rings that line up at lock differ in style too, not only in colour.
    assert styles[0][1] != styles[2][1]
    texts = [t.get_text() for t in legend.get_texts()]
    assert texts[0].startswith("ring 1") and "y = 30" in texts[0] and "locked" in texts[0]
    assert "x = 90" in texts[1] and "locked" not in texts[1]
    assert "z = 20" in texts[2] and "locked" in texts[2]
    title = fig._suptitle.get_text()
    assert "LOCKED" in title and "locks y and z" in title


def test_gimbal_title_says_free_away_from_the_lock():
    fig = plots.gimbal_lock_figure((40.0, 30.0, 20.0))
    title = fig._suptitle.get_text()
    assert "free" in title and "50.0°" in title
    assert not any("locked" in t.get_text() for t in fig.legends[0].get_texts())


def test_path_frames_box_has_the_data_proportions_and_fills_the_figure():
    fig = plots.path_frames_figure()
    r = _drawn(fig)
    (ax,) = fig.axes
    spans = np.array([np.ptp(ax.get_xlim3d()), np.ptp(ax.get_ylim3d()), np.ptp(ax.get_zlim3d())])
    box = np.asarray(ax.get_box_aspect(), dtype=float)
    np.testing.assert_allclose(box / box[0], spans / spans[0], rtol=1e-6)
    # The path (the first line drawn) fills most of the figure's width, and it is all in it.
    x, y, z = ax.lines[0].get_data_3d()
    px, py, _ = proj3d.proj_transform(x, y, z, ax.get_proj())
    disp = ax.transData.transform(np.column_stack([px, py]))
    fb = fig.bbox
    assert np.ptp(disp[:, 0]) >= 0.5 * fb.width
    assert np.ptp(disp[:, 1]) >= 0.25 * fb.height
    assert disp[:, 0].min() >= 0 and disp[:, 0].max() <= fb.width
    assert disp[:, 1].min() >= 0 and disp[:, 1].max() <= fb.height
    # Every control point has a label P0..Pn; they do not collide and stay in the figure.
    labels = [t for t in ax.texts if t.get_text().startswith("P")]
    assert [t.get_text() for t in labels] == [f"P{i}" for i in range(len(labels))]
    assert len(labels) == 5
    boxes = [_text3d_extent(ax, t, r) for t in labels]
    for a, b in itertools.combinations(boxes, 2):
        assert not _overlap(a, b)
    for b in boxes:
        assert _inside(b, fb)
    # The legend names the colours of the frame axes and is clear of the 3D box's labels.
    (legend,) = fig.legends
    texts = [t.get_text() for t in legend.get_texts()]
    for k, name in enumerate(("frame x", "frame y", "frame z")):
        assert texts[k].startswith(name)
    assert len(set(_handle_styles(legend))) == len(texts)
    leg = _extent(legend, r)
    assert _inside(leg, fb)
    axis_labels = [_extent(t, r) for t in (ax.xaxis.label, ax.yaxis.label, ax.zaxis.label)]
    ticks = [b for axis in (ax.xaxis, ax.yaxis, ax.zaxis) for b in _tick_label_extents(axis, r)]
    for b in axis_labels + ticks + boxes:
        assert not _overlap(leg, b)
    for b in axis_labels + ticks:
        assert _inside(b, fb)


def test_path_frames_are_drawn_in_unity_handedness():
    # Facing +x with y up, Unity's right (the frame's x) is -z: toward the viewer.
    fig = plots.path_frames_figure(points=[(0, 0, 0), (1, 0, 0), (2, 0, 0)], frames=2)
    ax = fig.axes[0]
    right = [ln for ln in ax.lines if to_rgba(ln.get_color()) == to_rgba(plots._AXIS_COLOURS[0])]
    x, y, z = right[0].get_data_3d()
    # matplotlib's (x, y, z) are Unity's (x, z, y): the right arm points along -z.
    np.testing.assert_allclose([x[1] - x[0], y[1] - y[0], z[1] - z[0]], [0, -0.75, 0], atol=1e-9)


def test_slerp_vs_lerp_legend_is_outside_the_data():
    fig = plots.slerp_vs_lerp_figure()
    r = _drawn(fig)
    (legend,) = fig.legends
    leg = _extent(legend, r)
    assert _inside(leg, fig.bbox)
    for ax in fig.axes:
        assert not _overlap(leg, ax.get_window_extent(r))
        for t in _visible_texts(ax.get_xticklabels()) + [ax.xaxis.label]:
            assert not _overlap(leg, _extent(t, r))
    styles = _handle_styles(legend)
    assert len(set(styles)) == len(styles) == 2


def test_draw_gimbal_rings_carry_the_outer_turns():
    import matplotlib.pyplot as plt

    ax = plt.figure().add_subplot(projection="3d")
    rings = plots.draw_gimbal(ax, "XYZ", (0, 90, 0), ring_axes=(1, 1, 1))
    assert [r.axis for r in rings] == [0, 1, 2]
    # the inner ring turns about z carried by the middle ring's 90 degrees about y: +x
    np.testing.assert_allclose(rings[2].matrix[:, 2], [1, 0, 0], atol=1e-12)
    assert len(ax.lines) == 3  # three rings; the arrows are quivers
    # Unity's Euler(x, y, z) is intrinsic YXZ of (y, x, z); extrinsic is reversed intrinsic
    assert [(r.axis, r.angle) for r in plots.draw_gimbal(ax, "unity", (10, 20, 30))] == [
        (1, 20.0),
        (0, 10.0),
        (2, 30.0),
    ]
    assert [r.axis for r in plots.draw_gimbal(ax, "xyz", (1, 2, 3), forward=None)] == [2, 1, 0]
    assert rings[0].style["color"] != rings[1].style["color"]


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"radii": (1.0, 0.5)}, "radii must be 3 numbers"),
        ({"radii": (1.0, 0.5, -0.2)}, "radii must be finite and positive"),
        ({"ring_axes": (1.0, np.nan, 1.0)}, "ring_axes must be finite and positive"),
        ({"ring_axes": [[1, 1, 1]]}, "ring_axes must be 3 numbers"),
    ],
)
def test_draw_gimbal_bad_radii_and_ring_axes(kwargs, message):
    import matplotlib.pyplot as plt

    ax = plt.figure().add_subplot(projection="3d")
    try:
        with pytest.raises(ValueError, match=message):
            plots.draw_gimbal(ax, "XYZ", (0, 0, 0), **kwargs)
    finally:
        plt.close("all")
