"""Deprecated: the former name of :mod:`armillary.cli_convert`, the ``armillary convert`` backend.

Named so beside :func:`armillary.interop.bvh2gltf.bvh_to_gltf`, which converts files.
Every name still works from here and warns (``DeprecationWarning``).
"""

# ruff: noqa: F822  (the names of __all__ are served by __getattr__)
from __future__ import annotations

from armillary import _deprecated

__all__ = [
    "KINDS",
    "OUTPUTS",
    "SEQUENCES",
    "ConvertError",
    "check_sequence",
    "convert_rows",
    "fmt",
    "fmt_matrix",
    "fmt_vec",
    "parse_numbers",
    "read_rows",
    "representations",
    "row_columns",
    "text_report",
    "to_quat",
    "write_rows",
]


def _entry(name: str):
    return f"armillary.cli_convert.{name}", lambda: getattr(
        _deprecated.module("armillary.cli_convert"), name
    )


__getattr__ = _deprecated.module_getattr(__name__, {n: _entry(n) for n in __all__})
