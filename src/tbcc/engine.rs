//! The combined engine in time: the dynamic state of one installed TBCC and the
//! quasi-steady flow balance solved at each sub-step (docs/tbcc.md).
//!
//! Each sub-step of length dt, in flow order, one function a step, each taking the value of
//! the one before ([`EngineState::advance_in`]):
//!
//! 1. Free stream (station 0, [`crate::flight::FlightState`], computed once by the caller):
//!    U.S. Standard Atmosphere 1976 with the temperature offset; the fan-face total
//!    temperature Tt2 = Tt0 (adiabatic inlet) drives the mode logic ([`super::mode`]),
//!    which moves the air valve at its rate limit.
//! 2. Inlet ([`crate::inlet`]): the engines' corrected-flow demand: the turbofan's of the
//!    last sub-step (a one-sub-step lag that breaks the inlet-engine loop), and with the
//!    ramjet lit in supersonic flight `(1 - x) D_tf + x S`: the ramjet takes the valve's
//!    share x of the critical supply S whole. The inlet dumps an excess through its
//!    bypass doors (beyond their capacity it runs subcritical) and runs supercritical
//!    when more is asked than it supplies.
//! 3. Turbofan ([`crate::turbofan`]): behind the inlet's recovery Pt2/Pt0, at its lever
//!    ([`engine_settings`], read once per sub-step with the ramjet's fuel-schedule position:
//!    the throttle itself, or with [`ThrottleMeaning::ThrustDemand`] the lever of the
//!    throttle's thrust demand) and its reheat setting, through transitions too (the valve
//!    takes its share of the thrust away, step 4), spool speeds integrated by the rotor dynamics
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
//! 7. Controller ([`super::controller`]): ramjet fuel, its one writer (the ramjet's fuel
//!    limit of step 5 is applied there).
//!
//! After the turbofan has shut down its spools run down with [`SPOOL_RUNDOWN_TIME`]
//! (windmilling is not modelled); a relight re-trims it at idle at the flight condition and
//! its power setting rises to the lever at [`RELIGHT_ACCELERATION_RATE`] (reheat once
//! there), the spools following by the rotor dynamics.
//!
//! A trim that fails (a point the turbofan cannot reach: an R-line or a gas table at its
//! bound) is remembered with its operating point ([`FailedTrim`], saved with the FMU state):
//! the sub-steps after it give the same failure at once instead of repeating the whole
//! continuation, until the point has moved by more than [`TrimRetry`]'s distances or
//! [`TRIM_RETRY_INTERVAL`] has passed (issue 17 item 6: a 20 ms sub-step cost 12 ms there).

use serde::{Deserialize, Serialize};

use super::controller::FuelController;
use super::inlet_memo::InletMemo;
use super::mode::{Mode, ModeCommand, ModeEvent, ModeEvents, ModeInputs, ModeLogic, ModeSchedule};
use super::plant::Plant;
use super::thrust_demand::ThrottleMeaning;
use super::{trim, TbccError};
use crate::error::RangeError;
use crate::flight::FlightState;
use crate::gas::FlowStation;
use crate::inlet::drag::{bleed_drag, DEFAULT_BLEED_EXIT_ANGLE, DEFAULT_BYPASS_EXIT_ANGLE};
use crate::inlet::{EngineDemand, InletSolution};
use crate::installation::{
    installed_performance, nozzle_base_drag, split_engine_flow, DuctAcceptance, FlowSplit,
    InstallationDrags, InstalledPerformance, NozzleStream,
};
use crate::ramjet::{RamjetError, RamjetSolution};
use crate::turbofan::cycle::CycleState;
use crate::turbofan::definition::{AltitudeKind, FlightCondition};
use crate::turbofan::transient::Transient;
use crate::turbofan::{
    OffDesignSolver, OperatingPoint, PowerSetting, SpoolPair, Turbofan, TurbofanError,
};

/// Time constant of the spool run-down after shutdown, s (assumed).
pub const SPOOL_RUNDOWN_TIME: f64 = 3.0;
/// Reheat manifold fill time before light-off, s (the order of Xue et al. 2005).
pub const AFTERBURNER_FILL_TIME: f64 = 0.4;
/// Rate at which a relit turbofan's power setting may rise from idle, full throttle per
/// second: idle to full in 5 s, the acceleration 14 CFR 33.73(b) asks of a turbine engine
/// (flight idle to 95 % of rated thrust in at most 5 s); the spools lag it by their inertia.
pub const RELIGHT_ACCELERATION_RATE: f64 = 0.2;
/// Smallest stream through the shared nozzle, as a fraction of the inlet's engine flow.
const MIN_STREAM_FRACTION: f64 = 1e-3;
/// Highest flight Mach number the turbofan is solved at.
const TURBOFAN_MAX_MACH: f64 = crate::turbofan::engine::MAX_FLIGHT_MACH;
/// Simulated time after which a failed trim is tried again wherever the point is, s: a
/// bound on how long a remembered failure stands (the solver's warm start, which a failed
/// continuation leaves part of the way, is the one thing besides the point that changes).
pub const TRIM_RETRY_INTERVAL: f64 = 1.0;
/// Most turbofan trims behind the inlet at initialization (each at the inlet of the
/// demand of the one before).
const TRIM_PASSES: usize = 10;
/// Relative change of the turbofan's corrected demand at which the initial trims stop.
const TRIM_DEMAND_TOLERANCE: f64 = 1e-6;

/// How far the turbofan's operating point must move from a failed trim before it is tried
/// again (assumed: a few per cent of each input's span, small against the distances over
/// which the engine's limits move; the default engine's Tt4 spans 678 K from idle to
/// maximum dry, so 10 K is 1.5 % of throttle).
struct TrimRetry;

impl TrimRetry {
    const MACH: f64 = 0.01;
    /// m.
    const ALTITUDE: f64 = 100.0;
    /// K.
    const TEMPERATURE_OFFSET: f64 = 1.0;
    /// Main-burner and afterburner exit temperature, K.
    const BURNER_TEMPERATURE: f64 = 10.0;
    /// Inlet recovery Pt2/Pt0.
    const INLET_RECOVERY: f64 = 0.005;
}

/// A trim of the turbofan's steady balance that failed: its operating point, its error and
/// the simulated time since.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct FailedTrim {
    point: OperatingPoint,
    error: String,
    /// s.
    age: f64,
}

impl FailedTrim {
    /// Whether a trim at `point` would repeat this failure: the point is within the
    /// [`TrimRetry`] distances of the failed one, with the afterburner lit or not alike, and
    /// [`TRIM_RETRY_INTERVAL`] has not passed.
    fn repeated_at(&self, point: &OperatingPoint) -> bool {
        let near = |a: f64, b: f64, distance: f64| (a - b).abs() <= distance;
        let (failed, flight) = (&self.point, &point.flight);
        let reheat = match (
            failed.afterburner_temperature_k,
            point.afterburner_temperature_k,
        ) {
            (Some(a), Some(b)) => near(a, b, TrimRetry::BURNER_TEMPERATURE),
            (None, None) => true,
            _ => false,
        };
        let recovery = match (failed.inlet_recovery, point.inlet_recovery) {
            (Some(a), Some(b)) => near(a, b, TrimRetry::INLET_RECOVERY),
            (a, b) => a == b,
        };
        self.age < TRIM_RETRY_INTERVAL
            && reheat
            && recovery
            && near(failed.flight.mach, flight.mach, TrimRetry::MACH)
            && near(
                failed.flight.altitude_m,
                flight.altitude_m,
                TrimRetry::ALTITUDE,
            )
            && near(
                failed.flight.temperature_offset_k,
                flight.temperature_offset_k,
                TrimRetry::TEMPERATURE_OFFSET,
            )
            && near(failed.tt4_k, point.tt4_k, TrimRetry::BURNER_TEMPERATURE)
    }
}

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

/// What each engine is set to: the turbofan's power lever (idle 0 to maximum dry 1) and the
/// ramjet's fuel-schedule position (equivalence ratio `phi_lean + s (phi_rich - phi_lean)`),
/// read from the throttle in the plant's meaning ([`engine_settings`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineSettings {
    pub turbofan: f64,
    pub ramjet: f64,
}

impl EngineSettings {
    /// Both engines at `setting`.
    pub fn uniform(setting: f64) -> EngineSettings {
        EngineSettings {
            turbofan: setting,
            ramjet: setting,
        }
    }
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

/// What the turbofan gave the sub-step it was solved in: all the rest of the sub-step
/// reads of it (kept whole while a solved point is held).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct TurbofanFlow {
    /// Air the turbofan takes at the fan face, kg/s.
    air_flow: f64,
    /// Corrected airflow at the fan face, kg/s: the next sub-step's inlet demand.
    corrected_demand: f64,
    /// Exhaust ahead of the shared nozzle (afterburner exit).
    exhaust: FlowStation,
    /// The turbofan nozzle's throat area, m^2.
    throat_area: f64,
    /// Main-burner and afterburner fuel, kg/s.
    fuel_flow: f64,
    /// Main-burner exit total temperature, K.
    tt4: f64,
    /// Smallest constant-speed surge margin of fan, LPC and HPC.
    surge_margin: f64,
}

/// Where the turbofan is in its run: the one state machine of the turbofan, saved whole
/// with FMU states.
#[derive(Debug, Clone, Serialize, Deserialize)]
enum TurbofanRun {
    /// Shut down: the spools run down and nothing flows.
    ShutDown,
    /// Running. `transient`: the spool dynamics (`None`: the next sub-step trims the steady
    /// balance: at the start, after a relight or a failure); `last`: the last solved flow
    /// (`None` before the first and after a failure).
    Running {
        transient: Option<Transient>,
        last: Option<TurbofanFlow>,
    },
    /// It could not be solved at this flight condition while the valve was closing its duct
    /// (off the maps): its last solved flow is held until the valve has closed the duct; the
    /// spool dynamics wait.
    Holding {
        transient: Option<Transient>,
        held: TurbofanFlow,
    },
}

/// The turbofan's dynamic state.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct TurbofanState {
    run: TurbofanRun,
    /// Steady solver for trims (its last converged point is the warm start).
    steady: OffDesignSolver,
    /// Spool speeds, rpm (run down while shut down).
    speeds: SpoolPair<f64>,
    /// Reheat manifold fill, 0 empty to 1 full (lit).
    afterburner_fill: f64,
    /// After a relight, the highest throttle the turbofan may run at, rising from idle at
    /// [`RELIGHT_ACCELERATION_RATE`]; reheat waits for it (`None`: spooled up).
    #[serde(default)]
    spool_up: Option<f64>,
    /// The last trim that failed, until a solve succeeds or the turbofan is re-trimmed.
    failed_trim: Option<FailedTrim>,
}

/// The valve's step: its position and whether the ramjet burns.
#[derive(Debug, Clone, Copy)]
struct Valve {
    position: f64,
    ramjet_lit: bool,
}

/// The air valve's split of the inlet's engine flow between the two ducts.
#[derive(Debug, Clone, Copy)]
struct Split {
    flow: FlowSplit,
    turbofan_flow: f64,
    ramjet_flow: f64,
    /// Fraction of its demand the turbofan takes (its flow, fuel and exhaust scale with it).
    taken: f64,
    /// The turbofan's exhaust into the shared nozzle, if its duct flows.
    turbofan_stream: Option<NozzleStream>,
    /// The ramjet duct's air, if the ramjet is lit and its duct flows.
    ramjet_entry: Option<FlowStation>,
}

/// The ramjet's step: its solution (`None`: no thrust) and the equivalence ratio thermal
/// choking or the gas tables cut the controller's command to.
#[derive(Debug, Clone, Copy)]
struct RamjetStep {
    solution: Option<RamjetSolution>,
    fuel_limit: Option<f64>,
}

/// The shared nozzle's step.
#[derive(Debug, Clone, Copy)]
struct NozzleStep {
    gross_thrust: f64,
    exit_area: f64,
}

/// The dynamic state of one engine: everything an FMU state must capture.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EngineState {
    logic: ModeLogic,
    turbofan: TurbofanState,
    fuel: FuelController,
    outputs: EngineOutputs,
    #[serde(skip)]
    inlet_memo: InletMemo,
}

/// The engines' settings for the throttle of `inputs` in the plant's meaning: the throttle
/// itself for both ([`ThrottleMeaning::PerEngine`]) or the settings of its thrust demand
/// ([`super::thrust_demand`]).
pub fn engine_settings(
    plant: &Plant,
    inputs: &EngineInputs,
    flight: &FlightState,
    schedule: &ModeSchedule,
) -> EngineSettings {
    match plant.throttle_meaning {
        ThrottleMeaning::PerEngine => EngineSettings::uniform(inputs.throttle),
        ThrottleMeaning::ThrustDemand => plant.thrust_demand.settings(
            plant,
            flight,
            inputs.throttle,
            inputs.afterburner,
            schedule.ramjet_ignition_mach,
        ),
    }
}

/// The turbofan's flight condition: the free stream's Mach number, altitude and day.
pub(super) fn turbofan_flight(flight: &FlightState) -> FlightCondition {
    FlightCondition {
        mach: flight.mach,
        altitude_m: flight.altitude,
        altitude_kind: AltitudeKind::Geometric,
        temperature_offset_k: flight.delta_isa,
    }
}

/// Everything the combined engine reads of a solved turbofan (its balance unknowns, spool
/// speeds and cycle stations), in one place: the flow it gives the sub-step and the spool
/// speeds (rpm) the flow was balanced at.
fn turbofan_flow(
    engine: &Turbofan,
    steady: &mut OffDesignSolver,
    cycle: &CycleState,
    point: &OperatingPoint,
    transient: &Transient,
) -> Result<(TurbofanFlow, SpoolPair<f64>), TurbofanError> {
    let unknowns = transient.unknowns();
    // The steady solver's warm start follows the transient, for the next trim.
    steady.set_start(point, unknowns);
    // The speeds the flow was balanced at (the transient has moved on by dt).
    let speeds = unknowns.speeds;
    let surge_margin = engine.lowest_constant_speed_surge_margin(cycle, unknowns)?;
    let face = &cycle.inlet_duct.total;
    let flow = TurbofanFlow {
        air_flow: cycle.free_stream.station.mass_flow(),
        corrected_demand: face.mass_flow() * (face.total_temperature() / 288.15).sqrt()
            / (face.total_pressure() / 101_325.0),
        exhaust: cycle.afterburner.exit.total,
        throat_area: cycle.nozzle.throat_area(),
        fuel_flow: cycle.fuel_flow(),
        tt4: point.tt4_k,
        surge_margin,
    };
    Ok((flow, speeds))
}

impl TurbofanState {
    /// Corrected airflow the turbofan asks of the inlet this sub-step, kg/s: its last
    /// solved flow's (a one-sub-step lag that breaks the inlet-engine loop).
    fn corrected_demand(&self) -> f64 {
        match &self.run {
            TurbofanRun::Running {
                last: Some(flow), ..
            }
            | TurbofanRun::Holding { held: flow, .. } => flow.corrected_demand,
            _ => 0.0,
        }
    }

    /// The next sub-step re-trims the steady balance (start, relight), whatever failed before.
    fn retrim(&mut self) {
        self.failed_trim = None;
        match &mut self.run {
            TurbofanRun::Running { transient, .. } | TurbofanRun::Holding { transient, .. } => {
                *transient = None
            }
            TurbofanRun::ShutDown => {}
        }
    }

    /// The turbofan at the throttle and reheat demands of `inputs` behind `inlet`: a step of the spool dynamics `transient` of `dt` (0: the current
    /// speeds), or a trim of the steady balance when there is no transient yet or its step
    /// fails; a trim that would repeat the remembered failure ([`FailedTrim::repeated_at`])
    /// gives its error at once. Errors come back as their text, the form they are reported
    /// and remembered in.
    #[allow(clippy::too_many_arguments)]
    fn solve(
        &mut self,
        plant: &Plant,
        inputs: &EngineInputs,
        flight: &FlightState,
        inlet: &InletSolution,
        transient: &mut Option<Transient>,
        dt: f64,
    ) -> Result<TurbofanFlow, String> {
        let engine = &plant.turbofan;
        let text = |error: TurbofanError| error.to_string();
        if flight.mach > TURBOFAN_MAX_MACH {
            return Err(text(TurbofanError::OutOfRange(RangeError {
                quantity: "flight Mach number of the turbofan",
                value: flight.mach,
                min: 0.0,
                max: TURBOFAN_MAX_MACH,
            })));
        }
        let lit = self.afterburner_fill >= 1.0;
        let mut point = engine
            .operating_point(
                turbofan_flight(flight),
                PowerSetting {
                    throttle: inputs.throttle,
                    afterburner: if lit { inputs.afterburner } else { 0.0 },
                },
            )
            .map_err(text)?;
        point.inlet_recovery = Some(inlet.total_pressure_recovery);
        // Stepped in place: moving the dynamics out of their slot and back with the cycle
        // state (8 kB) cost three large copies a sub-step (issue 17).
        let stepped = match transient.as_mut() {
            Some(dynamics) => dynamics.euler_step(engine, &point, dt).ok(),
            None => None,
        };
        let (cycle, dynamics) = match (stepped, transient) {
            (Some(cycle), Some(dynamics)) => (cycle, &*dynamics),
            (_, transient) => {
                if let Some(failed) = &self.failed_trim {
                    if failed.repeated_at(&point) {
                        return Err(failed.error.clone());
                    }
                }
                if let Err(error) = engine.solve_continued(&mut self.steady, &point) {
                    let error = text(error);
                    self.failed_trim = Some(FailedTrim {
                        point,
                        error: error.clone(),
                        age: 0.0,
                    });
                    return Err(error);
                }
                let mut dynamics = engine.transient(&self.steady).map_err(text)?;
                let cycle = dynamics.state(engine, &point).map_err(text)?;
                (cycle, &*transient.insert(dynamics))
            }
        };
        let (flow, speeds) =
            turbofan_flow(engine, &mut self.steady, &cycle, &point, dynamics).map_err(text)?;
        self.speeds = speeds;
        self.failed_trim = None;
        Ok(flow)
    }

    /// The turbofan's sub-step at its throttle and reheat setting, through transitions too
    /// (the valve, not the lever, takes its share of the thrust away: [`valve_split`] scales
    /// its flow, fuel and exhaust with the air it is given); `None` (with a warning) when it
    /// cannot be solved. When it cannot be solved with the valve part-way, its last solved
    /// flow is held until the valve has closed its duct.
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        plant: &Plant,
        inputs: &EngineInputs,
        flight: &FlightState,
        inlet: &InletSolution,
        valve: f64,
        dt: f64,
        notes: &mut StepNotes,
    ) -> Option<TurbofanFlow> {
        let setting = self.spool_up_setting(inputs, dt);
        let inputs = &setting;
        if inputs.afterburner > 0.0 {
            self.afterburner_fill = (self.afterburner_fill + dt / AFTERBURNER_FILL_TIME).min(1.0);
        } else {
            self.afterburner_fill = 0.0;
        }
        if let Some(failed) = &mut self.failed_trim {
            failed.age += dt;
        }
        let (mut transient, last) = match std::mem::replace(&mut self.run, TurbofanRun::ShutDown) {
            TurbofanRun::Holding { transient, held } if valve > 0.0 => {
                self.run = TurbofanRun::Holding { transient, held };
                return Some(held);
            }
            TurbofanRun::Holding { transient, held } => (transient, Some(held)),
            TurbofanRun::Running { transient, last } => (transient, last),
            TurbofanRun::ShutDown => (None, None),
        };
        let result = self.solve(plant, inputs, flight, inlet, &mut transient, dt);
        match (result, last) {
            (Err(error), Some(held)) if valve > 0.0 => {
                notes.warn(|| {
                    format!(
                        "turbofan not solved at flight.Mach = {}, flight.altitude = {} m with \
                         the air valve at {valve}: {error}; its last solved point is held \
                         until the valve has closed its duct",
                        inputs.mach, inputs.altitude
                    )
                });
                self.run = TurbofanRun::Holding { transient, held };
                Some(held)
            }
            (Ok(flow), _) => {
                self.run = TurbofanRun::Running {
                    transient,
                    last: Some(flow),
                };
                Some(flow)
            }
            (Err(error), _) => {
                self.run = TurbofanRun::Running {
                    transient: None,
                    last: None,
                };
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

    /// The relit turbofan's setting this sub-step: the lever of `inputs` capped by the
    /// spool-up ceiling, no reheat until the ceiling has reached the lever; the ceiling then
    /// rises by `dt` at [`RELIGHT_ACCELERATION_RATE`].
    fn spool_up_setting(&mut self, inputs: &EngineInputs, dt: f64) -> EngineInputs {
        let Some(ceiling) = self.spool_up else {
            return *inputs;
        };
        let setting = EngineInputs {
            throttle: inputs.throttle.min(ceiling),
            afterburner: 0.0,
            ..*inputs
        };
        let ceiling = ceiling + RELIGHT_ACCELERATION_RATE * dt;
        self.spool_up = (ceiling < inputs.throttle).then_some(ceiling);
        setting
    }

    /// Whether the turbofan has spooled up from its relight and lit the reheat asked for:
    /// ready to take the air the reverse transition's valve gives it.
    fn ready(&self, afterburner: f64) -> bool {
        self.spool_up.is_none() && (afterburner == 0.0 || self.afterburner_fill >= 1.0)
    }

    /// Spool run-down of a shut-down turbofan.
    fn run_down(&mut self, plant: &Plant, dt: f64) {
        let decay = (-dt / SPOOL_RUNDOWN_TIME).exp();
        self.speeds = self.speeds.map(|s| s * decay);
        self.run = TurbofanRun::ShutDown;
        self.afterburner_fill = 0.0;
        self.spool_up = None;
        // A relight re-trims from the design point's warm start.
        self.steady.clone_from(&plant.design_solver);
        self.failed_trim = None;
    }
}

impl EngineState {
    /// The engine at take-off state (turbofan running at its design solution, valve on
    /// the turbofan side); [`EngineState::trim`] then settles it at the first inputs.
    pub fn new(plant: &Plant) -> EngineState {
        EngineState {
            logic: ModeLogic::turbofan_start(),
            turbofan: TurbofanState {
                run: TurbofanRun::Running {
                    transient: None,
                    last: None,
                },
                steady: plant.design_solver.clone(),
                speeds: plant.design_speeds,
                afterburner_fill: 0.0,
                spool_up: None,
                failed_trim: None,
            },
            fuel: FuelController::new(plant),
            outputs: EngineOutputs::default(),
            inlet_memo: InletMemo::default(),
        }
    }

    pub fn outputs(&self) -> &EngineOutputs {
        &self.outputs
    }

    /// Settles the engine in the steady state of the mode the sequence selects at `inputs`
    /// (initialization, [`super::trim`]): the sequence and the ramjet's fuel schedule at
    /// their ends; a running turbofan trimmed at the throttle with the afterburner lit if
    /// asked for, re-trimmed behind the inlet until its demand on the inlet has converged;
    /// a shut-down one with its spools run down. When the selected mode cannot run there
    /// (no engine burns, or the one selected cannot be solved): an error for a forced mode,
    /// a warning in automatic.
    pub fn trim(
        &mut self,
        plant: &Plant,
        inputs: &EngineInputs,
        schedule: &ModeSchedule,
    ) -> Result<StepNotes, TbccError> {
        let flight = FlightState::new(inputs.mach, inputs.altitude, inputs.delta_isa)?;
        let settings = engine_settings(plant, inputs, &flight, schedule);
        self.trim_at(plant, inputs, &flight, settings, schedule)
    }

    /// [`EngineState::trim`] with the engines at `settings` instead of the throttle's
    /// demand (the thrust tables are trimmed so).
    pub(super) fn trim_at(
        &mut self,
        plant: &Plant,
        inputs: &EngineInputs,
        flight: &FlightState,
        settings: EngineSettings,
        schedule: &ModeSchedule,
    ) -> Result<StepNotes, TbccError> {
        let flight = *flight;
        self.logic = trim::settled_sequence(inputs.command, &flight, schedule)?;
        self.fuel = FuelController::new(plant);
        trim::advance_fuel_schedule(&mut self.fuel, &self.logic, settings, trim::SETTLING_TIME);
        if !self.logic.turbofan_running() {
            self.turbofan.run_down(plant, trim::SETTLING_TIME);
        }
        self.turbofan.afterburner_fill = if inputs.afterburner > 0.0 { 1.0 } else { 0.0 };
        self.turbofan.spool_up = None;
        // Each pass trims the turbofan behind the inlet of the demand of the pass before,
        // until that demand has converged (the turbofan's corrected flow barely moves with
        // the inlet's recovery); a shut-down one asks nothing. A pass also sets the ramjet's
        // choking limit the next one burns at.
        let mut demand = self.turbofan.corrected_demand();
        let mut converged = !self.logic.turbofan_running();
        for _ in 0..TRIM_PASSES {
            self.turbofan.retrim();
            self.advance_at(plant, inputs, &flight, settings, schedule, 0.0)?;
            let last = std::mem::replace(&mut demand, self.turbofan.corrected_demand());
            if converged {
                break;
            }
            converged = demand > 0.0 && (demand - last).abs() <= TRIM_DEMAND_TOLERANCE * demand;
        }
        // Thermal choking cut the ramjet's schedule from far above it, to well below the
        // choking limit; at constant inputs the rate-limited schedule climbs back to just
        // below that limit (where each stroke past it is cut again): approached from below in
        // halving strokes.
        if self.logic.ramjet_lit() {
            let mut stroke = trim::CHOKING_APPROACH_TIME;
            for _ in 0..trim::CHOKING_APPROACH_STEPS {
                trim::advance_fuel_schedule(&mut self.fuel, &self.logic, settings, stroke);
                self.advance_at(plant, inputs, &flight, settings, schedule, 0.0)?;
                stroke *= 0.5;
            }
        }
        let mut notes = self.advance_at(plant, inputs, &flight, settings, schedule, 0.0)?;
        let failed = notes.warning.clone().unwrap_or_else(|| {
            format!("its corrected demand on the inlet did not settle in {TRIM_PASSES} trims")
        });
        let why = if !converged
            || self.turbofan.corrected_demand() == 0.0 && self.logic.turbofan_running()
        {
            Some(format!(
                "the turbofan cannot be trimmed at control.throttle = {} behind its inlet: {failed}",
                inputs.throttle
            ))
        } else if self.logic.ramjet_lit() && self.outputs.ramjet_fuel_flow == 0.0 {
            Some(format!("the ramjet cannot burn there: {failed}"))
        } else {
            None
        };
        if let Some(why) = why {
            let cannot_run = trim::ModeCannotRun {
                command: inputs.command,
                mach: inputs.mach,
                altitude: inputs.altitude,
                why,
            };
            // A forced mode that cannot run refuses; automatic starts where a vehicle may
            // fly it (a trajectory within the declared ranges gives outputs and a warning),
            // with the selected engine unsolved until the flight condition lets it run.
            if inputs.command != ModeCommand::Automatic {
                return Err(cannot_run.into());
            }
            notes.warning = Some(format!(
                "{cannot_run}; it starts without that engine's thrust"
            ));
        }
        Ok(notes)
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
        let flight = FlightState::new(inputs.mach, inputs.altitude, inputs.delta_isa)?;
        self.advance_in(plant, inputs, &flight, schedule, dt)
    }

    /// Advances by `dt` seconds in the free stream `flight` (the flight condition of
    /// `inputs`, computed once by the caller for all sub-steps of a communication step):
    /// the steps of the module notes, each taking the one before.
    pub fn advance_in(
        &mut self,
        plant: &Plant,
        inputs: &EngineInputs,
        flight: &FlightState,
        schedule: &ModeSchedule,
        dt: f64,
    ) -> Result<StepNotes, TbccError> {
        let settings = engine_settings(plant, inputs, flight, schedule);
        self.advance_at(plant, inputs, flight, settings, schedule, dt)
    }

    /// [`EngineState::advance_in`] with the engines at `settings`.
    fn advance_at(
        &mut self,
        plant: &Plant,
        inputs: &EngineInputs,
        flight: &FlightState,
        settings: EngineSettings,
        schedule: &ModeSchedule,
        dt: f64,
    ) -> Result<StepNotes, TbccError> {
        let mut notes = StepNotes::default();
        let previous_mode = self.logic.mode();
        let valve = self.mode_step(inputs, flight, schedule, dt, &mut notes);
        let (inlet, answered) = self.inlet_step(plant, flight, valve)?;
        let lever = EngineInputs {
            throttle: self.fuel.turbofan_throttle(settings.turbofan),
            ..*inputs
        };
        let turbofan = self.turbofan_step(plant, &lever, flight, &inlet, valve, dt, &mut notes);
        let split = valve_split(&inlet, valve, turbofan.as_ref())?;
        let ramjet = self.ramjet_step(plant, flight, &split, &mut notes)?;
        let nozzle = nozzle_step(plant, flight, &split, ramjet.solution.as_ref())?;
        let spillage = self
            .inlet_memo
            .spillage_drag(&plant.inlet, flight, answered, &inlet)?;
        let performance = installation_step(
            plant,
            flight,
            &inlet,
            spillage,
            turbofan.as_ref(),
            &split,
            &nozzle,
            &ramjet,
        )?;
        if self.logic.mode() == Mode::ShutDown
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
        self.outputs = self.report(
            plant,
            schedule,
            flight,
            &inlet,
            turbofan.as_ref(),
            &split,
            &ramjet,
            &nozzle,
            &performance,
        );
        self.fuel.update(
            dt,
            &self.logic,
            &notes.events,
            settings,
            performance.installed_thrust,
            ramjet.fuel_limit,
            ramjet_jet_faster(flight, turbofan.as_ref(), ramjet.solution.as_ref()),
        );
        Ok(notes)
    }

    /// Step 1, free stream and mode logic: the fan-face total temperature Tt2 = Tt0 drives
    /// the sequence, which moves the air valve at its rate limit. Also at dt = 0
    /// (initialization, evaluation): a new command or flight condition turns the sequence's
    /// heading at once, and a forced mode shuts the other engine.
    fn mode_step(
        &mut self,
        inputs: &EngineInputs,
        flight: &FlightState,
        schedule: &ModeSchedule,
        dt: f64,
        notes: &mut StepNotes,
    ) -> Valve {
        notes.events = self.logic.update(
            dt,
            &ModeInputs {
                command: inputs.command,
                flight_mach: flight.mach,
                tt2: flight.total_temperature,
                // Only a ramjet that burns in its duct holds thrust: while the valve has
                // opened it too little for the combustor (the first strokes of a short
                // communication step), the valve goes on.
                valve_wait: self.fuel.valve_wait() && self.outputs.ramjet_fuel_flow > 0.0,
                turbofan_ready: self.turbofan.ready(inputs.afterburner),
            },
            schedule,
        );
        if notes.events.contains(ModeEvent::TurbofanRelit) {
            // Relit from windmill: re-trimmed at idle, it spools up to its lever.
            self.turbofan.retrim();
            self.turbofan.spool_up = Some(0.0);
        }
        Valve {
            position: self.logic.valve_position(),
            ramjet_lit: self.logic.ramjet_lit(),
        }
    }

    /// Step 2, inlet: the engines' corrected-flow demand. The lit ramjet takes all the
    /// valve offers of the critical supply S, x S; the turbofan behind the closing valve
    /// asks (1 - x) of its demand D. Less than S in all: the bypass doors dump the excess
    /// (or the inlet goes subcritical); more: the inlet runs supercritical, as it does for
    /// the turbofan alone. With the solution, the question it answers (the key of its
    /// spillage drag in the memo).
    fn inlet_step(
        &mut self,
        plant: &Plant,
        flight: &FlightState,
        valve: Valve,
    ) -> Result<(InletSolution, EngineDemand), TbccError> {
        let demand = self.turbofan.corrected_demand();
        let mut ask = |demand| -> Result<_, TbccError> {
            Ok((self.inlet_memo.solve(&plant.inlet, flight, demand)?, demand))
        };
        if !(valve.ramjet_lit && flight.mach > 1.0) {
            return ask(EngineDemand::CorrectedFlow(demand));
        }
        let critical = ask(EngineDemand::Critical)?;
        let supply = critical.0.engine_corrected_flow;
        let asked = (1.0 - valve.position) * demand + valve.position * supply;
        if asked == supply {
            Ok(critical)
        } else {
            ask(EngineDemand::CorrectedFlow(asked))
        }
    }

    /// Step 3, turbofan: solved while the mode logic runs it, else its spools run down.
    #[allow(clippy::too_many_arguments)]
    fn turbofan_step(
        &mut self,
        plant: &Plant,
        inputs: &EngineInputs,
        flight: &FlightState,
        inlet: &InletSolution,
        valve: Valve,
        dt: f64,
        notes: &mut StepNotes,
    ) -> Option<TurbofanFlow> {
        if self.logic.turbofan_running() {
            self.turbofan
                .step(plant, inputs, flight, inlet, valve.position, dt, notes)
        } else {
            self.turbofan.run_down(plant, dt);
            None
        }
    }

    /// Step 5, ramjet at the controller's equivalence ratio. Thermal choking lowers the
    /// fuel to 99 % of the choking heat release; a combustor exit beyond the gas tables
    /// (about 3000 K: very low, very fast flight) lowers it toward the lean limit. When
    /// even the lean limit cannot burn, the ramjet gives no thrust this sub-step (warned).
    fn ramjet_step(
        &self,
        plant: &Plant,
        flight: &FlightState,
        split: &Split,
        notes: &mut StepNotes,
    ) -> Result<RamjetStep, TbccError> {
        let mut step = RamjetStep {
            solution: None,
            fuel_limit: None,
        };
        let Some(entry) = &split.ramjet_entry else {
            return Ok(step);
        };
        let parameters = plant.ramjet.parameters();
        let lean = parameters.lean_limit;
        let mut phi = self
            .fuel
            .equivalence_ratio()
            .clamp(lean, parameters.rich_limit);
        let mut last_error = None;
        for _ in 0..6 {
            match plant
                .ramjet
                .solve(entry, flight.speed, flight.ambient.pressure, phi)
            {
                Ok(solution) => {
                    step.solution = Some(solution);
                    return Ok(step);
                }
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
                Err(RamjetError::TooLittleAir { .. }) => return Ok(step),
                Err(error @ RamjetError::Gas(_)) => {
                    phi = lean + 0.5 * (phi - lean);
                    last_error = Some(error);
                }
                Err(other) => return Err(other.into()),
            }
            if phi < lean {
                break;
            }
            step.fuel_limit = Some(phi);
        }
        notes.warn(|| {
            format!(
                "ramjet cannot burn at its lean limit (equivalence ratio {lean}) here: {}; it \
                 gives no thrust this step",
                last_error.map_or_else(String::new, |e| e.to_string())
            )
        });
        Ok(step)
    }

    /// The outputs of the sub-step.
    #[allow(clippy::too_many_arguments)]
    fn report(
        &self,
        plant: &Plant,
        schedule: &ModeSchedule,
        flight: &FlightState,
        inlet: &InletSolution,
        turbofan: Option<&TurbofanFlow>,
        split: &Split,
        ramjet: &RamjetStep,
        nozzle: &NozzleStep,
        performance: &InstalledPerformance,
    ) -> EngineOutputs {
        let stagnation = flight.total_temperature;
        let ramjet = ramjet.solution.as_ref();
        let turbofan_tt4 = turbofan.map_or(stagnation, |t| t.tt4);
        let limits = &plant.turbofan.definition().limits;
        EngineOutputs {
            installed_thrust: performance.installed_thrust,
            net_thrust: net_thrust(flight, split, nozzle),
            gross_thrust: nozzle.gross_thrust,
            spillage_drag: performance.drags.spillage,
            bleed_drag: performance.drags.bleed,
            bypass_drag: performance.drags.bypass,
            base_drag: performance.drags.base,
            total_drag: performance.total_drag,
            captured_flow: inlet.captured_flow,
            turbofan_flow: split.turbofan_flow,
            ramjet_flow: split.ramjet_flow,
            spilled_flow: inlet.spilled_flow,
            bleed_flow: inlet.bleed_flow,
            bypass_door_flow: split.flow.bypass_door_flow,
            fuel_flow: performance.fuel_flow,
            turbofan_fuel_flow: turbofan_fuel(turbofan, split),
            ramjet_fuel_flow: ramjet.map_or(0.0, |r| r.fuel_flow),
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
            surge_margin: turbofan.map_or(0.0, |t| t.surge_margin),
            ramjet_tt4: ramjet.map_or(stagnation, |r| r.combustor_exit.total_temperature()),
            equivalence_ratio: ramjet.map_or(0.0, |r| r.equivalence_ratio),
            mode: self.logic.mode().code(),
            transition_fraction: self.logic.transition_fraction(),
            over_temperature: turbofan.is_some()
                && (stagnation > schedule.tt2_max || turbofan_tt4 > limits.max_tt4_k),
        }
    }
}

/// Step 4, air valve: the turbofan takes at most its demand W_tf of the offered
/// `(1 - x) W2`; when it gets less (the valve closing its duct) its flow, fuel and exhaust
/// scale with the fraction taken. The ramjet takes what the valve offers once lit; unlit,
/// its duct's air is dumped. A stream of less than a thousandth of the engine flow (a duct
/// all but closed) is left out of the nozzle and the ramjet, whose areas and Mach numbers
/// it would make degenerate. (Half of one 10 ms valve stroke at 0.2/s: valve positions
/// summed from such strokes never sit on the threshold, where round-off would decide.)
fn valve_split(
    inlet: &InletSolution,
    valve: Valve,
    turbofan: Option<&TurbofanFlow>,
) -> Result<Split, TbccError> {
    let turbofan_demand = turbofan.map_or(0.0, |t| t.air_flow);
    let flow = split_engine_flow(
        inlet,
        valve.position,
        DuctAcceptance::UpTo(turbofan_demand),
        if valve.ramjet_lit {
            DuctAcceptance::TakesAll
        } else {
            DuctAcceptance::UpTo(0.0)
        },
    )?;
    let turbofan_flow = flow.turbofan_duct.mass_flow();
    let ramjet_flow = flow.ramjet_duct.mass_flow();
    let taken = if turbofan_demand > 0.0 {
        turbofan_flow / turbofan_demand
    } else {
        0.0
    };
    let flowing = |stream: f64| stream > MIN_STREAM_FRACTION * inlet.engine_flow;
    let turbofan_stream = match turbofan {
        Some(t) if flowing(turbofan_flow) => Some(NozzleStream {
            station: t.exhaust.with_mass_flow(t.exhaust.mass_flow() * taken)?,
            throat_area: t.throat_area * taken,
        }),
        _ => None,
    };
    Ok(Split {
        flow,
        turbofan_flow,
        ramjet_flow,
        taken,
        turbofan_stream,
        ramjet_entry: (valve.ramjet_lit && flowing(ramjet_flow)).then_some(flow.ramjet_duct),
    })
}

/// Whether the ramjet's fully expanded jet (its combustor exit expanded isentropically to
/// ambient pressure) is faster than the turbofan's: with the same ram drag per kilogram of
/// air, the faster jet makes more thrust of each kilogram the valve gives it (ideal specific
/// thrust V_j - V0). The turbofan's jet is that of its solved exhaust, whether its duct
/// flows or not (on the reverse transition the relit turbofan's duct opens from closed).
/// True when the turbofan is not solved; false without a ramjet solution or when a jet
/// cannot be expanded.
fn ramjet_jet_faster(
    flight: &FlightState,
    turbofan: Option<&TurbofanFlow>,
    ramjet: Option<&RamjetSolution>,
) -> bool {
    let jet_speed = |station: &FlowStation| {
        station
            .static_from_pressure(flight.ambient.pressure.min(station.total_pressure()))
            .map(|jet| jet.velocity)
            .ok()
    };
    match (ramjet, turbofan) {
        (None, _) => false,
        (Some(_), None) => true,
        (Some(ramjet), Some(turbofan)) => {
            match (
                jet_speed(&ramjet.combustor_exit),
                jet_speed(&turbofan.exhaust),
            ) {
                (Some(ramjet), Some(turbofan)) => ramjet > turbofan,
                _ => false,
            }
        }
    }
}

/// Step 6, shared nozzle, with the streams that flow.
fn nozzle_step(
    plant: &Plant,
    flight: &FlightState,
    split: &Split,
    ramjet: Option<&RamjetSolution>,
) -> Result<NozzleStep, TbccError> {
    let ramjet_stream = ramjet.map(|r| NozzleStream {
        station: r.combustor_exit,
        throat_area: r.nozzle_throat_area,
    });
    if split.turbofan_stream.is_none() && ramjet_stream.is_none() {
        return Ok(NozzleStep {
            gross_thrust: 0.0,
            exit_area: 0.0,
        });
    }
    let nozzle = plant.shared_nozzle.solve(
        split.turbofan_stream.as_ref(),
        ramjet_stream.as_ref(),
        flight.ambient.pressure,
    )?;
    Ok(NozzleStep {
        gross_thrust: nozzle.nozzle.gross_thrust,
        exit_area: nozzle.exit_area,
    })
}

/// Net thrust F_N = F_g - (W_tf + W_rj) V0.
fn net_thrust(flight: &FlightState, split: &Split, nozzle: &NozzleStep) -> f64 {
    nozzle.gross_thrust - (split.turbofan_flow + split.ramjet_flow) * flight.speed
}

/// The turbofan's fuel for the fraction of its demand it takes, kg/s.
fn turbofan_fuel(turbofan: Option<&TurbofanFlow>, split: &Split) -> f64 {
    turbofan.map_or(0.0, |t| t.fuel_flow * split.taken)
}

/// Step 7, installation: spillage, bleed, bypass-door and base drags and the installed
/// thrust F_N - D.
#[allow(clippy::too_many_arguments)]
fn installation_step(
    plant: &Plant,
    flight: &FlightState,
    inlet: &InletSolution,
    spillage_drag: f64,
    turbofan: Option<&TurbofanFlow>,
    split: &Split,
    nozzle: &NozzleStep,
    ramjet: &RamjetStep,
) -> Result<InstalledPerformance, TbccError> {
    let base = nozzle_base_drag(
        &plant.base_correlation,
        inlet,
        plant.shared_nozzle.parameters().max_exit_area,
        nozzle.exit_area,
    )?;
    let ramjet_fuel = ramjet.solution.as_ref().map_or(0.0, |r| r.fuel_flow);
    Ok(installed_performance(
        net_thrust(flight, split, nozzle),
        InstallationDrags {
            spillage: spillage_drag,
            bleed: bleed_drag(inlet, DEFAULT_BLEED_EXIT_ANGLE)?,
            bypass: split.flow.bypass_drag(inlet, DEFAULT_BYPASS_EXIT_ANGLE)?,
            base: base.drag,
        },
        turbofan_fuel(turbofan, split) + ramjet_fuel,
    )?)
}
