"""The viewer's one Unity -> viewer frame conversion (armillary.viewer.frames).

Unity is left-handed, +Y up; the viewer is right-handed with +Y up (the demo sets it).
Mirroring Unity's x (glTF's mirror) must put every object where, and turn it how, Unity
shows it: a Unity object at (5, 1, 0) rotated Euler(0, 90, 0) has its forward (local +Z)
along world +X.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given

import armillary as am
from armillary import primitives
from armillary.viewer import frames
from conftest import unit_quats, vec3s


def _rot_wxyz(wxyz):
    """The rotation matrix of a scalar-first quaternion, through the core."""
    w, x, y, z = wxyz
    return am.quat_to_matrix((x, y, z, w))


def _apply(pose: frames.Pose, p):
    """What three.js does with a node pose: p_world = t + R (s * p)."""
    return pose.position + _rot_wxyz(pose.wxyz) @ (np.asarray(pose.scale) * np.asarray(p))


def test_known_object_at_5_1_0_rotated_euler_0_90_0():
    m = am.Matrix4x4.trs((5, 1, 0), am.Quaternion.euler(0, 90, 0), (1, 1, 1))
    pose = frames.pose(m)
    assert np.allclose(pose.position, [-5, 1, 0])  # x mirrored, as glTF stores it
    # Unity's local axes, as the viewer sees them
    fwd = _rot_wxyz(pose.wxyz) @ frames.point(am.Vector3.forward)
    right = _rot_wxyz(pose.wxyz) @ frames.point(am.Vector3.right)
    up = _rot_wxyz(pose.wxyz) @ frames.point(am.Vector3.up)
    assert np.allclose(fwd, frames.point(am.Vector3.right))  # forward -> Unity world +X
    assert np.allclose(fwd, [-1, 0, 0])  # ... which is the viewer's -X
    assert np.allclose(right, frames.point(am.Vector3.back))  # right -> Unity world -Z
    assert np.allclose(right, [0, 0, -1])  # ... the viewer's -Z (z is not mirrored)
    assert np.allclose(up, [0, 1, 0])
    # the cube's front face centre (local (0, 0, 0.5)) is at Unity (5.5, 1, 0)
    front = frames.point((0, 0, 0.5))
    assert np.allclose(_apply(pose, front), frames.point((5.5, 1, 0)))
    assert np.allclose(_apply(pose, front), [-5.5, 1, 0])


def test_the_viewer_shows_what_a_gltf_viewer_shows():
    # the viewer's frame is glTF's: a Unity object at (5, 1, 0) facing +Z is exported at
    # glTF (-5, 1, 0) facing +Z, and the viewer puts it there, facing the same way
    from armillary.interop import gltf

    scene = am.Scene()
    scene.create("O", local_position=(5, 1, 0), local_rotation=am.Quaternion.euler(0, 30, 0))
    import json

    (node,) = json.loads(gltf.to_bytes(scene, binary=False))["nodes"]
    pose = frames.pose(scene.find("O").transform.local_to_world_matrix)
    assert np.allclose(pose.position, node["translation"])
    x, y, z, w = node["rotation"]
    assert abs(abs(float(np.dot(pose.wxyz, [w, x, y, z]))) - 1) < 1e-12


def test_unity_axes_map_to_a_right_handed_y_up_frame():
    x, y, z = (frames.point(v) for v in (am.Vector3.right, am.Vector3.up, am.Vector3.forward))
    assert np.allclose([x, y, z], [[-1, 0, 0], [0, 1, 0], [0, 0, 1]])
    # Unity's triad is left-handed, so in the right-handed viewer right x up = back
    assert np.allclose(np.cross(x, y), -z)
    assert np.linalg.det(np.column_stack([x, y, z])) == pytest.approx(-1.0)


def test_positive_unity_rotation_looks_clockwise_from_above():
    # Euler(0, 90, 0) maps right (1,0,0) to (0,0,-1) (docs/conventions.md): in the viewer
    # Unity's right is -x, turned toward -z; seen from +Y in the right-handed viewer (x to
    # the right, z down the screen) left turns to up, clockwise, as in Unity's left-handed
    # picture; the viewer must show exactly that.
    pose = frames.pose(am.Matrix4x4.rotate(am.Quaternion.euler(0, 90, 0)))
    img = _rot_wxyz(pose.wxyz) @ frames.point((1, 0, 0))
    assert np.allclose(img, frames.point((0, 0, -1)))
    assert np.allclose(img, [0, 0, -1])


@given(unit_quats(), vec3s, vec3s)
def test_pose_places_every_point_where_unity_does_property(q, t, p):
    s = (1.5, 0.5, 2.0)
    m = am.Matrix4x4.trs(t, q, s)
    unity_world = m.multiply_point(p)
    pose = frames.pose(m)
    assert np.allclose(_apply(pose, frames.point(p)), frames.point(unity_world), atol=1e-6)
    # the converted matrix (S M S) agrees with the pose
    mv = frames.matrix(m)
    assert np.allclose(
        mv[:3, :3] @ frames.point(p) + mv[:3, 3], frames.point(unity_world), atol=1e-6
    )


@given(unit_quats())
def test_quaternion_round_trip_property(q):
    back = frames.wxyz_to_unity(frames.wxyz(q))
    assert back.approx_equal(q.normalized, atol=1e-12, rotation=True)


def test_mesh_winding_is_front_facing_for_three_js():
    # three.js front faces are counter-clockwise seen from outside in a right-handed frame:
    # cross(b - a, c - a) points away from the centre of the (convex, centred) cube.
    v, f = frames.mesh(primitives.cube())
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    n = np.cross(b - a, c - a)
    centroid = (a + b + c) / 3
    assert np.all(np.einsum("ij,ij->i", n, centroid) > 0)


def test_right_handed_view_is_the_unconverted_numbers():
    q = am.Quaternion.euler(10, 20, 30)
    assert np.allclose(frames.point((1, 2, 3), "right"), [1, 2, 3])
    assert np.allclose(frames.wxyz(q, "right"), [q.w, q.x, q.y, q.z])
    with pytest.raises(ValueError, match="handed"):
        frames.point((1, 2, 3), "up")


def test_demo_scene_objects_sit_at_the_converted_poses():
    viser = pytest.importorskip("viser")
    from armillary.viewer.app import _free_port
    from armillary.viewer.scene_view import SceneView

    server = viser.ViserServer(port=_free_port("127.0.0.1"), verbose=False)
    try:
        sv = SceneView(server)
        for name in ("Cube", "Sphere", "Capsule", "Plane"):
            t = sv.object(name).transform
            node = sv.gizmos[name]  # the object's frame: the mesh and its axes are children
            assert np.allclose(node.position, frames.point(t.position), atol=1e-6)
            w = frames.wxyz(t.rotation)
            assert abs(abs(float(np.dot(node.wxyz, w))) - 1) < 1e-6
            assert np.allclose(sv.meshes[name].scale, tuple(t.lossy_scale), atol=1e-9)
        # the Sphere is the Cube's child at local (1, 0, 0): world (6, 1, 0) at t = 0
        assert np.allclose(sv.gizmos["Sphere"].position, [-6, 1, 0], atol=1e-6)
    finally:
        server.stop()


def test_interpolation_lab_pauses_at_the_t_its_field_shows():
    # The animation writes t to its field rounded to 0.01. Pausing at t = 0.497 (shown as
    # 0.5) moves t to the shown 0.5: were the readouts left at 0.497, typing 0.5 (no change
    # to the field) would do nothing, and a readout of slerp(0.5) could not be reached.
    viser = pytest.importorskip("viser")
    import armillary as am
    from armillary.cli_convert import fmt_vec
    from armillary.viewer.app import _free_port
    from armillary.viewer.interpolation_lab import KEYS, InterpolationLab

    server = viser.ViserServer(port=_free_port("127.0.0.1"), verbose=False)
    try:
        lab = InterpolationLab(server)
        lab.set_t(0.0)
        lab.tick(0.497 / lab.speed)
        assert abs(lab.t - 0.497) < 1e-9 and lab.g_t.value == 0.5
        lab.g_playing.value = False  # pause
        assert lab.t == 0.5
        a, b = (am.Quaternion.euler(*k) for k in KEYS[:2])
        assert lab.g_slerp.value == fmt_vec(am.slerp(a, b, 0.5), 6)
        lab.g_t.value = 0.503  # while paused, a value near t is the user's, not an echo
        assert lab.t == 0.503
    finally:
        server.stop()
