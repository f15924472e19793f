"""Benchmark: glTF/BVH import and export throughput, and the skinning kernel (not a test).

Run after a release build (``scripts/dev-build --release``)::

    PYTHONPATH=python python bench/bench_interop.py [--vertices 1000000] [--repeat 5]

Prints, best of ``--repeat``:

- skinning: ns per vertex of ``armillary.interop.skin.linear_blend_skinning`` (float64 and
  float32, 4 weights per vertex, 64 joints) against NumPy's einsum formulation of the same
  linear blend skinning (``Σ_k w_k M[j_k]`` blended per vertex, then applied; in chunks of
  2^17 vertices so that NumPy's gathered matrices fit in memory). Target: >= 5x NumPy;
- BVH: parse MB/s of a CMU capture (assimp-testmodels' 01_01.bvh, ~2.8k frames, 31 joints)
  and forward-kinematics frames/s against a NumPy baseline (a loop over the joints,
  vectorised over the frames);
- glTF: export and import MB/s and animation frames/s of that capture as a .glb with its
  bone meshes; pygltflib's parse of the same file when it is installed.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from armillary.interop import bvh, bvh2gltf, gltf, skin

CAPTURE = Path("/usr/share/assimp/models/BVH/01_01.bvh")


def best(f, repeat: int) -> float:
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        t.append(time.perf_counter() - t0)
    return min(t)


def numpy_lbs(m, p, j, w, chunk: int = 1 << 17):
    out = np.empty_like(p)
    m34 = np.ascontiguousarray(m[:, :3, :])
    for s in range(0, len(p), chunk):
        e = s + chunk
        blended = np.einsum("nk,nkab->nab", w[s:e], m34[j[s:e]])
        out[s:e] = np.einsum("nab,nb->na", blended[:, :, :3], p[s:e]) + blended[:, :, 3]
    return out


def bench_skinning(n: int, repeat: int) -> None:
    rng = np.random.default_rng(0)
    joints = 64
    m = np.tile(np.eye(4), (joints, 1, 1))
    m[:, :3, :3] = rng.normal(size=(joints, 3, 3))
    m[:, :3, 3] = rng.normal(size=(joints, 3))
    p = rng.normal(size=(n, 3))
    j = rng.integers(0, joints, size=(n, 4)).astype(np.uint32)
    w = rng.uniform(size=(n, 4))
    w /= w.sum(axis=1, keepdims=True)
    ref = numpy_lbs(m, p, j, w)
    got = skin.linear_blend_skinning(m, p, j, w)
    assert np.allclose(got, ref, atol=1e-9)
    t_np = best(lambda: numpy_lbs(m, p, j, w), max(1, repeat // 2))
    t64 = best(lambda: skin.linear_blend_skinning(m, p, j, w), repeat)
    m32, p32, w32 = m.astype(np.float32), p.astype(np.float32), w.astype(np.float32)
    t32 = best(lambda: skin.linear_blend_skinning(m32, p32, j, w32), repeat)
    t_np32 = best(lambda: numpy_lbs(m32, p32, j, w32), max(1, repeat // 2))
    print(f"skinning, {n} vertices x 4 weights, {joints} joints ({os.cpu_count()} CPUs):")
    print(f"  numpy einsum f64   {1e9 * t_np / n:8.2f} ns/vertex")
    print(f"  armillary f64      {1e9 * t64 / n:8.2f} ns/vertex   {t_np / t64:6.1f}x numpy")
    print(f"  numpy einsum f32   {1e9 * t_np32 / n:8.2f} ns/vertex")
    print(f"  armillary f32      {1e9 * t32 / n:8.2f} ns/vertex   {t_np32 / t32:6.1f}x numpy")


def numpy_fk(b: bvh.Bvh) -> np.ndarray:
    """World positions (F, J, 3): per joint, vectorised over frames, rotation matrices
    from the quaternions by the textbook formula."""
    _, r = b.local_transforms()
    t = b.local_translations()
    x, y, z, w = np.moveaxis(r, -1, 0)
    rm = np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        -2,
    )
    f, n = t.shape[:2]
    pos = np.empty((f, n, 3))
    world = np.empty((f, n, 3, 3))
    for ji, jt in enumerate(b.joints):
        if jt.parent < 0:
            world[:, ji], pos[:, ji] = rm[:, ji], t[:, ji]
        else:
            pw = world[:, jt.parent]
            world[:, ji] = pw @ rm[:, ji]
            pos[:, ji] = pos[:, jt.parent] + np.einsum("fab,fb->fa", pw, t[:, ji])
    return pos


def bench_files(repeat: int) -> None:
    if not CAPTURE.exists():
        print(f"{CAPTURE} is not installed (apt-get install assimp-testmodels): files skipped")
        return
    text = CAPTURE.read_text()
    mb = len(text.encode()) / 1e6
    t_parse = best(lambda: bvh.parse(text), repeat)
    b = bvh.parse(text)
    assert np.allclose(b.world_positions(), numpy_fk(b), atol=1e-9)
    t_fk = best(b.world_positions, repeat)
    t_np = best(lambda: numpy_fk(b), repeat)
    f = b.n_frames
    print(f"BVH {CAPTURE.name}: {mb:.2f} MB, {f} frames, {len(b.joints)} joints")
    print(f"  parse              {mb / t_parse:8.1f} MB/s   {f / t_parse:10.0f} frames/s")
    print(f"  FK armillary       {f / t_fk:10.0f} frames/s")
    print(f"  FK numpy           {f / t_np:10.0f} frames/s   armillary {t_np / t_fk:.1f}x")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "capture.glb"
        scene, clip, objs = b.to_scene()
        meshes = bvh2gltf.bone_meshes(b, objs)
        t_w = best(lambda: gltf.write(out, scene, [clip], meshes=meshes), repeat)
        size = out.stat().st_size / 1e6
        t_r = best(lambda: gltf.read(out), repeat)
        print(f"glTF export/import of it: {size:.2f} MB .glb")
        print(f"  export             {size / t_w:8.1f} MB/s   {f / t_w:10.0f} frames/s")
        print(f"  import             {size / t_r:8.1f} MB/s   {f / t_r:10.0f} frames/s")
        try:
            import pygltflib  # type: ignore[import-not-found]
        except ImportError:
            print("  pygltflib          not installed (pip install pygltflib): no comparison")
        else:
            t_p = best(lambda: pygltflib.GLTF2().load(str(out)), repeat)
            print(f"  pygltflib parse    {size / t_p:8.1f} MB/s (JSON and buffers, no sampling)")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vertices", type=int, default=1_000_000)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args(argv)
    bench_skinning(a.vertices, a.repeat)
    bench_files(a.repeat)
    return 0


if __name__ == "__main__":
    sys.exit(main())
