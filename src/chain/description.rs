//! The robot description (JSON) of CONVENTIONS.md: reading with errors that name the field, and
//! writing it back so that a description round-trips through `Robot`.
//!
//! ```json
//! { "name": "Puma 560", "convention": "standard",
//!   "links": [ { "joint": "R", "a": 0, "alpha": 1.5708, "d": 0.672, "theta": 0, "qlim": [-2.79, 2.79] } ],
//!   "base": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], "tool": "16 numbers column-major also work",
//!   "configurations": { "qz": [0] }, "source": "citation" }
//! ```

use crate::chain::link::{Convention, Joint, Link};
use crate::chain::robot::Robot;
use crate::error::{Error, Result};
#[cfg(any(test, not(target_arch = "wasm32")))]
use crate::limits::MAX_DESCRIPTION_BYTES;
#[cfg(doc)]
use crate::limits::MAX_JOINTS;
use crate::value::{number_text, Value};
use nalgebra::Matrix4;

fn number(v: &Value, arg: &str) -> Result<f64> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        Some(x) => Err(Error::new(arg, format!("is {x} (must be a finite number)"))),
        // JS hands NaN and the infinities over as these words (a number, 1e999 in the page's JSON,
        // had read "got the string \"Infinity\"")
        None => match v {
            Value::String(s) if matches!(s.as_str(), "NaN" | "Infinity" | "-Infinity") => {
                Err(Error::new(arg, format!("is {s} (must be a finite number)")))
            }
            _ => Err(Error::new(
                arg,
                format!("must be a number, got {}", kind(v)),
            )),
        },
    }
}

fn kind(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => format!("the boolean {b}"),
        Value::Number(n) => format!("the number {}", number_text(*n)),
        Value::String(s) => format!("the string \"{s}\""),
        Value::Array(a) => format!("an array of {}", a.len()),
        Value::Object(_) => "an object".into(),
    }
}

fn numbers(v: &Value, arg: &str) -> Result<Vec<f64>> {
    let a = v
        .as_array()
        .ok_or_else(|| Error::new(arg, format!("must be an array of numbers, got {}", kind(v))))?;
    a.iter()
        .enumerate()
        .map(|(i, x)| number(x, &format!("{arg}[{i}]")))
        .collect()
}

/// A 4x4 from nested rows (`[[r11, r12, r13, px], ...]`) or 16 numbers column-major.
pub fn matrix4_from_value(v: &Value, arg: &str) -> Result<Matrix4<f64>> {
    let a = v.as_array().ok_or_else(|| {
        Error::new(
            arg,
            format!(
                "must be a 4x4 matrix (nested rows or 16 numbers column-major), got {}",
                kind(v)
            ),
        )
    })?;
    if a.len() == 4 && a.iter().all(|r| r.is_array()) {
        let mut m = Matrix4::zeros();
        for (i, row) in a.iter().enumerate() {
            let r = numbers(row, &format!("{arg}[{i}]"))?;
            if r.len() != 4 {
                return Err(Error::new(
                    format!("{arg}[{i}]"),
                    format!("a row of a 4x4 matrix has 4 numbers, got {}", r.len()),
                ));
            }
            for (j, x) in r.iter().enumerate() {
                m[(i, j)] = *x;
            }
        }
        return Ok(m);
    }
    let flat = numbers(v, arg)?;
    if flat.len() != 16 {
        return Err(Error::new(
            arg,
            format!(
                "a 4x4 matrix is 4 rows or 16 numbers column-major, got {} numbers",
                flat.len()
            ),
        ));
    }
    Ok(Matrix4::from_column_slice(&flat))
}

fn rows(m: &Matrix4<f64>) -> Value {
    Value::Array(
        (0..4)
            .map(|i| Value::numbers(&[m[(i, 0)], m[(i, 1)], m[(i, 2)], m[(i, 3)]]))
            .collect(),
    )
}

fn link_from_value(v: &Value) -> Result<Link> {
    let o = v.as_object().ok_or_else(|| Error::new("", format!("a link must be an object like {{\"joint\": \"R\", \"a\": 0, \"alpha\": 0, \"d\": 0, \"theta\": 0}}, got {}", kind(v))))?;
    for key in o.keys() {
        if !["joint", "a", "alpha", "d", "theta", "qlim"].contains(&key.as_str()) {
            return Err(Error::new(
                key.as_str(),
                "unknown link field (want joint, a, alpha, d, theta, qlim)",
            ));
        }
    }
    let joint = match o.get("joint") {
        None | Some(Value::Null) => Joint::Revolute,
        Some(Value::String(s)) if s == "R" || s == "r" => Joint::Revolute,
        Some(Value::String(s)) if s == "P" || s == "p" => Joint::Prismatic,
        Some(other) => {
            return Err(Error::new(
                "joint",
                format!(
                    "unknown joint type {} (want \"R\" for revolute or \"P\" for prismatic)",
                    kind(other)
                ),
            ))
        }
    };
    let get = |k: &str| -> Result<f64> {
        match o.get(k) {
            None => Ok(0.0),
            // NaN and Infinity arrive from JS as null: refuse rather than read them as 0
            Some(Value::Null) => Err(Error::new(
                k,
                "is null or not finite (must be a finite number; leave the field out for 0)",
            )),
            Some(x) => number(x, k),
        }
    };
    let qlim = match o.get("qlim") {
        None | Some(Value::Null) => None,
        Some(x) => {
            let l = numbers(x, "qlim")?;
            if l.len() != 2 {
                return Err(Error::new(
                    "qlim",
                    format!("must be [lo, hi], got {} numbers", l.len()),
                ));
            }
            Some([l[0], l[1]])
        }
    };
    let link = Link {
        joint,
        a: get("a")?,
        alpha: get("alpha")?,
        d: get("d")?,
        theta: get("theta")?,
        qlim,
    };
    link.validate()?;
    Ok(link)
}

impl Robot {
    /// Reads a description; every error names the field (`links[2].joint`, `base[1]`, ...). At
    /// most [`MAX_JOINTS`] links, refused before any link is read.
    pub fn from_value(v: &Value) -> Result<Robot> {
        let o = v.as_object().ok_or_else(|| {
            Error::new(
                "description",
                format!(
                    "must be an object with name, convention and links, got {}",
                    kind(v)
                ),
            )
        })?;
        for key in o.keys() {
            if ![
                "name",
                "convention",
                "links",
                "base",
                "tool",
                "configurations",
                "source",
            ]
            .contains(&key.as_str())
            {
                return Err(Error::new(key.as_str(), "unknown description field (want name, convention, links, base, tool, configurations, source)"));
            }
        }
        let name = match o.get("name") {
            None | Some(Value::Null) => "robot".to_string(),
            Some(Value::String(s)) => s.clone(),
            Some(other) => {
                return Err(Error::new(
                    "name",
                    format!("must be a string, got {}", kind(other)),
                ))
            }
        };
        let convention = match o.get("convention") {
            None | Some(Value::Null) => return Err(Error::new("convention", "missing: say \"standard\" or \"modified\" (the two DH conventions give different arms)")),
            Some(Value::String(s)) if s == "standard" => Convention::Standard,
            Some(Value::String(s)) if s == "modified" => Convention::Modified,
            Some(other) => return Err(Error::new("convention", format!("must be \"standard\" or \"modified\", got {}", kind(other)))),
        };
        let links_v = o
            .get("links")
            .ok_or_else(|| Error::new("links", "missing: a robot needs an array of links"))?;
        let arr = links_v.as_array().ok_or_else(|| {
            Error::new(
                "links",
                format!("must be an array of links, got {}", kind(links_v)),
            )
        })?;
        // before any link is read
        crate::limits::check_joints(arr.len())?;
        let links = arr
            .iter()
            .enumerate()
            .map(|(i, l)| link_from_value(l).map_err(|e| e.within(&format!("links[{i}]"))))
            .collect::<Result<Vec<_>>>()?;
        let mat = |k: &str| -> Result<Matrix4<f64>> {
            match o.get(k) {
                None | Some(Value::Null) => Ok(Matrix4::identity()),
                Some(x) => matrix4_from_value(x, k),
            }
        };
        let mut robot = Robot::new(&name, convention, links, mat("base")?, mat("tool")?)?;
        if let Some(c) = o.get("configurations").filter(|c| !c.is_null()) {
            let map = c.as_object().ok_or_else(|| {
                Error::new(
                    "configurations",
                    "must be an object mapping names to joint vectors",
                )
            })?;
            for (k, q) in map.iter() {
                let q = numbers(q, &format!("configurations.{k}"))?;
                robot = robot.with_configuration(k, &q)?;
            }
        }
        robot.source = match o.get("source") {
            Some(Value::String(s)) => Some(s.clone()),
            _ => None,
        };
        Ok(robot)
    }

    /// Parses a JSON text description (see [`Robot::from_value`]) of at most
    /// [`MAX_DESCRIPTION_BYTES`] bytes, refused before parsing. Native only (serde_json is not in
    /// the wasm, whose callers hand over JS objects: `new Robot(JSON.parse(text))`).
    #[cfg(any(test, not(target_arch = "wasm32")))]
    pub fn from_json(text: &str) -> Result<Robot> {
        if text.len() > MAX_DESCRIPTION_BYTES {
            return Err(Error::new(
                "description",
                format!(
                    "is {} bytes of JSON; at most {MAX_DESCRIPTION_BYTES}",
                    text.len()
                ),
            ));
        }
        let v: Value = serde_json::from_str(text)
            .map_err(|e| Error::new("description", format!("not valid JSON: {e}")))?;
        Robot::from_value(&v)
    }

    /// The description object; `Robot::from_value(&r.to_value())` gives back the same robot.
    pub fn to_value(&self) -> Value {
        let s = |t: &str| Value::String(t.to_string());
        let links: Vec<Value> = self
            .links
            .iter()
            .map(|l| {
                let mut m = vec![
                    ("joint".into(), s(l.joint.as_str())),
                    ("a".into(), Value::number(l.a)),
                    ("alpha".into(), Value::number(l.alpha)),
                    ("d".into(), Value::number(l.d)),
                    ("theta".into(), Value::number(l.theta)),
                ];
                if let Some(q) = l.qlim {
                    m.push(("qlim".into(), Value::numbers(&q)));
                }
                Value::object(m)
            })
            .collect();
        let mut o = vec![
            ("name".into(), s(&self.name)),
            ("convention".into(), s(self.convention.as_str())),
            ("links".into(), Value::Array(links)),
            ("base".into(), rows(&self.base)),
            ("tool".into(), rows(&self.tool)),
        ];
        if !self.configurations.is_empty() {
            let c = self
                .configurations
                .iter()
                .map(|(k, q)| (k.clone(), Value::numbers(q)))
                .collect();
            o.push(("configurations".into(), Value::object(c)));
        }
        if let Some(t) = &self.source {
            o.push(("source".into(), s(t)));
        }
        Value::object(o)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn description_round_trips() {
        let text = r#"{"name":"t","convention":"modified","links":[{"joint":"R","a":0.1,"alpha":0.2,"d":0.3,"theta":0.4,"qlim":[-1,1]},{"joint":"P","a":0,"alpha":0,"d":0,"theta":0}],
            "tool":[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0.1,1], "configurations":{"qz":[0,0]}}"#;
        let r = Robot::from_json(text).unwrap();
        assert!((r.tool[(2, 3)] - 0.1).abs() < 1e-15);
        let again = Robot::from_value(&r.to_value()).unwrap();
        assert_eq!(again, r);
    }

    #[test]
    fn a_non_finite_number_from_js_is_said_as_one() {
        // (boundary.js hands NaN and the infinities to the reader as these words)
        for word in ["Infinity", "-Infinity", "NaN"] {
            let text = format!(r#"{{"convention":"standard","links":[{{"a":"{word}"}}]}}"#);
            let e = Robot::from_json(&text).unwrap_err();
            assert_eq!(e.arg, "links[0].a");
            assert_eq!(e.message, format!("is {word} (must be a finite number)"));
        }
    }

    #[test]
    fn errors_name_the_field() {
        let cases = [
            (
                r#"{"convention":"standard","links":[{"joint":"X"}]}"#,
                "links[0].joint",
            ),
            (
                r#"{"convention":"standard","links":[{"a":"long"}]}"#,
                "links[0].a",
            ),
            (
                r#"{"convention":"standard","links":[{"qlim":[1,-1]}]}"#,
                "links[0].qlim",
            ),
            (r#"{"convention":"standard","links":[]}"#, "links"),
            (r#"{"convention":"standard"}"#, "links"),
            (r#"{"convention":"craig","links":[{}]}"#, "convention"),
            (r#"{"links":[{}]}"#, "convention"),
            (
                r#"{"convention":"standard","links":[{}],"base":[[1,0,0],[0,1,0]]}"#,
                "base[0]",
            ),
            (
                r#"{"convention":"standard","links":[{}],"tool":[[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}"#,
                "tool",
            ),
            (
                r#"{"convention":"standard","links":[{"lenght":1}]}"#,
                "links[0].lenght",
            ),
            (
                r#"{"convention":"standard","links":[{}],"configurations":{"qz":[0,0]}}"#,
                "configurations.qz",
            ),
            (r#"[1,2]"#, "description"),
            (
                r#"{"convention":"standard","links":[{"d":null}]}"#,
                "links[0].d",
            ),
        ];
        for (text, arg) in cases {
            let e = Robot::from_json(text).unwrap_err();
            assert_eq!(e.arg, arg, "{text}: {e}");
        }
    }

    #[test]
    fn descriptions_beyond_the_size_limits_are_refused_before_their_links_are_read() {
        use crate::limits::{MAX_DESCRIPTION_BYTES, MAX_JOINTS};
        // the links are not even valid: the count is refused first
        let json = |v: serde_json::Value| -> Value { serde_json::from_value(v).unwrap() };
        let links: Vec<_> = (0..=MAX_JOINTS)
            .map(|_| serde_json::json!({"joint": "X"}))
            .collect();
        let e = Robot::from_value(&json(
            serde_json::json!({"convention": "standard", "links": links}),
        ))
        .unwrap_err();
        assert_eq!(e.to_string(), "links: has 1001 links; at most 1000");
        let ok: Vec<_> = (0..MAX_JOINTS)
            .map(|_| serde_json::json!({"a": 0.001}))
            .collect();
        assert_eq!(
            Robot::from_value(&json(
                serde_json::json!({"convention": "standard", "links": ok})
            ))
            .unwrap()
            .dof(),
            MAX_JOINTS
        );
        let text = format!(
            "{{\"convention\":\"standard\",\"links\":[{{}}],\"name\":\"{}\"}}",
            "x".repeat(MAX_DESCRIPTION_BYTES)
        );
        let e = Robot::from_json(&text).unwrap_err();
        assert_eq!(e.arg, "description");
        assert!(e.message.contains("at most 4194304"), "{e}");
    }
}
