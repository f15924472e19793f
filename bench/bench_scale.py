"""Benchmark of armillary beyond one array in memory (not a test; run by hand):

    PYTHONPATH=python .venv/bin/python bench/bench_scale.py [--rows 100000000] [--dir /tmp]

(a) ``armillary convert --file`` (streamed, chunk by chunk) of an Euler → quaternion
    ``.npy`` of ``--rows`` rows against the in-memory path (``np.load``, one
    ``batch.unity_euler_to_quat`` call, ``np.save``), each in a fresh process, with its
    peak resident memory (VmHWM);
(b) a compute-heavy batch function (``quat_to_euler``) on a dask array on a
    ``LocalCluster`` of 1 and of 2 worker processes (one thread each);
(c) CSV → CSV of 10⁶ rows end to end (the command, as a user runs it).

Prints one line per measurement; docs/performance.md records a run.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ENV = {**os.environ}


def _child(code: str, *args: str) -> tuple[float, float]:
    """Seconds and peak resident MB of ``code`` run in a fresh interpreter."""
    script = (
        "import sys, time\n"
        "t0 = time.perf_counter()\n" + code + "\n"
        "dt = time.perf_counter() - t0\n"
        "hwm = [l for l in open('/proc/self/status') if l.startswith('VmHWM')][0]\n"
        "print(dt, int(hwm.split()[1]) / 1024)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", script, *args], capture_output=True, text=True, check=True, env=ENV
    )
    dt, mb = out.stdout.split()[-2:]
    return float(dt), float(mb)


def _write_rows(path: Path, rows: int, chunk: int = 1 << 22) -> None:
    """A (rows, 3) float64 .npy of Euler angles, written a chunk at a time."""
    from numpy.lib import format as npf

    rng = np.random.default_rng(0)
    with path.open("wb") as f:
        npf.write_array_header_1_0(f, {"descr": "<f8", "fortran_order": False, "shape": (rows, 3)})
        for start in range(0, rows, chunk):
            n = min(chunk, rows - start)
            f.write(rng.uniform(-180, 180, size=(n, 3)).tobytes())


def out_of_core(rows: int, where: Path) -> None:
    src = where / "euler.npy"
    _write_rows(src, rows)
    mb_in = src.stat().st_size / 1e6
    streamed = (
        "from armillary import cli_stream\n"
        "cli_stream.convert_file(sys.argv[1], sys.argv[2], "
        "{'kind': 'euler', 'seq': 'unity', 'outputs': ['quat']})"
    )
    in_memory = (
        "import numpy as np\nfrom armillary import batch\n"
        "np.save(sys.argv[2], batch.unity_euler_to_quat(np.load(sys.argv[1])))"
    )
    for name, code in (("streamed", streamed), ("in memory", in_memory)):
        dst = where / "quat.npy"
        try:
            dt, mb = _child(code, str(src), str(dst))
        except subprocess.CalledProcessError as e:
            print(f"(a) {name}: failed ({e.stderr.strip().splitlines()[-1]})")
            continue
        finally:
            dst.unlink(missing_ok=True)
        print(
            f"(a) {name}: {rows:.3g} rows ({mb_in:.0f} MB in) in {dt:.2f} s, "
            f"{rows / dt / 1e6:.1f} M rows/s, peak RSS {mb:.0f} MB"
        )
    src.unlink()


def dask_workers(rows: int) -> None:
    import dask.array as da
    from distributed import Client, LocalCluster

    from armillary import batch

    q = da.random.default_rng(1).normal(size=(rows, 4), chunks=(rows // 16, 4))
    q = (q / da.linalg.norm(q, axis=1, keepdims=True)).persist()
    times = {}
    for workers in (1, 2):
        with (
            LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
            ) as cluster,
            Client(cluster) as client,
        ):
            qq = client.persist(q)
            client.compute(batch.quat_to_euler(qq, "ZXY").sum()).result()  # warm-up
            t0 = time.perf_counter()
            client.compute(batch.quat_to_euler(qq, "ZXY").sum()).result()
            times[workers] = time.perf_counter() - t0
        print(
            f"(b) quat_to_euler of {rows:.3g} rows on {workers} worker(s): {times[workers]:.2f} s"
        )
    print(f"(b) 2 workers / 1 worker: {times[1] / times[2]:.2f}x")


def csv_to_csv(where: Path, rows: int = 1_000_000) -> None:
    src, dst = where / "euler.csv", where / "quat.csv"
    a = np.random.default_rng(2).uniform(-180, 180, size=(rows, 3))
    np.savetxt(src, a, delimiter=",", header="x,y,z", comments="", fmt="%.17g")
    cmd = [sys.executable, "-m", "armillary.cli", "convert", "euler", "--file", str(src),
           "--output", str(dst), "--to", "quat"]  # fmt: skip
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, env=ENV)
    dt = time.perf_counter() - t0
    print(f"(c) CSV -> CSV of {rows:.0e} rows (--to quat), the whole command: {dt:.2f} s")
    src.unlink()
    dst.unlink()


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", type=int, default=10**8, help="rows of (a)")
    ap.add_argument("--dask-rows", type=int, default=10**7, help="rows of (b)")
    ap.add_argument("--dir", default=None, help="where the files go (default: a temp dir)")
    ap.add_argument("--only-dask", action="store_true", help="only (b)")
    args = ap.parse_args()
    print(f"load average at start: {os.getloadavg()}")
    if not args.only_dask:
        with tempfile.TemporaryDirectory(dir=args.dir) as d:
            out_of_core(args.rows, Path(d))
            csv_to_csv(Path(d))
    dask_workers(args.dask_rows)


if __name__ == "__main__":
    main()
