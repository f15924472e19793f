//! How objects of the value classes (Vector3, Vector4, Quaternion, Matrix4x4) are
//! allocated and freed: as objects the cycle collector never sees.
//!
//! PyO3 gives every pyclass `Py_TPFLAGS_HAVE_GC`. A GC object is allocated behind a
//! two-word `PyGC_Head` and linked into generation 0, and each allocation counts toward
//! the next generation-0 collection (`_PyObject_GC_Link`, every 700 objects by default),
//! which scans every young tracked container, such as a list being filled with results.
//! A value object holds numbers only, no Python reference, so it can never be in a cycle:
//! all of that is pure cost (docs/performance.md, scalar calls). So:
//!
//! - [`alloc_value`] (`tp_alloc`) allocates the object and its GC head with
//!   `PyObject_Malloc`, zeroed: a zeroed head is what `gc_alloc` writes, and it reads as
//!   untracked and not finalised (`PyObject_GC_IsTracked` / `IsFinalized` are 0). Unlike
//!   `PyObject_GC_New` it does not count toward a collection, as a `float` does not.
//! - [`dealloc_value`] (`tp_dealloc`) gives the memory back with `PyObject_Free` and drops
//!   the reference to the type. PyO3's dealloc would run its trampoline (panic guard,
//!   attach count), drop contents that need no drop, and free by `PyObject_GC_Del`, which
//!   uncounts an allocation this module never counted.
//!
//! That layout (a GC head of exactly two words before the object, zero meaning
//! untracked) is CPython's for 3.8 to 3.14 with the GIL, for a type without a managed
//! `__dict__` or weak-reference list. [`decide`] checks it at import with public API;
//! where it does not hold (a free-threaded build, PyPy, a future CPython) every object is
//! allocated by `PyObject_GC_New` and freed by `PyObject_GC_Del`, untracked still, which
//! is correct on any CPython and 8 ns slower per object here.
//! `tests/test_value_objects.py` asserts which way this build went.
//!
//! With `ARMILLARY_SAFE_SLOTS=1` nothing here is installed (`value::safe_slots`): the
//! objects are PyO3's own, tracked GC objects. docs/fast-paths.md lists what this file
//! assumes, which tests guard it, and what to check when upgrading PyO3 or CPython.

use std::sync::OnceLock;

use pyo3::ffi;
use pyo3::prelude::*;
use pyo3::types::PyList;

/// The size of `PyGC_Head` (two pointers) in the CPython builds this module relies on.
const GC_HEAD: usize = 2 * core::mem::size_of::<usize>();

/// Whether value objects carry a GC head of their own making (`true`) or are allocated by
/// `PyObject_GC_New` (`false`); decided once, before the first value object exists.
static OWN_HEAD: OnceLock<bool> = OnceLock::new();

/// Whether this interpreter lays GC objects out as [`alloc_value`] assumes: the GC head
/// of a list (a GC type without pre-header flags) is two words, and an object with a
/// zeroed head reads as untracked and not finalised. Decided once, with `ty` (a value
/// class, not yet instantiated) as the probe's type.
fn decide(py: Python<'_>, ty: *mut ffi::PyTypeObject) -> PyResult<bool> {
    // (A free-threaded build has no GC head: the difference is 0 there; PyPy has no
    // `sys.getsizeof`: an error, read as false.)
    // `sys.getsizeof` adds the GC pre-header to `__sizeof__` (`_PyType_PreHeaderSize`).
    let list = PyList::empty(py);
    let with_head: usize = py
        .import("sys")?
        .call_method1("getsizeof", (&list,))?
        .extract()?;
    let bare: usize = list.call_method0("__sizeof__")?.extract()?;
    if with_head.checked_sub(bare) != Some(GC_HEAD) {
        return Ok(false);
    }
    // SAFETY: `ty` is a live, ready type whose slots are still PyO3's; the probe is a
    // zeroed block of its size behind a zeroed head, initialised by `PyObject_Init` (type,
    // reference count, the type's reference), inspected by the GC's public predicates and
    // released through the ordinary path (`Py_DECREF`: PyO3's dealloc, which gives the
    // type's reference back, then `PyObject_GC_Del`, which frees the block from its start
    // two words before the object: the layout just checked). The contents are zero, a
    // valid value with nothing to drop.
    unsafe {
        let obj = alloc_own_head(ty);
        if obj.is_null() {
            return Err(PyErr::fetch(py));
        }
        let sound = ffi::PyObject_GC_IsTracked(obj) == 0 && ffi::PyObject_GC_IsFinalized(obj) == 0;
        ffi::Py_DECREF(obj);
        Ok(sound)
    }
}

/// Makes `ty` (a value class that was just added, with no instance from Python code yet)
/// allocate and free its objects by this module's functions.
///
/// # Safety
/// The contents of `ty`'s objects must need no drop, hold no Python reference and `ty`
/// must have no subclasses, no `__dict__` and no weak-reference list.
pub unsafe fn install(py: Python<'_>, ty: *mut ffi::PyTypeObject) -> PyResult<()> {
    // SAFETY: reading the flags of a live type.
    let flags = unsafe { (*ty).tp_flags };
    // Py_TPFLAGS_MANAGED_DICT (1 << 4, 3.11+) and Py_TPFLAGS_MANAGED_WEAKREF (1 << 3,
    // 3.12+; unused before): the flags that put more words before the object.
    let pre_header: core::ffi::c_ulong = (1 << 4) | (1 << 3);
    let own = *OWN_HEAD.get_or_init(|| decide(py, ty).unwrap_or(false));
    if own && flags & pre_header != 0 {
        // Every value class is laid out alike; one that is not would be a programming error.
        return Err(pyo3::exceptions::PyRuntimeError::new_err(
            "a value class has a managed dict or weak-reference list",
        ));
    }
    // SAFETY: the caller's contract; the slots have the C signatures CPython calls them
    // with, and no object of `ty` made by `tp_alloc` exists yet (the class attributes PyO3
    // made while building the type are tracked GC objects: `dealloc_value` frees those as
    // such).
    unsafe {
        (*ty).tp_alloc = Some(alloc_value);
        (*ty).tp_dealloc = Some(dealloc_value);
        (*ty).tp_free = Some(free_value);
    }
    Ok(())
}

/// Whether value objects carry a GC head of this module's making (`_core._own_gc_head`).
pub fn own_gc_head() -> bool {
    OWN_HEAD.get().copied().unwrap_or(false)
}

/// A zeroed object of `ty` behind a zeroed GC head, initialised by `PyObject_Init`; null
/// with MemoryError set.
///
/// # Safety
/// Attached thread; `ty` a live type of fixed size.
unsafe fn alloc_own_head(ty: *mut ffi::PyTypeObject) -> *mut ffi::PyObject {
    // SAFETY: the block is `GC_HEAD + tp_basicsize` bytes from the object allocator; the
    // object starts `GC_HEAD` bytes in, where `gc_alloc` would place it.
    unsafe {
        let size = GC_HEAD + (*ty).tp_basicsize as usize;
        let mem = ffi::PyObject_Malloc(size).cast::<u8>();
        if mem.is_null() {
            return ffi::PyErr_NoMemory();
        }
        core::ptr::write_bytes(mem, 0, size);
        ffi::PyObject_Init(mem.add(GC_HEAD).cast(), ty)
    }
}

/// Frees the block of an object made by [`alloc_own_head`].
///
/// # Safety
/// `obj` came from `alloc_own_head` and is not used afterwards.
unsafe fn free_own_head(obj: *mut core::ffi::c_void) {
    // SAFETY: the block starts `GC_HEAD` bytes before the object.
    unsafe { ffi::PyObject_Free(obj.cast::<u8>().sub(GC_HEAD).cast()) }
}

/// `tp_alloc` of the value classes: a zeroed, untracked object with its type and
/// reference count set (as `PyType_GenericAlloc` returns, but never tracked).
unsafe extern "C" fn alloc_value(
    ty: *mut ffi::PyTypeObject,
    nitems: ffi::Py_ssize_t,
) -> *mut ffi::PyObject {
    // SAFETY: called by CPython or by `raw_slots` (attached thread) with a valid value
    // class; a null result carries MemoryError. The value classes have a fixed size, so
    // `nitems` is 0: anything else is refused as CPython's allocator would refuse it.
    unsafe {
        if nitems != 0 {
            ffi::PyErr_SetString(
                ffi::PyExc_SystemError,
                c"value classes have a fixed size".as_ptr(),
            );
            return core::ptr::null_mut();
        }
        if own_gc_head() {
            return alloc_own_head(ty);
        }
        let obj = ffi::PyObject_GC_New::<ffi::PyObject>(ty);
        if !obj.is_null() {
            let head = core::mem::size_of::<ffi::PyObject>();
            let size = (*ty).tp_basicsize as usize;
            core::ptr::write_bytes(obj.cast::<u8>().add(head), 0, size - head);
        }
        obj
    }
}

/// `tp_free` of the value classes: the counterpart of [`alloc_value`].
unsafe extern "C" fn free_value(obj: *mut core::ffi::c_void) {
    // SAFETY: called for an object of a value class that is being freed. One that is
    // tracked was made by PyO3 before `install` (a class attribute): a `PyObject_GC_New`
    // object like any other, freed by `PyObject_GC_Del`.
    unsafe {
        let o = obj.cast::<ffi::PyObject>();
        if own_gc_head() && ffi::PyObject_GC_IsTracked(o) == 0 {
            free_own_head(obj);
        } else {
            ffi::PyObject_GC_UnTrack(obj);
            ffi::PyObject_GC_Del(obj);
        }
    }
}

/// `tp_dealloc` of the value classes: frees the object, then drops the reference to the
/// (heap) type that it held. Their contents need no drop.
unsafe extern "C" fn dealloc_value(obj: *mut ffi::PyObject) {
    // SAFETY: called by CPython (attached thread) for an object of a value class whose
    // reference count reached zero.
    unsafe {
        let ty = ffi::Py_TYPE(obj);
        free_value(obj.cast());
        ffi::Py_DECREF(ty.cast());
    }
}
