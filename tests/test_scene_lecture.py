"""The lecture's scene (armillary.scene.lecture): layout, behaviours, hierarchy."""

from __future__ import annotations

import math

import numpy as np
import pytest

from armillary import Mover, Orbit
from armillary.scene import lecture
from conftest import close, trs_np


def local(t):
    return trs_np(t.local_position, t.local_rotation, t.local_scale)


def test_layout():
    s = lecture()
    names = [o.name for o in s.objects]
    assert names == ["Plane", "Capsule", "Cube", "Sphere"]
    kinds = [o.primitive for o in s.objects]
    assert kinds == ["plane", "capsule", "cube", "sphere"]
    assert close(s.find("Plane").transform.local_scale, (10, 10, 10))
    assert close(s.find("Capsule").transform.position, (0, 1, 0))
    cube, sphere = s.find("Cube"), s.find("Cube/Sphere")
    assert close(cube.transform.position, (5, 1, 0))
    assert sphere.transform.parent == cube.transform
    assert close(sphere.transform.local_position, (1, 0, 0))
    assert close(sphere.transform.local_scale, (0.7, 0.7, 0.7))
    assert isinstance(cube.get_component(Mover), Mover)
    assert isinstance(sphere.get_component(Orbit), Orbit)


@pytest.mark.parametrize("seconds", [0.3, 1.0, 2.7])
def test_sphere_world_is_cube_local_times_sphere_local(seconds):
    s = lecture()
    s.run(seconds, fps=60)
    cube, sphere = s.find("Cube").transform, s.find("Cube/Sphere").transform
    world = local(cube) @ local(sphere)
    assert close(sphere.position, world[:3, 3], atol=1e-12)
    assert close(np.asarray(sphere.local_to_world_matrix), world, atol=1e-12)


@pytest.mark.parametrize("seconds", [0.5, 1.25, 3.0])
def test_closed_form_after_simulated_time(seconds):
    # Mover defaults: x = 5 + sin(2π t / 2); Orbit defaults: 90°/s about +y through the Cube,
    # so the offset (1, 0, 0) turns to (cos θ, 0, −sin θ) (left-handed,
    # docs/unity-semantics.md §1.2).
    s = lecture()
    r = s.run(seconds, fps=50)
    t = r.times[-1]
    cube_x = 5 + math.sin(2 * math.pi * t / 2)
    theta = math.radians(90 * t)
    assert close(r.positions[-1, r.node("Cube")], (cube_x, 1, 0), atol=1e-9)
    want = (cube_x + math.cos(theta), 1, -math.sin(theta))
    assert close(r.positions[-1, r.node("Sphere")], want, atol=1e-9)
    assert close(r.scales[-1, r.node("Sphere")], (0.7, 0.7, 0.7), atol=1e-12)


def test_child_follows_parent():
    s = lecture()
    s.run(0.4, fps=30)
    cube, sphere = s.find("Cube").transform, s.find("Cube/Sphere").transform
    before = np.asarray(sphere.position) - np.asarray(cube.position)
    cube.position = (-3, 2, 7)
    after = np.asarray(sphere.position) - np.asarray(cube.position)
    assert close(after, before, atol=1e-12)
    cube.rotate(0, 90, 0)
    assert close(sphere.position, np.asarray(cube.transform_point(sphere.local_position)))
