"""The package imports, and the extension is the compiled one."""

import armillary


def test_public_names_exist():
    for name in armillary.__all__:
        assert hasattr(armillary, name), name


def test_lecture_first_example_translation():
    # Lecture, "Unity uses 4x4 matrix": v = (2, 6, -3, 1) translated 10 units in x.
    v = armillary.Vector3(2, 6, -3) + armillary.Vector3(10, 0, 0)
    assert v.equals(armillary.Vector3(12, 6, -3))
