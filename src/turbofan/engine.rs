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
//! **Off-design** (9 unknowns, [`OffDesignUnknowns`]): W, BPR, N1, N2, the R-lines of fan,
//! LPC and HPC, the HPT and LPT pressure ratios; residuals: nozzle throat area required for the flow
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
use super::variable_geometry;
use crate::atmosphere;
use crate::cycle::afterburner::Reheat;
use crate::cycle::compressor::{corrected_flow, corrected_speed};
use crate::cycle::inlet::FreeStream;
use crate::error::RangeError;
use crate::gas::{FlowStation, Fuel, GasModel};
use crate::solver::{NewtonOptions, NewtonSolver, SolveError, SolveReport};

use super::unknowns::{
    entries, Bounds, CompressorSet, DesignResiduals, DesignUnknowns, FlowResiduals, Layout,
    OffDesignResiduals, OffDesignUnknowns, SolverVector, SpoolPair, TurbineSet,
    OFF_DESIGN_UNKNOWN_NAMES,
};

/// Highest flight Mach number accepted (the TBCC turbine leg's Mach 3.6, issue 12).
pub const MAX_FLIGHT_MACH: f64 = 3.6;

/// Referred turbine speed N/sqrt(Tt), rpm/sqrt(K).
fn referred_speed(inlet: &FlowStation, speed: f64) -> f64 {
    speed / inlet.total_temperature().sqrt()
}

/// A compressor's map with its corrected speed and R-line.
type CompressorMapPoint<'a> = (&'a ScaledCompressorMap, f64, f64);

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
    fn from_state(state: &CycleState, speeds: SpoolPair<f64>) -> Performance {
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
            n1_rpm: speeds.low,
            n2_rpm: speeds.high,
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
    /// Finite-difference Jacobians taken (0 when a warm start reuses the last one).
    pub jacobian_evaluations: usize,
}

/// A Newton solver for the off-design balance with the last converged unknowns, for
/// warm starts. One per engine and thread.
#[derive(Debug, Clone, Serialize, serde::Deserialize)]
pub struct OffDesignSolver {
    newton: NewtonSolver,
    /// The iterate, as the solver's vector.
    unknowns: DVector<f64>,
    converged: OffDesignUnknowns<f64>,
    converged_point: OperatingPoint,
}

impl OffDesignSolver {
    /// The last converged unknowns.
    pub fn converged_unknowns(&self) -> &OffDesignUnknowns<f64> {
        &self.converged
    }

    /// The operating point of the last converged unknowns.
    pub fn converged_point(&self) -> &OperatingPoint {
        &self.converged_point
    }

    /// Starts the next solve from `unknowns` converged at `point` (e.g. a solution
    /// kept elsewhere).
    pub fn set_start(&mut self, point: &OperatingPoint, unknowns: &OffDesignUnknowns<f64>) {
        self.converged = *unknowns;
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
    design_unknowns: OffDesignUnknowns<f64>,
    design_performance: Performance,
    design_point: OperatingPoint,
}

/// Fixed pressure ratios and efficiencies (design).
struct DesignSchedule<'a> {
    definition: &'a EngineDefinition,
    turbine_pressure_ratios: TurbineSet<f64>,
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
            TurbineStage::Hpt => (&self.definition.hpt, self.turbine_pressure_ratios.hpt),
            TurbineStage::Lpt => (&self.definition.lpt, self.turbine_pressure_ratios.lpt),
        };
        Ok(StagePoint {
            pressure_ratio,
            efficiency: definition.isentropic_efficiency,
            map_flow: None,
        })
    }
}

/// Map lookups at the off-design unknowns, with the vane schedules' modifiers.
struct MapSchedule<'a> {
    maps: &'a Maps,
    definition: &'a EngineDefinition,
    unknowns: &'a OffDesignUnknowns<f64>,
}

impl StageSchedule for MapSchedule<'_> {
    fn compressor(
        &self,
        stage: CompressorStage,
        inlet: &FlowStation,
    ) -> TurbofanResult<StagePoint> {
        let OffDesignUnknowns { speeds, rlines, .. } = self.unknowns;
        let d = self.definition;
        let (map, compressor, speed, rline) = match stage {
            CompressorStage::Fan => (&self.maps.fan, &d.fan, speeds.low, rlines.fan),
            CompressorStage::Lpc => (&self.maps.lpc, &d.lpc, speeds.low, rlines.lpc),
            CompressorStage::Hpc => (&self.maps.hpc, &d.hpc, speeds.high, rlines.hpc),
        };
        let corrected = corrected_speed(inlet, speed);
        let point = map.lookup(corrected, rline)?;
        let (pressure_ratio, flow, efficiency) = (
            point.pressure_ratio.value,
            point.corrected_flow.value,
            point.efficiency.value,
        );
        // Fixed geometry keeps the map's values untouched (bit for bit).
        let (pressure_ratio, flow, efficiency) = match &compressor.variable_geometry {
            None => (pressure_ratio, flow, efficiency),
            Some(schedule) => {
                let design_speed = map.scalars().speed * map.map().design_point().speed;
                variable_geometry::modified(
                    schedule.modifiers(corrected / design_speed),
                    pressure_ratio,
                    flow,
                    efficiency,
                )
            }
        };
        Ok(StagePoint {
            pressure_ratio,
            efficiency,
            map_flow: Some(flow),
        })
    }

    fn turbine(&self, stage: TurbineStage, inlet: &FlowStation) -> TurbofanResult<StagePoint> {
        let OffDesignUnknowns {
            speeds,
            turbine_pressure_ratios: ratios,
            ..
        } = self.unknowns;
        let (map, speed, pressure_ratio) = match stage {
            TurbineStage::Hpt => (&self.maps.hpt, speeds.high, ratios.hpt),
            TurbineStage::Lpt => (&self.maps.lpt, speeds.low, ratios.lpt),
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
    /// resources folder ([`crate::resources::repository`]).
    pub fn design(definition: EngineDefinition) -> TurbofanResult<Turbofan> {
        Turbofan::design_with_resources(definition, &crate::resources::repository())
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
        let model = GasModel::thermally_perfect(fuel).with_chemistry(definition.fuel.chemistry);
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
        let bounds = Bounds {
            lower: DesignUnknowns {
                airflow: 1e-3,
                bypass_ratio: 0.01,
                turbine_pressure_ratios: TurbineSet {
                    hpt: 1.01,
                    lpt: 1.01,
                },
            },
            upper: DesignUnknowns {
                airflow: 1e4,
                bypass_ratio: 50.0,
                turbine_pressure_ratios: TurbineSet {
                    hpt: 30.0,
                    lpt: 30.0,
                },
            },
            typical: DesignUnknowns {
                airflow: airflow_guess,
                bypass_ratio: 1.0,
                turbine_pressure_ratios: TurbineSet { hpt: 2.0, lpt: 3.0 },
            },
        };
        let mut newton = bounds
            .solver(NewtonOptions {
                max_step_fraction: 0.3,
                max_iterations: 100,
                ..NewtonOptions::default()
            })
            .map_err(|e| TurbofanError::from_solve("design balance setup", e))?;
        // The turbines expand the core to about the bypass stream's pressure (the fan's
        // ratio) times the extraction ratio: a start the bypass-sized mixer can match.
        let core_to_bypass = match definition.bypass_sizing {
            BypassSizing::MixerExtractionRatio(ratio) => ratio,
            BypassSizing::BypassRatio(_) => 1.0,
        };
        let turbines_ratio =
            definition.lpc.pressure_ratio * definition.hpc.pressure_ratio / core_to_bypass;
        let mut unknowns = DesignUnknowns {
            airflow: airflow_guess,
            bypass_ratio: bypass_guess,
            turbine_pressure_ratios: TurbineSet {
                hpt: 2.0,
                lpt: (turbines_ratio / 2.0).clamp(1.1, 30.0),
            },
        }
        .to_vector();
        let run = |x: &DesignUnknowns<f64>| -> TurbofanResult<CycleState> {
            let input = CycleInput {
                free_stream: free_stream.with_mass_flow(x.airflow)?,
                ram_recovery,
                bypass_ratio: x.bypass_ratio,
                tt4,
                reheat,
            };
            let schedule = DesignSchedule {
                definition: &definition,
                turbine_pressure_ratios: x.turbine_pressure_ratios,
            };
            elements.run(&model, SizingMode::Design, &input, &schedule)
        };
        let residuals = |x: &DVector<f64>, f: &mut DVector<f64>| -> TurbofanResult<()> {
            let x = DesignUnknowns::from_vector(x);
            let state = run(&x)?;
            let spools = elements.spool_balances(&state)?;
            DesignResiduals {
                airflow_sizing: match definition.airflow_sizing {
                    AirflowSizing::NetThrustN(thrust) => (state.net_thrust() - thrust) / thrust,
                    AirflowSizing::AirflowKgS(airflow) => (x.airflow - airflow) / airflow,
                },
                bypass_sizing: match definition.bypass_sizing {
                    BypassSizing::MixerExtractionRatio(ratio) => {
                        (state.mixer.extraction_ratio - ratio) / ratio
                    }
                    BypassSizing::BypassRatio(ratio) => x.bypass_ratio - ratio,
                },
                high_spool_power: spools.high.residual,
                low_spool_power: spools.low.residual,
            }
            .write(f.as_mut_slice());
            Ok(())
        };
        newton
            .solve(residuals, &mut unknowns)
            .map_err(|e| TurbofanError::from_solve("design balance", e))?;
        let unknowns = DesignUnknowns::from_vector(&unknowns);
        let state = run(&unknowns)?;
        let sizing = Sizing::from_design(&state);
        let speeds = definition.design_speeds();
        let (lp_speed, hp_speed) = (speeds.low, speeds.high);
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
        let design_unknowns = OffDesignUnknowns {
            airflow: unknowns.airflow,
            bypass_ratio: unknowns.bypass_ratio,
            speeds,
            rlines: CompressorSet {
                fan: maps.fan.map().design_point().rline,
                lpc: maps.lpc.map().design_point().rline,
                hpc: maps.hpc.map().design_point().rline,
            },
            turbine_pressure_ratios: unknowns.turbine_pressure_ratios,
        };
        let design_performance = Performance::from_state(&state, speeds);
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
    pub fn design_unknowns(&self) -> &OffDesignUnknowns<f64> {
        &self.design_unknowns
    }

    /// A solver for the off-design balance starting at the design point: steps limited
    /// to 20 % of each unknown, bounds that keep the maps' extrapolation moderate, a new
    /// Jacobian only when a step shrinks the residual by less than a factor 0.8.
    pub fn off_design_solver(&self) -> OffDesignSolver {
        let mut newton = NewtonSolver::new(
            OffDesignUnknowns::<f64>::LEN,
            NewtonOptions {
                max_step_fraction: 0.2,
                max_iterations: 60,
                // At the default 0.7 the cold point of tbcc_turbofan.json took three
                // finite-difference Jacobians of 9 chains each (38 chains); Broyden's
                // updates carry it with one (24 chains, 12 iterations), and the benches'
                // 200-point sweeps converge the same points (`cargo bench --bench turbofan`).
                refresh_ratio: 0.8,
                ..NewtonOptions::default()
            },
        );
        // The bounds are finite and ordered by construction.
        let _ = self.limits().set_on::<TurbofanError>(&mut newton);
        OffDesignSolver {
            newton,
            unknowns: self.design_unknowns.to_vector(),
            converged: self.design_unknowns,
            converged_point: self.design_point,
        }
    }

    /// Bounds and typical magnitudes of the off-design unknowns.
    pub(crate) fn limits(&self) -> Bounds<OffDesignUnknowns<f64>> {
        let d = &self.design_unknowns;
        let rlines = |value| CompressorSet {
            fan: value,
            lpc: value,
            hpc: value,
        };
        let turbines = |value| TurbineSet {
            hpt: value,
            lpt: value,
        };
        Bounds {
            lower: OffDesignUnknowns {
                airflow: 1e-3 * d.airflow,
                bypass_ratio: 0.02,
                speeds: d.speeds.map(|n| 0.05 * n),
                rlines: rlines(0.0),
                turbine_pressure_ratios: turbines(1.001),
            },
            upper: OffDesignUnknowns {
                airflow: 10.0 * d.airflow,
                bypass_ratio: 50.0,
                speeds: d.speeds.map(|n| 1.6 * n),
                rlines: rlines(4.0),
                turbine_pressure_ratios: turbines(30.0),
            },
            typical: OffDesignUnknowns {
                rlines: rlines(1.0),
                ..*d
            },
        }
    }

    /// The element chain at off-design unknowns `x`, with statics at every exit or not.
    pub(crate) fn evaluate(
        &self,
        free_stream: &FreeStream,
        ram_recovery: f64,
        point: &OperatingPoint,
        x: &OffDesignUnknowns<f64>,
        statics: bool,
    ) -> TurbofanResult<CycleState> {
        let input = CycleInput {
            free_stream: free_stream.with_mass_flow(x.airflow)?,
            ram_recovery,
            bypass_ratio: x.bypass_ratio,
            tt4: point.tt4_k,
            reheat: reheat(point.afterburner_temperature_k),
        };
        let schedule = MapSchedule {
            maps: &self.maps,
            definition: &self.definition,
            unknowns: x,
        };
        let mode = SizingMode::OffDesign {
            sizing: &self.sizing,
            statics,
        };
        self.elements.run(&self.model, mode, &input, &schedule)
    }

    /// Residuals of the off-design balance at `state`, except the spool balances (the
    /// transient integrates those): nozzle throat, mixer, map flows.
    pub(crate) fn flow_residuals(&self, state: &CycleState) -> FlowResiduals<f64> {
        let scheduled_throat = self.sizing.nozzle_throat_area()
            * (state.afterburner.exit.total.total_temperature()
                / self.sizing.nozzle_design_temperature())
            .sqrt();
        let map_residual = |actual: f64, stage: usize| {
            let map = state.stages[stage].map_flow.unwrap_or(actual);
            (actual - map) / map
        };
        FlowResiduals {
            nozzle_throat: (state.nozzle.throat_area() - scheduled_throat) / scheduled_throat,
            mixer_static_pressure: state.mixer.static_pressure_residual,
            compressor_flows: CompressorSet {
                fan: map_residual(state.fan.corrected_flow, 0),
                lpc: map_residual(state.lpc.corrected_flow, 1),
                hpc: map_residual(state.hpc.corrected_flow, 2),
            },
            turbine_flows: TurbineSet {
                hpt: map_residual(state.hpt.flow_parameter, 3),
                lpt: map_residual(state.lpt.flow_parameter, 4),
            },
        }
    }

    /// Residuals of the off-design balance at `state`.
    fn off_design_residuals_of(
        &self,
        state: &CycleState,
    ) -> TurbofanResult<OffDesignResiduals<f64>> {
        let spools = self.elements.spool_balances(state)?;
        Ok(OffDesignResiduals {
            flow: self.flow_residuals(state),
            high_spool_power: spools.high.residual,
            low_spool_power: spools.low.residual,
        })
    }

    /// Residuals of the off-design balance at `point` and `unknowns`, with static states
    /// at every element exit (`statics`) or only at the mixer and nozzle, as the solve
    /// has them (the residuals are the same; the statics check every area for choking).
    pub fn off_design_residuals(
        &self,
        point: &OperatingPoint,
        unknowns: &OffDesignUnknowns<f64>,
        statics: bool,
    ) -> TurbofanResult<OffDesignResiduals<f64>> {
        let (free_stream, ram_recovery) = self.flight_state(point)?;
        let state = self.evaluate(&free_stream, ram_recovery, point, unknowns, statics)?;
        self.off_design_residuals_of(&state)
    }

    /// Net power of each spool (W; positive accelerates).
    pub(crate) fn spool_net_powers(&self, state: &CycleState) -> TurbofanResult<SpoolPair<f64>> {
        Ok(self.elements.spool_balances(state)?.map(|b| b.net_power))
    }

    /// Free-stream (and fan-face) total temperature at a flight condition, K.
    pub(crate) fn flight_total_temperature(&self, flight: &FlightCondition) -> TurbofanResult<f64> {
        let (free_stream, _) = flight_state(&self.model, &self.definition, flight)?;
        Ok(free_stream.station.total_temperature())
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
        solver.converged.write(solver.unknowns.as_mut_slice());
        let residuals = |x: &DVector<f64>, f: &mut DVector<f64>| -> TurbofanResult<()> {
            let x = OffDesignUnknowns::from_vector(x);
            let state = self.evaluate(&free_stream, ram_recovery, point, &x, false)?;
            self.off_design_residuals_of(&state)?
                .write(f.as_mut_slice());
            Ok(())
        };
        let report = solver.newton.solve(residuals, &mut solver.unknowns);
        let unknowns = OffDesignUnknowns::from_vector(&solver.unknowns);
        let report = match report {
            Ok(report) => report,
            Err(error) => return Err(self.named_failure(error, &unknowns)),
        };
        let solution = self.solution(&free_stream, ram_recovery, point, &unknowns, report)?;
        solver.converged = unknowns;
        solver.converged_point = *point;
        Ok(solution)
    }

    /// A failed off-design solve as a named limit where the best point found has an
    /// unknown on its bound (the engine cannot reach the point without crossing it).
    fn named_failure(
        &self,
        error: SolveError<TurbofanError>,
        best: &OffDesignUnknowns<f64>,
    ) -> TurbofanError {
        if let SolveError::NotConverged { .. } = error {
            let Bounds { lower, upper, .. } = self.limits().map(|b| entries(&b));
            let names = entries(&OFF_DESIGN_UNKNOWN_NAMES);
            for (i, (quantity, value)) in names.into_iter().zip(entries(best)).enumerate() {
                let margin = 1e-9 * (upper[i] - lower[i]);
                if value <= lower[i] + margin || value >= upper[i] - margin {
                    return TurbofanError::OutOfRange(RangeError {
                        quantity,
                        value,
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
        x: &OffDesignUnknowns<f64>,
        report: SolveReport,
    ) -> TurbofanResult<OffDesignSolution> {
        let state = self.evaluate(free_stream, ram_recovery, point, x, false)?;
        let performance = Performance::from_state(&state, x.speeds);
        let CompressorSet { fan, lpc, hpc } = self.compressor_operations(&state, x)?;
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
                    (&self.maps.fan, x.rlines.fan),
                    (&self.maps.lpc, x.rlines.lpc),
                    (&self.maps.hpc, x.rlines.hpc),
                ]
                .iter()
                .any(|(map, rline)| *rline < map.map().stall_rline()),
            },
            performance,
            iterations: report.iterations,
            residual_evaluations: report.residual_evaluations,
            jacobian_evaluations: report.jacobian_evaluations,
        })
    }

    /// Fan, LPC and HPC operation (R-line, map speed, surge margins) at `state`, the
    /// evaluation of off-design unknowns `x`.
    pub fn compressor_operations(
        &self,
        state: &CycleState,
        x: &OffDesignUnknowns<f64>,
    ) -> TurbofanResult<CompressorSet<CompressorOperation>> {
        let operation = |(map, corrected, rline): CompressorMapPoint| -> TurbofanResult<_> {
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
        let CompressorSet { fan, lpc, hpc } = self.compressor_map_points(state, x);
        Ok(CompressorSet {
            fan: operation(fan)?,
            lpc: operation(lpc)?,
            hpc: operation(hpc)?,
        })
    }

    /// The lowest surge margin at constant speed (SMN, percent) of the fan, LPC and HPC at
    /// `state`, the evaluation of `x`: [`Turbofan::compressor_operations`]'s
    /// `surge_margin_constant_speed`, without the constant-flow margins' stall-line
    /// searches (what a running engine reports each step).
    pub fn lowest_constant_speed_surge_margin(
        &self,
        state: &CycleState,
        x: &OffDesignUnknowns<f64>,
    ) -> TurbofanResult<f64> {
        let mut lowest = f64::INFINITY;
        for (map, corrected, rline) in self.compressor_map_points(state, x).iter() {
            lowest = lowest.min(map.constant_speed_surge_margin(*corrected, *rline)?);
        }
        Ok(lowest)
    }

    /// Each compressor's map with its corrected speed and R-line at `state`, the evaluation
    /// of `x`.
    fn compressor_map_points(
        &self,
        state: &CycleState,
        x: &OffDesignUnknowns<f64>,
    ) -> CompressorSet<CompressorMapPoint<'_>> {
        let OffDesignUnknowns { speeds, rlines, .. } = x;
        let point = |map, inlet, speed, rline| (map, corrected_speed(inlet, speed), rline);
        CompressorSet {
            fan: point(
                &self.maps.fan,
                &state.inlet_duct.total,
                speeds.low,
                rlines.fan,
            ),
            lpc: point(
                &self.maps.lpc,
                &state.core_duct.total,
                speeds.low,
                rlines.lpc,
            ),
            hpc: point(
                &self.maps.hpc,
                &state.lpc_duct.total,
                speeds.high,
                rlines.hpc,
            ),
        }
    }

    /// Every element's state at a solved point, with static states at every exit.
    pub fn cycle_state(
        &self,
        point: &OperatingPoint,
        unknowns: &OffDesignUnknowns<f64>,
    ) -> TurbofanResult<CycleState> {
        let (free_stream, ram_recovery) = self.flight_state(point)?;
        self.evaluate(&free_stream, ram_recovery, point, unknowns, true)
    }
}
