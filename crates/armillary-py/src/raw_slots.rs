//! `Quaternion * Quaternion` and `Quaternion * Vector3` as C-API slot functions, the two
//! scalar calls that PyO3's generated slots kept at 0.7× PyGLM (docs/performance.md,
//! scalar calls).
//!
//! PyO3's `nb_multiply` enters a trampoline (panic guard, per-call attach count in
//! thread-local storage), casts both operands and builds the result through
//! `PyClassInitializer` and `object.__new__`. With every operand of an exact value type,
//! none of that is needed: [`quaternion_multiply`] tests the two types, reads both values,
//! calls the core's product and writes the result into a fresh object of the type's own
//! `tp_alloc`. Every other operand pair (a number, a subclass of `float`, something
//! unknown) goes to PyO3's slot, which is kept and called unchanged.
//!
//! Writing a value into an object takes its place inside PyO3's object, which PyO3 does
//! not publish. [`ValueLayout::measure`] therefore measures it at import from an object
//! PyO3 built (the distance from the object to `Bound::get()`), and checks that this
//! object is, byte for byte, a zeroed object with the value at that place: exactly what
//! [`ValueLayout::new_object`] makes. If a PyO3 release ever lays objects out otherwise
//! (a borrow flag, a thread id), the check fails, the slot is not installed and PyO3's
//! own slot stays; `tests/test_value_objects.py` asserts that the slot is installed, so
//! such an upgrade is seen as a test failure, not as a silent slowdown.
//!
//! `ARMILLARY_SAFE_SLOTS=1` keeps PyO3's slot without measuring anything
//! (`value::safe_slots`); docs/fast-paths.md lists what this file assumes, which tests
//! guard it, and what to check when upgrading PyO3 or CPython.

use core::marker::PhantomData;
use std::sync::OnceLock;

use pyo3::prelude::*;
use pyo3::{ffi, PyClass};

use crate::quaternion::PyQuaternion;
use crate::vector3::PyVector3;

/// Where the value of a frozen value class `T` lives inside its Python objects.
pub struct ValueLayout<T> {
    ty: *mut ffi::PyTypeObject,
    offset: usize,
    _value: PhantomData<T>,
}

// SAFETY: the type object is immortal for the process (a PyO3 class's type is never
// freed once created) and is only used with the interpreter attached.
unsafe impl<T> Send for ValueLayout<T> {}
unsafe impl<T> Sync for ValueLayout<T> {}

impl<T> ValueLayout<T>
where
    T: PyClass<Frozen = pyo3::pyclass::boolean_struct::True> + Sync + Copy,
{
    /// The layout of `T`'s objects, measured on `probe` (an object PyO3 built from a value
    /// whose bytes are all significant, no padding, none of them zero), or `None` when the
    /// object is not a zeroed object holding just the value at one place.
    pub fn measure(probe: &Bound<'_, T>) -> Option<Self> {
        let obj = probe.as_ptr().cast::<u8>();
        let value = probe.get() as *const T as *const u8;
        let ty = probe.as_any().get_type().as_type_ptr();
        let head = core::mem::size_of::<ffi::PyObject>();
        let size = core::mem::size_of::<T>();
        // SAFETY: `ty` is the live type of `probe`; `tp_basicsize` is its object size.
        let basic = unsafe { (*ty).tp_basicsize } as usize;
        let offset = (value as usize).checked_sub(obj as usize)?;
        if offset < head || offset + size > basic {
            return None;
        }
        // SAFETY: the object's `basic` bytes are readable (it is alive, held by `probe`),
        // and the value's `size` bytes lie inside them (checked above).
        let (body, bytes) = unsafe {
            (
                core::slice::from_raw_parts(obj.add(head), basic - head),
                core::slice::from_raw_parts(value, size),
            )
        };
        let value_range = offset - head..offset - head + size;
        let zero_elsewhere = body
            .iter()
            .enumerate()
            .all(|(i, &b)| value_range.contains(&i) || b == 0);
        let value_nonzero = bytes.iter().all(|&b| b != 0);
        (zero_elsewhere && value_nonzero).then_some(Self {
            ty,
            offset,
            _value: PhantomData,
        })
    }

    /// Whether `obj` is exactly of this type (the value classes cannot be subclassed).
    ///
    /// # Safety
    /// `obj` must be a valid object pointer.
    #[inline(always)]
    unsafe fn is_exact(&self, obj: *mut ffi::PyObject) -> bool {
        // SAFETY: the caller passes a valid object.
        unsafe { ffi::Py_TYPE(obj) == self.ty }
    }

    /// The value held by `obj`.
    ///
    /// # Safety
    /// `obj` must be an object of exactly this type.
    #[inline(always)]
    unsafe fn read(&self, obj: *mut ffi::PyObject) -> T {
        // SAFETY: an object of this type holds an initialised `T` at `offset` (measured).
        unsafe {
            obj.cast::<u8>()
                .add(self.offset)
                .cast::<T>()
                .read_unaligned()
        }
    }

    /// A new object of this type holding `value` (a new reference), or null with
    /// MemoryError set.
    ///
    /// # Safety
    /// The interpreter must be attached (as in any slot function).
    #[inline(always)]
    unsafe fn new_object(&self, value: T) -> *mut ffi::PyObject {
        // SAFETY: `tp_alloc` of a value class is `value_alloc::alloc_value`: a zeroed object
        // of `tp_basicsize` bytes with type and reference count set; `measure` checked that
        // PyO3's own objects are exactly that plus the value at `offset`.
        unsafe {
            let alloc = (*self.ty).tp_alloc.unwrap_unchecked();
            let obj = alloc(self.ty, 0);
            if !obj.is_null() {
                obj.cast::<u8>()
                    .add(self.offset)
                    .cast::<T>()
                    .write_unaligned(value);
            }
            obj
        }
    }
}

/// What [`quaternion_multiply`] needs: both layouts and PyO3's slot for the other cases.
struct Multiply {
    quaternion: ValueLayout<PyQuaternion>,
    vector3: ValueLayout<PyVector3>,
    fallback: ffi::binaryfunc,
}

static MULTIPLY: OnceLock<Multiply> = OnceLock::new();

/// `Quaternion.__mul__` / `__rmul__` (`nb_multiply`): the Hamilton product `a * b` of two
/// quaternions, or the rotation of a Vector3 `b` by `a`; any other operands go to PyO3's
/// slot.
unsafe extern "C" fn quaternion_multiply(
    a: *mut ffi::PyObject,
    b: *mut ffi::PyObject,
) -> *mut ffi::PyObject {
    // SAFETY: this slot is installed only after MULTIPLY is set (`install`); CPython
    // calls it with the interpreter attached and two valid operands. Nothing here can
    // panic: the core's product and rotation are plain arithmetic.
    unsafe {
        let m = MULTIPLY.get().unwrap_unchecked();
        if m.quaternion.is_exact(a) {
            let q = m.quaternion.read(a).q;
            if m.quaternion.is_exact(b) {
                let r = m.quaternion.read(b).q;
                return m.quaternion.new_object(PyQuaternion::wrap(q * r));
            }
            if m.vector3.is_exact(b) {
                let v = m.vector3.read(b).v;
                return m.vector3.new_object(PyVector3::wrap(q.rotate(v)));
            }
        }
        (m.fallback)(a, b)
    }
}

/// Installs [`quaternion_multiply`] as Quaternion's `nb_multiply` when both layouts
/// measure as expected; returns whether it did (exposed as `_core._raw_multiply`).
pub fn install(py: Python<'_>) -> PyResult<bool> {
    // Probe values: every byte of each component non-zero.
    let probe = -1.234_567_890_123_456_7e-3;
    let q = Bound::new(
        py,
        PyQuaternion::wrap(armillary_core::Quat::new(probe, probe, probe, probe)),
    )?;
    let v = Bound::new(
        py,
        PyVector3::wrap(armillary_core::Vec3::new(probe, probe, probe)),
    )?;
    let (Some(quaternion), Some(vector3)) = (ValueLayout::measure(&q), ValueLayout::measure(&v))
    else {
        return Ok(false);
    };
    let ty = quaternion.ty;
    // SAFETY: the type is alive and ready; its number methods are the heap type's own
    // table (`tp_as_number` of a heap type points into the type object).
    let Some(fallback) = (unsafe { (*(*ty).tp_as_number).nb_multiply }) else {
        return Ok(false);
    };
    if MULTIPLY
        .set(Multiply {
            quaternion,
            vector3,
            fallback,
        })
        .is_err()
    {
        return Ok(true); // installed already (the module is initialised once)
    }
    // SAFETY: as above; CPython reads `nb_multiply` from the table at every `*`, and the
    // type's `__mul__` descriptors keep calling PyO3's slot, which stays correct.
    unsafe {
        (*(*ty).tp_as_number).nb_multiply = Some(quaternion_multiply);
        ffi::PyType_Modified(ty);
    }
    Ok(true)
}
