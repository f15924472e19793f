"""Convert a BVH capture to glTF: ``python -m armillary.interop.bvh2gltf in.bvh out.glb``.

The skeleton becomes a node hierarchy and the motion one animation (LINEAR keys at the
frame times), converted from the BVH's right-handed +Y-up frame through Unity's to glTF's
(see :mod:`armillary.interop.bvh`).
"""

from __future__ import annotations

import argparse
import sys

from armillary import _deprecated
from armillary.interop import bvh, gltf
from armillary.interop.animation import FormatError

__all__ = ["bvh_to_gltf", "main"]


def bvh_to_gltf(src: str, dst: str) -> None:
    """Read the BVH file ``src`` and write ``dst`` (``.glb`` or ``.gltf``).

    Formerly ``convert`` (still works, deprecated).

    Parameters
    ----------
    src : str
        Path of the ``.bvh`` file.
    dst : str
        Path of the output; ``.glb`` writes one binary file, ``.gltf`` JSON with its buffer.
    """
    b = bvh.read(src)
    scene, clip, _ = b.to_scene()
    gltf.write(dst, scene, [clip])


def main(argv: list[str] | None = None) -> int:
    """The command line: ``python -m armillary.interop.bvh2gltf in.bvh out.glb``; 0 on success."""
    ap = argparse.ArgumentParser(prog="python -m armillary.interop.bvh2gltf", description=__doc__)
    ap.add_argument("src", help="input .bvh")
    ap.add_argument("dst", help="output .glb or .gltf")
    a = ap.parse_args(argv)
    try:
        bvh_to_gltf(a.src, a.dst)
    except (FormatError, ValueError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


__getattr__ = _deprecated.module_getattr(
    __name__, {"convert": ("armillary.interop.bvh2gltf.bvh_to_gltf", lambda: bvh_to_gltf)}
)

if __name__ == "__main__":
    sys.exit(main())
