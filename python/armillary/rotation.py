"""Deprecated: the former name of :mod:`armillary.scipy_transform`.

``Rotation``, ``Slerp`` and ``RotationSpline`` still work from here and warn
(``DeprecationWarning``); ``armillary.Rotation`` and ``armillary.scipy_transform.Rotation``
are the same classes, without a warning.
"""

from __future__ import annotations

from armillary import _deprecated

__all__, __getattr__ = _deprecated.moved_module(__name__, "armillary.scipy_transform")
