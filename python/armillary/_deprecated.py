"""The old public names, each kept working as a deprecated alias of its new name.

docs/conventions.md, "Names", states the rule the new names follow. Every old name emits a
``DeprecationWarning`` when it is looked up (module ``__getattr__``), attributed to the code
that looks it up, and then behaves exactly as before. The table:

=============================================  =================================================
old name                                       new name
=============================================  =================================================
``armillary.rotations`` (module)               ``armillary.conversions``
``armillary.rotation`` (module)                ``armillary.scipy_transform``
``armillary.scenes`` (module)                  ``armillary.scene``
``armillary.scenes.lecture``                   ``armillary.scene.lecture``
``armillary.convert`` (module)                 ``armillary.cli_convert``
``armillary.interop.bvh2gltf.convert``         ``armillary.interop.bvh2gltf.bvh_to_gltf``
``armillary.batch.quat_from_euler``            ``armillary.batch.euler_to_quat``
``armillary.batch.quat_from_mrp``              ``armillary.batch.mrp_to_quat``
``armillary.profiles.quat_to_euler_in``        ``armillary.profiles.quat_to_euler`` (radians
                                               unless ``degrees=True``; the old name keeps
                                               degrees)
``armillary.viewer.frames.point_from_viewer``  ``armillary.viewer.frames.point_to_unity``
``armillary.viewer.frames.quat_from_viewer``   ``armillary.viewer.frames.wxyz_to_unity``
``armillary.X`` and ``armillary.rotations.X``  ``armillary.conversions.X`` with ``degrees=True``
for X in :data:`DEGREES_DEFAULT`               (the old names default to degrees, the new
                                               ones to radians)
=============================================  =================================================

The other conversion functions (``quat_to_matrix``, ``rotvec_to_quat``, ``mirror_quat`` …)
kept their names and units: ``armillary.quat_to_matrix`` is ``conversions.quat_to_matrix``,
not deprecated; only its old module path ``armillary.rotations.quat_to_matrix`` is.
"""

from __future__ import annotations

import functools
import importlib
import inspect
import warnings
from collections.abc import Callable
from typing import Any

__all__ = [
    "DEGREES_DEFAULT",
    "degrees_default",
    "module",
    "module_getattr",
    "moved_module",
    "warn",
]

DEGREES_DEFAULT = (
    "axis_angle_to_matrix",
    "axis_angle_to_quat",
    "euler_to_matrix",
    "euler_to_quat",
    "matrix_to_axis_angle",
    "matrix_to_euler",
    "mirror_euler",
    "quat_to_axis_angle",
    "quat_to_euler",
    "rotate_axis_angle",
)
"""The conversions whose ``degrees`` default changed from True (old names) to False."""


def warn(old: str, new: str, stacklevel: int = 3) -> None:
    """Emit the ``DeprecationWarning`` of ``old``, naming ``new``.

    Parameters
    ----------
    old, new : str
        The old and the new name, as the user writes them.
    stacklevel : int, default 3
        As for :func:`warnings.warn`; 3 attributes the warning to the caller of the function
        that calls this one.
    """
    warnings.warn(f"{old} is deprecated; use {new}", DeprecationWarning, stacklevel=stacklevel)


@functools.cache
def degrees_default(name: str) -> Callable[..., Any]:
    """The old form of ``armillary.conversions.<name>``: the same function, degrees by default.

    Parameters
    ----------
    name : str
        One of :data:`DEGREES_DEFAULT`.

    Returns
    -------
    callable
        A function with the old signature (``degrees=True``) that calls the new one.
    """
    from armillary import conversions

    new = getattr(conversions, name)
    sig = inspect.signature(new)
    old_sig = sig.replace(
        parameters=[
            p.replace(default=True) if p.name == "degrees" else p for p in sig.parameters.values()
        ]
    )

    def old(*args: Any, **kwargs: Any) -> Any:
        bound = old_sig.bind(*args, **kwargs)
        bound.apply_defaults()
        return new(**bound.arguments)

    old.__name__ = old.__qualname__ = name
    old.__module__ = "armillary.rotations"
    old.__doc__ = (
        f"Deprecated: ``armillary.conversions.{name}(..., degrees=True)``.\n\n"
        f"The old name, whose ``degrees`` defaults to True. The new function's defaults to "
        f'False (docs/conventions.md, "Names").\n'
    )
    old.__signature__ = old_sig  # type: ignore[attr-defined]
    return old


def module_getattr(
    module: str, names: dict[str, tuple[str, Callable[[], Any]]]
) -> Callable[[str], Any]:
    """A module ``__getattr__`` that serves the deprecated ``names`` of ``module``.

    Parameters
    ----------
    module : str
        The module's name (``__name__``), for the messages.
    names : dict
        Old attribute name -> (the new name as the user should write it, a function
        returning the object, called on each look-up so that imports stay lazy).

    Returns
    -------
    callable
        The ``__getattr__(name)`` to assign in the module: warns and returns the object, or
        raises ``AttributeError`` for a name it does not know.
    """

    def __getattr__(name: str) -> Any:
        try:
            new, get = names[name]
        except KeyError:
            raise AttributeError(f"module {module!r} has no attribute {name!r}") from None
        warn(f"{module}.{name}", new)
        return get()

    return __getattr__


def module(name: str) -> Any:
    """``importlib.import_module(name)``, for the look-up functions of :func:`module_getattr`."""
    return importlib.import_module(name)


def moved_module(
    old: str, new: str, *, old_degrees_default: bool = False
) -> tuple[list[str], Callable[[str], Any]]:
    """The ``__all__`` and ``__getattr__`` of the module ``old``, renamed to ``new``.

    Every public name of ``new`` (its ``__all__``) is served from ``old`` with a warning.

    Parameters
    ----------
    old, new : str
        The old module's name (``__name__``) and the new one's.
    old_degrees_default : bool, default False
        Serve the names of :data:`DEGREES_DEFAULT` in their old form
        (:func:`degrees_default`), as ``armillary.rotations`` does.

    Returns
    -------
    tuple
        ``(__all__, __getattr__)`` to assign in the old module.
    """
    names = list(module(new).__all__)

    def entry(name: str) -> tuple[str, Callable[[], Any]]:
        if old_degrees_default and name in DEGREES_DEFAULT:
            return f"{new}.{name}(..., degrees=True)", lambda: degrees_default(name)
        return f"{new}.{name}", lambda: getattr(module(new), name)

    return names, module_getattr(old, {n: entry(n) for n in names})
