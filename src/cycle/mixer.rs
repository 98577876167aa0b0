//! Constant-area mixer of the core (station 5/55) and bypass (16) streams into the
//! mixed stream (6).
//!
//! Assumptions: one-dimensional, adiabatic, frictionless mixing in a duct of constant
//! area `A6 = A_core + A_bypass` to a fully mixed uniform exit ("mixed-out" state),
//! with the two streams entering side by side at the same plane (the
//! constant-area mixer of the mixed-flow turbofan analysis in Mattingly, *Elements of
//! Propulsion*, 2006, and in Mattingly, Heiser & Pratt, *Aircraft Engine Design*, 2nd
//! ed., 2002; pyCycle's `Mixer` element conserves the same impulse, mass and energy,
//! with CEA thermodynamics). Conservation of
//!
//! ```text
//! mass      W6 = W_c + W_b                     (fuel-air ratio by the merge rule)
//! energy    W6 ht6 = W_c ht_c + W_b ht_b
//! momentum  p6 A6 + W6 V6 = sum (p_i A_i + W_i V_i)       (impulse)
//! ```
//!
//! The mixed static state is the subsonic root of the impulse equation along
//! `ht6 = h(T) + V^2/2`, `p = W6 R T / (A6 V)`: the impulse has its minimum at Mach 1,
//! so the root lies between the sonic temperature and Tt6 and is found by the Illinois
//! method; then `Pt6 = p6 exp((s0(Tt6) - s0(T6))/R)`. If the inlet impulse is below the
//! sonic impulse the mixer chokes: an error.
//!
//! Design: one stream at its design Mach number fixes the static pressure and its own
//! area; the other stream's area is the one that passes its flow at that same static
//! pressure (static pressures balanced by construction). pyCycle's `Mixer` sizes the
//! core (`designed_stream = 1`, its default and the mixed-flow case's) to the bypass
//! stream's static pressure at the bypass duct's design Mach number
//! ([`design_to_bypass_mach`], pycycle/elements/mixer.py, om-pycycle 4.4.0);
//! [`design`] is the other choice (`designed_stream = 2`). Off-design: both areas
//! are fixed, each stream's static state follows from its area, and the static-pressure
//! mismatch `b = (p_core - p_bypass)/p_core` is the residual the cycle drives to zero (in
//! pyCycle through the bypass ratio).
//!
//! Choked entry: a stream whose flow reaches the sonic flow of its entry area,
//! `W* = A rho* V*`, enters at Mach 1 and its area fixes its flow (continuity at the
//! sonic state); it cannot expand further in its convergent chute, so its static
//! pressure `p*` stays at or above the other stream's and the static-pressure balance
//! becomes an inequality (the regime of a constant-area ejector with a choked primary).
//! This is each stream choking in its own entry area; the compound choking of the two
//! streams together, which can set in with both below Mach 1 (Bernstein, Heiser &
//! Hevenor, "Compound-compressible nozzle flow", J. Appl. Mech. 34(3) 548-554, 1967), is
//! not modelled. Mass, energy and impulse are conserved as before, each stream with the
//! impulse `p A + W V` of its own entry state. With the
//! flow margins `a = 1 - W/W*` of the two entries the residual is
//!
//! ```text
//! r = max(min(b, a_core), -a_bypass)
//! ```
//!
//! zero exactly when both entries are subsonic and `b = 0`, or the core is choked
//! (`a_core = 0`) with `p_core >= p_bypass`, or the bypass is choked with
//! `p_bypass >= p_core`; continuous, and equal to `b` wherever `b` lies between the
//! margins (every unchoked solution and its neighbourhood). A flow above an entry's
//! sonic flow (a Newton iterate, never a solution: its residual is nonzero) is taken at
//! the sonic state, so the residual continues through the choke.
//!
//! Chemistry: the energy balance is on the streams' sensible total enthalpies, one scale
//! for frozen and equilibrium stations; the mixed stream carries the gas model's
//! chemistry (equilibrium: its Tt is the table's at the mixed Pt). The static states
//! are those of each station ([`FlowStation`]: the frozen isentrope through its total
//! state, the same as shifting equilibrium at the mixer's temperatures).

use super::merge::merged_gas;
use super::sizing::{DesignCarry, SizedStation};
use crate::error::RangeError;
use crate::gas::solve::illinois;
use crate::gas::{FlowStation, GasError, GasModel, GasResult};

/// Lowest mixed-out Mach number solved for; below it the mixed stream is at rest
/// for all practical purposes and the impulse equation is ill-conditioned.
const MIN_MIXED_MACH: f64 = 1e-3;

/// Inlet areas of a sized mixer, m^2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MixerAreas {
    /// Core inlet area, m^2.
    pub core: f64,
    /// Bypass inlet area, m^2.
    pub bypass: f64,
}

/// Choke margins 1 - W/W* of the mixer's entries (0: choked; below 0: a flow above the
/// entry's sonic flow, taken at the sonic state).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChokeMargins {
    /// Core entry.
    pub core: f64,
    /// Bypass entry.
    pub bypass: f64,
}

/// Operating state of a mixer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MixerSolution {
    /// Mixed-out exit station in the total area.
    pub exit: SizedStation,
    /// Core inlet with its static state.
    pub core: SizedStation,
    /// Bypass inlet with its static state.
    pub bypass: SizedStation,
    /// Static-pressure balance of the entries, 0 at a solution: the mismatch
    /// (p_core - p_bypass)/p_core (0 at design), limited by the entries' choke margins
    /// (module documentation).
    pub static_pressure_residual: f64,
    /// Choke margins 1 - W/W* of the core and bypass entries.
    pub choke_margins: ChokeMargins,
    /// Extraction ratio Pt_core / Pt_bypass (pyCycle's mixer ER).
    pub extraction_ratio: f64,
}

impl MixerSolution {
    /// The inlet areas (the sizing carried into off-design).
    pub fn areas(&self) -> MixerAreas {
        MixerAreas {
            core: self.core.area,
            bypass: self.bypass.area,
        }
    }
}

/// A mixer carries its inlet areas (it always solves their static states).
impl DesignCarry for MixerSolution {
    type Carried = MixerAreas;
    fn carried(&self, _statics: bool) -> MixerAreas {
        self.areas()
    }
}

/// Impulse p A + W V of a sized stream, N.
fn impulse(station: &SizedStation) -> GasResult<f64> {
    let state = station.statics()?;
    Ok(state.pressure * station.area + station.total.mass_flow() * state.velocity)
}

/// Which inlet stream a mixer's design puts at its design Mach number (pyCycle's
/// `designed_stream`); the other stream's area is matched to its static pressure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MixerDesign {
    /// The core at this Mach number (`designed_stream = 2`).
    CoreMach(f64),
    /// The bypass stream at this Mach number (`designed_stream = 1`, pyCycle's default).
    BypassMach(f64),
}

/// Design by `sizing` ([`design`] or [`design_to_bypass_mach`]).
pub fn design_with(
    model: &GasModel,
    core: &FlowStation,
    bypass: &FlowStation,
    sizing: MixerDesign,
) -> GasResult<MixerSolution> {
    match sizing {
        MixerDesign::CoreMach(mach) => design(model, core, bypass, mach),
        MixerDesign::BypassMach(mach) => design_to_bypass_mach(model, core, bypass, mach),
    }
}

/// Design: core at `core_mach` sets the static pressure; the bypass area matches it
/// (pyCycle's `designed_stream = 2`).
pub fn design(
    model: &GasModel,
    core: &FlowStation,
    bypass: &FlowStation,
    core_mach: f64,
) -> GasResult<MixerSolution> {
    let core = SizedStation::at_mach(*core, core_mach)?;
    let bypass = at_static_pressure_of(&core, bypass)?;
    mix_sized(model, core, bypass)
}

/// Design: bypass at `bypass_mach` sets the static pressure; the core area matches it
/// (pyCycle's `designed_stream = 1`).
pub fn design_to_bypass_mach(
    model: &GasModel,
    core: &FlowStation,
    bypass: &FlowStation,
    bypass_mach: f64,
) -> GasResult<MixerSolution> {
    let bypass = SizedStation::at_mach(*bypass, bypass_mach)?;
    let core = at_static_pressure_of(&bypass, core)?;
    mix_sized(model, core, bypass)
}

/// `stream` in the area that passes its flow at `sized`'s static pressure.
fn at_static_pressure_of(sized: &SizedStation, stream: &FlowStation) -> GasResult<SizedStation> {
    let state = stream.static_from_pressure(sized.statics()?.pressure)?;
    Ok(SizedStation {
        total: *stream,
        area: state.flow_area(stream.mass_flow())?,
        static_state: Some(state),
    })
}

/// Choke margin 1 - W/W* of `stream` in `area` (m^2), whose sonic mass flux is
/// `sonic_mass_flux` (kg/(s m^2)).
fn choke_margin(stream: &FlowStation, area: f64, sonic_mass_flux: f64) -> f64 {
    1.0 - stream.mass_flow() / (area * sonic_mass_flux)
}

/// `stream` in its fixed entry `area` (m^2) with its choke margin: the subsonic static
/// state below the sonic flow, the sonic state at and above it.
fn entry_in_area(stream: &FlowStation, area: f64) -> GasResult<(SizedStation, f64)> {
    let sonic = stream.sonic_state()?;
    let margin = choke_margin(stream, area, sonic.mass_flux);
    let station = if margin > 0.0 {
        SizedStation::in_area(*stream, area)?
    } else {
        SizedStation {
            total: *stream,
            area,
            static_state: Some(sonic),
        }
    };
    Ok((station, margin))
}

/// Off-design in the design inlet areas.
pub fn off_design(
    model: &GasModel,
    core: &FlowStation,
    bypass: &FlowStation,
    areas: &MixerAreas,
) -> GasResult<MixerSolution> {
    let (core, core_margin) = entry_in_area(core, areas.core)?;
    let (bypass, bypass_margin) = entry_in_area(bypass, areas.bypass)?;
    mix(
        model,
        core,
        bypass,
        ChokeMargins {
            core: core_margin,
            bypass: bypass_margin,
        },
    )
}

/// The design's mixing: entries sized subsonic, their margins from their sonic flux.
fn mix_sized(
    model: &GasModel,
    core: SizedStation,
    bypass: SizedStation,
) -> GasResult<MixerSolution> {
    let margin = |s: &SizedStation| -> GasResult<f64> {
        Ok(choke_margin(&s.total, s.area, s.total.choked_mass_flux()?))
    };
    let margins = ChokeMargins {
        core: margin(&core)?,
        bypass: margin(&bypass)?,
    };
    mix(model, core, bypass, margins)
}

fn mix(
    model: &GasModel,
    core: SizedStation,
    bypass: SizedStation,
    choke_margins: ChokeMargins,
) -> GasResult<MixerSolution> {
    let gas = merged_gas(model, [&core.total, &bypass.total])?;
    let mass_flow = core.total.mass_flow() + bypass.total.mass_flow();
    let enthalpy = (core.total.mass_flow() * core.total.total_enthalpy()
        + bypass.total.mass_flow() * bypass.total.total_enthalpy())
        / mass_flow;
    // The core's total pressure is the first estimate of the mixed one.
    let estimate = FlowStation::from_total_enthalpy_in(
        model.chemistry(),
        gas,
        mass_flow,
        core.total.total_pressure(),
        enthalpy,
    )?;
    let exit = mixed_out(
        &estimate,
        core.area + bypass.area,
        impulse(&core)? + impulse(&bypass)?,
    )?;
    let core_pressure = core.statics()?.pressure;
    let mismatch = (core_pressure - bypass.statics()?.pressure) / core_pressure;
    Ok(MixerSolution {
        exit,
        static_pressure_residual: mismatch.min(choke_margins.core).max(-choke_margins.bypass),
        choke_margins,
        extraction_ratio: core.total.total_pressure() / bypass.total.total_pressure(),
        core,
        bypass,
    })
}

/// Uniform subsonic stream of `estimate`'s gas, chemistry, mass flow and total enthalpy
/// that carries `impulse` (N) through `area` (m^2); `estimate`'s total pressure is
/// replaced by the mixed-out one.
fn mixed_out(estimate: &FlowStation, area: f64, impulse: f64) -> GasResult<SizedStation> {
    let gas = estimate.gas();
    let r = gas.gas_constant();
    let mass_flow = estimate.mass_flow();
    // The static temperature at a Mach number does not depend on the total pressure
    // (frozen; equilibrium: not measurably below 1300 K, where mixers work).
    let impulse_at = |t: f64| -> GasResult<f64> {
        gas.check_temperature("mixed-out static temperature, K", t)?;
        let velocity = estimate.static_state_unchecked(t).velocity;
        Ok(mass_flow * (r * t / velocity + velocity))
    };
    let sonic_temperature = estimate.sonic_state()?.temperature;
    let slow_temperature = estimate.static_from_mach(MIN_MIXED_MACH)?.temperature;
    let sonic_impulse = impulse_at(sonic_temperature)?;
    let slow_impulse = impulse_at(slow_temperature)?;
    if !(impulse >= sonic_impulse && impulse <= slow_impulse) {
        return Err(GasError::OutOfRange(RangeError {
            quantity: "mixer inlet impulse, N (below: mixed flow chokes)",
            value: impulse,
            min: sonic_impulse,
            max: slow_impulse,
        }));
    }
    let temperature = illinois(
        "mixed-out static temperature",
        |t| Ok(impulse_at(t)? - impulse),
        sonic_temperature,
        sonic_impulse - impulse,
        slow_temperature,
        slow_impulse - impulse,
        1e-13 * estimate.total_temperature(),
    )?;
    let velocity = estimate.static_state_unchecked(temperature).velocity;
    let static_pressure = mass_flow * r * temperature / (area * velocity);
    let total_pressure = static_pressure
        * ((estimate.total_entropy_function() - gas.entropy_function(temperature)?) / r).exp();
    let total = estimate.with_total_pressure(total_pressure)?;
    Ok(SizedStation {
        total,
        area,
        static_state: Some(total.static_from_temperature(temperature)?),
    })
}
