"""Interpolation: in-between frames for orientations and positions.

Quaternion interpolation (``slerp``, ``nlerp``, ``squad``, ``SquadSpline`` (C¹) and
``QuatRotationSpline`` (C², scipy's method, over quaternion arrays; ``armillary.RotationSpline``
is scipy's class, over ``Rotation`` objects)), Catmull-Rom
position curves (``CatmullRom``), keyframe tracks (``Vec3Track``, ``QuatTrack``),
path-controlled motion (``PathMotion``) and, for teaching, Euler-angle blending
(``lerp_euler``, ``unwrap_euler``, ``euler_interpolation_pitfall``).

All computation is in the Rust core; sampling at an array of times runs there without the
GIL. Conventions (quaternion order (x, y, z, w), degrees for Euler triples, radians
nowhere here) are in docs/conventions.md.
"""

from __future__ import annotations

from typing import NamedTuple

from armillary._core import (
    CatmullRom,
    PathMotion,
    Quaternion,
    QuatRotationSpline,
    QuatTrack,
    SquadSpline,
    Vec3Track,
    Vector3,
    lerp_euler,
    nlerp,
    slerp,
    squad,
    squad_control_point,
    unflip,
    unwrap_euler,
)

__all__ = [
    "CatmullRom",
    "EulerPitfall",
    "PathMotion",
    "QuatRotationSpline",
    "QuatTrack",
    "SquadSpline",
    "Vec3Track",
    "euler_interpolation_pitfall",
    "lerp_euler",
    "nlerp",
    "slerp",
    "squad",
    "squad_control_point",
    "unflip",
    "unwrap_euler",
]


class EulerPitfall(NamedTuple):
    """The result of :func:`euler_interpolation_pitfall` (angles in degrees).

    Examples
    --------
    >>> r = euler_interpolation_pitfall()
    >>> round(r.key_difference, 6), round(r.disagreement, 3)
    (0.0, 180.0)
    """

    key_difference: float
    """Angle between the two start keys: 0, they are the same orientation."""
    halfway_a: Quaternion
    """Orientation of the component-wise Euler blend from the first key."""
    halfway_b: Quaternion
    """Orientation of the component-wise Euler blend from the second key."""
    disagreement: float
    """Angle between ``halfway_a`` and ``halfway_b``: not 0, that is the pitfall."""
    slerp: Quaternion
    """The slerp in-between from the first key's quaternion: a true halfway orientation.
    (For the lecture's 180° key the short way is ambiguous: turning either way is 90°.)"""
    blend_a: Vector3
    """The blended triple itself, ``a + (target - a) t`` component-wise: the numbers the
    blend produces (``halfway_a.euler_angles`` reads back other numbers for the same
    orientation)."""
    blend_b: Vector3
    """The blended triple from the second key, ``b + (target - b) t``."""


def euler_interpolation_pitfall(
    a: Vector3 | tuple[float, float, float] = (0.0, 180.0, 0.0),
    b: Vector3 | tuple[float, float, float] = (180.0, 0.0, 180.0),
    target: Vector3 | tuple[float, float, float] = (0.0, 0.0, 0.0),
    t: float = 0.5,
) -> EulerPitfall:
    """Show the lecture's Euler-interpolation problem.

    Euler triples ``a`` and ``b`` (Unity's ``Quaternion.euler`` order, degrees) name the same
    orientation, yet blending each component-wise toward ``target`` gives different
    in-betweens. Slerp works on the orientation itself, not on its spelling as a triple.

    Parameters
    ----------
    a, b : Vector3 or sequence of 3 floats
        Two Euler triples of the same orientation (defaults: the lecture's (0, 180, 0) and
        (180, 0, 180)).
    target : Vector3 or sequence of 3 floats
        The other key (default (0, 0, 0)).
    t : float
        Blend parameter (default 0.5, "halfway").

    Returns
    -------
    EulerPitfall
        Angles in degrees and the three in-between orientations.

    Examples
    --------
    >>> r = euler_interpolation_pitfall()
    >>> round(r.key_difference, 6), round(r.disagreement, 3)
    (0.0, 180.0)
    """
    qa, qb, qt = Quaternion.euler(a), Quaternion.euler(b), Quaternion.euler(target)
    ea, eb = lerp_euler(a, target, t), lerp_euler(b, target, t)
    ha, hb = Quaternion.euler(ea), Quaternion.euler(eb)
    return EulerPitfall(
        key_difference=Quaternion.angle(qa, qb),
        halfway_a=ha,
        halfway_b=hb,
        disagreement=Quaternion.angle(ha, hb),
        slerp=slerp(qa, qt, t),
        blend_a=Vector3(*ea),
        blend_b=Vector3(*eb),
    )
