"""Deprecated: the former name of :mod:`armillary.cli_convert`, the ``armillary convert`` backend.

Named so beside :func:`armillary.interop.bvh2gltf.bvh_to_gltf`, which converts files.
Every name still works from here and warns (``DeprecationWarning``).
"""

from __future__ import annotations

from armillary import _deprecated

__all__, __getattr__ = _deprecated.moved_module(__name__, "armillary.cli_convert")
