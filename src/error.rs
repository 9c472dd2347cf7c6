//! The crate's one error type.
//!
//! Every fallible operation returns [`Error`], whose message names the argument and says what is
//! wrong with it, e.g. `R: not a rotation matrix (R R^T differs from I by 3.2e-2, tolerance 1e-6)`.
//! The JS binding turns it into a JS `Error` with exactly that message; nothing in the crate panics
//! on bad input (a panic in wasm is a trap that can leave the instance unusable).

use std::fmt;

/// A bad argument: which one (`arg`, e.g. `"angles"`, `"links[2].qlim"`) and what is wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct Error {
    /// The argument or field path the caller got wrong.
    pub arg: String,
    /// What is wrong with it, in words a student can act on.
    pub message: String,
}

impl Error {
    /// An error about argument `arg`.
    pub fn new(arg: impl Into<String>, message: impl Into<String>) -> Self {
        Error {
            arg: arg.into(),
            message: message.into(),
        }
    }

    /// The same error, with its argument path nested under `parent` (`links[2]` + `qlim` ->
    /// `links[2].qlim`).
    pub fn within(mut self, parent: &str) -> Self {
        self.arg = if self.arg.is_empty() {
            parent.to_string()
        } else if self.arg.starts_with('[') {
            format!("{parent}{}", self.arg)
        } else {
            format!("{parent}.{}", self.arg)
        };
        self
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.arg, self.message)
    }
}

impl std::error::Error for Error {}

/// `items` joined by `sep` (one small loop instead of another copy of std's generic `join`, about
/// 1 KB of wasm each).
pub(crate) fn join(items: &[&str], sep: &str) -> String {
    let mut out = String::new();
    for (i, item) in items.iter().enumerate() {
        if i > 0 {
            out.push_str(sep);
        }
        out.push_str(item);
    }
    out
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that every number in `values` is finite; the error names `arg` and the first bad index.
pub fn check_finite(arg: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(Error::new(
            arg,
            format!("element {i} is {} (every number must be finite)", values[i]),
        )),
    }
}

/// Checks that `values` has exactly `want` numbers, all finite.
pub fn check_len(arg: &str, values: &[f64], want: usize) -> Result<()> {
    if values.len() != want {
        return Err(Error::new(
            arg,
            format!("expected {want} numbers, got {}", values.len()),
        ));
    }
    check_finite(arg, values)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn message_names_argument_and_nested_path() {
        let e = Error::new("qlim", "lower limit 2 is above upper limit 1").within("links[2]");
        assert_eq!(
            e.to_string(),
            "links[2].qlim: lower limit 2 is above upper limit 1"
        );
    }

    #[test]
    fn finiteness_and_length_are_checked() {
        assert!(check_len("q", &[1.0, 2.0], 2).is_ok());
        assert!(check_len("q", &[1.0], 2)
            .unwrap_err()
            .message
            .contains("expected 2"));
        assert!(check_finite("q", &[1.0, f64::NAN])
            .unwrap_err()
            .message
            .contains("element 1"));
    }
}
