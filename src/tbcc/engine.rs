//! The combined engine in time: the dynamic state of one installed TBCC and the
//! quasi-steady flow balance solved at each sub-step (docs/tbcc.md).
//!
//! Each sub-step of length dt, in flow order:
//!
//! 1. Free stream (station 0): U.S. Standard Atmosphere 1976 with the temperature offset;
//!    the fan-face total temperature Tt2 = Tt0 (adiabatic inlet) drives the mode logic
//!    ([`super::mode`]), which moves the air valve at its rate limit.
//! 2. Inlet ([`crate::inlet`]): the engines' corrected-flow demand: the turbofan's of the
//!    last sub-step (a one-sub-step lag that breaks the inlet-engine loop), and with the
//!    ramjet lit in supersonic flight `(1 - x) D_tf + x S`: the ramjet takes the valve's
//!    share x of the critical supply S whole. The inlet dumps an excess through its
//!    bypass doors (beyond their capacity it runs subcritical) and runs supercritical
//!    when more is asked than it supplies.
//! 3. Turbofan ([`crate::turbofan`]): behind the inlet's recovery Pt2/Pt0, power lever
//!    `throttle (1 - x)` (x the valve position, so the turbofan reaches idle as the valve
//!    closes its duct), spool speeds integrated by the rotor dynamics
//!    ([`crate::turbofan::transient`], explicit Euler: the flow balanced at a sub-step's
//!    starting speeds gives its outputs and the accelerations); when that cannot be solved, the
//!    steady balance with continuation re-trims the spools. Afterburner light-off waits
//!    for the manifold to fill (Xue et al. 2005: a fill delay of the reheat manifold
//!    before light-off).
//! 4. Air valve ([`crate::installation::flow_split`]): the turbofan takes at most its
//!    demand W_tf of the offered `(1 - x) W2`; when it gets less (the valve closing its
//!    duct) its flow, fuel and exhaust scale with the fraction taken (assumed: the
//!    starved turbofan as a proportionally smaller engine at the same corrected point).
//!    The ramjet takes what the valve offers once lit; unlit, its duct's air is dumped.
//! 5. Ramjet ([`crate::ramjet`]) at the controller's equivalence ratio; thermal choking
//!    lowers the fuel to just below the choking heat release.
//! 6. Shared nozzle ([`crate::installation::shared_nozzle`]) with the streams that flow;
//!    F_N = F_g - (W_tf + W_rj) V0; spillage, bleed, bypass-door and base drags;
//!    installed thrust F_N - D ([`crate::installation::performance`]).
//! 7. Controller ([`super::controller`]): ramjet fuel.
//!
//! After the turbofan has shut down its spools run down with [`SPOOL_RUNDOWN_TIME`]
//! (windmilling is not modelled); a relight re-trims it at the flight condition.

use serde::{Deserialize, Serialize};

use super::controller::FuelController;
use super::mode::{Mode, ModeCommand, ModeEvent, ModeEvents, ModeInputs, ModeLogic, ModeSchedule};
use super::plant::Plant;
use super::TbccError;
use crate::atmosphere;
use crate::gas::{Gas, GasError};
use crate::inlet::drag::{
    bleed_drag, spillage_drag, DEFAULT_BLEED_EXIT_ANGLE, DEFAULT_BYPASS_EXIT_ANGLE,
};
use crate::inlet::{EngineDemand, FlightCondition, InletSolution};
use crate::installation::{
    installed_performance, nozzle_base_drag, split_engine_flow, DuctAcceptance, InstallationDrags,
    NozzleStream,
};
use crate::ramjet::{RamjetError, RamjetSolution};
use crate::turbofan::cycle::CycleState;
use crate::turbofan::definition::AltitudeKind;
use crate::turbofan::transient::Transient;
use crate::turbofan::{OffDesignSolver, OperatingPoint, PowerSetting, SpoolPair, TurbofanError};

/// Time constant of the spool run-down after shutdown, s (assumed).
pub const SPOOL_RUNDOWN_TIME: f64 = 3.0;
/// Reheat manifold fill time before light-off, s (the order of Xue et al. 2005).
pub const AFTERBURNER_FILL_TIME: f64 = 0.4;
/// Smallest stream through the shared nozzle, as a fraction of the inlet's engine flow.
const MIN_STREAM_FRACTION: f64 = 1e-3;
/// Highest flight Mach number the turbofan is solved at.
const TURBOFAN_MAX_MACH: f64 = crate::turbofan::engine::MAX_FLIGHT_MACH;

/// The inputs of one communication step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EngineInputs {
    pub mach: f64,
    /// Geometric altitude, m.
    pub altitude: f64,
    /// Temperature offset from the standard day, K.
    pub delta_isa: f64,
    pub throttle: f64,
    pub afterburner: f64,
    pub command: ModeCommand,
}

/// Everything the engine reports after a sub-step (one engine).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct EngineOutputs {
    pub installed_thrust: f64,
    pub net_thrust: f64,
    pub gross_thrust: f64,
    pub spillage_drag: f64,
    pub bleed_drag: f64,
    pub bypass_drag: f64,
    pub base_drag: f64,
    pub total_drag: f64,
    pub captured_flow: f64,
    pub turbofan_flow: f64,
    pub ramjet_flow: f64,
    pub spilled_flow: f64,
    pub bleed_flow: f64,
    pub bypass_door_flow: f64,
    pub fuel_flow: f64,
    pub turbofan_fuel_flow: f64,
    pub ramjet_fuel_flow: f64,
    /// kg/(N h); 0 unless the installed thrust is positive.
    pub installed_sfc: f64,
    /// s; 0 unless the installed thrust is positive and fuel flows.
    pub installed_isp: f64,
    pub inlet_recovery: f64,
    pub inlet_shock_recovery: f64,
    pub tt2: f64,
    pub pt2: f64,
    pub mass_flow_ratio: f64,
    pub inlet_unstarted: bool,
    /// Percent of design speed.
    pub n1: f64,
    pub n2: f64,
    pub turbofan_tt4: f64,
    /// Smallest constant-speed surge margin of fan, LPC and HPC (0 when not running).
    pub surge_margin: f64,
    pub ramjet_tt4: f64,
    pub equivalence_ratio: f64,
    pub mode: i32,
    pub transition_fraction: f64,
    pub over_temperature: bool,
}

/// What went wrong but did not stop the step (reported as fmi2Warning).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StepNotes {
    pub events: ModeEvents,
    /// The first warning of the step.
    pub warning: Option<String>,
}

impl StepNotes {
    fn warn(&mut self, message: impl FnOnce() -> String) {
        if self.warning.is_none() {
            self.warning = Some(message());
        }
    }
}

/// The turbofan's dynamic state.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct TurbofanState {
    /// Steady solver for trims (its last converged point is the warm start).
    steady: OffDesignSolver,
    /// Spool dynamics; `None` until trimmed (start, relight, or after a failure).
    transient: Option<Transient>,
    /// Spool speeds, rpm (run down while shut down).
    speeds: SpoolPair<f64>,
    /// Corrected airflow demand at the fan face, kg/s (for the next sub-step's inlet).
    corrected_demand: f64,
    /// Reheat manifold fill, 0 empty to 1 full (lit).
    afterburner_fill: f64,
    /// Power lever of the last solved sub-step, and the lowest the lever may go this
    /// transition (see [`EngineState::turbofan_part`]).
    last_lever: f64,
    lever_floor: f64,
    /// The last solved sub-step, held while the valve closes the duct of a turbofan that
    /// can no longer be solved (not saved with FMU states: a restored engine without it
    /// reports the turbofan as not solved instead).
    #[serde(skip)]
    last_part: Option<TurbofanPart>,
    /// The last solved point is being held (see `last_part`).
    holding: bool,
}

impl TurbofanState {
    /// The turbofan at power lever `lever` (0..1, times the throttle and reheat demands)
    /// behind `inlet`: a spool-dynamics step of `dt` (0: the current speeds), or a trim of
    /// the steady balance when there is no transient yet or its step fails.
    fn solve(
        &mut self,
        plant: &Plant,
        inputs: &EngineInputs,
        inlet: &InletSolution,
        lever: f64,
        dt: f64,
    ) -> Result<TurbofanPart, TurbofanError> {
        let engine = &plant.turbofan;
        if inputs.mach > TURBOFAN_MAX_MACH {
            return Err(TurbofanError::OutOfRange(crate::error::RangeError {
                quantity: "flight Mach number of the turbofan",
                value: inputs.mach,
                min: 0.0,
                max: TURBOFAN_MAX_MACH,
            }));
        }
        let lit = self.afterburner_fill >= 1.0;
        let mut point = engine.operating_point(
            crate::turbofan::definition::FlightCondition {
                mach: inputs.mach,
                altitude_m: inputs.altitude,
                altitude_kind: AltitudeKind::Geometric,
                temperature_offset_k: inputs.delta_isa,
            },
            PowerSetting {
                throttle: inputs.throttle * lever,
                afterburner: if lit { inputs.afterburner * lever } else { 0.0 },
            },
        )?;
        point.inlet_recovery = Some(inlet.total_pressure_recovery);
        let stepped = match self.transient.take() {
            Some(mut transient) => match transient.euler_step(engine, &point, dt) {
                Ok(cycle) => Some((cycle, transient)),
                Err(_) => {
                    self.transient = Some(transient);
                    None
                }
            },
            None => None,
        };
        let (cycle, transient) = match stepped {
            Some(solved) => solved,
            None => {
                engine.solve_continued(&mut self.steady, &point)?;
                let mut transient = engine.transient(&self.steady)?;
                (transient.state(engine, &point)?, transient)
            }
        };
        let transient = self.transient.insert(transient);
        let unknowns = transient.unknowns();
        // The steady solver's warm start follows the transient, for the next trim.
        self.steady.set_start(&point, unknowns);
        // The speeds the flow was balanced at (the transient has moved on by dt).
        self.speeds = unknowns.speeds;
        let surge_margin = engine
            .compressor_operations(&cycle, unknowns)?
            .iter()
            .map(|c| c.surge_margin_constant_speed)
            .fold(f64::INFINITY, f64::min);
        Ok(TurbofanPart {
            state: cycle,
            point,
            surge_margin,
        })
    }
}

/// The dynamic state of one engine: everything an FMU state must capture.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EngineState {
    logic: ModeLogic,
    turbofan: TurbofanState,
    fuel: FuelController,
    outputs: EngineOutputs,
}

/// The turbofan's contribution to one sub-step.
#[derive(Debug, Clone, Copy)]
struct TurbofanPart {
    state: CycleState,
    point: OperatingPoint,
    surge_margin: f64,
}

impl EngineState {
    /// The engine at take-off state (turbofan running at its design solution, valve on
    /// the turbofan side); [`EngineState::trim`] then settles it at the first inputs.
    pub fn new(plant: &Plant) -> EngineState {
        EngineState {
            logic: ModeLogic::turbofan_start(),
            turbofan: TurbofanState {
                steady: plant.design_solver.clone(),
                transient: None,
                speeds: plant.design_speeds,
                corrected_demand: 0.0,
                afterburner_fill: 0.0,
                last_lever: 1.0,
                lever_floor: 0.0,
                last_part: None,
                holding: false,
            },
            fuel: FuelController::new(plant),
            outputs: EngineOutputs::default(),
        }
    }

    pub fn outputs(&self) -> &EngineOutputs {
        &self.outputs
    }

    /// Settles the engine in steady state at `inputs` (initialization): the turbofan
    /// trimmed, the afterburner lit if asked for, then one evaluation.
    pub fn trim(
        &mut self,
        plant: &Plant,
        inputs: &EngineInputs,
        schedule: &ModeSchedule,
    ) -> Result<StepNotes, TbccError> {
        self.turbofan.afterburner_fill = if inputs.afterburner > 0.0 { 1.0 } else { 0.0 };
        self.turbofan.transient = None;
        // Two passes: the first sets the inlet demand the second uses.
        self.advance(plant, inputs, schedule, 0.0)?;
        self.advance(plant, inputs, schedule, 0.0)
    }

    /// Advances by `dt` seconds (0: evaluate without moving the states) with `inputs`
    /// held.
    pub fn advance(
        &mut self,
        plant: &Plant,
        inputs: &EngineInputs,
        schedule: &ModeSchedule,
        dt: f64,
    ) -> Result<StepNotes, TbccError> {
        let mut notes = StepNotes::default();
        let air = atmosphere::at_geometric_altitude(inputs.altitude, inputs.delta_isa)?;
        let flight = FlightCondition::new(inputs.mach, air.temperature, air.pressure)?;
        let speed = inputs.mach * air.speed_of_sound;
        let stagnation = total_temperature(air.temperature, speed)?;
        let previous_mode = self.logic.mode();
        // Also at dt = 0 (initialization, evaluation): a new command or flight condition
        // turns the sequence's heading at once, and a forced mode shuts the other engine.
        notes.events = self.logic.update(
            dt,
            &ModeInputs {
                command: inputs.command,
                flight_mach: inputs.mach,
                tt2: stagnation,
            },
            schedule,
        );
        if notes.events.contains(ModeEvent::TurbofanRelit) {
            self.turbofan.transient = None;
        }
        let valve = self.logic.valve_position();
        let ramjet_lit = self.logic.ramjet_lit();

        let inlet = if ramjet_lit && inputs.mach > 1.0 {
            // The lit ramjet takes all the valve offers of the critical supply S, x S; the
            // turbofan behind the closing valve asks (1 - x) of its demand D. Less than S
            // in all: the bypass doors dump the excess (or the inlet goes subcritical);
            // more: the inlet runs supercritical, as it does for the turbofan alone.
            let critical = plant.inlet.solve(&flight, EngineDemand::Critical)?;
            let supply = critical.engine_corrected_flow;
            let asked = (1.0 - valve) * self.turbofan.corrected_demand + valve * supply;
            if asked == supply {
                critical
            } else {
                plant
                    .inlet
                    .solve(&flight, EngineDemand::CorrectedFlow(asked))?
            }
        } else {
            plant.inlet.solve(
                &flight,
                EngineDemand::CorrectedFlow(self.turbofan.corrected_demand),
            )?
        };

        let turbofan = if self.logic.turbofan_running() {
            self.turbofan_part(plant, inputs, &inlet, valve, dt, &mut notes)
        } else {
            self.run_down(plant, dt);
            None
        };
        let turbofan_demand = turbofan
            .as_ref()
            .map_or(0.0, |t| t.state.free_stream.station.mass_flow());
        let split = split_engine_flow(
            &inlet,
            valve,
            DuctAcceptance::UpTo(turbofan_demand),
            if ramjet_lit {
                DuctAcceptance::TakesAll
            } else {
                DuctAcceptance::UpTo(0.0)
            },
        )?;
        let turbofan_flow = split.turbofan_duct.mass_flow();
        let taken = if turbofan_demand > 0.0 {
            turbofan_flow / turbofan_demand
        } else {
            0.0
        };
        // A stream of less than a thousandth of the engine flow (a duct all but closed) is
        // left out of the nozzle and the ramjet, whose areas and Mach numbers it would
        // make degenerate. (Half of one 10 ms valve stroke at 0.2/s: valve positions summed
        // from such strokes never sit on the threshold, where round-off would decide.)
        let flowing = |flow: f64| flow > MIN_STREAM_FRACTION * inlet.engine_flow;
        let turbofan_stream = match &turbofan {
            Some(t) if flowing(turbofan_flow) => {
                let exit = t.state.afterburner.exit.total;
                Some(NozzleStream {
                    station: exit.with_mass_flow(exit.mass_flow() * taken)?,
                    throat_area: t.state.nozzle.throat_area() * taken,
                })
            }
            _ => None,
        };
        let ramjet_flow = split.ramjet_duct.mass_flow();
        let ramjet = if ramjet_lit && flowing(ramjet_flow) {
            self.ramjet_part(plant, &split.ramjet_duct, speed, air.pressure, &mut notes)?
        } else {
            None
        };
        let ramjet_stream = ramjet.as_ref().map(|r| NozzleStream {
            station: r.combustor_exit,
            throat_area: r.nozzle_throat_area,
        });
        let nozzle = if turbofan_stream.is_some() || ramjet_stream.is_some() {
            Some(plant.shared_nozzle.solve(
                turbofan_stream.as_ref(),
                ramjet_stream.as_ref(),
                air.pressure,
            )?)
        } else {
            None
        };
        let gross_thrust = nozzle.as_ref().map_or(0.0, |n| n.nozzle.gross_thrust);
        let exit_area = nozzle.as_ref().map_or(0.0, |n| n.exit_area);
        let base = nozzle_base_drag(
            &plant.base_correlation,
            &inlet,
            plant.shared_nozzle.parameters().max_exit_area,
            exit_area,
        )?;
        let net_thrust = gross_thrust - (turbofan_flow + ramjet_flow) * speed;
        let turbofan_fuel = turbofan
            .as_ref()
            .map_or(0.0, |t| t.state.fuel_flow() * taken);
        let ramjet_fuel = ramjet.as_ref().map_or(0.0, |r| r.fuel_flow);
        let performance = installed_performance(
            net_thrust,
            InstallationDrags {
                spillage: spillage_drag(&plant.inlet, &inlet)?.drag,
                bleed: bleed_drag(&inlet, DEFAULT_BLEED_EXIT_ANGLE)?,
                bypass: split.bypass_drag(&inlet, DEFAULT_BYPASS_EXIT_ANGLE)?,
                base: base.drag,
            },
            turbofan_fuel + ramjet_fuel,
        )?;

        let limits = &plant.turbofan.definition().limits;
        let running = turbofan.is_some();
        let turbofan_tt4 = turbofan.as_ref().map_or(stagnation, |t| t.point.tt4_k);
        let mode = self.logic.mode();
        if mode == Mode::ShutDown
            && previous_mode != Mode::ShutDown
            && inputs.mach < schedule.ramjet_ignition_mach
        {
            notes.warn(|| {
                format!(
                    "no engine burns: the ramjet cannot burn below flight Mach {} (flight.Mach = {}) \
                     and the turbofan is shut down",
                    schedule.ramjet_ignition_mach, inputs.mach
                )
            });
        }
        let installed = performance.installed_thrust;
        self.outputs = EngineOutputs {
            installed_thrust: installed,
            net_thrust,
            gross_thrust,
            spillage_drag: performance.drags.spillage,
            bleed_drag: performance.drags.bleed,
            bypass_drag: performance.drags.bypass,
            base_drag: performance.drags.base,
            total_drag: performance.total_drag,
            captured_flow: inlet.captured_flow,
            turbofan_flow,
            ramjet_flow,
            spilled_flow: inlet.spilled_flow,
            bleed_flow: inlet.bleed_flow,
            bypass_door_flow: split.bypass_door_flow,
            fuel_flow: performance.fuel_flow,
            turbofan_fuel_flow: turbofan_fuel,
            ramjet_fuel_flow: ramjet_fuel,
            installed_sfc: performance.installed_sfc.unwrap_or(0.0),
            installed_isp: performance.installed_specific_impulse.unwrap_or(0.0),
            inlet_recovery: inlet.total_pressure_recovery,
            inlet_shock_recovery: inlet.shock_recovery,
            tt2: inlet.engine_face.total_temperature(),
            pt2: inlet.engine_face.total_pressure(),
            mass_flow_ratio: inlet.mass_flow_ratio.unwrap_or(0.0),
            inlet_unstarted: inlet.unstart,
            n1: 100.0 * self.turbofan.speeds.low / plant.design_speeds.low,
            n2: 100.0 * self.turbofan.speeds.high / plant.design_speeds.high,
            turbofan_tt4,
            surge_margin: turbofan.as_ref().map_or(0.0, |t| t.surge_margin),
            ramjet_tt4: ramjet
                .as_ref()
                .map_or(stagnation, |r| r.combustor_exit.total_temperature()),
            equivalence_ratio: ramjet.as_ref().map_or(0.0, |r| r.equivalence_ratio),
            mode: mode.code(),
            transition_fraction: self.logic.transition_fraction(),
            over_temperature: running
                && (stagnation > schedule.tt2_max || turbofan_tt4 > limits.max_tt4_k),
        };
        self.fuel
            .update(dt, &self.logic, &notes.events, inputs.throttle, installed);
        Ok(notes)
    }

    /// Solves the turbofan for this sub-step; `None` (with a warning) when it cannot be.
    /// When the power lever falls to where the turbofan cannot be solved at this flight
    /// condition (near idle at high Mach number, off the maps), the lever is held at the
    /// lowest power it ran at until the valve has closed its duct.
    fn turbofan_part(
        &mut self,
        plant: &Plant,
        inputs: &EngineInputs,
        inlet: &InletSolution,
        valve: f64,
        dt: f64,
        notes: &mut StepNotes,
    ) -> Option<TurbofanPart> {
        let state = &mut self.turbofan;
        if inputs.afterburner > 0.0 {
            state.afterburner_fill = (state.afterburner_fill + dt / AFTERBURNER_FILL_TIME).min(1.0);
        } else {
            state.afterburner_fill = 0.0;
        }
        if valve == 0.0 {
            state.lever_floor = 0.0;
            state.holding = false;
        }
        if state.holding && state.last_part.is_some() {
            return state.last_part;
        }
        let lever = (1.0 - valve).max(state.lever_floor);
        let result = match state.solve(plant, inputs, inlet, lever, dt) {
            Err(error) if lever < state.last_lever => {
                state.lever_floor = state.last_lever;
                state
                    .solve(plant, inputs, inlet, state.last_lever, dt)
                    .map_err(|_| error)
            }
            result => result.inspect(|_| state.last_lever = lever),
        };
        match result {
            Err(error) if valve > 0.0 && state.last_part.is_some() => {
                notes.warn(|| {
                    format!(
                        "turbofan not solved at flight.Mach = {}, flight.altitude = {} m with \
                         the air valve at {valve}: {error}; its last solved point is held \
                         until the valve has closed its duct",
                        inputs.mach, inputs.altitude
                    )
                });
                state.holding = true;
                state.last_part
            }
            Ok(part) => {
                state.last_part = Some(part);
                let face = &part.state.inlet_duct.total;
                state.corrected_demand = face.mass_flow()
                    * (face.total_temperature() / 288.15).sqrt()
                    / (face.total_pressure() / 101_325.0);
                Some(part)
            }
            Err(error) => {
                state.transient = None;
                state.last_part = None;
                state.corrected_demand = 0.0;
                notes.warn(|| {
                    format!(
                        "turbofan not solved at flight.Mach = {}, flight.altitude = {} m, \
                         control.throttle = {}: {error}; it gives no thrust this step",
                        inputs.mach, inputs.altitude, inputs.throttle
                    )
                });
                None
            }
        }
    }

    /// Spool run-down of a shut-down turbofan.
    fn run_down(&mut self, plant: &Plant, dt: f64) {
        let state = &mut self.turbofan;
        let decay = (-dt / SPOOL_RUNDOWN_TIME).exp();
        state.speeds = state.speeds.map(|s| s * decay);
        state.transient = None;
        state.last_part = None;
        state.holding = false;
        state.corrected_demand = 0.0;
        state.afterburner_fill = 0.0;
        // A relight re-trims from the design point's warm start.
        state.steady.clone_from(&plant.design_solver);
    }

    /// Solves the ramjet at the controller's equivalence ratio. Thermal choking lowers the
    /// fuel to 99 % of the choking heat release; a combustor exit beyond the gas tables
    /// (about 3000 K: very low, very fast flight) lowers it toward the lean limit. When
    /// even the lean limit cannot burn, the ramjet gives no thrust this sub-step (warned).
    fn ramjet_part(
        &mut self,
        plant: &Plant,
        entry: &crate::gas::FlowStation,
        speed: f64,
        ambient_pressure: f64,
        notes: &mut StepNotes,
    ) -> Result<Option<RamjetSolution>, TbccError> {
        let parameters = plant.ramjet.parameters();
        let lean = parameters.lean_limit;
        let mut phi = self
            .fuel
            .equivalence_ratio()
            .clamp(lean, parameters.rich_limit);
        let mut last_error = None;
        for _ in 0..6 {
            match plant.ramjet.solve(entry, speed, ambient_pressure, phi) {
                Ok(solution) => return Ok(Some(solution)),
                Err(
                    error @ RamjetError::ThermalChoking {
                        heat_added,
                        choking_heat_addition,
                        ..
                    },
                ) => {
                    phi *= 0.99 * choking_heat_addition / heat_added;
                    last_error = Some(error);
                }
                // Too little air for the combustor (the valve just opening): the ramjet
                // duct's air leaves without thrust this sub-step (charged its ram drag).
                Err(RamjetError::Gas(GasError::OutOfRange {
                    quantity: "duct inlet Mach number",
                    ..
                })) => return Ok(None),
                Err(error @ RamjetError::Gas(_)) => {
                    phi = lean + 0.5 * (phi - lean);
                    last_error = Some(error);
                }
                Err(other) => return Err(other.into()),
            }
            if phi < lean {
                break;
            }
            self.fuel.limit_to(phi);
        }
        notes.warn(|| {
            format!(
                "ramjet cannot burn at its lean limit (equivalence ratio {lean}) here: {}; it \
                 gives no thrust this step",
                last_error.map_or_else(String::new, |e| e.to_string())
            )
        });
        Ok(None)
    }
}

/// Total temperature of thermally perfect air at static temperature `t` and speed `v`.
fn total_temperature(t: f64, v: f64) -> Result<f64, TbccError> {
    let air = Gas::thermally_perfect_air();
    Ok(air.temperature_from_enthalpy(air.enthalpy(t)? + 0.5 * v * v)?)
}
