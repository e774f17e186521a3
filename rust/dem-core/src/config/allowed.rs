//! The values a numeric entry allows, and the one check that refuses the rest.
//!
//! Every range check of a scene goes through [`DictSource::check`], so every
//! refusal reads the same: `<file>:<line>: <entry>: <value> is not allowed:
//! it must be <range><note>`.

use super::{ConfigError, DictSource};
use crate::math::Real;
use std::fmt;

/// One end of a range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Limit {
    /// No limit on this side.
    Unbounded,
    /// The value itself is allowed.
    Closed(Real),
    /// The value itself is not allowed.
    Open(Real),
}

/// The values a numeric entry allows (never NaN or infinite).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allowed {
    /// The lower end.
    pub low: Limit,
    /// The upper end.
    pub high: Limit,
}

impl Allowed {
    /// Greater than zero: a stiffness, a diameter, a time step.
    pub const POSITIVE: Self = Self::above(0.0);
    /// Zero or more: a friction coefficient.
    pub const NON_NEGATIVE: Self = Self::at_least(0.0);

    /// Greater than `low`.
    pub const fn above(low: Real) -> Self {
        Self {
            low: Limit::Open(low),
            high: Limit::Unbounded,
        }
    }

    /// At least `low`.
    pub const fn at_least(low: Real) -> Self {
        Self {
            low: Limit::Closed(low),
            high: Limit::Unbounded,
        }
    }

    /// From `low` to `high`, each end included or not.
    pub const fn between(low: Limit, high: Limit) -> Self {
        Self { low, high }
    }

    /// Whether `value` is allowed.
    pub fn contains(&self, value: Real) -> bool {
        let low = match self.low {
            Limit::Unbounded => true,
            Limit::Closed(l) => value >= l,
            Limit::Open(l) => value > l,
        };
        let high = match self.high {
            Limit::Unbounded => true,
            Limit::Closed(h) => value <= h,
            Limit::Open(h) => value < h,
        };
        value.is_finite() && low && high
    }
}

impl fmt::Display for Allowed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.low, self.high) {
            (Limit::Open(l), Limit::Unbounded) => write!(f, "> {l}"),
            (Limit::Closed(l), Limit::Unbounded) => write!(f, ">= {l}"),
            (Limit::Unbounded, Limit::Open(h)) => write!(f, "< {h}"),
            (Limit::Unbounded, Limit::Closed(h)) => write!(f, "<= {h}"),
            (Limit::Unbounded, Limit::Unbounded) => write!(f, "finite"),
            (low, high) => {
                // both ends bounded: the arms above took every other case
                let (open, l) = end(low, '(', '[');
                let (close, h) = end(high, ')', ']');
                write!(f, "in {open}{l}, {h}{close}")
            }
        }
    }
}

/// The bracket and the number of a bounded end.
fn end(limit: Limit, open: char, closed: char) -> (char, Real) {
    match limit {
        Limit::Open(v) => (open, v),
        Limit::Closed(v) => (closed, v),
        Limit::Unbounded => (closed, Real::INFINITY),
    }
}

impl DictSource {
    /// Refuse `value` of entry `path` unless `allowed` holds it; `note` ends
    /// the message (a unit ` [m]`, or why ` (at least 10 steps per contact)`).
    pub fn check(
        &self,
        path: &str,
        value: Real,
        allowed: Allowed,
        note: &str,
    ) -> Result<(), ConfigError> {
        if allowed.contains(value) {
            Ok(())
        } else {
            Err(self.bad_value(
                path,
                format!("{value} is not allowed: it must be {allowed}{note}"),
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_read_as_in_mathematics() {
        assert_eq!(Allowed::POSITIVE.to_string(), "> 0");
        assert_eq!(Allowed::NON_NEGATIVE.to_string(), ">= 0");
        let unit = Allowed::between(Limit::Open(0.0), Limit::Closed(1.0));
        assert_eq!(unit.to_string(), "in (0, 1]");
        assert_eq!(
            Allowed::between(Limit::Closed(0.0), Limit::Open(0.5)).to_string(),
            "in [0, 0.5)"
        );
        assert!(unit.contains(1.0) && !unit.contains(0.0) && !unit.contains(Real::NAN));
        assert!(!Allowed::POSITIVE.contains(Real::INFINITY));
    }

    #[test]
    fn a_refusal_names_the_entry_the_value_and_the_range() {
        let src = DictSource::unnamed("constant/demProperties");
        let e = src
            .check("particles.density", -2.0, Allowed::POSITIVE, " [kg/m^3]")
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "constant/demProperties: particles.density: -2 is not allowed: it must be > 0 [kg/m^3]"
        );
        assert!(src.check("x", 2.0, Allowed::at_least(1.0), "").is_ok());
    }
}
