//! The crate's own JSON-like value, for robot descriptions (and the extras' tendon routings): what
//! the binding's plain copy of a JS object deserialises into (through serde-wasm-bindgen), and what
//! `robot.description()` serialises back.
//!
//! It replaces `serde_json::Value` in the wasm, where serde_json (its `Value`, a `BTreeMap`, its
//! error words and number formatting) cost about 15 KB. It behaves as serde_json's `Value` without
//! the "preserve_order" feature did here: an object's keys are kept sorted, a repeated key keeps
//! its last value, a non-finite number is `null`, and [`number_text`] writes a number as
//! serde_json's `Display` did (safe integers as integers, other numbers shortest, with an exponent
//! outside 1e-5..1e16), so error messages read as before.

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::ser::{Serialize, SerializeMap, SerializeSeq, Serializer};
use std::fmt;

/// A JSON-like value.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Value {
    /// `null` (also what a non-finite number becomes).
    #[default]
    Null,
    /// `true` or `false`.
    Bool(bool),
    /// A finite number.
    Number(f64),
    /// A string.
    String(String),
    /// An array.
    Array(Vec<Value>),
    /// An object.
    Object(Map),
}

/// An object's entries, sorted by key, each key once.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Map(Vec<(String, Value)>);

impl Map {
    /// The object of `entries`: sorted by key; of a repeated key the last value is kept.
    pub fn from_entries(entries: Vec<(String, Value)>) -> Map {
        // stable: repeated keys stay in their order, and dedup_by keeps the last one's value
        let mut entries = sorted_by_key(entries);
        entries.dedup_by(|later, kept| {
            let same = later.0 == kept.0;
            if same {
                std::mem::swap(&mut later.1, &mut kept.1);
            }
            same
        });
        Map(entries)
    }

    /// The value of `key`.
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.0
            .binary_search_by(|(k, _)| k.as_str().cmp(key))
            .ok()
            .map(|i| &self.0[i].1)
    }

    /// The keys, sorted.
    pub fn keys(&self) -> impl Iterator<Item = &String> {
        self.0.iter().map(|(k, _)| k)
    }

    /// The entries, sorted by key.
    pub fn iter(&self) -> impl Iterator<Item = (&String, &Value)> {
        self.0.iter().map(|(k, v)| (k, v))
    }

    /// Number of entries.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// True if there are no entries.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// `entries` sorted by key, stably (equal keys keep their order): a plain bottom-up merge sort
/// of their indices, a few hundred bytes of wasm where std's `sort_by` adds about 4 KB.
fn sorted_by_key(entries: Vec<(String, Value)>) -> Vec<(String, Value)> {
    let n = entries.len();
    let mut order: Vec<usize> = (0..n).collect();
    let mut merged = vec![0; n];
    let mut width = 1;
    while width < n {
        let mut start = 0;
        while start < n {
            let mid = (start + width).min(n);
            let end = (start + 2 * width).min(n);
            let (mut a, mut b) = (start, mid);
            for slot in &mut merged[start..end] {
                // the left run first on equal keys: stable
                if a < mid && (b >= end || entries[order[a]].0 <= entries[order[b]].0) {
                    *slot = order[a];
                    a += 1;
                } else {
                    *slot = order[b];
                    b += 1;
                }
            }
            start = end;
        }
        std::mem::swap(&mut order, &mut merged);
        width *= 2;
    }
    let mut slots: Vec<Option<(String, Value)>> = entries.into_iter().map(Some).collect();
    order.iter().filter_map(|&i| slots[i].take()).collect()
}

impl Value {
    /// A number; `null` if it is not finite (as `serde_json::json!` does).
    pub fn number(x: f64) -> Value {
        if x.is_finite() {
            Value::Number(x)
        } else {
            Value::Null
        }
    }

    /// An array of numbers.
    pub fn numbers(xs: &[f64]) -> Value {
        Value::Array(xs.iter().map(|&x| Value::number(x)).collect())
    }

    /// An object of `entries` (see [`Map::from_entries`]).
    pub fn object(entries: Vec<(String, Value)>) -> Value {
        Value::Object(Map::from_entries(entries))
    }

    /// The number, if this is one.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Number(x) => Some(*x),
            _ => None,
        }
    }

    /// The string, if this is one.
    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::String(s) => Some(s),
            _ => None,
        }
    }

    /// The items, if this is an array.
    pub fn as_array(&self) -> Option<&Vec<Value>> {
        match self {
            Value::Array(a) => Some(a),
            _ => None,
        }
    }

    /// The entries, if this is an object.
    pub fn as_object(&self) -> Option<&Map> {
        match self {
            Value::Object(o) => Some(o),
            _ => None,
        }
    }

    /// True for an array.
    pub fn is_array(&self) -> bool {
        matches!(self, Value::Array(_))
    }

    /// True for `null`.
    pub fn is_null(&self) -> bool {
        matches!(self, Value::Null)
    }

    /// The value of `key`, if this is an object that has it.
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.as_object().and_then(|o| o.get(key))
    }
}

/// `x` as serde_json's `Display` wrote the numbers that came from JS: a safe integer (at most
/// 2^53 - 1 in size, as JS `Number.isSafeInteger`) as an integer (`3`, and `0` for -0), any other
/// finite number with its shortest digits, as is from 1e-5 up to 1e16 (`0.25`, `1e15` as
/// `1000000000000000.0`) and with an exponent outside (`1e-7`, `1.5e+16`).
pub fn number_text(x: f64) -> String {
    if x.fract() == 0.0 && x.abs() <= 9_007_199_254_740_991.0 {
        return format!("{}", x as i64);
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    // the shortest digits (core's `{:e}`)
    let (mut digits, mut exp) = sci_digits(&format!("{:e}", x.abs()));
    // Where |x| lies exactly halfway between two shortest candidates (its exact digits are one
    // more, ending in 5), core takes the upper one and serde_json the even one, which is what
    // core's exact rounding (half to even) to that many digits gives.
    let (exact, _) = sci_digits(&format!("{:.40e}", x.abs()));
    if exact.len() == digits.len() + 1 && exact.last() == Some(&b'5') {
        (digits, exp) = sci_digits(&format!("{:.*e}", digits.len() - 1, x.abs()));
    }
    let n = digits.len() as i32;
    let mut out = String::new();
    if x < 0.0 {
        out.push('-');
    }
    let text = |d: &[u8]| String::from_utf8_lossy(d).into_owned();
    if (-5..=15).contains(&exp) {
        if exp < 0 {
            // 1234e-6 -> 0.001234
            out.push_str("0.");
            out.push_str(&"0".repeat((-exp - 1) as usize));
            out.push_str(&text(&digits));
        } else if n - 1 <= exp {
            // 1234e7 -> 12340000000.0
            out.push_str(&text(&digits));
            out.push_str(&"0".repeat((exp + 1 - n) as usize));
            out.push_str(".0");
        } else {
            // 1234e-2 -> 12.34
            let k = (exp + 1) as usize;
            out.push_str(&text(&digits[..k]));
            out.push('.');
            out.push_str(&text(&digits[k..]));
        }
    } else {
        // 1234e30 -> 1.234e+33, 1e-7 -> 1e-7
        out.push(digits[0] as char);
        if n > 1 {
            out.push('.');
            out.push_str(&text(&digits[1..]));
        }
        out.push_str(if exp < 0 { "e-" } else { "e+" });
        out.push_str(&exp.unsigned_abs().to_string());
    }
    out
}

/// The digits of `d.ddde-5` without trailing zeros, and its exponent.
fn sci_digits(s: &str) -> (Vec<u8>, i32) {
    let (mantissa, exp) = s.split_once('e').unwrap_or((s, "0"));
    let mut digits: Vec<u8> = mantissa.bytes().filter(u8::is_ascii_digit).collect();
    while digits.len() > 1 && digits.last() == Some(&b'0') {
        digits.pop();
    }
    (digits, exp.parse().unwrap_or(0))
}

impl Serialize for Value {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Value::Null => s.serialize_unit(),
            Value::Bool(b) => s.serialize_bool(*b),
            Value::Number(x) => s.serialize_f64(*x),
            Value::String(t) => s.serialize_str(t),
            Value::Array(a) => {
                let mut seq = s.serialize_seq(Some(a.len()))?;
                for v in a {
                    seq.serialize_element(v)?;
                }
                seq.end()
            }
            Value::Object(o) => {
                let mut map = s.serialize_map(Some(o.len()))?;
                for (k, v) in o.iter() {
                    map.serialize_entry(k, v)?;
                }
                map.end()
            }
        }
    }
}

struct ValueVisitor;

impl<'de> Visitor<'de> for ValueVisitor {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any valid JSON value")
    }

    fn visit_bool<E>(self, b: bool) -> Result<Value, E> {
        Ok(Value::Bool(b))
    }

    fn visit_i64<E>(self, x: i64) -> Result<Value, E> {
        Ok(Value::Number(x as f64))
    }

    fn visit_u64<E>(self, x: u64) -> Result<Value, E> {
        Ok(Value::Number(x as f64))
    }

    fn visit_f64<E>(self, x: f64) -> Result<Value, E> {
        Ok(Value::number(x))
    }

    fn visit_str<E: de::Error>(self, s: &str) -> Result<Value, E> {
        Ok(Value::String(s.to_string()))
    }

    fn visit_string<E>(self, s: String) -> Result<Value, E> {
        Ok(Value::String(s))
    }

    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_none<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        Deserialize::deserialize(d)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut items = Vec::new();
        while let Some(v) = seq.next_element()? {
            items.push(v);
        }
        Ok(Value::Array(items))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut entries = Vec::new();
        while let Some(entry) = map.next_entry::<String, Value>()? {
            entries.push(entry);
        }
        Ok(Value::object(entries))
    }
}

impl<'de> Deserialize<'de> for Value {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Value, D::Error> {
        d.deserialize_any(ValueVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// serde_json's words for a number as it arrived from JS (serde-wasm-bindgen hands safe
    /// integers over as i64, other numbers as f64).
    fn serde_json_text(x: f64) -> String {
        if x.fract() == 0.0 && x.abs() <= 9_007_199_254_740_991.0 {
            serde_json::Number::from(x as i64).to_string()
        } else {
            serde_json::Number::from_f64(x).unwrap().to_string()
        }
    }

    #[test]
    fn numbers_read_as_serde_json_wrote_them() {
        for (x, want) in [
            (3.0, "3"),
            (-0.0, "0"),
            (0.25, "0.25"),
            (-1.5, "-1.5"),
            (1e-7, "1e-7"),
            (1.5e16, "1.5e+16"),
            (9_007_199_254_740_992.0, "9007199254740992.0"),
            (1e300, "1e+300"),
            (1e-5, "0.00001"),
            (5e-324, "5e-324"),
            // exactly halfway between two 17-digit candidates: the even one
            (244_596_036_071_921.0 + 0.625, "244596036071921.62"),
        ] {
            assert_eq!(number_text(x), want, "{x}");
            assert_eq!(serde_json_text(x), want, "{x}");
        }
        // many numbers of every size against serde_json itself
        let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
        for i in 0..400_000 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let x = match i % 4 {
                0 => f64::from_bits(s),
                1 => (s % 2_000_000) as f64 / 1000.0 - 1000.0,
                2 => (s >> 11) as f64 * 2f64.powi((s % 120) as i32 - 60),
                _ => ((s >> 40) as f64 - 8e6) * 10f64.powi((s % 40) as i32 - 20),
            };
            if x.is_finite() {
                assert_eq!(number_text(x), serde_json_text(x), "{x:e}");
            }
        }
    }

    #[test]
    fn objects_sort_as_a_btree_map_does() {
        let mut s: u64 = 7;
        for n in [0, 1, 2, 3, 5, 8, 13, 100, 1000] {
            let entries: Vec<(String, Value)> = (0..n)
                .map(|i| {
                    s = s
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    (format!("k{}", (s >> 33) % 50), Value::Number(i as f64))
                })
                .collect();
            let want: std::collections::BTreeMap<String, Value> = entries.iter().cloned().collect();
            let got = Map::from_entries(entries);
            assert_eq!(got.0, want.into_iter().collect::<Vec<_>>(), "{n}");
        }
    }

    #[test]
    fn objects_are_sorted_and_keep_a_repeated_key_last() {
        let v: Value = serde_json::from_str(r#"{"b": 1, "a": [true, null, "x"], "b": 2}"#).unwrap();
        let o = v.as_object().unwrap();
        assert_eq!(o.keys().collect::<Vec<_>>(), ["a", "b"]);
        assert_eq!(v.get("b"), Some(&Value::Number(2.0)));
        assert_eq!(
            v.get("a"),
            Some(&Value::Array(vec![
                Value::Bool(true),
                Value::Null,
                Value::String("x".into())
            ]))
        );
        assert_eq!(v.get("c"), None);
        // written back as serde_json would
        assert_eq!(
            serde_json::to_string(&v).unwrap(),
            r#"{"a":[true,null,"x"],"b":2.0}"#
        );
        assert_eq!(
            Value::numbers(&[f64::INFINITY, 1.0]),
            Value::Array(vec![Value::Null, Value::Number(1.0)])
        );
    }
}
