"""Regenerate the seed corpus: ``PYTHONPATH=python python fuzz/make_corpus.py``.

``corpus/gltf/skinned.gltf`` (a skinned triangle on two joints: skins, JOINTS_0,
WEIGHTS_0, inverse bind matrices) is ``_skinned_doc()`` of tests/test_interop_gltf_skins.py,
written once; this script does not rewrite it.
"""

from pathlib import Path

import armillary as am
import numpy as np

from armillary import primitives
from armillary.interop import Channel, Clip, bvh, gltf
from armillary.interop.morph import MorphTargets

here = Path(__file__).parent / "corpus"
scene = am.Scene("S")
a = scene.create("A", primitive="cube", local_position=(1, 2, 3))
scene.create("B", parent=a, local_rotation=am.Quaternion.euler(10, 20, 30))
clips = [
    Clip(
        "c",
        [
            Channel(a, "translation", [0.0, 1.0], [[0, 0, 0], [1, 2, 3]], "step"),
            Channel(a, "rotation", [0.0, 1.0], [[0, 0, 0, 1], [0, 1, 0, 0]]),
            Channel(a, "scale", [0.0, 1.0, 2.0], [[1, 1, 1], [2, 2, 2], [1, 1, 1]], "cubic"),
        ],
    )
]
(here / "gltf" / "small.glb").write_bytes(gltf.to_bytes(scene, clips))
(here / "gltf" / "small.gltf").write_bytes(gltf.to_bytes(scene, clips, binary=False))
(here / "gltf" / "matrix.gltf").write_text(
    '{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"children":[1],'
    '"matrix":[1,0,0,0,0,1,0,0,0,0,1,0,1,2,3,1]},{"name":"c"}]}'
)
# morph targets: a small mesh with two targets and an animation of their weights (glTF 2.0
# §3.7.2.2, §3.11 path "weights")
morph_scene = am.Scene("M")
blob = morph_scene.create("Blob")
quad = primitives.Mesh(
    np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]),
    np.array([[0.0, 0, -1]] * 3),
    np.array([[0, 1, 2]], dtype=np.int32),
    "Triangle",
)
deltas = np.array([[[0.0, 0, 0.5], [0, 0, 0], [0, 0, 0]], [[0, 0, 0], [0.25, 0, 0], [0, 0, 0]]])
(here / "gltf" / "morph.gltf").write_bytes(
    gltf.to_bytes(
        morph_scene,
        [Clip("w", [Channel(blob, "weights", [0.0, 1.0], [[0, 0], [1, 0.5]], "linear")])],
        binary=False,
        meshes={blob: quad},
        morphs={blob: MorphTargets(deltas, weights=[0.5, 0.0], names=["a", "b"])},
    )
)
text = (
    "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
    "Zrotation Xrotation Yrotation\n JOINT Leg\n {\n  OFFSET 1 -2 0\n  CHANNELS 3 Zrotation "
    "Yrotation Xrotation\n  End Site\n  {\n   OFFSET 0 -1 0\n  }\n }\n}\nMOTION\nFrames: 2\n"
    "Frame Time: 0.04\n0 1 0 10 20 30 5 6 7\n0 1 1 11 21 31 6 7 8\n"
)
(here / "bvh" / "small.bvh").write_text(text)
(here / "bvh" / "roundtrip.bvh").write_text(bvh.parse(text).to_text())
