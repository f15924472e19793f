"""Unity's spellings on the value types: an ``AttributeError`` that names armillary's.

Unity writes ``Quaternion.Euler``, ``Matrix4x4.TRS``, ``q.eulerAngles``, ``v.sqrMagnitude``;
armillary spells the same names in snake_case (``euler``, ``trs``, ``euler_angles``,
``sqr_magnitude``). :func:`install` gives each value class, for every public name, Unity's
spelling of it (PascalCase for methods, camelCase for properties and constants) as an
attribute that raises::

    AttributeError: 'Quaternion' has no attribute 'Euler'; armillary uses snake_case:
    Quaternion.euler

on the class and on instances alike. A spelling is added only when :func:`snake_case`
maps it back to the name, so every suggestion names an attribute that exists.

Why attributes and not ``__getattr__``: the classes are built by PyO3, whose types cannot
take a metaclass, so a failed lookup on the class has no hook; and a ``__getattr__`` on
instances replaces the type's ``tp_getattro``, which stops CPython from specialising every
attribute read and method call on the type (``v.x``, ``a.dot(b)``; on CPython 3.11, for a
Python class, a method call went from 21 to 49 ns, a slot read from 7 to 22). Attributes
cost nothing on the other names. They are hidden from ``dir()`` of an instance (tab
completion); ``dir()`` of the class lists them, and ``help()`` shows each with the name to
use.
"""

from __future__ import annotations

import re
from typing import Any

__all__ = ["install", "snake_case", "unity_spellings"]

# Unity's acronyms, written in capitals inside PascalCase names: TRS, SetTRS, Inverse3DAffine.
_ACRONYMS = {"trs": "TRS", "3d": "3D"}
_BEFORE_WORD = re.compile(r"([A-Z]+)([A-Z][a-z])")  # "TRSMatrix" -> "TRS_Matrix"
_LOWER_UPPER = re.compile(r"([a-z])([A-Z])")  # "eulerAngles" -> "euler_Angles"


def snake_case(name: str) -> str:
    """The snake_case spelling of a PascalCase or camelCase name.

    Parameters
    ----------
    name : str
        For example ``"Euler"``, ``"SetTRS"``, ``"eulerAngles"``, ``"MultiplyPoint3x4"``.

    Returns
    -------
    str
        ``"euler"``, ``"set_trs"``, ``"euler_angles"``, ``"multiply_point3x4"``; a name that
        is already snake_case comes back lower-cased.
    """
    return _LOWER_UPPER.sub(r"\1_\2", _BEFORE_WORD.sub(r"\1_\2", name)).lower()


def _capitalized(part: str) -> str:
    for tail, upper in _ACRONYMS.items():
        if part.endswith(tail):
            part = part[: -len(tail)] + upper
    return part[:1].upper() + part[1:]


def unity_spellings(name: str, method: bool) -> list[str]:
    """Unity's spelling of a snake_case attribute name, when it differs.

    Unity spells methods in PascalCase (``Vector3.Dot``, ``Matrix4x4.SetTRS``) and
    properties and constants in camelCase (``v.sqrMagnitude``, ``Vector3.kEpsilon``).

    Parameters
    ----------
    name : str
        A public attribute of a value class: ``"sqr_magnitude"``, ``"trs"``, ``"K_EPSILON"``.
    method : bool
        Whether the attribute is a method (or a static method).

    Returns
    -------
    list of str
        The spelling, if it is not ``name`` and :func:`snake_case` maps it back to ``name``
        (a constant: to its lower case): ``trs`` (a method) gives ``["TRS"]``,
        ``sqr_magnitude`` (a property) ``["sqrMagnitude"]``, ``x`` none.
    """
    parts = name.lower().split("_")
    pascal = "".join(_capitalized(p) for p in parts)
    spelling = pascal if method else parts[0] + pascal[len(_capitalized(parts[0])) :]
    if spelling != name and snake_case(spelling) == name.lower():
        return [spelling]
    return []


class _SnakeCaseHint:
    # A class attribute under a Unity spelling whose every read raises AttributeError. Its
    # __doc__ is what help(cls) shows under the spelling (pydoc documents an attribute whose
    # read fails by the attribute object's own __doc__).

    __slots__ = ("owner", "spelling", "name")

    def __init__(self, owner: str, spelling: str, name: str) -> None:
        self.owner, self.spelling, self.name = owner, spelling, name

    @property
    def __doc__(self) -> str:  # type: ignore[override]
        return f"Unity's spelling, not an attribute: armillary's is {self.owner}.{self.name}."

    def __repr__(self) -> str:
        return f"<Unity's spelling of {self.owner}.{self.name}>"

    def __get__(self, obj: object, objtype: type | None = None) -> Any:
        what = f"'{self.owner}' object" if obj is not None else f"'{self.owner}'"
        raise AttributeError(
            f"{what} has no attribute '{self.spelling}'; "
            f"armillary uses snake_case: {self.owner}.{self.name}"
        )


def _dir_without_hints(self: object) -> list[str]:
    """``dir(value)`` without the Unity spellings (they are not attributes one can use)."""
    cls = type(self)
    return [n for n in object.__dir__(self) if not isinstance(cls.__dict__.get(n), _SnakeCaseHint)]


def install(cls: type) -> None:
    """Give ``cls`` the Unity spelling of each of its public names (see the module doc).

    Parameters
    ----------
    cls : type
        A value class (``Vector3``, ``Vector4``, ``Quaternion``, ``Matrix4x4``).
    """
    names = [n for n in vars(cls) if not n.startswith("_")]
    for name in names:
        for spelling in unity_spellings(name, method=callable(getattr(cls, name))):
            if spelling not in vars(cls):
                setattr(cls, spelling, _SnakeCaseHint(cls.__name__, spelling, name))
    setattr(cls, "__dir__", _dir_without_hints)  # noqa: B010  (a method of every instance)
