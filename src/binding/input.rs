//! Reading JS arguments and writing numeric results, through `src/binding/js/boundary.js`: the only
//! code that touches caller-supplied JS values. Its functions never throw (each body catches
//! everything and answers with a status, leaving the words of a failure for `problem`), so
//! nothing a caller's value does can unwind through wasm frames. The imports are declared `catch`
//! as well, for anything that escapes, except the three on every call's hot path (`readExactly`,
//! `writeResult`, and `quickIkOptions` for ikine's options): catch's wrapper costs about 60 ns per
//! call there (measured on fkine).
//!
//! Conventions: matrices column-major (3x3 -> 9 numbers, 4x4 -> 16), or n nested rows of n;
//! every number finite; results are `Float64Array`s.

use crate::error::{Error, Result};
use nalgebra::{Matrix3, Matrix4, Vector3};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

#[wasm_bindgen(module = "/src/binding/js/boundary.js")]
extern "C" {
    #[wasm_bindgen(catch, js_name = setMemory)]
    fn set_memory(memory: &JsValue) -> std::result::Result<(), JsValue>;
    #[wasm_bindgen(catch, js_name = takeProblem)]
    fn take_problem() -> std::result::Result<String, JsValue>;
    #[wasm_bindgen(js_name = readExactly)]
    fn read_exactly(src: &JsValue, ptr: *mut f64, len: usize) -> f64;
    #[wasm_bindgen(catch, js_name = lengthOf)]
    fn length_of(src: &JsValue) -> std::result::Result<f64, JsValue>;
    #[wasm_bindgen(catch, js_name = readRange)]
    fn read_range(
        src: &JsValue,
        from: usize,
        len: usize,
        ptr: *mut f64,
    ) -> std::result::Result<f64, JsValue>;
    #[wasm_bindgen(catch, js_name = readMatrix)]
    fn read_matrix(src: &JsValue, n: usize, ptr: *mut f64) -> std::result::Result<f64, JsValue>;
    #[wasm_bindgen(catch, js_name = numberOf)]
    fn number_of(v: &JsValue) -> std::result::Result<f64, JsValue>;
    #[wasm_bindgen(js_name = stringLength)]
    fn string_length(v: &JsValue) -> f64;
    #[wasm_bindgen(js_name = kindOf)]
    fn kind_of(v: &JsValue) -> u32;
    #[wasm_bindgen(js_name = writeResult)]
    fn write_result(out: &JsValue, ptr: *const f64, len: usize) -> JsValue;
    #[wasm_bindgen(catch, js_name = copyOut)]
    fn copy_out(ptr: *const f64, len: usize) -> std::result::Result<JsValue, JsValue>;
    #[wasm_bindgen(catch, js_name = targetLength)]
    fn target_length_raw(out: &JsValue) -> std::result::Result<f64, JsValue>;
    #[wasm_bindgen(catch, js_name = copyInto)]
    fn copy_into(
        out: &JsValue,
        from: usize,
        ptr: *const f64,
        len: usize,
    ) -> std::result::Result<JsValue, JsValue>;
    #[wasm_bindgen(catch, js_name = prefixOf)]
    fn prefix_of(out: &JsValue, len: usize) -> std::result::Result<JsValue, JsValue>;
    #[wasm_bindgen(catch, js_name = itemsOf)]
    fn items_of(src: &JsValue, max_items: usize) -> std::result::Result<JsValue, JsValue>;
    #[wasm_bindgen(js_name = quickIkOptions)]
    fn quick_ik_options(options: &JsValue, ptr: *mut f64, n: usize) -> u32;
    #[wasm_bindgen(catch, js_name = plainCopy)]
    fn plain_copy(
        v: &JsValue,
        max_items: usize,
        max_values: usize,
        max_depth: usize,
    ) -> std::result::Result<JsValue, JsValue>;
}

/// The largest array the library reads from JS (numbers or description items).
pub const MAX_ARRAY_NUMBERS: usize = 10_000_000;
/// The largest array inside a description or options object.
pub const MAX_OBJECT_ITEMS: usize = 100_000;
/// The most values (numbers, strings, objects) in a description or options object.
pub const MAX_OBJECT_VALUES: usize = 2_000_000;
/// The deepest nesting of a description or options object.
pub const MAX_OBJECT_DEPTH: usize = 32;

/// Hands the boundary the wasm memory once (the Memory object stays the same when memory grows;
/// only its buffer changes, which the boundary checks).
pub(crate) fn memory_ready() {
    use std::sync::atomic::{AtomicBool, Ordering};
    static READY: AtomicBool = AtomicBool::new(false);
    if !READY.load(Ordering::Relaxed) {
        let _ = set_memory(&wasm_bindgen::memory());
        READY.store(true, Ordering::Relaxed);
    }
}

/// The boundary's words for its last failure, as an error naming `arg`.
fn problem(arg: &str) -> Error {
    let words = take_problem().unwrap_or_default();
    Error::new(
        arg,
        if words.is_empty() {
            "could not be read".to_string()
        } else {
            words
        },
    )
}

/// A status from the boundary: `Ok` for a non-negative count, else the error naming `arg`.
fn status(arg: &str, r: std::result::Result<f64, JsValue>) -> Result<usize> {
    match r {
        Ok(n) if n >= 0.0 => Ok(n as usize),
        Ok(_) => Err(problem(arg)),
        Err(_) => Err(Error::new(arg, "could not be read (reading it threw)")),
    }
}

/// Reads exactly `dst.len()` finite numbers from an array-like into `dst`.
pub fn read_into(arg: &str, v: &JsValue, dst: &mut [f64]) -> Result<()> {
    memory_ready();
    status(arg, Ok(read_exactly(v, dst.as_mut_ptr(), dst.len()))).map(|_| ())
}

/// Asks the boundary's quick reader of `ikine`'s common options (`quickIkOptions` in
/// boundary.js): into `buf` (`n + 8` numbers) it writes q0 (n numbers), mask (6), maxRestarts and
/// timeBudgetMs, and answers 1 plus bits 2, 4, 8, 16 for the fields present, or 0 when the object
/// is anything else (then read it with [`object`], which names the problem).
pub fn quick_ik(options: &JsValue, n: usize, buf: &mut [f64]) -> u32 {
    if is_absent(options) {
        return 0;
    }
    memory_ready();
    quick_ik_options(options, buf.as_mut_ptr(), n)
}

/// The length of an array-like of numbers (at most [`MAX_ARRAY_NUMBERS`]).
pub fn length(arg: &str, v: &JsValue) -> Result<usize> {
    let n = status(arg, length_of(v))?;
    if n > MAX_ARRAY_NUMBERS {
        return Err(Error::new(
            arg,
            format!("has {n} numbers; at most {MAX_ARRAY_NUMBERS}"),
        ));
    }
    Ok(n)
}

/// Reads `dst.len()` numbers starting at index `from` of an array-like already measured by
/// [`length`] (the batch path reads in chunks).
pub fn read_chunk(arg: &str, v: &JsValue, from: usize, dst: &mut [f64]) -> Result<()> {
    memory_ready();
    status(arg, read_range(v, from, dst.len(), dst.as_mut_ptr())).map(|_| ())
}

/// Any array-like of finite numbers (Array or typed array) as a `Vec<f64>`.
pub fn numbers(arg: &str, v: &JsValue) -> Result<Vec<f64>> {
    let n = length(arg, v)?;
    let mut out = vec![0.0; n];
    read_chunk(arg, v, 0, &mut out)?;
    Ok(out)
}

/// Exactly `n` finite numbers.
pub fn numbers_n(arg: &str, v: &JsValue, n: usize) -> Result<Vec<f64>> {
    let mut out = vec![0.0; n];
    read_into(arg, v, &mut out)?;
    Ok(out)
}

/// `undefined` or `null` (an optional argument left out).
pub fn is_absent(v: &JsValue) -> bool {
    v.is_undefined() || v.is_null()
}

/// A 3-vector.
pub fn vector3(arg: &str, v: &JsValue) -> Result<Vector3<f64>> {
    let mut x = [0.0; 3];
    read_into(arg, v, &mut x)?;
    Ok(Vector3::from(x))
}

/// A 3x3 matrix (unchecked: any 3x3), 9 numbers column-major or 3 nested rows.
pub fn matrix3(arg: &str, v: &JsValue) -> Result<Matrix3<f64>> {
    memory_ready();
    let mut m = [0.0; 9];
    status(arg, read_matrix(v, 3, m.as_mut_ptr()))?;
    Ok(Matrix3::from_column_slice(&m))
}

/// A 4x4 matrix (unchecked: any 4x4), 16 numbers column-major or 4 nested rows.
pub fn matrix4(arg: &str, v: &JsValue) -> Result<Matrix4<f64>> {
    memory_ready();
    let mut m = [0.0; 16];
    status(arg, read_matrix(v, 4, m.as_mut_ptr()))?;
    Ok(Matrix4::from_column_slice(&m))
}

/// A rotation matrix, checked against SO(3) within the documented tolerance.
pub fn rotation(arg: &str, v: &JsValue) -> Result<nalgebra::Rotation3<f64>> {
    crate::orientation::check_rotation(arg, &matrix3(arg, v)?)
}

/// A rigid transform, checked.
pub fn rigid(arg: &str, v: &JsValue) -> Result<Matrix4<f64>> {
    crate::transform::check_rigid(arg, &matrix4(arg, v)?)
}

/// A finite number (anything else, a BigInt, a string or an object, is refused, never coerced).
pub fn number(arg: &str, v: &JsValue) -> Result<f64> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        _ => match number_of(v) {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(problem(arg)),
        },
    }
}

/// An optional finite number: `undefined` / `null` give `None`.
pub fn optional_number(arg: &str, v: &JsValue) -> Result<Option<f64>> {
    if is_absent(v) {
        Ok(None)
    } else {
        number(arg, v).map(Some)
    }
}

/// A whole number in `0..=limit`.
pub fn count(arg: &str, v: &JsValue, limit: usize) -> Result<usize> {
    whole(arg, number(arg, v)?, limit)
}

/// A whole number in `0..=limit`, already read as a number.
pub fn whole(arg: &str, x: f64, limit: usize) -> Result<usize> {
    if x < 0.0 || x.fract() != 0.0 || x > limit as f64 {
        return Err(Error::new(
            arg,
            format!("must be a whole number from 0 to {limit}, got {x}"),
        ));
    }
    Ok(x as usize)
}

fn describe(v: &JsValue) -> &'static str {
    if v.is_undefined() {
        "undefined"
    } else if v.is_null() {
        "null"
    } else if v.as_f64().is_some() {
        "a number"
    } else if v.is_string() {
        "a string"
    } else if js_sys::Array::is_array(v) {
        "an array"
    } else if v.as_bool().is_some() {
        "a boolean"
    } else if v.is_symbol() {
        "a Symbol"
    } else if v.is_bigint() {
        "a BigInt"
    } else if v.is_function() {
        "a function"
    } else {
        "an object"
    }
}

/// A string argument (anything else is an error naming `arg`).
pub fn string(arg: &str, v: &JsValue) -> Result<String> {
    v.as_string()
        .ok_or_else(|| Error::new(arg, format!("must be a string, got {}", describe(v))))
}

/// What kind of value an argument is, as far as choosing how to read it goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `undefined` or `null`.
    Absent,
    /// An Array or a typed array / DataView: read as numbers.
    List,
    /// Any other object: read as an options object.
    Object,
    /// Anything else (a number, a string, ...), or a value that threw when asked.
    Other,
}

/// The [`Kind`] of `v`, asked of the boundary (which catches whatever a Proxy does).
pub fn kind(v: &JsValue) -> Kind {
    match kind_of(v) {
        0 => Kind::Absent,
        1 => Kind::List,
        2 => Kind::Object,
        _ => Kind::Other,
    }
}

/// A string of at most `max` characters, its length checked before it is copied into wasm.
pub fn text(arg: &str, v: &JsValue, max: usize) -> Result<String> {
    let n = string_length(v);
    if n < 0.0 {
        return Err(Error::new(
            arg,
            format!("must be a string, got {}", describe(v)),
        ));
    }
    if n > max as f64 {
        return Err(Error::new(
            arg,
            format!("is {n} characters long; at most {max}"),
        ));
    }
    string(arg, v)
}

/// An optional string argument: `undefined` / `null` give `None`.
pub fn optional_string(arg: &str, v: &JsValue) -> Result<Option<String>> {
    if is_absent(v) {
        Ok(None)
    } else {
        string(arg, v).map(Some)
    }
}

/// An optional argument that names something or lists numbers (`rows`: `"planar"` or `[0, 1, 5]`).
pub enum NameOrNumbers {
    Name(String),
    Numbers(Vec<f64>),
}

/// `undefined` / `null` give `None`, a string its text, anything else is read as numbers.
pub fn optional_name_or_numbers(arg: &str, v: &JsValue) -> Result<Option<NameOrNumbers>> {
    if is_absent(v) {
        return Ok(None);
    }
    Ok(Some(match v.as_string() {
        Some(s) => NameOrNumbers::Name(s),
        None => NameOrNumbers::Numbers(numbers(arg, v)?),
    }))
}

/// A plain JS object (a description, options, parameters) copied by the boundary into plain
/// data of our own (typed arrays as arrays), which serde then reads without running caller code.
/// `None` for `undefined`. Cycles, BigInts, throwing getters, arrays over [`MAX_OBJECT_ITEMS`],
/// more than [`MAX_OBJECT_VALUES`] values and nesting deeper than [`MAX_OBJECT_DEPTH`] are refused
/// naming `arg`.
pub fn plain(arg: &str, v: &JsValue) -> Result<Option<JsValue>> {
    if v.is_undefined() {
        return Ok(None);
    }
    match plain_copy(v, MAX_OBJECT_ITEMS, MAX_OBJECT_VALUES, MAX_OBJECT_DEPTH) {
        Ok(copy) if copy.is_undefined() => Err(problem(arg)),
        Ok(copy) => Ok(Some(copy)),
        Err(_) => Err(Error::new(arg, "could not be read (reading it threw)")),
    }
}

/// [`plain`] as a JSON-like [`Value`](crate::value::Value) (for the readers of descriptions). NaN
/// and infinities arrive as the strings "NaN", "Infinity" and "-Infinity", which the number readers
/// refuse by name.
pub fn json_value(arg: &str, v: &JsValue) -> Result<crate::value::Value> {
    let copy = plain(arg, v)?.ok_or_else(|| Error::new(arg, "missing: pass an object"))?;
    serde_wasm_bindgen::from_value(copy)
        .map_err(|e| Error::new(arg, format!("is not plain JSON-like data: {e}")))
}

/// Reads a JS object as the serde struct `T` (`undefined` or `null`: `T::default()`): unknown
/// fields refused, errors naming `arg.field` (e.g. `options.tolerance`). `T`'s fields must all be
/// optional (options objects).
pub fn object<T: for<'de> serde::Deserialize<'de> + Default>(arg: &str, v: &JsValue) -> Result<T> {
    if is_absent(v) {
        return Ok(T::default());
    }
    let copy = plain(arg, v)?.unwrap_or(JsValue::UNDEFINED);
    from_copy(arg, &copy)
}

/// [`object`] on a copy [`plain`] already made.
pub fn from_copy<T: for<'de> serde::Deserialize<'de> + Default>(
    arg: &str,
    copy: &JsValue,
) -> Result<T> {
    if !copy.is_object() || js_sys::Array::is_array(copy) {
        return Err(Error::new(
            arg,
            format!("must be an object, got {}", describe(copy)),
        ));
    }
    // the copy is ours: listing and reading it runs no caller code
    let obj: &js_sys::Object = copy.unchecked_ref();
    let fields = field_names::<T>();
    let keys: Vec<String> = js_sys::Object::keys(obj)
        .iter()
        .filter_map(|k| k.as_string())
        .collect();
    if let Some(k) = keys.iter().find(|k| !fields.contains(&k.as_str())) {
        return Err(Error::new(
            format!("{arg}.{k}"),
            format!("unknown field (want {})", crate::error::join(fields, ", ")),
        ));
    }
    serde_wasm_bindgen::from_value(copy.clone()).map_err(|e| {
        // serde-wasm-bindgen does not say which field was wrong: find it by reading parts
        let words = e.to_string();
        let only = |keep: &dyn Fn(&String) -> bool| {
            let o = js_sys::Object::new();
            for key in keys.iter().filter(|k| keep(k)) {
                let key = JsValue::from_str(key);
                let _ = js_sys::Reflect::set(
                    &o,
                    &key,
                    &js_sys::Reflect::get(obj, &key).unwrap_or(JsValue::UNDEFINED),
                );
            }
            serde_wasm_bindgen::from_value::<T>(o.into()).map_err(|e| e.to_string())
        };
        // a field that gives the same error on its own (options, whose fields are all optional)
        let value_of = |k: &str| js_sys::Reflect::get(obj, &JsValue::from_str(k)).ok();
        if let Some(k) = keys
            .iter()
            .find(|k| only(&|o| o == *k).err().as_deref() == Some(words.as_str()))
        {
            return Error::new(format!("{arg}.{k}"), field_words(&words, value_of(k)));
        }
        // else the field whose removal changes the error (a required one's gives "missing field")
        if let Some(k) = keys
            .iter()
            .find(|k| only(&|o| o != *k).err().as_deref() != Some(words.as_str()))
        {
            return Error::new(format!("{arg}.{k}"), field_words(&words, value_of(k)));
        }
        Error::new(arg, field_words(&words, None))
    })
}

/// An array of objects, each read as [`from_copy`] (errors name `arg[i].field`), from a copy
/// [`plain`] already made.
pub fn list_from_copy<T: for<'de> serde::Deserialize<'de> + Default>(
    arg: &str,
    copy: &JsValue,
) -> Result<Vec<T>> {
    if !js_sys::Array::is_array(copy) {
        return Err(Error::new(
            arg,
            format!("must be an array, got {}", describe(copy)),
        ));
    }
    let items: &js_sys::Array = copy.unchecked_ref();
    items
        .iter()
        .enumerate()
        .map(|(i, item)| from_copy(&format!("{arg}[{i}]"), &item))
        .collect()
}

/// serde's words for a bad field, with the non-finite numbers (which the boundary spells as
/// strings) said plainly.
/// serde's words for a field's error, with a wrong type said in ours from the field's `value` (in
/// the boundary's plain copy, so reading it runs no caller code): "is NaN (must be a finite
/// number)", "is the string \"x\", expected f64", "element 2 is a boolean, expected f64". (serde
/// quotes a string with `Debug`, which the lean build compiles without.)
fn field_words(words: &str, value: Option<JsValue>) -> String {
    let words = words.strip_prefix("Error: ").unwrap_or(words);
    // serde-wasm-bindgen reading a sequence from a string or a number fails in JS's Reflect.get:
    // the field wanted an array
    let rest = if words.ends_with("Reflect.get called on non-object") {
        ", expected an array"
    } else if let Some(rest) = words.strip_prefix("invalid type: ") {
        rest
    } else {
        return words.to_string();
    };
    let expected = match rest.find(", expected ") {
        Some(i) => match &rest[i + 2..] {
            "expected f64" => "expected a number",
            "expected u64" => "expected a whole number from 0 up",
            other => other,
        },
        None => "",
    };
    let said = |v: &JsValue| match v.as_string() {
        Some(s) if matches!(s.as_str(), "NaN" | "Infinity" | "-Infinity") => {
            format!("is {s} (must be a finite number)")
        }
        Some(s) => {
            let mut shown: String = s.chars().take(40).collect();
            if shown.len() < s.len() {
                shown.push('…');
            }
            format!("is the string \"{shown}\", {expected}")
        }
        None => format!("is {}, {expected}", describe(v)),
    };
    match value {
        Some(v) if js_sys::Array::is_array(&v) => {
            let items: &js_sys::Array = v.unchecked_ref();
            match items.iter().position(|x| x.as_f64().is_none()) {
                Some(i) => format!("element {i} {}", said(&items.get(i as u32))),
                None => words.to_string(),
            }
        }
        Some(v) if !v.is_object() => said(&v),
        _ => words.to_string(),
    }
}

/// The field names of a serde struct, as its derived `Deserialize` hands them to the
/// deserializer (so the list of allowed options is written once, in the struct).
fn field_names<T: for<'de> serde::Deserialize<'de>>() -> &'static [&'static str] {
    struct Names(&'static [&'static str]);
    impl<'de> serde::Deserializer<'de> for &mut Names {
        type Error = serde::de::value::Error;
        fn deserialize_any<V: serde::de::Visitor<'de>>(
            self,
            _: V,
        ) -> std::result::Result<V::Value, Self::Error> {
            Err(serde::de::Error::custom("not a struct"))
        }
        fn deserialize_struct<V: serde::de::Visitor<'de>>(
            self,
            _: &'static str,
            fields: &'static [&'static str],
            _: V,
        ) -> std::result::Result<V::Value, Self::Error> {
            self.0 = fields;
            Err(serde::de::Error::custom("names only"))
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf option unit
            unit_struct newtype_struct seq tuple tuple_struct map enum identifier ignored_any
        }
    }
    let mut names = Names(&[]);
    let _ = T::deserialize(&mut names);
    names.0
}

/// The items of a JS array (of matrices, say), copied into an array of our own whose reads run
/// no caller code.
pub fn items(arg: &str, v: &JsValue) -> Result<Vec<JsValue>> {
    match items_of(v, MAX_OBJECT_ITEMS) {
        Ok(a) if js_sys::Array::is_array(&a) => Ok(js_sys::Array::from(&a).to_vec()),
        Ok(_) => Err(problem(arg)),
        Err(_) => Err(Error::new(arg, "could not be read (reading it threw)")),
    }
}

/// The length of a caller's result target `out` (a `Float64Array`), checked before any work.
pub fn target_length(v: &JsValue) -> Result<usize> {
    status("out", target_length_raw(v))
}

/// A numeric result: a fresh `Float64Array` of `values` (owning its buffer), or, when the caller
/// passed a target `out`, that target filled and returned. `out` must be a `Float64Array` of
/// exactly `values.len()` numbers.
pub fn result(values: &[f64], out: &JsValue) -> Result<js_sys::Float64Array> {
    memory_ready();
    let r = write_result(out, values.as_ptr(), values.len());
    if r.is_undefined() {
        Err(problem("out"))
    } else {
        Ok(r.unchecked_into())
    }
}

/// Writes `values` into the checked target `out` from index `from` (the batch paths).
pub fn write_at(out: &JsValue, from: usize, values: &[f64]) -> Result<()> {
    memory_ready();
    copy_into(out, from, values.as_ptr(), values.len())
        .map(|_| ())
        .map_err(|_| Error::new("out", "could not be written"))
}

/// The first `len` numbers of the checked target `out`, as a view of it.
pub fn prefix(out: &JsValue, len: usize) -> Result<js_sys::Float64Array> {
    match prefix_of(out, len) {
        Ok(v) if !v.is_undefined() => Ok(v.unchecked_into()),
        _ => Err(problem("out")),
    }
}

/// A fresh `Float64Array` of `values` (owning its buffer): a numeric result without a target.
pub fn float64_array(values: &[f64]) -> js_sys::Float64Array {
    memory_ready();
    copy_out(values.as_ptr(), values.len())
        .unwrap_or(JsValue::UNDEFINED)
        .unchecked_into()
}

pub use crate::scratch::Scratch;
