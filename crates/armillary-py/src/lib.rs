//! PyO3 bindings of `armillary-core`, exposed to Python as `armillary._core`.
//!
//! This crate holds no math. Each file wraps one concept: it converts Python arguments to
//! core types (with errors that name the argument), calls the core, and converts back.

// Method names are Unity's (`to_angle_axis` on a Copy type) and PyO3 signatures are what
// they are; these two lints do not fit a binding crate.
#![allow(clippy::wrong_self_convention, clippy::type_complexity)]

use pyo3::prelude::*;

mod args;
mod batch;
mod conversions;
mod fit;
mod interop;
mod interpolation;
mod matrix4x4;
mod quaternion;
mod raw_slots;
mod scene;
mod skinning;
mod value;
mod value_alloc;
mod vector3;
mod vector4;

/// The compiled core of armillary. Import from `armillary`, not from here.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    vector3::register(m)?;
    vector4::register(m)?;
    quaternion::register(m)?;
    matrix4x4::register(m)?;
    conversions::register(m)?;
    fit::register(m)?;
    interpolation::register(m)?;
    batch::register(m)?;
    scene::register(m)?;
    interop::register(m)?;
    skinning::register(m)?;
    m.add_function(wrap_pyfunction!(value::_freeze_value_class, m)?)?;
    Ok(())
}
