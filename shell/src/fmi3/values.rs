//! fmi3Get / fmi3Set of every FMI 3.0 type. This FMU's variables are
//! Float64, Int32, Enumeration (read and written as Int64, FMI 3.0.2) and
//! Boolean, all scalars; the other types are refused for any variable,
//! naming it and its type. The FMI 3.0 Enumerations are the selectors
//! that the FMI 2.0 description (the single source) keeps as Integers for
//! libcosim, with their items as TypeDefinitions (pack/fmi3xml.py): in the
//! variable table they are Integers, so Int64 takes Integer variables as
//! well as Enumerations (Int32 takes Integers only).
use fmi_sys::fmi3::*;

use super::{guarded, Component, Function};
use crate::guard::{slice, slice_mut, wrong_type};
use crate::variables::unknown_reference;
use crate::{CallResult, Failure, Model, Value, VarType, Variable};

/// Scalars only: one value per value reference.
#[inline]
fn check_scalar(nvr: usize, n_values: usize) -> CallResult {
    if nvr == n_values {
        return Ok(());
    }
    Err(Failure::Error(format!(
        "nValues = {n_values}, but nValueReferences = {nvr}: every variable of this FMU is a scalar, one value each"
    )))
}

/// The variables `vrs` must all be of type `ty` (the function `f` serves
/// that type only; Int64, [`VarType::Enumeration`], also Integers).
fn check_types<M: Model>(vrs: &[u32], ty: VarType, f: Function) -> CallResult {
    for &vr in vrs {
        let v = M::Var::from_vr(vr).ok_or_else(|| {
            Failure::Error(unknown_reference(vr, M::description().variables.len()))
        })?;
        if !type_ok(v.info().ty, ty) {
            return Err(wrong_type(v.info(), f.name()));
        }
    }
    Ok(())
}

/// Whether a variable of type `t` is read and written by the functions of
/// type `ty` (Int64, for Enumerations, also takes Integers).
#[inline]
fn type_ok(t: VarType, ty: VarType) -> bool {
    t == ty || (ty == VarType::Enumeration && t == VarType::Integer)
}

/// The body of a Get by `f`: `convert` takes the model's value, or None
/// for a variable of another type (the value's variant is its type but
/// for Int32, which takes Integers and not Enumerations).
///
/// # Safety
/// The pointers are NULL or hold `nvr` (`n_values`) elements.
unsafe fn get<M: Model, T>(
    comp: &mut Component<M>,
    (vr, nvr): (*const fmi3ValueReference, usize),
    (values, n_values): (*mut T, usize),
    f: Function,
    convert: impl Fn(&crate::VarInfo, Value) -> Option<T>,
) -> CallResult {
    check_scalar(nvr, n_values)?;
    let (vrs, out) = unsafe {
        (
            slice(vr, nvr, "valueReferences")?,
            slice_mut(values, nvr, "values")?,
        )
    };
    super::intermediate::check_get(comp, vrs)?;
    // The type is checked per variable as it is read (as in FMI 2.0): no
    // second pass over the references on the hot path.
    comp.instance.get(vrs, out, |info, x| {
        convert(info, x).ok_or_else(|| wrong_type(info, f.name()))
    })
}

/// The body of a Set of type `ty`: `convert` makes the model's value;
/// `refused` names a value the type cannot hold (Int64's beyond Int32), or
/// None. Then the path of FMI 2.0's fmi2SetReal ([`crate::Instance::set_values`]:
/// every value checked before any is applied, small batches on the stack).
///
/// # Safety
/// The pointers are NULL or hold `nvr` (`n_values`) elements.
unsafe fn set<M: Model, T: Copy>(
    comp: &mut Component<M>,
    (vr, nvr): (*const fmi3ValueReference, usize),
    (values, n_values): (*const T, usize),
    (ty, f): (VarType, Function),
    (convert, refused): (impl Fn(T) -> Value, impl Fn(T) -> Option<String>),
) -> CallResult {
    check_scalar(nvr, n_values)?;
    let (vrs, vals) = unsafe {
        (
            slice(vr, nvr, "valueReferences")?,
            slice(values, nvr, "values")?,
        )
    };
    // Float64 and Boolean values of another variable type are refused by
    // the value checks of Instance::set; Int32 and Int64 values look alike.
    if matches!(ty, VarType::Integer | VarType::Enumeration) {
        check_types::<M>(vrs, ty, f)?;
        if let Some((&r, msg)) = vrs
            .iter()
            .zip(vals)
            .find_map(|(r, &x)| Some((r, refused(x)?)))
        {
            return Err(Failure::Error(format!("{} = {msg}", name::<M>(r))));
        }
    }
    comp.instance
        .set_values(vrs, vals.iter().map(|&x| convert(x)))
}

/// The name of `vr` for a conversion's message (an unknown reference is
/// refused by Instance::set, naming it, before any value is applied).
fn name<M: Model>(vr: u32) -> &'static str {
    M::description()
        .variables
        .get(vr as usize)
        .map_or("?", |v| v.name)
}

pub unsafe fn fmi3GetFloat64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let f = Function::fmi3GetFloat64;
    guarded::<M>(c, f, |comp| unsafe {
        get(comp, (vr, nvr), (values, nValues), f, |_, x| match x {
            Value::Real(r) => Some(r),
            _ => None,
        })
    })
}

pub unsafe fn fmi3GetInt32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    let f = Function::fmi3GetInt32;
    guarded::<M>(c, f, |comp| unsafe {
        get(comp, (vr, nvr), (values, nValues), f, |info, x| match x {
            Value::Integer(i) if info.ty == VarType::Integer => Some(i),
            _ => None,
        })
    })
}

/// Enumerations (FMI 3.0 reads them as Int64).
pub unsafe fn fmi3GetInt64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    let f = Function::fmi3GetInt64;
    guarded::<M>(c, f, |comp| unsafe {
        get(comp, (vr, nvr), (values, nValues), f, |_, x| match x {
            Value::Integer(i) => Some(i64::from(i)),
            _ => None,
        })
    })
}

pub unsafe fn fmi3GetBoolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    let f = Function::fmi3GetBoolean;
    guarded::<M>(c, f, |comp| unsafe {
        get(comp, (vr, nvr), (values, nValues), f, |_, x| match x {
            Value::Boolean(b) => Some(b),
            _ => None,
        })
    })
}

pub unsafe fn fmi3SetFloat64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let f = Function::fmi3SetFloat64;
    guarded::<M>(c, f, |comp| unsafe {
        set(
            comp,
            (vr, nvr),
            (values, nValues),
            (VarType::Real, f),
            (Value::Real, |_| None),
        )
    })
}

pub unsafe fn fmi3SetInt32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    let f = Function::fmi3SetInt32;
    guarded::<M>(c, f, |comp| unsafe {
        set(
            comp,
            (vr, nvr),
            (values, nValues),
            (VarType::Integer, f),
            (Value::Integer, |_| None),
        )
    })
}

/// Enumerations: the value must be one of the type's items, which the
/// variable's min/max (the items' range) and the model's checks decide.
pub unsafe fn fmi3SetInt64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    let f = Function::fmi3SetInt64;
    guarded::<M>(c, f, |comp| unsafe {
        set(
            comp,
            (vr, nvr),
            (values, nValues),
            (VarType::Enumeration, f),
            (
                |x| Value::Integer(x as i32),
                |x| {
                    i32::try_from(x)
                        .is_err()
                        .then(|| format!("{x} is not one of its enumeration's items"))
                },
            ),
        )
    })
}

/// Read as bytes: a C bool other than 0 or 1 would be undefined behaviour
/// as a Rust bool; any non-zero byte is true.
pub unsafe fn fmi3SetBoolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    let f = Function::fmi3SetBoolean;
    guarded::<M>(c, f, |comp| unsafe {
        set(
            comp,
            (vr, nvr),
            (values as *const u8, nValues),
            (VarType::Boolean, f),
            (|b| Value::Boolean(b != 0), |_| None),
        )
    })
}

macro_rules! refused_types {
    ($($get:ident, $set:ident: $t:ty;)*) => {$(
        pub unsafe fn $get<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *mut $t,
            _nValues: usize,
        ) -> fmi3Status {
            guarded::<M>(c, Function::$get, |_| unsafe { refuse::<M>(vr, nvr, Function::$get) })
        }

        pub unsafe fn $set<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *const $t,
            _nValues: usize,
        ) -> fmi3Status {
            guarded::<M>(c, Function::$set, |_| unsafe { refuse::<M>(vr, nvr, Function::$set) })
        }
    )*};
}

refused_types! {
    fmi3GetFloat32, fmi3SetFloat32: fmi3Float32;
    fmi3GetInt8, fmi3SetInt8: fmi3Int8;
    fmi3GetUInt8, fmi3SetUInt8: fmi3UInt8;
    fmi3GetInt16, fmi3SetInt16: fmi3Int16;
    fmi3GetUInt16, fmi3SetUInt16: fmi3UInt16;
    fmi3GetUInt32, fmi3SetUInt32: fmi3UInt32;
    fmi3GetUInt64, fmi3SetUInt64: fmi3UInt64;
    fmi3GetString, fmi3SetString: fmi3String;
}

/// OK for no value references; else the first one refused, named.
///
/// # Safety
/// `vr` is NULL or holds `nvr` references.
unsafe fn refuse<M: Model>(vr: *const fmi3ValueReference, nvr: usize, f: Function) -> CallResult {
    let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
    match vrs.first() {
        None => Ok(()),
        Some(&r) => {
            let v = M::Var::from_vr(r).ok_or_else(|| {
                Failure::Error(unknown_reference(r, M::description().variables.len()))
            })?;
            Err(wrong_type(v.info(), f.name()))
        }
    }
}

pub unsafe fn fmi3GetBinary<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetBinary, |_| unsafe {
        refuse::<M>(vr, nvr, Function::fmi3GetBinary)
    })
}

pub unsafe fn fmi3SetBinary<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3SetBinary, |_| unsafe {
        refuse::<M>(vr, nvr, Function::fmi3SetBinary)
    })
}

pub unsafe fn fmi3GetClock<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetClock, |_| unsafe {
        refuse::<M>(vr, nvr, Function::fmi3GetClock)
    })
}

pub unsafe fn fmi3SetClock<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3SetClock, |_| unsafe {
        refuse::<M>(vr, nvr, Function::fmi3SetClock)
    })
}
