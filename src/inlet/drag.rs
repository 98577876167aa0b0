//! Inlet installation drags: spillage (additive) drag with a cowl-lip suction
//! correction, boundary-layer bleed drag and bypass-door drag, the three inlet terms of
//! the installed-thrust bookkeeping `F_N,ins = F_N - D` of Wang et al. (Journal of
//! Propulsion Technology 32(3), 2011, eq. 3), each by the engineering method below.
//!
//! * Additive drag (Seddon & Goldsmith, *Intake Aerodynamics*, 2nd ed., 1999, on additive drag;
//!   Mattingly, Heiser & Pratt, *Aircraft Engine Design*, 2nd ed., 2002, on inlet drag): the axial pressure
//!   force, relative to `p0`, on the dividing streamline of the captured stream tube.
//!   - Behind the ramp shocks standing ahead of the lip (supersonic spillage), the
//!     streamline is straight in each uniform zone `j` and `D_sup = A_c sum_j (p_j - p0)
//!     dy_j` ([`super::geometry`]).
//!   - Where the terminal shock is expelled (subcritical) or in subsonic flight, the
//!     flow reaching the lip plane is subsonic. The momentum balance of the captured
//!     tube between the last ramp zone (state k, flow angle delta_k; the free stream in
//!     subsonic flight; with ramp shocks inside the cowl, above design, the compressed
//!     layer is taken as filling the lip plane) and the lip plane
//!     of projected area A_L, with the ramp pressure force held at its shock-on-lip
//!     value, gives the additional term
//!     `D_sub = W V1 cos(delta_k) - W_g V_k cos(delta_k) - (W - W_g) V0 + (p1 - p_k) A_L`
//!     with W the captured flow, W_g the flow of the tube reaching the lip through the
//!     external compression and state 1 the subsonic state of W on A_L cos(delta_k)
//!     behind a normal shock at M_k. The balance is referred to the same balance at
//!     `W = W_g` (no spillage), so that it vanishes with the spilled flow: without that,
//!     the lip-plane approximation left a residue of about 1.2 kN at the point where the
//!     bypass doors' capacity is first exceeded, a step in thrust (issue 14). In subsonic
//!     flight the reference balance is zero. In subsonic flight (k = free stream, A_L = A_c) this
//!     is the classical `D_add = W (V1 - V0) + (p1 - p0) A_c` (Sibulkin, "Theoretical
//!     and experimental investigation of additive drag", NACA report, NACA archive
//!     NID 5856).
//! * Lip suction: the subsonic flow spilled round the cowl lip recovers part of the
//!   additive drag as suction on the lip; the spillage drag is
//!   `D_spill = D_sup + K_lip D_sub`. Supersonic flow over the lip recovers nothing.
//!   `K_lip(M0)` is an engineering assumption: 0.4 up to Mach 0.8, rising smoothly
//!   (cubic smoothstep) to 1 at Mach 1.3, where the flow over a sharp lip is
//!   supersonic; sharp-lip inlets recover little of it (Fradenburgh & Wyatt, NACA
//!   TN 3004, 1953), rounded subsonic lips most of it.
//! * Bleed and bypass drag, by the momentum deficit of the dumped air (Seddon &
//!   Goldsmith on bleed and bypass systems; the method of the NASA installation code INSTAL, Kowalski &
//!   Atkins, NASA CR-159691, 1979): air taken in at V0 and exhausted overboard through
//!   a convergent exit inclined at `alpha` to the free stream,
//!   `D = W V0 - cos(alpha) [W V_e + (p_e - p0) A_e]`, the exit sonic if its total
//!   pressure allows, fully expanded to `p0` otherwise. The bleed plenum total pressure
//!   is taken as the static pressure at the throat (flush porous bleed recovers about
//!   the local wall static pressure, Slater & Saunders, NASA/TM-2008-215178); the bypass
//!   doors dump air at the engine-face total pressure. Air that cannot leave (plenum
//!   total pressure not above p0) loses all its ram momentum, `D = W V0`.

use super::{smoothstep, Inlet, InletError, InletSolution, COWL_SHOCK};
use crate::error::RangeError;
use crate::gas::shock::normal_shock;
use crate::gas::{FlowBranch, FlowStation, GasError, StaticState};

/// Default exit angle of the bleed louvres to the free stream, rad (20 deg, assumed).
pub const DEFAULT_BLEED_EXIT_ANGLE: f64 = 20.0 * std::f64::consts::PI / 180.0;
/// Default exit angle of the bypass doors to the free stream, rad (30 deg, assumed).
pub const DEFAULT_BYPASS_EXIT_ANGLE: f64 = 30.0 * std::f64::consts::PI / 180.0;

/// Lip-suction factor below this Mach number.
const SUBSONIC_LIP_SUCTION_FACTOR: f64 = 0.4;
/// Mach number range over which the lip suction fades out.
const LIP_SUCTION_FADE: (f64, f64) = (0.8, 1.3);

/// Spillage drag and its parts, N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpillageDrag {
    /// Additive drag on the dividing streamline behind the ramp shocks ahead of the lip.
    pub supersonic_additive_drag: f64,
    /// Additive drag of the subsonic spillage at the lip (before lip suction).
    pub subsonic_additive_drag: f64,
    /// Fraction of the subsonic additive drag left after lip suction.
    pub lip_suction_factor: f64,
    /// Spillage drag, `supersonic + factor * subsonic`.
    pub drag: f64,
}

/// The three inlet installation drags, N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InstallationDrag {
    /// Spillage drag.
    pub spillage: SpillageDrag,
    /// Boundary-layer bleed drag.
    pub bleed: f64,
    /// Bypass-door drag.
    pub bypass: f64,
    /// Sum of the three.
    pub total: f64,
}

/// Fraction of the subsonic additive drag not recovered by lip suction at flight Mach
/// `mach` (see the module notes).
pub fn lip_suction_factor(mach: f64) -> f64 {
    let (low, high) = LIP_SUCTION_FADE;
    SUBSONIC_LIP_SUCTION_FACTOR + (1.0 - SUBSONIC_LIP_SUCTION_FACTOR) * smoothstep(mach, low, high)
}

/// Spillage drag of `solution`, an operating point of `inlet`.
pub fn spillage_drag(inlet: &Inlet, solution: &InletSolution) -> Result<SpillageDrag, InletError> {
    let capture_area = inlet.parameters().capture_area;
    let p0 = solution.flight.ambient.pressure;
    let system = &solution.shock_system;
    let trace = &solution.capture;
    let supersonic_additive_drag: f64 = (1..=trace.lip_zone)
        .map(|zone| (system.oblique[zone - 1].state.pressure - p0) * trace.rises[zone])
        .sum::<f64>()
        * capture_area;
    let captured = solution.captured_flow;
    let reaching_lip = solution.geometric_capture_flow;
    let subsonic_spill = captured < reaching_lip
        && (solution.flight.mach <= 1.0 || solution.terminal_shock_expelled);
    let subsonic_additive_drag = if subsonic_spill {
        // The flow reaching the lip plane: the free stream in subsonic flight, the last
        // ramp zone in supersonic flight (exact with the ramp shocks on or ahead of the
        // lip; with shocks inside the cowl the compressed layer is taken as filling the
        // lip plane).
        let (lip_zone, ramps) = if solution.flight.mach <= 1.0 {
            (system.free_stream, 0)
        } else {
            (system.oblique[COWL_SHOCK - 1], COWL_SHOCK)
        };
        let flow_angle: f64 = system.deflections[..ramps].iter().sum();
        let cosine = flow_angle.cos();
        let lip_area = trace.lip_plane_height.max(f64::MIN_POSITIVE) * capture_area;
        // Momentum and pressure of `flow` on the lip plane behind a normal shock at M_k,
        // less the same flow's in the last ramp zone and the spilled rest's free-stream
        // momentum.
        let lip_balance = |flow: f64| -> Result<f64, InletError> {
            let stream = lip_zone.station.with_mass_flow(flow)?;
            let behind = if lip_zone.state.mach > 1.0 {
                normal_shock(&stream, lip_zone.state.mach)?.downstream
            } else {
                stream
            };
            let lip_state = match behind.static_from_area(lip_area * cosine, FlowBranch::Subsonic) {
                Ok(state) => state,
                Err(GasError::AreaBelowChoked { .. }) => behind.sonic_state()?,
                Err(other) => return Err(other.into()),
            };
            Ok(flow * lip_state.velocity * cosine
                - reaching_lip * lip_zone.state.velocity * cosine
                - (flow - reaching_lip) * solution.free_stream_static.velocity
                + (lip_state.pressure - lip_zone.state.pressure) * lip_area)
        };
        // Referred to the same balance without spillage (W = W_g), which is zero in
        // subsonic flight and would be zero behind the ramp shocks if the compressed layer
        // filled the lip plane exactly: the additive drag vanishes with the spilled flow.
        lip_balance(captured)? - lip_balance(reaching_lip)?
    } else {
        0.0
    };
    let factor = lip_suction_factor(solution.flight.mach);
    Ok(SpillageDrag {
        supersonic_additive_drag,
        subsonic_additive_drag,
        lip_suction_factor: factor,
        drag: supersonic_additive_drag + factor * subsonic_additive_drag,
    })
}

/// Momentum-deficit drag of `mass_flow` (kg/s) of air taken in from the free stream
/// `free_stream` (static state, pressure `p0`) and dumped overboard from a plenum at
/// total pressure `plenum_total_pressure` and total temperature of `source` through an
/// exit inclined at `exit_angle` (rad) to the free stream.
fn overboard_dump_drag(
    source: &FlowStation,
    free_stream: &StaticState,
    mass_flow: f64,
    plenum_total_pressure: f64,
    exit_angle: f64,
) -> Result<f64, InletError> {
    RangeError::check("dumped mass flow, kg/s", mass_flow, 0.0, 1e5)?;
    RangeError::check(
        "exit angle, rad",
        exit_angle,
        0.0,
        0.5 * std::f64::consts::PI,
    )?;
    let p0 = free_stream.pressure;
    let ram_drag = mass_flow * free_stream.velocity;
    if mass_flow == 0.0 || plenum_total_pressure <= p0 {
        return Ok(ram_drag);
    }
    let plenum = FlowStation::from_total_temperature(
        *source.gas(),
        mass_flow,
        plenum_total_pressure,
        source.total_temperature(),
    )?;
    let sonic = plenum.sonic_state()?;
    let exit = if sonic.pressure >= p0 {
        sonic
    } else {
        plenum.static_from_pressure(p0)?
    };
    let exit_area = exit.flow_area(mass_flow)?;
    let gross_thrust = mass_flow * exit.velocity + (exit.pressure - p0) * exit_area;
    Ok(ram_drag - exit_angle.cos() * gross_thrust)
}

/// Boundary-layer bleed drag of `solution` with the bleed exhausted at `exit_angle`
/// (rad, e.g. [`DEFAULT_BLEED_EXIT_ANGLE`]).
pub fn bleed_drag(solution: &InletSolution, exit_angle: f64) -> Result<f64, InletError> {
    overboard_dump_drag(
        &solution.free_stream,
        &solution.free_stream_static,
        solution.bleed_flow,
        solution.throat.state.pressure,
        exit_angle,
    )
}

/// Drag of `bypassed_flow` (kg/s) dumped by the bypass doors of `solution` at
/// `exit_angle` (rad, e.g. [`DEFAULT_BYPASS_EXIT_ANGLE`]).
pub fn bypass_drag(
    solution: &InletSolution,
    bypassed_flow: f64,
    exit_angle: f64,
) -> Result<f64, InletError> {
    overboard_dump_drag(
        &solution.free_stream,
        &solution.free_stream_static,
        bypassed_flow,
        solution.engine_face.total_pressure(),
        exit_angle,
    )
}

/// Spillage, bleed (at [`DEFAULT_BLEED_EXIT_ANGLE`]) and bypass (the solution's bypass
/// flow at [`DEFAULT_BYPASS_EXIT_ANGLE`]) drags of `solution`.
pub fn installation_drag(
    inlet: &Inlet,
    solution: &InletSolution,
) -> Result<InstallationDrag, InletError> {
    let spillage = spillage_drag(inlet, solution)?;
    let bleed = bleed_drag(solution, DEFAULT_BLEED_EXIT_ANGLE)?;
    let bypass = bypass_drag(solution, solution.bypass_flow, DEFAULT_BYPASS_EXIT_ANGLE)?;
    Ok(InstallationDrag {
        spillage,
        bleed,
        bypass,
        total: spillage.drag + bleed + bypass,
    })
}
