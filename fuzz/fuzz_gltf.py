"""Coverage-guided fuzzing of the glTF reader with atheris.

    python fuzz/fuzz_gltf.py fuzz/corpus/gltf -max_total_time=12

Any exception other than ``armillary.interop.FormatError`` is a finding (atheris stops
and writes the input to ``crash-*``). The corpus holds small valid .glb/.gltf seeds; new
interesting inputs atheris finds are written to a scratch folder, not the corpus, unless
you pass the corpus folder first (as above, which is what CI does on a copy).
"""

import sys

import atheris

with atheris.instrument_imports(include=["armillary"]):
    from armillary.interop import FormatError, gltf


def one_input(data: bytes) -> None:
    try:
        asset = gltf.read_bytes(data, "fuzz.gltf")
    except FormatError:
        return
    # what the reader accepted must skin without a crash (skins, meshes, joints, weights);
    # a ValueError here names an argument (e.g. a joint matrix that overflowed to inf)
    for m in asset.meshes[:4]:
        if len(m.vertices) <= 10_000:
            try:
                m.morphed_vertices()  # morph targets at their default weights
                m.skinned_vertices()
            except ValueError:
                pass
    for clip in asset.clips[:2]:  # weights channels sample like the others
        try:
            clip.sample_weights(0.5)
        except ValueError:
            pass


if __name__ == "__main__":
    atheris.Setup(sys.argv, one_input)
    atheris.Fuzz()
