"""Keyframe animation data shared by the glTF and BVH readers and writers.

A :class:`Clip` is a list of :class:`Channel` s; each channel animates one property
("translation", "rotation" or "scale", glTF's names) of one :class:`~armillary.GameObject`'s
*local* transform, or the morph-target weights ("weights") of the mesh the object draws,
with keys and an interpolation ("step", "linear", "cubic"). Sampling is the core's
:class:`~armillary.Vec3Track` / :class:`~armillary.QuatTrack`; cubic rotation channels with
tangents are glTF CUBICSPLINE (Hermite on the components, normalised), cubic rotation
channels without tangents are squad. A weights channel of ``T`` morph targets is sampled
component by component (glTF 2.0 §3.11 "Animations": weights interpolate linearly, never
spherically) by ``ceil(T / 3)`` core vector tracks holding three weights each.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from armillary._core import QuatTrack, Vec3Track
from armillary.scene import GameObject, Scene

__all__ = ["Channel", "Clip", "FormatError", "WeightsTrack", "bake"]

PATHS = ("translation", "rotation", "scale", "weights")
INTERPOLATIONS = ("step", "linear", "cubic")


class FormatError(ValueError):
    """A file that is not valid glTF 2.0 or BVH (or uses a feature armillary does not read).

    The message names the file and the JSON path (``nodes[3].children[0]``) or the BVH
    line number.

    Examples
    --------
    >>> from armillary.interop import FormatError, bvh
    >>> try:
    ...     bvh.parse("ROOT Hips", name="broken.bvh")
    ... except FormatError as e:
    ...     print(e)
    broken.bvh: line 1: expected HIERARCHY
    """


class WeightsTrack:
    """Samples a vector of ``T`` weights per key (a glTF ``weights`` channel).

    glTF 2.0 §3.11 "Animations" and Appendix C "Spline Interpolation": STEP holds the
    previous key, LINEAR interpolates each weight linearly, CUBICSPLINE is the Hermite
    spline of each weight with its in/out tangents (per second, scaled by the key
    interval); the end values hold outside the keys. Weights are independent numbers, so
    the ``T`` of them are sampled by ``ceil(T / 3)`` core :class:`~armillary.Vec3Track` s
    of three weights each (the last padded with zeros).

    Parameters
    ----------
    times : array_like, shape (n,)
        Strictly increasing key times.
    values : array_like, shape (n, T)
    interpolation : {"step", "linear", "cubic"}
    in_tangents, out_tangents : array_like, shape (n, T), optional
        For "cubic" (without them, the core's Catmull-Rom tangents).

    Examples
    --------
    >>> from armillary.interop.animation import WeightsTrack
    >>> tr = WeightsTrack([0.0, 1.0], [[0.0, 1.0], [1.0, 0.0]], "linear")
    >>> tr([0.25])
    array([[0.25, 0.75]])
    """

    def __init__(
        self,
        times: npt.ArrayLike,
        values: npt.ArrayLike,
        interpolation: str = "linear",
        in_tangents: npt.ArrayLike | None = None,
        out_tangents: npt.ArrayLike | None = None,
    ) -> None:
        v = np.asarray(values, dtype=float)
        if v.ndim != 2 or v.shape[1] < 1:
            raise ValueError(f"values must have shape (n keys, T weights), got {v.shape}")
        self.count = v.shape[1]
        groups = -(-self.count // 3)

        def pad(a: npt.ArrayLike, what: str) -> npt.NDArray[np.float64]:
            a = np.asarray(a, dtype=float)
            if a.shape != v.shape:
                raise ValueError(f"{what} must have the values' shape {v.shape}, got {a.shape}")
            out = np.zeros((len(a), 3 * groups))
            out[:, : self.count] = a
            return out

        pv = pad(v, "values")
        tan: list[dict[str, Any]] = [{} for _ in range(groups)]
        if interpolation == "cubic" and (in_tangents is not None or out_tangents is not None):
            if in_tangents is None or out_tangents is None:
                raise ValueError("in_tangents and out_tangents come together")
            ti, to = pad(in_tangents, "in_tangents"), pad(out_tangents, "out_tangents")
            tan = [
                {"in_tangents": ti[:, 3 * g : 3 * g + 3], "out_tangents": to[:, 3 * g : 3 * g + 3]}
                for g in range(groups)
            ]
        ts = np.asarray(times, dtype=float)
        self.tracks = [
            Vec3Track(ts, np.ascontiguousarray(pv[:, 3 * g : 3 * g + 3]), interpolation, **tan[g])
            for g in range(groups)
        ]

    def __call__(self, t: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """The weights at times ``t`` (1-D), shape ``(len(t), T)``."""
        ts = np.asarray(t, dtype=float).reshape(-1)
        out = np.hstack([np.asarray(tr(ts)).reshape(len(ts), 3) for tr in self.tracks])
        return out[:, : self.count]

    @property
    def tangents(self) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """The (in, out) tangents per key, each (n, T)."""
        tin = np.hstack([tr.tangents[0] for tr in self.tracks])[:, : self.count]
        tout = np.hstack([tr.tangents[1] for tr in self.tracks])[:, : self.count]
        return tin, tout


@dataclass
class Channel:
    """One animated local property of one object.

    Attributes
    ----------
    target : GameObject
        The animated object.
    path : {"translation", "rotation", "scale", "weights"}
        The local property: ``local_position``, ``local_rotation`` (x, y, z, w) or
        ``local_scale``; or ``"weights"``, the morph-target weights of the object's mesh
        (glTF 2.0 §3.7.2.2 "Morph Targets"), ``T`` per key.
    times : ndarray, shape (n,)
        Strictly increasing key times in seconds.
    values : ndarray, shape (n, 3), (n, 4) or (n, T)
        Key values.
    interpolation : {"step", "linear", "cubic"}
        glTF STEP, LINEAR (slerp for rotations), CUBICSPLINE (with tangents).
    in_tangents, out_tangents : ndarray, shape like ``values``, optional
        Per-key derivatives (value per second) for "cubic".

    Examples
    --------
    >>> import armillary as am
    >>> from armillary.interop import Channel
    >>> cube = am.Scene().create("Cube")
    >>> ch = Channel(cube, "translation", [0.0, 2.0], [[0, 0, 0], [4, 0, 0]])
    >>> ch.name, ch.sample([0.5, 3.0])
    ('Cube.translation', array([[1., 0., 0.],
           [4., 0., 0.]]))
    """

    target: GameObject
    path: str
    times: npt.NDArray[np.float64]
    values: npt.NDArray[np.float64]
    interpolation: str = "linear"
    in_tangents: npt.NDArray[np.float64] | None = None
    out_tangents: npt.NDArray[np.float64] | None = None

    def __post_init__(self) -> None:
        if self.path not in PATHS:
            raise ValueError(f"path must be one of {PATHS}, got {self.path!r}")
        if self.interpolation not in INTERPOLATIONS:
            raise ValueError(
                f"interpolation must be one of {INTERPOLATIONS}, got {self.interpolation!r}"
            )
        self.times = np.asarray(self.times, dtype=float).reshape(-1)
        if self.path == "weights":
            v = np.asarray(self.values, dtype=float)
            k = v.size // max(len(self.times), 1) if v.ndim < 2 else v.shape[-1]
            if k < 1 or v.size != k * len(self.times):
                raise ValueError(
                    f"weights values must be (n keys, n targets) = ({len(self.times)}, T), "
                    f"got shape {v.shape}"
                )
        else:
            k = 4 if self.path == "rotation" else 3
        self.values = np.asarray(self.values, dtype=float).reshape(-1, k)
        for name in ("in_tangents", "out_tangents"):
            v = getattr(self, name)
            if v is not None:
                setattr(self, name, np.asarray(v, dtype=float).reshape(-1, k))
        self._track: Vec3Track | QuatTrack | WeightsTrack | None = None

    def track(self) -> Vec3Track | QuatTrack | WeightsTrack:
        """The core track that samples this channel (built once)."""
        if self._track is None:
            tan: dict[str, Any] = {}
            if self.interpolation == "cubic" and self.in_tangents is not None:
                tan = {"in_tangents": self.in_tangents, "out_tangents": self.out_tangents}
            if self.path == "weights":
                self._track = WeightsTrack(
                    self.times, self.values, self.interpolation, self.in_tangents, self.out_tangents
                )
            elif self.path == "rotation":
                self._track = QuatTrack(self.times, self.values, self.interpolation, **tan)
            else:
                self._track = Vec3Track(self.times, self.values, self.interpolation, **tan)
        return self._track

    def sample(self, t: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Values at times ``t``, shape ``(len(t), 3)``, ``(len(t), 4)`` or, for weights,
        ``(len(t), T)``."""
        return np.asarray(self.track()(np.asarray(t, dtype=float).reshape(-1)))

    @property
    def name(self) -> str:
        """``"<object name>.<path>"``."""
        return f"{self.target.name}.{self.path}"


@dataclass
class Clip:
    """A named list of channels (a glTF animation, a BVH take).

    Examples
    --------
    >>> import armillary as am
    >>> from armillary.interop import Channel, Clip
    >>> cube = am.Scene().create("Cube")
    >>> clip = Clip("Slide", [Channel(cube, "translation", [0, 2], [[0, 0, 0], [4, 0, 0]])])
    >>> clip.apply(1.5); clip.end
    2.0
    >>> cube.transform.local_position
    Vector3(3.0, 0.0, 0.0)
    """

    name: str = "Clip"
    channels: list[Channel] = field(default_factory=list)

    @property
    def start(self) -> float:
        """Earliest key time (0 for an empty clip)."""
        return min((float(c.times[0]) for c in self.channels), default=0.0)

    @property
    def end(self) -> float:
        """Latest key time (0 for an empty clip)."""
        return max((float(c.times[-1]) for c in self.channels), default=0.0)

    def apply(self, t: float) -> None:
        """Set every target's local property to its value at time ``t`` (weights channels
        are not a transform: :meth:`sample_weights`)."""
        for c in self.channels:
            if c.path == "weights":
                continue
            v = c.sample([t])[0]
            tr = c.target.transform
            if c.path == "translation":
                tr.local_position = v
            elif c.path == "rotation":
                tr.local_rotation = v
            else:
                tr.local_scale = v

    def sample_weights(self, t: float) -> dict[GameObject, npt.NDArray[np.float64]]:
        """The morph-target weights at time ``t`` of every object a weights channel
        animates, shape (T,) each (give them to
        :meth:`armillary.interop.gltf.GltfMesh.morphed_vertices`)."""
        return {c.target: c.sample([t])[0] for c in self.channels if c.path == "weights"}


def bake(scene: Scene, seconds: float, fps: float = 60.0, name: str = "Run") -> Clip:
    """Run ``scene`` like :meth:`Scene.run` (``round(seconds * fps)`` steps of ``1/fps``)
    and record every object's local position, rotation and scale at each frame, as LINEAR
    channels (only for properties that change). Times start at 0.

    Returns
    -------
    Clip
        One channel per changing property; the scene is left at the final frame.

    Examples
    --------
    >>> import armillary as am
    >>> from armillary.interop import bake
    >>> clip = bake(am.scene.lecture(), seconds=1.0, fps=10)
    >>> [c.name for c in clip.channels], len(clip.channels[0].times), clip.end
    (['Cube.translation', 'Sphere.translation', 'Sphere.rotation'], 11, 1.0)
    """
    seconds, fps = float(seconds), float(fps)
    if not (math.isfinite(seconds) and seconds >= 0 and math.isfinite(fps) and fps > 0):
        raise ValueError(f"seconds must be >= 0 and fps > 0 (finite), got {seconds}, {fps}")
    n = int(round(seconds * fps))
    objs = scene.objects
    rec = np.empty((n + 1, len(objs), 10))
    for k in range(n + 1):
        if k > 0:
            scene.step(1.0 / fps)
        for j, o in enumerate(objs):
            t = o.transform
            rec[k, j, :3] = np.asarray(t.local_position)
            rec[k, j, 3:7] = np.asarray(t.local_rotation)
            rec[k, j, 7:] = np.asarray(t.local_scale)
    times = np.arange(n + 1) / fps
    clip = Clip(name)
    for j, o in enumerate(objs):
        for path, sl in (("translation", slice(0, 3)), ("rotation", slice(3, 7))):
            v = rec[:, j, sl]
            if n > 0 and np.ptp(v, axis=0).max() > 0:
                clip.channels.append(Channel(o, path, times, v, "linear"))
        v = rec[:, j, 7:]
        if n > 0 and np.ptp(v, axis=0).max() > 0:
            clip.channels.append(Channel(o, "scale", times, v, "linear"))
    return clip
