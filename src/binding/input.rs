//! Reading JS arguments: array-likes of numbers, 3x3 and 4x4 matrices (column-major flat or
//! nested rows), with errors that name the argument.

use crate::error::{Error, Result};
use js_sys::{Array, Float64Array};
use nalgebra::{Matrix3, Matrix4, Vector3};
use wasm_bindgen::{JsCast, JsValue};

fn describe(v: &JsValue) -> String {
    if v.is_undefined() {
        "undefined".into()
    } else if v.is_null() {
        "null".into()
    } else if let Some(s) = v.as_string() {
        format!("the string {s:?}")
    } else if let Some(n) = v.as_f64() {
        format!("the number {n}")
    } else if v.as_bool().is_some() {
        "a boolean".into()
    } else {
        "an object that is not an array".into()
    }
}

/// Any array-like of numbers (Array, Float64Array, other typed arrays) as a `Vec<f64>`.
/// Entries that are not numbers become an error naming `arg` and the index.
pub fn numbers(arg: &str, v: &JsValue) -> Result<Vec<f64>> {
    if let Some(f) = v.dyn_ref::<Float64Array>() {
        let out = f.to_vec();
        crate::error::check_finite(arg, &out)?;
        return Ok(out);
    }
    let is_array_like = Array::is_array(v) || js_sys::ArrayBuffer::is_view(v);
    if !is_array_like {
        return Err(Error::new(arg, format!("must be an array of numbers, got {}", describe(v))));
    }
    if Array::is_array(v) {
        let a: &Array = v.unchecked_ref();
        let mut out = Vec::with_capacity(a.length() as usize);
        for (i, x) in a.iter().enumerate() {
            match x.as_f64() {
                Some(n) if n.is_finite() => out.push(n),
                Some(n) => return Err(Error::new(arg, format!("element {i} is {n} (every number must be finite)"))),
                None => return Err(Error::new(arg, format!("element {i} is {}, not a number", describe(&x)))),
            }
        }
        return Ok(out);
    }
    let out = Float64Array::new(v).to_vec();
    crate::error::check_finite(arg, &out)?;
    Ok(out)
}

/// Exactly `n` finite numbers.
pub fn numbers_n(arg: &str, v: &JsValue, n: usize) -> Result<Vec<f64>> {
    let out = numbers(arg, v)?;
    if out.len() != n {
        return Err(Error::new(arg, format!("expected {n} numbers, got {}", out.len())));
    }
    Ok(out)
}

/// A 3-vector.
pub fn vector3(arg: &str, v: &JsValue) -> Result<Vector3<f64>> {
    let x = numbers_n(arg, v, 3)?;
    Ok(Vector3::new(x[0], x[1], x[2]))
}

/// A square matrix of size `n` from `n*n` numbers column-major or `n` nested rows of `n`.
fn square(arg: &str, v: &JsValue, n: usize) -> Result<Vec<f64>> {
    if Array::is_array(v) {
        let a: &Array = v.unchecked_ref();
        if a.length() as usize == n && a.iter().all(|r| Array::is_array(&r) || js_sys::ArrayBuffer::is_view(&r)) {
            let mut cm = vec![0.0; n * n];
            for (i, row) in a.iter().enumerate() {
                let r = numbers(&format!("{arg}[{i}]"), &row)?;
                if r.len() != n {
                    return Err(Error::new(format!("{arg}[{i}]"), format!("a row of a {n}x{n} matrix has {n} numbers, got {}", r.len())));
                }
                for (j, x) in r.iter().enumerate() {
                    cm[j * n + i] = *x;
                }
            }
            return Ok(cm);
        }
    }
    let flat = numbers(arg, v).map_err(|e| Error::new(arg, format!("{} (a {n}x{n} matrix is {} numbers column-major or {n} nested rows)", e.message, n * n)))?;
    if flat.len() != n * n {
        return Err(Error::new(arg, format!("a {n}x{n} matrix is {} numbers column-major or {n} nested rows; got {} numbers", n * n, flat.len())));
    }
    Ok(flat)
}

/// A 3x3 matrix (unchecked: any 3x3).
pub fn matrix3(arg: &str, v: &JsValue) -> Result<Matrix3<f64>> {
    Ok(Matrix3::from_column_slice(&square(arg, v, 3)?))
}

/// A 4x4 matrix (unchecked: any 4x4).
pub fn matrix4(arg: &str, v: &JsValue) -> Result<Matrix4<f64>> {
    Ok(Matrix4::from_column_slice(&square(arg, v, 4)?))
}

/// A rotation matrix, checked against SO(3) within the documented tolerance.
pub fn rotation(arg: &str, v: &JsValue) -> Result<nalgebra::Rotation3<f64>> {
    crate::orientation::check_rotation(arg, &matrix3(arg, v)?)
}

/// A rigid transform, checked.
pub fn rigid(arg: &str, v: &JsValue) -> Result<Matrix4<f64>> {
    crate::transform::check_rigid(arg, &matrix4(arg, v)?)
}

/// A finite number.
pub fn number(arg: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::new(arg, format!("is {v} (must be a finite number)")))
    }
}

/// A string argument (anything else is an error naming `arg`).
pub fn string(arg: &str, v: &JsValue) -> Result<String> {
    v.as_string().ok_or_else(|| Error::new(arg, format!("must be a string, got {}", describe(v))))
}

/// An optional string argument: `undefined` / `null` give `None`.
pub fn optional_string(arg: &str, v: &JsValue) -> Result<Option<String>> {
    if v.is_undefined() || v.is_null() {
        Ok(None)
    } else {
        string(arg, v).map(Some)
    }
}
