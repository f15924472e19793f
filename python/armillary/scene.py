"""A scene graph with Unity's ``Transform`` semantics: ``Scene``, ``GameObject``, ``Behaviour``.

The hierarchy lives in the Rust core (an arena of nodes with parent indices and dirty
flags; world matrices are products of the local TRS matrices, propagated in one pass).
:class:`Transform` objects are *handles* (slot index + generation): after
:meth:`Scene.destroy` every handle to the destroyed subtree raises :class:`DestroyedError`.
Semantics follow ``docs/unity-semantics.md`` §5; conventions are in
``docs/conventions.md``.

Shear. Under a non-uniformly scaled parent a rotated child's world matrix has shear, which
no (position, rotation, scale) can hold (docs/unity-semantics.md §5.3, §5.10). armillary
keeps the exact matrix (``local_to_world_matrix``, ``transform_point``), reports it with
``transform.has_shear``, approximates ``lossy_scale`` with the model
``diag(R(rotation)ᵀ·M)`` of that page, and
``transform.set_parent(p, world_position_stays=True)`` returns ``False`` when the world
matrix could not be kept (``True`` when it was).

Zero scale is allowed (as in Unity). ``world_to_local_matrix`` and the inverse transforms
then use a guarded per-level inverse: ``1/0 → 0`` (docs/unity-semantics.md §5.1, a model),
so they stay finite.

Examples
--------
>>> from armillary import Scene, Vector3
>>> scene = Scene()
>>> parent = scene.create("P", local_position=(1, 0, 0), local_scale=(2, 2, 2))
>>> child = scene.create("C", parent=parent, local_position=(0, 0, 1))
>>> child.transform.position
Vector3(1.0, 0.0, 2.0)
>>> scene.find("P/C") is child
True
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar, Union

import numpy as np
import numpy.typing as npt

from armillary._core import DestroyedError, Quaternion, SceneCore, Space, Transform, Vector3

__all__ = [
    "Behaviour",
    "DestroyedError",
    "GameObject",
    "RunResult",
    "Scene",
    "Space",
    "Transform",
    "lecture",
]

_Vec3Like = Union[Vector3, Sequence[float], npt.NDArray[Any]]
_QuatLike = Union[Quaternion, Sequence[float], npt.NDArray[Any]]
B = TypeVar("B", bound="Behaviour")

#: The primitive kinds a GameObject can carry (see :mod:`armillary.primitives`).
PRIMITIVES = ("plane", "cube", "sphere", "capsule")


class Behaviour:
    """Base class of scripts attached to a :class:`GameObject`, like Unity's MonoBehaviour.

    Override :meth:`start` (called once, before the object's first :meth:`update`) and
    :meth:`update` (called every :meth:`Scene.step` with the frame time ``dt`` in seconds).
    ``self.game_object`` and ``self.transform`` are set when the behaviour is attached
    with :meth:`GameObject.add_component`. Set ``enabled = False`` to skip updates.

    Examples
    --------
    >>> class Counter(Behaviour):
    ...     def update(self, dt):
    ...         self.transform.translate(0, 0, dt)
    >>> s = Scene()
    >>> s.create("Cube").add_component(Counter).transform.name
    'Cube'
    >>> s.run(seconds=1.0, fps=10).positions[-1, 0]
    array([0., 0., 1.])
    """

    enabled: bool = True

    def __init__(self) -> None:
        self.enabled = True
        self._game_object: GameObject | None = None
        self._started = False

    @property
    def game_object(self) -> GameObject:
        """The GameObject this behaviour is attached to."""
        if self._game_object is None:
            raise RuntimeError(f"{type(self).__name__} is not attached to a GameObject")
        return self._game_object

    @property
    def transform(self) -> Transform:
        """Shortcut for ``self.game_object.transform``."""
        return self.game_object.transform

    def start(self) -> None:
        """Called once before the first :meth:`update`. Does nothing by default."""

    def update(self, dt: float) -> None:
        """Called once per :meth:`Scene.step`; ``dt`` is the frame time in seconds."""


class GameObject:
    """A named object of a :class:`Scene` with a :class:`Transform` and behaviours.

    Parameters
    ----------
    name : str
        The object's name (used by :meth:`Scene.find`).
    scene : Scene
        The scene the object belongs to.
    parent : GameObject or Transform, optional
        The parent; the object starts at the identity local transform under it.
    primitive : {"plane", "cube", "sphere", "capsule"}, optional
        The primitive shape viewers and exporters draw for this object
        (:mod:`armillary.primitives`); ``None`` for an empty object.

    Examples
    --------
    >>> s = Scene()
    >>> arm = s.create("Arm", local_position=(0, 1, 0))
    >>> hand = s.create("Hand", parent=arm, local_position=(0, 0, 2))
    >>> hand.transform.position, hand.transform.parent.game_object is arm
    (Vector3(0.0, 1.0, 2.0), True)
    """

    def __init__(
        self,
        name: str = "GameObject",
        scene: Scene | None = None,
        *,
        parent: GameObject | Transform | None = None,
        primitive: str | None = None,
    ) -> None:
        if scene is None:
            raise TypeError("GameObject needs a scene: GameObject(name, scene) or scene.create()")
        if primitive is not None and primitive not in PRIMITIVES:
            raise ValueError(f"primitive must be one of {PRIMITIVES} or None, got {primitive!r}")
        p = parent.transform if isinstance(parent, GameObject) else parent
        self._scene = scene
        self._transform = scene._core.create(str(name), p, self)
        self._behaviours: list[Behaviour] = []
        self._destroyed_name: str | None = None
        self.primitive = primitive
        scene._objects.append(self)

    def _check(self) -> Transform:
        if self._destroyed_name is not None or not self._transform.is_alive:
            name = self._destroyed_name or "?"
            raise DestroyedError(f"GameObject {name!r} has been destroyed")
        return self._transform

    @property
    def scene(self) -> Scene:
        """The scene this object belongs to."""
        return self._scene

    @property
    def transform(self) -> Transform:
        """The object's Transform (raises DestroyedError after destroy)."""
        return self._check()

    @property
    def name(self) -> str:
        """The object's name."""
        return self._check().name

    @name.setter
    def name(self, value: str) -> None:
        self._check().name = str(value)

    @property
    def active_self(self) -> bool:
        """Unity's ``activeSelf``: the object's own active flag."""
        return self._scene._core.active_self(self._check())

    @property
    def active(self) -> bool:
        """Alias of :attr:`active_self`; assign to activate or deactivate."""
        return self.active_self

    @active.setter
    def active(self, value: bool) -> None:
        self.set_active(value)

    @property
    def active_in_hierarchy(self) -> bool:
        """Unity's ``activeInHierarchy``: active and every ancestor active."""
        return self._scene._core.active_in_hierarchy(self._check())

    def set_active(self, value: bool) -> None:
        """Unity's ``SetActive``: inactive objects (and their children) are not updated."""
        self._scene._core.set_active(self._check(), bool(value))

    @property
    def is_alive(self) -> bool:
        """False once the object (or an ancestor) was destroyed."""
        return self._destroyed_name is None and self._transform.is_alive

    @property
    def behaviours(self) -> list[Behaviour]:
        """The attached behaviours, in the order they were added (a copy)."""
        return list(self._behaviours)

    def add_component(self, behaviour: Behaviour | type[B], **kwargs: Any) -> Behaviour:
        """Attach a behaviour (an instance, or a Behaviour subclass built with ``kwargs``).

        Returns
        -------
        Behaviour
            The attached instance.
        """
        self._check()
        if isinstance(behaviour, type):
            if not issubclass(behaviour, Behaviour):
                raise TypeError(f"{behaviour.__name__} is not a Behaviour subclass")
            behaviour = behaviour(**kwargs)
        elif kwargs:
            raise TypeError("keyword arguments are only accepted with a Behaviour class")
        if not isinstance(behaviour, Behaviour):
            raise TypeError(f"add_component takes a Behaviour, not {type(behaviour).__name__}")
        if behaviour._game_object is not None:
            raise ValueError("this behaviour is already attached to a GameObject")
        behaviour._game_object = self
        self._behaviours.append(behaviour)
        return behaviour

    def get_component(self, cls: type[B]) -> B | None:
        """The first attached behaviour that is an instance of ``cls``, or None."""
        for b in self._behaviours:
            if isinstance(b, cls):
                return b
        return None

    def get_components(self, cls: type[B]) -> list[B]:
        """Every attached behaviour that is an instance of ``cls``."""
        return [b for b in self._behaviours if isinstance(b, cls)]

    def destroy(self) -> None:
        """Destroy this object and its children (``Scene.destroy(self)``)."""
        self._scene.destroy(self)

    def __repr__(self) -> str:
        if not self.is_alive:
            return f"GameObject(<destroyed {self._destroyed_name!r}>)"
        kind = f", primitive={self.primitive!r}" if self.primitive else ""
        return f"GameObject({self.name!r}{kind})"


@dataclass(frozen=True)
class RunResult:
    """What :meth:`Scene.run` recorded.

    Attributes
    ----------
    times : ndarray, shape (n_frames,)
        Scene time of each frame; frame 0 is the state before the first step.
    names : list of str, length n_nodes
        Name of each recorded node.
    indices : ndarray, shape (n_nodes,), int64
        Slot index of each recorded node (``transform.index``).
    positions : ndarray, shape (n_frames, n_nodes, 3)
        World positions.
    rotations : ndarray, shape (n_frames, n_nodes, 4)
        World rotations as (x, y, z, w).
    scales : ndarray, shape (n_frames, n_nodes, 3)
        Lossy (world) scales, docs/unity-semantics.md §5.3 model.

    Rows of nodes destroyed during the run are NaN from then on.

    Examples
    --------
    >>> from armillary.behaviours import Spin
    >>> s = Scene()
    >>> _ = s.create("Cube", local_position=(1, 0, 0)).add_component(Spin, degrees_per_second=90)
    >>> r = s.run(seconds=1.0, fps=4)
    >>> r.times, r.positions.shape, r.node("Cube")
    (array([0.  , 0.25, 0.5 , 0.75, 1.  ]), (5, 1, 3), 0)
    """

    times: npt.NDArray[np.float64]
    names: list[str]
    indices: npt.NDArray[np.int64]
    positions: npt.NDArray[np.float64]
    rotations: npt.NDArray[np.float64]
    scales: npt.NDArray[np.float64]

    def node(self, name: str) -> int:
        """Column of the first recorded node called ``name``."""
        try:
            return self.names.index(name)
        except ValueError:
            raise KeyError(f"no recorded node named {name!r}") from None


class Scene:
    """A scene: a forest of :class:`GameObject` s with Unity's Transform semantics.

    Parameters
    ----------
    name : str
        A label for the scene.

    Attributes
    ----------
    time : float
        Simulated seconds accumulated by :meth:`step`.
    frame_count : int
        Number of :meth:`step` calls so far.

    Examples
    --------
    >>> s = Scene()
    >>> arm = s.create("Arm", local_rotation=Quaternion.euler(0, 90, 0))
    >>> hand = s.create("Hand", parent=arm, local_position=(0, 0, 2))
    >>> hand.transform.position == Vector3(2, 0, 0), len(s), s.find("Arm/Hand") is hand
    (True, 2, True)
    """

    def __init__(self, name: str = "Scene") -> None:
        self.name = name
        self._core = SceneCore()
        self._objects: list[GameObject] = []
        self.time = 0.0
        self.frame_count = 0

    # ------------------------------------------------------------------ objects
    def create(
        self,
        name: str = "GameObject",
        *,
        parent: GameObject | Transform | None = None,
        primitive: str | None = None,
        local_position: _Vec3Like | None = None,
        local_rotation: _QuatLike | None = None,
        local_scale: _Vec3Like | None = None,
    ) -> GameObject:
        """Create a GameObject, optionally under ``parent`` with the given local values."""
        go = GameObject(name, self, parent=parent, primitive=primitive)
        t = go.transform
        try:
            if local_position is not None:
                t.local_position = local_position
            if local_rotation is not None:
                t.local_rotation = local_rotation
            if local_scale is not None:
                t.local_scale = local_scale
        except Exception:
            self.destroy(go)
            raise
        return go

    def create_primitive(self, kind: str, name: str | None = None, **kwargs: Any) -> GameObject:
        """Unity's ``GameObject.CreatePrimitive``: an object named after ``kind``
        ("Plane", "Cube", "Sphere", "Capsule") carrying that primitive; ``kwargs`` as
        :meth:`create`."""
        kind = kind.lower()
        if kind not in PRIMITIVES:
            raise ValueError(f"kind must be one of {PRIMITIVES}, got {kind!r}")
        return self.create(
            name if name is not None else kind.capitalize(), primitive=kind, **kwargs
        )

    @property
    def objects(self) -> list[GameObject]:
        """Live GameObjects in creation order (a copy)."""
        return [o for o in self._objects if o.is_alive]

    def __len__(self) -> int:
        return len(self._core)

    def __iter__(self) -> Iterator[GameObject]:
        return iter(self.objects)

    def root_game_objects(self) -> list[GameObject]:
        """Unity's ``Scene.GetRootGameObjects``: the top-level objects in sibling order."""
        return [t.game_object for t in self._core.roots()]

    def find(self, path: str) -> GameObject | None:
        """Unity's ``GameObject.Find``: by name or by path ("Cube/Sphere"); a leading "/"
        anchors the path at a root. Returns None when nothing matches."""
        t = self._core.find(path)
        return None if t is None else t.game_object

    def destroy(self, obj: GameObject | Transform) -> None:
        """Destroy ``obj`` and all its descendants. Their Transform handles and
        GameObjects raise :class:`DestroyedError` afterwards."""
        t = obj._check() if isinstance(obj, GameObject) else obj
        if not isinstance(t, Transform):
            raise TypeError(f"destroy() takes a GameObject or Transform, not {type(obj).__name__}")
        if not t.is_alive:
            raise DestroyedError("the object has already been destroyed")
        gone_objects = [t.game_object] + [
            o for o in self._objects if o.is_alive and o.transform.is_child_of(t)
        ]
        names = {id(o): o.name for o in gone_objects if o is not None}
        self._core.destroy(t)
        for o in gone_objects:
            if o is not None:
                o._destroyed_name = names[id(o)]
        self._objects = [o for o in self._objects if o._destroyed_name is None]

    # ------------------------------------------------------------------ simulation
    def step(self, dt: float) -> None:
        """Advance the simulation by ``dt`` seconds.

        First every not-yet-started behaviour of an active (in hierarchy) object gets
        :meth:`Behaviour.start`, then every enabled behaviour gets
        :meth:`Behaviour.update` ``(dt)``, objects in creation order and behaviours in the
        order they were added (Unity calls all pending ``Start`` before the frame's
        ``Update``). Objects destroyed during the step are skipped from then on.
        """
        dt = float(dt)
        if not math.isfinite(dt) or dt < 0:
            raise ValueError(f"dt must be finite and >= 0, got {dt}")
        live = [o for o in self._objects if o.is_alive and o.active_in_hierarchy]
        for o in live:
            for b in list(o._behaviours):
                if o.is_alive and b.enabled and not b._started:
                    b._started = True
                    b.start()
        for o in live:
            for b in list(o._behaviours):
                if o.is_alive and b.enabled and b._started:
                    b.update(dt)
        self.time += dt
        self.frame_count += 1

    def run(self, seconds: float, fps: float = 60.0) -> RunResult:
        """Step for ``seconds`` at ``fps`` frames per second and record every node.

        ``n_steps = round(seconds * fps)`` steps of ``dt = 1/fps``; the result has
        ``n_steps + 1`` frames, frame 0 being the state before the first step. The nodes
        recorded are those alive when the run starts, in slot order.

        Returns
        -------
        RunResult
            ``times`` (n_frames,), ``names``, ``positions`` (n_frames, n_nodes, 3),
            ``rotations`` (n_frames, n_nodes, 4), ``scales`` (n_frames, n_nodes, 3).
        """
        seconds, fps = float(seconds), float(fps)
        if not (math.isfinite(seconds) and seconds >= 0):
            raise ValueError(f"seconds must be finite and >= 0, got {seconds}")
        if not (math.isfinite(fps) and fps > 0):
            raise ValueError(f"fps must be finite and > 0, got {fps}")
        n_steps = int(round(seconds * fps))
        dt = 1.0 / fps
        handles = [
            t for t in (self._core.transform_at(i) for i in range(self._core.slot_count)) if t
        ]
        indices = [t.index for t in handles]
        names = [t.name for t in handles]
        n = len(indices)
        pos = np.empty((n_steps + 1, n, 3))
        rot = np.empty((n_steps + 1, n, 4))
        scl = np.empty((n_steps + 1, n, 3))
        times = self.time + dt * np.arange(n_steps + 1)
        for k in range(n_steps + 1):
            if k > 0:
                self.step(dt)
            pos[k], rot[k], scl[k] = self._core.world_poses(indices)
        return RunResult(times, names, np.asarray(indices, dtype=np.int64), pos, rot, scl)

    # ------------------------------------------------------------------ batch access
    def propagate(self) -> int:
        """Recompute every stale world matrix now, in one pass over the tree (the GIL is
        released). Queries do this lazily; returns the number of nodes recomputed."""
        return self._core.propagate()

    def world_matrices(self) -> npt.NDArray[np.float64]:
        """Every slot's world matrix, shape (slot_count, 4, 4), ``a[k][r][c] = m_rc``;
        index with ``transform.index``. Rows of destroyed slots are NaN."""
        return self._core.world_matrices()

    def set_local_trs_batch(
        self,
        indices: npt.ArrayLike,
        positions: npt.ArrayLike,
        rotations: npt.ArrayLike,
        scales: npt.ArrayLike,
    ) -> None:
        """Set many local transforms at once.

        Parameters
        ----------
        indices : array_like, shape (n,)
            Slot indices (``transform.index``) of live nodes.
        positions : array_like, shape (n, 3)
            Local positions.
        rotations : array_like, shape (n, 4)
            Local rotations (x, y, z, w); normalised; zero rows are an error.
        scales : array_like, shape (n, 3)
            Local scales (zero allowed).

        Everything is validated before anything changes (ValueError on NaN, dead
        indices or wrong shapes).
        """
        self._core.set_local_trs_batch(
            np.ascontiguousarray(indices, dtype=np.int64).reshape(-1),
            np.ascontiguousarray(positions, dtype=np.float64),
            np.ascontiguousarray(rotations, dtype=np.float64),
            np.ascontiguousarray(scales, dtype=np.float64),
        )

    def __repr__(self) -> str:
        return f"Scene({self.name!r}, {len(self)} objects)"


# ------------------------------------------------------------------ ready-made scenes


def lecture() -> Scene:
    """The scene the lecture builds in Unity.

    "07 Transformation & Representing Orientations": Create Plane, Capsule, Cube; a Sphere
    under the Cube; a Mover script on the Cube and an Orbit script on the Sphere. (Formerly
    ``armillary.scenes.lecture``, which still works, deprecated.)

    ===========  ==========================  ==================================================
    object       transform                   behaviour
    ===========  ==========================  ==================================================
    ``Plane``    scale (10, 10, 10)          none (100 x 100 units of floor at y = 0)
    ``Capsule``  position (0, 1, 0)          none (height 2: it stands on the floor)
    ``Cube``     position (5, 1, 0)          :class:`~armillary.behaviours.Mover` with its
                                             defaults: ``local_position = (5, 1, 0) +
                                             (1, 0, 0) · 1.0 · sin(2π t / 2.0)``, i.e. back
                                             and forth along x by ±1 unit every 2 s
    ``Sphere``   child of Cube, local        :class:`~armillary.behaviours.Orbit` with its
                 position (1, 0, 0), scale   defaults: 90°/s about the world up axis (0,1,0)
                 (0.7, 0.7, 0.7)             through the Cube's position (its parent's
                                             origin), via ``rotate_around``: one turn in 4 s
    ===========  ==========================  ==================================================

    Each object carries its primitive kind (``game_object.primitive``: "plane",
    "capsule", "cube", "sphere") for viewers and exporters (meshes in
    :mod:`armillary.primitives`).

    Returns
    -------
    Scene
        A fresh scene at time 0; drive it with ``scene.step(dt)`` or ``scene.run(s, fps)``.

    Examples
    --------
    >>> s = lecture()
    >>> [go.name for go in s.root_game_objects()]
    ['Plane', 'Capsule', 'Cube']
    """
    from armillary.behaviours import Mover, Orbit  # behaviours imports this module

    scene = Scene("Lecture")
    scene.create_primitive("plane", local_scale=(10, 10, 10))
    scene.create_primitive("capsule", local_position=(0, 1, 0))
    cube = scene.create_primitive("cube", local_position=(5, 1, 0))
    cube.add_component(Mover())
    sphere = scene.create_primitive(
        "sphere", parent=cube, local_position=(1, 0, 0), local_scale=(0.7, 0.7, 0.7)
    )
    sphere.add_component(Orbit())
    return scene
