"""BVH (Biovision hierarchy) motion capture: read, write, forward kinematics, to a scene.

A BVH file has a ``HIERARCHY`` of joints (``ROOT`` / ``JOINT`` with an ``OFFSET`` from the
parent, ``CHANNELS`` and optional ``End Site`` s) and a ``MOTION`` section (``Frames:``,
``Frame Time:`` and one line of channel values per frame). Semantics used here, the common
reading of the format (e.g. the CMU captures shipped with assimp's test models):

- a joint's local transform is ``T(t) · R``, where ``R`` is the product of the rotation
  channels **in the order they are listed**, each about the joint's own (rotated) axes:
  ``Zrotation Xrotation Yrotation`` is ``Rz·Rx·Ry``, the intrinsic sequence "ZXY" of
  docs/conventions.md, in degrees;
- ``t`` is the ``OFFSET``, except that **position channels replace it**: each listed
  ``Xposition``/``Yposition``/``Zposition`` is that component of the joint's local
  translation (an axis without a channel keeps its OFFSET component). This is how
  Blender's BVH importer and exporter (``io_anim_bvh``: the channels hold the joint's full
  local position) and bvhio read and write six-channel joints; for the usual files, whose
  root's OFFSET is zero and whose other joints have no position channels (the CMU
  captures), it is the same as adding. ``positions="add"`` reads ``t = OFFSET + position
  channels`` instead, as three.js's ``BVHLoader`` does;
- any order and any subset of the six channels on any joint;
- the file's numbers are in its own frame, taken as right-handed, +Y up (glTF/OpenGL);
  :meth:`Bvh.to_scene` converts to Unity's frame with the x mirror (the ``gltf`` profile).

World positions come from the core's batch forward kinematics
(:func:`armillary.forward_kinematics`); Euler → quaternion from the core's batch kernel
(:func:`armillary.batch.euler_to_quat`). Malformed files raise
:class:`~armillary.interop.FormatError` with the line number; the frame count is checked
against the lines actually present (a lying count allocates nothing).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from armillary import batch, profiles
from armillary._core import forward_kinematics
from armillary.interop.animation import Channel, Clip, FormatError
from armillary.scene import GameObject, Scene

__all__ = ["Bvh", "Joint", "parse", "read"]

CHANNELS = ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation")
#: How position channels combine with the OFFSET: "replace" (Blender, bvhio) or "add"
#: (three.js's BVHLoader).
POSITION_MODES = ("replace", "add")


def _check_positions(positions: str) -> str:
    if positions not in POSITION_MODES:
        raise ValueError(f"positions must be 'replace' or 'add', got {positions!r}")
    return positions


#: Largest file read (bytes).
MAX_BYTES = 1 << 30


@dataclass
class Joint:
    """One BVH joint.

    Attributes
    ----------
    name : str
    parent : int
        Index of the parent joint, −1 for a root. Parents come before children.
    offset : ndarray, shape (3,)
    channels : list of str
        Channel names in file order (``"Xposition"``, ``"Zrotation"``, …).
    end_sites : list of ndarray, shape (3,)
        Offsets of the joint's ``End Site`` s.

    Examples
    --------
    >>> import numpy as np
    >>> from armillary.interop.bvh import Joint
    >>> hips = Joint("Hips", -1, np.zeros(3), ["Zrotation", "Xrotation", "Yrotation"])
    >>> hips.rotation_sequence, Joint("Knee", 0, np.zeros(3), ["Xrotation"]).rotation_sequence
    ('ZXY', 'XYZ')
    """

    name: str
    parent: int
    offset: npt.NDArray[np.float64]
    channels: list[str]
    end_sites: list[npt.NDArray[np.float64]] = field(default_factory=list)

    @property
    def rotation_sequence(self) -> str:
        """The intrinsic Euler sequence of the rotation channels, padded with the missing
        axes (which then have angle 0): ``"ZXY"`` for Zrotation Xrotation Yrotation."""
        rot = [c[0] for c in self.channels if c.endswith("rotation")]
        rot += [a for a in "XYZ" if a not in rot]
        return "".join(rot)


@dataclass
class Bvh:
    r"""A parsed BVH file (numbers in the file's own frame and units).

    Attributes
    ----------
    joints : list of Joint
        In file order (parents first).
    frame_time : float
        Seconds per frame.
    motion : ndarray, shape (n_frames, n_channels)
        Channel values, columns in the order the channels appear in the hierarchy.
    warnings : list of str
        What the reader tolerated (lines after the declared frames).
    positions : {"replace", "add"}
        How the position channels of ``motion`` combine with the OFFSETs (module
        docstring): "replace" (the default, Blender's and bvhio's reading) or "add"
        (three.js's BVHLoader).

    Examples
    --------
    >>> from armillary.interop import bvh
    >>> b = bvh.parse("HIERARCHY\nROOT Hips { OFFSET 0 0 0 CHANNELS 1 Zrotation\n"
    ...               "JOINT Knee { OFFSET 0 -1 0 } }\nMOTION\nFrames: 2\nFrame Time: 0.5\n0\n90\n")
    >>> [j.name for j in b.joints], b.n_frames, b.times
    (['Hips', 'Knee'], 2, array([0. , 0.5]))
    >>> b.world_positions()[1].round(6) + 0.0   # frame 1: Hips turned 90 degrees about z
    array([[0., 0., 0.],
           [1., 0., 0.]])
    """

    joints: list[Joint]
    frame_time: float
    motion: npt.NDArray[np.float64]
    warnings: list[str] = field(default_factory=list)
    positions: str = "replace"

    @property
    def n_frames(self) -> int:
        return int(self.motion.shape[0])

    @property
    def times(self) -> npt.NDArray[np.float64]:
        """Frame times, ``k * frame_time``, shape (n_frames,)."""
        return np.arange(self.n_frames, dtype=np.float64) * float(self.frame_time)

    def _columns(self) -> list[list[int]]:
        cols, k = [], 0
        for j in self.joints:
            cols.append(list(range(k, k + len(j.channels))))
            k += len(j.channels)
        return cols

    def local_transforms(self) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """Per frame and joint: position-channel translations (F, J, 3) (without the
        offset) and rotations (F, J, 4) (x, y, z, w) in the file's frame."""
        f, n = self.n_frames, len(self.joints)
        trans = np.zeros((f, n, 3))
        rots = np.zeros((f, n, 4))
        rots[..., 3] = 1.0
        for ji, (j, cols) in enumerate(zip(self.joints, self._columns())):
            ang = np.zeros((f, 3))
            seq = j.rotation_sequence
            for c, col in zip(j.channels, cols):
                axis = "XYZ".index(c[0])
                if c.endswith("position"):
                    trans[:, ji, axis] = self.motion[:, col]
                else:
                    ang[:, seq.index(c[0])] = self.motion[:, col]
            if any(c.endswith("rotation") for c in j.channels) and f:
                rots[:, ji] = batch.euler_to_quat(ang, seq, degrees=True)
        return trans, rots

    def local_translations(self) -> npt.NDArray[np.float64]:
        """Every joint's local translation per frame, shape (n_frames, n_joints, 3): the
        OFFSET with the position channels replacing (``positions="replace"``) or added to
        (``"add"``) its components."""
        _check_positions(self.positions)
        trans, _ = self.local_transforms()
        offsets = np.array([j.offset for j in self.joints]).reshape(-1, 3)
        out = offsets[None] + trans
        if self.positions == "replace":
            for ji, j in enumerate(self.joints):
                for c in j.channels:
                    if c.endswith("position"):
                        axis = "XYZ".index(c[0])
                        out[:, ji, axis] = trans[:, ji, axis]
        return out

    def world_positions(self) -> npt.NDArray[np.float64]:
        """Every joint's world position per frame, (n_frames, n_joints, 3), in the file's
        frame (the core's batch forward kinematics)."""
        _, r = self.local_transforms()
        t = self.local_translations()
        zero = np.zeros((len(self.joints), 3))
        return forward_kinematics([j.parent for j in self.joints], zero, t, r)

    def with_positions(self, positions: str) -> Bvh:
        """The same motion with its position channels rewritten for the other reading.

        ``b.with_positions("add")`` gives a :class:`Bvh` whose every joint has the same
        local translations as ``b``'s when read additively (each position channel minus
        its OFFSET component, or plus it the other way round).

        Parameters
        ----------
        positions : {"replace", "add"}

        Returns
        -------
        Bvh
            A copy (``self`` is not changed); ``self`` itself if nothing changes.
        """
        _check_positions(positions)
        if positions == self.positions:
            return self
        motion = self.motion.copy()
        sign = 1.0 if positions == "replace" else -1.0
        for j, cols in zip(self.joints, self._columns()):
            for c, col in zip(j.channels, cols):
                if c.endswith("position"):
                    motion[:, col] += sign * j.offset["XYZ".index(c[0])]
        return Bvh(self.joints, self.frame_time, motion, list(self.warnings), positions)

    def to_scene(
        self, frame: str = "gltf", name: str = "BVH"
    ) -> tuple[Scene, Clip, list[GameObject]]:
        """The skeleton as a :class:`~armillary.Scene` (in Unity's frame, converted from
        profile ``frame``) at frame 0, and its motion as a :class:`Clip` (LINEAR keys at
        the frame times: a rotation channel per joint with rotation channels, a translation
        channel per joint with position channels). End sites become child objects named
        ``<joint>_End``.

        Returns
        -------
        (Scene, Clip, list of GameObject)
            The scene, the clip, and the object of each joint (in joint order).
        """
        fc = profiles.frame_change(frame, "unity")
        t, r = self.local_transforms()
        pos = fc.points(self.local_translations()) if len(self.joints) else t
        rot = fc.quats(r) if len(self.joints) else r
        scene = Scene(name)
        objs: list[GameObject] = []
        clip = Clip(name)
        times = self.times
        for ji, j in enumerate(self.joints):
            par = objs[j.parent] if j.parent >= 0 else None
            f0 = 0 if self.n_frames else None
            go = scene.create(
                j.name,
                parent=par,
                local_position=pos[f0, ji] if f0 is not None else fc.points(j.offset),
                local_rotation=rot[f0, ji] if f0 is not None else (0, 0, 0, 1),
            )
            objs.append(go)
            for e in j.end_sites:
                scene.create(f"{j.name}_End", parent=go, local_position=fc.points(e))
            if self.n_frames:
                if any(c.endswith("position") for c in j.channels):
                    clip.channels.append(Channel(go, "translation", times, pos[:, ji]))
                if any(c.endswith("rotation") for c in j.channels):
                    clip.channels.append(Channel(go, "rotation", times, rot[:, ji]))
        return scene, clip, objs

    def to_text(self, positions: str = "replace") -> str:
        """The file as BVH text (what :func:`parse` reads back, exactly).

        Parameters
        ----------
        positions : {"replace", "add"}
            The reading the text is written for: position channels are rewritten
            (:meth:`with_positions`) when it is not ``self.positions``, so a reader of that
            kind sees the same skeleton. The default is the default of :func:`parse` and of
            Blender's importer.
        """
        b = self.with_positions(positions)
        out = ["HIERARCHY"]
        kids: dict[int, list[int]] = {}
        for i, j in enumerate(b.joints):
            kids.setdefault(j.parent, []).append(i)

        def num(x: float) -> str:
            return repr(float(x))  # the shortest text that reads back to the same float

        # depth-first, iterative (deep skeletons must not overflow the stack): ("open", i,
        # depth) writes a joint's header and queues its children and its closing lines
        todo: list[tuple[str, int, int]] = [("open", r, 0) for r in reversed(kids.get(-1, []))]
        while todo:
            what, i, depth = todo.pop()
            j = b.joints[i]
            ind = "  " * depth
            if what == "close":
                for e in j.end_sites:
                    out.extend([f"{ind}  End Site", ind + "  {"])
                    out.extend([f"{ind}    OFFSET {' '.join(num(v) for v in e)}", ind + "  }"])
                out.append(ind + "}")
                continue
            out.append(f"{ind}{'ROOT' if j.parent < 0 else 'JOINT'} {j.name}")
            out.append(ind + "{")
            out.append(f"{ind}  OFFSET {' '.join(num(v) for v in j.offset)}")
            out.append(f"{ind}  CHANNELS {len(j.channels)} {' '.join(j.channels)}".rstrip())
            todo.append(("close", i, depth))
            todo.extend(("open", c, depth + 1) for c in reversed(kids.get(i, [])))

        out += ["MOTION", f"Frames: {b.n_frames}", f"Frame Time: {num(b.frame_time)}"]
        out += [" ".join(num(v) for v in row) for row in b.motion]
        return "\n".join(out) + "\n"

    def write(self, path: str | os.PathLike[str], positions: str = "replace") -> None:
        """Write :meth:`to_text` (for the reading ``positions``) to ``path``."""
        text = self.to_text(positions)
        with open(path, "w", encoding="ascii") as fh:
            fh.write(text)


def _number(tok: str, where: str) -> float:
    try:
        v = float(tok)
    except ValueError:
        raise FormatError(f"{where}: {tok!r} is not a number") from None
    if not math.isfinite(v):
        raise FormatError(f"{where}: {tok!r} is not finite")
    return v


def parse(text: str, name: str = "<string>", positions: str = "replace") -> Bvh:
    r"""Parse BVH text. Raises :class:`FormatError` naming ``name`` and the line.

    Parameters
    ----------
    text : str
        The file's contents.
    name : str
        The name errors give.
    positions : {"replace", "add"}
        How position channels combine with the OFFSET (module docstring): "replace"
        (Blender, bvhio; the default) or "add" (three.js's BVHLoader).

    Examples
    --------
    >>> from armillary.interop import bvh
    >>> text = ("HIERARCHY\nROOT Hips { OFFSET 0 0 0 CHANNELS 1 Zrotation\n"
    ...         "JOINT Knee { OFFSET 0 -1 0 } }\nMOTION\nFrames: 1\nFrame Time: 0.1\n90\n")
    >>> b = bvh.parse(text)
    >>> b.joints[1].parent, b.joints[1].offset, b.motion
    (0, array([ 0., -1.,  0.]), array([[90.]]))
    >>> bvh.parse(b.to_text()).motion == b.motion   # to_text writes what parse reads
    array([[ True]])
    """
    _check_positions(positions)
    lines = text.splitlines()
    toks: list[tuple[str, int]] = []
    motion_line = None
    for ln, line in enumerate(lines, 1):
        words = line.split()
        if words and words[0].upper() == "MOTION":
            motion_line = ln
            break
        toks += [(w, ln) for w in words]
    if not toks or toks[0][0].upper() != "HIERARCHY":
        raise FormatError(f"{name}: line 1: expected HIERARCHY")
    if motion_line is None:
        raise FormatError(f"{name}: line {len(lines)}: no MOTION section")
    joints: list[Joint] = []
    stack: list[int] = []  # open joints (−2 marks an End Site block)
    i = 1

    def at(k: int) -> tuple[str, int]:
        if k >= len(toks):
            raise FormatError(f"{name}: line {motion_line}: the hierarchy ends early")
        return toks[k]

    def expect(k: int, word: str) -> None:
        w, ln = at(k)
        if w != word:
            raise FormatError(f"{name}: line {ln}: expected {word!r}, got {w!r}")

    while i < len(toks):
        w, ln = toks[i]
        where = f"{name}: line {ln}"
        up = w.upper()
        if up in ("ROOT", "JOINT"):
            if (up == "ROOT") != (not stack) or (stack and stack[-1] == -2):
                raise FormatError(f"{where}: {w} is not allowed here")
            jn, _ = at(i + 1)
            expect(i + 2, "{")
            joints.append(Joint(jn, stack[-1] if stack else -1, np.zeros(3), []))
            stack.append(len(joints) - 1)
            i += 3
            seen_offset = False
            while True:
                w2, ln2 = at(i)
                u2 = w2.upper()
                if u2 == "OFFSET":
                    if seen_offset:
                        raise FormatError(f"{name}: line {ln2}: a second OFFSET")
                    joints[-1].offset = np.array(
                        [_number(at(i + k)[0], f"{name}: line {at(i + k)[1]}") for k in (1, 2, 3)]
                    )
                    seen_offset = True
                    i += 4
                elif u2 == "CHANNELS":
                    if joints[-1].channels:
                        raise FormatError(f"{name}: line {ln2}: a second CHANNELS")
                    cnt_tok, _ = at(i + 1)
                    if not (cnt_tok.isascii() and cnt_tok.isdigit()) or int(cnt_tok) > 6:
                        raise FormatError(f"{name}: line {ln2}: bad channel count {cnt_tok!r}")
                    cnt = int(cnt_tok)
                    chans = [at(i + 2 + k)[0] for k in range(cnt)]
                    for c in chans:
                        if c not in CHANNELS:
                            raise FormatError(f"{name}: line {ln2}: unknown channel {c!r}")
                    if len(set(chans)) != cnt:
                        raise FormatError(f"{name}: line {ln2}: a channel is repeated")
                    joints[-1].channels = chans
                    i += 2 + cnt
                else:
                    break
            if not seen_offset:
                raise FormatError(f"{where}: joint {jn!r} has no OFFSET")
        elif up == "END":
            if not stack or stack[-1] == -2:
                raise FormatError(f"{where}: End Site outside a joint")
            expect(i + 1, "Site")
            expect(i + 2, "{")
            expect(i + 3, "OFFSET")
            e = np.array([_number(at(i + k)[0], f"{name}: line {at(i + k)[1]}") for k in (4, 5, 6)])
            joints[stack[-1]].end_sites.append(e)
            expect(i + 7, "}")
            i += 8
        elif w == "}":
            if not stack:
                raise FormatError(f"{where}: unmatched '}}'")
            stack.pop()
            i += 1
        else:
            raise FormatError(f"{where}: unexpected {w!r}")
    if stack:
        raise FormatError(f"{name}: line {motion_line}: {len(stack)} joint(s) not closed")
    if not joints:
        raise FormatError(f"{name}: line {motion_line}: the hierarchy has no joints")

    # ---- MOTION
    rest = [(ln, line) for ln, line in enumerate(lines[motion_line:], motion_line + 1)]
    rest = [(ln, line.strip()) for ln, line in rest if line.strip()]

    def header(k: int, label: str) -> float:
        if k >= len(rest):
            raise FormatError(f"{name}: line {len(lines)}: missing {label!r}")
        ln, line = rest[k]
        if not line.lower().startswith(label.lower()):
            raise FormatError(f"{name}: line {ln}: expected {label!r}")
        return _number(line[len(label) :].strip(), f"{name}: line {ln}")

    n_frames_f = header(0, "Frames:")
    if n_frames_f < 0 or n_frames_f != int(n_frames_f):
        raise FormatError(f"{name}: line {rest[0][0]}: Frames must be a whole number >= 0")
    frame_time = header(1, "Frame Time:")
    if frame_time <= 0:
        raise FormatError(f"{name}: line {rest[1][0]}: Frame Time must be > 0")
    n_frames = int(n_frames_f)
    data = rest[2:]
    warnings = []
    if len(data) < n_frames:
        ln = data[-1][0] if data else rest[1][0]
        raise FormatError(f"{name}: line {ln}: Frames says {n_frames} but {len(data)} are given")
    if len(data) > n_frames:
        # real files do this (assimp's Boxing_Toes.bvh has one extra line): read what the
        # header declares, as other readers do, and say so
        warnings.append(
            f"line {data[n_frames][0]}: {len(data) - n_frames} line(s) after the "
            f"{n_frames} declared frames ignored"
        )
        data = data[:n_frames]
    n_ch = sum(len(j.channels) for j in joints)
    motion = np.empty((n_frames, n_ch))
    for k, (ln, line) in enumerate(data):
        vals = line.split()
        if len(vals) != n_ch:
            raise FormatError(f"{name}: line {ln}: {len(vals)} values, expected {n_ch}")
        try:
            motion[k] = np.array(vals, dtype=float)
        except ValueError:
            for v in vals:
                _number(v, f"{name}: line {ln}")
            raise
        if not np.isfinite(motion[k]).all():
            raise FormatError(f"{name}: line {ln}: values must be finite")
    return Bvh(joints, frame_time, motion, warnings, positions)


def read(path: str | os.PathLike[str], positions: str = "replace") -> Bvh:
    r"""Read a BVH file (ASCII/UTF-8); ``positions`` as for :func:`parse`.

    Examples
    --------
    >>> import os, tempfile
    >>> from armillary.interop import bvh
    >>> tmp = tempfile.TemporaryDirectory(); path = os.path.join(tmp.name, "take.bvh")
    >>> bvh.parse("HIERARCHY\nROOT Hips { OFFSET 0 0 0 CHANNELS 1 Yrotation }\n"
    ...           "MOTION\nFrames: 2\nFrame Time: 0.04\n0\n45\n").write(path)
    >>> b = bvh.read(path); tmp.cleanup()
    >>> b.joints[0].channels, b.frame_time, b.motion[:, 0]
    (['Yrotation'], 0.04, array([ 0., 45.]))
    """
    _check_positions(positions)
    path = os.fspath(path)
    try:
        if os.path.getsize(path) > MAX_BYTES:
            raise FormatError(f"{path}: larger than {MAX_BYTES} bytes")
        with open(path, "rb") as fh:
            raw = fh.read()
    except OSError as e:
        raise FormatError(f"{path}: cannot read: {e.strerror}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise FormatError(f"{path}: not text (byte {e.start})") from None
    return parse(text, path, positions)
