"""BVH: parsing, the core's forward kinematics vs an independent scipy computation for
every channel order (real CMU and assimp captures from assimp-testmodels, and synthetic
files for all six rotation orders with 3 and 6 channels), write/read round trips, and
BVH → glTF → import agreeing with the BVH's own FK."""

from __future__ import annotations

import itertools
import os
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import armillary as am
from armillary.interop import FormatError, bvh, bvh2gltf, gltf

CI = bool(os.environ.get("CI"))
BVH_DIR = Path("/usr/share/assimp/models/BVH")
REAL = ["01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"]


def real_file(path: Path) -> Path:
    if not path.exists():
        if CI:
            pytest.fail(f"{path} is missing (.ci/run installs assimp-testmodels)")
        pytest.skip(f"{path} not installed")
    return path


def reference_fk(b: bvh.Bvh, frames: np.ndarray, positions: str = "replace") -> np.ndarray:
    """World positions from the BVH definition, with scipy's intrinsic Euler rotations
    (uppercase sequence = rotating axes, angles in the channel order); position channels
    replace the OFFSET's components (Blender, bvhio) or are added to it (three.js)."""
    n = len(b.joints)
    out = np.zeros((len(frames), n, 3))
    world_r: list[Rotation] = [Rotation.identity()] * n
    col = 0
    for ji, j in enumerate(b.joints):
        vals = b.motion[frames][:, col : col + len(j.channels)]
        col += len(j.channels)
        local = np.tile(j.offset, (len(frames), 1))
        rot_axes, rot_vals = "", []
        for k, c in enumerate(j.channels):
            if c.endswith("position"):
                axis = "XYZ".index(c[0])
                if positions == "replace":
                    local[:, axis] = vals[:, k]
                else:
                    local[:, axis] += vals[:, k]
            else:
                rot_axes += c[0]
                rot_vals.append(vals[:, k])
        r = (
            Rotation.from_euler(rot_axes, np.stack(rot_vals, 1), degrees=True)
            if rot_axes
            else Rotation.identity(len(frames))
        )
        if j.parent < 0:
            world_r[ji] = r
            out[:, ji] = local
        else:
            world_r[ji] = world_r[j.parent] * r
            out[:, ji] = out[:, j.parent] + world_r[j.parent].apply(local)
    return out


@pytest.mark.parametrize("name", REAL)
def test_real_capture_fk_vs_scipy(name):
    b = bvh.read(real_file(BVH_DIR / name))
    assert b.n_frames > 1000 and len(b.joints) > 20
    orders = {j.rotation_sequence for j in b.joints if j.channels}
    assert orders  # 01_*: ZYX; Boxing_Toes: ZXY
    w = b.world_positions()
    assert w.shape == (b.n_frames, len(b.joints), 3)
    frames = np.arange(0, b.n_frames, 7)
    ref = reference_fk(b, frames)
    np.testing.assert_allclose(w[frames], ref, atol=1e-9 * max(1, np.abs(ref).max()))


def test_real_files_cover_two_channel_orders():
    orders = set()
    for name in REAL:
        b = bvh.read(real_file(BVH_DIR / name))
        orders |= {j.rotation_sequence for j in b.joints if j.channels}
    assert {"ZYX", "ZXY"} <= orders


def synthetic(seed: int = 0, frames: int = 5) -> str:
    """A BVH text with a joint for every rotation order, 3- and 6-channel joints, and
    position channels listed before and after the rotations."""
    rng = np.random.default_rng(seed)
    lines = ["HIERARCHY"]
    n_ch = 0
    depth = 0
    orders = ["".join(p) for p in itertools.permutations("XYZ")]
    for k, order in enumerate(orders):
        rot = [f"{a}rotation" for a in order]
        pos = ["Xposition", "Yposition", "Zposition"]
        if k == 0:
            ch = pos + rot
        elif k % 2:
            ch = rot
        else:
            ch = rot + pos[::-1]
        kw = "ROOT" if k == 0 else "JOINT"
        ind = "  " * depth
        off = " ".join(f"{x:.4f}" for x in rng.normal(size=3))
        lines += [f"{ind}{kw} J{k}_{order}", ind + "{", f"{ind}  OFFSET {off}"]
        lines.append(f"{ind}  CHANNELS {len(ch)} {' '.join(ch)}")
        n_ch += len(ch)
        depth += 1
    lines += ["  " * depth + "End Site", "  " * depth + "{", "  " * depth + "  OFFSET 0 1 0"]
    lines.append("  " * depth + "}")
    for d in range(depth - 1, -1, -1):
        lines.append("  " * d + "}")
    lines += ["MOTION", f"Frames: {frames}", "Frame Time: 0.04"]
    for _ in range(frames):
        lines.append(" ".join(f"{x:.5f}" for x in rng.uniform(-170, 170, n_ch)))
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("seed", range(4))
def test_every_channel_order_fk_vs_scipy(seed):
    b = bvh.parse(synthetic(seed), "synthetic.bvh")
    assert [j.rotation_sequence for j in b.joints] == [
        "".join(p) for p in itertools.permutations("XYZ")
    ]
    assert [len(j.channels) for j in b.joints] == [6, 3, 6, 3, 6, 3]
    ref = reference_fk(b, np.arange(b.n_frames))
    np.testing.assert_allclose(b.world_positions(), ref, atol=1e-10)
    add = bvh.parse(synthetic(seed), "synthetic.bvh", positions="add")
    ref_add = reference_fk(add, np.arange(b.n_frames), "add")
    np.testing.assert_allclose(add.world_positions(), ref_add, atol=1e-10)
    assert np.abs(ref_add - ref).max() > 0.1  # the two readings differ on this file


def test_fk_known_answer_and_errors():
    # two joints: root turned 90° about z, child 1 along x -> child at (0, 1, 0)
    r = np.array([[[0, 0, np.sqrt(0.5), np.sqrt(0.5)], [0, 0, 0, 1]]])
    w = am.forward_kinematics([-1, 0], [[0, 0, 0], [1, 0, 0]], np.zeros((1, 2, 3)), r)
    np.testing.assert_allclose(w[0, 1], [0, 1, 0], atol=1e-15)
    with pytest.raises(ValueError, match="parent"):
        am.forward_kinematics([1, -1], np.zeros((2, 3)), np.zeros((1, 2, 3)), r)
    with pytest.raises(ValueError, match="shape|expected"):
        am.forward_kinematics([-1, 0], np.zeros((2, 3)), np.zeros((1, 3, 3)), r)
    with pytest.raises(ValueError, match="finite"):
        am.forward_kinematics([-1], [[np.nan, 0, 0]], np.zeros((1, 1, 3)), r[:, :1])
    with pytest.raises(ValueError):
        am.forward_kinematics([-1], [[0, 0, 0]], np.zeros((1, 1, 3)), np.zeros((1, 1, 4)))


def test_write_read_round_trip():
    b = bvh.parse(synthetic(3))
    # random float64 values (more digits than any file holds) come back bit for bit
    b.motion = b.motion + np.random.default_rng(1).normal(size=b.motion.shape) / 3
    b2 = bvh.parse(b.to_text())
    assert [j.name for j in b2.joints] == [j.name for j in b.joints]
    assert [j.channels for j in b2.joints] == [j.channels for j in b.joints]
    np.testing.assert_array_equal(b2.motion, b.motion)
    np.testing.assert_array_equal([j.offset for j in b2.joints], [j.offset for j in b.joints])
    np.testing.assert_array_equal(b2.world_positions(), b.world_positions())


def test_real_write_read_round_trip(tmp_path):
    b = bvh.read(real_file(BVH_DIR / "Boxing_Toes.bvh"))
    b.write(tmp_path / "out.bvh")
    b2 = bvh.read(tmp_path / "out.bvh")
    np.testing.assert_array_equal(b2.motion, b.motion)
    np.testing.assert_array_equal(b2.world_positions(), b.world_positions())
    assert sum(len(j.end_sites) for j in b2.joints) == sum(len(j.end_sites) for j in b.joints)


def six_channel(frames: int = 4, seed: int = 2) -> str:
    """Every joint with six channels whose position channels equal its OFFSET, as
    Blender's BVH exporter writes a rig with translatable bones."""
    rng = np.random.default_rng(seed)
    offs = [rng.normal(size=3) * 10 for _ in range(5)]
    offs[0] = np.array([1.5, 90.0, -3.0])
    lines, depth = ["HIERARCHY"], 0
    ch = "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
    for k, off in enumerate(offs):
        ind = "  " * depth
        lines += [f"{ind}{'ROOT' if k == 0 else 'JOINT'} J{k}", ind + "{"]
        lines += [f"{ind}  OFFSET {' '.join(repr(float(x)) for x in off)}", f"{ind}  {ch}"]
        depth += 1
    lines += ["  " * depth + "End Site", "  " * depth + "{", "  " * depth + "  OFFSET 0 5 0"]
    lines.append("  " * depth + "}")
    lines += ["  " * d + "}" for d in range(depth - 1, -1, -1)]
    lines += ["MOTION", f"Frames: {frames}", "Frame Time: 0.0333333"]
    for _ in range(frames):
        row = []
        for off in offs:
            row += [repr(float(x)) for x in off]
            row += [f"{x:.4f}" for x in rng.uniform(-90, 90, 3)]
        lines.append(" ".join(row))
    return "\n".join(lines) + "\n"


def test_six_channel_file_keeps_its_bone_lengths():
    b = bvh.parse(six_channel(), "six.bvh")
    assert b.positions == "replace"
    lengths = np.array([np.linalg.norm(j.offset) for j in b.joints[1:]])
    w = b.world_positions()
    for f in range(b.n_frames):
        bones = np.linalg.norm(w[f, 1:] - w[f, :-1], axis=1)
        np.testing.assert_allclose(bones, lengths, rtol=1e-12)
    np.testing.assert_allclose(w[:, 0], np.tile(b.joints[0].offset, (b.n_frames, 1)))
    np.testing.assert_allclose(w, reference_fk(b, np.arange(b.n_frames)), atol=1e-10)
    # the additive reading (three.js's BVHLoader) doubles every bone
    add = bvh.parse(six_channel(), "six.bvh", positions="add")
    wa = add.world_positions()
    np.testing.assert_allclose(
        np.linalg.norm(wa[0, 1:] - wa[0, :-1], axis=1), 2 * lengths, rtol=1e-12
    )
    # and the scene the capture becomes keeps the lengths too
    scene, clip, objs = b.to_scene()
    _check_scene_against_fk(b, objs, clip, range(b.n_frames))


@pytest.mark.parametrize("name", REAL)
def test_real_cmu_files_read_the_same_either_way(name):
    """Root-only position channels and a zero root OFFSET: replace = add."""
    path = real_file(BVH_DIR / name)
    b, a = bvh.read(path), bvh.read(path, positions="add")
    assert all(not any(c.endswith("position") for c in j.channels) for j in b.joints[1:])
    np.testing.assert_array_equal(b.world_positions(), a.world_positions())


def test_writing_for_the_other_reading_keeps_the_skeleton():
    add = bvh.parse(six_channel(), positions="add")
    # written for Blender (replace), read back the default way: the same positions
    back = bvh.parse(add.to_text())
    np.testing.assert_allclose(back.world_positions(), add.world_positions(), atol=1e-9)
    # written for three.js (add), read back additively: unchanged, bit for bit
    again = bvh.parse(add.to_text("add"), positions="add")
    np.testing.assert_array_equal(again.motion, add.motion)
    rep = bvh.parse(six_channel())
    np.testing.assert_allclose(
        bvh.parse(rep.to_text("add"), positions="add").world_positions(),
        rep.world_positions(),
        atol=1e-9,
    )
    assert rep.with_positions("replace") is rep


def test_positions_mode_must_be_known(tmp_path):
    with pytest.raises(ValueError, match="positions must be"):
        bvh.parse(six_channel(), positions="sum")
    with pytest.raises(ValueError, match="positions must be"):
        bvh.read(tmp_path / "none.bvh", positions="")
    with pytest.raises(ValueError, match="positions must be"):
        bvh.parse(six_channel()).to_text("both")


def _check_scene_against_fk(b: bvh.Bvh, scene_objs, clip, frames) -> None:
    w = b.world_positions()
    for f in frames:
        clip.apply(f * b.frame_time)
        got = np.array([np.asarray(o.transform.position) for o in scene_objs])
        # the scene is in Unity's frame: the BVH's (right-handed, +Y up) x mirrored
        np.testing.assert_allclose(got, w[f] * [-1, 1, 1], atol=1e-6 * max(1, np.abs(w).max()))


def test_to_scene_matches_fk():
    b = bvh.parse(synthetic(1, frames=9))
    scene, clip, objs = b.to_scene()
    _check_scene_against_fk(b, objs, clip, range(9))


@pytest.mark.parametrize("name", ["01_01.bvh", "Boxing_Toes.bvh"])
def test_real_bvh_to_gltf_to_import_agrees_with_fk(name, tmp_path):
    src = real_file(BVH_DIR / name)
    out = tmp_path / "capture.glb"
    assert bvh2gltf.main([str(src), str(out)]) == 0
    from test_interop_gltf import validate

    (report,) = validate(out)
    assert report["errors"] == 0, report["messages"]
    b = bvh.read(src)
    asset = gltf.read(out)
    objs = [asset.scene.find(j.name) for j in b.joints]
    assert all(o is not None for o in objs)
    # float32 keys in the glTF: compare at a few frames with a float32-sized tolerance
    w = b.world_positions()
    for f in (0, 1, b.n_frames // 2, b.n_frames - 1):
        asset.clips[0].apply(f * b.frame_time)
        got = np.array([np.asarray(o.transform.position) for o in objs])
        np.testing.assert_allclose(got, w[f] * [-1, 1, 1], atol=1e-4 * np.abs(w).max())


def test_bvh2gltf_reports_errors(tmp_path, capsys):
    bad = tmp_path / "bad.bvh"
    bad.write_text("HIERARCHY\nROOT a\n{\n")
    assert bvh2gltf.main([str(bad), str(tmp_path / "o.glb")]) == 1
    assert "bad.bvh" in capsys.readouterr().err


@pytest.mark.parametrize(
    "text, match",
    [
        ("", "HIERARCHY"),
        ("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\n}\n", "MOTION"),
        ("HIERARCHY\nROOT a\n{\nOFFSET 0 0 x\n}\nMOTION\nFrames: 0\nFrame Time: 1\n", "line 4"),
        ("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 7\n}\nMOTION\n", "channel count"),
        ("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Wrot\n}\nMOTION\n", "unknown channel"),
        (
            "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\n"
            "MOTION\nFrames: 1000000000000\nFrame Time: 0.1\n1\n",
            "Frames says",
        ),
        (
            "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\n"
            "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2\n",
            "line 10: 2 values",
        ),
        (
            "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\n"
            "MOTION\nFrames: 1\nFrame Time: 0\n1\n",
            "Frame Time",
        ),
        ("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\n}\n}\nMOTION\n", "unmatched"),
        ("HIERARCHY\nJOINT a\n{\nOFFSET 0 0 0\n}\nMOTION\n", "not allowed"),
    ],
)
def test_malformed_bvh_errors_name_the_line(text, match):
    with pytest.raises(FormatError, match=match) as e:
        bvh.parse(text, "t.bvh")
    assert "t.bvh" in str(e.value)


def test_real_extra_frame_line_is_tolerated_and_reported():
    b = bvh.read(real_file(BVH_DIR / "Boxing_Toes.bvh"))
    assert b.n_frames == 3069
    assert b.warnings and "ignored" in b.warnings[0]
