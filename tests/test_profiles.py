"""Convention profiles and frame changes: known answers per engine (docs/conventions-engines.md),
the similarity law R' = B R Bᵀ vs scipy for every pair of profiles, Euler angles in each
engine's own order vs scipy, composition and inverse, whole scenes."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import armillary as am
from armillary import profiles as P

NAMES = sorted(P.PROFILES)


@pytest.mark.parametrize(
    "dst, expected",
    [
        ("unity", [1, 2, 3]),
        ("gltf", [-1, 2, 3]),  # the x mirror (glTFast 4.x, UnityGLTF)
        ("gltf_z", [1, 2, -3]),  # the z mirror (older glTFast, UniGLTF)
        ("blender", [-1, -3, 2]),  # a model faces -Y, z up
        ("unreal", [300, 100, 200]),  # x forward, y right, z up, centimetres
        ("ros", [3, -1, 2]),  # x forward, y left, z up
    ],
)
def test_known_answer_points_from_unity(dst, expected):
    np.testing.assert_array_equal(P.convert_points([1.0, 2.0, 3.0], "unity", dst), expected)


def test_handedness_and_semantic_axes():
    hand = {n: p.handedness for n, p in P.PROFILES.items()}
    assert hand == {
        "unity": "left",
        "gltf": "right",
        "gltf_z": "right",
        "opengl": "right",
        "threejs": "right",
        "blender": "right",
        "unreal": "left",
        "ros": "right",
    }
    for a, b in itertools.product(NAMES, NAMES):
        f = P.frame_change(a, b)
        flips = P.profile(a).handedness != P.profile(b).handedness
        assert f.determinant == (-1.0 if flips else 1.0)
        # semantic up maps to semantic up
        up_a = P.profile(a).semantic_matrix[1]
        up_b = P.profile(b).semantic_matrix[1]
        np.testing.assert_array_equal(f.directions(up_a), up_b)


def test_unity_gltf_is_the_core_mirror():
    # one mirror: the profiles, glTF import/export and the viewer all use GLTF_MIRROR
    from armillary.viewer import frames

    assert P.GLTF_MIRROR == "x" and frames.MIRROR == P.GLTF_MIRROR
    q = am.Quaternion.euler(10, 20, 30)
    ax = P.GLTF_MIRROR
    np.testing.assert_array_equal(P.convert_quats(q, "unity", "gltf"), am.mirror_quat(q, ax))
    np.testing.assert_array_equal(
        P.convert_quats(q, "unity", "gltf"), np.asarray(q) * [1, -1, -1, 1]
    )
    m = am.quat_to_matrix(q)
    np.testing.assert_allclose(P.convert_matrices(m, "unity", "gltf"), am.mirror_matrix(m, ax))
    np.testing.assert_array_equal(P.frame_change("unity", "gltf").basis, np.diag([-1, 1, 1]))
    # the z-mirror profile is the old conversion: the core's default mirror
    np.testing.assert_array_equal(P.convert_quats(q, "unity", "gltf_z"), am.mirror_quat(q))
    # glTF <-> Blender is Blender's importer's (x, y, z) -> (x, -z, y) under either reading
    np.testing.assert_array_equal(P.convert_points([1.0, 2.0, 3.0], "gltf", "blender"), [1, -3, 2])


@settings(max_examples=60)
@given(st.integers(0, 2**31 - 1), st.sampled_from(NAMES), st.sampled_from(NAMES))
def test_rotation_similarity_vs_scipy_property(seed, a, b):
    r = Rotation.random(random_state=seed)
    f = P.frame_change(a, b)
    bm = f.basis
    want = bm @ r.as_matrix() @ bm.T
    got = Rotation.from_quat(f.quats(r.as_quat())).as_matrix()
    np.testing.assert_allclose(got, want, atol=1e-12)
    # a rotated point stays the rotated point: (R p)' = R' p'
    p = np.random.default_rng(seed).normal(size=3)
    lhs = f.points(r.apply(p))
    rhs = Rotation.from_quat(f.quats(r.as_quat())).apply(f.points(p))
    np.testing.assert_allclose(lhs, rhs, atol=1e-9 * max(1, f.scale))
    m4 = np.eye(4)
    m4[:3, :3], m4[:3, 3] = r.as_matrix() * 2.0, p
    out = P.convert_matrices(m4, a, b)
    np.testing.assert_allclose(out[:3, :3], bm @ (2.0 * r.as_matrix()) @ bm.T, atol=1e-12)
    np.testing.assert_allclose(out[:3, 3], f.scale * bm @ p, atol=1e-12)


def test_composition_and_inverse():
    for a, b, c in itertools.product(NAMES, repeat=3):
        ab, bc, ac = P.frame_change(a, b), P.frame_change(b, c), P.frame_change(a, c)
        np.testing.assert_allclose(bc.after(ab).basis, ac.basis)
        assert bc.after(ab).scale == pytest.approx(ac.scale)
    f = P.frame_change("unity", "unreal")
    np.testing.assert_allclose(f.inverse().points(f.points([1.0, 2.0, 3.0])), [1, 2, 3])


# ------------------------------------------------------------------ Euler in each engine's order
def test_unity_euler_is_quaternion_euler():
    for ang in [(10, 20, 30), (-80, 170, 5), (90, 0, 45)]:
        q = P.euler_to_quat(ang, "unity", degrees=True)
        assert am.Quaternion.angle(am.Quaternion(*q), am.Quaternion.euler(*ang)) < 1e-4


def test_ros_blender_threejs_euler_vs_scipy():
    ang = np.array([25.0, -40.0, 70.0])
    pairs = [("ros", "xyz"), ("blender", "xyz"), ("threejs", "XYZ"), ("gltf", "XYZ")]
    for name, seq in pairs + [("gltf_z", "XYZ")]:
        want = Rotation.from_euler(seq, ang, degrees=True).as_quat()
        got = P.euler_to_quat(ang, name, degrees=True)
        assert abs(np.dot(want, got)) == pytest.approx(1.0, abs=1e-12), name


@pytest.mark.parametrize(
    "pyr, axis, image",
    [
        ((90, 0, 0), [1, 0, 0], [0, 0, 1]),  # positive pitch: the nose (forward X) goes up
        ((0, 90, 0), [1, 0, 0], [0, 1, 0]),  # positive yaw: forward turns to the right (+Y)
        ((0, 0, 90), [0, 1, 0], [0, 0, -1]),  # positive roll: the right wing goes down
    ],
)
def test_unreal_frotator_known_answers(pyr, axis, image):
    q = P.euler_to_quat(pyr, "unreal", degrees=True)
    np.testing.assert_allclose(Rotation.from_quat(q).apply(axis), image, atol=1e-12)


def test_convert_euler_between_engines():
    # a yaw to the right is a yaw to the right everywhere
    np.testing.assert_allclose(
        P.convert_euler([0, 30, 0], "unity", "unreal", degrees=True), [0, 30, 0]
    )
    # Unity's +x tilts forward down = Unreal's negative pitch
    np.testing.assert_allclose(
        P.convert_euler([20, 0, 0], "unity", "unreal", degrees=True), [-20, 0, 0]
    )
    rng = np.random.default_rng(5)
    for a, b in itertools.product(NAMES, NAMES):
        ang = rng.uniform(-60, 60, 3)
        there = P.convert_euler(ang, a, b, degrees=True)
        back = P.convert_euler(there, b, a, degrees=True)
        np.testing.assert_allclose(back, ang, atol=1e-9)


def test_profile_euler_is_radians_unless_degrees():
    # ROS RPY is radians in its API: roll = pi/2 about +X (forward) takes +Y (left) to +Z.
    q = P.euler_to_quat([np.pi / 2, 0.0, 0.0], "ros", degrees=False)
    np.testing.assert_allclose(Rotation.from_quat(q).apply([0, 1, 0]), [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(P.quat_to_euler(q, "ros"), [np.pi / 2, 0, 0], atol=1e-12)
    np.testing.assert_allclose(P.quat_to_euler(q, "ros", degrees=True), [90, 0, 0], atol=1e-9)
    r = P.convert_euler([0.5, 0.0, 0.0], "ros", "ros", degrees=False)
    np.testing.assert_allclose(r, [0.5, 0, 0], atol=1e-12)


@pytest.mark.parametrize("name", NAMES)
def test_quat_to_euler_is_the_inverse_over_arrays(name):
    rng = np.random.default_rng(11)
    ang = rng.uniform(-1.2, 1.2, (2, 5, 3))  # away from gimbal lock for every profile
    q = P.euler_to_quat(ang, name, degrees=False)
    assert q.shape == (2, 5, 4)
    back = P.quat_to_euler(q, name)
    assert back.shape == ang.shape
    np.testing.assert_allclose(back, ang, atol=1e-12)
    np.testing.assert_allclose(P.quat_to_euler(q[1, 2], name), ang[1, 2], atol=1e-12)


def test_profile_euler_bad_input():
    with pytest.raises(ValueError, match=r"angles must have shape \(\.\.\., 3\)"):
        P.euler_to_quat([1.0, 2.0], "unity", degrees=True)
    with pytest.raises(ValueError, match="angles must be finite"):
        P.convert_euler([np.nan, 0, 0], "unity", "ros", degrees=True)
    with pytest.raises(ValueError, match="unknown profile"):
        P.quat_to_euler([0, 0, 0, 1], "maya")


def test_convert_scene_world_positions_follow_the_frame():
    scene = am.scene.lecture()
    scene.find("Cube").transform.local_rotation = am.Quaternion.euler(0, 30, 0)
    for dst in NAMES:
        out = P.convert_scene(scene, "unity", dst)
        f = P.frame_change("unity", dst)
        for o in scene:
            got = out.find(o.name) if o.name != "Sphere" else out.find("Cube/Sphere")
            np.testing.assert_allclose(
                np.asarray(got.transform.position),
                f.points(np.asarray(o.transform.position)),
                atol=1e-9,
            )
            assert got.primitive == o.primitive


def test_bad_input():
    with pytest.raises(ValueError, match="unknown profile"):
        P.profile("maya")
    assert P.profile("Three.js") is P.PROFILES["threejs"]
    with pytest.raises(ValueError, match="signed permutation"):
        am.FrameChange([[0.5, 0, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(ValueError, match="exactly one"):
        am.FrameChange([[1, 0, 0], [1, 0, 0], [0, 0, 1]])
    with pytest.raises(ValueError, match="scale"):
        am.FrameChange(np.eye(3), 0.0)
    with pytest.raises(ValueError, match="shape"):
        P.convert_points([1.0, 2.0], "unity", "gltf")
    with pytest.raises(ValueError, match="finite"):
        P.convert_quats([np.nan, 0, 0, 1], "unity", "gltf")
    with pytest.raises(ValueError, match="shape"):
        P.convert_matrices(np.eye(2), "unity", "gltf")
