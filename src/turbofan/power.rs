//! Power setting and robust solution over the flight envelope.
//!
//! * Throttle `t` in [0, 1] sets the main-burner exit temperature linearly between idle
//!   and maximum dry, `Tt4 = Tt4_idle + t (Tt4_max,dry - Tt4_idle)`; afterburner `a` in
//!   [0, 1]: 0 is not lit, above 0 `T_ab = T_ab,min + a (T_ab,max - T_ab,min)`. (A
//!   temperature schedule, the simplest of the fuel-control laws of Walsh & Fletcher,
//!   *Gas Turbine Performance*, 2nd ed., 2004, ch. 7; limits N1, N2, Tt4 and Tt2 are
//!   reported with each solution, not enforced.)
//! * Theta break (optional, `max_dry_break_tt2_k`): below the fan-face total temperature
//!   Tt2,break, maximum dry is Tt4,max dry (Tt2 / Tt2,break) (not below idle), the
//!   throttle-ratio control law of Mattingly, *Elements of Propulsion*, AIAA 2006
//!   (Tt4 proportional to theta0 below the break, so that the corrected speeds of an
//!   engine designed for a hot fan face stay on its maps when the fan face is cold).
//! * Continuation: when the warm-started Newton solve of a point fails, the point is
//!   approached from the solver's last converged point along the straight path in
//!   (Mach, altitude, temperature offset, Tt4, T_ab), with the step halved on failure
//!   and grown on success (natural-parameter continuation; Allgower & Georg,
//!   *Introduction to Numerical Continuation Methods*, SIAM 2003, ch. 1). If the step
//!   falls below [`MIN_CONTINUATION_STEP`], the failure at that step is returned: a
//!   named limit of the engine (a choked element, a map or gas-table bound, an unknown
//!   on its bound) between the last converged point and the target.

use serde::Serialize;

use super::definition::FlightCondition;
use super::engine::{OffDesignSolution, OffDesignSolver, OperatingPoint, Turbofan};
use super::error::TurbofanResult;
use crate::error::RangeError;

/// Smallest continuation step, as a fraction of the path.
pub const MIN_CONTINUATION_STEP: f64 = 1.0 / 256.0;

/// Pilot's power setting.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PowerSetting {
    /// Throttle, 0 (idle) to 1 (maximum dry).
    pub throttle: f64,
    /// Afterburner, 0 (not lit) to 1 (maximum reheat).
    pub afterburner: f64,
}

fn lerp(from: f64, to: f64, fraction: f64) -> f64 {
    from + fraction * (to - from)
}

impl Turbofan {
    /// The operating point of a power setting at a flight condition.
    pub fn operating_point(
        &self,
        flight: FlightCondition,
        setting: PowerSetting,
    ) -> TurbofanResult<OperatingPoint> {
        let schedule = &self.definition().power_setting;
        let throttle = RangeError::check("throttle", setting.throttle, 0.0, 1.0)?;
        let afterburner = RangeError::check("afterburner setting", setting.afterburner, 0.0, 1.0)?;
        let max_dry_tt4_k = match schedule.max_dry_break_tt2_k {
            None => schedule.max_dry_tt4_k,
            Some(break_tt2) => {
                let break_tt2 = RangeError::check(
                    "power_setting.max_dry_break_tt2_k",
                    break_tt2,
                    200.0,
                    2000.0,
                )?;
                let tt2 = self.flight_total_temperature(&flight)?;
                (schedule.max_dry_tt4_k * (tt2 / break_tt2).min(1.0)).max(schedule.idle_tt4_k)
            }
        };
        Ok(OperatingPoint {
            flight,
            tt4_k: lerp(schedule.idle_tt4_k, max_dry_tt4_k, throttle),
            afterburner_temperature_k: (afterburner > 0.0).then(|| {
                lerp(
                    schedule.min_afterburner_temperature_k,
                    schedule.max_afterburner_temperature_k,
                    afterburner,
                )
            }),
            inlet_recovery: None,
        })
    }

    /// Solves `target`: a warm start from the solver's last converged point, then, if
    /// that fails, continuation along the path from it.
    pub fn solve_continued(
        &self,
        solver: &mut OffDesignSolver,
        target: &OperatingPoint,
    ) -> TurbofanResult<OffDesignSolution> {
        let direct = self.solve(solver, target);
        if direct.is_ok() {
            return direct;
        }
        let start = *solver.converged_point();
        let along = |fraction: f64| OperatingPoint {
            flight: FlightCondition {
                mach: lerp(start.flight.mach, target.flight.mach, fraction),
                altitude_m: lerp(start.flight.altitude_m, target.flight.altitude_m, fraction),
                temperature_offset_k: lerp(
                    start.flight.temperature_offset_k,
                    target.flight.temperature_offset_k,
                    fraction,
                ),
                altitude_kind: target.flight.altitude_kind,
            },
            tt4_k: lerp(start.tt4_k, target.tt4_k, fraction),
            // The reheat state is the target's all along; its temperature moves from
            // the start's (the target's own if the start is unlit).
            afterburner_temperature_k: target.afterburner_temperature_k.map(|t| {
                let from = start.afterburner_temperature_k.unwrap_or(t);
                lerp(from, t, fraction)
            }),
            inlet_recovery: target.inlet_recovery,
        };
        let (mut reached, mut step): (f64, f64) = (0.0, 0.25);
        let mut last = direct;
        while reached < 1.0 {
            let next = (reached + step).min(1.0);
            last = self.solve(solver, &along(next));
            if last.is_ok() {
                reached = next;
                step = (2.0 * step).min(0.5);
            } else {
                step *= 0.5;
                if step < MIN_CONTINUATION_STEP {
                    return last;
                }
            }
        }
        last
    }
}
