"""The Transformations lab (:mod:`armillary.viewer.transform_lab`) on a real viser server.

No browser: the lab is built on a ``viser.ViserServer`` and its state, readouts and the
arrays it sends to the viewer are checked against the core (:class:`armillary.Matrix4x4`).
"""

from __future__ import annotations

import itertools
import re
import socket
import types

import numpy as np
import pytest

import armillary as am
from armillary.cli_convert import fmt, fmt_matrix, fmt_vec

viser = pytest.importorskip("viser")

from armillary.viewer import frames  # noqa: E402
from armillary.viewer.transform_lab import ORDERS, PRESETS, RANGES, TransformLab  # noqa: E402

M4, V3, Q = am.Matrix4x4, am.Vector3, am.Quaternion

# factors that do not commute with each other, so every order gives a different M
FACTORS = {
    "translation": (1.0, 2.0, -3.0),
    "rotation": (20.0, 45.0, -30.0),
    "scale": (0.5, 1.5, 2.0),
    "shear": (0.3, -0.2, 0.4),
}


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture(scope="module")
def server():
    srv = viser.ViserServer(host="127.0.0.1", port=_free_port(), verbose=False)
    yield srv
    srv.stop()


_count = itertools.count()


@pytest.fixture
def lab(server):
    lab = TransformLab(server, root=f"/transform_{next(_count)}")
    yield lab
    lab.folder.remove()
    lab.node.remove()


def _numbers(text: str) -> list[float]:
    return [float(x) for x in re.findall(r"-?\d+\.\d+", text)]


def _core_factors(f: dict) -> dict[str, am.Matrix4x4]:
    xy, xz, yz = f["shear"]
    return {
        "T": M4.translate(f["translation"]),
        "R": M4.rotate(Q.euler(*f["rotation"])),
        "S": M4.scale(f["scale"]),
        "H": M4.shear(xy=xy, xz=xz, yz=yz),
    }


def _outward(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """For the body box of the pointer (its first 12 triangles): whether each triangle's
    counter-clockwise normal (three.js' front side, right-handed viewer frame) points away
    from the box's centre."""
    box = faces[:12]
    a, b, c = (vertices[box[:, i]].astype(float) for i in range(3))
    n = np.cross(b - a, c - a)
    centre = vertices[np.unique(box)].astype(float).mean(axis=0)
    return np.einsum("ij,ij->i", n, (a + b + c) / 3 - centre) > 0


# ---------------------------------------------------------------------- the matrices


def test_orders_are_the_six_permutations():
    assert len(ORDERS) == 6 and len(set(ORDERS)) == 6
    assert {tuple(o.split("·")) for o in ORDERS} == set(itertools.permutations("TRS"))


def test_every_order_is_the_core_product_of_the_factors(lab):
    lab.set_factors(**FACTORS)
    f = _core_factors(FACTORS)
    seen = []
    for order in ORDERS:
        lab.set_order(order)
        mats = lab.matrices()
        for k in "TRSH":
            assert mats[k].equals(f[k]), k
        block = {"T": f["T"], "R": f["R"], "S": f["S"] * f["H"]}
        a, b, c = (block[k] for k in order.split("·"))
        expected = a * b * c
        assert mats["M"].approx_equal(expected, 1e-12), order
        assert mats["inverse"].approx_equal(expected.inverse, 1e-12)
        assert (mats["inverse"] * mats["M"]).approx_equal(M4.identity, 1e-12)
        # the table of M on the page is that matrix's rows
        assert fmt_matrix(np.asarray(expected), 4) in lab.g_matrices.content
        a_, b_, c_ = order.split("·")
        assert f"M = {order}: {c_} first, then {b_}, then {a_}" in lab.g_matrices.content
        seen.append(np.asarray(mats["M"]))
    for i, j in itertools.combinations(range(6), 2):
        assert not np.allclose(seen[i], seen[j], atol=1e-6), (ORDERS[i], ORDERS[j])


def test_rotation_is_unity_euler_ry_rx_rz(lab):
    lab.set_factors(rotation=(30, 60, 45))
    r = lab.matrices()["R"]
    ry, rx, rz = (M4.rotate(Q.euler(*a)) for a in ((0, 60, 0), (30, 0, 0), (0, 0, 45)))
    assert r.approx_equal(ry * rx * rz, 1e-12)
    assert not r.approx_equal(rz * rx * ry, 1e-3)  # the order matters


def test_tables_of_every_factor_are_on_the_page(lab):
    lab.set_factors(**FACTORS)
    text = lab.g_matrices.content
    for k, m in lab.matrices().items():
        if k != "SH":
            assert f"```\n{fmt_matrix(np.asarray(m), 4)}\n```" in text, k


# ---------------------------------------------------------------------- readouts


@pytest.mark.parametrize("order", ORDERS)
def test_readouts_are_the_cores_numbers(lab, order):
    p, d = (1.5, -2.0, 0.75), (0.25, 1.0, -3.0)
    lab.set_factors(**FACTORS, order=order, point=p, direction=d)
    m = lab.matrices()["M"]
    r = lab.readouts
    assert r["Point (w = 1)"].value == "(1.5000, -2.0000, 0.7500, 1.0000)"
    assert r["Direction (w = 0)"].value == "(0.2500, 1.0000, -3.0000, 0.0000)"
    assert r["multiply_point(p)"].value == fmt_vec(m.multiply_point(p), 4)
    assert r["multiply_point3x4(p)"].value == fmt_vec(m.multiply_point3x4(p), 4)
    assert r["multiply_vector(d)"].value == fmt_vec(m.multiply_vector(d), 4)
    assert r["M * p (w = 1)"].value == fmt_vec(m * am.Vector4.point(p), 4)
    assert r["M * d (w = 0)"].value == fmt_vec(m * am.Vector4.direction(d), 4)
    assert r["M * d (w = 0)"].value.endswith(", 0.0000)")
    assert r["det(M)"].value == fmt(m.determinant, 4)
    assert float(r["det(M)"].value) == pytest.approx(0.5 * 1.5 * 2.0, abs=1e-4)
    assert r["Handedness"].value.startswith("handedness kept")
    assert r["M⁻¹·M = I"].value.startswith("yes (max error")
    # the drawn point and its image are where the core puts them
    assert np.allclose(lab.p_ball.position, frames.point(p))
    assert np.allclose(lab.mp_ball.position, frames.point(m.multiply_point(p)))


def test_lecture_trs_preset_gives_the_slides_point(lab):
    lab.preset("Lecture TRS example")
    assert lab.order == "T·R·S" and lab.point == (5.0, 0.0, 0.0)
    got = _numbers(lab.readouts["multiply_point(p)"].value)
    assert np.allclose(got, [1.707, 2.0, -3.707], atol=1e-3)
    assert lab.readouts["multiply_point(p)"].value == "(1.7071, 2.0000, -3.7071)"
    m = lab.matrices()["M"]
    assert m.approx_equal(M4.trs(V3(1, 2, -3), Q.euler(0, 45, 0), V3(0.2, 0.2, 0.2)), 1e-12)
    # the same (5, 0, 0) as a direction: rotated and scaled, not translated
    assert _numbers(lab.readouts["multiply_vector(d)"].value) == pytest.approx(
        [0.7071, 0.0, -0.7071], abs=1e-4
    )
    assert lab.g_preset.value == "Lecture TRS example"
    assert lab.g_t.value == (1.0, 2.0, -3.0) and lab.g_rot[1].value == 45.0


def test_multiply_vector_ignores_translation(lab):
    lab.set_factors(rotation=(0, 90, 0), scale=(2, 2, 2), point=(1, 0, 0), direction=(1, 0, 0))
    before = lab.readouts["multiply_vector(d)"].value
    p0 = np.array(_numbers(lab.readouts["multiply_point(p)"].value))
    lab.set_factors(translation=(4.0, -1.0, 2.5))
    assert lab.readouts["multiply_vector(d)"].value == before
    p1 = np.array(_numbers(lab.readouts["multiply_point(p)"].value))
    assert np.allclose(p1 - p0, [4.0, -1.0, 2.5], atol=1e-4)
    assert _numbers(before) == pytest.approx([0.0, 0.0, -2.0], abs=1e-4)  # Ry(90): x -> -z


# ---------------------------------------------------------------------- reflection, singular


def test_negative_scale_flips_handedness_and_the_winding(lab):
    lab.set_factors(rotation=(10, 30, 0), shear=(0.3, 0, 0))
    faces_pos = lab.drawn_faces.copy()
    assert lab.matrices()["M"].determinant > 0
    assert _outward(lab.drawn_vertices, lab.drawn_faces).all()
    lab.set_factors(scale=(-1, 1, 1))
    m = lab.matrices()["M"]
    assert m.determinant < 0
    assert float(lab.readouts["det(M)"].value) == pytest.approx(m.determinant, abs=1e-4)
    assert lab.readouts["Handedness"].value.startswith("handedness flipped")
    assert "handedness flipped" in lab.g_matrices.content
    # the winding is reversed relative to det > 0, so the front faces still face outwards
    assert np.array_equal(lab.drawn_faces, faces_pos[:, ::-1])
    assert _outward(lab.drawn_vertices, lab.drawn_faces).all()
    # without that extra reversal the faces would point inwards
    assert not _outward(lab.drawn_vertices, faces_pos).any()
    assert lab.object.faces.tolist() == lab.drawn_faces.tolist()  # what viser holds


def test_reflection_preset_is_the_lectures_corrected_reflection(lab):
    lab.preset("Reflection about yz (Scale(−1, 1, 1))")
    mats = lab.matrices()
    assert mats["S"].equals(M4.reflection(V3.right)) or mats["S"] == M4.reflection(V3.right)
    assert mats["M"].determinant == pytest.approx(-1.0)
    p = np.array(lab.point)
    assert _numbers(lab.readouts["multiply_point(p)"].value) == pytest.approx(p * [-1, 1, 1])


def test_zero_scale_is_singular_without_raising(lab):
    lab.set_factors(**FACTORS)
    lab.set_factors(scale=(0.0, 1.0, 1.0))
    mats = lab.matrices()
    assert mats["inverse"] is None
    assert mats["M"].determinant == 0.0
    assert lab.readouts["M⁻¹·M = I"].value == "singular: no inverse"
    assert lab.readouts["Handedness"].value.startswith("singular")
    assert "singular: no inverse" in lab.g_matrices.content
    assert "M⁻¹ (M.inverse)" not in lab.g_matrices.content
    # the object is drawn flattened (all vertices on the plane M maps everything to)
    m = mats["M"]
    assert np.allclose(lab.object_vertices[0], m.multiply_point3x4(lab.mesh.vertices[0]))
    lab.set_factors(scale=(0.0, 0.0, 0.0), point=(1, 2, 3))
    assert lab.readouts["multiply_point(p)"].value == fmt_vec(
        lab.matrices()["M"].multiply_point((1, 2, 3)), 4
    )
    lab.set_factors(scale=(1, 1, 1))
    assert lab.matrices()["inverse"] is not None
    assert lab.readouts["M⁻¹·M = I"].value.startswith("yes")


# ---------------------------------------------------------------------- the drawn object


def test_object_is_drawn_with_m_applied_by_the_core(lab):
    lab.set_factors(**FACTORS, order="R·S·T")
    m = lab.matrices()["M"]
    expected = np.array([np.asarray(m.multiply_point3x4(v)) for v in lab.mesh.vertices])
    assert np.allclose(lab.object_vertices, expected, atol=1e-12)
    assert np.allclose(lab.drawn_vertices, frames.points(expected), atol=1e-5)
    assert np.allclose(np.asarray(lab.object.vertices), lab.drawn_vertices)
    assert _outward(lab.drawn_vertices, lab.drawn_faces).all()  # shear keeps det > 0


def test_different_orders_put_the_object_in_different_places(lab):
    lab.set_factors(**FACTORS)
    drawn = {}
    for order in ORDERS:
        lab.set_order(order)
        drawn[order] = lab.drawn_vertices.copy()
    for a, b in itertools.combinations(ORDERS, 2):
        assert np.abs(drawn[a] - drawn[b]).max() > 0.1, (a, b)


def test_rt_vs_tr_preset(lab):
    lab.preset("RT vs TR")
    assert lab.order == "R·T·S"
    origin_rt = _numbers(lab.readouts["multiply_point(p)"].value)
    assert origin_rt == pytest.approx([1.0607, 1.0607, 0.0], abs=1e-4)  # rotated with T
    lab.set_order("T·R·S")
    assert _numbers(lab.readouts["multiply_point(p)"].value) == pytest.approx([1.5, 0, 0])
    assert lab.g_order.value == "T·R·S"


def test_shear_preset_is_h_xy(lab):
    lab.preset("Shear H_xy(θ)")
    h = lab.matrices()["H"]
    assert h.approx_equal(M4.shear_xy(45), 1e-12)
    x, y, z = lab.point
    got = _numbers(lab.readouts["multiply_point(p)"].value)
    assert got == pytest.approx([x + y, y, z], abs=1e-4)  # x' = x + y cot 45


def test_every_preset_loads_and_shows_its_state(lab):
    for name, state in PRESETS.items():
        lab.preset(name)
        for key in ("translation", "rotation", "scale", "shear", "point", "direction"):
            assert getattr(lab, key) == pytest.approx(state[key]), (name, key)
        assert lab.order == state["order"]
        assert lab.g_s.value == pytest.approx(state["scale"])
        assert lab.g_order.value == state["order"]
    lab.preset("Identity")
    assert lab.matrices()["M"].is_identity
    assert lab.readouts["M⁻¹·M = I"].value == "yes (max error 0.0e+00)"


# ---------------------------------------------------------------------- bad input


def test_typed_values_out_of_range_are_clamped(lab):
    lab.g_rot[0].value = 500.0  # the slider's text box takes anything
    assert lab.rotation[0] == 180.0 and lab.g_rot[0].value == 180.0
    lab.g_rot[2].value = -1e9
    assert lab.rotation[2] == -180.0
    lab.g_s.value = (99.0, -99.0, 2.0)
    lo, hi = RANGES["scale"]
    assert lab.scale == (hi, lo, 2.0) and lab.g_s.value == (hi, lo, 2.0)
    m = lab.matrices()["M"]
    assert lab.readouts["det(M)"].value == fmt(m.determinant, 4)
    assert m.determinant == pytest.approx(hi * lo * 2.0 * 1.0)


def test_nan_and_non_numbers_are_reverted(lab):
    lab.set_factors(translation=(1, 2, 3), rotation=(10, 20, 30))
    lab.g_rot[1].value = float("nan")
    assert lab.rotation == (10.0, 20.0, 30.0) and lab.g_rot[1].value == 20.0
    lab.g_t.value = (float("nan"), 5.0, float("inf"))
    assert lab.translation == (1.0, 5.0, 3.0) and lab.g_t.value == (1.0, 5.0, 3.0)
    # what a browser can leave in a vector field (an empty box, a word) and an order that
    # is not one of the six, put behind viser's back
    lab.g_p._impl.value = ("", "abc", None)
    lab.g_order._impl.value = "T·T·T"
    before = lab.point
    lab.update_from_gui()
    assert lab.point == before and lab.g_p.value == before
    assert lab.rotation == (10.0, 20.0, 30.0)
    assert lab.order == "T·R·S" and lab.g_order.value == "T·R·S"
    assert lab.readouts["multiply_point(p)"].value == fmt_vec(
        lab.matrices()["M"].multiply_point(before), 4
    )


def test_typed_values_go_through_to_the_matrices(lab):
    lab.g_s.value = (-2.0, 1.0, 1.0)
    assert lab.matrices()["S"].equals(M4.scale((-2, 1, 1)))
    assert lab.readouts["Handedness"].value.startswith("handedness flipped")
    lab.g_order.value = "S·R·T"
    assert lab.order == "S·R·T"
    lab.g_h.value = (0.5, 0.0, 0.0)
    assert lab.matrices()["H"].equals(M4.shear(xy=0.5))


def test_python_api_rejects_bad_values(lab):
    with pytest.raises(ValueError, match="order"):
        lab.set_order("T·R")
    with pytest.raises(ValueError, match="preset"):
        lab.preset("nope")
    with pytest.raises(ValueError, match="finite"):
        lab.set_factors(scale=(1, float("nan"), 1))
    with pytest.raises(ValueError, match="three"):
        lab.set_factors(translation=(1, 2))
    lab.set_factors(translation=(100, 0, 0))  # clamped like a typed value
    assert lab.translation == (RANGES["translation"][1], 0.0, 0.0)


# ---------------------------------------------------------------------- the lab in the app


def test_lab_uses_only_scene_gui_and_atomic(server):
    target = types.SimpleNamespace(scene=server.scene, gui=server.gui, atomic=server.atomic)
    lab = TransformLab(target, root="/transform_ns")
    try:
        lab.preset("Lecture TRS example")
        assert lab.readouts["multiply_point(p)"].value == "(1.7071, 2.0000, -3.7071)"
    finally:
        lab.folder.remove()
        lab.node.remove()


def test_set_visible_toggles_the_3d_root_and_the_folder(lab):
    assert TransformLab.title == "Transformations"
    lab.set_visible(False)
    assert lab.node.visible is False and lab.folder.visible is False
    lab.set_visible(True)
    assert lab.node.visible is True and lab.folder.visible is True


def test_camera_frames_every_preset_left_of_the_panel(lab):
    """A pinhole at the viewer's field of view, in a 1280x800 window: the lab's objects
    (axes, both objects, p, M·p, d, M·d) of every preset land in the left 62% of the
    window (the control panel covers the rest), in front of the camera."""
    from armillary.viewer.client_view import FOV_DEGREES, default_camera
    from armillary.viewer.framing import project

    w, h = 1280, 800
    pos, look = default_camera(TransformLab)
    for name in PRESETS:
        lab.preset(name)
        m = lab.matrices()["M"]
        pts = np.vstack(
            [
                frames.points(lab.drawn_vertices),  # back to Unity (the mirror is its inverse)
                lab.mesh.vertices,
                np.eye(3) * 2.25,
                [
                    lab.point,
                    m.multiply_point(lab.point),
                    lab.direction,
                    m.multiply_vector(lab.direction),
                ],
            ]
        )
        f = np.asarray(look) - np.asarray(pos)
        assert ((pts - np.asarray(pos)) @ f > 0.5).all(), name  # in front of the camera
        px = project(pts, pos, look, FOV_DEGREES, w, h)
        assert px[:, 0].min() > 0 and px[:, 0].max() < 0.62 * w, (name, px[:, 0].min())
        assert px[:, 1].min() > 0 and px[:, 1].max() < h, (name, px[:, 1].min())
