//! `armillary.Transform`, `armillary.Space` and the scene core (`_core.SceneCore`): handles
//! into the core's node arena (`armillary_core::scene::Hierarchy`). No math here.

use armillary_core::scene::{Hierarchy, NodeId, Space};
use armillary_core::unity::quaternion as uq;
use armillary_core::{Error, Mat4, Quat, Vec3};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::basic::CompareOp;
use pyo3::exceptions::{PyIndexError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use pyo3::{PyTraverseError, PyVisit};

use crate::args::{quat, type_name, vec3};
use crate::matrix4x4::PyMatrix4x4;
use crate::quaternion::PyQuaternion;
use crate::vector3::PyVector3;

pyo3::create_exception!(
    armillary,
    DestroyedError,
    PyValueError,
    "A Transform or GameObject was used after it (or an ancestor) was destroyed.

Examples
--------
>>> from armillary import DestroyedError, Scene
>>> s = Scene()
>>> t = s.create(\"Cube\").transform
>>> s.destroy(t)
>>> try:
...     t.position
... except DestroyedError as e:
...     print(\"destroyed:\", t.is_alive)
destroyed: False"
);

const DESTROYED: &str = "the object has been destroyed";

/// A core error as a Python exception: `DestroyedError` for a destroyed node, else
/// `ValueError`.
fn scene_err(e: Error) -> PyErr {
    match &e {
        Error::Invalid { arg, detail } if detail == DESTROYED => DestroyedError::new_err(format!(
            "{arg}: this Transform has been destroyed; its handle is no longer valid"
        )),
        _ => PyValueError::new_err(e.to_string()),
    }
}

/// Unity's `Space`: `Space.SELF` (the object's own axes, the default) or `Space.WORLD`.
///
/// Examples
/// --------
/// >>> from armillary import Quaternion, Scene, Space, Vector3
/// >>> t = Scene().create("A", local_rotation=Quaternion.euler(0, 90, 0)).transform
/// >>> t.translate(0, 0, 1, Space.SELF)
/// >>> t.translate(0, 0, 1, Space.WORLD)
/// >>> t.position == Vector3(1, 0, 1)
/// True
#[pyclass(module = "armillary", name = "Space", eq, eq_int, frozen)]
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum PySpace {
    #[pyo3(name = "SELF")]
    SelfSpace,
    #[pyo3(name = "WORLD")]
    World,
}

impl From<PySpace> for Space {
    fn from(s: PySpace) -> Self {
        match s {
            PySpace::SelfSpace => Space::SelfSpace,
            PySpace::World => Space::World,
        }
    }
}

fn space_arg(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Space> {
    match obj {
        None => Ok(Space::SelfSpace),
        Some(o) if o.is_none() => Ok(Space::SelfSpace),
        Some(o) => o.cast::<PySpace>().map(|s| (*s.get()).into()).map_err(|_| {
            PyTypeError::new_err(format!("space must be a Space, not {}", type_name(o)))
        }),
    }
}

fn number(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<f64> {
    obj.extract::<f64>().map_err(|_| {
        PyTypeError::new_err(format!("{arg} must be a number, not {}", type_name(obj)))
    })
}

/// A 4x4 matrix as `armillary.Matrix4x4`.
fn matrix_obj(py: Python<'_>, m: &Mat4<f64>) -> PyResult<Py<PyAny>> {
    Ok(Bound::new(py, PyMatrix4x4::wrap(*m))?.into_any().unbind())
}

/// The scene core: the node arena and, per slot, the Python object that owns the node
/// (a `GameObject`). Use `armillary.Scene`, which wraps it.
#[pyclass(module = "armillary._core", name = "SceneCore")]
pub struct PySceneCore {
    h: Hierarchy<f64>,
    owners: Vec<Option<Py<PyAny>>>,
}

/// A handle to one node of a scene (Unity's `Transform`): the scene, the slot index and
/// the slot's generation. Every call checks that the node still exists and raises
/// `DestroyedError` otherwise. Values returned are `Vector3`, `Quaternion`, `Matrix4x4`.
///
/// Examples
/// --------
/// >>> from armillary import Scene, Quaternion, Vector3
/// >>> s = Scene()
/// >>> arm = s.create("Arm", local_position=(0, 1, 0), local_rotation=Quaternion.euler(0, 90, 0))
/// >>> hand = s.create("Hand", parent=arm, local_position=(0, 0, 2)).transform
/// >>> hand.position == Vector3(2, 1, 0), hand.parent.name
/// (True, 'Arm')
#[pyclass(module = "armillary", name = "Transform", frozen)]
pub struct PyTransform {
    scene: Py<PySceneCore>,
    id: NodeId,
}

fn handle(py: Python<'_>, scene: &Py<PySceneCore>, id: NodeId) -> PyTransform {
    PyTransform {
        scene: scene.clone_ref(py),
        id,
    }
}

impl PyTransform {
    /// Runs `f` on the arena after checking that the node is alive.
    fn with<R>(
        &self,
        py: Python<'_>,
        f: impl FnOnce(&mut Hierarchy<f64>, NodeId) -> armillary_core::Result<R>,
    ) -> PyResult<R> {
        let mut s = self.scene.bind(py).borrow_mut();
        if !s.h.is_alive(self.id) {
            return Err(scene_err(Error::Invalid {
                arg: "transform",
                detail: DESTROYED.into(),
            }));
        }
        f(&mut s.h, self.id).map_err(scene_err)
    }

    /// The id of another handle, which must belong to the same scene.
    fn other_id(&self, other: &Bound<'_, PyAny>, arg: &str) -> PyResult<NodeId> {
        let t = other.cast::<PyTransform>().map_err(|_| {
            PyTypeError::new_err(format!(
                "{arg} must be a Transform, not {}",
                type_name(other)
            ))
        })?;
        let t = t.get();
        if !t.scene.is(&self.scene) {
            return Err(PyValueError::new_err(format!(
                "{arg} belongs to another scene"
            )));
        }
        Ok(t.id)
    }

    fn v3(
        &self,
        py: Python<'_>,
        f: fn(&mut Hierarchy<f64>, NodeId) -> armillary_core::Result<Vec3<f64>>,
    ) -> PyResult<PyVector3> {
        self.with(py, f).map(PyVector3::wrap)
    }
}

/// Splits `*args` into the positional values and a trailing `Space` or `Transform`.
fn split_trailing<'py>(
    args: &Bound<'py, PyTuple>,
) -> (Vec<Bound<'py, PyAny>>, Option<Bound<'py, PyAny>>) {
    let mut v: Vec<Bound<'py, PyAny>> = args.iter().collect();
    let trailing = match v.last() {
        Some(l) if l.cast::<PySpace>().is_ok() || l.cast::<PyTransform>().is_ok() => v.pop(),
        _ => None,
    };
    (v, trailing)
}

/// Three numbers or one vector.
fn vec_or_xyz(vals: &[Bound<'_, PyAny>], arg: &str) -> PyResult<Vec3<f64>> {
    match vals {
        [v] => vec3(v, arg),
        [x, y, z] => Ok(Vec3::new(number(x, "x")?, number(y, "y")?, number(z, "z")?)),
        _ => Err(PyTypeError::new_err(format!(
            "expected one Vector3 or three numbers for {arg}, got {} values",
            vals.len()
        ))),
    }
}

/// `Quaternion.Euler(v)` of finite angles; NaN or infinity is an error naming `arg`.
fn finite_euler(v: Vec3<f64>, arg: &'static str) -> Result<Quat<f64>, Error> {
    if v.is_finite() {
        Ok(uq::euler(v))
    } else {
        Err(Error::NonFinite { arg })
    }
}

#[pymethods]
impl PyTransform {
    // A GameObject holds its Transform, the Transform its scene core, the core the
    // GameObject: the handle must be visible to the garbage collector or that cycle leaks
    // every scene (found by the interop fuzzer's growing memory).
    fn __traverse__(&self, visit: PyVisit<'_>) -> Result<(), PyTraverseError> {
        visit.call(&self.scene)
    }

    // ------------------------------------------------------------ identity
    /// Slot index of the node (the row in `Scene.world_matrices()`).
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> s.create("A").transform.index, s.create("B").transform.index
    /// (0, 1)
    #[getter]
    fn index(&self) -> u32 {
        self.id.index
    }
    /// Generation of the slot when this node was created.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A").transform
    /// >>> t.generation
    /// 0
    #[getter]
    fn generation(&self) -> u32 {
        self.id.generation
    }
    /// False once the node (or an ancestor) was destroyed.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> t = s.create("A").transform
    /// >>> s.destroy(t)
    /// >>> t.is_alive
    /// False
    #[getter]
    fn is_alive(&self, py: Python<'_>) -> bool {
        self.scene.bind(py).borrow().h.is_alive(self.id)
    }
    /// The `GameObject` that owns this transform (None if created without one).
    ///
    /// Examples
    /// --------
    /// >>> go = Scene().create("Cube")
    /// >>> go.transform.game_object is go
    /// True
    #[getter]
    fn game_object(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        self.with(py, |_, _| Ok(()))?;
        let s = self.scene.bind(py).borrow();
        Ok(s.owners
            .get(self.id.index as usize)
            .and_then(|o| o.as_ref())
            .map(|o| o.clone_ref(py))
            .unwrap_or_else(|| py.None()))
    }
    /// The node's name.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("Cube").transform
    /// >>> t.name = "Box"
    /// >>> t.name, t.game_object.name
    /// ('Box', 'Box')
    #[getter]
    fn name(&self, py: Python<'_>) -> PyResult<String> {
        self.with(py, |h, id| h.name(id).map(str::to_owned))
    }
    #[setter]
    fn set_name(&self, py: Python<'_>, name: &str) -> PyResult<()> {
        self.with(py, |h, id| h.set_name(id, name))
    }

    // ------------------------------------------------------------ local values
    /// `localPosition`.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> parent = s.create("Parent", local_position=(10, 0, 0))
    /// >>> child = s.create("Child", parent=parent, local_position=(1, 2, 3)).transform
    /// >>> child.local_position, child.position
    /// (Vector3(1.0, 2.0, 3.0), Vector3(11.0, 2.0, 3.0))
    #[getter]
    fn local_position(&self, py: Python<'_>) -> PyResult<PyVector3> {
        self.v3(py, |h, id| h.local_position(id))
    }
    #[setter]
    fn set_local_position(&self, py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = vec3(v, "local_position")?;
        self.with(py, |h, id| h.set_local_position(id, v))
    }
    /// `localRotation` (the setter normalises).
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A").transform
    /// >>> t.local_rotation = Quaternion(0, 0, 0, 2)
    /// >>> t.local_rotation
    /// Quaternion(0.0, 0.0, 0.0, 1.0)
    #[getter]
    fn local_rotation(&self, py: Python<'_>) -> PyResult<PyQuaternion> {
        self.with(py, |h, id| h.local_rotation(id))
            .map(PyQuaternion::wrap)
    }
    #[setter]
    fn set_local_rotation(&self, py: Python<'_>, q: &Bound<'_, PyAny>) -> PyResult<()> {
        let q = quat(q, "local_rotation")?;
        self.with(py, |h, id| h.set_local_rotation(id, q))
    }
    /// `localEulerAngles`: `local_rotation.euler_angles`; the setter assigns `Euler(v)`.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A").transform
    /// >>> t.local_euler_angles = (0, 90, 0)
    /// >>> t.forward == Vector3.right, t.local_euler_angles == Vector3(0, 90, 0)
    /// (True, True)
    #[getter]
    fn local_euler_angles(&self, py: Python<'_>) -> PyResult<PyVector3> {
        self.v3(py, |h, id| h.local_rotation(id).map(uq::euler_angles))
    }
    #[setter]
    fn set_local_euler_angles(&self, py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = vec3(v, "local_euler_angles")?;
        self.with(py, |h, id| {
            h.set_local_rotation(id, finite_euler(v, "local_euler_angles")?)
        })
    }
    /// `localScale` (zero and negative allowed).
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> parent = s.create("Parent", local_scale=(2, 2, 2))
    /// >>> child = s.create("Child", parent=parent, local_position=(1, 0, 0)).transform
    /// >>> child.local_scale, child.position
    /// (Vector3(1.0, 1.0, 1.0), Vector3(2.0, 0.0, 0.0))
    #[getter]
    fn local_scale(&self, py: Python<'_>) -> PyResult<PyVector3> {
        self.v3(py, |h, id| h.local_scale(id))
    }
    #[setter]
    fn set_local_scale(&self, py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = vec3(v, "local_scale")?;
        self.with(py, |h, id| h.set_local_scale(id, v))
    }

    // ------------------------------------------------------------ world values
    /// World `position`.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> parent = s.create("Parent", local_position=(10, 0, 0))
    /// >>> child = s.create("Child", parent=parent).transform
    /// >>> child.position = (10, 5, 0)
    /// >>> child.local_position
    /// Vector3(0.0, 5.0, 0.0)
    #[getter]
    fn position(&self, py: Python<'_>) -> PyResult<PyVector3> {
        self.v3(py, |h, id| h.position(id))
    }
    #[setter]
    fn set_position(&self, py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = vec3(v, "position")?;
        self.with(py, |h, id| h.set_position(id, v))
    }
    /// World `rotation` (`parent.rotation * local_rotation`).
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> parent = s.create("Parent", local_rotation=Quaternion.euler(0, 90, 0))
    /// >>> child = s.create("Child", parent=parent, local_rotation=Quaternion.euler(0, 90, 0)).transform
    /// >>> child.rotation == Quaternion.euler(0, 180, 0)
    /// True
    #[getter]
    fn rotation(&self, py: Python<'_>) -> PyResult<PyQuaternion> {
        self.with(py, |h, id| h.rotation(id))
            .map(PyQuaternion::wrap)
    }
    #[setter]
    fn set_rotation(&self, py: Python<'_>, q: &Bound<'_, PyAny>) -> PyResult<()> {
        let q = quat(q, "rotation")?;
        self.with(py, |h, id| h.set_rotation(id, q))
    }
    /// `eulerAngles`: `rotation.euler_angles`; the setter assigns `Euler(v)`.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> parent = s.create("Parent", local_rotation=Quaternion.euler(0, 30, 0))
    /// >>> child = s.create("Child", parent=parent, local_rotation=Quaternion.euler(0, 60, 0)).transform
    /// >>> child.euler_angles == Vector3(0, 90, 0)
    /// True
    #[getter]
    fn euler_angles(&self, py: Python<'_>) -> PyResult<PyVector3> {
        self.v3(py, |h, id| h.rotation(id).map(uq::euler_angles))
    }
    #[setter]
    fn set_euler_angles(&self, py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = vec3(v, "euler_angles")?;
        self.with(py, |h, id| {
            h.set_rotation(id, finite_euler(v, "euler_angles")?)
        })
    }
    /// `lossyScale` (docs/unity-semantics.md §5.3 model `diag(R(rotation)ᵀ·M)`; approximate under
    /// shear).
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> parent = s.create("Parent", local_scale=(2, 2, 2))
    /// >>> s.create("Child", parent=parent, local_scale=(1, 3, 1)).transform.lossy_scale
    /// Vector3(2.0, 6.0, 2.0)
    #[getter]
    fn lossy_scale(&self, py: Python<'_>) -> PyResult<PyVector3> {
        self.v3(py, |h, id| h.lossy_scale(id))
    }
    /// True when the world matrix has shear (non-orthogonal columns).
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> parent = s.create("Parent", local_scale=(2, 1, 1))
    /// >>> child = s.create("Child", parent=parent, local_rotation=Quaternion.euler(0, 0, 45)).transform
    /// >>> parent.transform.has_shear, child.has_shear
    /// (False, True)
    #[getter]
    fn has_shear(&self, py: Python<'_>) -> PyResult<bool> {
        self.with(py, |h, id| h.has_shear(id))
    }
    /// `localToWorldMatrix`.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_position=(1, 2, 3), local_scale=(2, 2, 2)).transform
    /// >>> t.local_to_world_matrix.multiply_point((1, 0, 0))
    /// Vector3(3.0, 2.0, 3.0)
    #[getter]
    fn local_to_world_matrix(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let m = self.with(py, |h, id| h.local_to_world(id))?;
        matrix_obj(py, &m)
    }
    /// `worldToLocalMatrix` (guarded per level: a zero scale gives 0, not ∞).
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_position=(1, 2, 3), local_scale=(2, 2, 2)).transform
    /// >>> t.world_to_local_matrix.multiply_point((3, 2, 3))
    /// Vector3(1.0, 0.0, 0.0)
    #[getter]
    fn world_to_local_matrix(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let m = self.with(py, |h, id| h.world_to_local(id))?;
        matrix_obj(py, &m)
    }
    /// The exact decomposition of the world matrix (`local_to_world_matrix.decompose()`),
    /// which keeps shear that `position`/`rotation`/`lossy_scale` cannot. Raises ValueError
    /// for a singular world matrix (a zero scale somewhere up the chain).
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> parent = s.create("Parent", local_scale=(2, 1, 1))
    /// >>> child = s.create("Child", parent=parent, local_rotation=Quaternion.euler(0, 0, 45)).transform
    /// >>> d = child.world_decomposition()
    /// >>> round(d.shear.x, 6), child.local_to_world_matrix == Matrix4x4.compose(*d)
    /// (-0.6, True)
    fn world_decomposition(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let m = self.local_to_world_matrix(py)?;
        Ok(m.bind(py).call_method0("decompose")?.unbind())
    }
    /// `forward` = `rotation * Vector3.forward`; the setter is `LookRotation(v)`.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_rotation=Quaternion.euler(0, 90, 0)).transform
    /// >>> t.forward == Vector3.right
    /// True
    /// >>> t.forward = (0, 0, -1)
    /// >>> t.rotation == Quaternion.euler(0, 180, 0)
    /// True
    #[getter]
    fn forward(&self, py: Python<'_>) -> PyResult<PyVector3> {
        self.v3(py, |h, id| h.axis(id, Vec3::unit_z()))
    }
    #[setter]
    fn set_forward(&self, py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = vec3(v, "forward")?;
        self.with(py, |h, id| h.set_forward(id, v))
    }
    /// `right` = `rotation * Vector3.right`; the setter is `FromToRotation(right, v)`.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_rotation=Quaternion.euler(0, 90, 0)).transform
    /// >>> t.right == Vector3.back
    /// True
    #[getter]
    fn right(&self, py: Python<'_>) -> PyResult<PyVector3> {
        self.v3(py, |h, id| h.axis(id, Vec3::unit_x()))
    }
    #[setter]
    fn set_right(&self, py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = vec3(v, "right")?;
        self.with(py, |h, id| h.set_right(id, v))
    }
    /// `up` = `rotation * Vector3.up`; the setter is `FromToRotation(up, v)`.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_rotation=Quaternion.euler(90, 0, 0)).transform
    /// >>> t.up == Vector3.forward
    /// True
    #[getter]
    fn up(&self, py: Python<'_>) -> PyResult<PyVector3> {
        self.v3(py, |h, id| h.axis(id, Vec3::unit_y()))
    }
    #[setter]
    fn set_up(&self, py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = vec3(v, "up")?;
        self.with(py, |h, id| h.set_up(id, v))
    }
    /// `SetPositionAndRotation(position, rotation)`.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A").transform
    /// >>> t.set_position_and_rotation((1, 2, 3), Quaternion.euler(0, 90, 0))
    /// >>> t.position, t.forward == Vector3.right
    /// (Vector3(1.0, 2.0, 3.0), True)
    fn set_position_and_rotation(
        &self,
        py: Python<'_>,
        position: &Bound<'_, PyAny>,
        rotation: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let p = vec3(position, "position")?;
        let q = quat(rotation, "rotation")?;
        self.with(py, |h, id| {
            h.set_position(id, p)?;
            h.set_rotation(id, q)
        })
    }
    /// `SetLocalPositionAndRotation(local_position, local_rotation)`.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> child = s.create("Child", parent=s.create("Parent", local_position=(10, 0, 0))).transform
    /// >>> child.set_local_position_and_rotation((1, 0, 0), Quaternion.identity)
    /// >>> child.position
    /// Vector3(11.0, 0.0, 0.0)
    fn set_local_position_and_rotation(
        &self,
        py: Python<'_>,
        local_position: &Bound<'_, PyAny>,
        local_rotation: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let p = vec3(local_position, "local_position")?;
        let q = quat(local_rotation, "local_rotation")?;
        self.with(py, |h, id| {
            h.set_local_position(id, p)?;
            h.set_local_rotation(id, q)
        })
    }

    // ------------------------------------------------------------ hierarchy
    /// The parent Transform, None for a root. Assigning means `set_parent(p, True)`.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> a, b = s.create("A").transform, s.create("B").transform
    /// >>> b.parent = a
    /// >>> b.parent.name, a.parent is None
    /// ('A', True)
    #[getter]
    fn parent(&self, py: Python<'_>) -> PyResult<Option<PyTransform>> {
        let p = self.with(py, |h, id| h.parent(id))?;
        Ok(p.map(|p| handle(py, &self.scene, p)))
    }
    #[setter(parent)]
    fn set_parent_prop(&self, py: Python<'_>, parent: &Bound<'_, PyAny>) -> PyResult<()> {
        self.set_parent(py, parent, true).map(|_| ())
    }
    /// `SetParent(parent, world_position_stays=True)` (docs/unity-semantics.md §5.4). Returns True
    /// when the world matrix was kept (always the aim with `world_position_stays`); False when it
    /// could not be (shear or a zero-scale parent: the approximate model was used), or, with
    /// `world_position_stays=False`, when the world pose changed. Parenting to itself or a
    /// descendant raises ValueError.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> parent = s.create("Parent", local_position=(10, 0, 0)).transform
    /// >>> child = s.create("Child", local_position=(1, 0, 0)).transform
    /// >>> child.set_parent(parent), child.position, child.local_position
    /// (True, Vector3(1.0, 0.0, 0.0), Vector3(-9.0, 0.0, 0.0))
    /// >>> child.set_parent(None, world_position_stays=False), child.position
    /// (False, Vector3(-9.0, 0.0, 0.0))
    #[pyo3(signature = (parent, world_position_stays = true))]
    fn set_parent(
        &self,
        py: Python<'_>,
        parent: &Bound<'_, PyAny>,
        world_position_stays: bool,
    ) -> PyResult<bool> {
        let p = if parent.is_none() {
            None
        } else {
            Some(self.other_id(parent, "parent")?)
        };
        self.with(py, |h, id| h.set_parent(id, p, world_position_stays))
    }
    /// The children in sibling order.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> root = s.create("Root")
    /// >>> for n in ("A", "B"): _ = s.create(n, parent=root)
    /// >>> [c.name for c in root.transform.children]
    /// ['A', 'B']
    #[getter]
    fn children(&self, py: Python<'_>) -> PyResult<Vec<PyTransform>> {
        let c = self.with(py, |h, id| h.children(id))?;
        Ok(c.into_iter().map(|c| handle(py, &self.scene, c)).collect())
    }
    /// Number of children.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> root = s.create("Root")
    /// >>> _ = s.create("A", parent=root)
    /// >>> root.transform.child_count
    /// 1
    #[getter]
    fn child_count(&self, py: Python<'_>) -> PyResult<usize> {
        self.with(py, |h, id| h.children(id).map(|c| c.len()))
    }
    /// `GetChild(i)`; negative indices count from the end.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> root = s.create("Root")
    /// >>> for n in ("A", "B", "C"): _ = s.create(n, parent=root)
    /// >>> root.transform.get_child(0).name, root.transform.get_child(-1).name
    /// ('A', 'C')
    fn get_child(&self, py: Python<'_>, i: isize) -> PyResult<PyTransform> {
        let c = self.with(py, |h, id| h.children(id))?;
        let n = c.len() as isize;
        let k = if i < 0 { i + n } else { i };
        if k < 0 || k >= n {
            return Err(PyIndexError::new_err(format!(
                "child index {i} out of range for {n} children"
            )));
        }
        Ok(handle(py, &self.scene, c[k as usize]))
    }
    /// The topmost ancestor (itself for a root).
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> hand = s.create("Hand", parent=s.create("Arm", parent=s.create("Body"))).transform
    /// >>> hand.root.name
    /// 'Body'
    #[getter]
    fn root(&self, py: Python<'_>) -> PyResult<PyTransform> {
        let r = self.with(py, |h, mut id| {
            while let Some(p) = h.parent(id)? {
                id = p;
            }
            Ok(id)
        })?;
        Ok(handle(py, &self.scene, r))
    }
    /// `IsChildOf(parent)`: True when `parent` is this transform or one of its ancestors.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> body = s.create("Body").transform
    /// >>> hand = s.create("Hand", parent=s.create("Arm", parent=body)).transform
    /// >>> hand.is_child_of(body), body.is_child_of(hand), hand.is_child_of(hand)
    /// (True, False, True)
    fn is_child_of(&self, py: Python<'_>, parent: &Bound<'_, PyAny>) -> PyResult<bool> {
        let p = self.other_id(parent, "parent")?;
        self.with(py, |h, mut id| loop {
            if id == p {
                return Ok(true);
            }
            match h.parent(id)? {
                Some(q) => id = q,
                None => return Ok(false),
            }
        })
    }
    /// `GetSiblingIndex()`.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> root = s.create("Root")
    /// >>> a, b = s.create("A", parent=root).transform, s.create("B", parent=root).transform
    /// >>> a.get_sibling_index(), b.get_sibling_index()
    /// (0, 1)
    fn get_sibling_index(&self, py: Python<'_>) -> PyResult<usize> {
        self.with(py, |h, id| h.sibling_index(id))
    }
    /// `SetSiblingIndex(i)` (clamped to the last position).
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> root = s.create("Root")
    /// >>> for n in ("A", "B", "C"): _ = s.create(n, parent=root)
    /// >>> root.transform.get_child(0).set_sibling_index(99)
    /// >>> [c.name for c in root.transform.children]
    /// ['B', 'C', 'A']
    fn set_sibling_index(&self, py: Python<'_>, index: usize) -> PyResult<()> {
        self.with(py, |h, id| h.set_sibling_index(id, index))
    }
    /// `SetAsFirstSibling()`.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> root = s.create("Root")
    /// >>> for n in ("A", "B", "C"): _ = s.create(n, parent=root)
    /// >>> root.transform.get_child(2).set_as_first_sibling()
    /// >>> [c.name for c in root.transform.children]
    /// ['C', 'A', 'B']
    fn set_as_first_sibling(&self, py: Python<'_>) -> PyResult<()> {
        self.with(py, |h, id| h.set_sibling_index(id, 0))
    }
    /// `SetAsLastSibling()`.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> root = s.create("Root")
    /// >>> for n in ("A", "B", "C"): _ = s.create(n, parent=root)
    /// >>> root.transform.get_child(0).set_as_last_sibling()
    /// >>> [c.name for c in root.transform.children]
    /// ['B', 'C', 'A']
    fn set_as_last_sibling(&self, py: Python<'_>) -> PyResult<()> {
        self.with(py, |h, id| h.set_sibling_index(id, usize::MAX))
    }
    /// `Find(path)`: a child by name or by relative path ("Arm/Hand"); None if absent.
    ///
    /// Examples
    /// --------
    /// >>> s = Scene()
    /// >>> body = s.create("Body").transform
    /// >>> hand = s.create("Hand", parent=s.create("Arm", parent=body))
    /// >>> body.find("Arm/Hand").name, body.find("Leg") is None
    /// ('Hand', True)
    fn find(&self, py: Python<'_>, path: &str) -> PyResult<Option<PyTransform>> {
        let f = self.with(py, |h, id| h.find_child(id, path))?;
        Ok(f.map(|f| handle(py, &self.scene, f)))
    }

    // ------------------------------------------------------------ point transforms
    /// `TransformPoint(p)`: position, rotation and scale.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_position=(0, 0, 5), local_rotation=Quaternion.euler(0, 90, 0), local_scale=(2, 2, 2)).transform
    /// >>> t.transform_point((0, 0, 1)) == Vector3(2, 0, 5)
    /// True
    fn transform_point(&self, py: Python<'_>, p: &Bound<'_, PyAny>) -> PyResult<PyVector3> {
        let p = vec3(p, "point")?;
        self.with(py, |h, id| h.transform_point(id, p))
            .map(PyVector3::wrap)
    }
    /// `InverseTransformPoint(p)`.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_position=(0, 0, 5), local_rotation=Quaternion.euler(0, 90, 0), local_scale=(2, 2, 2)).transform
    /// >>> t.inverse_transform_point((2, 0, 5)) == Vector3(0, 0, 1)
    /// True
    fn inverse_transform_point(&self, py: Python<'_>, p: &Bound<'_, PyAny>) -> PyResult<PyVector3> {
        let p = vec3(p, "point")?;
        self.with(py, |h, id| h.inverse_transform_point(id, p))
            .map(PyVector3::wrap)
    }
    /// `TransformDirection(d)`: rotation only.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_position=(0, 0, 5), local_rotation=Quaternion.euler(0, 90, 0), local_scale=(2, 2, 2)).transform
    /// >>> t.transform_direction((0, 0, 1)) == Vector3.right
    /// True
    fn transform_direction(&self, py: Python<'_>, d: &Bound<'_, PyAny>) -> PyResult<PyVector3> {
        let d = vec3(d, "direction")?;
        self.with(py, |h, id| h.transform_direction(id, d))
            .map(PyVector3::wrap)
    }
    /// `InverseTransformDirection(d)`.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_rotation=Quaternion.euler(0, 90, 0), local_scale=(2, 2, 2)).transform
    /// >>> t.inverse_transform_direction(Vector3.right) == Vector3.forward
    /// True
    fn inverse_transform_direction(
        &self,
        py: Python<'_>,
        d: &Bound<'_, PyAny>,
    ) -> PyResult<PyVector3> {
        let d = vec3(d, "direction")?;
        self.with(py, |h, id| h.inverse_transform_direction(id, d))
            .map(PyVector3::wrap)
    }
    /// `TransformVector(v)`: rotation and scale.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_position=(0, 0, 5), local_rotation=Quaternion.euler(0, 90, 0), local_scale=(2, 2, 2)).transform
    /// >>> t.transform_vector((0, 0, 1)) == Vector3(2, 0, 0)
    /// True
    fn transform_vector(&self, py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<PyVector3> {
        let v = vec3(v, "vector")?;
        self.with(py, |h, id| h.transform_vector(id, v))
            .map(PyVector3::wrap)
    }
    /// `InverseTransformVector(v)`.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_rotation=Quaternion.euler(0, 90, 0), local_scale=(2, 2, 2)).transform
    /// >>> t.inverse_transform_vector((2, 0, 0)) == Vector3.forward
    /// True
    fn inverse_transform_vector(
        &self,
        py: Python<'_>,
        v: &Bound<'_, PyAny>,
    ) -> PyResult<PyVector3> {
        let v = vec3(v, "vector")?;
        self.with(py, |h, id| h.inverse_transform_vector(id, v))
            .map(PyVector3::wrap)
    }

    // ------------------------------------------------------------ motions
    /// `Rotate`: `rotate(eulers[, space])`, `rotate(x, y, z[, space])` or
    /// `rotate(axis, angle[, space])`, degrees; `space` defaults to `Space.SELF`.
    ///
    /// Examples
    /// --------
    /// >>> from armillary import Space
    /// >>> t = Scene().create("A").transform
    /// >>> t.rotate(0, 90, 0)
    /// >>> t.forward == Vector3.right
    /// True
    /// >>> t.rotate(Vector3.up, -90, Space.WORLD)
    /// >>> t.forward == Vector3.forward
    /// True
    #[pyo3(signature = (*args, space = None))]
    fn rotate(
        &self,
        py: Python<'_>,
        args: &Bound<'_, PyTuple>,
        space: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let (vals, trailing) = split_trailing(args);
        let space = space_arg(trailing.as_ref().or(space))?;
        match vals.as_slice() {
            [axis, angle] => {
                let axis = vec3(axis, "axis")?;
                let angle = number(angle, "angle")?;
                self.with(py, |h, id| h.rotate_axis(id, axis, angle, space))
            }
            _ => {
                let e = vec_or_xyz(&vals, "eulers")?;
                self.with(py, |h, id| h.rotate_euler(id, e, space))
            }
        }
    }
    /// `RotateAround(point, axis, angle)`: orbit `point` about the world `axis` by `angle`
    /// degrees, turning the rotation by the same amount.
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A", local_position=(1, 0, 0)).transform
    /// >>> t.rotate_around(Vector3.zero, Vector3.up, 90)
    /// >>> t.position == Vector3(0, 0, -1), t.forward == Vector3.right
    /// (True, True)
    fn rotate_around(
        &self,
        py: Python<'_>,
        point: &Bound<'_, PyAny>,
        axis: &Bound<'_, PyAny>,
        angle: f64,
    ) -> PyResult<()> {
        let p = vec3(point, "point")?;
        let a = vec3(axis, "axis")?;
        self.with(py, |h, id| h.rotate_around(id, p, a, angle))
    }
    /// `Translate`: `translate(v[, space | relative_to])` or `translate(x, y, z[, ...])`.
    /// `Space.SELF` (default) moves along the object's own axes ignoring its scale;
    /// `Space.WORLD` along the world axes; a Transform along that transform's axes.
    ///
    /// Examples
    /// --------
    /// >>> from armillary import Space
    /// >>> t = Scene().create("A", local_rotation=Quaternion.euler(0, 90, 0)).transform
    /// >>> t.translate(0, 0, 1)
    /// >>> t.position == Vector3(1, 0, 0)
    /// True
    /// >>> t.translate(0, 0, 1, Space.WORLD)
    /// >>> t.position == Vector3(1, 0, 1)
    /// True
    #[pyo3(signature = (*args, space = None))]
    fn translate(
        &self,
        py: Python<'_>,
        args: &Bound<'_, PyTuple>,
        space: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let (vals, trailing) = split_trailing(args);
        let v = vec_or_xyz(&vals, "translation")?;
        let how = trailing.as_ref().or(space);
        if let Some(t) = how.filter(|t| t.cast::<PyTransform>().is_ok()) {
            let rel = self.other_id(t, "relative_to")?;
            return self.with(py, |h, id| h.translate_relative(id, v, rel));
        }
        let space = space_arg(how)?;
        self.with(py, |h, id| h.translate(id, v, space))
    }
    /// `LookAt(target, world_up=Vector3.up)`: `target` is a Transform or a world point.
    /// A target at the object's own position leaves the rotation unchanged (model).
    ///
    /// Examples
    /// --------
    /// >>> t = Scene().create("A").transform
    /// >>> t.look_at((10, 0, 0))
    /// >>> t.forward == Vector3.right, t.up == Vector3.up
    /// (True, True)
    #[pyo3(signature = (target, world_up = None))]
    fn look_at(
        &self,
        py: Python<'_>,
        target: &Bound<'_, PyAny>,
        world_up: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let up = match world_up {
            Some(u) if !u.is_none() => vec3(u, "world_up")?,
            _ => Vec3::unit_y(),
        };
        if target.cast::<PyTransform>().is_ok() {
            let t = self.other_id(target, "target")?;
            return self.with(py, |h, id| {
                let p = h.position(t)?;
                h.look_at(id, p, up)
            });
        }
        let p = vec3(target, "target")?;
        self.with(py, |h, id| h.look_at(id, p, up))
    }

    fn __richcmp__(&self, other: &Bound<'_, PyAny>, op: CompareOp, py: Python<'_>) -> Py<PyAny> {
        let Ok(o) = other.cast::<PyTransform>() else {
            return py.NotImplemented();
        };
        let o = o.get();
        let eq = o.scene.is(&self.scene) && o.id == self.id;
        crate::value::eq_ne(py, op, eq)
    }
    fn __hash__(&self) -> u64 {
        ((self.scene.as_ptr() as u64) << 8)
            ^ ((self.id.index as u64) << 32)
            ^ self.id.generation as u64
    }
    fn __repr__(&self, py: Python<'_>) -> String {
        let s = self.scene.bind(py).borrow();
        match s.h.name(self.id) {
            Ok(n) => format!("Transform({n:?}, index={})", self.id.index),
            Err(_) => format!("Transform(<destroyed>, index={})", self.id.index),
        }
    }
}

fn rows_of<const K: usize>(
    a: &PyReadonlyArray2<'_, f64>,
    arg: &str,
    n: usize,
) -> PyResult<Vec<[f64; K]>> {
    let shape = a.shape();
    if shape != [n, K] {
        return Err(PyValueError::new_err(format!(
            "{arg} must have shape ({n}, {K}), got {shape:?}"
        )));
    }
    let s = a
        .as_slice()
        .map_err(|_| PyValueError::new_err(format!("{arg} must be C-contiguous")))?;
    Ok(s.chunks_exact(K)
        .map(|c| {
            let mut r = [0.0; K];
            r.copy_from_slice(c);
            r
        })
        .collect())
}

#[pymethods]
impl PySceneCore {
    #[new]
    fn new() -> Self {
        Self {
            h: Hierarchy::new(),
            owners: Vec::new(),
        }
    }

    /// Creates a node (identity local transform) as the last child of `parent`.
    #[pyo3(signature = (name, parent = None, owner = None))]
    fn create(
        slf: &Bound<'_, Self>,
        name: &str,
        parent: Option<&Bound<'_, PyAny>>,
        owner: Option<Py<PyAny>>,
    ) -> PyResult<PyTransform> {
        let py = slf.py();
        let me = slf.clone().unbind();
        let p = match parent {
            Some(p) if !p.is_none() => {
                let t = p.cast::<PyTransform>().map_err(|_| {
                    PyTypeError::new_err(format!(
                        "parent must be a Transform, not {}",
                        type_name(p)
                    ))
                })?;
                if !t.get().scene.is(&me) {
                    return Err(PyValueError::new_err("parent belongs to another scene"));
                }
                Some(t.get().id)
            }
            _ => None,
        };
        let mut s = slf.borrow_mut();
        let id = s.h.create(name, p).map_err(scene_err)?;
        let i = id.index as usize;
        if s.owners.len() <= i {
            s.owners.resize_with(i + 1, || None);
        }
        s.owners[i] = owner;
        Ok(handle(py, &me, id))
    }

    /// Destroys the node and its subtree; returns the slot indices destroyed.
    fn destroy(&mut self, t: &Bound<'_, PyAny>) -> PyResult<Vec<u32>> {
        let t = t
            .cast::<PyTransform>()
            .map_err(|_| PyTypeError::new_err("destroy() takes a Transform"))?;
        let id = t.get().id;
        let mut gone = Vec::new();
        let mut stack = vec![id];
        while let Some(j) = stack.pop() {
            gone.push(j.index);
            stack.extend(self.h.children(j).map_err(scene_err)?);
        }
        self.h.destroy(id).map_err(scene_err)?;
        for &i in &gone {
            if let Some(o) = self.owners.get_mut(i as usize) {
                *o = None;
            }
        }
        Ok(gone)
    }

    /// `GameObject.Find`: by name or path ("Cube/Sphere"; a leading "/" anchors at a root).
    fn find(slf: &Bound<'_, Self>, path: &str) -> Option<PyTransform> {
        let me = slf.clone().unbind();
        let id = slf.borrow_mut().h.find(path);
        id.map(|id| handle(slf.py(), &me, id))
    }

    /// The root transforms in order.
    fn roots(slf: &Bound<'_, Self>) -> Vec<PyTransform> {
        let me = slf.clone().unbind();
        let r = slf.borrow().h.roots();
        r.into_iter().map(|id| handle(slf.py(), &me, id)).collect()
    }

    /// The live transform in slot `index`, or None.
    fn transform_at(slf: &Bound<'_, Self>, index: usize) -> Option<PyTransform> {
        let me = slf.clone().unbind();
        let id = slf.borrow().h.id_at(index);
        id.map(|id| handle(slf.py(), &me, id))
    }

    /// Unity's `activeSelf` of the node behind `t`.
    fn active_self(&self, t: PyRef<'_, PyTransform>) -> PyResult<bool> {
        self.h.active_self(t.id).map_err(scene_err)
    }

    /// Unity's `SetActive` on the node behind `t`.
    fn set_active(&mut self, t: PyRef<'_, PyTransform>, active: bool) -> PyResult<()> {
        self.h.set_active(t.id, active).map_err(scene_err)
    }

    /// Unity's `activeInHierarchy`: `t` and all its ancestors active.
    fn active_in_hierarchy(&self, t: PyRef<'_, PyTransform>) -> PyResult<bool> {
        self.h.active_in_hierarchy(t.id).map_err(scene_err)
    }

    /// Number of live nodes.
    fn __len__(&self) -> usize {
        self.h.len()
    }

    /// Number of slots (rows of `world_matrices`).
    #[getter]
    fn slot_count(&self) -> usize {
        self.h.slot_count()
    }

    /// Recomputes every dirty world matrix in one pass (GIL released); returns how many.
    fn propagate(&mut self, py: Python<'_>) -> usize {
        let h = &mut self.h;
        py.detach(|| h.propagate())
    }

    /// Every slot's world matrix, shape (slot_count, 4, 4), rows `a[k][r][c] = m_rc`;
    /// NaN for destroyed slots.
    fn world_matrices<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let h = &mut self.h;
        let flat: Vec<f64> = py.detach(|| {
            let w = h.world_matrices();
            let mut out = Vec::with_capacity(w.len() * 16);
            for m in w {
                for r in 0..4 {
                    for c in 0..4 {
                        out.push(m.get(r, c));
                    }
                }
            }
            out
        });
        let n = flat.len() / 16;
        Ok(PyArray1::from_vec(py, flat).reshape([n, 4, 4])?.into_any())
    }

    /// Sets many local transforms: `indices` (n,) int64 slot indices, `positions` (n, 3),
    /// `rotations` (n, 4) (x, y, z, w; normalised), `scales` (n, 3), all float64.
    fn set_local_trs_batch(
        &mut self,
        py: Python<'_>,
        indices: PyReadonlyArray1<'_, i64>,
        positions: PyReadonlyArray2<'_, f64>,
        rotations: PyReadonlyArray2<'_, f64>,
        scales: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<()> {
        let idx = indices
            .as_slice()
            .map_err(|_| PyValueError::new_err("indices must be C-contiguous"))?;
        let n = idx.len();
        let idx: Vec<usize> = idx
            .iter()
            .enumerate()
            .map(|(k, &i)| {
                usize::try_from(i)
                    .map_err(|_| PyValueError::new_err(format!("indices[{k}] = {i} is negative")))
            })
            .collect::<PyResult<_>>()?;
        let p: Vec<Vec3<f64>> = rows_of::<3>(&positions, "positions", n)?
            .into_iter()
            .map(Vec3::from_array)
            .collect();
        let q: Vec<Quat<f64>> = rows_of::<4>(&rotations, "rotations", n)?
            .into_iter()
            .map(Quat::from_array)
            .collect();
        let s: Vec<Vec3<f64>> = rows_of::<3>(&scales, "scales", n)?
            .into_iter()
            .map(Vec3::from_array)
            .collect();
        let h = &mut self.h;
        py.detach(|| h.set_local_trs_batch(&idx, &p, &q, &s))
            .map_err(scene_err)
    }

    /// World positions (n, 3), rotations (n, 4) and lossy scales (n, 3) of the given slots;
    /// NaN rows for destroyed slots.
    fn world_poses<'py>(
        &mut self,
        py: Python<'py>,
        indices: Vec<usize>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let n = indices.len();
        let (mut p, mut q, mut s) = (
            Vec::with_capacity(3 * n),
            Vec::with_capacity(4 * n),
            Vec::with_capacity(3 * n),
        );
        self.h.propagate();
        for &i in &indices {
            match self.h.world_pose_at(i) {
                Some((a, b, c)) => {
                    p.extend(a.to_array());
                    q.extend(b.to_array());
                    s.extend(c.to_array());
                }
                None => {
                    p.extend([f64::NAN; 3]);
                    q.extend([f64::NAN; 4]);
                    s.extend([f64::NAN; 3]);
                }
            }
        }
        Ok((
            PyArray1::from_vec(py, p).reshape([n, 3])?.into_any(),
            PyArray1::from_vec(py, q).reshape([n, 4])?.into_any(),
            PyArray1::from_vec(py, s).reshape([n, 3])?.into_any(),
        ))
    }

    fn __traverse__(&self, visit: PyVisit<'_>) -> Result<(), PyTraverseError> {
        for o in self.owners.iter().flatten() {
            visit.call(o)?;
        }
        Ok(())
    }

    fn __clear__(&mut self) {
        self.owners.clear();
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySpace>()?;
    m.add_class::<PyTransform>()?;
    m.add_class::<PySceneCore>()?;
    m.add("DestroyedError", m.py().get_type::<DestroyedError>())?;
    Ok(())
}
