//! The combined engine's hardware: the turbofan of an engine definition, the shared
//! five-shock inlet, the ramjet, the shared nozzle section and the base-drag method, sized
//! together once per parameter set and shared by every instance that uses those
//! parameters.
//!
//! Sizing (docs/tbcc.md, "default engine"): the turbofan definition is scaled by
//! `scale` (its design thrust or airflow target; rotor inertias in proportion, so that
//! the spool time constants I w^2 / P stay those of the definition). The inlet capture
//! area is chosen so that at the sizing point, Mach [`SIZING_MACH`] on the constant
//! dynamic-pressure climb of [`SIZING_DYNAMIC_PRESSURE`] (the default transition of
//! Wang et al. 2011 on an HSF-class climb), the inlet's critical engine flow equals the
//! turbofan's airflow at full throttle and full reheat: the turbofan fills the inlet
//! when the transition begins, and the ramjet, which takes what the inlet supplies, is
//! sized for the same flow. The ramjet combustor area gives a combustor entry Mach
//! number of [`SIZING_COMBUSTOR_ENTRY_MACH`] at that point; the shared nozzle's largest
//! exit (and base reference) area is 1.5 capture areas, as in
//! [`crate::installation::ramjet_mode`].

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use super::engine::turbofan_flight;
use super::thrust_demand::{ThrottleMeaning, ThrustDemand};
use super::TbccError;
use crate::flight::FlightState;
use crate::gas::{Chemistry, GasModel};
use crate::inlet::{EngineDemand, Inlet, InletParameters};
use crate::installation::ramjet_mode::size_ramjet_and_nozzle;
use crate::installation::{
    constant_dynamic_pressure_altitude, BasePressureCorrelation, SharedNozzle,
};
use crate::ramjet::Ramjet;
use crate::turbofan::definition::{AirflowSizing, EngineDefinition};
use crate::turbofan::{OffDesignSolver, PowerSetting, SpoolPair, Turbofan};

/// Flight Mach number of the sizing point.
pub const SIZING_MACH: f64 = 2.5;
/// Dynamic pressure of the climb the sizing point lies on, Pa.
pub const SIZING_DYNAMIC_PRESSURE: f64 = 50_000.0;
/// Ramjet combustor entry Mach number at the sizing point.
pub const SIZING_COMBUSTOR_ENTRY_MACH: f64 = 0.15;
/// Largest fraction of the captured flow the bypass doors dump: the turbofan, which fills
/// the inlet at the sizing point, takes up to about 30 % less than the inlet supplies
/// between Mach 1.5 and 2.5 on the default climb at full power and up to about half less
/// at part throttle (the doors of the over/under inlet dump it; with less the inlet
/// unstarts there, a step in installed thrust: 0.35 left steps of 3-24 % on the climbs of
/// tests/tbcc_no_steps.rs, issue 14). 0.5 is the largest the inlet model accepts.
const BYPASS_CAPACITY: f64 = 0.5;

/// What the hardware is built from (the FMU's structural parameters).
#[derive(Debug, Clone, PartialEq)]
pub struct PlantParameters {
    /// The FMU's (or the repository's) resources folder: `engines/` and `maps/`.
    pub resources: PathBuf,
    /// Engine definition file under `resources/engines/`.
    pub definition_file: String,
    /// Size of one engine relative to the definition.
    pub scale: f64,
    /// Design (shock-on-lip) Mach number of the inlet.
    pub inlet_design_mach: f64,
    /// Chemistry of every burner (turbofan, afterburner, ramjet); replaces the
    /// definition's.
    pub chemistry: Chemistry,
    /// What the throttle means.
    pub throttle_meaning: ThrottleMeaning,
}

/// The engine definition the FMU and the tools use unless told otherwise: the TBCC's
/// high-Mach turbine leg (docs/turbofan.md, "High-Mach definition"); pyCycle's
/// `pycycle_mixedflow.json` stays selectable and is the validation case.
pub const DEFAULT_DEFINITION_FILE: &str = "tbcc_turbofan.json";

/// Fan-face total temperature limit of [`DEFAULT_DEFINITION_FILE`] (its `max_tt2_k`), K:
/// the default of the transition's early-start temperature, above the 747 K of Mach 3.5 on
/// the 50 kPa path, so that a transition at Mach 3.5 starts at 3.5.
pub const DEFAULT_TT2_MAX_K: f64 = 800.0;

impl PlantParameters {
    /// The default engine of this repository's resources: [`DEFAULT_DEFINITION_FILE`] at
    /// scale 1 behind the default inlet.
    pub fn repository_default() -> PlantParameters {
        PlantParameters {
            resources: crate::resources::repository(),
            definition_file: DEFAULT_DEFINITION_FILE.into(),
            scale: 1.0,
            inlet_design_mach: InletParameters::default().design_mach,
            chemistry: Chemistry::Frozen,
            throttle_meaning: ThrottleMeaning::PerEngine,
        }
    }
}

/// The sized hardware of one engine.
pub struct Plant {
    pub turbofan: Turbofan,
    pub inlet: Inlet,
    pub ramjet: Ramjet,
    pub shared_nozzle: SharedNozzle,
    pub base_correlation: BasePressureCorrelation,
    /// The turbofan's off-design solver at its design point, where every start begins.
    pub design_solver: OffDesignSolver,
    /// Design spool speeds N1, N2, rpm (100 %).
    pub design_speeds: SpoolPair<f64>,
    /// What the throttle means.
    pub throttle_meaning: ThrottleMeaning,
    /// The throttle's thrust tables with [`ThrottleMeaning::ThrustDemand`], trimmed lazily
    /// and shared with the plant.
    pub thrust_demand: ThrustDemand,
}

impl Plant {
    /// The plant of `parameters`, built on first use and shared afterwards (building
    /// designs the turbofan and solves the sizing point: milliseconds, not microseconds).
    pub fn shared(parameters: &PlantParameters) -> Result<Arc<Plant>, TbccError> {
        type Key = (PathBuf, String, u64, u64, Chemistry, ThrottleMeaning);
        type Cache = Mutex<HashMap<Key, Arc<Plant>>>;
        static CACHE: OnceLock<Cache> = OnceLock::new();
        let key = (
            parameters.resources.clone(),
            parameters.definition_file.clone(),
            parameters.scale.to_bits(),
            parameters.inlet_design_mach.to_bits(),
            parameters.chemistry,
            parameters.throttle_meaning,
        );
        let cache = CACHE.get_or_init(Cache::default);
        if let Some(plant) = cache.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
            return Ok(Arc::clone(plant));
        }
        let plant = Arc::new(Plant::build(parameters)?);
        cache
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .insert(key, Arc::clone(&plant));
        Ok(plant)
    }

    /// Builds and sizes the plant (module notes).
    pub fn build(parameters: &PlantParameters) -> Result<Plant, TbccError> {
        let mut definition = scaled_definition(
            &parameters
                .resources
                .join("engines")
                .join(&parameters.definition_file),
            parameters.scale,
        )?;
        definition.fuel.chemistry = parameters.chemistry;
        let turbofan = Turbofan::design_with_resources(definition, &parameters.resources)?;
        let design_solver = turbofan.off_design_solver();
        let gas_model = GasModel::thermally_perfect_jet_a().with_chemistry(parameters.chemistry);
        let unit_inlet = Inlet::new(
            gas_model,
            InletParameters {
                design_mach: parameters.inlet_design_mach,
                capture_area: 1.0,
                bypass_capacity: BYPASS_CAPACITY,
                ..InletParameters::default()
            },
        )?;
        let altitude = constant_dynamic_pressure_altitude(SIZING_MACH, SIZING_DYNAMIC_PRESSURE)?;
        let flight = FlightState::new(SIZING_MACH, altitude, 0.0)?;
        let unit_supply = unit_inlet.solve(&flight, EngineDemand::Critical)?;
        let mut solver = design_solver.clone();
        let mut point = turbofan.operating_point(
            turbofan_flight(&flight),
            PowerSetting {
                throttle: 1.0,
                afterburner: 1.0,
            },
        )?;
        point.inlet_recovery = Some(unit_supply.total_pressure_recovery);
        let sizing = turbofan.solve_continued(&mut solver, &point)?;
        let capture_area = sizing.performance.airflow_kg_s / unit_supply.engine_flow;
        let inlet = Inlet::new(
            gas_model,
            InletParameters {
                capture_area,
                ..*unit_inlet.parameters()
            },
        )?;
        let supply = inlet.solve(&flight, EngineDemand::Critical)?;
        let (ramjet, shared_nozzle) =
            size_ramjet_and_nozzle(gas_model, &inlet, &supply, SIZING_COMBUSTOR_ENTRY_MACH)?;
        let design_speeds = turbofan.definition().design_speeds();
        Ok(Plant {
            turbofan,
            inlet,
            ramjet,
            shared_nozzle,
            base_correlation: BasePressureCorrelation::default(),
            design_solver,
            design_speeds,
            throttle_meaning: parameters.throttle_meaning,
            thrust_demand: ThrustDemand::default(),
        })
    }
}

/// The definition at `path` scaled by `scale` (module notes).
fn scaled_definition(path: &Path, scale: f64) -> Result<EngineDefinition, TbccError> {
    let mut definition = EngineDefinition::from_json_path(path)?;
    definition.airflow_sizing = match definition.airflow_sizing {
        AirflowSizing::NetThrustN(thrust) => AirflowSizing::NetThrustN(thrust * scale),
        AirflowSizing::AirflowKgS(flow) => AirflowSizing::AirflowKgS(flow * scale),
    };
    for spool in [
        &mut definition.spools.low_pressure,
        &mut definition.spools.high_pressure,
    ] {
        spool.rotor_inertia_kg_m2 *= scale;
        spool.power_offtake_w *= scale;
    }
    Ok(definition)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_tt2_limit_is_the_default_definitions() {
        let definition = EngineDefinition::from_json_path(
            crate::resources::repository()
                .join("engines")
                .join(DEFAULT_DEFINITION_FILE),
        )
        .unwrap();
        assert_eq!(definition.limits.max_tt2_k, DEFAULT_TT2_MAX_K);
    }
}
