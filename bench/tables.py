# ruff: noqa: E501  (markdown rows)
"""Markdown tables for docs/performance.md from one or more logs of bench_batch.py.

    python bench/tables.py run1.log run2.log run3.log > tables.md
    python bench/tables.py --before old1.log old2.log --after new1.log new2.log > compare.md

Each number is the best (lowest ns/element) over the logs given, for armillary and for every
peer separately; speed-ups are computed from those bests. Ratios to a floor, and the scalar
ratios to PyGLM, are computed within each run (the op and its floor, armillary and PyGLM,
were timed together) and given as the range over the runs: a best op time over a floor
from another run would mix two states of this VM's memory bandwidth. Rows a log does not
have (e.g. N = 10^7 from a run without ``--big``) come from the logs that have them.
"""

from __future__ import annotations

import re
import sys
from collections import defaultdict

Key = tuple[str, str, str]  # (N, dtype, op)


def parse(
    paths: list[str],
) -> tuple[dict[Key, dict[str, float]], dict[Key, set[str]], dict[str, list[float]]]:
    best: dict[Key, dict[str, float]] = defaultdict(dict)
    skipped: dict[Key, set[str]] = defaultdict(set)
    scalar: dict[str, list[float]] = {}
    global RATIOS, SCALAR_RATIOS
    RATIOS = defaultdict(lambda: defaultdict(list))
    SCALAR_RATIOS = defaultdict(list)
    for path in paths:
        in_scalar = False
        for line in open(path, encoding="utf-8"):
            cells = [c.strip() for c in line.rstrip("\n").split("|")]
            if line.startswith("scalar call latency"):
                in_scalar = True
                continue
            if in_scalar and len(cells) == 4:
                a, g = float(cells[1]), float(cells[2])
                SCALAR_RATIOS[cells[0]].append(g / a)
                old = scalar.get(cells[0], [a, g])
                scalar[cells[0]] = [min(old[0], a), min(old[1], g)]
                continue
            # 9 cells in logs without the three-stream floor column, 10 with it
            if len(cells) not in (9, 10) or not re.match(r"\d\.?\d*e\+\d\d", cells[0]):
                continue
            key = (cells[0], cells[1], cells[2])
            row = best[key]
            _keep_min(row, "armillary", cells[3])
            _keep_min(row, "armillary out=", cells[4])
            _keep_min(row, "floor", cells[8])
            if len(cells) == 10:
                _keep_min(row, "streams floor", cells[9])
            for name, cell in (
                ("floor", cells[8]),
                ("streams floor", cells[9] if len(cells) == 10 else ""),
            ):
                if cell and cells[4] not in ("", "nan"):
                    RATIOS[key][name].append(float(cells[4]) / float(cell))
            for item in cells[5].split():
                name, value = item.split("=", 1)
                if value.startswith("skipped"):
                    skipped[key].add(name)
                else:
                    _keep_min(row, name, value)
    return best, skipped, scalar


RATIOS: dict[Key, dict[str, list[float]]] = {}
SCALAR_RATIOS: dict[str, list[float]] = {}


def span(values: list[float], suffix: str = "") -> str:
    """``a`` or ``a–b``: the range of per-run ratios."""
    lo, hi = min(values), max(values)
    return f"{lo:.2f}{suffix}" if f"{lo:.2f}" == f"{hi:.2f}" else f"{lo:.2f}–{hi:.2f}{suffix}"


def _keep_min(row: dict[str, float], name: str, value: str) -> None:
    if value and value != "nan":
        row[name] = min(row.get(name, float("inf")), float(value))


def fmt(x: float) -> str:
    return f"{x:.3g}" if x < 10 else f"{x:.1f}" if x < 1000 else f"{x:.0f}"


def table(
    best: dict[Key, dict[str, float]], skipped: dict[Key, set[str]], n: str, dtype: str
) -> list[str]:
    f64 = dtype == "float64"
    head = "| op | armillary | armillary out= | peers | fastest peer | speed-up (fresh; out=) |"
    head += (
        " vs scipy | copy floor | out= / floor | out= / three-stream floor |"
        if f64
        else " copy floor | out= / floor | out= / three-stream floor | f32 / f64 (out=) |"
    )
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for (kn, kd, op), row in best.items():
        if (kn, kd) != (n, dtype):
            continue
        a, ao = row["armillary"], row.get("armillary out=", float("nan"))
        own = ("armillary", "armillary out=", "floor", "streams floor")
        peers = {k: v for k, v in row.items() if k not in own}
        # a peer skipped in one run but measured in another is shown measured
        gone = sorted(set(skipped.get((kn, kd, op), ())) - set(peers))
        peer_text = ", ".join(
            [f"{k} {fmt(v)}" for k, v in peers.items()] + [f"{k} skipped" for k in gone]
        )
        if peers:
            fast = min(peers, key=peers.__getitem__)
            speed = f"{peers[fast] / a:.1f}x; {peers[fast] / ao:.1f}x"
        else:
            fast, speed = "–", "–"
        floor = row.get("floor")
        ratios = RATIOS.get((kn, kd, op), {})
        fl = (fmt(floor), span(ratios["floor"])) if floor else ("", "")
        sfloor = row.get("streams floor")
        fl += (f"{span(ratios['streams floor'])} ({fmt(sfloor)})" if sfloor else "",)
        cells = [op, fmt(a), fmt(ao), peer_text or "–", fast, speed]
        if f64:
            cells.append(f"{peers['scipy'] / a:.1f}x" if "scipy" in peers else "")
            cells += list(fl)
        else:
            other = best.get((kn, "float64", op), {}).get("armillary out=")
            cells += list(fl) + [f"{ao / other:.2f}" if other else ""]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def compare(before: list[str], after: list[str]) -> list[str]:
    """One table of the rows both sets of logs have: armillary before and after (fresh
    output; ``out=``), the fastest peer (best over all the logs), the speed-up over it and the
    ratio of the after ``out=`` (or fresh, for a row without ``out=``) to the copy floor
    (range over the after logs)."""
    old, _, _ = parse(before)
    new, _, _ = parse(after)
    ratios = RATIOS  # of the after logs (parsed last)
    both, _, _ = parse(before + after)
    lines = [
        "| N | dtype | op | before | after | fastest peer | speed-up (fresh; out=) | copy floor | after / floor |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    own = ("armillary", "armillary out=", "floor", "streams floor")
    for key, row in new.items():
        if key not in old:
            continue
        n, dtype, op = key
        b, a = old[key], row

        def pair(r: dict[str, float]) -> str:
            out = r.get("armillary out=")
            return fmt(r["armillary"]) + (f"; {fmt(out)}" if out else "")

        peers = {k: v for k, v in both[key].items() if k not in own}
        if peers:
            fast = min(peers, key=peers.__getitem__)
            ao = a.get("armillary out=", a["armillary"])
            speed = f"{peers[fast] / a['armillary']:.1f}x; {peers[fast] / ao:.1f}x"
            peer = f"{fast} {fmt(peers[fast])}"
        else:
            peer, speed = "–", "–"
        fl = a.get("floor")
        rr = ratios.get(key, {}).get("floor", [])
        if fl and not rr:  # a row without out=: its fresh time against the floor
            rr = [a["armillary"] / fl]
        cells = [n, dtype, op, pair(b), pair(a), peer, speed]
        cells += [fmt(fl) if fl else "", span(rr) if rr else ""]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def main() -> None:
    if "--before" in sys.argv and "--after" in sys.argv:
        i, j = sys.argv.index("--before"), sys.argv.index("--after")
        before = sys.argv[i + 1 : j] if i < j else sys.argv[i + 1 :]
        after = sys.argv[j + 1 : i] if j < i else sys.argv[j + 1 :]
        print("\n".join(compare(before, after)))
        return
    best, skipped, scalar = parse(sys.argv[1:])
    sizes = sorted({k[0] for k in best}, key=float)
    for n in sizes:
        for dtype in ("float64", "float32"):
            if any(k[:2] == (n, dtype) for k in best):
                print(f"\nN = {n}, {dtype}:\n")
                print("\n".join(table(best, skipped, n, dtype)))
    if scalar:
        print("\nScalar calls, ns per call (best over the logs; the ratio within each run):\n")
        print("| call | armillary | PyGLM | PyGLM / armillary |\n|---|---|---|---|")
        for name, (a, g) in scalar.items():
            print(f"| `{name}` | {a:.0f} | {g:.0f} | {span(SCALAR_RATIOS[name], 'x')} |")


if __name__ == "__main__":
    main()
