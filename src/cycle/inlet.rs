//! Free stream (station 0) and the turbofan's inlet (stations 1-2) with the total
//! pressure recovery handed over from the inlet model.
//!
//! * Free stream from the atmosphere's static pressure and temperature and the flight
//!   Mach number, total state by [`FlowStation::from_static`]; flight speed
//!   `V0 = M0 a(T0)`.
//! * Inlet: `Pt2 = eta_r Pt0`, `Tt2 = Tt0` (adiabatic), where the ram recovery eta_r
//!   comes from the shared variable-geometry inlet model (shock system and subsonic
//!   diffuser), or a constant as in pyCycle's `Inlet` element (`ram_recovery`).
//! * Ram drag `F_ram = W V0` (the ram-drag term of the uninstalled thrust
//!   equation, Mattingly, *Elements of Propulsion*, 2006; pyCycle `Inlet` output `F_ram`).
//!
//! Design sizes the exit area from the exit Mach number; off-design takes that area.

use super::sizing::{ExitArea, ExitSizing, SizedStation};
use crate::error::RangeError;
use crate::gas::{FlowStation, Gas, GasResult};

/// The undisturbed stream ahead of the engine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeStream {
    /// Total state of the captured stream.
    pub station: FlowStation,
    /// Flight speed, m/s.
    pub velocity: f64,
    /// Ambient static pressure, Pa.
    pub static_pressure: f64,
}

impl FreeStream {
    /// Free stream of `gas` (air) with `mass_flow` (kg/s) captured, at ambient static
    /// pressure (Pa) and temperature (K) and flight Mach number `mach`.
    pub fn new(
        gas: Gas,
        mass_flow: f64,
        static_pressure: f64,
        static_temperature: f64,
        mach: f64,
    ) -> GasResult<FreeStream> {
        let station =
            FlowStation::from_static(gas, mass_flow, static_pressure, static_temperature, mach)?;
        Ok(FreeStream {
            station,
            velocity: mach * gas.speed_of_sound(static_temperature)?,
            static_pressure,
        })
    }

    /// The same flight condition with another captured mass flow (kg/s).
    pub fn with_mass_flow(&self, mass_flow: f64) -> GasResult<FreeStream> {
        Ok(FreeStream {
            station: self.station.with_mass_flow(mass_flow)?,
            ..*self
        })
    }

    /// Ram drag W V0, N.
    pub fn ram_drag(&self) -> f64 {
        self.station.mass_flow() * self.velocity
    }
}

/// The turbofan's own inlet: total pressure recovery `ram_recovery` = Pt2/Pt0 and nothing
/// else (named apart from [`crate::inlet::Inlet`], the shared supersonic inlet that supplies
/// that recovery in the combined engine).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RamRecoveryInlet {
    ram_recovery: f64,
}

/// Inlet exit and ram drag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RamRecoveryInletSolution {
    /// Exit station (2) with its area.
    pub exit: SizedStation,
    /// Ram drag, N.
    pub ram_drag: f64,
}

impl RamRecoveryInlet {
    /// Inlet with ram recovery Pt2/Pt0 in (0, 1].
    pub fn new(ram_recovery: f64) -> GasResult<RamRecoveryInlet> {
        RangeError::check("inlet ram recovery", ram_recovery, f64::MIN_POSITIVE, 1.0)?;
        Ok(RamRecoveryInlet { ram_recovery })
    }

    /// Ram recovery Pt2/Pt0.
    pub fn ram_recovery(&self) -> f64 {
        self.ram_recovery
    }

    /// Design: exit area from the exit Mach number.
    pub fn design(
        &self,
        free_stream: &FreeStream,
        exit_mach: f64,
    ) -> GasResult<RamRecoveryInletSolution> {
        self.run(free_stream, ExitSizing::DesignMach(exit_mach))
    }

    /// Off-design in the design exit area (m^2).
    pub fn off_design(
        &self,
        free_stream: &FreeStream,
        exit_area: impl Into<ExitArea>,
    ) -> GasResult<RamRecoveryInletSolution> {
        self.run(free_stream, ExitSizing::area(exit_area))
    }

    fn run(
        &self,
        free_stream: &FreeStream,
        sizing: ExitSizing,
    ) -> GasResult<RamRecoveryInletSolution> {
        let total = free_stream
            .station
            .with_total_pressure(self.ram_recovery * free_stream.station.total_pressure())?;
        Ok(RamRecoveryInletSolution {
            exit: sizing.apply(total)?,
            ram_drag: free_stream.ram_drag(),
        })
    }
}
