"""The Interpolation lab: Lerp, Slerp and Squad side by side, and the Euler pitfall.

Three key orientations A, B, C (Unity Euler angles). Top row: three objects move
A → B → C by Unity's ``Quaternion.Lerp`` (normalised linear), ``slerp`` and a C¹
:class:`armillary.SquadSpline` through the keys, each with the trace of its forward tip.
Bottom row, with a Slerp in the middle: the lecture's Euler-interpolation pitfall
(:func:`armillary.interpolation.euler_interpolation_pitfall`): (0, 180, 0) and
(180, 0, 180) are the same orientation, yet blending each triple component-wise toward
(0, 0, 0) gives two different in-betweens. The readouts show each blended triple (the numbers the
blend produces, as on the slide) and, separately, what the core reads back from the
resulting orientation (``euler_angles``: other numbers, same orientation). All numbers
come from the core.
"""

from __future__ import annotations

import threading
from typing import Any

import numpy as np

from armillary._core import Quaternion, Vector3
from armillary.cli_convert import fmt, fmt_vec
from armillary.interpolation import SquadSpline, euler_interpolation_pitfall, slerp
from armillary.viewer import _widgets, frames

__all__ = ["InterpolationLab"]

KEYS = ((0.0, 0.0, 0.0), (-40.0, 120.0, 30.0), (60.0, 250.0, -20.0))
PITFALL = ((0.0, 180.0, 0.0), (180.0, 0.0, 180.0), (0.0, 0.0, 0.0))
# two rows one above the other, facing the camera; each label above its own object
_ROW1 = {"Lerp": (-3.0, 4.6, 0.0), "Slerp": (0.0, 4.6, 0.0), "Squad": (3.0, 4.6, 0.0)}
_ROW2 = {
    "Euler from (0,180,0)": (-3.0, 1.2, 0.0),
    "Slerp (pitfall keys)": (0.0, 1.2, 0.0),
    "Euler from (180,0,180)": (3.0, 1.2, 0.0),
}
_LABEL_HEIGHT = 1.55
_COLOURS = {
    "Lerp": (230, 120, 40),
    "Slerp": (40, 160, 220),
    "Squad": (150, 80, 200),
    "Euler from (0,180,0)": (220, 60, 60),
    "Slerp (pitfall keys)": (40, 160, 220),
    "Euler from (180,0,180)": (200, 60, 140),
}
_TIP = 1.3


class InterpolationLab:
    """Key orientations and their in-betweens, with traces.

    Examples
    --------
    >>> import viser
    >>> from armillary.viewer.interpolation_lab import InterpolationLab
    >>> server = viser.ViserServer(port=8080)      # doctest: +SKIP
    >>> lab = InterpolationLab(server)   # shown in every tab   # doctest: +SKIP
    >>> lab.set_keys([(0, 0, 0), (0, 90, 0), (90, 90, 0)]); lab.set_t(0.5)   # doctest: +SKIP
    >>> lab.sample(0.5)["Slerp"]                   # doctest: +SKIP
    Quaternion(...)
    """

    title = "Interpolation"
    #: What the default view must show (Unity): both rows, their traces and labels.
    view_points = _widgets.box_corners((-4.5, -0.2, -1.4), (4.5, 6.4, 1.4))
    #: From the content towards the camera (Unity): in front, a little above.
    view_direction = (0.0, 0.25, -1.0)

    def __init__(self, target: Any, root: str = "/interpolation") -> None:
        self.target = target
        self.root = root
        self.lock = threading.RLock()
        self.key_angles = [tuple(k) for k in KEYS]
        self.keys = [Quaternion.euler(*k) for k in KEYS]
        self.t = 0.0
        self._phase = 0.0
        self.playing = True
        self.speed = 0.4
        sc = target.scene
        self.node = sc.add_frame(root, show_axes=False)
        self.objects: dict[str, Any] = {}
        self.traces: dict[str, Any] = {}
        for name, pos in {**_ROW1, **_ROW2}.items():
            o = sc.add_frame(f"{root}/{name}", show_axes=False, position=frames.point(pos))
            _widgets.add_object(sc, f"{root}/{name}/mesh", _widgets.pointer(1.0), _COLOURS[name])
            _widgets.add_unity_axes(sc, f"{root}/{name}/axes", length=0.7)
            sc.add_label(
                f"{root}/labels/{name}",
                name,
                position=frames.point((pos[0], pos[1] + _LABEL_HEIGHT, pos[2])),
            )
            self.objects[name] = o
        self._build_gui()
        self.rebuild_traces()
        self.update()

    def _build_gui(self) -> None:
        gui = self.target.gui
        self.folder = gui.add_folder("Interpolation lab")
        with self.folder:
            gui.add_markdown(
                "Top row: **Lerp**, **Slerp**, **Squad** through keys A → B → C (t from 0 "
                "to 2). Bottom row: the lecture's pitfall, two Euler blends of the same start "
                "orientation toward (0, 0, 0), with Slerp in the middle (blend t/2 from 0 to "
                "1). Each blend shows the triple it produces and what the rotation reads back."
            )
            self.g_keys = [
                gui.add_vector3(f"Key {c} (Euler x, y, z)", initial_value=k, step=1.0)
                for c, k in zip("ABC", KEYS)
            ]
            self.g_playing = gui.add_checkbox("Animate", initial_value=True)
            self.g_t = gui.add_slider("t", min=0.0, max=2.0, step=0.01, initial_value=0.0)
            self.g_lerp = _widgets.add_readout(gui, "Lerp (x, y, z, w)")
            self.g_slerp = _widgets.add_readout(gui, "Slerp (x, y, z, w)")
            self.g_squad = _widgets.add_readout(gui, "Squad (x, y, z, w)")
            self.g_gap = _widgets.add_readout(gui, "Lerp vs Slerp (deg)")
            self.g_pa = _widgets.add_readout(gui, "Euler blend from (0,180,0)")
            self.g_pa_back = _widgets.add_readout(gui, "… read back (0,180,0 blend)")
            self.g_pb = _widgets.add_readout(gui, "Euler blend from (180,0,180)")
            self.g_pb_back = _widgets.add_readout(gui, "… read back (180,0,180 blend)")
            self.g_pd = _widgets.add_readout(gui, "Pitfall disagreement (deg)")

        @self.g_playing.on_update
        def _(_e: Any) -> None:
            with self.lock:
                self.playing = bool(self.g_playing.value)
                if not self.playing:
                    # pause at the t the field shows (the animation writes it rounded to
                    # 0.01): otherwise the readouts are for a t 0.005 away from the field's,
                    # and typing the shown value changes nothing
                    self.set_t(_widgets.number(self.g_t, self.t))

        @self.g_t.on_update
        def _(_e: Any) -> None:
            with self.lock:
                t = _widgets.number(self.g_t, self.t)  # typed values clamped to [0, 2]
                # while playing, an update within 0.006 of t is the animation's own echo
                if not self.playing or abs(t - self.t) > 0.006:
                    self.set_t(t)

        for g in self.g_keys:

            @g.on_update
            def _(_e: Any) -> None:
                with self.lock:
                    self.set_keys(
                        [
                            _widgets.vector(k, c, -720.0, 720.0)  # type: ignore[misc]
                            for k, c in zip(self.g_keys, self.key_angles)
                        ]
                    )

    # ------------------------------------------------------------------ math (the core's)
    def sample(self, t: float) -> dict[str, Quaternion]:
        """The orientation of each object at ``t`` in [0, 2]."""
        k = min(int(t), 1)
        u = t - k
        a, b = self.keys[k], self.keys[k + 1]
        spline = SquadSpline([0.0, 1.0, 2.0], [list(q) for q in self.keys])
        p = euler_interpolation_pitfall(*PITFALL, t=min(t / 2.0, 1.0))
        return {
            "Lerp": Quaternion.lerp(a, b, u),
            "Slerp": slerp(a, b, u),
            "Squad": spline(t),
            "Euler from (0,180,0)": p.halfway_a,
            "Slerp (pitfall keys)": p.slerp,
            "Euler from (180,0,180)": p.halfway_b,
        }

    def rebuild_traces(self) -> None:
        """Redraw the path of every object's forward tip over the whole t range."""
        with self.lock:
            ts = np.linspace(0.0, 2.0, 121)
            tips: dict[str, list[Any]] = {n: [] for n in self.objects}
            for t in ts:
                for name, q in self.sample(float(t)).items():
                    pos = {**_ROW1, **_ROW2}[name]
                    tips[name].append(Vector3(*pos) + (q * Vector3.forward) * _TIP)
            for name, pts in tips.items():
                p = frames.points(np.asarray(pts))
                segs = np.stack([p[:-1], p[1:]], axis=1)
                if name in self.traces:
                    self.traces[name].remove()
                self.traces[name] = self.target.scene.add_line_segments(
                    f"{self.root}/traces/{name}", segs, _COLOURS[name], thickness=0.025
                )

    def set_keys(self, keys: list[tuple[float, float, float]]) -> None:
        """New key orientations (Unity Euler angles)."""
        with self.lock:
            self.key_angles = [tuple(float(c) for c in k) for k in keys]
            self.keys = [Quaternion.euler(*k) for k in self.key_angles]
            self.rebuild_traces()
            self.update()

    def set_t(self, t: float) -> None:
        """Jump to ``t`` in [0, 2]."""
        with self.lock:
            self.t = min(max(float(t), 0.0), 2.0)
            self._phase = self.t
            self.update()

    def tick(self, dt: float) -> None:
        """Advance the animation (ping-pong over [0, 2]) by ``dt`` seconds."""
        with self.lock:
            if not self.playing:
                return
            self._phase = (self._phase + self.speed * dt) % 4.0
            self.t = self._phase if self._phase <= 2.0 else 4.0 - self._phase
            self.update()
            self.g_t.value = round(self.t, 2)

    def update(self) -> None:
        """Place the objects at the current ``t`` and refresh the readouts."""
        with self.lock, self.target.atomic():
            s = self.sample(self.t)
            for name, q in s.items():
                self.objects[name].wxyz = frames.wxyz(q)
            self.g_lerp.value = fmt_vec(s["Lerp"], 6)
            self.g_slerp.value = fmt_vec(s["Slerp"], 6)
            self.g_squad.value = fmt_vec(s["Squad"], 6)
            self.g_gap.value = fmt(Quaternion.angle(s["Lerp"], s["Slerp"]), 4)
            p = euler_interpolation_pitfall(*PITFALL, t=min(self.t / 2.0, 1.0))
            self.g_pa.value = fmt_vec(p.blend_a, 2)
            self.g_pa_back.value = fmt_vec(p.halfway_a.euler_angles, 2)
            self.g_pb.value = fmt_vec(p.blend_b, 2)
            self.g_pb_back.value = fmt_vec(p.halfway_b.euler_angles, 2)
            self.g_pd.value = fmt(p.disagreement, 4)

    def set_visible(self, visible: bool) -> None:
        """Show or hide the lab (its 3D root and its GUI folder)."""
        self.node.visible = visible
        self.folder.visible = visible
