//! Nozzle base (afterbody) drag of the over/under nozzle with a variable exit area.
//!
//! The afterbody ends in a base of area `A_ref` (the largest geometric exit area of the
//! shared nozzle). The jet fills the exit area A9 of it; the rest, `A_b = A_ref - A9`,
//! is a blunt base in separated flow at a base pressure below ambient. Engineering
//! method of Fleeman, *Tactical Missile Design*, 2nd ed., AIAA 2006, drag chapter
//! (base drag coefficient on the base area, turbulent boundary layer, after Jerger),
//! with the powered-flight rule that only the base area not filled by the jet carries
//! it:
//!
//! ```text
//! C_D,base = 0.12 + 0.13 M0^2      (M0 <= 0.9)
//! C_D,base = 0.25 / M0             (M0 >= 1.1)
//! C_D,base = cubic Hermite blend   (0.9 < M0 < 1.1)
//! D_base   = C_D,base q0 (A_ref - A9),   q0 = rho0 V0^2 / 2
//! ```
//!
//! The two fits meet at Mach 1 with a corner (slope +0.26 below, -0.25 above), a kink in
//! installed thrust that measured base pressures do not have (the transonic peak of base
//! drag is rounded). Between Mach 0.9 and 1.1 the coefficient is the cubic Hermite
//! blend that matches both fits' values and slopes at the blend's ends (C1); outside it
//! the fits hold unchanged. The blend's width is an assumption.
//!
//! The coefficient is `-C_pb` of the base. It is bounded by the vacuum limit
//! `2/(gamma0 M0^2)` (base pressure zero), which the 0.25/M0 fit would exceed above Mach
//! 5.6. The fit is for axisymmetric missile bases; applying it to the 2-D over/under base
//! is an assumption (no jet-entrainment effect on the base pressure is modelled, so the
//! drag is not reduced by an under-expanded jet).

use super::InstallationError;
use crate::error::RangeError;
use crate::inlet::{cubic_hermite, InletSolution};

/// Base drag coefficient against flight Mach number (Fleeman 2006), with its vacuum bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BasePressureCorrelation {
    /// Subsonic constant term.
    pub subsonic_constant: f64,
    /// Subsonic M0^2 coefficient.
    pub subsonic_mach_squared: f64,
    /// Supersonic coefficient of 1/M0.
    pub supersonic_inverse_mach: f64,
}

impl Default for BasePressureCorrelation {
    fn default() -> BasePressureCorrelation {
        BasePressureCorrelation {
            subsonic_constant: 0.12,
            subsonic_mach_squared: 0.13,
            supersonic_inverse_mach: 0.25,
        }
    }
}

impl BasePressureCorrelation {
    /// Base drag coefficient `-C_pb` at flight Mach `mach` in air of ratio of specific
    /// heats `gamma` (vacuum bound 2/(gamma M^2)).
    pub fn coefficient(&self, mach: f64, gamma: f64) -> f64 {
        let (low, high) = TRANSONIC_BLEND;
        let fit = if mach <= low {
            self.subsonic(mach).0
        } else if mach >= high {
            self.supersonic(mach).0
        } else {
            let width = high - low;
            cubic_hermite(
                (mach - low) / width,
                width,
                self.subsonic(low),
                self.supersonic(high),
            )
        };
        if mach > 0.0 {
            fit.min(2.0 / (gamma * mach * mach))
        } else {
            fit
        }
    }
}

impl BasePressureCorrelation {
    /// Subsonic fit and its Mach-number slope at `mach`.
    fn subsonic(&self, mach: f64) -> (f64, f64) {
        (
            self.subsonic_constant + self.subsonic_mach_squared * mach * mach,
            2.0 * self.subsonic_mach_squared * mach,
        )
    }

    /// Supersonic fit and its Mach-number slope at `mach`.
    fn supersonic(&self, mach: f64) -> (f64, f64) {
        (
            self.supersonic_inverse_mach / mach,
            -self.supersonic_inverse_mach / (mach * mach),
        )
    }
}

/// Flight Mach numbers between which the subsonic and supersonic fits are blended C1.
const TRANSONIC_BLEND: (f64, f64) = (0.9, 1.1);

/// Nozzle base drag and its parts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseDrag {
    /// Base area not filled by the jet, m^2.
    pub base_area: f64,
    /// Base drag coefficient -C_pb.
    pub coefficient: f64,
    /// Free-stream dynamic pressure, Pa.
    pub dynamic_pressure: f64,
    /// Drag, N.
    pub drag: f64,
}

/// Base drag at the flight condition of `solution` of an afterbody of base area
/// `reference_area` (m^2) with the jet filling `nozzle_exit_area` (m^2).
pub fn nozzle_base_drag(
    correlation: &BasePressureCorrelation,
    solution: &InletSolution,
    reference_area: f64,
    nozzle_exit_area: f64,
) -> Result<BaseDrag, InstallationError> {
    RangeError::check("nozzle base reference area, m^2", reference_area, 0.0, 1e4)?;
    RangeError::check("nozzle exit area, m^2", nozzle_exit_area, 0.0, 1e4)?;
    let free = &solution.free_stream_static;
    let gamma = solution.free_stream.gas().gamma(free.temperature)?;
    let dynamic_pressure = 0.5 * free.density * free.velocity * free.velocity;
    let coefficient = correlation.coefficient(solution.flight.mach, gamma);
    let base_area = (reference_area - nozzle_exit_area).max(0.0);
    Ok(BaseDrag {
        base_area,
        coefficient,
        dynamic_pressure,
        drag: coefficient * dynamic_pressure * base_area,
    })
}
