//! The one range error of the physics crate.
//!
//! Every relation of the model is valid over a range of its inputs (the gas tables'
//! temperatures, a map's speed lines, the atmosphere's altitudes, a Mach number above 1
//! for a shock, ...). Outside it, the relation returns a [`RangeError`] naming the
//! quantity with its unit, the offending value and the valid range, and nothing is
//! extrapolated silently. Component errors carry it as their `OutOfRange` case.

/// A number outside the range its relation is valid for (NaN is outside every range).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("{quantity} = {value} is outside the valid range [{min}, {max}]")]
pub struct RangeError {
    /// What the number is, with its unit.
    pub quantity: &'static str,
    /// The offending value.
    pub value: f64,
    /// Lower limit of the valid range.
    pub min: f64,
    /// Upper limit of the valid range.
    pub max: f64,
}

impl RangeError {
    /// `value` if it lies in `[min, max]`, else the range error naming `quantity`.
    pub fn check(quantity: &'static str, value: f64, min: f64, max: f64) -> Result<f64, Self> {
        if (min..=max).contains(&value) {
            Ok(value)
        } else {
            Err(RangeError {
                quantity,
                value,
                min,
                max,
            })
        }
    }

    /// `value` if it is finite and strictly positive.
    pub fn check_positive(quantity: &'static str, value: f64) -> Result<f64, Self> {
        if value > 0.0 && value < f64::INFINITY {
            Ok(value)
        } else {
            Err(RangeError {
                quantity,
                value,
                min: f64::MIN_POSITIVE,
                max: f64::MAX,
            })
        }
    }

    /// `value` if it is finite and not negative.
    pub fn check_non_negative(quantity: &'static str, value: f64) -> Result<f64, Self> {
        Self::check(quantity, value, 0.0, f64::MAX)
    }
}
