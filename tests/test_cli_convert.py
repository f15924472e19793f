"""``armillary convert``: every representation in, every representation out (checked
against the core), bad input gets a one-line error and a non-zero exit, files in batch."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

import armillary as am
from armillary import cli_convert as cv
from armillary.cli import main

Q = am.Quaternion.euler(30, 60, 45)  # a generic rotation


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def as_json(capsys, *argv: str) -> dict:
    code, out, err = run(capsys, *argv, "--json")
    assert code == 0, err
    return json.loads(out)


def check_all(rep: dict, q: am.Quaternion, seq: str = "unity") -> None:
    """Every output of ``rep`` is the core's conversion of ``q``."""
    got = am.Quaternion(*rep["quat"]["xyzw"])
    assert got.approx_equal(q, atol=1e-9, rotation=True)
    w, x, y, z = rep["quat"]["wxyz"]
    assert np.allclose([x, y, z, w], rep["quat"]["xyzw"])
    q = got  # the sign the converter chose
    e = rep["euler"]["angles"]
    if seq == "unity":
        assert np.allclose(e, q.euler_angles, atol=1e-9)
    else:
        assert np.allclose(e, am.conversions.quat_to_euler(q, seq, degrees=True), atol=1e-9)
    axis, angle = am.conversions.quat_to_axis_angle(q, degrees=True)
    assert np.allclose(rep["axis-angle"]["axis"], axis) and rep["axis-angle"]["angle"] == angle
    assert np.allclose(rep["rotvec"], am.quat_to_rotvec(q))
    assert np.allclose(rep["matrix"], am.quat_to_matrix(q))
    m4 = np.asarray(rep["matrix4"])
    assert np.allclose(m4[:3, :3], am.quat_to_matrix(q)) and np.allclose(m4[3], [0, 0, 0, 1])


def _nums(v) -> list[str]:
    return [repr(float(c)) for c in np.ravel(v)]


def test_unity_euler_in_everything_out(capsys):
    rep = as_json(capsys, "convert", "euler", "30", "60", "45")
    check_all(rep, Q)
    assert np.allclose(rep["euler"]["angles"], [30, 60, 45])


@pytest.mark.parametrize("seq", ["XYZ", "ZYX", "zxy", "ZXZ", "yxy"])
def test_sequence_euler_in(capsys, seq):
    rep = as_json(capsys, "convert", "euler", "10", "20", "30", "--seq", seq)
    check_all(rep, am.conversions.euler_to_quat((10, 20, 30), seq, degrees=True), seq)
    assert np.allclose(rep["euler"]["angles"], [10, 20, 30])


def test_quat_in_both_orders(capsys):
    check_all(as_json(capsys, "convert", "quat", *_nums(Q)), Q)
    wxyz = [Q.w, Q.x, Q.y, Q.z]
    check_all(as_json(capsys, "convert", "quat", *_nums(wxyz), "--order", "wxyz"), Q)
    # not normalised: normalised first
    check_all(as_json(capsys, "convert", "quat", *_nums(2 * np.asarray(Q))), Q)


def test_axis_angle_rotvec_matrix_in(capsys):
    axis, angle = am.conversions.quat_to_axis_angle(Q, degrees=True)
    check_all(as_json(capsys, "convert", "axis-angle", *_nums([*axis, angle])), Q)
    check_all(as_json(capsys, "convert", "rotvec", *_nums(am.quat_to_rotvec(Q))), Q)
    m = am.quat_to_matrix(Q)
    check_all(as_json(capsys, "convert", "matrix", *_nums(m)), Q)
    check_all(as_json(capsys, "convert", "matrix", *_nums(np.asarray(am.Matrix4x4.rotate(Q)))), Q)


def test_radians_and_out_seq(capsys):
    rep = as_json(
        capsys,
        "convert",
        "euler",
        "0.1",
        "0.2",
        "0.3",
        "--seq",
        "XYZ",
        "--radians",
        "--out-seq",
        "zyx",
    )
    q = am.conversions.euler_to_quat((0.1, 0.2, 0.3), "XYZ", degrees=False)
    assert np.allclose(
        rep["euler"]["angles"], am.conversions.quat_to_euler(q, "zyx", degrees=False)
    )
    assert rep["euler"]["unit"] == "rad"


def test_text_output_and_gimbal_lock_note(capsys):
    code, out, _ = run(capsys, "convert", "euler", "90", "10", "0")
    assert code == 0
    assert "quaternion (x, y, z, w)" in out and "rotation matrix" in out
    assert "gimbal lock" in out


def test_to_selects_outputs(capsys):
    rep = as_json(capsys, "convert", "rotvec", "0", "1", "0", "--to", "quat,matrix")
    assert set(rep) == {"quat", "matrix"}


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["euler", "1", "2", "3", "--seq", "XXY"], "unknown Euler sequence 'XXY'"),
        (["euler", "1", "2", "3", "--seq", "XyZ"], "unknown Euler sequence"),
        (["euler", "1", "2"], "euler needs 3 numbers, got 2"),
        (["quat", "1", "2", "3"], "quat needs 4 numbers, got 3"),
        (["matrix", "1", "0", "0", "0", "1"], "matrix needs 9 or 16 numbers, got 5"),
        (["euler", "1", "2", "abc"], "'abc' is not a number"),
        (["euler", "1", "2", "nan"], "'nan' is not a finite number"),
        (["quat", "0", "0", "0", "0"], "zero quaternion"),
        (["axis-angle", "0", "0", "0", "10"], "axis"),
        (["matrix", "1", "0", "0", "0", "1", "0", "0", "0", "2"], "not a rotation"),
        (["euler", "1", "2", "3", "--radians"], "degrees"),
        (["euler", "1", "2", "3", "--to", "quat,bogus"], "unknown output 'bogus'"),
        (["euler"], "give the numbers"),
    ],
)
def test_bad_input_one_line_error(capsys, argv, needle):
    code, out, err = run(capsys, "convert", *argv)
    assert code != 0
    assert out == ""
    assert needle in err
    assert len(err.strip().splitlines()) == 1


def test_file_csv_batch(tmp_path, capsys):
    rng = np.random.default_rng(1)
    qs = rng.normal(size=(50, 4))
    qs /= np.linalg.norm(qs, axis=1, keepdims=True)
    f = tmp_path / "q.csv"
    f.write_text(
        "# quaternions\nqx,qy,qz,qw\n" + "\n".join(",".join(repr(float(x)) for x in r) for r in qs)
    )
    out = tmp_path / "out.csv"
    code, _, err = run(capsys, "convert", "quat", "--file", str(f), "--output", str(out))
    assert code == 0, err
    lines = out.read_text().splitlines()
    cols = lines[0].split(",")
    res = np.array([[float(x) for x in ln.split(",")] for ln in lines[1:]])
    assert res.shape == (50, len(cols))
    for r, q in zip(res, qs):
        rep = dict(zip(cols, r))
        got = am.Quaternion(rep["qx"], rep["qy"], rep["qz"], rep["qw"])
        assert got.approx_equal(q, atol=1e-12, rotation=True)
        m = np.array([rep[f"m{i}{j}"] for i in range(3) for j in range(3)]).reshape(3, 3)
        assert np.allclose(m, am.quat_to_matrix(q))
        assert np.allclose([rep["e1_x"], rep["e2_y"], rep["e3_z"]], got.euler_angles)
    # the output reads back in (its header is skipped)
    code, _, err = run(capsys, "convert", "quat", "--file", str(out), "--quiet")
    assert code != 0 and "quat needs 4 numbers" in err  # 30 columns, not 4


def test_file_npy_batch_matrices_and_json(tmp_path, capsys):
    ms = np.stack([am.quat_to_matrix(am.Quaternion.euler(i, 2 * i, 3 * i)) for i in range(20)])
    f = tmp_path / "m.npy"
    np.save(f, ms)
    code, out, err = run(capsys, "convert", "matrix", "--file", str(f), "--json", "--to", "euler")
    assert code == 0, err
    rows = json.loads(out)
    assert len(rows) == 20
    for i, r in enumerate(rows):
        assert np.allclose(
            [r["e1_x"], r["e2_y"], r["e3_z"]],
            am.matrix_to_quat(ms[i]).euler_angles,
            atol=1e-9,
        )
    dest = tmp_path / "o.npy"
    assert main(["convert", "matrix", "--file", str(f), "--output", str(dest)]) == 0
    assert np.load(dest).shape == (20, 4 + 3 + 4 + 3 + 9 + 16)


def test_file_bad_row_names_its_line(tmp_path, capsys):
    f = tmp_path / "e.csv"
    f.write_text("1,2,3\n\n4,5,6\n7,oops,9\n")
    code, out, err = run(capsys, "convert", "euler", "--file", str(f))
    assert code != 0 and out == ""
    assert "line 4" in err and "'oops'" in err and len(err.strip().splitlines()) == 1
    f.write_text("1,2,3\n4,5\n")
    code, _, err = run(capsys, "convert", "euler", "--file", str(f))
    assert code != 0 and "line 2" in err and "got 2" in err
    f.write_text("0,0,0,1\n0,0,0,0\n")  # the zero quaternion on line 2
    code, _, err = run(capsys, "convert", "quat", "--file", str(f))
    assert code != 0 and "line 2" in err and "zero quaternion" in err
    code, _, err = run(capsys, "convert", "quat", "--file", str(tmp_path / "missing.csv"))
    assert code != 0 and "no such file" in err
    bad = tmp_path / "b.npy"
    np.save(bad, np.array([[0, 0, 0, 1], [np.nan, 0, 0, 1]]))
    code, _, err = run(capsys, "convert", "quat", "--file", str(bad))
    assert code != 0 and "row 2" in err


def test_no_progress_line_when_piped(tmp_path, capsys):
    n = 6000
    f = tmp_path / "r.npy"
    np.save(f, np.tile([0.1, 0.2, 0.3], (n, 1)))
    code, out, err = run(capsys, "convert", "rotvec", "--file", str(f), "--to", "quat")
    assert code == 0 and err == ""  # standard error is not a terminal here
    assert len(out.splitlines()) == n + 1


def test_convert_rows_matches_scalar_api():
    rows = np.array([[10.0, 20.0, 30.0], [0.0, 90.0, 0.0]])
    cols, res = cv.convert_rows("euler", rows, seq="XYZ", outputs=["quat"])
    assert cols == ["qx", "qy", "qz", "qw"]
    for r, a in zip(res, rows):
        assert np.allclose(r, np.asarray(am.conversions.euler_to_quat(a, "XYZ", degrees=True)))


# ------------------------------------------------------------------ TRS matrices, output details
def test_trs_matrix_is_decomposed(capsys):
    q = am.Quaternion.euler(10, 20, 30)
    m = am.Matrix4x4.trs((5, 1, -2), q, (2, 3, 4))
    rep = as_json(capsys, "convert", "matrix", *_nums(np.asarray(m)))
    d = rep["decomposition"]
    np.testing.assert_allclose(d["position"], [5, 1, -2], atol=1e-12)
    np.testing.assert_allclose(d["scale"], [2, 3, 4], atol=1e-12)
    np.testing.assert_allclose(d["shear"], [0, 0, 0], atol=1e-12)
    check_all(rep, q)  # every form of the rotation
    code, out, _ = run(capsys, "convert", "matrix", *_nums(np.asarray(m)))
    assert code == 0
    assert "position: (5.000000, 1.000000, -2.000000)" in out
    assert "scale: (2.000000, 3.000000, 4.000000)" in out and "shear: none" in out


def test_sheared_and_reflected_matrices_are_decomposed(capsys):
    h = np.eye(4)
    h[0, 1], h[1, 2] = 0.5, -0.25  # shear (xy, xz, yz) = (0.5, 0, -0.25)
    m = np.asarray(am.Matrix4x4.trs((1, 2, 3), am.Quaternion.euler(0, 45, 0), (1, 2, -1))) @ h
    rep = as_json(capsys, "convert", "matrix", *_nums(m), "--to", "quat")
    d = rep["decomposition"]
    np.testing.assert_allclose(d["shear"], [0.5, 0, -0.25], atol=1e-12)
    np.testing.assert_allclose(d["scale"], [1, 2, -1], atol=1e-12)  # det < 0: scale.z < 0
    got = am.Quaternion(*rep["quat"]["xyzw"])
    assert got.approx_equal(am.Quaternion.euler(0, 45, 0), atol=1e-12, rotation=True)
    # a pure 4x4 rotation prints no decomposition
    rep = as_json(capsys, "convert", "matrix", *_nums(np.asarray(am.Matrix4x4.rotate(Q))))
    assert "decomposition" not in rep


def test_projective_and_singular_matrices_are_refused(capsys):
    proj = np.eye(4)
    proj[3, 2] = -1.0
    code, out, err = run(capsys, "convert", "matrix", *_nums(proj))
    assert code != 0 and out == "" and "projective" in err
    code, _, err = run(capsys, "convert", "matrix", *_nums(np.diag([1.0, 0.0, 1.0, 1.0])))
    assert code != 0 and "matrix:" in err and len(err.strip().splitlines()) == 1


def test_unknown_output_extension_is_an_error(tmp_path, capsys):
    f = tmp_path / "rows.csv"
    f.write_text("0 90 0\n")
    dest = tmp_path / "out.xlsx"
    code, _, err = run(capsys, "convert", "euler", "--file", str(f), "--output", str(dest))
    assert code != 0 and not dest.exists()
    assert "'.xlsx'" in err and all(s in err for s in cv.OUTPUT_SUFFIXES)
    for ok in ("out.csv", "out.txt", "out.json", "out.npy"):
        assert main(["convert", "euler", "--file", str(f), "--output", str(tmp_path / ok)]) == 0


def test_printed_values_are_rounded_and_never_negative_zero(tmp_path, capsys):
    f = tmp_path / "rows.csv"
    f.write_text("0 90 0\n90 0 0\n-0.0 0 0\n")
    code, out, _ = run(capsys, "convert", "euler", "--file", str(f), "--to", "quat,euler,matrix")
    assert code == 0
    cells = [c for line in out.splitlines()[1:] for c in line.split(",")]
    assert "90" in cells and not any("9999" in c or c.startswith("-0") for c in cells)
    assert not any(c == "-0" or "e-16" in c for c in cells)
    # --json stays exact, but without negative zeros
    rep = as_json(capsys, "convert", "euler", "0", "90", "0")
    assert "-0.0" not in json.dumps(rep)
    assert rep["euler"]["angles"][1] == am.Quaternion.euler(0, 90, 0).euler_angles[1]
    # files keep the exact values too
    dest = tmp_path / "out.csv"
    assert main(["convert", "euler", "--file", str(f), "--output", str(dest)]) == 0
    back = np.loadtxt(dest, delimiter=",", skiprows=1)
    _, exact = cv.convert_rows("euler", np.loadtxt(f))
    np.testing.assert_array_equal(back, exact + 0.0)
    assert "-0.0" not in dest.read_text()


def test_a_normalised_quaternion_is_reported(capsys):
    code, out, _ = run(capsys, "convert", "quat", "0", "0", "0", "2", "--to", "quat")
    assert code == 0 and "normalised" in out and "2.000000" in out
    rep = as_json(capsys, "convert", "quat", "0", "0", "0", "2", "--to", "quat")
    assert rep["input"]["normalised"] is True and rep["input"]["norm"] == 2.0
    rep = as_json(capsys, "convert", "quat", *_nums(Q), "--to", "quat")
    assert "input" not in rep  # a unit quaternion is taken as it is
    code, out, _ = run(capsys, "convert", "quat", "0", "0", "0", "1")
    assert "normalised" not in out


# ------------------------------------------------------------------ 4x4 rows in files
def _trs_rows():
    """Three 4x4 rows by rows: a TRS matrix, a reflected and sheared one, a pure rotation."""
    q = am.Quaternion.euler(10, 20, 30)
    h = np.eye(4)
    h[0, 1], h[1, 2] = 0.5, -0.25
    return [
        np.asarray(am.Matrix4x4.trs((5, 1, -2), q, (2, 3, 4))),
        np.asarray(am.Matrix4x4.trs((1, 2, 3), am.Quaternion.euler(0, 45, 0), (1, 2, -1))) @ h,
        np.asarray(am.Matrix4x4.rotate(Q)),
    ]


def test_file_rows_of_4x4_matrices_are_decomposed_like_one_matrix(tmp_path, capsys):
    ms = _trs_rows()
    rows = np.stack([m.ravel() for m in ms])
    cols, res = cv.convert_rows("matrix", rows, outputs=["quat"])
    assert cols == [*cv.TRS_COLUMNS, "qx", "qy", "qz", "qw"]
    for m, r in zip(ms, res):
        d = cv.decompose_matrices(m.ravel()[None])  # the single-matrix path's function
        np.testing.assert_array_equal(r[:3], d["position"][0])
        np.testing.assert_array_equal(r[3:6], d["scale"][0])
        np.testing.assert_array_equal(r[6:9], d["shear"][0])
        np.testing.assert_array_equal(r[9:], d["rotation"][0])
    np.testing.assert_allclose(res[0, :6], [5, 1, -2, 2, 3, 4], atol=1e-12)
    np.testing.assert_allclose(res[1, 3:9], [1, 2, -1, 0.5, 0, -0.25], atol=1e-12)
    np.testing.assert_allclose(res[2, :9], [0, 0, 0, 1, 1, 1, 0, 0, 0], atol=1e-12)
    assert am.Quaternion(*res[2, 9:]).approx_equal(Q, atol=1e-12, rotation=True)
    # the command agrees with a pasted matrix, row by row (CSV, 16 columns)
    f = tmp_path / "m.csv"
    f.write_text("\n".join(",".join(repr(float(x)) for x in m.ravel()) for m in ms) + "\n")
    code, out, err = run(capsys, "convert", "matrix", "--file", str(f), "--json", "--to", "quat")
    assert code == 0, err
    got = json.loads(out)
    for m, r in zip(ms, got):
        one = as_json(capsys, "convert", "matrix", *_nums(m), "--to", "quat")
        d = one.get("decomposition", {"position": [0] * 3, "scale": [1] * 3, "shear": [0] * 3})
        np.testing.assert_allclose([r["px"], r["py"], r["pz"]], d["position"], atol=1e-15)
        np.testing.assert_allclose([r["sx"], r["sy"], r["sz"]], d["scale"], atol=1e-15)
        np.testing.assert_allclose([r["hxy"], r["hxz"], r["hyz"]], d["shear"], atol=1e-15)
        a, b = (
            am.Quaternion(r["qx"], r["qy"], r["qz"], r["qw"]),
            am.Quaternion(*one["quat"]["xyzw"]),
        )
        assert a.approx_equal(b, atol=1e-12, rotation=True)


def test_file_rows_of_bad_4x4_matrices_name_the_row(tmp_path, capsys):
    good = _trs_rows()[0].ravel()
    proj = np.eye(4)
    proj[3, 2] = -1.0
    singular = np.diag([1.0, 0.0, 1.0, 1.0])
    for bad, what in ((proj, "matrix: a projective"), (singular, "matrix:")):
        rows = np.stack([good, good, bad.ravel()])
        with pytest.raises(cv.ConvertError, match=f"line 3: {re.escape(what)}"):
            cv.convert_rows("matrix", rows)
        one = run(capsys, "convert", "matrix", *_nums(bad))[2].strip()
        f = tmp_path / "bad.csv"
        f.write_text(
            "# two good rows, then a bad one\n"
            + "\n".join(" ".join(repr(float(x)) for x in r) for r in rows)
            + "\n"
        )
        code, out, err = run(capsys, "convert", "matrix", "--file", str(f))
        assert code != 0 and out == ""
        assert "line 4" in err and what in err
        # the same message as the pasted matrix, after the file and line
        assert err.strip().endswith(one.split("error: ", 1)[1]), (err, one)
