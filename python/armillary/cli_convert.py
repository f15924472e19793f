"""Parse and format rotation representations (the ``armillary convert`` command).

No math lives here: every conversion is one of the core's (:mod:`armillary.conversions`,
:class:`armillary.Quaternion`); this module reads numbers, checks their count, picks the
core function, and formats the results. Conventions (``(x, y, z, w)`` quaternions, rows of
matrices, Euler sequence strings, degrees) are in docs/conventions.md.

Representations (``kind``) and the numbers each takes:

==============  =======  =======================================================
kind            numbers  meaning
==============  =======  =======================================================
``euler``       3        angles in the order of the sequence's letters
                         (``unity``: Unity's ``Quaternion.Euler(x, y, z)``)
``quat``        4        ``x y z w`` (``order="xyzw"``) or ``w x y z``; normalised
``axis-angle``  4        ``ax ay az angle`` (the axis need not be unit)
``rotvec``      3        rotation vector, radians (its length is the angle)
``matrix``      9 or 16  a 3x3 rotation, or a 4x4 affine matrix, by rows: a 4x4 with
                         translation, scale or shear is decomposed (``T·R·S·H``,
                         :meth:`armillary.Matrix4x4.decompose`); projective refused.
                         Rows of 16 in a file are decomposed likewise: position, scale
                         and shear columns (:data:`TRS_COLUMNS`) come first
==============  =======  =======================================================

Every representation goes to the quaternion first (the hub) and from there to all the
others. Errors are :class:`ConvertError` (a ``ValueError``) with a one-line message.
"""

from __future__ import annotations

import json
import re
import sys
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from armillary import batch, conversions
from armillary._core import Matrix4x4, Quaternion

__all__ = [
    "KINDS",
    "OUTPUTS",
    "SEQUENCES",
    "ConvertError",
    "TRS_COLUMNS",
    "check_sequence",
    "columns",
    "convert_rows",
    "decompose_matrices",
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

KINDS = ("euler", "quat", "axis-angle", "rotvec", "matrix")
"""The input representations."""

OUTPUTS = ("quat", "euler", "axis-angle", "rotvec", "matrix", "matrix4")
"""The output representations (``matrix4`` is the 4x4 homogeneous form of ``matrix``)."""

_TB = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")
_PROPER = ("XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ")
SEQUENCES = ("unity", *_TB, *_PROPER, *(s.lower() for s in _TB + _PROPER))
"""``"unity"`` (Unity's ``Quaternion.Euler(x, y, z)``, degrees) and the 24 scipy strings."""

_COUNTS = {"euler": (3,), "quat": (4,), "axis-angle": (4,), "rotvec": (3,), "matrix": (9, 16)}


class ConvertError(ValueError):
    """Bad input to the converter; the message is one line naming the problem.

    Examples
    --------
    >>> from armillary.cli_convert import ConvertError, to_quat
    >>> try:
    ...     to_quat("euler", [30.0, 60.0])
    ... except ConvertError as e:
    ...     print(e)
    euler needs 3 numbers, got 2
    """


#: The file types ``--output`` writes (``.txt`` is CSV text).
OUTPUT_SUFFIXES = (".csv", ".txt", ".json", ".npy", ".parquet")


def check_output(dest: str | Path | None) -> None:
    """Refuse an ``--output`` whose extension is not one of :data:`OUTPUT_SUFFIXES`."""
    if dest is None:
        return
    suffix = Path(dest).suffix.lower()
    if suffix not in OUTPUT_SUFFIXES:
        raise ConvertError(
            f"--output {dest}: cannot write {suffix or 'a file without extension'!r} files; "
            f"use one of {', '.join(OUTPUT_SUFFIXES)}"
        )


def clean_zeros(x: Any) -> Any:
    """``x`` (numbers, lists, dicts, arrays) with every ``-0.0`` made ``0.0``."""
    if isinstance(x, float):
        return x + 0.0  # IEEE 754: -0.0 + 0.0 = +0.0, every other value unchanged
    if isinstance(x, dict):
        return {k: clean_zeros(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return type(x)(clean_zeros(v) for v in x)
    if isinstance(x, np.ndarray) and np.issubdtype(x.dtype, np.floating):
        return x + 0.0
    return x


def quat_input_norm(values: Sequence[float]) -> float:
    """The norm of a quaternion as given (before :func:`to_quat` normalises it)."""
    return float(np.linalg.norm(np.asarray(values, dtype=float)))


def _matrix(vals: Sequence[float]) -> npt.NDArray[np.float64]:
    a = np.asarray(vals, dtype=float)
    return a.reshape(3, 3) if len(a) == 9 else a.reshape(4, 4)


def decompose_matrices(rows: npt.ArrayLike) -> dict[str, npt.NDArray[np.float64]]:
    """The decompositions ``M = T·R·S·H`` of 4x4 affine matrices (the core's
    :meth:`armillary.Matrix4x4.decompose`, all rows at once by
    :func:`armillary.batch.decompose_affine`; row by row only to name a bad row): the one
    function behind a
    pasted 4x4 matrix (``matrix_parts``) and the 16-column rows of ``--file``
    (:func:`convert_rows`).

    Parameters
    ----------
    rows : array_like, shape (n, 16) or (n, 4, 4)
        The matrices by rows.

    Returns
    -------
    dict of ndarray
        ``position`` (n, 3), ``rotation`` (n, 4) unit quaternions (x, y, z, w), ``scale``
        (n, 3) (a negative determinant gives a negative ``scale[:, 2]``) and ``shear``
        (n, 3), ``(xy, xz, yz)``.

    Raises
    ------
    ConvertError
        A projective matrix (last row not 0 0 0 1) or a singular one; the error's
        ``index`` attribute is the 0-based row.

    Examples
    --------
    >>> import armillary as am
    >>> from armillary.cli_convert import decompose_matrices
    >>> m = am.Matrix4x4.trs((5, 1, -2), am.Quaternion.identity, (2, 3, 4))
    >>> d = decompose_matrices([np.asarray(m).ravel()])
    >>> d["position"], d["scale"]
    (array([[ 5.,  1., -2.]]), array([[2., 3., 4.]]))
    """
    m4 = np.asarray(rows, dtype=float).reshape(-1, 4, 4)
    projective = ~np.all(m4[:, 3] == [0.0, 0.0, 0.0, 1.0], axis=1)
    if not projective.any() and first_nonfinite_row(m4.reshape(len(m4), 16)) is None:
        try:
            parts = batch.decompose_affine(m4)  # all rows at once, in the core
        except ValueError:
            pass  # a singular matrix: the row by row loop below names it
        else:
            return {
                "position": np.asarray(parts.translation, dtype=np.float64),
                "rotation": np.asarray(parts.rotation, dtype=np.float64),
                "scale": np.asarray(parts.scale, dtype=np.float64),
                "shear": np.asarray(parts.shear, dtype=np.float64),
            }
    n = len(m4)
    out = {k: np.empty((n, c)) for k, c in (("position", 3), ("rotation", 4), ("scale", 3))}
    out["shear"] = np.empty((n, 3))
    for i, m in enumerate(m4):
        if not np.array_equal(m[3], [0.0, 0.0, 0.0, 1.0]):
            raise _RowError(
                i,
                f"matrix: a projective matrix (last row {fmt_vec(m[3], 4)}, not 0 0 0 1) has "
                "no position/rotation/scale decomposition",
            )
        try:
            d = Matrix4x4.from_rows(m).decompose()
        except ValueError as e:
            raise _RowError(i, f"matrix: {str(e).removeprefix('matrix: ')}") from None
        out["position"][i] = tuple(d.translation)
        out["rotation"][i] = tuple(d.rotation.normalized)
        out["scale"][i] = tuple(d.scale)
        out["shear"][i] = tuple(d.shear)
    return out


def matrix_parts(values: Sequence[float]) -> dict[str, Any] | None:
    """The decomposition ``M = T·R·S·H`` of a 4x4 affine matrix that is not a pure
    rotation (:func:`decompose_matrices`), or None for a rotation.

    Parameters
    ----------
    values : sequence of 9 or 16 float
        The matrix by rows.

    Returns
    -------
    dict or None
        ``{"position": [3], "rotation": Quaternion, "scale": [3], "shear": [3]}`` (shear
        ``(xy, xz, yz)``, a negative determinant gives a negative ``scale[2]``); None for a
        3x3 and for a 4x4 with no translation whose 3x3 block is a rotation.

    Raises
    ------
    ConvertError
        A projective matrix (last row not 0 0 0 1) or a singular one.
    """
    vals = [float(v) for v in values]
    if len(vals) != 16:
        return None
    m = _matrix(vals)
    if np.array_equal(m[3], [0.0, 0.0, 0.0, 1.0]) and not np.any(m[:3, 3] != 0):
        try:
            conversions.matrix_to_quat(m[:3, :3])
            return None
        except ValueError:
            pass
    try:
        d = decompose_matrices(m[None])
    except _RowError as e:
        raise ConvertError(str(e)) from None
    return {
        "position": [float(c) for c in d["position"][0]],
        "rotation": Quaternion(*d["rotation"][0]),
        "scale": [float(c) for c in d["scale"][0]],
        "shear": [float(c) for c in d["shear"][0]],
    }


# ------------------------------------------------------------------ formatting


def fmt(x: float, digits: int = 6) -> str:
    """A number with ``digits`` decimals, without ``-0``.

    Examples
    --------
    >>> from armillary.cli_convert import fmt
    >>> fmt(3.14159, 2), fmt(-1e-9), fmt(-0.5, 1)
    ('3.14', '0.000000', '-0.5')
    """
    s = f"{float(x):.{digits}f}"
    return s[1:] if s.startswith("-") and float(s) == 0 else s


def fmt_vec(v: Iterable[float], digits: int = 6) -> str:
    """``(a, b, c)`` with :func:`fmt` components.

    Examples
    --------
    >>> from armillary.cli_convert import fmt_vec
    >>> fmt_vec([1, -0.0, 0.25], 2)
    '(1.00, 0.00, 0.25)'
    """
    return "(" + ", ".join(fmt(c, digits) for c in v) + ")"


def _short(x: float, digits: int) -> str:
    """``x`` rounded to ``digits`` decimals, trailing zeros dropped, never ``-0``."""
    s = fmt(x, digits)
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def fmt_matrix(m: npt.ArrayLike, digits: int = 6) -> str:
    """Rows of a matrix, one per line, columns aligned.

    Examples
    --------
    >>> from armillary.cli_convert import fmt_matrix
    >>> print(fmt_matrix([[1, 0], [0, -12.5]], 1))
    [  1.0    0.0]
    [  0.0  -12.5]
    """
    a = np.asarray(m, dtype=float)
    cells = [[fmt(c, digits) for c in row] for row in a]
    w = max(len(c) for row in cells for c in row)
    return "\n".join("[" + "  ".join(c.rjust(w) for c in row) + "]" for row in cells)


# -------------------------------------------------------------------- parsing


def parse_numbers(tokens: Sequence[str], what: str = "input") -> list[float]:
    """Floats from text tokens (commas and spaces separate numbers too).

    Raises
    ------
    ConvertError
        A token is not a number, or is NaN / infinite.

    Examples
    --------
    >>> from armillary.cli_convert import parse_numbers
    >>> parse_numbers(["(1,2", "3)", "4;5"])
    [1.0, 2.0, 3.0, 4.0, 5.0]
    >>> parse_numbers(["1", "x"], what="euler")
    Traceback (most recent call last):
    armillary.cli_convert.ConvertError: euler: 'x' is not a number
    """
    out: list[float] = []
    for tok in tokens:
        for part in (p for p in re.split(r"[,;\s]+", tok.strip().strip("()[]")) if p):
            try:
                x = float(part)
            except ValueError:
                raise ConvertError(f"{what}: {part!r} is not a number") from None
            if not np.isfinite(x):
                raise ConvertError(f"{what}: {part!r} is not a finite number")
            out.append(x)
    return out


def check_sequence(seq: str) -> str:
    """``seq`` itself when it is one of :data:`SEQUENCES`.

    Raises
    ------
    ConvertError
        Another string, saying what the sequences are.

    Examples
    --------
    >>> from armillary.cli_convert import check_sequence
    >>> check_sequence("ZYX"), check_sequence("unity")
    ('ZYX', 'unity')
    >>> check_sequence("XXY")
    Traceback (most recent call last):
    armillary.cli_convert.ConvertError: unknown Euler sequence 'XXY': use 'unity' or ...
    """
    if seq not in SEQUENCES:
        raise ConvertError(
            f"unknown Euler sequence {seq!r}: use 'unity' or three letters of xyz "
            "(UPPERCASE intrinsic, lowercase extrinsic, adjacent letters different), e.g. ZYX"
        )
    return seq


def _check_kind(kind: str) -> str:
    if kind not in KINDS:
        raise ConvertError(f"unknown representation {kind!r}: use one of {', '.join(KINDS)}")
    return kind


def row_columns(kind: str) -> tuple[int, ...]:
    """The allowed counts of numbers for ``kind``.

    Examples
    --------
    >>> from armillary.cli_convert import row_columns
    >>> row_columns("euler"), row_columns("matrix")
    ((3,), (9, 16))
    """
    return _COUNTS[_check_kind(kind)]


def to_quat(
    kind: str,
    values: Sequence[float],
    *,
    seq: str = "unity",
    order: str = "xyzw",
    degrees: bool = True,
) -> Quaternion:
    """The unit quaternion of one representation.

    Parameters
    ----------
    kind : {"euler", "quat", "axis-angle", "rotvec", "matrix"}
    values : sequence of float
        The numbers (see the module table for their count and meaning).
    seq : str, default "unity"
        Euler sequence for ``kind="euler"`` (:data:`SEQUENCES`).
    order : {"xyzw", "wxyz"}, default "xyzw"
        Component order of ``kind="quat"``.
    degrees : bool, default True
        Unit of Euler and axis/angle angles (rotation vectors are always radians).

    Raises
    ------
    ConvertError
        Wrong count of numbers, unknown sequence, zero quaternion or axis, a matrix that is
        not a rotation.

    Examples
    --------
    >>> from armillary.cli_convert import to_quat
    >>> to_quat("quat", [2, 0, 0, 0], order="wxyz")   # normalised
    Quaternion(0.0, 0.0, 0.0, 1.0)
    >>> to_quat("euler", [0, 90, 0]) == to_quat("axis-angle", [0, 1, 0, 90])
    True
    """
    _check_kind(kind)
    vals = [float(v) for v in values]
    if len(vals) not in _COUNTS[kind]:
        want = " or ".join(str(n) for n in _COUNTS[kind])
        raise ConvertError(f"{kind} needs {want} numbers, got {len(vals)}")
    try:
        if kind == "euler":
            check_sequence(seq)
            if seq == "unity":
                if not degrees:
                    raise ConvertError(
                        "the 'unity' sequence is in degrees (Unity's API); for radians use "
                        "--seq zxy with the angles (z, x, y)"
                    )
                return Quaternion.euler(*vals)
            return conversions.euler_to_quat(vals, seq, degrees)
        if kind == "quat":
            if order not in ("xyzw", "wxyz"):
                raise ConvertError(f"quaternion order must be xyzw or wxyz, got {order!r}")
            x, y, z, w = vals if order == "xyzw" else (*vals[1:], vals[0])
            q = Quaternion(x, y, z, w)
            if q.norm() == 0:
                raise ConvertError("quat: the zero quaternion is not a rotation")
            return q.normalized
        if kind == "axis-angle":
            return conversions.axis_angle_to_quat(vals[:3], vals[3], degrees)
        if kind == "rotvec":
            return conversions.rotvec_to_quat(vals)
        parts = matrix_parts(vals)
        if parts is not None:  # a TRS(H) matrix: its rotation
            return parts["rotation"]
        m = _matrix(vals)
        return conversions.matrix_to_quat(m[:3, :3])
    except ConvertError:
        raise
    except ValueError as e:
        raise ConvertError(f"{kind}: {e}") from None


# ------------------------------------------------------------------ results


def _euler_of(q: Quaternion, seq: str, degrees: bool) -> tuple[list[float], Any]:
    if seq == "unity":
        return list(q.euler_angles), conversions.gimbal_lock(q, "YXZ")
    return list(conversions.quat_to_euler(q, seq, degrees)), conversions.gimbal_lock(q, seq)


def representations(
    q: Quaternion,
    *,
    seq: str = "unity",
    degrees: bool = True,
    outputs: Sequence[str] = OUTPUTS,
) -> dict[str, Any]:
    """Every representation of a rotation, as plain Python data (JSON-ready).

    Keys: ``quat`` (``{"xyzw": [...], "wxyz": [...]}``), ``euler`` (``sequence``,
    ``angles``, ``unit``, ``gimbal_lock``, ``margin_degrees``, ``note``), ``axis-angle``
    (``axis``, ``angle``, ``unit``), ``rotvec`` (radians), ``matrix`` (3 rows) and
    ``matrix4`` (4 rows); only those in ``outputs``.

    Examples
    --------
    >>> from armillary import Quaternion
    >>> from armillary.cli_convert import representations
    >>> rep = representations(Quaternion.euler(0, 90, 0), outputs=["euler", "axis-angle"])
    >>> list(rep), rep["euler"]["gimbal_lock"], rep["axis-angle"]["unit"]
    (['euler', 'axis-angle'], False, 'deg')
    >>> [round(a, 6) for a in rep["euler"]["angles"]]
    [0.0, 90.0, 0.0]
    """
    check_sequence(seq)
    unit = "deg" if degrees else "rad"
    if seq == "unity" and not degrees:
        raise ConvertError("the 'unity' sequence is in degrees (Unity's API)")
    out: dict[str, Any] = {}
    for name in outputs:
        if name == "quat":
            x, y, z, w = (float(c) for c in q)
            out["quat"] = {"xyzw": [x, y, z, w], "wxyz": [w, x, y, z]}
        elif name == "euler":
            angles, g = _euler_of(q, seq, degrees)
            out["euler"] = {
                "sequence": seq,
                "angles": [float(a) for a in angles],
                "unit": unit,
                "gimbal_lock": bool(g.locked),
                "margin_degrees": float(g.margin_degrees),
                "note": g.assumption,
            }
        elif name == "axis-angle":
            axis, angle = conversions.quat_to_axis_angle(q, degrees)
            out["axis-angle"] = {"axis": [float(c) for c in axis], "angle": angle, "unit": unit}
        elif name == "rotvec":
            out["rotvec"] = [float(c) for c in conversions.quat_to_rotvec(q)]
        elif name == "matrix":
            out["matrix"] = conversions.quat_to_matrix(q).tolist()
        elif name == "matrix4":
            out["matrix4"] = np.asarray(Matrix4x4.rotate(q), dtype=float).tolist()
        else:
            raise ConvertError(f"unknown output {name!r}: use one of {', '.join(OUTPUTS)}")
    return clean_zeros(out)  # type: ignore[no-any-return]


def text_report(rep: dict[str, Any], digits: int = 6) -> str:
    """Human-readable lines for :func:`representations` output (and the ``input`` and
    ``decomposition`` entries the command adds: a normalised quaternion's norm, a TRS
    matrix's position, scale and shear).

    Examples
    --------
    >>> from armillary import Quaternion
    >>> from armillary.cli_convert import representations, text_report
    >>> rep = representations(Quaternion.identity, outputs=["quat", "rotvec"])
    >>> print(text_report(rep, digits=2))
    quaternion (x, y, z, w): (0.00, 0.00, 0.00, 1.00)
    quaternion (w, x, y, z): (1.00, 0.00, 0.00, 0.00)
    rotation vector [rad]: (0.00, 0.00, 0.00)
    """
    lines: list[str] = []
    note = rep.get("input", {}).get("note")
    if note:
        lines.append(f"note: {note}")
    dec = rep.get("decomposition")
    if dec:
        lines.append(f"position: {fmt_vec(dec['position'], digits)}")
        lines.append(f"scale: {fmt_vec(dec['scale'], digits)}")
        sh = dec["shear"]
        if np.abs(sh).max() >= 0.5 * 10.0**-digits:  # shown unless it rounds to zero
            lines.append(f"shear (xy, xz, yz): {fmt_vec(sh, digits)}")
        else:
            lines.append("shear: none")
        lines.append("rotation:")
    if "quat" in rep:
        lines.append(f"quaternion (x, y, z, w): {fmt_vec(rep['quat']['xyzw'], digits)}")
        lines.append(f"quaternion (w, x, y, z): {fmt_vec(rep['quat']['wxyz'], digits)}")
    if "euler" in rep:
        e = rep["euler"]
        name = "Unity Euler (x, y, z)" if e["sequence"] == "unity" else f"Euler {e['sequence']}"
        lines.append(f"{name} [{e['unit']}]: {fmt_vec(e['angles'], digits)}")
        if e["gimbal_lock"]:
            lines.append(f"  gimbal lock (margin {fmt(e['margin_degrees'], 4)} deg): {e['note']}")
    if "axis-angle" in rep:
        a = rep["axis-angle"]
        lines.append(
            f"axis/angle [{a['unit']}]: axis {fmt_vec(a['axis'], digits)}, "
            f"angle {fmt(a['angle'], digits)}"
        )
    if "rotvec" in rep:
        lines.append(f"rotation vector [rad]: {fmt_vec(rep['rotvec'], digits)}")
    for key, title in (("matrix", "rotation matrix (rows)"), ("matrix4", "4x4 matrix (rows)")):
        if key in rep:
            lines.append(f"{title}:")
            lines += ["  " + r for r in fmt_matrix(rep[key], digits).splitlines()]
    return "\n".join(lines)


# ------------------------------------------------------------------ files (batch)

# A column name; quoted or not (pyarrow's and R's writers quote the names, pandas' do not).
_HEADER = re.compile(r"^([\"']?)[A-Za-z_][A-Za-z0-9_ ]*\1$")


def read_rows(path: str | Path, kind: str) -> tuple[npt.NDArray[np.float64], list[int]]:
    r"""Rows of numbers from a CSV/text file (``,``, ``;`` or whitespace separated) or an
    ``.npy`` file, each with the count ``kind`` needs.

    CSV: blank lines and lines starting with ``#`` are skipped, and so is a first line of
    column names (such as the header :func:`write_rows` writes). NPY: shape ``(n, k)``,
    or ``(n, 3, 3)`` / ``(n, 4, 4)`` for matrices.

    Returns
    -------
    rows : ndarray, shape (n, k)
    lines : list of int
        The 1-based line number of each row (for NPY: the 1-based row number).

    Raises
    ------
    ConvertError
        Naming the file, the line and the problem.

    Examples
    --------
    >>> import os, tempfile
    >>> from armillary.cli_convert import read_rows
    >>> tmp = tempfile.TemporaryDirectory(); path = os.path.join(tmp.name, "angles.csv")
    >>> with open(path, "w") as f:
    ...     _ = f.write("x,y,z\n# a comment\n0,90,0\n\n30;0;0\n")
    >>> rows, lines = read_rows(path, "euler"); tmp.cleanup()
    >>> rows, lines
    (array([[ 0., 90.,  0.],
           [30.,  0.,  0.]]), [3, 5])
    """
    path = Path(path)
    counts = row_columns(kind)
    if not path.exists():
        raise ConvertError(f"{path}: no such file")
    if path.suffix.lower() == ".npy":
        try:
            a = np.load(path, allow_pickle=False)
        except (ValueError, OSError) as e:
            raise ConvertError(f"{path}: not a readable .npy file ({e})") from None
        if not np.issubdtype(a.dtype, np.number):
            raise ConvertError(f"{path}: the array holds {a.dtype}, not numbers")
        a = np.asarray(a, dtype=float)
        if a.ndim == 3:
            a = a.reshape(len(a), -1)
        if a.ndim != 2 or a.shape[1] not in counts:
            want = " or ".join(str(n) for n in counts)
            raise ConvertError(f"{path}: {kind} rows need {want} columns, array has {a.shape}")
        bad = first_nonfinite_row(a)
        if bad is not None:
            raise ConvertError(f"{path}: row {bad + 1}: not a finite number")
        return a, list(range(1, len(a) + 1))
    rows: list[list[float]] = []
    lines: list[int] = []
    width: int | None = None
    header_allowed = True
    with path.open(encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            fields = [p for p in re.split(r"[,;\s]+", s) if p]
            if header_allowed and all(_HEADER.match(p) for p in fields):
                header_allowed = False  # a first line of column names
                continue
            header_allowed = False
            try:
                vals = parse_numbers(fields, what="value")
            except ConvertError as e:
                raise ConvertError(f"{path}: line {n}: {e}") from None
            if len(vals) not in counts or (width is not None and len(vals) != width):
                want = str(width) if width is not None else " or ".join(str(c) for c in counts)
                raise ConvertError(
                    f"{path}: line {n}: {kind} needs {want} numbers, got {len(vals)}"
                )
            width = len(vals)
            rows.append(vals)
            lines.append(n)
    if not rows:
        raise ConvertError(f"{path}: no rows of numbers")
    return np.asarray(rows, dtype=float), lines


#: The columns a ``--file`` of 4x4 matrices (16 numbers a row) starts with: each row's
#: decomposition ``T·R·S·H`` (:func:`decompose_matrices`) beside its rotation's outputs.
TRS_COLUMNS = ("px", "py", "pz", "sx", "sy", "sz", "hxy", "hxz", "hyz")


def columns(kind: str, width: int, outputs: Sequence[str], seq: str) -> list[str]:
    """The output column names of rows of ``width`` numbers of ``kind``: 4x4 matrices
    (``matrix``, 16) start with :data:`TRS_COLUMNS`, then every kind has its ``outputs``'
    columns (Euler columns named after ``seq``).

    Examples
    --------
    >>> from armillary.cli_convert import columns
    >>> columns("quat", 4, ["quat", "euler"], "ZYX")
    ['qx', 'qy', 'qz', 'qw', 'e1_Z', 'e2_Y', 'e3_X']
    >>> columns("matrix", 16, ["rotvec"], "unity")
    ['px', 'py', 'pz', 'sx', 'sy', 'sz', 'hxy', 'hxz', 'hyz', 'rx', 'ry', 'rz']
    """
    lead = list(TRS_COLUMNS) if kind == "matrix" and width == 16 else []
    return lead + _columns(outputs, seq)


def _columns(outputs: Sequence[str], seq: str) -> list[str]:
    cols: list[str] = []
    for name in outputs:
        if name == "quat":
            cols += ["qx", "qy", "qz", "qw"]
        elif name == "euler":
            letters = "xyz" if seq == "unity" else seq
            cols += [f"e{i + 1}_{c}" for i, c in enumerate(letters)]
        elif name == "axis-angle":
            cols += ["ax", "ay", "az", "angle"]
        elif name == "rotvec":
            cols += ["rx", "ry", "rz"]
        elif name == "matrix":
            cols += [f"m{r}{c}" for r in range(3) for c in range(3)]
        elif name == "matrix4":
            cols += [f"m4_{r}{c}" for r in range(4) for c in range(4)]
        else:
            raise ConvertError(f"unknown output {name!r}: use one of {', '.join(OUTPUTS)}")
    return cols


def _flat(rep: dict[str, Any], outputs: Sequence[str]) -> list[float]:
    out: list[float] = []
    for name in outputs:
        v = rep[name]
        if name == "quat":
            out += v["xyzw"]
        elif name == "euler":
            out += v["angles"]
        elif name == "axis-angle":
            out += [*v["axis"], v["angle"]]
        elif name == "rotvec":
            out += v
        else:
            out += [c for row in v for c in row]
    return out


def _batch_quats(kind: str, a: npt.NDArray[np.float64], seq: str, order: str, degrees: bool):
    """Unit quaternions (n, 4) of rows ``a`` of one ``kind``, by the batch kernels."""
    if kind == "euler":
        if seq == "unity":
            if not degrees:
                raise ConvertError("the 'unity' sequence is in degrees (Unity's API)")
            return batch.unity_euler_to_quat(a)
        return batch.euler_to_quat(a, seq, degrees=degrees)
    if kind == "quat":
        if order not in ("xyzw", "wxyz"):
            raise ConvertError(f"quaternion order must be xyzw or wxyz, got {order!r}")
        q = a if order == "xyzw" else a[:, [1, 2, 3, 0]]
        zero = np.flatnonzero(~q.any(axis=1))
        if zero.size:
            raise _RowError(int(zero[0]), "quat: the zero quaternion is not a rotation")
        return batch.quat_normalize(q)
    if kind == "axis-angle":
        return batch.axis_angle_to_quat(a, degrees)
    if kind == "rotvec":
        return batch.rotvec_to_quat(a)
    if a.shape[1] == 16:  # decomposed by convert_rows (position, scale, shear columns)
        return decompose_matrices(a)["rotation"]
    return batch.matrix_to_quat(a.reshape(-1, 3, 3))


def _batch_outputs(
    q: npt.NDArray[np.float64], outputs: Sequence[str], seq: str, degrees: bool
) -> list[npt.NDArray[np.floating[Any]]]:
    """The output columns (each (n, k)) of quaternions ``q``, by the batch kernels."""
    n = len(q)
    cols: list[npt.NDArray[np.floating[Any]]] = []
    for name in outputs:
        if name == "quat":
            cols.append(q)
        elif name == "euler":
            if seq == "unity":
                if not degrees:
                    raise ConvertError("the 'unity' sequence is in degrees (Unity's API)")
                cols.append(batch.quat_to_unity_euler(q))
            else:
                cols.append(batch.quat_to_euler(q, seq, degrees=degrees))
        elif name == "axis-angle":
            cols.append(batch.quat_to_axis_angle(q, degrees))
        elif name == "rotvec":
            cols.append(batch.quat_to_rotvec(q))
        elif name == "matrix":
            cols.append(batch.quat_to_matrix(q).reshape(n, 9))
        elif name == "matrix4":
            m4 = np.zeros((n, 4, 4))
            m4[:, :3, :3] = batch.quat_to_matrix(q)
            m4[:, 3, 3] = 1.0
            cols.append(m4.reshape(n, 16))
        else:
            raise ConvertError(f"unknown output {name!r}: use one of {', '.join(OUTPUTS)}")
    return cols


class _RowError(ConvertError):
    """A conversion error of row ``index`` (0-based within the chunk)."""

    def __init__(self, index: int, message: str) -> None:
        super().__init__(message)
        self.index = index


_FLAT_INDEX = re.compile(r"\s*\(at flat index (\d+)\)")


def first_nonfinite_row(a: npt.NDArray[np.floating[Any]]) -> int | None:
    """The index of the first row of ``a`` (n, k) holding a NaN or an infinity, or None.

    One sum over the array first (a NaN or an infinity makes it non-finite); rows are looked
    at only when it is not finite, which huge finite values can also cause (an overflow):
    then the rows decide.
    """
    with np.errstate(over="ignore", invalid="ignore"):
        if np.isfinite(np.sum(a)):
            return None
    bad = np.flatnonzero(~np.isfinite(a).all(axis=1))
    return int(bad[0]) if bad.size else None


def convert_rows(
    kind: str,
    rows: npt.ArrayLike,
    *,
    lines: Sequence[int] | None = None,
    seq: str = "unity",
    out_seq: str | None = None,
    order: str = "xyzw",
    degrees: bool = True,
    outputs: Sequence[str] = OUTPUTS,
    progress: Callable[[int, int], None] | None = None,
    chunk: int = 65536,
    where: str = "line",
) -> tuple[list[str], npt.NDArray[np.float64]]:
    """Convert many rows: ``(column names, array (n, n_columns))``.

    Each chunk of ``chunk`` rows goes through the batch array kernels of
    :mod:`armillary.batch` (the same formulas as the scalar API, in Rust, without the GIL);
    ``progress(done, total)`` is called after each chunk. A row that fails raises
    :class:`ConvertError` naming it as ``f"{where} {lines[i]}"`` (``lines`` defaults to the
    1-based row numbers; ``where`` is "line" for text files, "row" for arrays).

    Examples
    --------
    >>> from armillary.cli_convert import convert_rows
    >>> cols, res = convert_rows("axis-angle", [[0, 1, 0, 90], [1, 0, 0, 180]], outputs=["rotvec"])
    >>> cols, res.round(4) + 0.0
    (['rx', 'ry', 'rz'], array([[0.    , 1.5708, 0.    ],
           [3.1416, 0.    , 0.    ]]))
    >>> convert_rows("quat", [[0, 0, 0, 1], [0, 0, 0, 0]], lines=[7, 8])
    Traceback (most recent call last):
    armillary.cli_convert.ConvertError: line 8: quat: the zero quaternion is not a rotation
    """
    _check_kind(kind)
    a = np.asarray(rows, dtype=float)
    if a.ndim != 2:
        raise ConvertError(f"rows must be a 2-D array, got shape {a.shape}")
    if a.shape[1] not in _COUNTS[kind]:
        want = " or ".join(str(n) for n in _COUNTS[kind])
        raise ConvertError(f"{kind} needs {want} numbers, got {a.shape[1]}")
    check_sequence(seq)
    out_seq = seq if out_seq is None else out_seq
    check_sequence(out_seq)
    cols = columns(kind, a.shape[1], outputs, out_seq)
    trs = kind == "matrix" and a.shape[1] == 16
    lines = lines if lines is not None else range(1, len(a) + 1)
    bad = first_nonfinite_row(a)
    if bad is not None:
        raise ConvertError(f"{where} {lines[bad]}: {kind} must be finite (NaN or infinity)")
    res = np.empty((len(a), len(cols)))
    for start in range(0, len(a), chunk):
        part = a[start : start + chunk]
        try:
            lead: list[npt.NDArray[np.floating[Any]]] = []
            if trs:  # one decomposition gives the rotation and the T, S, H columns
                d = decompose_matrices(part)
                q = d["rotation"]
                lead = [d["position"], d["scale"], d["shear"]]
            else:
                q = _batch_quats(kind, part, seq, order, degrees)
            outs = lead + _batch_outputs(q, outputs, out_seq, degrees)
            if len(outs) == 1 and len(part) == len(a):  # one chunk, one output: no copy
                res = np.asarray(outs[0], dtype=np.float64)
                if np.shares_memory(res, a):  # the caller's rows are never handed back
                    res = res.copy()
            else:
                np.concatenate(outs, axis=1, out=res[start : start + len(part)])
        except _RowError as e:
            raise ConvertError(f"{where} {lines[start + e.index]}: {e}") from None
        except ValueError as e:
            m = _FLAT_INDEX.search(str(e))
            if m is None:
                raise ConvertError(f"{kind}: {e}") from None
            line = lines[start + int(m.group(1))]
            text = _FLAT_INDEX.sub("", str(e)).removeprefix(f"{kind}: ")
            raise ConvertError(f"{where} {line}: {kind}: {text}") from None
        if progress is not None:
            progress(min(start + chunk, len(a)), len(a))
    return cols, res


def write_rows(
    cols: Sequence[str],
    res: npt.NDArray[np.float64],
    dest: str | Path | None,
    as_json: bool,
    digits: int | None = None,
) -> None:
    """Write converted rows: JSON (a list of objects), ``.npy`` or CSV (with a header) to
    ``dest``, or to standard output when ``dest`` is None.

    JSON, ``.npy`` and CSV files hold the exact values (shortest round-trip text), without
    negative zeros; CSV printed to standard output is rounded to ``digits`` decimals when
    given. An extension not in :data:`OUTPUT_SUFFIXES` is a :class:`ConvertError`.

    Examples
    --------
    >>> import numpy as np
    >>> from armillary.cli_convert import write_rows
    >>> write_rows(["rx", "ry", "rz"], np.array([[0.0, -0.0, 1.5]]), None, as_json=False)
    rx,ry,rz
    0.0,0.0,1.5
    >>> write_rows(["rx", "ry", "rz"], np.array([[0.0, -0.0, 1.5]]), None, as_json=True)
    [{"rx": 0.0, "ry": 0.0, "rz": 1.5}]
    """
    check_output(dest)
    res = clean_zeros(np.asarray(res, dtype=float))
    if dest is not None and Path(dest).suffix.lower() == ".npy":
        np.save(dest, res)
        return
    if as_json:
        text = json.dumps([dict(zip(cols, map(float, r))) for r in res]) + "\n"
    else:
        if dest is None and digits is not None:
            cell: Callable[[float], str] = lambda x: _short(x, digits)  # noqa: E731
        else:
            cell = lambda x: repr(float(x))  # noqa: E731
        body = "\n".join(",".join(cell(x) for x in r) for r in res)
        text = ",".join(cols) + "\n" + body + "\n"
    if dest is None:
        sys.stdout.write(text)
    else:
        Path(dest).write_text(text, encoding="utf-8")
