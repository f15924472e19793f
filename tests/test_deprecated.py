"""The old public names (armillary/_deprecated.py's table) still work, warn, and behave as before.

Each old name emits a ``DeprecationWarning`` naming its replacement, attributed to the caller,
and gives exactly the old result: the conversions that took angles keep their old default,
degrees. And the package itself never uses an old name: importing every module, running the
tour and the ``armillary convert`` command raise no ``DeprecationWarning`` from armillary.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import warnings

import numpy as np
import pytest

import armillary as am
from armillary import _deprecated, batch, cli_convert, conversions, scene, scipy_transform
from armillary.interop import bvh2gltf

Q = am.Quaternion.euler(30, 60, 45)
M = conversions.quat_to_matrix(Q)

# (old function name, arguments, the same call with degrees=True) for every function whose
# degrees default changed.
DEGREE_CALLS = {
    "euler_to_quat": ((45, 30, 60), "zxy"),
    "quat_to_euler": (Q, "YXZ"),
    "euler_to_matrix": ((10, 20, 30), "XYZ"),
    "matrix_to_euler": (M, "ZXZ"),
    "axis_angle_to_matrix": ((1, 2, 3), 60),
    "rotate_axis_angle": ((1, 0, 0), (1, 1, 1), 120),
    "axis_angle_to_quat": ((0, 1, 0), 90),
    "quat_to_axis_angle": (Q,),
    "matrix_to_axis_angle": (M,),
    "mirror_euler": ((10, 20, 30), "XYZ"),
}


def _same(a, b) -> bool:
    if isinstance(a, tuple):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    return bool(np.array_equal(np.asarray(a, dtype=float), np.asarray(b, dtype=float)))


def test_the_table_covers_every_changed_default():
    assert set(DEGREE_CALLS) == set(_deprecated.DEGREES_DEFAULT)
    for name in _deprecated.DEGREES_DEFAULT:
        assert inspect.signature(getattr(conversions, name)).parameters["degrees"].default is False


@pytest.mark.parametrize("name", sorted(DEGREE_CALLS))
@pytest.mark.parametrize("where", ["armillary", "armillary.rotations"])
def test_old_conversion_names_warn_and_default_to_degrees(name, where):
    module = importlib.import_module(where)
    args = DEGREE_CALLS[name]
    with pytest.warns(DeprecationWarning, match=rf"{where}\.{name} is deprecated") as rec:
        old = getattr(module, name)
    assert rec[0].filename == __file__  # attributed to the caller
    assert "conversions" in str(rec[0].message) and "degrees=True" in str(rec[0].message)
    want = getattr(conversions, name)(*args, degrees=True)
    assert _same(old(*args), want)
    assert _same(old(*args, degrees=True), want)
    assert _same(old(*args, degrees=False), getattr(conversions, name)(*args))
    assert inspect.signature(old).parameters["degrees"].default is True


def test_old_euler_to_quat_is_unitys_euler_as_before():
    with pytest.warns(DeprecationWarning):
        assert am.euler_to_quat((45, 30, 60), "zxy") == am.Quaternion.euler(30, 60, 45)
    with pytest.warns(DeprecationWarning):
        axis, angle = am.rotations.quat_to_axis_angle(am.Quaternion.euler(0, 90, 0))
    assert angle == pytest.approx(90.0) and axis.approx_equal((0, 1, 0), 1e-12)
    # the new name: radians
    assert conversions.quat_to_axis_angle(am.Quaternion.euler(0, 90, 0))[1] == pytest.approx(
        np.pi / 2
    )


@pytest.mark.parametrize(
    "name", [n for n in conversions.__all__ if n not in _deprecated.DEGREES_DEFAULT]
)
def test_old_module_path_of_unchanged_conversions(name):
    with pytest.warns(DeprecationWarning, match=rf"armillary\.rotations\.{name} is deprecated"):
        old = getattr(am.rotations, name)
    assert old is getattr(conversions, name)
    assert getattr(am, name) is old  # the top-level name is the new function, no warning


@pytest.mark.parametrize(
    ("old_module", "names", "new_module"),
    [
        ("armillary.rotation", ["Rotation", "Slerp", "RotationSpline"], scipy_transform),
        ("armillary.scenes", ["lecture"], scene),
        ("armillary.convert", cli_convert.__all__, cli_convert),
    ],
)
def test_old_modules_reexport_with_a_warning(old_module, names, new_module):
    module = importlib.import_module(old_module)
    assert sorted(module.__all__) == sorted(names)
    for name in names:
        with pytest.warns(DeprecationWarning, match=rf"{old_module}\.{name} is deprecated"):
            assert getattr(module, name) is getattr(new_module, name)


@pytest.mark.parametrize(
    ("old", "new"),
    [("rotations", "conversions"), ("rotation", "scipy_transform"), ("scenes", "scene")],
)
def test_old_module_attributes_of_the_package(old, new):
    # The package attribute is served (and warns) while the old module is not imported yet;
    # once imported, its names still warn (above).
    import sys

    saved = sys.modules.pop(f"armillary.{old}", None)
    had = am.__dict__.pop(old, None)
    try:
        with pytest.warns(DeprecationWarning, match=rf"armillary\.{old} is deprecated.*{new}"):
            assert getattr(am, old).__name__ == f"armillary.{old}"
    finally:
        if saved is not None:
            sys.modules[f"armillary.{old}"] = saved
            am.__dict__[old] = had if had is not None else saved


def test_old_scene_lecture():
    with pytest.warns(DeprecationWarning, match="armillary.scene.lecture"):
        s = am.scenes.lecture()
    assert [o.name for o in s.root_game_objects()] == ["Plane", "Capsule", "Cube"]


def test_old_rotation_module_classes_are_scipys_dropin():
    with pytest.warns(DeprecationWarning):
        from armillary.rotation import Rotation
    assert Rotation is am.Rotation is scipy_transform.Rotation


@pytest.mark.parametrize(
    ("old", "new", "args"),
    [
        ("quat_from_euler", "euler_to_quat", ([[0.1, 0.2, 0.3]], "xyz")),
        ("quat_from_mrp", "mrp_to_quat", ([[0.1, -0.2, 0.3]],)),
    ],
)
def test_old_batch_names(old, new, args):
    with pytest.warns(DeprecationWarning, match=rf"armillary\.batch\.{old} is deprecated"):
        f = getattr(batch, old)
    assert f is getattr(batch, new)
    assert old not in batch.__all__ and new in batch.__all__
    assert np.array_equal(f(*args), getattr(batch, new)(*args))


def test_old_bvh2gltf_convert():
    with pytest.warns(DeprecationWarning, match="bvh2gltf.bvh_to_gltf"):
        assert bvh2gltf.convert is bvh2gltf.bvh_to_gltf


def test_old_profiles_quat_to_euler_in_keeps_degrees():
    from armillary import profiles

    q = profiles.euler_to_quat([10.0, 20.0, 30.0], "unreal", degrees=True)
    with pytest.warns(DeprecationWarning, match=r"profiles\.quat_to_euler_in is deprecated"):
        old = profiles.quat_to_euler_in
    assert "quat_to_euler_in" not in profiles.__all__
    np.testing.assert_allclose(old(q, "unreal"), [10.0, 20.0, 30.0])
    np.testing.assert_allclose(old(q, "unreal", degrees=False), np.radians([10, 20, 30]))


@pytest.mark.parametrize("name", ["euler_to_quat", "convert_euler"])
def test_profiles_euler_without_degrees_reads_degrees_and_warns(name):
    from armillary import profiles

    args = ("unity",) if name == "euler_to_quat" else ("unity", "unreal")
    with pytest.warns(DeprecationWarning, match=rf"profiles\.{name} without degrees="):
        old = getattr(profiles, name)([0.0, 90.0, 0.0], *args)
    new = getattr(profiles, name)([0.0, 90.0, 0.0], *args, degrees=True)
    assert np.array_equal(old, new)


def test_old_viewer_frames_names():
    frames = pytest.importorskip("armillary.viewer.frames")
    with pytest.warns(DeprecationWarning, match=r"frames\.point_to_unity"):
        assert frames.point_from_viewer is frames.point_to_unity
    with pytest.warns(DeprecationWarning, match=r"frames\.wxyz_to_unity"):
        assert frames.quat_from_viewer is frames.wxyz_to_unity
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        frames.nope  # noqa: B018


def test_unknown_names_are_attribute_errors():
    for module in (am, am.rotations, batch, bvh2gltf):
        with pytest.raises(AttributeError, match="no attribute 'nope'"):
            module.nope  # noqa: B018


def _package_modules() -> list[str]:
    names = ["armillary"]
    for info in pkgutil.walk_packages(am.__path__, "armillary."):
        names.append(info.name)
    return names


def test_the_package_uses_no_deprecated_name():
    """Every module imports, the tour renders and ``armillary convert`` runs without a
    DeprecationWarning from armillary's own code (pyproject's filterwarnings makes any such
    warning an error in every test; this test runs the code paths that no other test does).
    """
    from armillary import tour
    from armillary.cli import main

    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)
        warnings.filterwarnings("ignore", category=DeprecationWarning, module=r"(?!armillary)")
        for name in _package_modules():
            try:
                importlib.import_module(name)
            except ImportError as e:  # an optional extra (viser, matplotlib) is missing
                assert "armillary" not in str(e.name or ""), e
        assert tour.render()
        assert main(["convert", "euler", "30", "60", "45"]) == 0
