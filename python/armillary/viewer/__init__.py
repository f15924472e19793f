"""The browser viewer behind ``armillary demo`` (built on viser).

* :mod:`armillary.viewer.frames` — the one conversion from Unity's frame to the viewer's
  (no viser needed; tested on its own).
* :mod:`armillary.viewer.app` — :class:`~armillary.viewer.app.DemoApp`, the server: one
  :class:`~armillary.viewer.client_view.ClientView` per browser tab, each with its own
  five labs: :mod:`~armillary.viewer.scene_view` (the lecture's scene, animated),
  :mod:`~armillary.viewer.transform_lab` (homogeneous coordinates, the 4x4 matrices and
  their order), :mod:`~armillary.viewer.orientation_lab` (Euler angles, a gimbal,
  handedness), :mod:`~armillary.viewer.interpolation_lab` (Lerp, Slerp, Squad, the Euler
  pitfall) and :mod:`~armillary.viewer.path_lab` (a Catmull-Rom path with
  path-controlled motion).
* :mod:`armillary.viewer.framing` — the labs' default cameras (no viser needed).
* :mod:`armillary.viewer.screenshots` — the demo in headless Chromium.

Importing this package does not import viser; :mod:`~armillary.viewer.app` does.
"""

from armillary.viewer import frames

__all__ = ["frames"]
