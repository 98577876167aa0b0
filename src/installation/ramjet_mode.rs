//! Installed ramjet-mode performance along a flight path: the inlet at its default
//! schedule (critical operation), the air valve fully to the ramjet duct, the ramjet
//! ([`crate::ramjet`]), its exhaust alone through the shared nozzle
//! ([`super::shared_nozzle`]), the inlet drags ([`crate::inlet::drag`]), the nozzle base
//! drag ([`super::base_drag`]) and the installed figures ([`super::performance`]).
//!
//! * Net thrust of the installed engine: `F_N = F_g,shared - W_2 V0`, with `W_2` the
//!   engine (ramjet) air; the bleed and bypass air are charged in their own drags and the
//!   spilled air in the spillage drag (Wang et al. 2011, eq. 3 bookkeeping).
//! * Flight path: constant dynamic pressure `q0 = gamma p0 M0^2 / 2` (default 50 kPa), at
//!   sea level where that needs more than sea-level pressure; the altitude follows from
//!   the U.S. Standard Atmosphere 1976 pressure by Newton steps on ln p.
//! * Defaults (assumed; parameters): ramjet lit from Mach 2 at equivalence ratio 0.8;
//!   combustor sized at the Mach 2.5 mode transition of the paper on this path for entry
//!   Mach 0.15 (the sizing of docs/inlet-ramjet-installation.md, section 6); shared
//!   nozzle with the ramjet's largest area ratio 12, Cfg 0.98 and a largest exit (base
//!   reference) area of 1.5 capture areas.

use super::base_drag::{nozzle_base_drag, BaseDrag, BasePressureCorrelation};
use super::flow_split::{split_engine_flow, DuctAcceptance, FlowSplit};
use super::performance::{installed_performance, InstallationDrags, InstalledPerformance};
use super::shared_nozzle::{
    NozzleStream, SharedNozzle, SharedNozzleParameters, SharedNozzleSolution,
};
use super::InstallationError;
use crate::atmosphere::{at_geometric_altitude, constant_q_point, HEAT_CAPACITY_RATIO};
use crate::error::RangeError;
use crate::flight::FlightState;
use crate::gas::GasModel;
use crate::inlet::drag::{
    bleed_drag, spillage_drag, DEFAULT_BLEED_EXIT_ANGLE, DEFAULT_BYPASS_EXIT_ANGLE,
};
use crate::inlet::{EngineDemand, Inlet, InletSolution};
use crate::ramjet::{Ramjet, RamjetError, RamjetParameters, RamjetSolution};

/// Highest altitude searched for the constant-q path, m.
const PATH_CEILING: f64 = 80_000.0;
/// Default dynamic pressure of the climb path, Pa.
pub const DEFAULT_DYNAMIC_PRESSURE: f64 = 50_000.0;

/// Geometric altitude (m) where flight at Mach `mach` has dynamic pressure
/// `dynamic_pressure` (Pa) on the standard day; 0 (sea level) where that needs more than
/// sea-level pressure. The path ends at [`PATH_CEILING`]. Solved by the Newton steps on
/// ln p of [`crate::atmosphere::constant_q_point`] (to 1e-4 m; exact in one step in the
/// isothermal layers).
pub fn constant_dynamic_pressure_altitude(
    mach: f64,
    dynamic_pressure: f64,
) -> Result<f64, InstallationError> {
    RangeError::check(
        "flight Mach number",
        mach,
        0.0,
        crate::inlet::MAX_FLIGHT_MACH,
    )?;
    RangeError::check("dynamic pressure, Pa", dynamic_pressure, 1.0, 1e6)?;
    let pressure = 2.0 * dynamic_pressure / (HEAT_CAPACITY_RATIO * mach * mach);
    let pressure_at = |z: f64| at_geometric_altitude(z, 0.0).map(|a| a.pressure);
    if pressure >= pressure_at(0.0)? {
        return Ok(0.0);
    }
    RangeError::check(
        "static pressure of the constant-q path, Pa",
        pressure,
        pressure_at(PATH_CEILING)?,
        pressure_at(0.0)?,
    )?;
    Ok(constant_q_point(dynamic_pressure, mach, 0.0, 0.0)?.altitude)
}

/// Largest nozzle exit (and base reference) area over the inlet's capture area.
pub const NOZZLE_EXIT_TO_CAPTURE_AREA: f64 = 1.5;

/// The ramjet and shared nozzle behind `inlet`, sized at its critical solution `sizing`:
/// the combustor area that gives combustor entry Mach number `entry_mach` to the engine flow
/// after the diffuser, and a shared nozzle of at most [`NOZZLE_EXIT_TO_CAPTURE_AREA`]
/// capture areas with the ramjet's largest area ratio and gross thrust coefficient.
pub fn size_ramjet_and_nozzle(
    gas_model: GasModel,
    inlet: &Inlet,
    sizing: &InletSolution,
    entry_mach: f64,
) -> Result<(Ramjet, SharedNozzle), InstallationError> {
    let defaults = RamjetParameters::with_combustor_area(1.0);
    let combustor_entry = sizing
        .engine_face
        .with_total_pressure(sizing.engine_face.total_pressure() * defaults.diffuser_recovery)?;
    let combustor_area = combustor_entry
        .static_from_mach(entry_mach)?
        .flow_area(sizing.engine_flow)?;
    let ramjet = Ramjet::new(
        gas_model,
        RamjetParameters::with_combustor_area(combustor_area),
    )?;
    let shared_nozzle = SharedNozzle::new(
        gas_model,
        SharedNozzleParameters {
            max_exit_area: NOZZLE_EXIT_TO_CAPTURE_AREA * inlet.parameters().capture_area,
            max_area_ratio: defaults.max_nozzle_area_ratio,
            gross_thrust_coefficient: defaults.nozzle_gross_thrust_coefficient,
        },
    )?;
    Ok((ramjet, shared_nozzle))
}

/// The installed engine in ramjet mode.
#[derive(Debug, Clone, PartialEq)]
pub struct InstalledRamjetMode {
    /// The shared inlet.
    pub inlet: Inlet,
    /// The ramjet.
    pub ramjet: Ramjet,
    /// The shared nozzle section.
    pub shared_nozzle: SharedNozzle,
    /// Base drag method.
    pub base_correlation: BasePressureCorrelation,
    /// Lowest flight Mach number at which the ramjet is lit.
    pub light_mach: f64,
    /// Ramjet equivalence ratio.
    pub equivalence_ratio: f64,
}

/// The ramjet-mode part of a row (ramjet lit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RamjetModePoint {
    /// Air split (valve fully to the ramjet).
    pub split: FlowSplit,
    /// The ramjet on its own nozzle (uninstalled ramjet figures).
    pub ramjet: RamjetSolution,
    /// The ramjet exhaust through the shared nozzle.
    pub nozzle: SharedNozzleSolution,
    /// Nozzle base drag.
    pub base: BaseDrag,
    /// Installed figures.
    pub performance: InstalledPerformance,
}

/// Whether and how the ramjet runs at a row.
#[derive(Debug, Clone, PartialEq)]
pub enum RamjetMode {
    /// Below the light-off Mach number.
    NotLit,
    /// Lit and running.
    Running(Box<RamjetModePoint>),
    /// Lit, but the heat release would choke the combustor.
    ThermallyChoked {
        /// Heat release asked for, J/kg.
        heat_added: f64,
        /// Choking heat release, J/kg.
        choking_heat_addition: f64,
    },
}

/// One flight condition: inlet figures, inlet drags and the ramjet mode.
#[derive(Debug, Clone, PartialEq)]
pub struct InstalledRow {
    /// Geometric altitude, m.
    pub altitude: f64,
    /// Inlet solution (critical operation).
    pub inlet: InletSolution,
    /// Spillage drag, N.
    pub spillage_drag: f64,
    /// Bleed drag, N.
    pub bleed_drag: f64,
    /// Bypass-door drag of the inlet's bypass flow (none at critical), N.
    pub bypass_drag: f64,
    /// Ramjet mode.
    pub ramjet: RamjetMode,
}

impl InstalledRamjetMode {
    /// Default configuration (module notes) on the default thermally perfect inlet.
    pub fn default_thermally_perfect() -> Result<InstalledRamjetMode, InstallationError> {
        const SIZING_MACH: f64 = 2.5;
        const SIZING_ENTRY_MACH: f64 = 0.15;
        let gas_model = GasModel::thermally_perfect_jet_a();
        let inlet = Inlet::default_thermally_perfect()?;
        let altitude = constant_dynamic_pressure_altitude(SIZING_MACH, DEFAULT_DYNAMIC_PRESSURE)?;
        let sizing = inlet.solve(
            &FlightState::new(SIZING_MACH, altitude, 0.0)?,
            EngineDemand::Critical,
        )?;
        let (ramjet, shared_nozzle) =
            size_ramjet_and_nozzle(gas_model, &inlet, &sizing, SIZING_ENTRY_MACH)?;
        Ok(InstalledRamjetMode {
            inlet,
            ramjet,
            shared_nozzle,
            base_correlation: BasePressureCorrelation::default(),
            light_mach: 2.0,
            equivalence_ratio: 0.8,
        })
    }

    /// The row at flight Mach `mach` and geometric altitude `altitude` (m).
    pub fn solve(&self, mach: f64, altitude: f64) -> Result<InstalledRow, InstallationError> {
        let flight = FlightState::new(mach, altitude, 0.0)?;
        let inlet = self.inlet.solve(&flight, EngineDemand::Critical)?;
        let spillage = spillage_drag(&self.inlet, &inlet)?.drag;
        let bleed = bleed_drag(&inlet, DEFAULT_BLEED_EXIT_ANGLE)?;
        let split = split_engine_flow(
            &inlet,
            1.0,
            DuctAcceptance::UpTo(0.0),
            DuctAcceptance::TakesAll,
        )?;
        let bypass = split.bypass_drag(&inlet, DEFAULT_BYPASS_EXIT_ANGLE)?;
        let ramjet = if mach < self.light_mach {
            RamjetMode::NotLit
        } else {
            self.ramjet_point(
                &inlet,
                split,
                InstallationDrags {
                    spillage,
                    bleed,
                    bypass,
                    base: 0.0,
                },
            )?
        };
        Ok(InstalledRow {
            altitude,
            inlet,
            spillage_drag: spillage,
            bleed_drag: bleed,
            bypass_drag: bypass,
            ramjet,
        })
    }

    /// The row at flight Mach `mach` on the constant dynamic-pressure path
    /// `dynamic_pressure` (Pa).
    pub fn solve_on_path(
        &self,
        mach: f64,
        dynamic_pressure: f64,
    ) -> Result<InstalledRow, InstallationError> {
        self.solve(
            mach,
            constant_dynamic_pressure_altitude(mach, dynamic_pressure)?,
        )
    }

    fn ramjet_point(
        &self,
        inlet: &InletSolution,
        split: FlowSplit,
        inlet_drags: InstallationDrags,
    ) -> Result<RamjetMode, InstallationError> {
        let free = &inlet.free_stream_static;
        let ambient = inlet.flight.ambient.pressure;
        let ramjet = match self.ramjet.solve(
            &split.ramjet_duct,
            free.velocity,
            ambient,
            self.equivalence_ratio,
        ) {
            Ok(solution) => solution,
            Err(RamjetError::ThermalChoking {
                heat_added,
                choking_heat_addition,
                ..
            }) => {
                return Ok(RamjetMode::ThermallyChoked {
                    heat_added,
                    choking_heat_addition,
                })
            }
            Err(other) => return Err(other.into()),
        };
        let stream = NozzleStream {
            station: ramjet.combustor_exit,
            throat_area: ramjet.nozzle_throat_area,
        };
        let nozzle = self.shared_nozzle.solve(None, Some(&stream), ambient)?;
        let base = nozzle_base_drag(
            &self.base_correlation,
            inlet,
            self.shared_nozzle.parameters().max_exit_area,
            nozzle.exit_area,
        )?;
        let net_thrust = nozzle.nozzle.gross_thrust - split.ramjet_duct.mass_flow() * free.velocity;
        let performance = installed_performance(
            net_thrust,
            InstallationDrags {
                base: base.drag,
                ..inlet_drags
            },
            ramjet.fuel_flow,
        )?;
        Ok(RamjetMode::Running(Box::new(RamjetModePoint {
            split,
            ramjet,
            nozzle,
            base,
            performance,
        })))
    }
}
