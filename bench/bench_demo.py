"""The demo server under a classroom's load: N browser tabs at once.

Starts ``armillary demo`` as its own process (the real server: its animation thread and
viser's websocket server), then connects N websocket clients that speak viser's
protocol the way a browser tab does (the ``viser-v<version>`` subprotocol, a first
camera message; every frame is decoded: 16-byte header, zstd-compressed msgpack, binary
buffers). Every client gets
its own demo (the Scene lab, animating) and counts the frames that move something
(``SetPositionMessage`` / ``SetOrientationMessage``). For each N it reports

* the per-client update rate (frames with a scene update per second: min, median, max);
* the server's CPU (cores busy, from ``/proc/PID/stat``) and resident memory, and the
  memory per client above the baseline;
* the server's memory after all N have disconnected, against the baseline.

Run it from the repository's root with the installed package::

    .venv/bin/python bench/bench_demo.py                 # N = 1, 10, 30, 60; 60 s each
    .venv/bin/python bench/bench_demo.py --clients 1 30 --seconds 20

This is a benchmark, not a test: it prints a table and asserts nothing. The results of a
run are in docs/performance.md ("The demo server").
"""

from __future__ import annotations

import argparse
import asyncio
import os
import socket
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass, field

import msgspec
import zstandard

from armillary.viewer.headless_tab import open_tab

MOVES = {"SetPositionMessage", "SetOrientationMessage"}


@dataclass
class Client:
    """One simulated tab's counters."""

    frames: int = 0
    moving_frames: int = 0
    bytes: int = 0
    first_move: float | None = None
    last_move: float | None = None
    errors: list[str] = field(default_factory=list)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _decode(frame: bytes, dctx: zstandard.ZstdDecompressor) -> list[str]:
    """The message types in one viser frame (the layout of viser's message producer)."""
    size = int.from_bytes(frame[:8], "little")
    csize = int.from_bytes(frame[8:16], "little")
    inner = dctx.decompress(frame[16 : 16 + csize], max_output_size=size)
    return [m.get("type", "?") for m in msgspec.msgpack.decode(inner)["messages"]]


async def _client(url: str, client: Client, stop: asyncio.Event, measure_from: float) -> None:
    dctx = zstandard.ZstdDecompressor()
    try:
        # a browser tab announces its camera first; viser counts a client as
        # connected (and builds its demo) on that first camera message
        async with await open_tab(url, compression=None) as ws:
            while not stop.is_set():
                try:
                    frame = await asyncio.wait_for(ws.recv(), timeout=0.5)
                except asyncio.TimeoutError:
                    continue
                now = time.perf_counter()
                if not isinstance(frame, bytes):
                    continue
                client.frames += 1
                client.bytes += len(frame)
                if now >= measure_from and MOVES.intersection(_decode(frame, dctx)):
                    client.moving_frames += 1
                    client.first_move = client.first_move or now
                    client.last_move = now
    except Exception as e:  # a benchmark reports, it does not stop
        client.errors.append(repr(e))


def _cpu_seconds(pid: int) -> float:
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _rss_mib(pid: int) -> float:
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


async def _round(url: str, pid: int, n: int, seconds: float, warmup: float) -> dict:
    stop = asyncio.Event()
    t0 = time.perf_counter()
    clients = [Client() for _ in range(n)]
    tasks = [asyncio.create_task(_client(url, c, stop, t0 + warmup + 0.05 * n)) for c in clients]
    await asyncio.sleep(warmup + 0.05 * n)  # connect and build every tab's demo
    cpu0, wall0 = _cpu_seconds(pid), time.perf_counter()
    await asyncio.sleep(seconds)
    cpu1, wall1 = _cpu_seconds(pid), time.perf_counter()
    rss = _rss_mib(pid)
    stop.set()
    await asyncio.gather(*tasks)
    rates = []
    for c in clients:
        span = (c.last_move - c.first_move) if c.first_move and c.last_move else 0.0
        rates.append((c.moving_frames - 1) / span if span > 0 else 0.0)
    return {
        "n": n,
        "rates": rates,
        "cores": (cpu1 - cpu0) / (wall1 - wall0),
        "rss": rss,
        "errors": sum(len(c.errors) for c in clients),
        "first_error": next((e for c in clients for e in c.errors), ""),
        "kib_per_s": sum(c.bytes for c in clients) / 1024.0 / (wall1 - t0) / n,
    }


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clients", type=int, nargs="+", default=[1, 10, 30, 60])
    ap.add_argument("--seconds", type=float, default=60.0, help="measured time per round")
    ap.add_argument("--warmup", type=float, default=3.0, help="seconds before measuring")
    args = ap.parse_args(argv)

    port = _free_port()
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    server = subprocess.Popen(
        [sys.executable, "-m", "armillary.cli", "demo", "--port", str(port)],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env=env,
    )
    try:
        for line in server.stdout:  # type: ignore[union-attr]
            if "armillary demo: open" in line:
                break
        url = f"ws://127.0.0.1:{port}"
        time.sleep(1.0)
        base = _rss_mib(server.pid)
        print(f"armillary demo server, pid {server.pid}; {os.cpu_count()} cores")
        print(f"baseline memory (no client): {base:.1f} MiB")
        print(
            "| clients | updates/s per client (min / median / max) | server CPU (cores) "
            "| server memory (MiB) | per client (MiB) | after all left (MiB) | KiB/s per client "
            "| errors |"
        )
        print("|---|---|---|---|---|---|---|---|")
        for n in args.clients:
            r = asyncio.run(_round(url, server.pid, n, args.seconds, args.warmup))
            time.sleep(3.0)  # the server drops the tabs' demos
            after = _rss_mib(server.pid)
            rates = r["rates"]
            print(
                f"| {n} | {min(rates):.1f} / {statistics.median(rates):.1f} / "
                f"{max(rates):.1f} | {r['cores']:.2f} | {r['rss']:.1f} | "
                f"{(r['rss'] - base) / n:.2f} | {after:.1f} | {r['kib_per_s']:.0f} "
                f"| {r['errors']} |",
                flush=True,
            )
            if r["first_error"]:
                print(f"  first client error: {r['first_error'][:300]}", flush=True)
    finally:
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()


if __name__ == "__main__":
    main()
