"""Transform semantics (docs/unity-semantics.md §5): golden (G) and model (M) vectors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from armillary import Matrix4x4, Quaternion, Scene, Space, Vector3
from conftest import close, same_rotation

E = Quaternion.euler
H = math.sqrt(0.5)


def parent_child():
    """docs/unity-semantics.md §5.1: P = (pos (1,0,0), Euler(0,90,0), scale 2), C at local
    (0,0,1)."""
    s = Scene()
    p = s.create("P", local_position=(1, 0, 0), local_rotation=E(0, 90, 0), local_scale=(2, 2, 2))
    c = s.create("C", parent=p, local_position=(0, 0, 1))
    return s, p.transform, c.transform


def single(rot=None, pos=(0, 0, 0), scale=(1, 1, 1)):
    s = Scene()
    o = s.create(
        "O", local_position=pos, local_rotation=rot or Quaternion.identity, local_scale=scale
    )
    return o.transform


# ---------------------------------------- docs/unity-semantics.md §5.1
def test_golden_5_1_child_position_and_rotation():
    _, _, c = parent_child()
    assert close(c.position, (3, 0, 0))
    assert close(c.rotation, (0, H, 0, H))


def test_golden_5_1_matrices():
    _, _, c = parent_child()
    l2w = c.local_to_world_matrix
    assert isinstance(l2w, Matrix4x4)
    assert close(np.asarray(l2w), [[0, 0, 2, 3], [0, 2, 0, 0], [-2, 0, 0, 0], [0, 0, 0, 1]])
    w2l = np.asarray(c.world_to_local_matrix)
    assert close(w2l, [[0, 0, -0.5, 0], [0, 0.5, 0, 0], [0.5, 0, 0, -1.5], [0, 0, 0, 1]])


def test_golden_5_1_setters():
    _, _, c = parent_child()
    c.position = (1, 0, 0)
    assert close(c.local_position, (0, 0, 0))
    c.rotation = Quaternion.identity
    assert close(c.local_rotation, (0, -H, 0, H))
    assert close(c.local_euler_angles, (0, 270, 0), atol=1e-6)


def test_golden_5_2_euler_angles_read_back_canonical():
    t = single()
    t.euler_angles = (180, 0, 0)
    assert close(t.euler_angles, (0, 180, 180), atol=1e-9)
    t.local_euler_angles = (10, 20, 30)
    assert close(t.local_euler_angles, (10, 20, 30), atol=1e-9)


def test_model_rotation_setter_normalises():
    t = single()
    t.rotation = (0, 0, 0, 2)
    assert close(t.rotation, (0, 0, 0, 1))
    with pytest.raises(ValueError, match="rotation"):
        t.rotation = (0, 0, 0, 0)


# ---------------------------------------- docs/unity-semantics.md §5.3
def test_model_5_3_lossy_scale_exact_without_skew():
    s = Scene()
    p = s.create("P", local_scale=(2, 1, 1))
    c = s.create("C", parent=p, local_rotation=E(0, 0, 90))
    assert close(c.transform.lossy_scale, (1, 2, 1))
    assert not c.transform.has_shear


def test_model_5_3_lossy_scale_skewed_is_not_column_lengths():
    s = Scene()
    p = s.create("P", local_scale=(2, 1, 1))
    c = s.create("C", parent=p, local_rotation=E(0, 0, 45))
    m = np.asarray(c.transform.local_to_world_matrix)[:3, :3]
    col_lengths = np.linalg.norm(m, axis=0)
    assert close(col_lengths, (1.581139, 1.581139, 1), atol=1e-6)
    assert not close(c.transform.lossy_scale, col_lengths, atol=1e-3)
    assert close(c.transform.lossy_scale, (1.5, 1.5, 1))  # the model's value
    assert c.transform.has_shear


def test_world_decomposition_keeps_shear():
    s = Scene()
    p = s.create("P", local_scale=(2, 1, 1))
    c = s.create("C", parent=p, local_rotation=E(0, 0, 45), local_position=(1, 2, 3))
    d = c.transform.world_decomposition()
    rebuilt = Matrix4x4.compose(*d)
    assert close(np.asarray(rebuilt), np.asarray(c.transform.local_to_world_matrix))
    assert not close(d.shear, (0, 0, 0), atol=1e-6)


# ---------------------------------------- docs/unity-semantics.md §5.5
def test_golden_5_5_point_direction_vector():
    _, p, _ = parent_child()
    f = Vector3.forward
    assert close(p.transform_direction(f), (1, 0, 0))
    assert close(p.transform_vector(f), (2, 0, 0))
    assert close(p.transform_point(f), (3, 0, 0))
    assert close(p.inverse_transform_point((3, 0, 0)), (0, 0, 1))
    assert close(p.inverse_transform_vector((2, 0, 0)), (0, 0, 1))
    assert close(p.inverse_transform_direction((1, 0, 0)), (0, 0, 1))


# ---------------------------------------- docs/unity-semantics.md §5.6
def test_golden_5_6_rotate_self_and_world():
    t = single(E(90, 0, 0))
    t.rotate(0, 90, 0)
    assert close(t.rotation, (0.5, 0.5, 0.5, 0.5))
    assert close(t.euler_angles, (0, 90, 90), atol=1e-4)
    assert close(t.forward, (1, 0, 0))
    t = single(E(90, 0, 0))
    t.rotate(0, 90, 0, Space.WORLD)
    assert close(t.rotation, (0.5, 0.5, -0.5, 0.5))
    assert close(t.euler_angles, (90, 90, 0), atol=1e-4)
    assert close(t.forward, (0, -1, 0))
    t = single(E(90, 0, 0))
    t.rotate((0, 90, 0), space=Space.WORLD)  # the vector form, keyword space
    assert close(t.rotation, (0.5, 0.5, -0.5, 0.5))


def test_golden_5_6_rotate_axis_angle_self():
    t = single(E(0, 90, 0))
    t.rotate(Vector3.right, 90)
    assert close(t.rotation, (0.5, 0.5, -0.5, 0.5))
    t = single(E(0, 90, 0))
    t.rotate(Vector3.right, 90, Space.WORLD)  # about world x: AngleAxis(90, x) * R
    assert same_rotation(t.rotation, Quaternion.angle_axis(90, (1, 0, 0)) * E(0, 90, 0))


def test_golden_5_6_rotate_around():
    t = single(pos=(1, 0, 0))
    t.rotate_around((0, 0, 0), Vector3.up, 90)
    assert close(t.position, (0, 0, -1))
    assert same_rotation(t.rotation, E(0, 90, 0))
    t = single(pos=(2, 0, 0))
    t.rotate_around((1, 0, 1), Vector3.up, 90)
    assert close(t.position, (0, 0, 0))


# ---------------------------------------- docs/unity-semantics.md §5.7
def test_golden_5_7_translate_self_ignores_scale():
    t = single(E(0, 90, 0), scale=(5, 5, 5))
    assert close(t.transform_vector((0, 0, 1)), (5, 0, 0))
    t.translate((0, 0, 1))
    assert close(t.position, (1, 0, 0))
    t.translate(0, 0, 1, Space.WORLD)
    assert close(t.position, (1, 0, 1))


def test_translate_relative_to_other_transform():
    s = Scene()
    a = s.create("A").transform
    b = s.create("B", local_rotation=E(0, 90, 0)).transform
    a.translate((0, 0, 2), b)
    assert close(a.position, (2, 0, 0))


# ---------------------------------------- docs/unity-semantics.md §5.8
def test_golden_5_8_look_at():
    t = single()
    t.look_at((1, 0, 0))
    assert close(t.rotation, (0, H, 0, H))
    t = single()
    t.look_at((1, 1, 1))
    assert same_rotation(t.rotation, (-0.279848, 0.364705, 0.115917, 0.880476), atol=1e-6)
    assert close(t.euler_angles, (324.7356, 45, 0), atol=1e-4)


def test_model_5_8_look_at_parallel_to_up_falls_back():
    t = single()
    t.look_at((0, 10, 0))
    assert same_rotation(t.rotation, (-H, 0, 0, H))


def test_look_at_transform_target_and_zero_direction():
    s = Scene()
    a = s.create("A").transform
    b = s.create("B", local_position=(1, 0, 0)).transform
    a.look_at(b)
    assert close(a.forward, (1, 0, 0))
    a.look_at((0, 0, 0))  # the object's own position: rotation unchanged (model)
    assert close(a.forward, (1, 0, 0))


# ---------------------------------------- docs/unity-semantics.md §5.9
def test_golden_5_9_axes_get():
    t = single(E(0, 90, 0))
    assert close(t.forward, (1, 0, 0))
    assert close(t.right, (0, 0, -1))
    assert close(t.up, (0, 1, 0))


def test_golden_5_9_axes_set_start_from_world_axes():
    t = single(E(30, 40, 50))
    t.forward = (1, 0, 0)
    assert same_rotation(t.rotation, Quaternion.look_rotation((1, 0, 0)))
    t.right = (0, 1, 0)
    assert same_rotation(t.rotation, Quaternion.from_to_rotation((1, 0, 0), (0, 1, 0)))
    assert close(t.right, (0, 1, 0))
    t.up = (0, 0, 1)
    assert same_rotation(t.rotation, Quaternion.from_to_rotation((0, 1, 0), (0, 0, 1)))
    assert close(t.up, (0, 0, 1))


# ---------------------------------------- zero scale and bad input
def test_model_zero_scale_world_to_local_is_guarded():
    s = Scene()
    p = s.create("P", local_position=(1, 2, 3), local_scale=(2, 0, 4))
    w2l = np.asarray(p.transform.world_to_local_matrix)
    assert np.isfinite(w2l).all()
    assert close(w2l, [[0.5, 0, 0, -0.5], [0, 0, 0, 0], [0, 0, 0.25, -0.75], [0, 0, 0, 1]])
    # Matrix4x4.inverse of the same (singular) matrix is the zero matrix: a different answer.
    assert close(np.asarray(p.transform.local_to_world_matrix.inverse), np.zeros((4, 4)))
    assert close(p.transform.inverse_transform_point((3, 5, 7)), (1, 0, 1))


def test_nan_and_bad_types_raise():
    t = single()
    for attr in ("position", "local_position", "local_scale", "euler_angles"):
        with pytest.raises(ValueError, match=attr):
            setattr(t, attr, (0, float("nan"), 0))
    with pytest.raises(ValueError):
        t.rotation = (0, float("nan"), 0, 1)
    with pytest.raises(ValueError):
        t.translate((float("nan"), 0, 0))
    with pytest.raises(TypeError):
        t.rotate((0, 1, 0), 30, "world")
    with pytest.raises(ValueError):
        t.position = (1, 2)
