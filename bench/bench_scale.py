"""Benchmark of armillary beyond one array in memory (not a test; run by hand):

    PYTHONPATH=python .venv/bin/python bench/bench_scale.py [--rows 100000000] [--dir /tmp]

(a) ``armillary convert --file`` (streamed, chunk by chunk) of an Euler → quaternion
    ``.npy`` of ``--rows`` rows against the in-memory path (``np.load``, one
    ``batch.unity_euler_to_quat`` call, ``np.save``), each in a fresh process, with its
    peak resident memory (VmHWM);
(b) a compute-heavy batch function (``quat_to_euler``) on a dask array on a
    ``LocalCluster`` of 1 to ``--max-workers`` single-threaded worker processes, and a
    chart of throughput against the worker count (``--chart docs/images/scaling.png``);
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


def _dask_seconds(rows: int, workers: int, kernel_threads: int | None) -> float:
    """Best of three: seconds of ``quat_to_euler`` over ``rows`` quaternions (made on the
    workers, 16 chunks) on a LocalCluster of ``workers`` processes of one dask thread each;
    ``kernel_threads`` caps each process's rayon pool (None: all cores)."""
    import dask.array as da
    from distributed import Client, LocalCluster

    from armillary import batch

    env = {} if kernel_threads is None else {"RAYON_NUM_THREADS": str(kernel_threads)}
    with (
        LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            env=env,
        ) as cluster,
        Client(cluster) as client,
    ):
        q = da.random.default_rng(1).normal(size=(rows, 4), chunks=(rows // 16, 4))
        qq = client.persist(q / da.linalg.norm(q, axis=1, keepdims=True))
        client.compute(batch.quat_to_euler(qq, "ZXY").sum()).result()  # warm-up
        best = float("inf")
        for _ in range(3):
            t0 = time.perf_counter()
            client.compute(batch.quat_to_euler(qq, "ZXY").sum()).result()
            best = min(best, time.perf_counter() - t0)
    return best


def dask_workers(rows: int, max_workers: int = 4, chart: Path | None = None) -> None:
    """(b): throughput against the number of worker processes.

    Each worker is one process with one dask thread and a one-thread kernel pool
    (``RAYON_NUM_THREADS=1``), so that a worker is one core's worth of work, as on a
    cluster where each worker is given its share of a node. For comparison, one worker
    whose kernels use every core (the default).
    """
    counts = list(range(1, max_workers + 1))
    seconds = {w: _dask_seconds(rows, w, kernel_threads=1) for w in counts}
    default = _dask_seconds(rows, 1, kernel_threads=None)
    for w in counts:
        print(
            f"(b) quat_to_euler of {rows:.3g} rows, {w} single-threaded worker(s): "
            f"{seconds[w]:.2f} s, {rows / seconds[w] / 1e6:.1f} M rows/s, "
            f"{seconds[1] / seconds[w]:.2f}x one worker"
        )
    print(
        f"(b) one worker, kernels on all {os.cpu_count()} cores: {default:.2f} s, "
        f"{rows / default / 1e6:.1f} M rows/s"
    )
    if chart is not None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 3.6), dpi=100, layout="constrained")
        ax.plot(counts, [rows / seconds[w] / 1e6 for w in counts], "o-", label="measured")
        ideal = [min(w, os.cpu_count() or 1) * rows / seconds[1] / 1e6 for w in counts]
        ax.plot(counts, ideal, "--", color="grey", label=f"linear up to {os.cpu_count()} cores")
        ax.axhline(rows / default / 1e6, color="C1", ls=":", label="1 worker, kernels on all cores")
        ax.set(xlabel="worker processes (one thread each)", ylabel="M rows/s", xticks=counts)
        ax.set_title(f"batch.quat_to_euler on dask, {rows:.3g} rows, {os.cpu_count()} cores")
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=8)
        fig.savefig(chart, dpi=200)
        print(f"(b) chart: {chart}")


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
    ap.add_argument("--max-workers", type=int, default=4, help="(b) from 1 to this many workers")
    ap.add_argument("--chart", type=Path, default=None, help="(b): write the chart (PNG) here")
    args = ap.parse_args()
    print(f"load average at start: {os.getloadavg()}")
    if not args.only_dask:
        with tempfile.TemporaryDirectory(dir=args.dir) as d:
            out_of_core(args.rows, Path(d))
            csv_to_csv(Path(d))
    dask_workers(args.dask_rows, args.max_workers, args.chart)


if __name__ == "__main__":
    main()
