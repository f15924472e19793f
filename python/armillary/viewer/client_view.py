"""One browser tab's demo: its own GUI, its own 3D scene, its own labs.

viser gives every connected browser tab a :class:`viser.ClientHandle` whose ``scene`` and
``gui`` are local to that tab. :class:`ClientView` builds the demo there, so thirty
students on one server each have their own lab, sliders, selection, camera and
play/pause; a reload is a new connection and starts from the defaults. The labs are built
the first time they are shown (a tab that only looks at the scene costs only the scene).

The server (:class:`armillary.viewer.app.DemoApp`) creates one view per connection,
advances every view's visible lab from its animation thread, and drops the view when the
tab disconnects.
"""

from __future__ import annotations

import functools
import threading
from typing import Any

from armillary.viewer import _widgets, frames, framing
from armillary.viewer.interpolation_lab import InterpolationLab
from armillary.viewer.orientation_lab import OrientationLab
from armillary.viewer.path_lab import PathLab
from armillary.viewer.scene_view import SceneView
from armillary.viewer.transform_lab import TransformLab

__all__ = ["FOV_DEGREES", "LAB_CLASSES", "LABS", "ClientView", "default_camera"]

#: The labs, in the order of the "Lab" buttons, and the class of each.
LAB_CLASSES: dict[str, Any] = {
    "Scene": SceneView,
    "Transformations": TransformLab,
    "Orientation": OrientationLab,
    "Interpolation": InterpolationLab,
    "Path": PathLab,
}
LABS = tuple(LAB_CLASSES)

#: The camera's vertical field of view. viser's default (about 75 degrees) is a wide
#: lens: its perspective makes an upright capsule near the edge look tilted.
FOV_DEGREES = 40.0


class ClientView:
    """The demo in one browser tab.

    Parameters
    ----------
    client : viser.ClientHandle
        The tab (its ``scene``, ``gui`` and ``camera`` are used).
    lab : str, default "Scene"
        The lab shown first.

    Attributes
    ----------
    client : viser.ClientHandle
    labs : dict of str to lab
        The labs built so far (each is built the first time it is shown).
    active : str
        The lab shown.

    Examples
    --------
    >>> import viser
    >>> from armillary.viewer.client_view import ClientView
    >>> server, views = viser.ViserServer(port=8080), {}               # doctest: +SKIP
    >>> @server.on_client_connect                                      # doctest: +SKIP
    ... def _(client):
    ...     views[client.client_id] = ClientView(client, lab="Path")
    >>> next(iter(views.values())).show("Orientation")   # once a tab is open  # doctest: +SKIP
    """

    def __init__(self, client: Any, lab: str = "Scene") -> None:
        self.client = client
        self.lock = threading.RLock()
        self.labs: dict[str, Any] = {}
        self.active = lab
        sc, gui = client.scene, client.gui
        sc.set_up_direction("+y")
        # a floor grid for the labs without the lecture's Plane
        self.grid = sc.add_grid(
            "/grid", width=20, height=20, plane="xz", cell_size=1.0, section_size=5.0
        )
        gui.configure_theme(control_width="large", show_logo=False, show_share_button=False)
        gui.add_markdown("**armillary** — the lecture's transformations, orientations and scene")
        self.g_lab = _widgets.ChoiceButtons(gui, LABS, lab)
        self.g_lab.on_change(self.show)
        self.g_status = _widgets.add_readout(gui, "Active lab", lab)
        client.camera.fov = FOV_DEGREES * 3.141592653589793 / 180.0
        self.show(lab)

    def lab(self, name: str) -> Any:
        """The lab called ``name``, built on first use."""
        if name not in LAB_CLASSES:
            raise ValueError(f"unknown lab {name!r}; expected one of {LABS}")
        with self.lock:
            if name not in self.labs:
                self.labs[name] = LAB_CLASSES[name](self.client)
            return self.labs[name]

    def show(self, name: str) -> None:
        """Show one lab (building it if needed), hide the others, aim the camera at it."""
        with self.lock:
            shown = self.lab(name)
            self.active = name
            for n, lab in self.labs.items():
                lab.set_visible(n == name)
            self.g_lab.select(name)
            self.g_status.value = name
            self.grid.visible = name != "Scene"  # the lecture's Plane is that lab's floor
            self.aim(shown)

    def aim(self, lab: Any | None = None) -> None:
        """Point this tab's camera at a lab's default view (:func:`default_camera`)."""
        cls: Any = type(lab if lab is not None else self.labs[self.active])
        pos, look = default_camera(cls)
        cam = self.client.camera
        cam.position = frames.point(pos)
        cam.look_at = frames.point(look)

    def tick(self, dt: float) -> None:
        """Advance the visible lab by ``dt`` seconds."""
        with self.lock:
            lab = self.labs.get(self.active)
        if lab is not None and hasattr(lab, "tick"):
            lab.tick(dt)


@functools.cache
def default_camera(lab_class: Any) -> tuple[Any, Any]:
    """``(position, look_at)`` in Unity coordinates of a lab's default view.

    The lab class names what must be seen (``view_points``, Unity coordinates) and where
    from (``view_direction``, from the content towards the camera); :func:`framing.frame`
    puts it left of the control panel at :data:`FOV_DEGREES`.

    Examples
    --------
    >>> from armillary.viewer.client_view import default_camera
    >>> from armillary.viewer.orientation_lab import OrientationLab
    >>> position, look_at = default_camera(OrientationLab)
    >>> position.round(2), look_at.round(2)
    (array([ 5.74,  3.79, -6.31]), array([1.63, 0.43, 1.16]))
    """
    return framing.frame(lab_class.view_points, lab_class.view_direction, FOV_DEGREES)
