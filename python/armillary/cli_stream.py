"""``armillary convert --file``, streamed: files of any size in bounded memory.

A source yields chunks of rows (:class:`NpySource`: a ``.npy`` read with plain reads;
:class:`CsvSource`: CSV read by pyarrow's streaming reader, or line by line where the file
has comments or blank lines, so that every error names its true line), the chunks are
converted by :func:`armillary.cli_convert.convert_rows` (in this process, or on a
``dask.distributed`` cluster, a bounded number of chunks at a time), and a sink writes
them in order (:func:`open_sink`: ``.npy`` through a header rewritten at the end, CSV by
pyarrow's writer, ``.parquet``, ``.json``, or CSV on standard output). Memory holds a few
chunks, whatever the file's size. A progress line with rows/s and the time left is shown
on a terminal (standard error), never when it is piped.
"""

from __future__ import annotations

import json
import os
import re
import sys
import time
from collections import deque
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import IO, Any

import numpy as np
import numpy.typing as npt

from armillary import cli_convert as cv

__all__ = [
    "CHUNK_ROWS",
    "OUTPUT_SUFFIXES",
    "CsvSource",
    "NpySource",
    "Progress",
    "convert_file",
    "open_sink",
    "open_source",
]

CHUNK_ROWS = 1 << 16
"""Rows converted at a time (a few MiB per chunk)."""

OUTPUT_SUFFIXES = cv.OUTPUT_SUFFIXES
"""The output files :func:`open_sink` writes, by suffix (``armillary.cli_convert``'s list)."""

Chunk = tuple[npt.NDArray[np.float64], Sequence[int]]
"""Rows ``(m, k)`` and the 1-based line (CSV) or row (NPY) number of each."""


# ------------------------------------------------------------------ sources


class NpySource:
    r"""The rows of a ``.npy`` file: ``(n, k)``, or ``(n, 3, 3)`` / ``(n, 4, 4)`` for
    matrices, read a chunk at a time with plain reads (not a memory map, whose pages
    would stay resident as the file is read through); a Fortran-ordered array is
    memory-mapped instead.

    Examples
    --------
    >>> import numpy as np, pathlib, tempfile
    >>> from armillary.cli_stream import NpySource
    >>> tmp = tempfile.TemporaryDirectory(); path = pathlib.Path(tmp.name, "angles.npy")
    >>> np.save(path, np.array([[0.0, 90, 0], [30, 0, 0], [0, 0, 45]]))
    >>> src = NpySource(path, "euler")
    >>> src.shape, [(len(r), list(n)) for r, n in src.chunks(2)]; tmp.cleanup()
    ((3, 3), [(2, [1, 2]), (1, [3])])
    """

    def __init__(self, path: Path, kind: str) -> None:
        try:
            with path.open("rb") as f:
                version = np.lib.format.read_magic(f)
                read_header = (
                    np.lib.format.read_array_header_1_0
                    if version == (1, 0)
                    else np.lib.format.read_array_header_2_0
                )
                shape, fortran, dtype = read_header(f)
                self.offset = f.tell()
        except (ValueError, OSError) as e:
            raise cv.ConvertError(f"{path}: not a readable .npy file ({e})") from None
        if not np.issubdtype(dtype, np.number):
            raise cv.ConvertError(f"{path}: the array holds {dtype}, not numbers")
        if len(shape) == 3:
            shape = (shape[0], shape[1] * shape[2])
        counts = cv.row_columns(kind)
        if len(shape) != 2 or shape[1] not in counts:
            want = " or ".join(str(n) for n in counts)
            raise cv.ConvertError(f"{path}: {kind} rows need {want} columns, array has {shape}")
        self.path, self.shape, self.dtype, self.fortran = path, shape, dtype, fortran
        self.total: int | None = shape[0]

    def _blocks(self, rows: int) -> Iterator[npt.NDArray[Any]]:
        n, k = self.shape
        if self.fortran:
            a = np.load(self.path, mmap_mode="r", allow_pickle=False).reshape(n, k)
            for start in range(0, n, rows):
                yield a[start : start + rows]
            return
        with self.path.open("rb") as f:
            f.seek(self.offset)
            for start in range(0, n, rows):
                m = min(rows, n - start)
                block = np.fromfile(f, dtype=self.dtype, count=m * k)
                if block.size != m * k:
                    raise cv.ConvertError(f"{self.path}: the file ends before row {start + 1}")
                yield block.reshape(m, k)

    def chunks(self, rows: int) -> Iterator[Chunk]:
        # NaN and infinities are found by convert_rows, which names the row ("row N")
        start = 0
        for block in self._blocks(rows):
            part = np.asarray(block, dtype=np.float64)
            yield part, range(start + 1, start + len(part) + 1)
            start += len(part)


_DELIMITERS = (",", ";", "\t")


class CsvSource:
    r"""The rows of a CSV/text file: numbers separated by ``,``, ``;``, tabs or white space;
    an optional first line of column names; ``#`` comments and blank lines.

    A file without comments or blank lines, with one delimiter (``,``, ``;`` or a tab), is
    read by pyarrow's streaming CSV reader (fast); any other by the line parser of
    :func:`armillary.cli_convert.read_rows`, one chunk at a time. Either way every row's
    line number is exact.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from armillary.cli_stream import CsvSource
    >>> tmp = tempfile.TemporaryDirectory(); path = pathlib.Path(tmp.name, "quats.csv")
    >>> _ = path.write_text("qx,qy,qz,qw\n0,0,0,1\n0,1,0,0\n")
    >>> src = CsvSource(path, "quat")
    >>> src.header, src.total, [list(n) for _, n in src.chunks(10)]; tmp.cleanup()
    (True, 2, [[2, 3]])
    """

    def __init__(self, path: Path, kind: str) -> None:
        self.path = path
        self.kind = kind
        self.counts = cv.row_columns(kind)
        lines, plain, first = _scan(path)
        self.header = first is not None and all(cv._HEADER.match(p) for p in _fields(first) if p)
        self.delimiter = _delimiter(first) if first is not None else None
        self.fast = plain and self.delimiter is not None
        self.total: int | None = (lines - int(self.header)) if plain else None

    def chunks(self, rows: int) -> Iterator[Chunk]:
        if self.fast:
            try:
                import pyarrow  # noqa: F401
            except ImportError:  # pyarrow is optional: the line parser reads every file
                self.fast = False
        if self.fast:
            yield from self._arrow_chunks(rows)
        else:
            yield from self._line_chunks(rows)

    def _arrow_chunks(self, rows: int) -> Iterator[Chunk]:
        import pyarrow as pa
        import pyarrow.csv as pc

        first_line = 1 + int(self.header)
        with self.path.open("rb") as f:
            head = f.readline()
            if self.header:
                head = f.readline()
        width = len([p for p in _fields(head.decode("utf-8", "replace")) if p])
        if width not in self.counts:
            want = " or ".join(str(c) for c in self.counts)
            raise cv.ConvertError(
                f"{self.path}: line {first_line}: {self.kind} needs {want} numbers, got {width}"
            )
        names = [f"c{i}" for i in range(width)]
        done = 0
        buffered: list[npt.NDArray[np.float64]] = []
        count = 0
        try:
            reader = pc.open_csv(
                self.path,
                read_options=pc.ReadOptions(
                    column_names=names, skip_rows=int(self.header), block_size=1 << 22
                ),
                parse_options=pc.ParseOptions(delimiter=self.delimiter),
                convert_options=pc.ConvertOptions(column_types={n: pa.float64() for n in names}),
            )
            for batch in reader:
                block = np.column_stack([batch.column(i).to_numpy() for i in range(width)])
                buffered.append(block)
                count += len(block)
                while count >= rows:
                    part, buffered, count = _take(buffered, rows)
                    yield part, range(first_line + done, first_line + done + rows)
                    done += rows
        except (pa.ArrowInvalid, ValueError):
            # pyarrow's message does not always name the line: the line parser reads on
            # from the rows already converted and stops at the bad line with its number
            yield from self._line_chunks(rows, skip=done)
            return
        if count:
            part, _, _ = _take(buffered, count)
            yield part, range(first_line + done, first_line + done + count)

    def _line_chunks(self, rows: int, skip: int = 0) -> Iterator[Chunk]:
        """Chunks by the line parser, after the first ``skip`` rows (parsed, not yielded)."""
        vals: list[list[float]] = []
        nums: list[int] = []
        width: int | None = None
        header_allowed = True
        with self.path.open(encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                s = line.strip()
                if not s or s.startswith("#"):
                    continue
                fields = [p for p in _fields(s) if p]
                if header_allowed and all(cv._HEADER.match(p) for p in fields):
                    header_allowed = False
                    continue
                header_allowed = False
                try:
                    row = cv.parse_numbers(fields, what="value")
                except cv.ConvertError as e:
                    raise cv.ConvertError(f"{self.path}: line {n}: {e}") from None
                if len(row) not in self.counts or (width is not None and len(row) != width):
                    want = (
                        str(width)
                        if width is not None
                        else " or ".join(str(c) for c in self.counts)
                    )
                    raise cv.ConvertError(
                        f"{self.path}: line {n}: {self.kind} needs {want} numbers, got {len(row)}"
                    )
                width = len(row)
                if skip:
                    skip -= 1
                    continue
                vals.append(row)
                nums.append(n)
                if len(vals) == rows:
                    yield np.asarray(vals, dtype=np.float64), nums
                    vals, nums = [], []
        if vals:
            yield np.asarray(vals, dtype=np.float64), nums
        elif width is None:
            raise cv.ConvertError(f"{self.path}: no rows of numbers")


def _fields(line: str) -> list[str]:
    return re.split(r"[,;\s]+", line.strip())


def _delimiter(line: str) -> str | None:
    """The one delimiter of a line (``,``, ``;`` or a tab, and no spaces), else None."""
    found = [d for d in _DELIMITERS if d in line]
    if len(found) != 1 or (found[0] != "\t" and " " in line.strip()):
        return None
    return found[0]


#: What may follow a line break in a "plain" file: not a blank line (LF or CRLF), a
#: ``#`` comment or an indented line.
_NOT_AFTER_BREAK = np.frombuffer(b"\n\r# ", dtype=np.uint8)


def _scan(path: Path, block_size: int = 1 << 24) -> tuple[int, bool, str | None]:
    """``(lines, plain, first line)``: the number of lines, whether the file has no
    comments, no blank lines and no indented lines (a vectorised byte scan: the line
    breaks found with NumPy, then the byte after each), and its first line."""
    lines = 0
    plain = True
    first: str | None = None
    last = b"\n"
    with path.open("rb") as f:
        head = f.readline()
        first = head.decode("utf-8", "replace").strip() if head else None
        f.seek(0)
        while block := f.read(block_size):
            a = np.frombuffer(block, dtype=np.uint8)
            breaks = np.flatnonzero(a == 10)
            lines += breaks.size
            if plain:
                after = a[breaks[breaks + 1 < a.size] + 1]
                seam = last == b"\n" and block[0] in _NOT_AFTER_BREAK
                plain = not (seam or np.isin(after, _NOT_AFTER_BREAK).any())
            last = block[-1:]
    if last != b"\n" and first is not None:
        lines += 1  # a last line without a newline
    return lines, plain, first


def _take(
    blocks: list[npt.NDArray[np.float64]], rows: int
) -> tuple[npt.NDArray[np.float64], list[npt.NDArray[np.float64]], int]:
    """The first ``rows`` rows of ``blocks``, and the rest."""
    whole = np.concatenate(blocks) if len(blocks) > 1 else blocks[0]
    rest = whole[rows:]
    return whole[:rows], ([rest] if len(rest) else []), len(rest)


def open_source(path: str | Path, kind: str) -> NpySource | CsvSource:
    r"""The rows of ``path`` (``.npy``: :class:`NpySource`; anything else: CSV/text).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from armillary.cli_stream import open_source
    >>> tmp = tempfile.TemporaryDirectory(); path = pathlib.Path(tmp.name, "rotvecs.txt")
    >>> _ = path.write_text("0 0 1.5\n0 3.1 0\n")
    >>> src = open_source(path, "rotvec")
    >>> type(src).__name__, next(src.chunks(10))[0]; tmp.cleanup()
    ('CsvSource', array([[0. , 0. , 1.5],
           [0. , 3.1, 0. ]]))
    """
    path = Path(path)
    if not path.exists():
        raise cv.ConvertError(f"{path}: no such file")
    if path.suffix.lower() == ".npy":
        return NpySource(path, kind)
    return CsvSource(path, kind)


# ------------------------------------------------------------------ sinks


class _NpySink:
    """A ``.npy`` file written chunk by chunk: a header for the largest shape first, of
    the same length as the final one, rewritten with the real row count at the end."""

    def __init__(self, path: Path, cols: Sequence[str]) -> None:
        self.path, self.k, self.n = path, len(cols), 0
        self.f = path.open("wb")
        self.f.write(self._header(10**15))

    def _header(self, n: int) -> bytes:
        d = repr({"descr": "<f8", "fortran_order": False, "shape": (n, self.k)})
        text = d.ljust(128 - 10 - 1) + "\n"  # magic (6) + version (2) + length (2)
        return b"\x93NUMPY\x01\x00" + len(text).to_bytes(2, "little") + text.encode("latin1")

    def write(self, rows: npt.NDArray[np.float64]) -> None:
        np.ascontiguousarray(rows, dtype="<f8").tofile(self.f)
        self.n += len(rows)

    def close(self) -> None:
        self.f.seek(0)
        self.f.write(self._header(self.n))
        self.f.close()


class _ArrowSink:
    """CSV (pyarrow's writer: shortest round-trip numbers) or Parquet, chunk by chunk."""

    def __init__(self, dest: Path | IO[bytes], cols: Sequence[str], parquet: bool) -> None:
        import pyarrow as pa

        self.pa, self.cols, self.parquet = pa, list(cols), parquet
        schema = pa.schema([(c, pa.float64()) for c in cols])
        if parquet:
            import pyarrow.parquet as pq

            self.writer: Any = pq.ParquetWriter(dest, schema)
        else:
            import pyarrow.csv as pc

            # the header as cli_convert writes it (pyarrow would quote the names)
            self.own = isinstance(dest, Path)
            self.file = dest.open("wb") if isinstance(dest, Path) else dest
            self.file.write((",".join(cols) + "\n").encode())
            self.options = pc.WriteOptions(include_header=False, quoting_style="none")
            self.writer = pc.CSVWriter(self.file, schema, write_options=self.options)

    def _batch(self, rows: npt.NDArray[np.float64]) -> Any:
        arrays = [self.pa.array(rows[:, i]) for i in range(rows.shape[1])]
        return self.pa.record_batch(arrays, names=self.cols)

    def write(self, rows: npt.NDArray[np.float64]) -> None:
        self.writer.write(self._batch(rows))

    def encode(self, rows: npt.NDArray[np.float64]) -> bytes:
        """The CSV text of ``rows``, formatted apart from the file, so that chunks can be
        formatted in parallel (:class:`_Background`) and written in order by :meth:`put`.
        CSV only: Parquet's writer holds state across chunks, so :class:`_Background`
        gives Parquet chunks to :meth:`write`, in order."""
        import pyarrow.csv as pc

        out = self.pa.BufferOutputStream()
        pc.write_csv(self._batch(rows), out, write_options=self.options)
        return out.getvalue().to_pybytes()

    def put(self, text: bytes) -> None:
        self.file.write(text)

    def close(self) -> None:
        self.writer.close()
        f = getattr(self, "file", None)
        if f is not None:
            f.flush()
            if self.own:
                f.close()


class _TextSink:
    """JSON (a list of objects) or CSV text (numbers rounded to ``digits`` decimals when
    given: printed output), chunk by chunk."""

    def __init__(
        self, f: IO[str], cols: Sequence[str], as_json: bool, own: bool, digits: int | None = None
    ) -> None:
        self.f, self.cols, self.json, self.own, self.first = f, list(cols), as_json, own, True
        self.digits = digits
        if as_json:
            f.write("[")
        else:
            f.write(",".join(cols) + "\n")

    def write(self, rows: npt.NDArray[np.float64]) -> None:
        if self.json:
            for r in rows:
                self.f.write(
                    ("" if self.first else ",") + json.dumps(dict(zip(self.cols, map(float, r))))
                )
                self.first = False
        elif self.digits is not None:
            d = self.digits
            self.f.write("".join(",".join(cv._short(x, d) for x in r) + "\n" for r in rows))
        else:
            self.f.write("".join(",".join(repr(float(x)) for x in r) + "\n" for r in rows))

    def close(self) -> None:
        if self.json:
            self.f.write("]\n")
        self.f.flush()
        if self.own:
            self.f.close()


def open_sink(
    dest: str | Path | None,
    cols: Sequence[str],
    as_json: bool = False,
    digits: int | None = None,
    write_to: str | Path | None = None,
) -> Any:
    r"""A writer of converted rows to ``dest`` (by suffix: ``.npy``, ``.csv``/``.txt``,
    ``.parquet``, ``.json``), or, for None, to standard output: CSV with the numbers rounded
    to ``digits`` decimals (exact when None), or JSON with ``as_json``. Files hold the exact
    values written (a sink keeps a negative zero: :func:`convert_file` makes every ``-0.0``
    a ``0.0`` before writing). ``write_to``: the file to write, when not ``dest`` itself (a
    temporary name, renamed to ``dest`` when complete).

    Raises
    ------
    ConvertError
        For another suffix, listing the supported ones; for ``.parquet`` without pyarrow.

    Examples
    --------
    >>> import numpy as np, tempfile
    >>> from pathlib import Path
    >>> from armillary.cli_stream import open_sink
    >>> tmp = tempfile.TemporaryDirectory(); path = Path(tmp.name, "out.json")
    >>> sink = open_sink(path, ["rx", "ry", "rz"]); sink.write(np.array([[0.0, 0.5, 1.5]]))
    >>> sink.close(); path.read_text(); tmp.cleanup()
    '[{"rx": 0.0, "ry": 0.5, "rz": 1.5}]\n'
    """
    try:
        import pyarrow  # noqa: F401

        arrow = True
    except ImportError:
        arrow = False
    if dest is None:
        if as_json or digits is not None or not arrow:
            return _TextSink(sys.stdout, cols, as_json, own=False, digits=digits)
        return _ArrowSink(sys.stdout.buffer, cols, parquet=False)
    cv.check_output(dest)
    suffix = Path(dest).suffix.lower()
    path = Path(write_to if write_to is not None else dest)
    if suffix == ".npy":
        return _NpySink(path, cols)
    if suffix == ".parquet":
        if not arrow:
            raise cv.ConvertError(f"{dest}: writing Parquet needs pyarrow (pip install pyarrow)")
        return _ArrowSink(path, cols, parquet=True)
    if suffix == ".json" or as_json:
        return _TextSink(path.open("w", encoding="utf-8"), cols, True, own=True)
    if arrow:
        return _ArrowSink(path, cols, parquet=False)
    return _TextSink(path.open("w", encoding="utf-8"), cols, False, own=True)


class _Background:
    """A sink whose work runs beside the reading and converting of the next chunks.

    pyarrow's CSV formatting, file writes and the kernels all release the GIL, so they
    overlap. A sink with an ``encode`` method (CSV by pyarrow) has its chunks formatted by
    two threads and the text written in order by ``put``; any other sink's ``write`` runs
    in order on one thread. At most ``depth`` chunks wait; an error is raised by the next
    :meth:`write` or by :meth:`close`.
    """

    def __init__(self, sink: Any, depth: int = 3) -> None:
        from concurrent.futures import ThreadPoolExecutor

        probe = getattr(sink, "encode", None)
        self.encode = probe if probe is not None and not getattr(sink, "parquet", False) else None
        self.sink, self.depth = sink, depth
        workers = 2 if self.encode is not None else 1
        self.pool = ThreadPoolExecutor(workers, thread_name_prefix="armillary-sink")
        self.pending: deque[Any] = deque()
        self.closed = False

    def _finish_one(self) -> None:
        done = self.pending.popleft().result()
        if self.encode is not None:
            self.sink.put(done)

    def write(self, rows: npt.NDArray[np.float64]) -> None:
        while len(self.pending) >= self.depth:
            self._finish_one()
        work = self.encode if self.encode is not None else self.sink.write
        self.pending.append(self.pool.submit(work, rows))

    def close(self) -> None:
        if self.closed:
            return
        self.closed = True
        try:
            while self.pending:
                self._finish_one()
        finally:
            for f in self.pending:
                f.cancel()
            self.pool.shutdown(wait=True)
            self.sink.close()


# ------------------------------------------------------------------ progress


class Progress:
    """``convert: 1.2M/10.0M rows (12%), 3.4M rows/s, 0:00:03 left`` on standard error,
    rewritten in place; nothing unless ``stream`` is a terminal (or ``force``).

    Examples
    --------
    >>> import io
    >>> from armillary.cli_stream import Progress
    >>> p = Progress(total=4_000_000, stream=io.StringIO()); p(1_000_000)
    >>> p.on, p.text()          # a StringIO is not a terminal: nothing is written
    (False, 'convert: 1.0M/4.0M rows (25%), ... rows/s, ... left')
    """

    def __init__(self, total: int | None, stream: IO[str] | None = None, force: bool = False):
        self.stream = stream if stream is not None else sys.stderr
        self.on = force or self.stream.isatty()
        self.total, self.done, self.start, self.last = total, 0, time.monotonic(), 0.0

    def __call__(self, rows: int) -> None:
        self.done += rows
        now = time.monotonic()
        if not self.on or now - self.last < 0.2:
            return
        self.last = now
        self.stream.write("\r" + self.text(now) + " ")
        self.stream.flush()

    def text(self, now: float | None = None) -> str:
        now = time.monotonic() if now is None else now
        rate = self.done / max(now - self.start, 1e-9)
        line = f"convert: {_si(self.done)}"
        if self.total:
            left = (self.total - self.done) / rate if rate > 0 else 0.0
            pct = 100 * self.done // self.total
            line += f"/{_si(self.total)} rows ({pct}%), {_si(rate)} rows/s, "
            line += f"{time.strftime('%H:%M:%S', time.gmtime(max(left, 0.0)))} left"
        else:
            line += f" rows, {_si(rate)} rows/s"
        return line

    def close(self) -> None:
        if self.on:
            self.stream.write("\r" + self.text() + "\n")
            self.stream.flush()


def _si(x: float) -> str:
    for unit, size in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if x >= size:
            return f"{x / size:.1f}{unit}"
    return f"{x:.0f}"


# ------------------------------------------------------------------ the pipeline


def _convert_chunk(
    options: dict[str, Any], rows: npt.NDArray[np.float64], lines: Sequence[int], where: str
) -> Any:
    """One task: ``convert_rows`` of one chunk (module level, so that it pickles)."""
    return cv.convert_rows(rows=rows, lines=lines, chunk=len(rows) or 1, where=where, **options)


def convert_file(
    src: str | Path,
    dest: str | Path | None,
    options: dict[str, Any],
    *,
    as_json: bool = False,
    chunk_rows: int = CHUNK_ROWS,
    progress: Progress | None = None,
    client: Any = None,
    in_flight: int | None = None,
    digits: int | None = None,
) -> int:
    r"""Convert every row of ``src`` into ``dest``, a chunk at a time; the number of rows.

    Parameters
    ----------
    src, dest : path
        As :func:`open_source` and :func:`open_sink` take them.
    options : dict
        :func:`armillary.cli_convert.convert_rows`'s keywords (``kind``, ``seq``,
        ``out_seq``, ``order``, ``degrees``, ``outputs``).
    digits : int, optional
        Decimals of CSV printed to standard output (files are exact).
    client : dask.distributed.Client, optional
        Convert the chunks on its workers, at most ``in_flight`` (default twice the
        workers' threads) at a time, written in order.

    Raises
    ------
    ConvertError
        Naming the file and the line (or row) of the first row that fails.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from armillary.cli_stream import convert_file
    >>> tmp = tempfile.TemporaryDirectory(); src = pathlib.Path(tmp.name, "angles.csv")
    >>> _ = src.write_text("0,0,90\n0,0,180\n")
    >>> convert_file(src, None, {"kind": "euler", "outputs": ["quat"]}, digits=4); tmp.cleanup()
    qx,qy,qz,qw
    0,0,0.7071,0.7071
    0,0,1,0
    2
    """
    cv.check_output(dest)  # before any work
    source = open_source(src, options["kind"])
    outputs = options.get("outputs", cv.OUTPUTS)
    out_seq = options.get("out_seq") or options.get("seq", "unity")
    # the columns of rows of the source's width (NPY: known now; CSV: known from the first
    # chunk, when the sink opens), so a file of 4x4 matrices gets its position/scale/shear
    width = getattr(source, "shape", (0, 0))[1]
    cols = cv.columns(options["kind"], width, outputs, out_seq)
    progress = progress if progress is not None else Progress(source.total)
    if progress.total is None:
        progress.total = source.total
    # written under a temporary name beside dest and renamed when complete: an error (a
    # bad row, a full disk, a worker lost for good) leaves no half-written file under dest
    final = None if dest is None else Path(dest)
    part = None if final is None else final.with_name(f".{final.name}.part")
    sink = None
    done = 0
    ok = False
    try:
        where = "row" if isinstance(source, NpySource) else "line"
        chunks = source.chunks(chunk_rows)
        for got_cols, res in _results(chunks, options, where, client, in_flight):
            if sink is None:  # opened once the first chunk converted: no output on an early error
                cols = got_cols
                sink = _Background(open_sink(dest, cols, as_json, digits, write_to=part))
            np.add(res, 0.0, out=res)  # IEEE 754: -0.0 + 0.0 = +0.0, every other value unchanged
            sink.write(res)
            progress(len(res))
            done += len(res)
        if sink is None:
            sink = open_sink(dest, cols, as_json, digits, write_to=part)
        sink.close()  # here, so that an error writing the last bytes is an error too
        sink = None
        ok = True
    except cv.ConvertError as e:
        text = str(e)
        raise cv.ConvertError(text if text.startswith(str(src)) else f"{src}: {text}") from None
    except OSError as e:  # e.g. the disk is full
        raise cv.ConvertError(f"{dest}: cannot write: {e.strerror or e}") from None
    finally:
        if sink is not None:  # after an error: close what is open, then drop it
            try:
                sink.close()
            except OSError:
                pass
        if part is not None and final is not None:
            if ok:
                os.replace(part, final)
            else:
                part.unlink(missing_ok=True)
        progress.close()
    return done


def _results(
    chunks: Iterator[Chunk],
    options: dict[str, Any],
    where: str,
    client: Any,
    in_flight: int | None,
) -> Iterator[Any]:
    if client is None:
        for rows, lines in chunks:
            yield _convert_chunk(options, rows, lines, where)
        return
    if in_flight is None:
        in_flight = max(2, 2 * sum(client.nthreads().values()))
    pending: deque[Any] = deque()
    for rows, lines in chunks:
        pending.append(client.submit(_convert_chunk, options, rows, lines, where, pure=False))
        if len(pending) >= in_flight:
            yield pending.popleft().result()
    while pending:
        yield pending.popleft().result()
