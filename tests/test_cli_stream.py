"""`armillary convert --file`, streamed: the same rows as the in-memory conversion, in
bounded memory, every error naming its line, on a dask cluster too."""

from __future__ import annotations

import io
import json
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

from armillary import cli_convert as cv
from armillary import cli_stream as cs
from armillary.cli import main

OPTIONS = {"kind": "euler", "seq": "ZXY", "out_seq": "xyz", "order": "xyzw", "degrees": True,
           "outputs": ["quat", "euler", "matrix"]}  # fmt: skip


def _rows(n: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-170, 170, size=(n, 3))


def _want(rows: np.ndarray) -> np.ndarray:
    kind = OPTIONS["kind"]
    rest = {k: v for k, v in OPTIONS.items() if k != "kind"}
    return cv.convert_rows(kind, rows, **rest)[1]


def _read(path) -> np.ndarray:
    if path.suffix == ".npy":
        return np.load(path)
    if path.suffix == ".parquet":
        import pyarrow.parquet as pq

        t = pq.read_table(path)
        return np.column_stack([t.column(i).to_numpy() for i in range(t.num_columns)])
    if path.suffix == ".json":
        return np.array([list(r.values()) for r in json.loads(path.read_text())])
    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


@pytest.mark.parametrize("suffix", [".npy", ".csv", ".parquet", ".json"])
@pytest.mark.parametrize("delimiter", [",", ";", "\t"])
def test_every_output_equals_the_in_memory_conversion(tmp_path, suffix, delimiter):
    if suffix == ".parquet":
        pytest.importorskip("pyarrow")
    rows = _rows(1000)
    src = tmp_path / "in.csv"
    src.write_text("x y z\n".replace(" ", delimiter) + "".join(
        delimiter.join(repr(float(x)) for x in r) + "\n" for r in rows
    ))  # fmt: skip
    dest = tmp_path / f"out{suffix}"
    n = cs.convert_file(src, dest, OPTIONS, chunk_rows=77, progress=cs.Progress(None))
    assert n == 1000
    got = _read(dest)
    assert np.array_equal(got, _want(rows))  # exact: shortest round-trip numbers
    if suffix == ".csv":
        assert dest.read_text().splitlines()[0] == ",".join(cv._columns(OPTIONS["outputs"], "xyz"))


def test_comments_and_blank_lines_take_the_line_parser_with_true_line_numbers(tmp_path):
    src = tmp_path / "in.csv"
    src.write_text("# a capture\n10 20 30\n\n40, 50, 60\n# end\n70;80;90\n")
    dest = tmp_path / "out.npy"
    assert cs.convert_file(src, dest, OPTIONS, chunk_rows=2) == 3
    assert np.array_equal(
        np.load(dest), _want(np.array([[10, 20, 30], [40, 50, 60], [70, 80, 90.0]]))
    )
    src.write_text("# a capture\n10 20 30\n\n40 oops 60\n")
    with pytest.raises(cv.ConvertError, match=r"in\.csv: line 4: .*'oops'"):
        cs.convert_file(src, tmp_path / "o.npy", OPTIONS)
    assert not (tmp_path / "o.npy").exists()  # no partial file behind an error


def test_a_bad_line_deep_in_a_fast_file_is_named(tmp_path):
    rows = _rows(3000)
    lines = [",".join(repr(float(x)) for x in r) for r in rows]
    lines[2500] = "1,2"
    src = tmp_path / "in.csv"
    src.write_text("\n".join(lines) + "\n")
    with pytest.raises(cv.ConvertError, match=r"line 2501: euler needs 3 numbers, got 2"):
        cs.convert_file(src, tmp_path / "out.csv", OPTIONS, chunk_rows=500)
    lines[2500] = "1,2,nan"
    src.write_text("\n".join(lines) + "\n")
    with pytest.raises(cv.ConvertError, match=r"line 2501: .*finite"):
        cs.convert_file(src, tmp_path / "out.csv", OPTIONS, chunk_rows=500)


def test_memory_stays_bounded_for_a_large_npy(tmp_path):
    n = 1_500_000  # 36 MB in, 48 MB out; a chunk is 1.5 MB in and 2 MB out
    src, dest = tmp_path / "in.npy", tmp_path / "out.npy"
    np.save(src, np.tile([0.1, 0.2, 0.3], (n, 1)))
    options = {**OPTIONS, "kind": "rotvec", "outputs": ["quat"]}
    tracemalloc.start()
    try:
        cs.convert_file(src, dest, options)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 24e6, f"peak {peak / 1e6:.1f} MB"
    out = np.load(dest, mmap_mode="r")
    assert out.shape == (n, 4)
    assert np.array_equal(
        out[-1], cv.convert_rows("rotvec", [[0.1, 0.2, 0.3]], outputs=["quat"])[1][0]
    )


def test_progress_shows_rows_per_second_and_time_left_on_a_terminal():
    out = io.StringIO()
    p = cs.Progress(1000, stream=out, force=True)
    p.last = -1.0
    p(250)
    text = out.getvalue()
    assert "convert: 250/1.0k rows (25%)" in text and "rows/s" in text and "left" in text
    assert not cs.Progress(10, stream=io.StringIO()).on  # not a terminal: nothing


def test_unknown_output_suffix_lists_the_supported_ones(tmp_path):
    src = tmp_path / "in.csv"
    src.write_text("1,2,3\n")
    with pytest.raises(
        cv.ConvertError, match=r"cannot write '\.xlsx' files; use one of .*\.parquet"
    ):
        cs.convert_file(src, tmp_path / "out.xlsx", OPTIONS)


def test_on_a_local_cluster_the_rows_come_back_in_order(tmp_path, capsys):
    pytest.importorskip("distributed")
    rows = _rows(5000, seed=3)
    src, dest = tmp_path / "in.npy", tmp_path / "out.npy"
    np.save(src, rows)
    args = ["convert", "euler", "--seq", "ZXY", "--out-seq", "xyz", "--to", "quat,euler,matrix"]
    code = main([*args, "--file", str(src), "--output", str(dest), "--workers", "2"])
    assert code == 0, capsys.readouterr().err
    assert np.array_equal(np.load(dest), _want(rows))


def test_the_output_appears_under_its_name_only_when_complete(tmp_path):
    """Written to a temporary name and renamed: an error leaves neither a half-written
    file nor the temporary one, and an earlier file of that name is kept."""
    src = tmp_path / "in.csv"
    src.write_text("1,2,3\n" * 100 + "1,oops,3\n")
    dest = tmp_path / "out.csv"
    dest.write_text("an earlier result\n")
    with pytest.raises(cv.ConvertError, match="line 101"):
        cs.convert_file(src, dest, OPTIONS, chunk_rows=10)
    assert dest.read_text() == "an earlier result\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.csv", "out.csv"]
    src.write_text("1,2,3\n" * 100)
    assert cs.convert_file(src, dest, OPTIONS, chunk_rows=10) == 100
    assert len(dest.read_text().splitlines()) == 101
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.csv", "out.csv"]


def test_the_progress_line_appears_on_a_terminal_and_not_in_a_pipe(tmp_path):
    import os
    import pty
    import subprocess
    import sys

    src = tmp_path / "in.npy"
    np.save(src, _rows(200_000))
    cmd = [sys.executable, "-m", "armillary.cli", "convert", "euler", "--file", str(src),
           "--output", str(tmp_path / "o.npy"), "--to", "quat"]  # fmt: skip
    piped = subprocess.run(cmd, capture_output=True, text=True, check=True)
    assert piped.stderr == ""
    leader, follower = pty.openpty()
    try:
        proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=follower, check=True)
        assert proc.returncode == 0
        os.close(follower)
        follower = -1
        text = b""
        while True:
            try:
                chunk = os.read(leader, 4096)
            except OSError:  # the terminal closed
                break
            if not chunk:
                break
            text += chunk
    finally:
        if follower != -1:
            os.close(follower)
        os.close(leader)
    line = text.decode()
    assert "convert: 200.0k/200.0k rows (100%)" in line and "rows/s" in line


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="needs Linux's /proc")
def test_memory_of_a_subprocess_stays_flat_as_the_file_grows(tmp_path):
    """Out of core: the peak resident memory of a conversion process is the same for a
    file of 2 million rows as for one of 8 million (144 MB more input), within 40 MB.
    (The peak is VmHWM, which starts afresh at exec; getrusage's ru_maxrss of a child
    would include the parent's memory at fork.)"""
    import subprocess
    import sys

    def peak(rows: int) -> int:
        src = tmp_path / f"in{rows}.npy"
        np.save(src, np.tile([0.1, 0.2, 0.3], (rows, 1)))
        code = (
            "import sys\n"
            "from armillary import cli_stream\n"
            "cli_stream.convert_file(sys.argv[1], sys.argv[2], {'kind': 'rotvec', "
            "'outputs': ['quat']})\n"
            "hwm = [l for l in open('/proc/self/status') if l.startswith('VmHWM')][0]\n"
            "print(hwm.split()[1])\n"
        )
        out = subprocess.run(
            [sys.executable, "-c", code, str(src), str(tmp_path / f"out{rows}.npy")],
            capture_output=True, text=True, check=True,
        )  # fmt: skip
        src.unlink()
        return int(out.stdout.split()[-1]) * 1024

    small, large = peak(2_000_000), peak(8_000_000)
    assert large - small < 40e6, f"{small / 1e6:.0f} MB -> {large / 1e6:.0f} MB"


def test_a_quoted_header_is_a_header(tmp_path):
    """pyarrow's (and R's) CSV writers quote the column names."""
    pa = pytest.importorskip("pyarrow")
    import pyarrow.csv as pc

    rows = _rows(500, seed=3)
    src = tmp_path / "in.csv"
    table = pa.table({"x": rows[:, 0], "y": rows[:, 1], "z": rows[:, 2]})
    pc.write_csv(table, src, write_options=pc.WriteOptions(quoting_style="needed"))
    assert src.read_text().startswith('"x","y","z"\n')
    dest = tmp_path / "out.npy"
    assert cs.convert_file(src, dest, OPTIONS, chunk_rows=64) == 500
    assert np.array_equal(np.load(dest), _want(rows))
    a, lines = cv.read_rows(src, "euler")  # the in-memory reader agrees
    assert np.array_equal(a, rows) and lines[0] == 2


def test_a_nan_row_of_an_npy_is_named_by_its_row(tmp_path):
    rows = _rows(1000)
    rows[700, 1] = np.nan
    src = tmp_path / "in.npy"
    np.save(src, rows)
    with pytest.raises(cv.ConvertError, match=r"in\.npy: row 701: euler must be finite"):
        cs.convert_file(src, tmp_path / "out.npy", OPTIONS, chunk_rows=128)
    assert not (tmp_path / "out.npy").exists()
    # huge finite values overflow the quick sum, and are still converted
    big = np.full((3, 3), 1e308)
    assert cv.first_nonfinite_row(big) is None
    assert cv.first_nonfinite_row(np.vstack([big, [[0, np.inf, 0]]])) == 3


@pytest.mark.parametrize(
    ("text", "plain"),
    [
        (b"1,2,3\n4,5,6\n7,8,9\n", True),
        (b"1,2,3\n#,5,6\n7,8,9\n", False),
        (b"1,2,3\n\n4,5,6\n", False),
        (b"1,2,3\r\n\r\n4,5,6\r\n", False),
        (b"1,2,3\n 4,5,6\n", False),
        (b"1,2,3\r\n4,5,6\r\n7,8,9", True),
    ],
)
@pytest.mark.parametrize("block_size", [1, 2, 5, 6, 7, 1 << 24])
def test_the_scan_sees_every_line_break_whatever_the_blocks(tmp_path, text, plain, block_size):
    """Comments, blank and indented lines are found where a block ends after the line
    break, too (the seam between two blocks)."""
    src = tmp_path / "in.csv"
    src.write_bytes(text)
    lines, got_plain, first = cs._scan(src, block_size)
    assert got_plain is plain
    assert lines == len(text.splitlines())
    assert first == text.split(b"\n", 1)[0].decode().strip()


def test_a_write_that_fails_in_the_background_is_an_error_and_leaves_no_file(tmp_path, monkeypatch):
    pytest.importorskip("pyarrow")
    calls = []

    def full_disk(self, text):
        calls.append(len(text))
        if len(calls) == 3:
            raise OSError(28, "No space left on device")
        self.file.write(text)

    monkeypatch.setattr(cs._ArrowSink, "put", full_disk)
    src = tmp_path / "in.npy"
    np.save(src, _rows(2000))
    dest = tmp_path / "out.csv"
    with pytest.raises(cv.ConvertError, match=r"out\.csv: cannot write: No space left"):
        cs.convert_file(src, dest, OPTIONS, chunk_rows=100)
    assert not dest.exists() and not list(tmp_path.glob(".out.csv*"))


# ------------------------------------------------------------------ 4x4 rows, streamed
def _trs(n: int, seed: int = 1) -> np.ndarray:
    """n affine 4x4 matrices by rows (translation, rotation, scale, a little shear)."""
    import armillary as am

    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        q = am.Quaternion.euler(*rng.uniform(-170, 170, 3))
        m = np.asarray(am.Matrix4x4.trs(rng.normal(size=3), q, rng.uniform(0.5, 2, 3)))
        h = np.eye(4)
        h[0, 1:3] = rng.normal(size=2) * 0.1
        out.append((m @ h).ravel())
    return np.array(out)


@pytest.mark.parametrize("form", ["csv", "txt", "npy", "npy44"])
def test_streamed_4x4_rows_match_in_memory(tmp_path, form):
    rows = _trs(50)
    src = tmp_path / ("m.npy" if form.startswith("npy") else f"m.{form}")
    if form == "npy44":
        np.save(src, rows.reshape(-1, 4, 4))
    elif form == "npy":
        np.save(src, rows)
    elif form == "csv":  # one delimiter, no comments: pyarrow's reader
        src.write_text("\n".join(",".join(repr(float(x)) for x in r) for r in rows) + "\n")
    else:  # comments and spaces: the line parser
        src.write_text(
            "# 4x4\n" + "\n".join(" ".join(repr(float(x)) for x in r) for r in rows) + "\n"
        )
    opts = dict(OPTIONS, kind="matrix", outputs=["quat", "matrix4"])
    dest = tmp_path / "out.csv"
    assert cs.convert_file(src, dest, opts, chunk_rows=16) == 50
    want_cols, want = cv.convert_rows(
        "matrix", rows, **{k: v for k, v in opts.items() if k != "kind"}
    )
    assert dest.read_text().splitlines()[0] == ",".join(want_cols)
    assert want_cols[:9] == list(cv.TRS_COLUMNS)
    np.testing.assert_array_equal(np.loadtxt(dest, delimiter=",", skiprows=1), want + 0.0)


def test_streamed_bad_4x4_row_names_its_line(tmp_path, capsys):
    rows = _trs(40)
    rows[33, 12:] = [0, 0, 0.5, 1]  # projective
    src = tmp_path / "m.csv"
    src.write_text("\n".join(",".join(repr(float(x)) for x in r) for r in rows) + "\n")
    with pytest.raises(cv.ConvertError, match=r"m\.csv: line 34: matrix: a projective matrix"):
        cs.convert_file(src, tmp_path / "o.npy", dict(OPTIONS, kind="matrix"), chunk_rows=8)
    assert not (tmp_path / "o.npy").exists()
    rows[33, 12:] = [0, 0, 0, 1]
    rows[20, :12] = 0  # singular
    np.save(tmp_path / "m.npy", rows)
    code = main(["convert", "matrix", "--file", str(tmp_path / "m.npy"), "--quiet"])
    err = capsys.readouterr().err
    assert code != 0 and "m.npy: row 21: matrix: the 3x3 block is singular" in err
