//! Design and off-design solution of the mixed-flow turbofan with the balances of
//! pyCycle's `mixedflow_turbofan` example (Hendricks & Gray, Aerospace 6(8) 87, 2019;
//! the example source `example_cycles/mixedflow_turbofan.py` of OpenMDAO/pyCycle).
//!
//! **Design** (unknowns -> residuals, each normalised):
//! W -> (Fn - Fn_target)/Fn_target (or W given), BPR -> (ER - ER_target)/ER_target
//! (or BPR given), HPT PR and LPT PR -> spool power balances. Fuel is set directly by
//! the burner exit temperatures (pyCycle's FAR -> T4 and FAR_ab -> T_ab balances,
//! solved inside the burner element). Then each map is scaled at its design map point
//! (pyCycle `MapScalars`): compressors at Nc = N/sqrt(Tt/288.15 K),
//! Wc = W sqrt(Tt/288.15 K)/(Pt/101325 Pa); turbines at Np = N/sqrt(Tt) (rpm/sqrt(K)),
//! Wp = W sqrt(Tt)/Pt (SI).
//!
//! **Off-design** (9 unknowns): W, BPR, N1, N2, the R-lines of fan, LPC and HPC, the
//! HPT and LPT pressure ratios; residuals: nozzle throat area required for the flow
//! against the scheduled throat, mixer static-pressure match, both spool power
//! balances, each compressor's map corrected flow against the actual one and each
//! turbine's map flow parameter against the actual one. Fuel by Tt4 and T_ab.
//!
//! Nozzle throat schedule: `A8 = A8_design sqrt(Tt7/Tt7_design)`, which keeps the
//! nozzle's corrected flow W sqrt(Tt7)/(Pt7 A8) at its design value when the
//! afterburner exit temperature changes (the usual reheat nozzle-area control that
//! keeps the afterburner "transparent" to the gas generator; Walsh & Fletcher, *Gas
//! Turbine Performance*, 2nd ed., 2004, ch. 7 and 8). At the design T_ab the throat is
//! the design throat, as pyCycle's fixed-A8 balance has it.

use std::path::Path;

use nalgebra::DVector;
use serde::Serialize;

use super::cycle::{
    CompressorStage, CycleInput, CycleState, Elements, Sizing, SizingMode, StagePoint,
    StageSchedule, TurbineStage,
};
use super::definition::{
    AirflowSizing, AltitudeKind, BypassSizing, CompressorDefinition, EngineDefinition,
    FlightCondition,
};
use super::error::{TurbofanError, TurbofanResult};
use super::map::{
    CompressorMap, DesignPoint, ScaledCompressorMap, ScaledTurbineMap, SurgeMargins, TurbineMap,
};
use crate::atmosphere;
use crate::cycle::afterburner::Reheat;
use crate::cycle::compressor::{corrected_flow, corrected_speed};
use crate::cycle::inlet::FreeStream;
use crate::error::RangeError;
use crate::gas::{FlowStation, Fuel, GasModel};
use crate::solver::{NewtonOptions, NewtonSolver, SolveError, SolveReport};

/// Number of off-design unknowns.
pub const OFF_DESIGN_UNKNOWNS: usize = 9;

/// The off-design unknowns, in order.
pub const UNKNOWN_NAMES: [&str; OFF_DESIGN_UNKNOWNS] = [
    "airflow W, kg/s",
    "bypass ratio",
    "N1, rpm",
    "N2, rpm",
    "fan R-line",
    "LPC R-line",
    "HPC R-line",
    "HPT pressure ratio",
    "LPT pressure ratio",
];
const DESIGN_UNKNOWNS: usize = 4;

/// Highest flight Mach number accepted.
pub const MAX_FLIGHT_MACH: f64 = 3.5;

/// Referred turbine speed N/sqrt(Tt), rpm/sqrt(K).
fn referred_speed(inlet: &FlowStation, speed: f64) -> f64 {
    speed / inlet.total_temperature().sqrt()
}

/// The scaled component maps.
pub struct Maps {
    pub fan: ScaledCompressorMap,
    pub lpc: ScaledCompressorMap,
    pub hpc: ScaledCompressorMap,
    pub hpt: ScaledTurbineMap,
    pub lpt: ScaledTurbineMap,
}

/// A flight condition with the power setting as burner exit temperatures.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct OperatingPoint {
    pub flight: FlightCondition,
    /// Main-burner exit temperature, K.
    pub tt4_k: f64,
    /// Afterburner exit temperature, K (`None`: not lit).
    pub afterburner_temperature_k: Option<f64>,
    /// Pt2/Pt0 of an installed inlet ahead of the engine, such as the shared inlet of the
    /// combined engine (`None`: the definition's own inlet recovery).
    pub inlet_recovery: Option<f64>,
}

/// Whole-engine performance at one point (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Performance {
    pub net_thrust_n: f64,
    pub gross_thrust_n: f64,
    pub ram_drag_n: f64,
    pub fuel_flow_kg_s: f64,
    pub burner_fuel_flow_kg_s: f64,
    pub afterburner_fuel_flow_kg_s: f64,
    /// Fuel flow over net thrust, kg/(N s) (`None` at or below zero thrust).
    pub tsfc_kg_n_s: Option<f64>,
    pub airflow_kg_s: f64,
    pub bypass_ratio: f64,
    /// Pt3/Pt2 with Pt2 at the inlet exit (pyCycle's `perf.OPR`).
    pub overall_pressure_ratio: f64,
    /// Main-burner fuel over its inlet flow (pyCycle FAR).
    pub burner_fuel_air_ratio: f64,
    pub afterburner_fuel_air_ratio: f64,
    pub tt2_k: f64,
    pub tt3_k: f64,
    pub pt3_pa: f64,
    pub tt4_k: f64,
    pub tt_mixer_k: f64,
    pub tt7_k: f64,
    pub mixer_extraction_ratio: f64,
    pub n1_rpm: f64,
    pub n2_rpm: f64,
    pub fan_pressure_ratio: f64,
    pub lpc_pressure_ratio: f64,
    pub hpc_pressure_ratio: f64,
    pub hpt_pressure_ratio: f64,
    pub lpt_pressure_ratio: f64,
    pub fan_efficiency: f64,
    pub lpc_efficiency: f64,
    pub hpc_efficiency: f64,
    pub hpt_efficiency: f64,
    pub lpt_efficiency: f64,
    pub fan_power_w: f64,
    pub lpc_power_w: f64,
    pub hpc_power_w: f64,
    pub hpt_power_w: f64,
    pub lpt_power_w: f64,
    pub nozzle_throat_area_m2: f64,
    pub nozzle_exit_area_m2: f64,
    pub nozzle_pressure_ratio: f64,
}

impl Performance {
    fn from_state(state: &CycleState, n1: f64, n2: f64) -> Performance {
        let net = state.net_thrust();
        let fuel = state.fuel_flow();
        let [fan, lpc, hpc, hpt, lpt] = state.stages;
        let airflow = state.free_stream.station.mass_flow();
        let core = state.splitter.core.total.mass_flow();
        Performance {
            net_thrust_n: net,
            gross_thrust_n: state.exhaust.flow.gross_thrust,
            ram_drag_n: state.inlet.ram_drag,
            fuel_flow_kg_s: fuel,
            burner_fuel_flow_kg_s: state.burner.fuel_flow,
            afterburner_fuel_flow_kg_s: state.afterburner.fuel_flow,
            tsfc_kg_n_s: (net > 0.0).then(|| fuel / net),
            airflow_kg_s: airflow,
            bypass_ratio: state.splitter.bypass.total.mass_flow() / core,
            overall_pressure_ratio: state.hpc.exit.total.total_pressure()
                / state.inlet.exit.total.total_pressure(),
            burner_fuel_air_ratio: state.burner.fuel_to_inlet_flow_ratio,
            afterburner_fuel_air_ratio: state.afterburner.fuel_to_inlet_flow_ratio,
            tt2_k: state.inlet_duct.total.total_temperature(),
            tt3_k: state.hpc.exit.total.total_temperature(),
            pt3_pa: state.hpc.exit.total.total_pressure(),
            tt4_k: state.burner.exit.total.total_temperature(),
            tt_mixer_k: state.mixer.exit.total.total_temperature(),
            tt7_k: state.afterburner.exit.total.total_temperature(),
            mixer_extraction_ratio: state.mixer.extraction_ratio,
            n1_rpm: n1,
            n2_rpm: n2,
            fan_pressure_ratio: fan.pressure_ratio,
            lpc_pressure_ratio: lpc.pressure_ratio,
            hpc_pressure_ratio: hpc.pressure_ratio,
            hpt_pressure_ratio: hpt.pressure_ratio,
            lpt_pressure_ratio: lpt.pressure_ratio,
            fan_efficiency: fan.efficiency,
            lpc_efficiency: lpc.efficiency,
            hpc_efficiency: hpc.efficiency,
            hpt_efficiency: hpt.efficiency,
            lpt_efficiency: lpt.efficiency,
            fan_power_w: state.fan.power,
            lpc_power_w: state.lpc.power,
            hpc_power_w: state.hpc.power,
            hpt_power_w: state.hpt.power,
            lpt_power_w: state.lpt.power,
            nozzle_throat_area_m2: state.nozzle.throat_area(),
            nozzle_exit_area_m2: state.nozzle.exit_area(),
            nozzle_pressure_ratio: state.exhaust.pressure_ratio,
        }
    }
}

/// Which operating limits a solution exceeds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct LimitsExceeded {
    pub n1: bool,
    pub n2: bool,
    pub tt4: bool,
    pub tt2: bool,
    /// A compressor operates beyond its stall line (R-line below the map's stall
    /// R-line).
    pub compressor_stall: bool,
}

impl LimitsExceeded {
    /// Whether any limit is exceeded.
    pub fn any(&self) -> bool {
        self.n1 || self.n2 || self.tt4 || self.tt2 || self.compressor_stall
    }
}

/// Map operating point of the compressors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CompressorOperation {
    pub rline: f64,
    /// Map speed NcMap.
    pub map_speed: f64,
    /// Surge margins at constant speed and constant flow, percent (pyCycle SMN, SMW).
    pub surge_margin_constant_speed: f64,
    pub surge_margin_constant_flow: f64,
}

/// An off-design solution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OffDesignSolution {
    pub point: OperatingPoint,
    pub performance: Performance,
    pub fan: CompressorOperation,
    pub lpc: CompressorOperation,
    pub hpc: CompressorOperation,
    pub limits_exceeded: LimitsExceeded,
    pub iterations: usize,
    pub residual_evaluations: usize,
}

/// A Newton solver for the off-design balance with the last converged unknowns, for
/// warm starts. One per engine and thread.
#[derive(Debug, Clone, Serialize, serde::Deserialize)]
pub struct OffDesignSolver {
    newton: NewtonSolver,
    unknowns: DVector<f64>,
    converged: DVector<f64>,
    converged_point: OperatingPoint,
}

impl OffDesignSolver {
    /// The last converged unknowns [W, BPR, N1, N2, R_fan, R_lpc, R_hpc, PR_hpt, PR_lpt].
    pub fn converged_unknowns(&self) -> &DVector<f64> {
        &self.converged
    }

    /// The operating point of the last converged unknowns.
    pub fn converged_point(&self) -> &OperatingPoint {
        &self.converged_point
    }

    /// Starts the next solve from `unknowns` converged at `point` (e.g. a solution
    /// kept elsewhere).
    pub fn set_start(&mut self, point: &OperatingPoint, unknowns: &DVector<f64>) {
        self.converged.copy_from(unknowns);
        self.converged_point = *point;
        self.newton.reset_jacobian();
    }
}

/// A designed engine: elements, scaled maps and sizing.
pub struct Turbofan {
    definition: EngineDefinition,
    model: GasModel,
    elements: Elements,
    maps: Maps,
    sizing: Sizing,
    design_unknowns: DVector<f64>,
    design_performance: Performance,
    design_point: OperatingPoint,
}

/// Fixed pressure ratios and efficiencies (design).
struct DesignSchedule<'a> {
    definition: &'a EngineDefinition,
    turbine_pressure_ratios: [f64; 2],
}

fn fixed(c: &CompressorDefinition) -> StagePoint {
    StagePoint {
        pressure_ratio: c.pressure_ratio,
        efficiency: c.isentropic_efficiency,
        map_flow: None,
    }
}

impl StageSchedule for DesignSchedule<'_> {
    fn compressor(&self, stage: CompressorStage, _: &FlowStation) -> TurbofanResult<StagePoint> {
        let d = self.definition;
        Ok(fixed(match stage {
            CompressorStage::Fan => &d.fan,
            CompressorStage::Lpc => &d.lpc,
            CompressorStage::Hpc => &d.hpc,
        }))
    }

    fn turbine(&self, stage: TurbineStage, _: &FlowStation) -> TurbofanResult<StagePoint> {
        let (definition, pressure_ratio) = match stage {
            TurbineStage::Hpt => (&self.definition.hpt, self.turbine_pressure_ratios[0]),
            TurbineStage::Lpt => (&self.definition.lpt, self.turbine_pressure_ratios[1]),
        };
        Ok(StagePoint {
            pressure_ratio,
            efficiency: definition.isentropic_efficiency,
            map_flow: None,
        })
    }
}

/// Map lookups at the off-design unknowns.
struct MapSchedule<'a> {
    maps: &'a Maps,
    speeds: [f64; 2],
    rlines: [f64; 3],
    turbine_pressure_ratios: [f64; 2],
}

impl StageSchedule for MapSchedule<'_> {
    fn compressor(
        &self,
        stage: CompressorStage,
        inlet: &FlowStation,
    ) -> TurbofanResult<StagePoint> {
        let (map, speed, rline) = match stage {
            CompressorStage::Fan => (&self.maps.fan, self.speeds[0], self.rlines[0]),
            CompressorStage::Lpc => (&self.maps.lpc, self.speeds[0], self.rlines[1]),
            CompressorStage::Hpc => (&self.maps.hpc, self.speeds[1], self.rlines[2]),
        };
        let point = map.lookup(corrected_speed(inlet, speed), rline)?;
        Ok(StagePoint {
            pressure_ratio: point.pressure_ratio.value,
            efficiency: point.efficiency.value,
            map_flow: Some(point.corrected_flow.value),
        })
    }

    fn turbine(&self, stage: TurbineStage, inlet: &FlowStation) -> TurbofanResult<StagePoint> {
        let (map, speed, pressure_ratio) = match stage {
            TurbineStage::Hpt => (
                &self.maps.hpt,
                self.speeds[1],
                self.turbine_pressure_ratios[0],
            ),
            TurbineStage::Lpt => (
                &self.maps.lpt,
                self.speeds[0],
                self.turbine_pressure_ratios[1],
            ),
        };
        let point = map.lookup(referred_speed(inlet, speed), pressure_ratio)?;
        Ok(StagePoint {
            pressure_ratio,
            efficiency: point.efficiency.value,
            map_flow: Some(point.flow_parameter.value),
        })
    }
}

/// The free stream at a flight condition with unit airflow and the inlet recovery.
fn flight_state(
    model: &GasModel,
    definition: &EngineDefinition,
    flight: &FlightCondition,
) -> TurbofanResult<(FreeStream, f64)> {
    let mach = RangeError::check("flight Mach number", flight.mach, 0.0, MAX_FLIGHT_MACH)?;
    let air = match flight.altitude_kind {
        AltitudeKind::Geopotential => {
            atmosphere::at_geopotential_altitude(flight.altitude_m, flight.temperature_offset_k)?
        }
        AltitudeKind::Geometric => {
            atmosphere::at_geometric_altitude(flight.altitude_m, flight.temperature_offset_k)?
        }
    };
    let free_stream = FreeStream::new(model.air(), 1.0, air.pressure, air.temperature, mach)?;
    let inlet = &definition.inlet;
    let supersonic = if inlet.mil_e_5008b_above_mach_1 && mach > 1.0 {
        1.0 - 0.075 * (mach - 1.0).powf(1.35)
    } else {
        1.0
    };
    Ok((free_stream, inlet.ram_recovery * supersonic))
}

fn load_compressor(
    maps_dir: &Path,
    definition: &EngineDefinition,
    c: &CompressorDefinition,
    inlet: &FlowStation,
    speed: f64,
) -> TurbofanResult<ScaledCompressorMap> {
    let path = maps_dir.join(format!("{}.json", c.map));
    let map = CompressorMap::from_json_path(path)?
        .with_interpolation(definition.map_interpolation.into());
    Ok(ScaledCompressorMap::from_design(
        map,
        &DesignPoint {
            corrected_speed: corrected_speed(inlet, speed),
            flow: corrected_flow(inlet),
            pressure_ratio: c.pressure_ratio,
            efficiency: c.isentropic_efficiency,
        },
    )?)
}

fn load_turbine(
    maps_dir: &Path,
    definition: &EngineDefinition,
    map_name: &str,
    inlet: &FlowStation,
    speed: f64,
    point: StagePoint,
) -> TurbofanResult<ScaledTurbineMap> {
    let path = maps_dir.join(format!("{map_name}.json"));
    let map =
        TurbineMap::from_json_path(path)?.with_interpolation(definition.map_interpolation.into());
    Ok(ScaledTurbineMap::from_design(
        map,
        &DesignPoint {
            corrected_speed: referred_speed(inlet, speed),
            flow: inlet.mass_flow() * inlet.total_temperature().sqrt() / inlet.total_pressure(),
            pressure_ratio: point.pressure_ratio,
            efficiency: point.efficiency,
        },
    )?)
}

fn reheat(temperature: Option<f64>) -> Reheat {
    use crate::cycle::combustor::FuelSchedule;
    match temperature {
        Some(t) => Reheat::Lit(FuelSchedule::ExitTemperature(t)),
        None => Reheat::Dry,
    }
}

impl Turbofan {
    /// Designs the engine from `definition` with the maps of this repository's
    /// resources folder ([`super::definition::resources_dir`]).
    pub fn design(definition: EngineDefinition) -> TurbofanResult<Turbofan> {
        Turbofan::design_with_resources(definition, &super::definition::resources_dir())
    }

    /// Designs the engine from `definition`: solves the design balance, sizes every
    /// element and scales the maps read from `resources/maps/` (an FMU's unpacked
    /// resources folder, for one).
    pub fn design_with_resources(
        definition: EngineDefinition,
        resources: &Path,
    ) -> TurbofanResult<Turbofan> {
        let maps_dir = resources.join("maps");
        let fuel = Fuel::new(
            definition.fuel.hydrogen_carbon_ratio,
            definition.fuel.lower_heating_value_j_kg,
        )?;
        let model = GasModel::thermally_perfect(fuel);
        let elements = Elements::new(&definition)?;
        let tt4 = definition.design_tt4()?;
        let (free_stream, ram_recovery) =
            flight_state(&model, &definition, &definition.design_flight)?;
        let reheat = reheat(definition.afterburner.design_exit_temperature_k);
        let airflow_guess = match definition.airflow_sizing {
            // A specific thrust of 1 kN/(kg/s) is typical of a reheated mixed turbofan.
            AirflowSizing::NetThrustN(thrust) => thrust / 1000.0,
            AirflowSizing::AirflowKgS(airflow) => airflow,
        };
        let bypass_guess = match definition.bypass_sizing {
            BypassSizing::MixerExtractionRatio(_) => 2.0,
            BypassSizing::BypassRatio(ratio) => ratio,
        };
        let mut unknowns = DVector::from_vec(vec![airflow_guess, bypass_guess, 2.0, 4.0]);
        let mut newton = NewtonSolver::new(
            DESIGN_UNKNOWNS,
            NewtonOptions {
                max_step_fraction: 0.3,
                max_iterations: 100,
                ..NewtonOptions::default()
            },
        );
        newton
            .set_limits::<TurbofanError>(
                &[1e-3, 0.01, 1.01, 1.01],
                &[1e4, 50.0, 30.0, 30.0],
                &[airflow_guess, 1.0, 2.0, 3.0],
            )
            .map_err(|e| TurbofanError::from_solve("design balance setup", e))?;
        let run = |x: &DVector<f64>| -> TurbofanResult<CycleState> {
            let input = CycleInput {
                free_stream: free_stream.with_mass_flow(x[0])?,
                ram_recovery,
                bypass_ratio: x[1],
                tt4,
                reheat,
            };
            let schedule = DesignSchedule {
                definition: &definition,
                turbine_pressure_ratios: [x[2], x[3]],
            };
            elements.run(&model, SizingMode::Design, &input, &schedule)
        };
        let residuals = |x: &DVector<f64>, f: &mut DVector<f64>| -> TurbofanResult<()> {
            let state = run(x)?;
            f[0] = match definition.airflow_sizing {
                AirflowSizing::NetThrustN(thrust) => (state.net_thrust() - thrust) / thrust,
                AirflowSizing::AirflowKgS(airflow) => (x[0] - airflow) / airflow,
            };
            f[1] = match definition.bypass_sizing {
                BypassSizing::MixerExtractionRatio(ratio) => {
                    (state.mixer.extraction_ratio - ratio) / ratio
                }
                BypassSizing::BypassRatio(ratio) => x[1] - ratio,
            };
            let [hp, lp] = elements.spool_balances(&state)?;
            f[2] = hp.residual;
            f[3] = lp.residual;
            Ok(())
        };
        newton
            .solve(residuals, &mut unknowns)
            .map_err(|e| TurbofanError::from_solve("design balance", e))?;
        let state = run(&unknowns)?;
        let sizing = Sizing::from_design(&state);
        let lp_speed = definition.spools.low_pressure.design_speed_rpm;
        let hp_speed = definition.spools.high_pressure.design_speed_rpm;
        let [_, _, _, hpt_point, lpt_point] = state.stages;
        let maps = Maps {
            fan: load_compressor(
                &maps_dir,
                &definition,
                &definition.fan,
                &state.inlet_duct.total,
                lp_speed,
            )?,
            lpc: load_compressor(
                &maps_dir,
                &definition,
                &definition.lpc,
                &state.core_duct.total,
                lp_speed,
            )?,
            hpc: load_compressor(
                &maps_dir,
                &definition,
                &definition.hpc,
                &state.lpc_duct.total,
                hp_speed,
            )?,
            hpt: load_turbine(
                &maps_dir,
                &definition,
                &definition.hpt.map,
                &state.burner.exit.total,
                hp_speed,
                hpt_point,
            )?,
            lpt: load_turbine(
                &maps_dir,
                &definition,
                &definition.lpt.map,
                &state.hpt_duct.total,
                lp_speed,
                lpt_point,
            )?,
        };
        let design_unknowns = DVector::from_vec(vec![
            unknowns[0],
            unknowns[1],
            lp_speed,
            hp_speed,
            maps.fan.map().design_point().rline,
            maps.lpc.map().design_point().rline,
            maps.hpc.map().design_point().rline,
            unknowns[2],
            unknowns[3],
        ]);
        let design_performance = Performance::from_state(&state, lp_speed, hp_speed);
        let design_point = OperatingPoint {
            flight: definition.design_flight,
            tt4_k: tt4,
            afterburner_temperature_k: definition.afterburner.design_exit_temperature_k,
            inlet_recovery: None,
        };
        Ok(Turbofan {
            definition,
            model,
            elements,
            maps,
            sizing,
            design_unknowns,
            design_performance,
            design_point,
        })
    }

    /// The definition the engine was designed from.
    pub fn definition(&self) -> &EngineDefinition {
        &self.definition
    }

    /// Performance at the design point.
    pub fn design_performance(&self) -> &Performance {
        &self.design_performance
    }

    /// The design point as an off-design operating point.
    pub fn design_point(&self) -> OperatingPoint {
        self.design_point
    }

    /// The design sizing (areas).
    pub fn sizing(&self) -> &Sizing {
        &self.sizing
    }

    /// The scaled maps.
    pub fn maps(&self) -> &Maps {
        &self.maps
    }

    /// The off-design unknowns at the design point.
    pub fn design_unknowns(&self) -> &DVector<f64> {
        &self.design_unknowns
    }

    /// A solver for the off-design balance starting at the design point: steps limited
    /// to 20 % of each unknown, bounds that keep the maps' extrapolation moderate.
    pub fn off_design_solver(&self) -> OffDesignSolver {
        let mut newton = NewtonSolver::new(
            OFF_DESIGN_UNKNOWNS,
            NewtonOptions {
                max_step_fraction: 0.2,
                max_iterations: 60,
                ..NewtonOptions::default()
            },
        );
        let (lower, upper, typical) = self.limits();
        // The bounds are finite and ordered by construction.
        let _ = newton.set_limits::<TurbofanError>(&lower, &upper, &typical);
        OffDesignSolver {
            newton,
            unknowns: self.design_unknowns.clone(),
            converged: self.design_unknowns.clone(),
            converged_point: self.design_point,
        }
    }

    /// Bounds and typical magnitudes of the off-design unknowns.
    pub(crate) fn limits(
        &self,
    ) -> (
        [f64; OFF_DESIGN_UNKNOWNS],
        [f64; OFF_DESIGN_UNKNOWNS],
        [f64; OFF_DESIGN_UNKNOWNS],
    ) {
        let d = &self.design_unknowns;
        (
            [
                1e-3 * d[0],
                0.02,
                0.05 * d[2],
                0.05 * d[3],
                0.0,
                0.0,
                0.0,
                1.001,
                1.001,
            ],
            [
                10.0 * d[0],
                50.0,
                1.6 * d[2],
                1.6 * d[3],
                4.0,
                4.0,
                4.0,
                30.0,
                30.0,
            ],
            [d[0], d[1], d[2], d[3], 1.0, 1.0, 1.0, d[7], d[8]],
        )
    }

    /// The element chain at off-design unknowns `x`, with statics at every exit or not.
    pub(crate) fn evaluate(
        &self,
        free_stream: &FreeStream,
        ram_recovery: f64,
        point: &OperatingPoint,
        x: &DVector<f64>,
        statics: bool,
    ) -> TurbofanResult<CycleState> {
        let input = CycleInput {
            free_stream: free_stream.with_mass_flow(x[0])?,
            ram_recovery,
            bypass_ratio: x[1],
            tt4: point.tt4_k,
            reheat: reheat(point.afterburner_temperature_k),
        };
        let schedule = MapSchedule {
            maps: &self.maps,
            speeds: [x[2], x[3]],
            rlines: [x[4], x[5], x[6]],
            turbine_pressure_ratios: [x[7], x[8]],
        };
        let mode = SizingMode::OffDesign {
            sizing: &self.sizing,
            statics,
        };
        self.elements.run(&self.model, mode, &input, &schedule)
    }

    /// Residuals of the off-design balance at `state`, except the spool balances (the
    /// transient integrates those): nozzle throat, mixer, map flows.
    pub(crate) fn flow_residuals(&self, state: &CycleState) -> [f64; 7] {
        let scheduled_throat = self.sizing.nozzle_throat_area
            * (state.afterburner.exit.total.total_temperature()
                / self.sizing.nozzle_design_temperature)
                .sqrt();
        let map_residual = |actual: f64, stage: usize| {
            let map = state.stages[stage].map_flow.unwrap_or(actual);
            (actual - map) / map
        };
        [
            (state.nozzle.throat_area() - scheduled_throat) / scheduled_throat,
            state.mixer.static_pressure_residual,
            map_residual(state.fan.corrected_flow, 0),
            map_residual(state.lpc.corrected_flow, 1),
            map_residual(state.hpc.corrected_flow, 2),
            map_residual(state.hpt.flow_parameter, 3),
            map_residual(state.lpt.flow_parameter, 4),
        ]
    }

    /// Net powers of the HP and LP spools (W; positive accelerates).
    pub(crate) fn spool_net_powers(&self, state: &CycleState) -> TurbofanResult<[f64; 2]> {
        Ok(self.elements.spool_balances(state)?.map(|b| b.net_power))
    }

    /// The free stream (unit airflow) and inlet recovery at a flight condition.
    pub(crate) fn flight_state(&self, point: &OperatingPoint) -> TurbofanResult<(FreeStream, f64)> {
        let (free_stream, own_recovery) =
            flight_state(&self.model, &self.definition, &point.flight)?;
        let recovery = match point.inlet_recovery {
            Some(r) => RangeError::check("inlet total-pressure recovery Pt2/Pt0", r, 0.01, 1.0)?,
            None => own_recovery,
        };
        Ok((free_stream, recovery))
    }

    /// Solves the off-design balance at `point`, starting from the solver's last
    /// converged unknowns (a warm start). On failure the solver keeps its last
    /// converged unknowns.
    pub fn solve(
        &self,
        solver: &mut OffDesignSolver,
        point: &OperatingPoint,
    ) -> TurbofanResult<OffDesignSolution> {
        RangeError::check("Tt4, K", point.tt4_k, 200.0, 2500.0)?;
        if let Some(t) = point.afterburner_temperature_k {
            RangeError::check("afterburner exit temperature, K", t, 200.0, 2600.0)?;
        }
        let (free_stream, ram_recovery) = self.flight_state(point)?;
        solver.unknowns.copy_from(&solver.converged);
        let residuals = |x: &DVector<f64>, f: &mut DVector<f64>| -> TurbofanResult<()> {
            let state = self.evaluate(&free_stream, ram_recovery, point, x, false)?;
            let flows = self.flow_residuals(&state);
            let spools = self.elements.spool_balances(&state)?.map(|b| b.residual);
            for (i, value) in flows.iter().chain(spools.iter()).enumerate() {
                f[i] = *value;
            }
            Ok(())
        };
        let report = match solver.newton.solve(residuals, &mut solver.unknowns) {
            Ok(report) => report,
            Err(error) => return Err(self.named_failure(error, &solver.unknowns)),
        };
        let solution =
            self.solution(&free_stream, ram_recovery, point, &solver.unknowns, report)?;
        solver.converged.copy_from(&solver.unknowns);
        solver.converged_point = *point;
        Ok(solution)
    }

    /// A failed off-design solve as a named limit where the best point found has an
    /// unknown on its bound (the engine cannot reach the point without crossing it).
    fn named_failure(
        &self,
        error: SolveError<TurbofanError>,
        best: &DVector<f64>,
    ) -> TurbofanError {
        if let SolveError::NotConverged { .. } = error {
            let (lower, upper, _) = self.limits();
            for (i, name) in UNKNOWN_NAMES.iter().enumerate() {
                let margin = 1e-9 * (upper[i] - lower[i]);
                if best[i] <= lower[i] + margin || best[i] >= upper[i] - margin {
                    return TurbofanError::OutOfRange(RangeError {
                        quantity: name,
                        value: best[i],
                        min: lower[i],
                        max: upper[i],
                    });
                }
            }
        }
        TurbofanError::from_solve("off-design balance", error)
    }

    /// The converged point's solution.
    fn solution(
        &self,
        free_stream: &FreeStream,
        ram_recovery: f64,
        point: &OperatingPoint,
        x: &DVector<f64>,
        report: SolveReport,
    ) -> TurbofanResult<OffDesignSolution> {
        let state = self.evaluate(free_stream, ram_recovery, point, x, false)?;
        let performance = Performance::from_state(&state, x[2], x[3]);
        let [fan, lpc, hpc] = self.compressor_operations(&state, x)?;
        let limits = &self.definition.limits;
        Ok(OffDesignSolution {
            point: *point,
            fan,
            lpc,
            hpc,
            limits_exceeded: LimitsExceeded {
                n1: performance.n1_rpm > limits.max_n1_rpm,
                n2: performance.n2_rpm > limits.max_n2_rpm,
                tt4: performance.tt4_k > limits.max_tt4_k,
                tt2: performance.tt2_k > limits.max_tt2_k,
                compressor_stall: [
                    (&self.maps.fan, x[4]),
                    (&self.maps.lpc, x[5]),
                    (&self.maps.hpc, x[6]),
                ]
                .iter()
                .any(|(map, rline)| *rline < map.map().stall_rline()),
            },
            performance,
            iterations: report.iterations,
            residual_evaluations: report.residual_evaluations,
        })
    }

    /// Fan, LPC and HPC operation (R-line, map speed, surge margins) at `state`, the
    /// evaluation of off-design unknowns `x`.
    pub fn compressor_operations(
        &self,
        state: &CycleState,
        x: &DVector<f64>,
    ) -> TurbofanResult<[CompressorOperation; 3]> {
        let operation = |map: &ScaledCompressorMap,
                         inlet: &FlowStation,
                         speed: f64,
                         rline: f64|
         -> TurbofanResult<CompressorOperation> {
            let corrected = corrected_speed(inlet, speed);
            let SurgeMargins {
                constant_speed,
                constant_flow,
                ..
            } = map.surge_margins(corrected, rline)?;
            Ok(CompressorOperation {
                rline,
                map_speed: corrected / map.scalars().speed,
                surge_margin_constant_speed: constant_speed,
                surge_margin_constant_flow: constant_flow,
            })
        };
        Ok([
            operation(&self.maps.fan, &state.inlet_duct.total, x[2], x[4])?,
            operation(&self.maps.lpc, &state.core_duct.total, x[2], x[5])?,
            operation(&self.maps.hpc, &state.lpc_duct.total, x[3], x[6])?,
        ])
    }

    /// Every element's state at a solved point, with static states at every exit.
    pub fn cycle_state(
        &self,
        point: &OperatingPoint,
        unknowns: &DVector<f64>,
    ) -> TurbofanResult<CycleState> {
        let (free_stream, ram_recovery) = self.flight_state(point)?;
        self.evaluate(&free_stream, ram_recovery, point, unknowns, true)
    }
}
