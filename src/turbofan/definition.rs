//! Engine definition of the two-spool mixed-flow afterburning turbofan: everything the
//! design point needs (flight condition, thrust or airflow, bypass ratio or mixer
//! extraction ratio, component pressure ratios and efficiencies, element Mach numbers,
//! bleeds, pressure losses, Cfg, offtake, spool speeds, map names) plus what off-design
//! operation needs (rotor inertias, power-setting schedule, operating limits).
//!
//! Read from JSON files under `resources/engines/`. SI units (K, Pa,
//! kg/s, N, W, m, kg m^2); spool speeds in rpm, as the component maps and pyCycle use
//! them (the field names say so). The element set and stations follow pyCycle's
//! `mixedflow_turbofan` example (Hendricks & Gray, Aerospace 6(8) 87, 2019).

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::error::TurbofanError;
use super::map::Interpolation;
use super::unknowns::SpoolPair;
use super::variable_geometry::VariableGeometry;
use crate::cycle::mixer::MixerDesign;
use crate::gas::Chemistry;

/// How an altitude is measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AltitudeKind {
    /// Geopotential altitude H (pyCycle's `alt`).
    Geopotential,
    /// Geometric altitude Z.
    Geometric,
}

/// A flight condition on the U.S. Standard Atmosphere 1976 with a temperature offset.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightCondition {
    /// Flight Mach number.
    pub mach: f64,
    /// Altitude, m.
    pub altitude_m: f64,
    /// Whether `altitude_m` is geopotential or geometric.
    pub altitude_kind: AltitudeKind,
    /// Offset of the ambient temperature from the standard day, K.
    #[serde(default)]
    pub temperature_offset_k: f64,
}

/// What sizes the engine's airflow at design.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum AirflowSizing {
    /// Net thrust target, N (pyCycle: W -> Fn balance).
    NetThrustN(f64),
    /// Inlet mass flow, kg/s.
    AirflowKgS(f64),
}

/// What sets the bypass ratio at design.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum BypassSizing {
    /// Mixer extraction ratio Pt_core / Pt_bypass (pyCycle: BPR -> mixer ER balance).
    MixerExtractionRatio(f64),
    /// Bypass ratio W_bypass / W_core.
    BypassRatio(f64),
}

/// Main and reheat fuel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuelDefinition {
    /// Hydrogen-to-carbon atom ratio.
    pub hydrogen_carbon_ratio: f64,
    /// Lower heating value, J/kg.
    pub lower_heating_value_j_kg: f64,
    /// Fuel sensible enthalpy above 298.15 K as delivered, J/kg (pyCycle's JANAF
    /// convention: minus the heat of formation).
    pub sensible_enthalpy_j_kg: f64,
    /// Burner chemistry: `"frozen"` (the default when absent) or `"equilibrium"`
    /// ([`crate::gas::Chemistry`]).
    #[serde(default, skip_serializing_if = "Chemistry::is_frozen")]
    pub chemistry: Chemistry,
}

/// Inlet.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InletDefinition {
    /// Subsonic total-pressure recovery Pt2/Pt0.
    pub ram_recovery: f64,
    /// Multiply by the MIL-E-5008B supersonic recovery `1 - 0.075 (M0 - 1)^1.35`
    /// above Mach 1 (off for pyCycle's constant recovery).
    pub mil_e_5008b_above_mach_1: bool,
    /// Design exit Mach number.
    pub exit_mach: f64,
}

/// A duct with a relative total-pressure loss.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DuctDefinition {
    /// Relative total-pressure loss dP/P.
    pub pressure_loss: f64,
    /// Design exit Mach number.
    pub exit_mach: f64,
}

/// The ducts of the engine.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ducts {
    /// Inlet to fan face (station 2).
    pub inlet_duct: DuctDefinition,
    /// Splitter core exit to LPC face.
    pub core_duct: DuctDefinition,
    /// LPC exit to HPC face (station 25).
    pub lpc_duct: DuctDefinition,
    /// HPT exit to LPT face (station 45).
    pub hpt_duct: DuctDefinition,
    /// LPT exit to the mixer core inlet.
    pub lpt_duct: DuctDefinition,
    /// Bypass duct to the mixer bypass inlet.
    pub bypass_duct: DuctDefinition,
    /// Mixer exit to the afterburner.
    pub mixer_duct: DuctDefinition,
}

/// A compressor (fan, LPC, HPC).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompressorDefinition {
    /// Map file name (without `.json`) in `resources/maps/`.
    pub map: String,
    /// Design total-pressure ratio.
    pub pressure_ratio: f64,
    /// Design isentropic efficiency.
    pub isentropic_efficiency: f64,
    /// Design exit Mach number.
    pub exit_mach: f64,
    /// Variable vanes as a schedule of map modifiers; absent: fixed geometry.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub variable_geometry: Option<VariableGeometry>,
}

/// A turbine (HPT, LPT).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TurbineDefinition {
    /// Map file name (without `.json`) in `resources/maps/`.
    pub map: String,
    /// Design isentropic efficiency.
    pub isentropic_efficiency: f64,
    /// Design exit Mach number.
    pub exit_mach: f64,
}

/// Splitter exit Mach numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SplitterDefinition {
    /// Core stream exit Mach number (pyCycle MN1).
    pub core_exit_mach: f64,
    /// Bypass stream exit Mach number (pyCycle MN2).
    pub bypass_exit_mach: f64,
}

/// Cooling bleeds (pyCycle's `hpc.cool1` to the LPT and `bld3.cool3` to the HPT).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BleedDefinition {
    /// HPC interstage bleed to the LPT: flow fraction of the HPC inlet flow.
    pub lpt_cooling_flow_fraction: f64,
    /// Its pressure fraction of the HPC pressure rise (frac_P).
    pub lpt_cooling_pressure_fraction: f64,
    /// Its work fraction of the HPC enthalpy rise (frac_work).
    pub lpt_cooling_work_fraction: f64,
    /// Where it re-enters the LPT: fraction of the LPT pressure drop (1 = at the inlet).
    pub lpt_cooling_entry_pressure_fraction: f64,
    /// HPC exit bleed to the HPT: flow fraction of the HPC exit flow.
    pub hpt_cooling_flow_fraction: f64,
    /// Where it re-enters the HPT (1 = at the inlet).
    pub hpt_cooling_entry_pressure_fraction: f64,
    /// Design exit Mach number of the bleed-out element (pyCycle `bld3`).
    pub bleed_exit_mach: f64,
}

/// A burner (main or afterburner).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BurnerDefinition {
    /// Combustion efficiency.
    pub combustion_efficiency: f64,
    /// Relative total-pressure loss dP/P.
    pub pressure_loss: f64,
    /// Design exit Mach number.
    pub exit_mach: f64,
    /// Design exit total temperature, K (the afterburner's `null` = not lit at design).
    pub design_exit_temperature_k: Option<f64>,
}

/// Nozzle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NozzleDefinition {
    /// Gross thrust coefficient Cfg.
    pub gross_thrust_coefficient: f64,
}

/// A spool.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpoolDefinition {
    /// Mechanical speed at design, rpm.
    pub design_speed_rpm: f64,
    /// Mechanical efficiency.
    pub mechanical_efficiency: f64,
    /// Shaft power offtake HPX, W.
    pub power_offtake_w: f64,
    /// Polar moment of inertia of the rotor (compressors, turbine, shaft), kg m^2.
    pub rotor_inertia_kg_m2: f64,
}

/// Both spools.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spools {
    /// Low-pressure spool (fan, LPC, LPT), N1.
    pub low_pressure: SpoolDefinition,
    /// High-pressure spool (HPC, HPT), N2.
    pub high_pressure: SpoolDefinition,
    /// Whether the offtakes enter the power balances. pyCycle's example sets HPX =
    /// 250 hp but balances the turbine against the compressor port powers only, so
    /// the offtake has no effect there; `false` reproduces that.
    pub offtake_in_power_balance: bool,
}

impl Spools {
    /// The two spools' definitions as a spool pair.
    pub fn pair(&self) -> SpoolPair<SpoolDefinition> {
        SpoolPair {
            low: self.low_pressure,
            high: self.high_pressure,
        }
    }
}

/// Power-setting schedule: throttle 0..1 between idle and maximum dry Tt4, afterburner
/// 0..1 between its lowest and highest exit temperature.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PowerSettingDefinition {
    /// Main-burner exit temperature at idle (throttle 0), K.
    pub idle_tt4_k: f64,
    /// Main-burner exit temperature at maximum dry power (throttle 1), K.
    pub max_dry_tt4_k: f64,
    /// Afterburner exit temperature at minimum reheat (afterburner just above 0), K.
    pub min_afterburner_temperature_k: f64,
    /// Afterburner exit temperature at maximum reheat (afterburner 1), K.
    pub max_afterburner_temperature_k: f64,
    /// Fan-face total temperature (the theta break, K) below which the maximum dry Tt4
    /// falls in proportion to it, Tt4,max dry (Tt2 / Tt2,break), never below idle; absent:
    /// the same maximum at every Tt2 (module notes of [`crate::turbofan::power`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_dry_break_tt2_k: Option<f64>,
}

/// Operating limits reported with each solution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsDefinition {
    /// Highest low-pressure spool speed, rpm.
    pub max_n1_rpm: f64,
    /// Highest high-pressure spool speed, rpm.
    pub max_n2_rpm: f64,
    /// Highest main-burner exit temperature, K.
    pub max_tt4_k: f64,
    /// Highest fan-face total temperature, K.
    pub max_tt2_k: f64,
}

/// Map interpolation as named in the definition file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MapInterpolation {
    /// C1 monotone bicubic (default; smooth for Newton).
    MonotoneCubic,
    /// pyCycle's `slinear`.
    Multilinear,
}

impl From<MapInterpolation> for Interpolation {
    fn from(value: MapInterpolation) -> Interpolation {
        match value {
            MapInterpolation::MonotoneCubic => Interpolation::MonotoneCubic,
            MapInterpolation::Multilinear => Interpolation::Multilinear,
        }
    }
}

/// The whole engine definition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineDefinition {
    /// Engine name.
    pub name: String,
    /// Where the numbers come from and how they were converted.
    #[serde(default)]
    pub notes: Vec<String>,
    /// Design flight condition.
    pub design_flight: FlightCondition,
    /// Thrust target or airflow at design.
    pub airflow_sizing: AirflowSizing,
    /// Mixer extraction ratio target or bypass ratio at design.
    pub bypass_sizing: BypassSizing,
    /// Fuel.
    pub fuel: FuelDefinition,
    /// Inlet.
    pub inlet: InletDefinition,
    /// Ducts.
    pub ducts: Ducts,
    /// Fan.
    pub fan: CompressorDefinition,
    /// Splitter.
    pub splitter: SplitterDefinition,
    /// Low-pressure compressor.
    pub lpc: CompressorDefinition,
    /// High-pressure compressor.
    pub hpc: CompressorDefinition,
    /// Cooling bleeds.
    pub bleeds: BleedDefinition,
    /// Main burner.
    pub burner: BurnerDefinition,
    /// High-pressure turbine.
    pub hpt: TurbineDefinition,
    /// Low-pressure turbine.
    pub lpt: TurbineDefinition,
    /// Design Mach number of the mixer's core inlet; the bypass area is matched to the
    /// core's static pressure (pyCycle `Mixer(designed_stream=2)`). Give this or
    /// `mixer_bypass_mach`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mixer_core_mach: Option<f64>,
    /// Design Mach number of the mixer's bypass inlet; the core area is matched to the
    /// bypass stream's static pressure (pyCycle's default, `designed_stream=1`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mixer_bypass_mach: Option<f64>,
    /// Afterburner.
    pub afterburner: BurnerDefinition,
    /// Exhaust nozzle.
    pub nozzle: NozzleDefinition,
    /// Spools.
    pub spools: Spools,
    /// Power-setting schedule.
    pub power_setting: PowerSettingDefinition,
    /// Operating limits.
    pub limits: LimitsDefinition,
    /// Map interpolation.
    pub map_interpolation: MapInterpolation,
}

impl EngineDefinition {
    /// Design spool speeds N1 (low) and N2 (high), rpm (100 %).
    pub fn design_speeds(&self) -> SpoolPair<f64> {
        self.spools.pair().map(|spool| spool.design_speed_rpm)
    }

    /// Parses a definition from JSON.
    pub fn from_json_str(json: &str) -> Result<EngineDefinition, TurbofanError> {
        Ok(serde_json::from_str(json)?)
    }

    /// Reads a definition file.
    pub fn from_json_path(path: impl AsRef<Path>) -> Result<EngineDefinition, TurbofanError> {
        let path = path.as_ref();
        let json = std::fs::read_to_string(path).map_err(|source| TurbofanError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        EngineDefinition::from_json_str(&json)
    }

    /// The mixer's design law: `mixer_core_mach` or `mixer_bypass_mach`, exactly one.
    pub fn mixer_design(&self) -> Result<MixerDesign, TurbofanError> {
        match (self.mixer_core_mach, self.mixer_bypass_mach) {
            (Some(mach), None) => Ok(MixerDesign::CoreMach(mach)),
            (None, Some(mach)) => Ok(MixerDesign::BypassMach(mach)),
            _ => Err(TurbofanError::MissingDesignValue {
                quantity: "exactly one of mixer_core_mach and mixer_bypass_mach",
            }),
        }
    }

    /// The design main-burner exit temperature, K.
    pub fn design_tt4(&self) -> Result<f64, TurbofanError> {
        self.burner
            .design_exit_temperature_k
            .ok_or(TurbofanError::MissingDesignValue {
                quantity: "burner.design_exit_temperature_k",
            })
    }
}
