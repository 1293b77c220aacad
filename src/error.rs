//! The one error type of the planning core.
//!
//! Every planner validates its input up front and reports problems as an [`Error`] whose
//! message a person understands ("final acceleration must be finite", "eta[0] must be > 0
//! (got -1)"). The core never panics on user input; the binding layer turns an `Error` into a
//! JavaScript `Error` carrying [`Error::message`].

use std::fmt;

/// What went wrong, coarsely: lets a caller tell bad input from an infeasible request.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// An input is malformed: not finite, out of its domain, inconsistent with another input.
    InvalidInput,
    /// The input is well formed but no solution satisfies the constraints.
    Infeasible,
    /// A numerical method failed to converge or lost accuracy (a bug or an extreme case).
    Numerical,
}

/// A planning error with a human-readable message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    kind: ErrorKind,
    message: String,
}

impl Error {
    /// An error of the given kind with a message.
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        Self { kind, message: message.into() }
    }
    /// Malformed input.
    pub fn invalid(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::InvalidInput, message)
    }
    /// No solution exists under the constraints.
    pub fn infeasible(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::Infeasible, message)
    }
    /// A numerical method failed.
    pub fn numerical(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::Numerical, message)
    }
    /// The kind of error.
    pub fn kind(&self) -> ErrorKind {
        self.kind
    }
    /// The message shown to a person.
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

/// Result alias used across the core.
pub type Result<T> = std::result::Result<T, Error>;

/// Input checks shared by every planner. `name` is how the value is called in the message.
pub mod check {
    use super::{Error, Result};

    /// A number as a message shows it: as written for ordinary magnitudes (`0`, `-2.5`, `1e6`
    /// prints `1000000`), in exponent form beyond them, so `1e300` is `1e300` and not 301
    /// digits (messages stay short; issue #10).
    pub fn show(value: f64) -> String {
        let a = value.abs();
        if value == 0.0 || !value.is_finite() || (1e-6..1e16).contains(&a) {
            format!("{value}")
        } else {
            format!("{value:e}")
        }
    }

    /// `value` must be a finite number.
    pub fn finite(name: &str, value: f64) -> Result<f64> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(Error::invalid(format!("{name} must be finite (got {})", show(value))))
        }
    }

    /// `value` must be finite and strictly positive.
    pub fn positive(name: &str, value: f64) -> Result<f64> {
        finite(name, value)?;
        if value > 0.0 {
            Ok(value)
        } else {
            Err(Error::invalid(format!("{name} must be > 0 (got {})", show(value))))
        }
    }

    /// `value` must be finite and not negative.
    pub fn non_negative(name: &str, value: f64) -> Result<f64> {
        finite(name, value)?;
        if value >= 0.0 {
            Ok(value)
        } else {
            Err(Error::invalid(format!("{name} must be >= 0 (got {})", show(value))))
        }
    }

    /// Runs `check` with the field name `name()` built only when the check fails, so that a
    /// call that passes formats nothing (names like `start.x` or `η3` are built per call):
    /// `check::named(|| format!("{which}.x"), |n| check::finite(n, x))`.
    pub fn named<T>(name: impl FnOnce() -> String, check: impl Fn(&str) -> Result<T>) -> Result<T> {
        check("").or_else(|_| check(&name()))
    }

    /// `value` must be finite with `|value| <= limit`. Guards against values so large that the
    /// arithmetic downstream overflows.
    pub fn bounded(name: &str, value: f64, limit: f64) -> Result<f64> {
        finite(name, value)?;
        if value.abs() <= limit {
            Ok(value)
        } else {
            Err(Error::invalid(format!(
                "{name} is too large in magnitude (got {}, the limit is {limit:e})",
                show(value)
            )))
        }
    }

    /// A count that must lie in `min..=max`.
    pub fn count(name: &str, value: usize, min: usize, max: usize) -> Result<usize> {
        if (min..=max).contains(&value) {
            Ok(value)
        } else {
            Err(Error::invalid(format!("{name} must be between {min} and {max} (got {value})")))
        }
    }
}
