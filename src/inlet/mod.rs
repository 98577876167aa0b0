//! Variable-geometry 2-D mixed-compression inlet shared by the turbofan and the ramjet of
//! a parallel TBCC (Wang, Wang, Liu & Ma, "Numerical simulation of installed performance
//! for parallel turboramjet combined cycle engine", Journal of Propulsion Technology
//! 32(3), 2011): three external ramp shocks, one internal cowl shock and a terminal
//! normal shock, designed by the equal-strength criterion ([`design`]).
//!
//! Off-design model (one-dimensional, thermally perfect air from [`crate::gas`]):
//!
//! * Schedule: below the design Mach number the ramps and cowl are set to the
//!   equal-strength deflections of the flight Mach number (tabulated every
//!   `schedule_mach_step` from `schedule_start_mach` to the design Mach number and
//!   interpolated by the monotone piecewise cubic of Fritsch & Carlson, SIAM J. Numer.
//!   Anal. 17(2), 1980, with zero slope at the design row: C1, so that the geometry has
//!   no corners in Mach number and reaches its design setting smoothly); between Mach 1
//!   and `schedule_start_mach` the first row is faded in as `d_0 (t^2 + (2 - s) t^3
//!   (1 - t))`, `t = (M - 1)/(M_start - 1)`, `s` the row's relative slope
//!   `(M_start - 1) d_0'/d_0`: the former `t^2` start near Mach 1 (every wave attached,
//!   vanishing smoothly at Mach 1) meeting the table with its slope (the former
//!   linear table and `t^2` fade had corners at every row, the largest at the schedule
//!   start, a kink in installed thrust, issue 14); at and below Mach 1 the ramps are
//!   flat. Above the design Mach number the geometry stays at design. The hinged panels
//!   keep their design lengths and the lip is fixed ([`geometry`]), so the shocks stand
//!   ahead of the lip below design (spillage, mass-flow ratio below one) and inside the
//!   cowl above it.
//! * Recovery: `pi_total = pi_shocks * pi_d`, with `pi_d` the subsonic-diffuser and
//!   viscous factor (default 0.96: the maximum diffuser pressure ratio `pi_d,max` of an
//!   inlet embedded in the airframe, type C, technology level 4, Mattingly, *Elements of
//!   Propulsion: Gas Turbines and Rockets*, AIAA 2006, table of component figures of merit; Mattingly writes the
//!   inlet pressure ratio as `pi_d = pi_d,max eta_r` with the shock ("ram") recovery
//!   `eta_r`, the quantity that MIL-E-5007D bounds by `1 - 0.075 (M0 - 1)^1.35`).
//!   Subsonic flight has `pi_shocks = 1`; just above Mach 1 the loss of the weak waves
//!   grows like `(M0 - 1)^3`, so the recovery passes Mach 1 smoothly.
//! * Capture: free-stream flow through the capture area `rho0 V0 A_c` times the
//!   geometric mass-flow ratio of the external compression. Boundary-layer bleed takes
//!   `f_b = min(k_b (M0 - 1), f_b,max)` of the captured flow above Mach 1 (defaults
//!   `k_b = 0.015`, `f_b,max = 0.08`: 4.5 % at Mach 4; an engineering assumption of the
//!   order of the few percent of captured flow bled by mixed-compression inlets,
//!   reviewed by Maadi et al., Proc. IMechE G, 2018, doi:10.1177/0954410018793262; the
//!   6 % reached at Mach 5 is the low end of the 6-25 % throat bleed tested on an
//!   all-internal conical inlet at Mach 5, NACA, "Performance of an all-internal conical
//!   compression inlet with annular throat bleed at Mach number 5.0").
//! * Throat: the station behind the cowl shock, where the terminal shock stands at
//!   critical operation; the schedule sizes it to pass the captured flow less the bleed.
//!   In subsonic flight the collapsed ramps leave a throat of the capture area, which
//!   chokes at `rho* V* A_c` (the most the inlet supplies).
//! * Regime, from the engines' corrected-flow demand at the engine face (station 2,
//!   `W2c = W sqrt(Tt2/288.15 K) / (Pt2/101325 Pa)`): *critical* when the engines take
//!   what the inlet supplies, possibly with the bypass doors dumping the excess (up to
//!   `bypass_capacity` of the captured flow); *supercritical* when they demand more: the
//!   flow stays at the supply and the terminal shock moves into the diffuser until
//!   `Pt2 = W sqrt(Tt2/288.15)/W2c * 101325`; *subcritical* when they demand less than
//!   the bypass can absorb: the terminal shock is expelled to the lip (recovery of the
//!   ramp shocks plus a normal shock at the last ramp zone) and the excess spills. A
//!   mixed-compression inlet above `schedule_start_mach` cannot hold that: it is flagged
//!   as unstarted.
//! * Spillage or bypass, one rule at every Mach number: of the excess of supply over
//!   demand the bypass doors take the share `s(M0)` (up to their capacity) and the rest
//!   spills ahead of the lip. `s` rises as a cubic smoothstep (C1) from 0 at Mach 0.7 to
//!   1 at Mach 1 ([`BYPASS_OPENING_MACH`]). Below Mach 0.7 spillage is the cheap way to
//!   shed flow: the subsonic spillage drag is largely recovered as suction on the cowl
//!   lip, while dumped air loses its ram momentum. Through the transonic range the lip
//!   suction fades and the spillage drag rises steeply (Seddon & Goldsmith, *Intake
//!   Aerodynamics*, 2nd ed., 1999, on spillage drag and its lip suction; Fradenburgh &
//!   Wyatt, NACA TN 3004, 1953, sharp lips), so the doors take the excess over; from
//!   Mach 1 the inlet holds its terminal shock at the throat and spills only what the
//!   doors cannot take, the same subcritical operation behind a detached normal shock
//!   (at Mach 1 the ramps are flat and that shock is the free stream's, so the subsonic
//!   and supersonic spillage meet). Mass-flow ratio, spillage, bypass flow and their
//!   drags are therefore continuous through Mach 1 (the former model let no bypass flow
//!   subsonic and all of it supersonic: a 6.4 % thrust step at Mach 1, issue 14). The
//!   share is an engineering schedule of the door control, not a measured one.
//! * Capture matching: when the engines take less than the supply minus what the doors
//!   can dump, supersonic and below the design Mach number, the first ramp turns beyond
//!   its schedule (by up to 8 deg, every shock attached) until the ramp shocks standing
//!   further ahead of the lip spill the rest supersonically: the intake/engine matching
//!   of variable-ramp intakes (Seddon & Goldsmith, *Intake Aerodynamics*, on variable
//!   geometry and intake-engine matching). The inlet stays started, with its supersonic
//!   additive drag, where it would otherwise unstart. The solution remains a pure
//!   function of (flight state, geometry, demand).
//! * Restart and unstart as a continuous process: what the over-turned ramp and the doors
//!   cannot take (the residual `R`, at the critical recovery) moves the terminal shock
//!   upstream from the throat, and the throat's stability bypass takes it, its flow rising
//!   as the shock moves over it (the stability bleed that holds the terminal shock of a
//!   mixed-compression inlet inside the cowl; Seddon & Goldsmith, *Intake Aerodynamics*,
//!   on terminal-shock stability and throat bleed). Over the band `0 < R < b W_g`
//!   (`stability_bypass_band` b, default 0.05 of the flow reaching the lip: an
//!   engineering assumption of the order of throat-bleed flows; faded in as a cubic
//!   smoothstep from Mach 1, where there is no internal contraction, to
//!   `schedule_start_mach`) the shock travels `t = R/(b W_g)` of the way to the lip and
//!   the shock recovery goes from the started to the expelled value as
//!   `pi_c + (pi_e - pi_c) smoothstep(t)` (C1 at both ends); the engines take their
//!   corrected demand at that recovery and nothing spills. At `t = 1` the shock reaches
//!   the lip: beyond it the stability bypass keeps what it took there and the rest spills
//!   (subcritical, expelled; unstart above `schedule_start_mach`). Restart and unstart
//!   are therefore continuous in flight Mach number and demand (the former model jumped
//!   from the expelled shock to the started inlet where the over-turn first matched: a
//!   thrust step of 2-2.9 % near Mach 1.53-1.76 on the fast climbs of
//!   tests/tbcc_no_steps.rs, issue 14). The stability-bypass flow leaves with the bypass
//!   flow (its drag, [`drag::bypass_drag`]).

pub mod design;
pub mod drag;
pub mod geometry;

pub use design::{
    equal_strength_design, solve_shock_system, EqualStrengthDesign, ShockSystem, ShockZone,
    COWL_SHOCK, OBLIQUE_SHOCKS,
};
pub use geometry::{CaptureTrace, RampGeometry, RAMP_SHOCKS};

use crate::atmosphere::{at_geometric_altitude, AtmosphereError};
use crate::error::RangeError;
use crate::flight::FlightState;
use crate::gas::{FlowBranch, FlowStation, GasError, GasModel, StaticState};

/// Highest flight Mach number accepted.
pub const MAX_FLIGHT_MACH: f64 = 6.0;
/// Reference total pressure of corrected flow, Pa (sea-level standard).
pub const CORRECTED_FLOW_REFERENCE_PRESSURE: f64 = 101_325.0;
/// Reference total temperature of corrected flow, K (sea-level standard).
pub const CORRECTED_FLOW_REFERENCE_TEMPERATURE: f64 = 288.15;
/// Relative mismatch of demand and supply taken as critical operation.
const CRITICAL_TOLERANCE: f64 = 1e-9;
/// Flight Mach numbers between which the bypass doors take over the excess flow from
/// the spillage (see the module notes): shut below the first, fully in use from the
/// second, where the inlet holds its terminal shock.
pub const BYPASS_OPENING_MACH: (f64, f64) = (0.7, 1.0);

/// Cubic smoothstep of `x` between `low` and `high`: 0 below, 1 above, C1 between.
pub fn smoothstep(x: f64, low: f64, high: f64) -> f64 {
    let t = ((x - low) / (high - low)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Cubic Hermite interpolation at `t` in [0, 1] of an interval of width `width` with the
/// values `start`, `end` and the slopes (per unit of the interval's variable)
/// `start_slope`, `end_slope` at its ends.
pub fn cubic_hermite(
    t: f64,
    width: f64,
    (start, start_slope): (f64, f64),
    (end, end_slope): (f64, f64),
) -> f64 {
    let (t2, t3) = (t * t, t * t * t);
    (2.0 * t3 - 3.0 * t2 + 1.0) * start
        + (t3 - 2.0 * t2 + t) * width * start_slope
        + (-2.0 * t3 + 3.0 * t2) * end
        + (t3 - t2) * width * end_slope
}

/// Slopes of the monotone piecewise-cubic (Fritsch-Carlson) interpolant through
/// `points` (x increasing): the three-point slope inside, limited to three times the
/// smaller neighbouring secant and zero where the secants change sign; the one-sided
/// secant at the first point and `end_slope` at the last.
fn monotone_slopes(points: &[(f64, f64)], end_slope: f64) -> Vec<f64> {
    let secant = |i: usize| (points[i + 1].1 - points[i].1) / (points[i + 1].0 - points[i].0);
    let last = points.len() - 1;
    (0..=last)
        .map(|i| {
            if i == last {
                end_slope
            } else if i == 0 {
                secant(0)
            } else {
                let (before, after) = (secant(i - 1), secant(i));
                if before * after <= 0.0 {
                    return 0.0;
                }
                let (h0, h1) = (points[i].0 - points[i - 1].0, points[i + 1].0 - points[i].0);
                let three_point = (h1 * before + h0 * after) / (h0 + h1);
                let limit = 3.0 * before.abs().min(after.abs());
                three_point.clamp(-limit, limit)
            }
        })
        .collect()
}

/// Why an inlet solution could not be computed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum InletError {
    /// A gas-dynamics relation failed (out-of-range temperature, ...).
    #[error(transparent)]
    Gas(#[from] GasError),
    /// The atmosphere could not be evaluated.
    #[error(transparent)]
    Atmosphere(#[from] AtmosphereError),
    /// An input lies outside its valid range.
    #[error(transparent)]
    OutOfRange(#[from] RangeError),
}

/// What the engines behind the inlet ask for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EngineDemand {
    /// The engines take whatever the inlet supplies at critical operation.
    Critical,
    /// Corrected flow at the engine face (station 2), kg/s referred to 288.15 K and
    /// 101325 Pa.
    CorrectedFlow(f64),
}

/// Position of the terminal shock.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OperatingRegime {
    /// Engines demand more than the inlet captures: terminal shock downstream of the
    /// throat, extra loss.
    Supercritical,
    /// Terminal shock at the throat (bypass doors may dump an excess).
    Critical,
    /// Engines demand less than the inlet supplies and the bypass doors can absorb: the
    /// terminal shock stands upstream of the throat, inside the cowl with the stability
    /// bypass taking the excess, or expelled to the lip with the rest spilling.
    Subcritical,
}

/// Inputs of the inlet model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InletParameters {
    /// Design (shock-on-lip) Mach number. Default 4.0, the top of the subsonic-ramjet
    /// range of an HSF-class Mach 4-5 vehicle and the high-speed point of Lu Jie et al.
    /// 2019.
    pub design_mach: f64,
    /// Altitude of the design point, m (sets the design static temperature, which the
    /// thermally perfect shocks feel). Default 20 km.
    pub design_altitude: f64,
    /// Capture area A_c, m^2.
    pub capture_area: f64,
    /// Subsonic-diffuser and viscous total-pressure factor pi_d (see the module notes).
    pub subsonic_diffuser_recovery: f64,
    /// Bleed fraction of captured flow per Mach number above 1.
    pub bleed_fraction_per_mach: f64,
    /// Largest bleed fraction of captured flow.
    pub max_bleed_fraction: f64,
    /// Largest fraction of captured flow the bypass doors can dump.
    pub bypass_capacity: f64,
    /// Excess beyond the doors' capacity, as a fraction of the flow reaching the lip,
    /// that the throat's stability bypass takes while the terminal shock moves from the
    /// throat to the lip (from `schedule_start_mach`; faded in from Mach 1, see the
    /// module notes).
    pub stability_bypass_band: f64,
    /// Lowest Mach number of the equal-strength schedule table; above it a subcritical
    /// mixed-compression inlet unstarts.
    pub schedule_start_mach: f64,
    /// Mach step of the schedule table.
    pub schedule_mach_step: f64,
}

impl Default for InletParameters {
    fn default() -> InletParameters {
        InletParameters {
            design_mach: 4.0,
            design_altitude: 20_000.0,
            capture_area: 1.0,
            subsonic_diffuser_recovery: 0.96,
            bleed_fraction_per_mach: 0.015,
            max_bleed_fraction: 0.08,
            bypass_capacity: 0.10,
            stability_bypass_band: 0.05,
            schedule_start_mach: 1.5,
            schedule_mach_step: 0.25,
        }
    }
}

/// Throat (the station behind the cowl shock, ahead of the terminal shock).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Throat {
    /// Throat flow area, m^2.
    pub area: f64,
    /// Total state at the throat (mass flow: the flow entering the throat).
    pub station: FlowStation,
    /// Static state at the throat.
    pub state: StaticState,
}

/// Solution of the inlet at one flight condition and demand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InletSolution {
    /// Free-stream condition.
    pub flight: FlightState,
    /// Free-stream total state carrying the captured flow.
    pub free_stream: FlowStation,
    /// Free-stream static state.
    pub free_stream_static: StaticState,
    /// Shock system at the scheduled geometry (critical operation).
    pub shock_system: ShockSystem,
    /// Capture stream tube of the external compression.
    pub capture: CaptureTrace,
    /// Total-pressure recovery of the shock system at the operating point (including a
    /// supercritical terminal shock's extra loss or the expelled shock of subcritical
    /// operation).
    pub shock_recovery: f64,
    /// Subsonic-diffuser and viscous factor applied.
    pub subsonic_diffuser_recovery: f64,
    /// Total-pressure recovery at the engine face, Pt2/Pt0.
    pub total_pressure_recovery: f64,
    /// Free-stream flow through the capture area, rho0 V0 A_c, kg/s.
    pub capture_area_flow: f64,
    /// Flow of the free-stream tube that reaches the lip through the external
    /// compression (in subsonic flight: the capture-area flow), kg/s.
    pub geometric_capture_flow: f64,
    /// Flow entering the cowl (engines + bypass + bleed), kg/s.
    pub captured_flow: f64,
    /// Captured flow over the capture-area flow; `None` at Mach 0, where the
    /// capture-area flow is zero.
    pub mass_flow_ratio: Option<f64>,
    /// Flow spilled ahead of the lip relative to the capture-area flow, kg/s.
    pub spilled_flow: f64,
    /// Boundary-layer bleed flow, kg/s.
    pub bleed_flow: f64,
    /// Bleed flow over captured flow.
    pub bleed_fraction: f64,
    /// Flow dumped by the bypass doors and the stability bypass, kg/s.
    pub bypass_flow: f64,
    /// Flow delivered to the engines, kg/s.
    pub engine_flow: f64,
    /// Corrected flow delivered to the engines, kg/s.
    pub engine_corrected_flow: f64,
    /// Engine face (station 2).
    pub engine_face: FlowStation,
    /// Throat conditions.
    pub throat: Throat,
    /// Terminal-shock regime.
    pub regime: OperatingRegime,
    /// Whether the terminal shock is expelled ahead of the lip (subcritical operation).
    pub terminal_shock_expelled: bool,
    /// Whether a mixed-compression inlet is unstarted (subcritical above
    /// `schedule_start_mach`): the demand cannot be held with a started inlet.
    pub unstart: bool,
}

/// The inlet: gas model, parameters, equal-strength design, geometry and schedule.
#[derive(Debug, Clone, PartialEq)]
pub struct Inlet {
    gas_model: GasModel,
    parameters: InletParameters,
    design: EqualStrengthDesign,
    geometry: RampGeometry,
    /// Schedule rows: Mach number, the equal-strength deflections there and their Mach
    /// slopes (of the monotone cubic through the rows).
    schedule: Vec<ScheduleRow>,
}

/// Design-point free stream of `parameters` at Mach `mach`.
fn design_free_stream(
    gas_model: &GasModel,
    parameters: &InletParameters,
    mach: f64,
) -> Result<FlowStation, InletError> {
    let air = at_geometric_altitude(parameters.design_altitude, 0.0)?;
    Ok(FlowStation::from_static(
        gas_model.air(),
        1.0,
        air.pressure,
        air.temperature,
        mach,
    )?)
}

impl Inlet {
    /// Designs the inlet for `parameters` with the air of `gas_model` (normally
    /// [`GasModel::thermally_perfect_jet_a`]) and builds its schedule.
    pub fn new(gas_model: GasModel, parameters: InletParameters) -> Result<Inlet, InletError> {
        let p = &parameters;
        RangeError::check("capture area, m^2", p.capture_area, 1e-6, 1e4)?;
        RangeError::check(
            "subsonic-diffuser recovery",
            p.subsonic_diffuser_recovery,
            0.5,
            1.0,
        )?;
        RangeError::check(
            "bleed fraction per Mach number",
            p.bleed_fraction_per_mach,
            0.0,
            0.2,
        )?;
        RangeError::check("maximum bleed fraction", p.max_bleed_fraction, 0.0, 0.3)?;
        RangeError::check("bypass capacity", p.bypass_capacity, 0.0, 0.5)?;
        RangeError::check("stability-bypass band", p.stability_bypass_band, 0.0, 0.2)?;
        RangeError::check(
            "schedule start Mach number",
            p.schedule_start_mach,
            1.1,
            3.0,
        )?;
        RangeError::check(
            "design Mach number",
            p.design_mach,
            p.schedule_start_mach,
            MAX_FLIGHT_MACH,
        )?;
        RangeError::check("schedule Mach step", p.schedule_mach_step, 0.05, 1.0)?;
        let design = equal_strength_design(
            &design_free_stream(&gas_model, p, p.design_mach)?,
            p.design_mach,
        )?;
        let wave_angles = ramp_wave_angles(&design.shock_system);
        let geometry = RampGeometry::shock_on_lip(&design.deflections, &wave_angles);
        let mut schedule = Vec::new();
        let mut mach = p.schedule_start_mach;
        while mach < p.design_mach - 1e-9 {
            let row = equal_strength_design(&design_free_stream(&gas_model, p, mach)?, mach)?;
            schedule.push((mach, row.deflections));
            mach += p.schedule_mach_step;
        }
        schedule.push((p.design_mach, design.deflections));
        let schedule = schedule_rows(&schedule);
        Ok(Inlet {
            gas_model,
            parameters,
            design,
            geometry,
            schedule,
        })
    }

    /// The default inlet: thermally perfect air, [`InletParameters::default`].
    pub fn default_thermally_perfect() -> Result<Inlet, InletError> {
        Inlet::new(
            GasModel::thermally_perfect_jet_a(),
            InletParameters::default(),
        )
    }

    /// Parameters of this inlet.
    pub fn parameters(&self) -> &InletParameters {
        &self.parameters
    }

    /// Equal-strength design point.
    pub fn design(&self) -> &EqualStrengthDesign {
        &self.design
    }

    /// Ramp and cowl geometry.
    pub fn geometry(&self) -> &RampGeometry {
        &self.geometry
    }

    /// Scheduled deflections of the three ramp shocks and the cowl shock at flight Mach
    /// `mach`, rad (see the module notes).
    pub fn scheduled_deflections(&self, mach: f64) -> [f64; OBLIQUE_SHOCKS] {
        let first = &self.schedule[0];
        if mach <= 1.0 {
            return [0.0; OBLIQUE_SHOCKS];
        }
        if mach < first.mach {
            // The fade t^2 + (2 - s) t^3 (1 - t): zero value and slope at Mach 1, the first
            // row's value and slope (s, relative) at its Mach number.
            let width = first.mach - 1.0;
            let t = (mach - 1.0) / width;
            let mut deflections = first.deflections;
            for (deflection, slope) in deflections.iter_mut().zip(first.slopes) {
                if *deflection > 0.0 {
                    let relative_slope = width * slope / *deflection;
                    *deflection *= t * t + (2.0 - relative_slope) * t * t * t * (1.0 - t);
                }
            }
            return deflections;
        }
        let upper = self
            .schedule
            .iter()
            .position(|row| row.mach >= mach)
            .unwrap_or(self.schedule.len() - 1);
        if upper == 0 {
            return first.deflections;
        }
        let (low, high) = (&self.schedule[upper - 1], &self.schedule[upper]);
        let width = high.mach - low.mach;
        let t = ((mach - low.mach) / width).clamp(0.0, 1.0);
        let mut deflections = [0.0; OBLIQUE_SHOCKS];
        for (i, deflection) in deflections.iter_mut().enumerate() {
            *deflection = cubic_hermite(
                t,
                width,
                (low.deflections[i], low.slopes[i]),
                (high.deflections[i], high.slopes[i]),
            );
        }
        deflections
    }

    /// Bleed fraction of captured flow at flight Mach `mach`.
    pub fn bleed_fraction(&self, mach: f64) -> f64 {
        let p = &self.parameters;
        if mach.is_nan() || mach <= 1.0 {
            return 0.0;
        }
        (p.bleed_fraction_per_mach * (mach - 1.0)).min(p.max_bleed_fraction)
    }

    /// Share of the excess of supply over demand that the bypass doors take (up to
    /// their capacity) at flight Mach `mach`; the rest spills ahead of the lip (see the
    /// module notes).
    pub fn bypass_share(&self, mach: f64) -> f64 {
        let (low, high) = BYPASS_OPENING_MACH;
        smoothstep(mach, low, high)
    }

    /// Stability-bypass band at flight Mach `mach`, as a fraction of the flow reaching the
    /// lip: none in subsonic flight, faded in (cubic smoothstep) from Mach 1 to
    /// `schedule_start_mach` with the internal contraction (see the module notes).
    pub fn stability_bypass_band(&self, mach: f64) -> f64 {
        let p = &self.parameters;
        p.stability_bypass_band * smoothstep(mach, 1.0, p.schedule_start_mach)
    }

    /// Solves the inlet at `flight` for the engines' `demand`.
    pub fn solve(
        &self,
        flight: &FlightState,
        demand: EngineDemand,
    ) -> Result<InletSolution, InletError> {
        let flight = *flight;
        RangeError::check("flight Mach number", flight.mach, 0.0, MAX_FLIGHT_MACH)?;
        RangeError::check(
            "static temperature, K",
            flight.ambient.temperature,
            1.0,
            1e4,
        )?;
        RangeError::check("static pressure, Pa", flight.ambient.pressure, 1e-3, 1e7)?;
        if let EngineDemand::CorrectedFlow(corrected) = demand {
            RangeError::check("engine corrected-flow demand, kg/s", corrected, 0.0, 1e5)?;
        }
        let p = &self.parameters;
        let mach = flight.mach;
        let unit_stream = self.unit_stream(&flight)?;
        let free_stream_static = unit_stream.static_from_mach(mach)?;
        let capture_area_flow = free_stream_static.mass_flux * p.capture_area;
        let pi_d = p.subsonic_diffuser_recovery;
        let bleed_fraction = self.bleed_fraction(mach);
        let supersonic = mach > 1.0;
        let pt0 = unit_stream.total_pressure();
        let tt0 = unit_stream.total_temperature();
        let corrected_per_physical =
            (tt0 / CORRECTED_FLOW_REFERENCE_TEMPERATURE).sqrt() * CORRECTED_FLOW_REFERENCE_PRESSURE;
        // Physical flow the engines take at engine-face total pressure `pt2`.
        let demanded_flow = |corrected: f64, pt2: f64| corrected * pt2 / corrected_per_physical;
        let scheduled = self.scheduled_deflections(mach);
        let compress = |deflections: &[f64; OBLIQUE_SHOCKS]| {
            self.compression(
                &unit_stream,
                mach,
                capture_area_flow,
                bleed_fraction,
                deflections,
            )
        };
        let mut compression = compress(&scheduled)?;
        // Matching below the design Mach number only, where the ramp shocks stand ahead
        // of the lip and the capture trace is exact.
        let matching = supersonic && mach < p.design_mach;
        if let (EngineDemand::CorrectedFlow(corrected), true) = (demand, matching) {
            // Supply the doors cannot dump when the engines take their demand.
            let undumpable = |c: &Compression| {
                c.supply
                    - p.bypass_capacity * c.geometric_capture_flow
                    - demanded_flow(corrected, c.shock_system.recovery * pi_d * pt0)
            };
            if undumpable(&compression) > CRITICAL_TOLERANCE * compression.supply {
                compression = overturned_first_ramp(compression, &scheduled, compress, undumpable)?;
            }
        }
        let Compression {
            shock_system,
            capture,
            geometric_capture_flow,
            supply,
            throat_area,
        } = compression;
        let critical_shock_recovery = shock_system.recovery;

        let mut operating = Operating {
            regime: OperatingRegime::Critical,
            shock_recovery: critical_shock_recovery,
            engine_flow: supply,
            bypass_flow: 0.0,
            expelled: false,
        };
        if let EngineDemand::CorrectedFlow(corrected) = demand {
            let critical_pt2 = critical_shock_recovery * pi_d * pt0;
            let wanted = demanded_flow(corrected, critical_pt2);
            let bypass_limit = p.bypass_capacity * geometric_capture_flow;
            let share = self.bypass_share(mach);
            // The doors take their share of the excess, up to their capacity.
            let bypassed = |engine_flow: f64| (share * (supply - engine_flow)).min(bypass_limit);
            if wanted > supply * (1.0 + CRITICAL_TOLERANCE) {
                let pt2 = supply * corrected_per_physical / corrected;
                operating.regime = OperatingRegime::Supercritical;
                operating.shock_recovery = pt2 / (pi_d * pt0);
            } else if supply - wanted - bypassed(wanted) <= CRITICAL_TOLERANCE * supply {
                operating.engine_flow = wanted;
                operating.bypass_flow = (supply - wanted).max(0.0);
            } else if supersonic {
                // The excess the doors cannot take, at the critical recovery, and how far
                // the terminal shock has moved from the throat (0) to the lip (1).
                let residual = supply - wanted - bypass_limit;
                let band = self.stability_bypass_band(mach) * geometric_capture_flow;
                let travel = if residual < band {
                    residual / band
                } else {
                    1.0
                };
                let expelled_recovery = shock_system.expelled_shock_recovery()?;
                operating.regime = OperatingRegime::Subcritical;
                operating.shock_recovery = critical_shock_recovery
                    + (expelled_recovery - critical_shock_recovery) * smoothstep(travel, 0.0, 1.0);
                operating.engine_flow =
                    demanded_flow(corrected, operating.shock_recovery * pi_d * pt0);
                // The stability bypass takes the rest of the excess until the shock reaches
                // the lip; from there on what it took at the lip stays and the rest spills.
                let stability_bypass = if travel < 1.0 {
                    supply - operating.engine_flow - bypass_limit
                } else if band > 0.0 {
                    band + wanted - operating.engine_flow
                } else {
                    0.0
                };
                operating.bypass_flow = (bypass_limit + stability_bypass).max(0.0);
                operating.expelled = travel >= 1.0;
            } else {
                operating.regime = OperatingRegime::Subcritical;
                operating.engine_flow = wanted;
                operating.bypass_flow = bypassed(wanted);
            }
        }
        let captured_flow =
            (operating.engine_flow + operating.bypass_flow) / (1.0 - bleed_fraction);
        let bleed_flow = captured_flow * bleed_fraction;
        let total_pressure_recovery = operating.shock_recovery * pi_d;
        let free_stream = unit_stream.with_mass_flow(captured_flow)?;
        let engine_face = FlowStation::from_total_temperature(
            self.gas_model.air(),
            operating.engine_flow,
            total_pressure_recovery * pt0,
            tt0,
        )?;
        let throat = self.throat(&shock_system, captured_flow - bleed_flow, throat_area)?;
        Ok(InletSolution {
            flight,
            free_stream,
            free_stream_static,
            shock_system,
            capture,
            shock_recovery: operating.shock_recovery,
            subsonic_diffuser_recovery: pi_d,
            total_pressure_recovery,
            capture_area_flow,
            geometric_capture_flow,
            captured_flow,
            mass_flow_ratio: (capture_area_flow > 0.0).then(|| captured_flow / capture_area_flow),
            spilled_flow: (capture_area_flow - captured_flow).max(0.0),
            bleed_flow,
            bleed_fraction,
            bypass_flow: operating.bypass_flow,
            engine_flow: operating.engine_flow,
            engine_corrected_flow: operating.engine_flow * corrected_per_physical
                / engine_face.total_pressure(),
            engine_face,
            throat,
            regime: operating.regime,
            terminal_shock_expelled: operating.expelled,
            unstart: operating.expelled && mach >= p.schedule_start_mach,
        })
    }

    /// The free stream of `flight` carrying 1 kg/s.
    fn unit_stream(&self, flight: &FlightState) -> Result<FlowStation, InletError> {
        Ok(FlowStation::from_static(
            self.gas_model.air(),
            1.0,
            flight.ambient.pressure,
            flight.ambient.temperature,
            flight.mach,
        )?)
    }

    /// The external compression at `deflections` in the free stream `unit_stream` at
    /// Mach `mach`: shock system, capture, the flow reaching the lip, the supply at
    /// critical operation and the throat area that passes it.
    fn compression(
        &self,
        unit_stream: &FlowStation,
        mach: f64,
        capture_area_flow: f64,
        bleed_fraction: f64,
        deflections: &[f64; OBLIQUE_SHOCKS],
    ) -> Result<Compression, InletError> {
        let shock_system = solve_shock_system(unit_stream, mach, deflections)?;
        let capture = self
            .geometry
            .trace(deflections, &ramp_wave_angles(&shock_system));
        if mach > 1.0 {
            let geometric = capture.mass_flow_ratio * capture_area_flow;
            let supply = geometric * (1.0 - bleed_fraction);
            let throat_area = shock_system.oblique[COWL_SHOCK].state.flow_area(supply)?;
            Ok(Compression {
                shock_system,
                capture,
                geometric_capture_flow: geometric,
                supply,
                throat_area,
            })
        } else {
            let area = self.parameters.capture_area;
            Ok(Compression {
                shock_system,
                capture,
                geometric_capture_flow: capture_area_flow,
                supply: unit_stream.choked_mass_flux()? * area,
                throat_area: area,
            })
        }
    }

    /// Throat conditions: behind the cowl shock in supersonic flight, on the subsonic
    /// branch of the throat area in subsonic flight.
    fn throat(
        &self,
        shock_system: &ShockSystem,
        mass_flow: f64,
        area: f64,
    ) -> Result<Throat, InletError> {
        let zone = shock_system.oblique[COWL_SHOCK];
        let station = zone.station.with_mass_flow(mass_flow)?;
        let state = if zone.state.mach > 1.0 {
            zone.state
        } else {
            match station.static_from_area(area, FlowBranch::Subsonic) {
                Ok(state) => state,
                Err(GasError::AreaBelowChoked { .. }) => station.sonic_state()?,
                Err(other) => return Err(other.into()),
            }
        };
        Ok(Throat {
            area,
            station,
            state,
        })
    }
}

/// One row of the ramp schedule.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ScheduleRow {
    mach: f64,
    /// Equal-strength deflections at `mach`, rad.
    deflections: [f64; OBLIQUE_SHOCKS],
    /// Their Mach-number slopes, rad.
    slopes: [f64; OBLIQUE_SHOCKS],
}

/// The schedule rows of the equal-strength `rows` (Mach number, deflections) with the
/// slopes of each deflection's monotone cubic through them, zero at the design row (the
/// last), where the panels reach the design geometry they keep above it.
fn schedule_rows(rows: &[(f64, [f64; OBLIQUE_SHOCKS])]) -> Vec<ScheduleRow> {
    let mut schedule: Vec<ScheduleRow> = rows
        .iter()
        .map(|&(mach, deflections)| ScheduleRow {
            mach,
            deflections,
            slopes: [0.0; OBLIQUE_SHOCKS],
        })
        .collect();
    if rows.len() < 2 {
        return schedule;
    }
    for shock in 0..OBLIQUE_SHOCKS {
        let points: Vec<(f64, f64)> = rows.iter().map(|(m, d)| (*m, d[shock])).collect();
        for (row, slope) in schedule.iter_mut().zip(monotone_slopes(&points, 0.0)) {
            row.slopes[shock] = slope;
        }
    }
    schedule
}

/// The external compression at one set of deflections.
struct Compression {
    shock_system: ShockSystem,
    capture: CaptureTrace,
    /// Flow of the free-stream tube that reaches the lip, kg/s.
    geometric_capture_flow: f64,
    /// Flow delivered at critical operation (captured less bleed), kg/s.
    supply: f64,
    /// Throat area that passes the supply, m^2.
    throat_area: f64,
}

/// Largest extra deflection of the first ramp for matching the capture to the engines,
/// rad (8 deg, assumed actuator travel; the shocks' attachment limits it first at low
/// supersonic Mach numbers).
const MAX_FIRST_RAMP_OVERTURN: f64 = 8.0 * std::f64::consts::PI / 180.0;
/// Width of the over-turn's bracket at which it ends (its fraction to 2^-40).
const OVERTURN_FRACTION_TOLERANCE: f64 = 1.0 / (1u64 << 40) as f64;
/// Most compressions the over-turn's root search evaluates.
const MAX_OVERTURN_EVALUATIONS: usize = 60;

/// Whether every oblique shock of `compression` is attached and the dividing streamline
/// starts in the free stream above the ramp tip.
fn attached(compression: &Compression) -> bool {
    first_unattached_shock(&compression.shock_system).is_none()
        && compression.capture.mass_flow_ratio > 0.0
}

/// The first oblique shock of `system`, in the order of the stream, that is not an attached
/// wave: detached (a normal shock) or with a subsonic stream ahead of it.
fn first_unattached_shock(system: &ShockSystem) -> Option<usize> {
    system
        .oblique
        .iter()
        .position(|zone| !(zone.wave_angle > 0.0 && zone.wave_angle < 0.5 * std::f64::consts::PI))
}

/// Attachment margin of oblique shock `shock` of `system`: its upstream stream's maximum
/// deflection less its deflection, rad (negative where it detaches; the maximum is taken as
/// 0 ahead of a subsonic stream, its value at Mach 1).
fn attachment_margin(system: &ShockSystem, shock: usize) -> Result<f64, InletError> {
    let upstream = if shock == 0 {
        system.free_stream
    } else {
        system.oblique[shock - 1]
    };
    let max_deflection = if upstream.state.mach > 1.0 {
        crate::gas::shock::max_deflection(&upstream.station, upstream.state.mach)?.deflection
    } else {
        0.0
    };
    Ok(max_deflection - system.deflections[shock])
}

/// The over-turn's guide to its attachment limit at a compression where a shock is not
/// attached: the cowl shock's attachment margin (< 0) where the cowl shock is the one that
/// fails, else its lowest value, minus its deflection (every stream behind the failing
/// shock being subsonic); `None` when every shock is attached (the capture misses the ramp
/// tip). The margin falls smoothly and monotonically as the first ramp turns further
/// (each stream ahead of the cowl slows), so a regula-falsi search on it locates the
/// limit in a few compressions where bisecting attached/detached took 41.
fn cowl_guide(system: &ShockSystem) -> Result<Option<f64>, InletError> {
    Ok(match first_unattached_shock(system) {
        Some(COWL_SHOCK) => Some(attachment_margin(system, COWL_SHOCK)?),
        Some(_) => Some(-system.deflections[COWL_SHOCK]),
        None => None,
    })
}

/// The Illinois regula-falsi point (Dowell & Jarratt 1971) of the bracket `low`, `high`
/// with the values `at_low`, `at_high` of opposite signs, or its midpoint where the secant
/// leaves it.
fn falsi_or_middle((low, at_low): (f64, f64), (high, at_high): (f64, f64)) -> f64 {
    let falsi = (low * at_high - high * at_low) / (at_high - at_low);
    if falsi > low && falsi < high {
        falsi
    } else {
        0.5 * (low + high)
    }
}

/// The upper end of the over-turn's bracket.
#[derive(Clone, Copy)]
enum UpperEnd {
    /// Attached: the supply it leaves undumpable (<= 0).
    Matched(f64),
    /// A shock is not attached there: the cowl guide ([`cowl_guide`]), if known.
    Unattached(Option<f64>),
}

/// Which end of the over-turn's bracket a step moved.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Move {
    /// The lower end, to an attached fraction still short.
    Low,
    /// The upper end, to an attached fraction that meets the demand.
    Matched,
    /// The upper end, to a fraction where a shock is not attached.
    Unattached,
}

/// Matches the capture to a demand the bypass doors cannot make up: the first ramp turns
/// beyond its schedule `scheduled` (by up to [`MAX_FIRST_RAMP_OVERTURN`], every ramp
/// and cowl shock attached: a detaching shock would turn into a normal one at once) until
/// `undumpable` (the supply the doors cannot take, kg/s) vanishes; when it cannot, the
/// largest attached over-turn. `scheduled_compression` is the compression at the
/// schedule, `compress` the compression at given deflections.
///
/// The first ramp's own attachment limit is known without a compression (its margin is
/// linear in the over-turn), and behind it every stream is subsonic. The full over-turn is
/// tried first when it lies within that limit: attached and still short, it is the answer.
/// Else the root is bracketed between a fraction that leaves supply undumpable and one
/// that does not or has a shock that is not attached. While the upper end is attached the
/// next fraction is the Illinois regula-falsi point of the undumpable supply; while it is
/// not, the Illinois point of the cowl guide ([`cowl_guide`]; on the default climbs every
/// over-turn at its limit ends at the cowl shock), the midpoint when no guide is known. It
/// ends at the bracket width [`OVERTURN_FRACTION_TOLERANCE`] or at a matched compression
/// whose undumpable supply is within [`CRITICAL_TOLERANCE`] times 1e-3 of the supply
/// (issue 17).
fn overturned_first_ramp(
    scheduled_compression: Compression,
    scheduled: &[f64; OBLIQUE_SHOCKS],
    compress: impl Fn(&[f64; OBLIQUE_SHOCKS]) -> Result<Compression, InletError>,
    undumpable: impl Fn(&Compression) -> f64,
) -> Result<Compression, InletError> {
    let at = |fraction: f64| {
        let mut deflections = *scheduled;
        deflections[0] += fraction * MAX_FIRST_RAMP_OVERTURN;
        compress(&deflections)
    };
    // The upper end's state at `compression`.
    let upper_end = |compression: &Compression| -> Result<UpperEnd, InletError> {
        if attached(compression) {
            Ok(UpperEnd::Matched(undumpable(compression)))
        } else {
            Ok(UpperEnd::Unattached(cowl_guide(&compression.shock_system)?))
        }
    };
    let tolerance = 1e-3 * CRITICAL_TOLERANCE * scheduled_compression.supply;
    let first_ramp_limit =
        attachment_margin(&scheduled_compression.shock_system, 0)? / MAX_FIRST_RAMP_OVERTURN;
    // The lower end (attached, supply left undumpable) with its value and its cowl
    // margin (computed when needed).
    let (mut low, mut at_low) = (0.0, undumpable(&scheduled_compression));
    let mut low_margin = None;
    let mut short = scheduled_compression;
    let mut matched = None;
    let (mut high, mut upper) = if first_ramp_limit < 1.0 {
        (
            first_ramp_limit,
            UpperEnd::Unattached(Some(-scheduled[COWL_SHOCK])),
        )
    } else {
        let full = at(1.0)?;
        let upper = upper_end(&full)?;
        match upper {
            // The full over-turn attached and still short: the answer.
            UpperEnd::Matched(value) if value > 0.0 => return Ok(full),
            UpperEnd::Matched(_) => matched = Some(full),
            UpperEnd::Unattached(_) => {}
        }
        (1.0, upper)
    };
    // The end the last step moved: Illinois halves the value of an end kept twice.
    let mut last_move = None;
    for _ in 0..MAX_OVERTURN_EVALUATIONS {
        if high - low <= OVERTURN_FRACTION_TOLERANCE {
            break;
        }
        let next = match upper {
            UpperEnd::Matched(at_high) => falsi_or_middle((low, at_low), (high, at_high)),
            UpperEnd::Unattached(Some(at_high)) => {
                let margin = match low_margin {
                    Some(margin) => margin,
                    None => attachment_margin(&short.shock_system, COWL_SHOCK)?,
                };
                low_margin = Some(margin);
                falsi_or_middle((low, margin), (high, at_high))
            }
            UpperEnd::Unattached(None) => 0.5 * (low + high),
        };
        let compression = at(next)?;
        let end = upper_end(&compression)?;
        let this_move = match end {
            UpperEnd::Matched(value) if value > 0.0 => {
                (low, at_low) = (next, value);
                short = compression;
                low_margin = None;
                if last_move == Some(Move::Low) {
                    upper = halved(upper);
                }
                Move::Low
            }
            UpperEnd::Matched(value) => {
                matched = Some(compression);
                if value >= -tolerance {
                    break;
                }
                if last_move == Some(Move::Matched) {
                    at_low *= 0.5;
                }
                Move::Matched
            }
            UpperEnd::Unattached(_) => {
                if last_move == Some(Move::Unattached) {
                    low_margin = low_margin.map(|margin| 0.5 * margin);
                }
                Move::Unattached
            }
        };
        if this_move != Move::Low {
            (high, upper) = (next, end);
        }
        last_move = Some(this_move);
    }
    Ok(matched.unwrap_or(short))
}

/// `end` with its value halved (the Illinois step on a kept end).
fn halved(end: UpperEnd) -> UpperEnd {
    match end {
        UpperEnd::Matched(value) => UpperEnd::Matched(0.5 * value),
        UpperEnd::Unattached(margin) => UpperEnd::Unattached(margin.map(|margin| 0.5 * margin)),
    }
}

/// Operating point of the terminal shock and flow split.
struct Operating {
    regime: OperatingRegime,
    shock_recovery: f64,
    engine_flow: f64,
    bypass_flow: f64,
    expelled: bool,
}

/// Wave angles of the three ramp shocks of a solved system.
fn ramp_wave_angles(system: &ShockSystem) -> [f64; RAMP_SHOCKS] {
    let mut angles = [0.0; RAMP_SHOCKS];
    for (angle, zone) in angles.iter_mut().zip(&system.oblique) {
        *angle = zone.wave_angle;
    }
    angles
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Over the family of supersonic flight Mach numbers below design, altitudes and spill
    /// demands, the over-turn is attached, and where it stops short of the demand below the
    /// full 8 deg it lies within the bracket tolerance of the attachment limit that bisecting
    /// the attached test 50 times finds (what the cowl guide replaced).
    #[test]
    fn an_overturn_short_of_its_demand_stops_at_the_bisected_attachment_limit() {
        let inlet = Inlet::default_thermally_perfect().unwrap();
        let (mut limits, mut worst) = (0, 0.0_f64);
        for altitude in [5e3, 10e3, 15e3, 20e3, 25e3] {
            for mach in (0..=59).map(|i| 1.02 + 0.05 * f64::from(i)) {
                let flight = FlightState::new(mach, altitude, 0.0).unwrap();
                let critical = inlet.solve(&flight, EngineDemand::Critical).unwrap();
                let air = inlet.unit_stream(&flight).unwrap();
                let capture_area_flow =
                    air.static_from_mach(mach).unwrap().mass_flux * inlet.parameters.capture_area;
                let scheduled = inlet.scheduled_deflections(mach);
                let at = |fraction: f64| {
                    let mut deflections = scheduled;
                    deflections[0] += fraction * MAX_FIRST_RAMP_OVERTURN;
                    inlet
                        .compression(
                            &air,
                            mach,
                            capture_area_flow,
                            inlet.bleed_fraction(mach),
                            &deflections,
                        )
                        .unwrap()
                };
                let (mut attached_end, mut unattached_end) = (0.0, 1.0);
                if attached(&at(1.0)) {
                    continue;
                }
                for _ in 0..50 {
                    let middle = 0.5 * (attached_end + unattached_end);
                    if attached(&at(middle)) {
                        attached_end = middle;
                    } else {
                        unattached_end = middle;
                    }
                }
                let corrected_per_physical =
                    (air.total_temperature() / CORRECTED_FLOW_REFERENCE_TEMPERATURE).sqrt()
                        * CORRECTED_FLOW_REFERENCE_PRESSURE;
                for factor in [0.3, 0.5, 0.7, 0.85] {
                    let corrected = factor * critical.engine_corrected_flow;
                    let solution = inlet
                        .solve(&flight, EngineDemand::CorrectedFlow(corrected))
                        .unwrap();
                    let fraction = (solution.shock_system.deflections[0] - scheduled[0])
                        / MAX_FIRST_RAMP_OVERTURN;
                    let compression = at(fraction);
                    assert!(attached(&compression), "M {mach} {altitude} m x{factor}");
                    let undumpable = compression.supply
                        - inlet.parameters.bypass_capacity * compression.geometric_capture_flow
                        - corrected
                            * compression.shock_system.recovery
                            * inlet.parameters.subsonic_diffuser_recovery
                            * air.total_pressure()
                            / corrected_per_physical;
                    if fraction > 0.0 && undumpable > 1e-9 * compression.supply {
                        limits += 1;
                        let distance = (fraction - attached_end).abs();
                        worst = worst.max(distance);
                        assert!(
                            distance <= 2.0 * OVERTURN_FRACTION_TOLERANCE,
                            "M {mach} {altitude} m x{factor}: {fraction} against {attached_end}"
                        );
                    }
                }
            }
        }
        println!("{limits} over-turns at their limit; worst distance {worst:e}");
        assert!(limits > 100, "{limits}");
    }
}
