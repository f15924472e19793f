"""armillary._snake_case: Unity's spellings on the value types name armillary's.

The mapping functions with known answers, and every installed spelling on each value
type checked through ``conftest.check_unity_spellings``.
"""

from __future__ import annotations

import pytest

import armillary as am
from armillary._snake_case import snake_case, unity_spellings
from conftest import check_unity_spellings


@pytest.mark.parametrize(
    ("unity", "ours"),
    [
        ("Euler", "euler"),
        ("SetTRS", "set_trs"),
        ("TRS", "trs"),
        ("eulerAngles", "euler_angles"),
        ("MultiplyPoint3x4", "multiply_point3x4"),
        ("sqrMagnitude", "sqr_magnitude"),
        ("already_snake", "already_snake"),
    ],
)
def test_snake_case_known_answers(unity, ours):
    assert snake_case(unity) == ours


def test_unity_spellings_known_answers():
    assert unity_spellings("trs", method=True) == ["TRS"]
    assert unity_spellings("set_trs", method=True) == ["SetTRS"]
    assert unity_spellings("sqr_magnitude", method=False) == ["sqrMagnitude"]
    assert unity_spellings("euler", method=True) == ["Euler"]
    assert unity_spellings("x", method=False) == []


@pytest.mark.parametrize(
    ("cls", "sample"),
    [
        (am.Vector3, am.Vector3(1, 2, 3)),
        (am.Vector4, am.Vector4(1, 2, 3, 4)),
        (am.Quaternion, am.Quaternion.euler(10, 20, 30)),
        (am.Matrix4x4, am.Matrix4x4.identity),
    ],
)
def test_every_value_type_names_our_spelling(cls, sample):
    assert check_unity_spellings(cls, sample) > 3


def test_the_lecture_s_calls_get_a_hint():
    for owner, unity, ours in (
        (am.Quaternion, "Euler", "euler"),
        (am.Matrix4x4, "TRS", "trs"),
        (am.Quaternion.identity, "eulerAngles", "euler_angles"),
    ):
        with pytest.raises(AttributeError, match=rf"armillary uses snake_case: \w+\.{ours}$"):
            getattr(owner, unity)
