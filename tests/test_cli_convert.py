"""``armillary convert``: every representation in, every representation out (checked
against the core), bad input gets a one-line error and a non-zero exit, files in batch."""

from __future__ import annotations

import json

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
