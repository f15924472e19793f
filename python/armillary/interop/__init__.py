"""Interop: glTF 2.0 and BVH in and out (``armillary.interop.gltf``, ``armillary.interop.bvh``).

Parsers and writers are I/O, in Python with NumPy buffers; every piece of math (frame
changes, forward kinematics, keyframe sampling) is the Rust core's. Files are untrusted:
anything malformed raises :class:`FormatError` naming the file and the JSON path or BVH
line, counts are checked against byte lengths before anything is allocated, and a buffer
``uri`` cannot reach outside the asset's folder. Engine conventions (Unity ↔ glTF's x
mirror and the other profiles) are in :mod:`armillary.profiles` and
``docs/conventions-engines.md``.

Examples
--------
>>> import armillary as am, tempfile, os
>>> from armillary.interop import bake, gltf
>>> scene = am.scene.lecture()
>>> clip = bake(scene, seconds=1.0, fps=10)
>>> path = os.path.join(tempfile.mkdtemp(), "lecture.glb")
>>> gltf.write(path, scene, [clip])
>>> asset = gltf.read(path)
>>> [o.name for o in asset.scene.root_game_objects()]
['Plane', 'Capsule', 'Cube']
"""

from __future__ import annotations

from armillary.interop import bvh, gltf, morph, skin
from armillary.interop.animation import Channel, Clip, FormatError, bake

__all__ = ["Channel", "Clip", "FormatError", "bake", "bvh", "gltf", "morph", "skin"]
