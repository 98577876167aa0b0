//! Prandtl-Meyer expansion for both gas models.
//!
//! The Prandtl-Meyer angle is the turning of an isentropic simple wave from Mach 1,
//! `d nu = sqrt(M^2 - 1) dV/V` (Anderson, *Modern Compressible Flow*, 3rd ed., 2003,
//! section 4.14). Calorically perfect gas: the closed form of NACA Report 1135 eq. 171
//! ([`super::perfect::prandtl_meyer_angle`]). Thermally perfect gas: along the
//! isentrope of the stream's total state, `dV/V = -cp dT / V^2`, so
//! `nu(T) = integral from T to T* of sqrt(M^2 - 1) cp / V^2 dT`, evaluated by Gauss-Legendre
//! quadrature in s = sqrt(T* - T) (which removes the square-root behaviour at M = 1);
//! M(nu) is the root of nu(T) by safeguarded Newton iteration with the exact derivative.

use super::error::{GasError, GasResult};
use super::perfect;
use super::solve::{integrate, newton_increasing};
use super::station::{FlowStation, StaticState, MAX_MACH};
use crate::error::RangeError;

/// Quadrature panels for the thermally perfect Prandtl-Meyer integral.
const PANELS: usize = 4;

/// Prandtl-Meyer angle nu (rad) of a stream of total state `station` at Mach `mach` (>= 1).
pub fn prandtl_meyer_angle(station: &FlowStation, mach: f64) -> GasResult<f64> {
    RangeError::check("Mach number", mach, 1.0, MAX_MACH)?;
    match station.gas().constant_gamma() {
        Some(gamma) => perfect::prandtl_meyer_angle(gamma, mach),
        None => numerical_angle(station, station.static_from_mach(mach)?.temperature),
    }
}

/// Mach number at which a stream of total state `station` has Prandtl-Meyer angle `angle` (rad).
pub fn mach_from_prandtl_meyer_angle(station: &FlowStation, angle: f64) -> GasResult<f64> {
    match station.gas().constant_gamma() {
        Some(gamma) => perfect::mach_from_prandtl_meyer_angle(gamma, angle),
        None => Ok(numerical_state(station, angle)?.mach),
    }
}

/// Static state after an isentropic expansion fan turns a stream of total state
/// `upstream` at Mach `mach` (>= 1) by `turning` (rad, >= 0).
pub fn expansion_fan(upstream: &FlowStation, mach: f64, turning: f64) -> GasResult<StaticState> {
    RangeError::check(
        "expansion turning angle, rad",
        turning,
        0.0,
        std::f64::consts::PI,
    )?;
    let target = prandtl_meyer_angle(upstream, mach)? + turning;
    match upstream.gas().constant_gamma() {
        Some(gamma) => {
            upstream.static_from_mach(perfect::mach_from_prandtl_meyer_angle(gamma, target)?)
        }
        None => numerical_state(upstream, target),
    }
}

/// d nu / dT along the isentrope, with the sign removed: sqrt(M^2 - 1) cp / V^2.
fn angle_slope(station: &FlowStation, t: f64) -> f64 {
    let state = station.static_state_unchecked(t);
    let cp = station.gas().cp_unchecked(t);
    (state.mach * state.mach - 1.0).max(0.0).sqrt() * cp / (state.velocity * state.velocity)
}

/// Prandtl-Meyer angle at static temperature `t` on the isentrope of `station`.
fn numerical_angle(station: &FlowStation, t: f64) -> GasResult<f64> {
    let t_sonic = station.sonic_state()?.temperature;
    if t >= t_sonic {
        return Ok(0.0);
    }
    // T = T* - s^2, dT = -2 s ds.
    integrate(
        |s| Ok(2.0 * s * angle_slope(station, t_sonic - s * s)),
        0.0,
        (t_sonic - t).sqrt(),
        PANELS,
    )
}

/// Static state with Prandtl-Meyer angle `angle` on the isentrope of `station`.
fn numerical_state(station: &FlowStation, angle: f64) -> GasResult<StaticState> {
    let (t_min, _) = station.gas().temperature_range();
    let largest = numerical_angle(station, t_min)?;
    RangeError::check("Prandtl-Meyer angle, rad", angle, 0.0, largest)?;
    let t_sonic = station.sonic_state()?.temperature;
    // Increasing in T: angle - nu(T).
    let mut failure = None;
    let t = newton_increasing(
        "static temperature from Prandtl-Meyer angle",
        |t| match numerical_angle(station, t) {
            Ok(nu) => (angle - nu, angle_slope(station, t)),
            Err(error) => {
                failure = Some(error);
                (0.0, 1.0)
            }
        },
        t_min,
        t_sonic,
        t_sonic * (1.0 - 0.5 * angle),
    )?;
    if let Some(error) = failure {
        return Err(error);
    }
    let state = station.static_from_temperature(t)?;
    if state.mach.is_finite() {
        Ok(state)
    } else {
        Err(GasError::NoConvergence {
            quantity: "Prandtl-Meyer expansion",
            residual: angle,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gas::thermo::Gas;

    /// The quadrature path run on a calorically perfect gas reproduces NACA 1135 eq. 171.
    #[test]
    fn numerical_angle_matches_closed_form_for_constant_cp() {
        let gas = Gas::calorically_perfect_air();
        let station = FlowStation::from_total_temperature(gas, 1.0, 1e5, 2000.0).unwrap();
        for mach in [1.01, 1.5, 2.0, 3.0, 5.0] {
            let t = station.static_from_mach(mach).unwrap().temperature;
            let numerical = numerical_angle(&station, t).unwrap();
            let exact = perfect::prandtl_meyer_angle(1.4, mach).unwrap();
            assert!(
                (numerical - exact).abs() < 1e-10,
                "M {mach}: {numerical} vs {exact}"
            );
            let back = numerical_state(&station, exact).unwrap().mach;
            assert!((back - mach).abs() < 1e-9 * mach, "M {mach}: {back}");
        }
    }
}
