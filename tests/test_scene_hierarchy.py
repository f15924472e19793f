"""Hierarchy: parenting (docs/unity-semantics.md §5.4), cycles, destroy, find, sibling order,
batch access, and hypothesis properties on random trees."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import armillary as am
from armillary import Quaternion, Scene
from armillary.scene import DestroyedError
from conftest import close, same_rotation, trs_np, unit_quats

E = Quaternion.euler


def local_np(t) -> np.ndarray:
    return trs_np(t.local_position, t.local_rotation, t.local_scale)


# ---------------------------------------- docs/unity-semantics.md §5.4
def test_golden_5_4_set_parent_world_position_stays():
    s = Scene()
    p = s.create("P", local_position=(10, 0, 0), local_rotation=E(0, 90, 0), local_scale=(2, 2, 2))
    c = s.create("C", local_position=(10, 0, 5), local_rotation=E(0, 90, 0))
    kept = c.transform.set_parent(p.transform)
    assert kept is True
    assert close(c.transform.local_position, (-2.5, 0, 0))
    assert same_rotation(c.transform.local_rotation, Quaternion.identity)
    assert close(c.transform.local_scale, (0.5, 0.5, 0.5))  # model (M) for the scale
    assert close(c.transform.position, (10, 0, 5))


def test_golden_5_4_set_parent_without_world_position_stays_keeps_locals():
    s = Scene()
    p = s.create("P", local_position=(10, 0, 0), local_rotation=E(0, 90, 0), local_scale=(2, 2, 2))
    c = s.create("C", local_position=(10, 0, 5), local_rotation=E(0, 90, 0))
    kept = c.transform.set_parent(p.transform, world_position_stays=False)
    assert kept is False  # the world pose changed
    assert close(c.transform.local_position, (10, 0, 5))
    assert close(c.transform.position, (20, 0, -20))  # P.TransformPoint((10,0,5))


def test_parent_property_means_stays_true_and_none_unparents():
    s = Scene()
    p = s.create("P", local_position=(1, 2, 3), local_scale=(2, 2, 2))
    c = s.create("C", local_position=(5, 5, 5))
    c.transform.parent = p.transform
    assert c.transform.parent == p.transform
    assert close(c.transform.position, (5, 5, 5))
    c.transform.parent = None
    assert c.transform.parent is None
    assert close(c.transform.local_position, (5, 5, 5))
    assert close(c.transform.local_scale, (1, 1, 1))


def test_set_parent_under_shear_is_reported():
    s = Scene()
    p = s.create("P", local_scale=(2, 1, 1))
    c = s.create("C", local_rotation=E(0, 0, 45))
    assert c.transform.set_parent(p.transform) is False
    # TRS under P cannot hold the old (unsheared) pose: the model's local values give a
    # sheared world matrix; the position is still exact.
    assert c.transform.has_shear is True
    assert close(c.transform.position, (0, 0, 0))


def test_cycles_raise_value_error():
    s = Scene()
    a = s.create("A")
    b = s.create("B", parent=a)
    c = s.create("C", parent=b)
    with pytest.raises(ValueError, match="cycle"):
        a.transform.set_parent(a.transform)
    with pytest.raises(ValueError, match="descendant"):
        a.transform.set_parent(c.transform)
    assert c.transform.parent == b.transform and a.transform.parent is None


def test_parent_from_another_scene_raises():
    a = Scene().create("A")
    b = Scene().create("B")
    with pytest.raises(ValueError, match="another scene"):
        a.transform.set_parent(b.transform)


# ---------------------------------------- destroy, find, order
def test_destroyed_handles_raise_clear_error():
    s = Scene()
    a = s.create("A")
    b = s.create("B", parent=a)
    t = b.transform
    s.destroy(a)
    assert issubclass(DestroyedError, ValueError)
    with pytest.raises(DestroyedError, match="destroyed"):
        _ = t.position
    with pytest.raises(DestroyedError, match="'B'"):
        _ = b.transform
    assert not t.is_alive and not b.is_alive
    assert s.find("A") is None and len(s) == 0 and s.objects == []
    # The slot is reused by a new object, but the old handle stays invalid.
    c = s.create("C")
    assert c.transform.index in (0, 1)
    with pytest.raises(DestroyedError):
        t.local_position = (1, 2, 3)
    with pytest.raises(DestroyedError):
        s.destroy(b)


def test_find_by_name_and_path():
    s = Scene()
    cube = s.create("Cube")
    sphere = s.create("Sphere", parent=cube)
    s.create("Sphere")
    assert s.find("Cube/Sphere") is sphere
    assert s.find("Sphere") is sphere  # depth-first in sibling order
    assert s.find("/Sphere") is not sphere
    assert s.find("Nope") is None
    assert cube.transform.find("Sphere") == sphere.transform
    assert cube.transform.find("Cube") is None


def test_children_and_sibling_order():
    s = Scene()
    p = s.create("P")
    kids = [s.create(n, parent=p) for n in "abc"]
    assert [t.name for t in p.transform.children] == ["a", "b", "c"]
    kids[2].transform.set_as_first_sibling()
    assert [t.name for t in p.transform.children] == ["c", "a", "b"]
    kids[2].transform.set_sibling_index(1)
    assert p.transform.get_child(1) == kids[2].transform
    assert p.transform.get_child(-1) == kids[1].transform
    assert p.transform.child_count == 3
    with pytest.raises(IndexError):
        p.transform.get_child(3)
    assert kids[0].transform.root == p.transform
    assert kids[0].transform.is_child_of(p.transform)
    assert not p.transform.is_child_of(kids[0].transform)
    assert kids[0].transform.game_object is kids[0]


def test_inactive_parent_deactivates_children():
    s = Scene()
    p = s.create("P")
    c = s.create("C", parent=p)
    p.active = False
    assert c.active_self and not c.active_in_hierarchy


# ---------------------------------------- batch access
def test_batch_setter_and_world_matrices():
    s = Scene()
    a = s.create("A")
    b = s.create("B", parent=a)
    idx = [a.transform.index, b.transform.index]
    pos = [[1, 0, 0], [0, 2, 0]]
    rot = [list(E(0, 90, 0)), [0, 0, 0, 2]]
    scl = [[2, 2, 2], [1, 1, 1]]
    s.set_local_trs_batch(idx, pos, rot, scl)
    w = s.world_matrices()
    assert w.shape == (2, 4, 4)
    want = trs_np(*[(1, 0, 0), E(0, 90, 0), (2, 2, 2)]) @ trs_np((0, 2, 0), (0, 0, 0, 1), (1, 1, 1))
    assert close(w[b.transform.index], want)
    assert close(b.transform.local_rotation, (0, 0, 0, 1))  # normalised


def test_batch_setter_validates_before_changing_anything():
    s = Scene()
    a = s.create("A", local_position=(1, 1, 1))
    i = [a.transform.index]
    with pytest.raises(ValueError, match="positions"):
        s.set_local_trs_batch(i, [[np.nan, 0, 0]], [[0, 0, 0, 1]], [[1, 1, 1]])
    with pytest.raises(ValueError, match="rotations"):
        s.set_local_trs_batch(i, [[0, 0, 0]], [[0, 0, 0, 0]], [[1, 1, 1]])
    with pytest.raises(ValueError, match="shape"):
        s.set_local_trs_batch(i, [[0, 0]], [[0, 0, 0, 1]], [[1, 1, 1]])
    with pytest.raises(ValueError, match="live"):
        s.set_local_trs_batch([5], [[0, 0, 0]], [[0, 0, 0, 1]], [[1, 1, 1]])
    assert close(a.transform.local_position, (1, 1, 1))


def test_destroyed_rows_are_nan():
    s = Scene()
    a = s.create("A")
    b = s.create("B")
    ia, ib = a.transform.index, b.transform.index
    s.destroy(a)
    w = s.world_matrices()
    assert np.isnan(w[ia]).all()
    assert np.isfinite(w[ib]).all()


# ---------------------------------------- properties
scales = st.sampled_from([0.5, 1.0, 2.0, 3.0, -1.0])
positions = st.tuples(*[st.floats(-5, 5, allow_nan=False)] * 3)


@st.composite
def trees(draw):
    n = draw(st.integers(1, 8))
    parents = [None] + [draw(st.one_of(st.none(), st.integers(0, i - 1))) for i in range(1, n)]
    trs = [
        (draw(positions), draw(unit_quats()), (draw(scales), draw(scales), draw(scales)))
        for _ in range(n)
    ]
    return parents, trs


def build(parents, trs):
    s = Scene()
    objs = []
    for k, (par, (p, q, sc)) in enumerate(zip(parents, trs)):
        parent = None if par is None else objs[par]
        objs.append(
            s.create(f"n{k}", parent=parent, local_position=p, local_rotation=q, local_scale=sc)
        )
    return s, objs


def world_np(t) -> np.ndarray:
    m = local_np(t)
    p = t.parent
    return m if p is None else world_np(p) @ m


@settings(max_examples=100)
@given(trees())
def test_world_is_parent_world_times_local_property(tree):
    s, objs = build(*tree)
    w = s.world_matrices()
    for o in objs:
        t = o.transform
        assert close(w[t.index], world_np(t), atol=1e-9)
        assert close(np.asarray(t.local_to_world_matrix), w[t.index], atol=1e-12)
        assert close(t.position, w[t.index][:3, 3], atol=1e-9)


def shear_of(m3: np.ndarray) -> float:
    c = m3 / np.linalg.norm(m3, axis=0)
    g = c.T @ c
    return float(np.abs(g - np.diag(np.diag(g))).max())


@settings(max_examples=150)
@given(trees(), st.data())
def test_reparent_with_world_position_stays_property(tree, data):
    s, objs = build(*tree)
    n = len(objs)
    x = objs[data.draw(st.integers(0, n - 1))].transform
    candidates = [None] + [o.transform for o in objs if not o.transform.is_child_of(x)]
    y = data.draw(st.sampled_from(candidates))
    old = np.asarray(x.local_to_world_matrix)
    old_pos = x.position
    old_rot = x.rotation
    kept = x.set_parent(y, world_position_stays=True)
    new = np.asarray(x.local_to_world_matrix)
    assert close(x.position, old_pos, atol=1e-9)  # the position is always kept
    # What the new local matrix would have to be; TRS can hold it only without shear.
    needed = old if y is None else np.linalg.inv(np.asarray(y.local_to_world_matrix)) @ old
    if kept:
        assert close(new, old, atol=1e-7 * max(1.0, np.abs(old).max()))
        assert shear_of(needed[:3, :3]) < 1e-6
    else:
        # The flag is truthful: the world matrix did change.
        assert not close(new, old, atol=1e-9)
        # It changes only when no local TRS with the model's rotation
        # (localRotation = parent.rotation⁻¹ · rotation) reproduces the world matrix: the
        # needed local 3x3, seen in that rotation's frame, is then not diagonal (shear, a
        # mirror, or a negative or non-uniform scale up either chain).
        q_model = old_rot if y is None else y.rotation.inverse() * old_rot
        r_model = np.asarray(am.quat_to_matrix(q_model))
        in_frame = r_model.T @ needed[:3, :3]
        off_diagonal = float(np.abs(in_frame - np.diag(np.diag(in_frame))).max())
        assert off_diagonal > 1e-9 * max(1.0, float(np.abs(in_frame).max()))


@pytest.mark.parametrize("n_extra", [0, 40])  # small batch of a big tree, and the closure pass
def test_batch_setting_a_parent_moves_its_subtree(n_extra):
    s = Scene()
    a = s.create("A")
    b = s.create("B", parent=a, local_position=(1, 0, 0))
    c = s.create("C", parent=b, local_position=(0, 1, 0))
    for k in range(n_extra):
        s.create(f"x{k}")
    assert close(c.transform.position, (1, 1, 0))
    s.set_local_trs_batch([a.transform.index], [[0, 0, 5]], [[0, 0, 0, 1]], [[2, 2, 2]])
    assert close(s.world_matrices()[c.transform.index][:3, 3], (2, 2, 5))
    assert close(c.transform.position, (2, 2, 5))
