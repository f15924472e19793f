"""The ``armillary`` console command: ``demo``, ``convert``, ``plot``, ``tour``.

Run ``armillary --help`` or ``armillary <command> --help``. Conventions (Unity's frame,
``(x, y, z, w)`` quaternions, matrix rows, Euler sequence strings) are in
docs/conventions.md.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from armillary import cli_convert as cv

__all__ = ["build_parser", "main"]

_CONVERT_EPILOG = """\
examples:
  armillary convert euler 30 60 45                 Unity's Quaternion.Euler(30, 60, 45)
  armillary convert euler 10 20 30 --seq ZYX       intrinsic Z, then Y, then X
  armillary convert quat 1 0 0 0 --order wxyz      scalar-first quaternion
  armillary convert axis-angle 0 1 0 90
  armillary convert rotvec 0 1.5707963 0 --json
  armillary convert matrix 0 0 1  0 1 0  -1 0 0    a 3x3 rotation, by rows
  armillary convert matrix 2 0 0 5  0 2 0 1  0 0 2 0  0 0 0 1
                                                   a 4x4 TRS: position, rotation, scale
  armillary convert quat --file rows.csv --output out.csv
  armillary convert euler --file big.csv --output out.parquet --workers 4
                                                   any size, streamed; on a dask cluster
  armillary convert in.bvh out.glb                 motion capture to glTF
  armillary convert captures/*.bvh --output-dir out/
                                                   many captures, one task per file
sequences: unity (default; angles x, y, z as in Unity) or three letters of xyz,
UPPERCASE intrinsic, lowercase extrinsic (XYZ ... ZYZ, xyz ... zyz); angles in the order
of the letters. Rotation vectors are always radians.
"""


def _add_convert(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "convert",
        help="convert a rotation between representations",
        description="Give one representation of a rotation, get all the others "
        "(quaternion in both orders, Euler angles, axis/angle, rotation vector, 3x3 and 4x4 "
        "matrices). With --file, convert every row of a CSV or .npy file.",
        epilog=_CONVERT_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "kind",
        help=f"the representation given ({', '.join(cv.KINDS)}), or a .bvh motion-capture "
        "file to convert to glTF: armillary convert in.bvh out.glb",
    )
    p.add_argument("values", nargs="*", help="its numbers (see examples), or the output file")
    p.add_argument("--seq", default="unity", help="Euler sequence of the input (default unity)")
    p.add_argument("--out-seq", default=None, help="Euler sequence of the output (default: --seq)")
    p.add_argument(
        "--order", choices=("xyzw", "wxyz"), default="xyzw", help="quaternion component order"
    )
    p.add_argument("--radians", action="store_true", help="Euler and axis/angle angles in radians")
    p.add_argument(
        "--to",
        default=",".join(cv.OUTPUTS),
        help=f"comma-separated outputs (default all: {','.join(cv.OUTPUTS)})",
    )
    p.add_argument("--json", action="store_true", help="JSON output for scripts")
    p.add_argument("--digits", type=int, default=6, help="decimals in text output")
    p.add_argument("--file", help="convert every row of this .csv/.txt/.npy file")
    p.add_argument(
        "--output",
        help="with --file: write .csv, .npy, .parquet or .json here (default: CSV on stdout); "
        "files of any size are streamed",
    )
    p.add_argument("--quiet", action="store_true", help="no progress line on a terminal")
    p.add_argument(
        "--output-dir",
        default=None,
        help="convert many .bvh files (armillary convert captures/*.bvh --output-dir out/), "
        "one task per file in parallel",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="with --file: convert on a local dask cluster of this many worker processes; "
        "with --output-dir: this many processes (default: one per core)",
    )
    p.add_argument(
        "--scheduler",
        default=None,
        help="with --file or --output-dir: convert on the dask.distributed cluster at this address",
    )
    p.set_defaults(func=_run_convert)


def _bvh_to_glb(src: str, dst: str) -> str | None:
    """One file of ``armillary convert *.bvh --output-dir D``: None, or why it failed (a
    task of its own, in another process: module level, so that it pickles)."""
    from armillary.interop import bvh2gltf

    try:
        bvh2gltf.bvh_to_gltf(src, dst)
    except Exception as e:  # reported in the summary; the other files go on
        return f"{type(e).__name__}: {e}"
    return None


def _run_bvh_many(files: list[str], args: argparse.Namespace) -> int:
    """``armillary convert a.bvh b.bvh … --output-dir D``: one task per file, in parallel
    (``--workers`` processes, default one per core; or the dask cluster at ``--scheduler``),
    then a summary; a file that fails does not stop the others."""
    import concurrent.futures
    from pathlib import Path

    bad = [f for f in files if not f.lower().endswith(".bvh")]
    if bad:
        raise cv.ConvertError(f"with --output-dir every input must be a .bvh file, not {bad[0]}")
    out_dir = Path(args.output_dir)
    targets = [str(out_dir / (Path(f).stem + ".glb")) for f in files]
    if len(set(targets)) != len(targets):
        raise cv.ConvertError("two inputs have the same file name: their outputs would collide")
    out_dir.mkdir(parents=True, exist_ok=True)
    if args.scheduler is not None:
        with _dask_client(args) as client:
            results = client.gather(client.map(_bvh_to_glb, files, targets, pure=False))
    else:
        if args.workers is not None and args.workers < 1:
            raise cv.ConvertError(f"--workers must be at least 1, got {args.workers}")
        with concurrent.futures.ProcessPoolExecutor(args.workers) as pool:
            results = list(pool.map(_bvh_to_glb, files, targets))
    failed = [(f, r) for f, r in zip(files, results) if r is not None]
    print(f"wrote {len(files) - len(failed)} of {len(files)} files to {out_dir}")
    for f, why in failed:
        sys.stderr.write(f"failed: {f}: {why}\n")
    return 1 if failed else 0


def _run_bvh_to_gltf(src: str, rest: list[str]) -> int:
    """``armillary convert in.bvh out.glb``: motion capture to a glTF scene with animation."""
    from armillary.interop import bvh2gltf

    if len(rest) != 1 or not rest[0].lower().endswith((".glb", ".gltf")):
        raise cv.ConvertError("give one output file ending in .glb or .gltf: in.bvh out.glb")
    bvh2gltf.bvh_to_gltf(src, rest[0])
    print(f"wrote {rest[0]}")
    return 0


def _run_convert_file(
    args: argparse.Namespace, degrees: bool, outputs: list[str], out_seq: str
) -> int:
    """``armillary convert KIND --file F [--output O]``: streamed, in bounded memory
    (:mod:`armillary.cli_stream`), on a dask cluster with ``--workers`` or ``--scheduler``."""
    from armillary import cli_stream

    options = {
        "kind": args.kind,
        "seq": args.seq,
        "out_seq": out_seq,
        "order": args.order,
        "degrees": degrees,
        "outputs": outputs,
    }
    as_json = args.json or (args.output or "").lower().endswith(".json")
    progress = cli_stream.Progress(None, force=False)
    progress.on = progress.on and not args.quiet
    if args.workers is None and args.scheduler is None:
        cli_stream.convert_file(
            args.file, args.output, options, as_json=as_json, progress=progress, digits=args.digits
        )
        return 0
    with _dask_client(args) as client:
        cli_stream.convert_file(
            args.file,
            args.output,
            options,
            as_json=as_json,
            progress=progress,
            client=client,
            digits=args.digits,
        )
    return 0


@contextlib.contextmanager
def _dask_client(args: argparse.Namespace) -> Iterator[Any]:
    """A ``dask.distributed`` client: of the cluster at ``--scheduler``, or of a
    ``LocalCluster`` of ``--workers`` single-threaded processes started (and closed) here."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise cv.ConvertError(
            "--workers and --scheduler need dask.distributed (pip install distributed)"
        ) from None
    if args.scheduler is not None:
        with Client(args.scheduler) as client:
            yield client
        return
    if args.workers < 1:
        raise cv.ConvertError(f"--workers must be at least 1, got {args.workers}")
    with (
        LocalCluster(
            n_workers=args.workers, threads_per_worker=1, dashboard_address=None
        ) as cluster,
        Client(cluster) as client,
    ):
        yield client


def _run_convert(args: argparse.Namespace) -> int:
    if args.kind.lower().endswith(".bvh"):
        if args.output_dir is not None:
            return _run_bvh_many([args.kind, *args.values], args)
        return _run_bvh_to_gltf(args.kind, args.values)
    if args.kind not in cv.KINDS:
        raise cv.ConvertError(
            f"unknown representation {args.kind!r}: use {', '.join(cv.KINDS)}, or a .bvh file"
        )
    degrees = not args.radians
    outputs = [o.strip() for o in args.to.split(",") if o.strip()]
    for o in outputs:
        if o not in cv.OUTPUTS:
            raise cv.ConvertError(f"unknown output {o!r} in --to: use {','.join(cv.OUTPUTS)}")
    cv.check_sequence(args.seq)
    out_seq = cv.check_sequence(args.out_seq or args.seq)
    if args.file is not None:
        if args.values:
            raise cv.ConvertError("give either numbers or --file, not both")
        return _run_convert_file(args, degrees, outputs, out_seq)
    if not args.values:
        raise cv.ConvertError(f"give the numbers of the {args.kind} (or --file)")
    vals = cv.parse_numbers(args.values, what=args.kind)
    q = cv.to_quat(args.kind, vals, seq=args.seq, order=args.order, degrees=degrees)
    rep = cv.representations(q, seq=out_seq, degrees=degrees, outputs=outputs)
    if args.kind == "quat" and len(vals) == 4:
        norm = cv.quat_input_norm(vals)
        if abs(norm - 1.0) > 1e-12:
            rep["input"] = {
                "norm": norm,
                "normalised": True,
                "note": f"the quaternion's norm was {cv.fmt(norm, args.digits)}; "
                "it was normalised to a unit quaternion",
            }
    if args.kind == "matrix":
        parts = cv.matrix_parts(vals)
        if parts is not None:
            rep["decomposition"] = cv.clean_zeros(
                {k: parts[k] for k in ("position", "scale", "shear")}
            )
    if args.json:
        print(json.dumps(rep))
    else:
        print(cv.text_report(rep, args.digits))
    return 0


def _add_demo(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "demo",
        help="start the browser viewer (scene, orientation, interpolation and path labs)",
        description="Serve the live viewer on a local web server until interrupted "
        "(Ctrl-C). Needs viser: pip install 'armillary[demo]'.",
    )
    p.add_argument("--host", default="127.0.0.1", help="address to bind (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=8080, help="port (default 8080)")
    p.set_defaults(func=_run_demo)


def _serve(command: str, make_app: Callable[[], Any]) -> int:
    """Run the browser viewer's server of ``armillary <command>`` until Ctrl-C; 2 without
    viser (the ``demo`` extra)."""
    try:
        import viser  # noqa: F401
    except ImportError:
        print(
            f"armillary {command}: the viewer needs viser; install it with "
            "pip install 'armillary[demo]' (or pip install viser)",
            file=sys.stderr,
        )
        return 2
    app = make_app()
    print(f"armillary {command}: open {app.url} in a browser (Ctrl-C to stop)", flush=True)
    try:
        app.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        app.stop()
    return 0


def _run_demo(args: argparse.Namespace) -> int:
    def make() -> Any:
        from armillary.viewer.app import DemoApp

        return DemoApp(host=args.host, port=args.port)

    return _serve("demo", make)


def _add_view(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "view",
        help="open a .gltf, .glb or .bvh file in the browser viewer",
        description="Serve FILE in the live viewer until interrupted (Ctrl-C): its meshes "
        "(or a capture's skeleton) playing its animations, with play/pause, a time slider "
        "and a clip selector, in Unity's frame. Needs viser: pip install 'armillary[demo]'.",
    )
    p.add_argument("file", help="the .gltf, .glb or .bvh file")
    p.add_argument("--host", default="127.0.0.1", help="address to bind (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=8080, help="port (default 8080)")
    p.set_defaults(func=_run_view)


def _run_view(args: argparse.Namespace) -> int:
    def make() -> Any:
        from armillary.viewer.file_view import serve

        return serve(args.file, host=args.host, port=args.port)

    return _serve("view", make)


def _add_plot(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "plot",
        help="write static PNG figures (slerp vs lerp, a path with frames, a gimbal at lock)",
        description="Draw the figures with matplotlib (pip install 'armillary[plot]').",
    )
    p.add_argument("--out", default=".", help="directory for the PNG files (default .)")
    p.add_argument(
        "--only", default=None, help="comma-separated subset of the figures (default all)"
    )
    p.set_defaults(func=_run_plot)


def _run_plot(args: argparse.Namespace) -> int:
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print(
            "armillary plot: needs matplotlib; install it with pip install 'armillary[plot]'",
            file=sys.stderr,
        )
        return 2
    from armillary import plots

    names = None if args.only is None else [n.strip() for n in args.only.split(",")]
    for path in plots.write_all(args.out, names):
        print(path)
    return 0


def _add_tour(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "tour",
        help="print the lecture's worked examples next to armillary's numbers",
        description="The text tour (python -m armillary.tour).",
    )
    p.set_defaults(func=_run_tour)


def _run_tour(args: argparse.Namespace) -> int:
    from armillary import tour

    tour.main()
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``armillary`` command.

    Examples
    --------
    >>> from armillary.cli import build_parser
    >>> args = build_parser().parse_args(["convert", "euler", "0", "90", "0", "--seq", "ZYX"])
    >>> args.command, args.kind, args.values, args.seq
    ('convert', 'euler', ['0', '90', '0'], 'ZYX')
    """
    parser = argparse.ArgumentParser(
        prog="armillary",
        description="3D transformations and orientations: a viewer, a converter, plots.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    _add_demo(sub)
    _add_convert(sub)
    _add_view(sub)
    _add_plot(sub)
    _add_tour(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script; returns the exit status.

    Examples
    --------
    >>> from armillary.cli import main
    >>> main(["convert", "axis-angle", "0", "1", "0", "90", "--to", "quat,euler", "--digits", "3"])
    quaternion (x, y, z, w): (0.000, 0.707, 0.000, 0.707)
    quaternion (w, x, y, z): (0.707, 0.000, 0.707, 0.000)
    Unity Euler (x, y, z) [deg]: (0.000, 90.000, 0.000)
    0
    >>> main(["convert", "euler", "1", "2"])   # errors go to standard error
    1
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except (cv.ConvertError, ValueError) as e:
        print(f"armillary {args.command}: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"armillary {args.command}: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
