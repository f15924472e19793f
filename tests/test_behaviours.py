"""Behaviours: the step/start/update contract, Scene.run recording, and the built-ins."""

from __future__ import annotations

import math

import numpy as np
import pytest

from armillary import Behaviour, Mover, Orbit, PathFollower, Quaternion, Scene, Space, Spin
from conftest import close, same_rotation


class Log(Behaviour):
    def __init__(self, log, tag):
        super().__init__()
        self.log, self.tag = log, tag

    def start(self):
        self.log.append(("start", self.tag))

    def update(self, dt):
        self.log.append(("update", self.tag, dt))


def test_start_once_before_first_update_in_creation_order():
    s = Scene()
    log: list = []
    a = s.create("A")
    b = s.create("B")
    b.add_component(Log(log, "b1"))
    a.add_component(Log, log=log, tag="a1")
    a.add_component(Log(log, "a2"))
    s.step(0.5)
    s.step(0.25)
    assert log == [
        ("start", "a1"),
        ("start", "a2"),
        ("start", "b1"),
        ("update", "a1", 0.5),
        ("update", "a2", 0.5),
        ("update", "b1", 0.5),
        ("update", "a1", 0.25),
        ("update", "a2", 0.25),
        ("update", "b1", 0.25),
    ]
    assert s.time == 0.75 and s.frame_count == 2


def test_inactive_and_disabled_are_skipped():
    s = Scene()
    log: list = []
    p = s.create("P")
    c = s.create("C", parent=p)
    c.add_component(Log(log, "c"))
    d = s.create("D").add_component(Log(log, "d"))
    p.active = False
    d.enabled = False
    s.step(0.1)
    assert log == []
    p.active = True
    s.step(0.1)
    assert log == [("start", "c"), ("update", "c", 0.1)]


def test_behaviour_properties_and_components():
    s = Scene()
    o = s.create("O")
    m = o.add_component(Mover())
    assert m.game_object is o and m.transform == o.transform
    assert o.get_component(Mover) is m and o.get_component(Orbit) is None
    assert o.get_components(Behaviour) == [m]
    with pytest.raises(ValueError):
        s.create("X").add_component(m)
    with pytest.raises(TypeError):
        o.add_component(int)
    with pytest.raises(RuntimeError):
        _ = Mover().transform


def test_step_rejects_bad_dt_and_run_rejects_bad_fps():
    s = Scene()
    with pytest.raises(ValueError):
        s.step(float("nan"))
    with pytest.raises(ValueError):
        s.step(-1)
    with pytest.raises(ValueError):
        s.run(1, fps=0)


def test_run_records_every_node():
    s = Scene()
    a = s.create("A")
    s.create("B", parent=a, local_position=(1, 0, 0), local_scale=(2, 2, 2))
    a.add_component(Spin(degrees_per_second=90))
    r = s.run(1.0, fps=10)
    assert r.times.shape == (11,) and close(r.times, np.linspace(0, 1, 11))
    assert r.names == ["A", "B"]
    assert r.positions.shape == (11, 2, 3)
    assert r.rotations.shape == (11, 2, 4) and r.scales.shape == (11, 2, 3)
    b = r.node("B")
    assert close(r.positions[0, b], (1, 0, 0))
    assert close(r.positions[-1, b], (0, 0, -1))  # 90° about +y: (1,0,0) -> (0,0,-1)
    assert close(r.scales[:, b], np.full((11, 3), 2.0))
    assert same_rotation(r.rotations[-1, b], Quaternion.euler(0, 90, 0))
    with pytest.raises(KeyError):
        r.node("nope")


def test_mover_formula_and_defaults():
    s = Scene()
    o = s.create("O", local_position=(5, 1, 0))
    m = o.add_component(Mover(axis=(0, 0, 2), amplitude=0.5, period=4.0))
    for _ in range(3):
        s.step(0.5)
    want = np.array([5, 1, 0]) + np.array([0, 0, 2]) * 0.5 * math.sin(2 * math.pi * 1.5 / 4)
    assert close(o.transform.position, want)
    d = Mover()
    assert (tuple(d.axis), d.amplitude, d.period) == ((1.0, 0.0, 0.0), 1.0, 2.0)
    assert m.elapsed == 1.5
    with pytest.raises(ValueError):
        Mover(period=0)


def test_orbit_around_parent_and_target():
    s = Scene()
    p = s.create("P", local_position=(2, 0, 0))
    c = s.create("C", parent=p, local_position=(1, 0, 0))
    c.add_component(Orbit(degrees_per_second=30))
    for _ in range(3):
        s.step(1.0)  # 90° about +y through P
    assert close(c.transform.position, (2, 0, -1))
    assert same_rotation(c.transform.rotation, Quaternion.euler(0, 90, 0))
    t = s.create("T", local_position=(0, 0, 5))
    o = s.create("O", local_position=(0, 0, 6))
    o.add_component(Orbit(degrees_per_second=180, axis=(1, 0, 0), target=t.transform))
    s.step(1.0)
    assert close(o.transform.position, (0, 0, 4))
    with pytest.raises(ValueError):
        Orbit(axis=(0, 0, 0))


def test_spin_self_vs_world():
    s = Scene()
    a = s.create("A", local_rotation=Quaternion.euler(90, 0, 0))
    b = s.create("B", local_rotation=Quaternion.euler(90, 0, 0))
    a.add_component(Spin(90, axis=(0, 1, 0), space=Space.SELF))
    b.add_component(Spin(90, axis=(0, 1, 0), space=Space.WORLD))
    s.step(1.0)
    # docs/unity-semantics.md §5.6: the same 90° about y, self vs world, from Euler(90,0,0)
    assert same_rotation(a.transform.rotation, (0.5, 0.5, 0.5, 0.5))
    assert same_rotation(b.transform.rotation, (0.5, 0.5, -0.5, 0.5))


def test_path_follower_constant_speed_and_loop():
    s = Scene()
    o = s.create("O")
    pts = [(0, 0, 0), (3, 0, 0), (3, 4, 0)]
    f = o.add_component(PathFollower(pts, speed=2.0))
    s.step(0.0)
    assert close(o.transform.position, (0, 0, 0))
    s.step(1.0)
    assert close(o.transform.position, (2, 0, 0))
    s.step(1.0)
    assert close(o.transform.position, (3, 1, 0))
    s.step(10.0)
    assert close(o.transform.position, (3, 4, 0))  # stops at the end
    assert f.length == 7.0
    loop = PathFollower(pts, speed=1.0, loop=True)
    assert loop.length == 12.0
    assert close(loop.point_at(12.0 + 1.0), (1, 0, 0))
    assert close(loop.point_at(9.5), (1.5, 2, 0))  # on the closing segment
    with pytest.raises(ValueError):
        PathFollower([(0, 0, 0)])
    with pytest.raises(ValueError):
        PathFollower([(0, 0, 0), (0, 0, 0)])


def test_path_follower_catmull_rom_passes_through_points_at_constant_speed():
    pts = [(0, 0, 0), (3, 0, 0), (3, 4, 0)]
    f = PathFollower(pts, speed=1.0, curve="catmull_rom")
    assert f.length > 7.0  # a smooth curve through the corner is longer than the polyline
    assert close(f.point_at(0.0), pts[0]) and close(f.point_at(f.length), pts[-1])
    d = np.linspace(0, f.length, 50)
    p = np.array([tuple(f.point_at(x)) for x in d])
    steps = np.linalg.norm(np.diff(p, axis=0), axis=1)
    assert np.allclose(steps, steps.mean(), rtol=2e-2)  # equal arc length per step
    s = Scene()
    o = s.create("O")
    o.add_component(PathFollower(pts, speed=2.0, curve="catmull_rom", loop=True))
    s.step(0.0)
    assert close(o.transform.position, pts[0])
    with pytest.raises(ValueError):
        PathFollower(pts, curve="bezier")


@pytest.mark.parametrize("make", [Mover, Orbit, Spin])
@pytest.mark.parametrize(
    ("axis", "message"),
    [
        ((1.0, 0.0), r"axis must be 3 finite numbers, got \(1\.0, 0\.0\)"),
        ((0.0, np.nan, 1.0), "axis must be 3 finite numbers"),
        ([[1.0, 0.0, 0.0]], "axis must be 3 finite numbers"),
    ],
)
def test_behaviour_axes_are_checked(make, axis, message):
    with pytest.raises(ValueError, match=message):
        make(axis=axis)


@pytest.mark.parametrize("make", [Orbit, Spin])
def test_turning_about_a_zero_axis_is_refused(make):
    with pytest.raises(ValueError, match="axis must not be zero"):
        make(axis=(0, 0, 0))
    assert tuple(make(axis=np.array([0.0, 2.0, 0.0])).axis) == (0, 2, 0)
