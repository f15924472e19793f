"""The ``armillary`` command (``armillary.cli``): its subcommands, their help, and the
dispatch of ``armillary convert`` to files (BVH to glTF) and to rotation numbers
(tests/test_cli_convert.py tests those numbers)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from armillary.cli import main


def test_help_on_every_subcommand():
    for sub in ([], ["demo"], ["convert"], ["plot"], ["tour"]):
        r = subprocess.run(
            [sys.executable, "-m", "armillary.cli", *sub, "--help"],
            capture_output=True,
            text=True,
            timeout=60,
        )
        assert r.returncode == 0 and "usage: armillary" in r.stdout


def test_demo_without_viser_is_a_one_line_error(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "viser", None)  # import viser -> ImportError
    code = main(["demo"])
    err = capsys.readouterr().err
    assert code != 0
    assert "pip install 'armillary[demo]'" in err and len(err.strip().splitlines()) == 1


def test_convert_bvh_to_glb_and_back(tmp_path):
    """`armillary convert in.bvh out.glb` (the interop issue) writes a glTF that imports.
    (That its joints agree with the BVH's own FK is tests/test_interop_bvh.py's
    test_real_bvh_to_gltf_to_import_agrees_with_fk, on the same converter.)"""
    import numpy as np

    from armillary.cli import main
    from armillary.interop import bvh, gltf

    src = tmp_path / "two.bvh"
    src.write_text(
        "HIERARCHY\nROOT hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
        "Zrotation Xrotation Yrotation\n JOINT knee\n {\n  OFFSET 0 -1 0\n  CHANNELS 3 "
        "Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 -1 0\n  }\n }\n}\n"
        "MOTION\nFrames: 2\nFrame Time: 0.5\n0 1 0 0 0 0 30 0 0\n1 1 0 10 20 30 0 45 0\n"
    )
    out = tmp_path / "two.glb"
    assert main(["convert", str(src), str(out)]) == 0
    asset = gltf.read(out)
    assert asset is not None
    fk = bvh.read(src).world_positions()
    assert fk.shape[0] == 2 and np.isfinite(fk).all()
    assert out.read_bytes()[:4] == b"glTF"


def test_convert_bvh_needs_an_output(tmp_path, capsys):
    from armillary.cli import main

    assert main(["convert", str(tmp_path / "x.bvh")]) == 1
    assert "out.glb" in capsys.readouterr().err
    assert main(["convert", "quaternionish", "1", "2"]) == 1
    assert "unknown representation" in capsys.readouterr().err


def test_many_bvh_files_convert_in_parallel_and_failures_do_not_stop_the_others(tmp_path, capsys):
    good = tmp_path / "walk.bvh"
    good.write_text(_TINY_BVH)
    other = tmp_path / "sub" / "run.bvh"
    other.parent.mkdir()
    other.write_text(good.read_text())
    broken = tmp_path / "broken.bvh"
    broken.write_text("HIERARCHY\nROOT Hips\n{\n")
    out = tmp_path / "out"
    code = main(
        ["convert", str(good), str(broken), str(other), "--output-dir", str(out), "--workers", "2"]
    )
    o, e = capsys.readouterr()
    assert code == 1
    assert "wrote 2 of 3 files" in o and f"failed: {broken}" in e and "FormatError" in e
    assert (out / "walk.glb").stat().st_size > 0 and (out / "run.glb").stat().st_size > 0
    assert not (out / "broken.glb").exists()
    code = main(["convert", str(good), str(good), "--output-dir", str(out)])
    assert code != 0 and "same file name" in capsys.readouterr().err


_TINY_BVH = """HIERARCHY
ROOT Hips
{
  OFFSET 0.0 0.0 0.0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0.0 10.0 0.0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0.0 5.0 0.0
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.0333333
0 90 0 0 0 0 0 0 0
0 90 0 10 0 0 5 0 0
0 90 0 20 0 0 10 0 0
"""


def test_many_bvh_files_on_a_dask_cluster_equal_the_in_process_ones(tmp_path, capsys):
    distributed = pytest.importorskip("distributed")
    from armillary.interop import gltf

    files = []
    for i in range(3):
        f = tmp_path / f"take{i}.bvh"
        f.write_text(_TINY_BVH.replace("0 90 0 20", f"0 90 0 {20 + i}"))
        files.append(str(f))
    here, there = tmp_path / "here", tmp_path / "there"
    assert main(["convert", *files, "--output-dir", str(here), "--workers", "1"]) == 0
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        code = main(
            [
                "convert",
                *files,
                "--output-dir",
                str(there),
                "--scheduler",
                cluster.scheduler_address,
            ]
        )
    assert code == 0, capsys.readouterr().err
    for i in range(3):
        a, b = (gltf.read(d / f"take{i}.glb") for d in (here, there))
        assert (here / f"take{i}.glb").read_bytes() == (there / f"take{i}.glb").read_bytes()
        assert len(a.clips) == len(b.clips) == 1
