//! Duct with a total-pressure loss: `Pt_out = (1 - dP/P) Pt_in`, `ht_out = ht_in`,
//! `W_out = W_in` (pyCycle `Duct` element with `dPqP`; Walsh & Fletcher, *Gas Turbine
//! Performance*, 2nd ed., 2004, ch. 5, ducts). The loss is held at its design value
//! off-design, as pyCycle does by default.
//!
//! Design sizes the exit area from the exit Mach number; off-design takes that area.

use super::sizing::{ExitArea, ExitSizing, SizedStation};
use crate::error::RangeError;
use crate::gas::{FlowStation, GasResult};

/// Largest accepted relative total-pressure loss.
pub const MAX_PRESSURE_LOSS: f64 = 0.99;

/// Relative total-pressure loss dP/P in [0, 0.99], checked.
pub(crate) fn check_pressure_loss(pressure_loss: f64) -> GasResult<f64> {
    Ok(RangeError::check(
        "relative total-pressure loss dP/P",
        pressure_loss,
        0.0,
        MAX_PRESSURE_LOSS,
    )?)
}

/// The stream `inlet` after the relative total-pressure loss `pressure_loss`.
pub(crate) fn apply_pressure_loss(
    inlet: &FlowStation,
    pressure_loss: f64,
) -> GasResult<FlowStation> {
    inlet.with_total_pressure((1.0 - pressure_loss) * inlet.total_pressure())
}

/// Duct of relative total-pressure loss dP/P.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Duct {
    pressure_loss: f64,
}

impl Duct {
    /// Duct with relative total-pressure loss dP/P in [0, 0.99].
    pub fn new(pressure_loss: f64) -> GasResult<Duct> {
        Ok(Duct {
            pressure_loss: check_pressure_loss(pressure_loss)?,
        })
    }

    /// Relative total-pressure loss dP/P.
    pub fn pressure_loss(&self) -> f64 {
        self.pressure_loss
    }

    /// Design: exit area from the exit Mach number.
    pub fn design(&self, inlet: &FlowStation, exit_mach: f64) -> GasResult<SizedStation> {
        ExitSizing::DesignMach(exit_mach).apply(apply_pressure_loss(inlet, self.pressure_loss)?)
    }

    /// Off-design in the design exit area (m^2).
    pub fn off_design(
        &self,
        inlet: &FlowStation,
        exit_area: impl Into<ExitArea>,
    ) -> GasResult<SizedStation> {
        ExitSizing::area(exit_area).apply(apply_pressure_loss(inlet, self.pressure_loss)?)
    }
}
