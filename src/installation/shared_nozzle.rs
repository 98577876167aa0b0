//! Shared divergent nozzle section of the parallel TBCC (Wang et al., Journal of
//! Propulsion Technology 32(3), 2011: the turbofan's fixed convergent-divergent nozzle
//! and the ramjet's variable one share the divergent part; the two exhausts mix there
//! and leave through one exit).
//!
//! Each stream arrives at its own throat (area A8_i, the end of its convergent part):
//! sonic when its flow equals the throat's choked flow, else subsonic on that area.
//!
//! **Mixing assumption: constant-pressure mixing at the shared throat plane.** The
//! streams meet at the static pressure `p_m = min_i p8_i` (the lower throat pressure;
//! the other stream expands isentropically to it as it leaves its splitter, so the
//! pressures match across the slip line, as the constant-pressure mixing of ejector
//! theory assumes: Keenan, Neumann & Lustwerk, "An investigation of ejector design by
//! analysis and experiment", J. Applied Mechanics 17, 1950; Shapiro, *The Dynamics and
//! Thermodynamics of Compressible Fluid Flow*, 1953, vol. 1, ejector analysis) and mix
//! fully, adiabatically, without wall friction, at that pressure:
//!
//! ```text
//! mass      W_m = sum W_i                     (composition merged: crate::cycle::merge)
//! energy    W_m ht_m = sum W_i ht_i
//! momentum  W_m V_m = sum W_i V_i             (constant pressure: no net pressure force)
//! state     h(T_m) = ht_m - V_m^2/2,  p = p_m,  merged composition
//! ```
//!
//! The mixing loss is the entropy rise of this mixing (`pt_m` follows from `s0`). The
//! mixed stream then expands isentropically through the rest of the divergent section
//! ([`crate::gas::Nozzle`]) from its own sonic area `A*_m` (its effective throat) to the
//! shared exit A9, set like the ramjet's variable nozzle for full expansion to ambient
//! pressure, bounded above by a largest area ratio A9/A*_m and the largest geometric exit
//! area, below by the stream area at the mixing plane (the section does not converge).
//! With one stream flowing the mixing is the identity (`p_m = p8`, `A*_m = A8` for a
//! choked throat) and the result is that stream's own nozzle of throat A8 and exit A9.
//!
//! Chemistry: each stream's throat state and its expansion to p_m, and the mixed stream's
//! expansion (its sonic area, the full-expansion area and the nozzle), follow the gas
//! model's chemistry, with shifting equilibrium when that is equilibrium
//! ([`crate::gas::Isentrope`]: the throat areas the turbofan sizes that way are then
//! choked exactly). The mixing itself: frozen, on the frozen merged gas (each stream's
//! frozen enthalpy); equilibrium, on the streams' sensible enthalpies (one scale for
//! frozen and equilibrium stations, [`crate::gas::FlowStation`]) with the mixed static
//! state in equilibrium at `p_m` (the table's HP inverse) and `pt_m` its isentropic
//! stagnation with shifting equilibrium: the mixed station carries equilibrium chemistry
//! (one stream: the stream itself).

use super::InstallationError;
use crate::cycle::merge::merged_gas;
use crate::error::RangeError;
use crate::gas::equilibrium::sensible;
use crate::gas::{
    Chemistry, FlowBranch, FlowStation, GasError, GasModel, Isentrope, Nozzle, NozzleSolution,
    StaticState,
};

/// Relative excess of flow over the choked flow of a throat still taken as choked.
const CHOKED_TOLERANCE: f64 = 1e-9;

/// One exhaust stream at its own throat.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NozzleStream {
    /// Total state and flow at the throat's entry.
    pub station: FlowStation,
    /// The stream's own throat area A8, m^2.
    pub throat_area: f64,
}

/// Geometry and figures of the shared section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SharedNozzleParameters {
    /// Largest geometric exit area A9, m^2 (also the nozzle-base reference area).
    pub max_exit_area: f64,
    /// Largest exit area over the mixed stream's sonic area.
    pub max_area_ratio: f64,
    /// Gross thrust coefficient Cfg.
    pub gross_thrust_coefficient: f64,
}

/// The shared divergent section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SharedNozzle {
    gas_model: GasModel,
    parameters: SharedNozzleParameters,
}

/// Solution of the shared section at one operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SharedNozzleSolution {
    /// Mixing static pressure p_m, Pa.
    pub mixing_pressure: f64,
    /// Turbofan stream at the mixing plane (None without turbofan flow).
    pub turbofan_at_mixing: Option<StaticState>,
    /// Ramjet stream at the mixing plane (None without ramjet flow).
    pub ramjet_at_mixing: Option<StaticState>,
    /// Sum of the stream areas at the mixing plane, m^2.
    pub inflow_area: f64,
    /// Mixed-out total state.
    pub mixed: FlowStation,
    /// Mixed-out static state at p_m.
    pub mixed_static: StaticState,
    /// Area of the mixed-out stream at p_m, m^2.
    pub mixed_area: f64,
    /// Sonic area of the mixed stream (effective throat), m^2.
    pub effective_throat_area: f64,
    /// Exit area A9, m^2.
    pub exit_area: f64,
    /// Expansion of the mixed stream to the exit.
    pub nozzle: NozzleSolution,
}

impl SharedNozzle {
    /// Shared section with `parameters`; `gas_model` merges the compositions.
    pub fn new(
        gas_model: GasModel,
        parameters: SharedNozzleParameters,
    ) -> Result<SharedNozzle, InstallationError> {
        let p = &parameters;
        RangeError::check(
            "shared nozzle largest exit area, m^2",
            p.max_exit_area,
            1e-6,
            1e4,
        )?;
        RangeError::check(
            "shared nozzle largest area ratio",
            p.max_area_ratio,
            1.0,
            100.0,
        )?;
        RangeError::check(
            "shared nozzle gross thrust coefficient",
            p.gross_thrust_coefficient,
            0.5,
            1.0,
        )?;
        Ok(SharedNozzle {
            gas_model,
            parameters,
        })
    }

    /// Parameters of the section.
    pub fn parameters(&self) -> &SharedNozzleParameters {
        &self.parameters
    }

    /// Mixes `turbofan` and `ramjet` (either absent or without flow) and expands the
    /// mixture to ambient pressure `ambient_pressure` (Pa).
    pub fn solve(
        &self,
        turbofan: Option<&NozzleStream>,
        ramjet: Option<&NozzleStream>,
        ambient_pressure: f64,
    ) -> Result<SharedNozzleSolution, InstallationError> {
        RangeError::check("ambient pressure, Pa", ambient_pressure, 1e-3, 1e7)?;
        let flowing = |s: Option<&NozzleStream>| s.filter(|s| s.station.mass_flow() > 0.0).copied();
        let (turbofan, ramjet) = (flowing(turbofan), flowing(ramjet));
        let streams: Vec<NozzleStream> = turbofan.into_iter().chain(ramjet).collect();
        if streams.is_empty() {
            return Err(InstallationError::NoNozzleFlow);
        }
        let chemistry = self.gas_model.chemistry();
        let isentrope_of =
            |s: Option<NozzleStream>| s.map(|s| Isentrope::new(&s.station, chemistry)).transpose();
        let isentropes = [isentrope_of(turbofan)?, isentrope_of(ramjet)?];
        let mut mixing_pressure = f64::INFINITY;
        for (stream, isentrope) in [turbofan, ramjet].iter().zip(&isentropes) {
            if let (Some(stream), Some(isentrope)) = (stream, isentrope) {
                mixing_pressure = mixing_pressure.min(throat_state(stream, isentrope)?.pressure);
            }
        }
        let at_mixing = |isentrope: &Option<Isentrope>| {
            isentrope
                .as_ref()
                .map(|i| i.static_from_pressure(mixing_pressure))
                .transpose()
        };
        let (turbofan_at_mixing, ramjet_at_mixing) =
            (at_mixing(&isentropes[0])?, at_mixing(&isentropes[1])?);
        let mut mass_flow = 0.0;
        let mut enthalpy_flow = 0.0;
        let mut momentum_flow = 0.0;
        let mut inflow_area = 0.0;
        for (stream, state) in [(turbofan, turbofan_at_mixing), (ramjet, ramjet_at_mixing)] {
            if let (Some(stream), Some(state)) = (stream, state) {
                let flow = stream.station.mass_flow();
                mass_flow += flow;
                // Frozen: on frozen products (an equilibrium exhaust's enthalpy holds its
                // dissociation energy, which the frozen mixed station cannot);
                // equilibrium: each station's sensible enthalpy, one scale for both.
                enthalpy_flow += flow
                    * match chemistry {
                        Chemistry::Frozen => stream.station.in_chemistry(chemistry)?,
                        Chemistry::Equilibrium => stream.station,
                    }
                    .total_enthalpy();
                momentum_flow += flow * state.velocity;
                inflow_area += state.flow_area(flow)?;
            }
        }
        let gas = merged_gas(&self.gas_model, streams.iter().map(|s| &s.station))?;
        let velocity = momentum_flow / mass_flow;
        let total_enthalpy = enthalpy_flow / mass_flow;
        let static_enthalpy = total_enthalpy - 0.5 * velocity * velocity;
        let (mixed, isentrope, mixed_static) = match chemistry {
            Chemistry::Frozen => {
                let temperature = gas.temperature_from_enthalpy(static_enthalpy)?;
                let mach = velocity / gas.speed_of_sound(temperature)?;
                let mixed =
                    FlowStation::from_static(gas, mass_flow, mixing_pressure, temperature, mach)?;
                let mixed_static = mixed.static_from_pressure(mixing_pressure)?;
                (mixed, Isentrope::new(&mixed, chemistry)?, mixed_static)
            }
            // One stream: the mixing is the identity, exactly.
            Chemistry::Equilibrium if streams.len() == 1 => {
                let mixed = streams[0].station;
                let isentrope = Isentrope::new(&mixed, chemistry)?;
                let mixed_static = isentrope.static_from_pressure(mixing_pressure)?;
                (mixed, isentrope, mixed_static)
            }
            Chemistry::Equilibrium => {
                let f = gas.fuel_air_ratio();
                let temperature = sensible::temperature_from_sensible_enthalpy(
                    static_enthalpy,
                    mixing_pressure,
                    f,
                )?;
                let total_pressure =
                    sensible::stagnation_pressure(temperature, mixing_pressure, f, total_enthalpy)?;
                let mixed = FlowStation::from_total_enthalpy_in(
                    chemistry,
                    gas,
                    mass_flow,
                    total_pressure,
                    total_enthalpy,
                )?;
                let isentrope = Isentrope::new(&mixed, chemistry)?;
                let mixed_static =
                    isentrope.static_from_pressure(mixing_pressure.min(total_pressure))?;
                (mixed, isentrope, mixed_static)
            }
        };
        let mixed_area = mixed_static.flow_area(mass_flow)?;
        let effective_throat_area = isentrope.sonic_state()?.flow_area(mass_flow)?;
        let back_pressure = ambient_pressure.min(mixed.total_pressure());
        let full_expansion = isentrope.static_from_pressure(back_pressure)?;
        let p = &self.parameters;
        let full_expansion_area = if full_expansion.mach > 1.0 {
            full_expansion.flow_area(mass_flow)?
        } else {
            effective_throat_area
        };
        let largest = (p.max_area_ratio * effective_throat_area).min(p.max_exit_area);
        let exit_area = full_expansion_area
            .min(largest)
            .max(inflow_area.min(largest))
            .max(effective_throat_area);
        let nozzle = Nozzle::new(effective_throat_area, exit_area, p.gross_thrust_coefficient)?
            .with_chemistry(chemistry)
            .solve_along(&isentrope, &mixed, back_pressure)?;
        Ok(SharedNozzleSolution {
            mixing_pressure,
            turbofan_at_mixing,
            ramjet_at_mixing,
            inflow_area,
            mixed,
            mixed_static,
            mixed_area,
            effective_throat_area,
            exit_area,
            nozzle,
        })
    }
}

/// Static state of `stream` at its own throat, expanding along `isentrope` (its own):
/// sonic when its flow fills the throat's choked flow, else the subsonic state on the
/// throat area.
fn throat_state(
    stream: &NozzleStream,
    isentrope: &Isentrope,
) -> Result<StaticState, InstallationError> {
    RangeError::check("stream throat area, m^2", stream.throat_area, 1e-9, 1e4)?;
    match isentrope.static_from_area(
        stream.station.mass_flow(),
        stream.throat_area,
        FlowBranch::Subsonic,
    ) {
        Ok(state) => Ok(state),
        Err(GasError::AreaBelowChoked { area, choked_area })
            if choked_area <= area * (1.0 + CHOKED_TOLERANCE) =>
        {
            Ok(isentrope.sonic_state()?)
        }
        Err(other) => Err(other.into()),
    }
}
