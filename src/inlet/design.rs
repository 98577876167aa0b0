//! Five-shock system of the 2-D mixed-compression inlet and its equal-strength design.
//!
//! Shock system (Wang et al., Journal of Propulsion Technology 32(3), 2011): three
//! external oblique shocks from the ramps, one internal oblique shock from the cowl and a
//! terminal normal shock. Each oblique shock is the normal-shock jump of the velocity
//! component normal to the wave with the tangential component unchanged (Anderson,
//! *Modern Compressible Flow*, 3rd ed., 2003, sec. 4.3); the jumps themselves come from
//! [`crate::gas::shock`] for the thermally perfect gas.
//!
//! Equal shock strength (Oswatitsch, "Pressure recovery for missiles with reaction
//! propulsion at high supersonic speeds", NACA TM 1140, 1947; Seddon & Goldsmith,
//! *Intake Aerodynamics*, 2nd ed., 1999): the oblique shocks all have the same
//! upstream normal Mach number `M_n = M_i sin(beta_i)`, so that `beta_i = asin(M_n / M_i)`
//! and the deflection follows from the density ratio `eps` of the normal jump at `M_n`,
//! `theta_i = beta_i - atan(eps tan beta_i)`. The one free parameter `M_n` is chosen to
//! maximise the total-pressure recovery of the whole system (the four oblique shocks and
//! the terminal normal shock at the Mach number left after the cowl shock), by
//! golden-section search between `M_n = 1` and the largest `M_n` that leaves the flow
//! supersonic after the fourth oblique shock.
//!
//! Off design the same shocks are solved for given deflections with
//! [`crate::gas::shock::oblique_shock`]. A deflection beyond the attachment limit is
//! replaced by a detached (bow) shock, taken as a normal shock at the local Mach number
//! (the usual one-dimensional estimate of a detached shock's loss on the captured
//! stream tube); downstream of a subsonic zone the remaining turning is lossless.

use super::InletError;
use crate::error::RangeError;
use crate::gas::shock::{normal_shock, oblique_shock};
use crate::gas::solve::golden_maximum;
use crate::gas::{FlowStation, GasError, GasResult, StaticState};
use std::f64::consts::FRAC_PI_2;

/// Number of oblique shocks: three ramp shocks and the cowl shock.
pub const OBLIQUE_SHOCKS: usize = 4;

/// Index of the cowl shock among the oblique shocks.
pub const COWL_SHOCK: usize = 3;

/// Uniform flow region of the shock system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShockZone {
    /// Total state of the stream in the zone.
    pub station: FlowStation,
    /// Static state in the zone.
    pub state: StaticState,
    /// Wave angle of the shock bounding the zone upstream, measured from the upstream
    /// flow direction, rad (pi/2 for a normal or detached shock, the Mach angle for a
    /// zero-strength wave, 0 when no wave was needed because the flow was subsonic).
    pub wave_angle: f64,
}

/// Solution of the five-shock system for one set of deflections.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShockSystem {
    /// Free stream (station 0).
    pub free_stream: ShockZone,
    /// Zones behind the three ramp shocks and the cowl shock.
    pub oblique: [ShockZone; OBLIQUE_SHOCKS],
    /// Zone behind the terminal normal shock (subsonic).
    pub terminal: ShockZone,
    /// Deflections of the four oblique shocks, rad (ramp increments, then the cowl turn).
    pub deflections: [f64; OBLIQUE_SHOCKS],
    /// Total-pressure ratio of the four oblique shocks, pt(after cowl shock)/pt0.
    pub oblique_recovery: f64,
    /// Total-pressure recovery of the whole shock system, pt(after terminal shock)/pt0.
    pub recovery: f64,
}

impl ShockSystem {
    /// Total-pressure recovery of the external compression alone followed by a normal
    /// shock at the last ramp zone: the terminal shock expelled to the cowl lip (an
    /// unstarted or subcritical mixed-compression inlet).
    pub fn expelled_shock_recovery(&self) -> GasResult<f64> {
        let last_ramp = self.oblique[COWL_SHOCK - 1];
        let pt0 = self.free_stream.station.total_pressure();
        if last_ramp.state.mach <= 1.0 {
            return Ok(last_ramp.station.total_pressure() / pt0);
        }
        let shock = normal_shock(&last_ramp.station, last_ramp.state.mach)?;
        Ok(shock.downstream.total_pressure() / pt0)
    }
}

/// Zone behind a shock or wave that leaves the stream subsonic or unchanged.
fn unchanged_zone(zone: &ShockZone) -> ShockZone {
    ShockZone {
        wave_angle: 0.0,
        ..*zone
    }
}

/// Zone behind a normal shock at the zone's Mach number (>= 1).
fn behind_normal_shock(zone: &ShockZone) -> GasResult<ShockZone> {
    let shock = normal_shock(&zone.station, zone.state.mach)?;
    Ok(ShockZone {
        station: shock.downstream,
        state: shock.downstream_static,
        wave_angle: FRAC_PI_2,
    })
}

/// Solves the shock system of a stream `free_stream` at Mach `mach` turned by the four
/// oblique-shock `deflections` (rad, each >= 0), ending in the terminal normal shock.
pub fn solve_shock_system(
    free_stream: &FlowStation,
    mach: f64,
    deflections: &[f64; OBLIQUE_SHOCKS],
) -> GasResult<ShockSystem> {
    let first = ShockZone {
        station: *free_stream,
        state: free_stream.static_from_mach(mach)?,
        wave_angle: 0.0,
    };
    let mut zones = [first; OBLIQUE_SHOCKS];
    let mut upstream = first;
    for (zone, &deflection) in zones.iter_mut().zip(deflections) {
        *zone = if upstream.state.mach <= 1.0 {
            unchanged_zone(&upstream)
        } else {
            match oblique_shock(&upstream.station, upstream.state.mach, deflection) {
                Ok(shock) => ShockZone {
                    station: shock.downstream,
                    state: shock.downstream_static,
                    wave_angle: shock.wave_angle,
                },
                Err(GasError::ShockDetached { .. }) => behind_normal_shock(&upstream)?,
                Err(other) => return Err(other),
            }
        };
        upstream = *zone;
    }
    let terminal = if upstream.state.mach > 1.0 {
        behind_normal_shock(&upstream)?
    } else {
        unchanged_zone(&upstream)
    };
    let pt0 = free_stream.total_pressure();
    Ok(ShockSystem {
        free_stream: first,
        oblique: zones,
        terminal,
        deflections: *deflections,
        oblique_recovery: upstream.station.total_pressure() / pt0,
        recovery: terminal.station.total_pressure() / pt0,
    })
}

/// Equal-strength (Oswatitsch) design of the five-shock system at one Mach number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EqualStrengthDesign {
    /// Design flight Mach number.
    pub mach: f64,
    /// Common upstream normal Mach number of the four oblique shocks at the optimum.
    pub normal_mach: f64,
    /// Deflections of the three ramp shocks and the cowl shock, rad.
    pub deflections: [f64; OBLIQUE_SHOCKS],
    /// The shock system solved for these deflections.
    pub shock_system: ShockSystem,
}

/// Upstream normal Mach numbers searched: from a vanishing shock to this bound (far
/// above any optimum; the real bound is where the flow turns subsonic).
const NORMAL_MACH_SEARCH_MAX: f64 = 3.0;
/// Width of the final golden-section bracket on the normal Mach number.
const NORMAL_MACH_TOLERANCE: f64 = 1e-9;

/// Deflections and end state of four equal-strength oblique shocks of upstream normal
/// Mach number `normal_mach`, or `None` when the stream turns subsonic before the
/// fourth shock or a wave would have to exceed its weak-branch limit.
fn equal_strength_chain(
    free_stream: &FlowStation,
    mach: f64,
    normal_mach: f64,
) -> GasResult<Option<([f64; OBLIQUE_SHOCKS], ShockZone)>> {
    let mut deflections = [0.0; OBLIQUE_SHOCKS];
    let mut zone = ShockZone {
        station: *free_stream,
        state: free_stream.static_from_mach(mach)?,
        wave_angle: 0.0,
    };
    for deflection in deflections.iter_mut() {
        let upstream = zone.state;
        if upstream.mach <= normal_mach {
            return Ok(None);
        }
        let wave_angle = (normal_mach / upstream.mach).asin();
        // Normal jump of the normal velocity component at the same static state.
        let normal_stream = FlowStation::from_static(
            *zone.station.gas(),
            zone.station.mass_flow(),
            upstream.pressure,
            upstream.temperature,
            normal_mach,
        )?;
        let jump = normal_shock(&normal_stream, normal_mach)?;
        let density_ratio = upstream.density / jump.downstream_static.density;
        *deflection = wave_angle - (density_ratio * wave_angle.tan()).atan();
        let tangential = upstream.velocity * wave_angle.cos();
        let velocity = jump.downstream_static.velocity.hypot(tangential);
        let gas = zone.station.gas();
        let downstream_mach = velocity / gas.speed_of_sound(jump.downstream_static.temperature)?;
        if downstream_mach <= 1.0 {
            // Strong-branch side of the maximum deflection: not a usable ramp shock.
            return Ok(None);
        }
        let station = FlowStation::from_static(
            *gas,
            zone.station.mass_flow(),
            jump.downstream_static.pressure,
            jump.downstream_static.temperature,
            downstream_mach,
        )?;
        zone = ShockZone {
            station,
            state: station.static_from_mach(downstream_mach)?,
            wave_angle,
        };
    }
    Ok(Some((deflections, zone)))
}

/// Total-pressure recovery of the equal-strength system at `normal_mach` (0 where the
/// system is not realisable, which keeps the golden-section search inside the domain).
fn equal_strength_recovery(
    free_stream: &FlowStation,
    mach: f64,
    normal_mach: f64,
) -> GasResult<f64> {
    let Some((_, last)) = equal_strength_chain(free_stream, mach, normal_mach)? else {
        return Ok(0.0);
    };
    let terminal = behind_normal_shock(&last)?;
    Ok(terminal.station.total_pressure() / free_stream.total_pressure())
}

/// Largest normal Mach number for which the four-shock chain is realisable, by
/// bisection on feasibility.
fn largest_feasible_normal_mach(free_stream: &FlowStation, mach: f64) -> GasResult<f64> {
    let (mut feasible, mut infeasible) = (1.0, NORMAL_MACH_SEARCH_MAX.min(mach));
    while infeasible - feasible > NORMAL_MACH_TOLERANCE {
        let middle = 0.5 * (feasible + infeasible);
        if equal_strength_chain(free_stream, mach, middle)?.is_some() {
            feasible = middle;
        } else {
            infeasible = middle;
        }
    }
    Ok(feasible)
}

/// Equal-strength design of the four oblique shocks plus terminal normal shock for the
/// stream `free_stream` at flight Mach `mach` (> 1): the common normal Mach number that
/// maximises the total-pressure recovery, its deflections and the solved system.
pub fn equal_strength_design(
    free_stream: &FlowStation,
    mach: f64,
) -> Result<EqualStrengthDesign, InletError> {
    if !(mach > 1.0 && mach <= super::MAX_FLIGHT_MACH) {
        return Err(RangeError {
            quantity: "equal-strength design Mach number",
            value: mach,
            min: 1.0,
            max: super::MAX_FLIGHT_MACH,
        }
        .into());
    }
    let upper = largest_feasible_normal_mach(free_stream, mach)?;
    let (normal_mach, _) = golden_maximum(
        |normal_mach| equal_strength_recovery(free_stream, mach, normal_mach),
        1.0,
        upper,
        NORMAL_MACH_TOLERANCE,
    )?;
    let (deflections, _) =
        equal_strength_chain(free_stream, mach, normal_mach)?.ok_or(RangeError {
            quantity: "equal-strength normal Mach number",
            value: normal_mach,
            min: 1.0,
            max: upper,
        })?;
    let shock_system = solve_shock_system(free_stream, mach, &deflections)?;
    Ok(EqualStrengthDesign {
        mach,
        normal_mach,
        deflections,
        shock_system,
    })
}
