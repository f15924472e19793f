"""Arrays of other libraries against NumPy arrays, through the same calls, in one process.

Not a test; run by hand on a release build:

    scripts/dev-build --release
    PYTHONPATH=python .venv/bin/python bench/bench_array_api.py [--n N] [--libs a,b]

For each operation the same data is passed as a NumPy array and as an array of each
installed library (array_api_strict, JAX on the CPU, PyTorch on the CPU), and the time of
the call with the library's arrays is divided by the NumPy call's: 1.0 means no cost for
the library. JAX runs with ``jax_enable_x64`` so that both calls compute and return
float64. Results are checked equal to NumPy's first. Prints ms per call and the ratio.
"""

from __future__ import annotations

import argparse
import importlib
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from armillary import batch as B
from armillary.scipy_transform import RigidTransform, Rotation


def best(f: Callable[[], Any], budget: float = 1.0) -> float:
    f()
    times = []
    start = time.perf_counter()
    while len(times) < 5 or (time.perf_counter() - start < budget and len(times) < 50):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def libraries(names: list[str]) -> dict[str, Callable[[np.ndarray], Any]]:
    """The installed libraries among ``names``, each as a NumPy → library converter."""
    out: dict[str, Callable[[np.ndarray], Any]] = {}
    for name in names:
        try:
            mod = importlib.import_module(name)
        except ImportError:
            print(f"{name}: not installed, skipped")
            continue
        if name == "jax":
            mod.config.update("jax_enable_x64", True)
            import jax.numpy as jnp

            out[name] = lambda a: jnp.asarray(a)
        elif name == "torch":
            out[name] = lambda a, mod=mod: mod.from_numpy(a.copy())
        else:
            out[name] = lambda a, mod=mod: mod.asarray(a)
    return out


def block(x: Any) -> Any:
    """Waits for JAX's asynchronous results (others are ready when returned)."""
    wait = getattr(x, "block_until_ready", None)
    return wait() if wait is not None else x


def operations(n: int) -> dict[str, tuple[Callable[..., Any], tuple[np.ndarray, ...]]]:
    g = np.random.default_rng(0)
    q = g.normal(size=(n, 4))
    v = g.normal(size=(n, 3))
    e = g.uniform(-3, 3, size=(n, 3))
    m = Rotation.from_quat(q).as_matrix()
    t = g.normal(size=(n, 3))
    return {
        "batch.quat_to_matrix": (B.quat_to_matrix, (q,)),
        "batch.quat_rotate": (B.quat_rotate, (q, v)),
        "batch.euler_to_quat": (lambda a: B.euler_to_quat(a, "xyz"), (e,)),
        "Rotation.from_quat.as_matrix": (lambda a: Rotation.from_quat(a).as_matrix(), (q,)),
        "Rotation.from_matrix.as_quat": (lambda a: Rotation.from_matrix(a).as_quat(), (m,)),
        "Rotation.from_quat.apply": (lambda a, b: Rotation.from_quat(a).apply(b), (q, v)),
        "RigidTransform.from_components.as_matrix": (
            lambda a, b: RigidTransform.from_components(b, Rotation.from_quat(a)).as_matrix(),
            (q, t),
        ),
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--libs", default="array_api_strict,jax,torch")
    args = ap.parse_args()
    libs = libraries(args.libs.split(","))
    print(f"N = {args.n}, float64; ms per call; ratio = library / NumPy")
    for name, (f, inputs) in operations(args.n).items():
        ref = f(*inputs)
        t_np = best(lambda f=f, inputs=inputs: f(*inputs))
        cells = [f"numpy {t_np * 1e3:.2f}"]
        for lib, conv in libs.items():
            xs = tuple(conv(a) for a in inputs)
            got = np.asarray(block(f(*xs)))
            assert np.allclose(got, ref, atol=1e-12), (name, lib)
            t = best(lambda f=f, xs=xs: block(f(*xs)))
            cells.append(f"{lib} {t * 1e3:.2f} ({t / t_np:.2f}x)")
        print(f"{name:42s} " + "  ".join(cells))


if __name__ == "__main__":
    main()
