//! `TbccEngine`: the turbine-based combined-cycle engine as one FMU model: the glue between
//! the variable table and the combined engine of [`tbcc::tbcc`] (docs/tbcc.md).
//!
//! Station 0 outputs: the flight condition of [`tbcc::flight`] (U.S. Standard Atmosphere
//! 1976 with a temperature offset, V0 = M0 a0 and the total state of thermally perfect
//! air), computed once per communication step and passed to every sub-step.
//!
//! Every communication step is cut into equal sub-steps no longer than `solver.subStep`;
//! each advances the engine's dynamic states ([`tbcc::tbcc::EngineState`]). The engine
//! outputs are for `engine.count` identical engines.

use std::path::PathBuf;
use std::sync::Arc;

use fmi_export::{
    Context, DefaultExperiment, FmuModel, Logger, ModelError, ModelInfo, Status, Values, Variable,
};
use serde::{Deserialize, Serialize};
use tbcc::flight::FlightState;
use tbcc::gas::Chemistry;
use tbcc::resources;
use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
use tbcc::tbcc::{
    EngineInputs, EngineState, Plant, PlantParameters, StepNotes, TbccError, ThrottleMeaning,
};

fmi_export::variable_table! {
    /// The TbccEngine variables; the value reference is the position.
    pub enum Var {
        FlightMach => Variable::real("flight.Mach", "Flight Mach number").input(0.0).range(0.0, 5.0).unit("1"),
        FlightAltitude => Variable::real("flight.altitude", "Geometric flight altitude above sea level").input(0.0).range(0.0, 30_000.0).unit("m").display_unit("ft"),
        FlightDeltaIsa => Variable::real("flight.deltaISA", "Ambient temperature offset from the standard day (the range keeps the coldest stratosphere above the gas model's 180 K)").input(0.0).range(-35.0, 35.0).unit("K"),
        AmbientT => Variable::real("ambient.T", "Ambient static temperature (station 0)").output().unit("K").display_unit("degC").depends_on([Var::FlightAltitude, Var::FlightDeltaIsa]),
        AmbientP => Variable::real("ambient.p", "Ambient static pressure (station 0)").output().unit("Pa").display_unit("kPa").depends_on([Var::FlightAltitude, Var::FlightDeltaIsa]),
        AmbientRho => Variable::real("ambient.rho", "Ambient density (station 0)").output().unit("kg/m3").depends_on([Var::FlightAltitude, Var::FlightDeltaIsa]),
        AmbientA => Variable::real("ambient.a", "Ambient speed of sound (station 0)").output().unit("m/s").depends_on([Var::FlightAltitude, Var::FlightDeltaIsa]),
        FreestreamV => Variable::real("freestream.V", "Flight speed (station 0)").output().unit("m/s").depends_on([Var::FlightMach, Var::FlightAltitude, Var::FlightDeltaIsa]),
        FreestreamTt => Variable::real("freestream.Tt", "Free-stream total temperature, thermally perfect air (station 0)").output().unit("K").depends_on([Var::FlightMach, Var::FlightAltitude, Var::FlightDeltaIsa]),
        FreestreamPt => Variable::real("freestream.Pt", "Free-stream total pressure, thermally perfect air (station 0)").output().unit("Pa").display_unit("kPa").depends_on([Var::FlightMach, Var::FlightAltitude, Var::FlightDeltaIsa]),
        ControlThrottle => Variable::real("control.throttle", "Power demand, in the meaning of control.throttleMeaning; with its default 0: turbofan idle (0) to maximum dry (1); ramjet lean to rich limit in ramjet mode; through a transition the installed thrust at its start is held instead (the turbofan throttled below this setting while the ramjet is at its lean limit)").input(1.0).range(0.0, 1.0).unit("1"),
        ControlAfterburner => Variable::real("control.afterburner", "Afterburner demand: off (0), lowest (just above 0) to highest reheat temperature (1)").input(0.0).range(0.0, 1.0).unit("1"),
        ControlMode => Variable::integer("control.mode", "Mode command: 0 automatic (transition at transition.Mach), 1 turbofan only, 2 ramjet only").input(0).range(0.0, 2.0),
        TransitionMach => Variable::real("transition.Mach", "Flight Mach number at which the automatic turbofan-to-ramjet transition starts (Wang et al. 2011: 2.0 to 3.5); where the ramjet cannot yet carry the installed thrust the air valve waits, both engines running, until it can or Tt2 reaches limits.Tt2Max").parameter(2.5).range(2.0, 3.5).unit("1"),
        TransitionHysteresis => Variable::real("transition.hysteresis", "The reverse transition starts this far below transition.Mach").parameter(0.1).range(0.0, 0.5).unit("1"),
        TransitionValveRate => Variable::real("transition.valveRate", "Air-valve rate limit, full strokes per second (the valve may wait for the ramjet: see transition.Mach)").parameter(0.2).range(0.01, 10.0).unit("1/s"),
        RamjetIgnitionDelay => Variable::real("ramjet.ignitionDelay", "Time from the first ramjet fuel to a stable flame").parameter(0.5).range(0.0, 10.0).unit("s"),
        RamjetIgnitionMach => Variable::real("ramjet.ignitionMach", "Lowest flight Mach number at which the ramjet burns").parameter(1.8).range(1.2, 3.0).unit("1"),
        LimitsTt2Max => Variable::real("limits.Tt2Max", "Fan-face total temperature at which the transition starts early, and above which the running turbofan is over temperature").parameter(tbcc::tbcc::plant::DEFAULT_TT2_MAX_K).range(300.0, 1000.0).unit("K"),
        InletDesignMach => Variable::real("inlet.designMach", "Design (shock-on-lip) Mach number of the five-shock inlet").parameter(4.0).range(3.0, 5.0).unit("1"),
        EngineCount => Variable::integer("engine.count", "Number of identical engines the outputs are for").parameter(1).range(1.0, 16.0),
        EngineScale => Variable::real("engine.scale", "Size of one engine relative to the engine definition (airflow and thrust scale with it)").parameter(1.0).range(0.1, 20.0).unit("1"),
        EngineDefinition => Variable::string("engine.definition", "Turbofan definition file in the FMU's resources/engines/").parameter(tbcc::tbcc::plant::DEFAULT_DEFINITION_FILE),
        SolverSubStep => Variable::real("solver.subStep", "Longest internal sub-step of the engine dynamics; a communication step holds at most 1000 of them (fmi2DoStep refuses a longer step with fmi2Error)").parameter(0.02).range(1.0e-4, 0.1).unit("s"),
        ThrustInstalled => Variable::real("thrust.installed", "Installed thrust: net thrust minus the installation drags (negative when they exceed it)").output().unit("N").display_unit("kN"),
        ThrustNet => Variable::real("thrust.net", "Net thrust: gross thrust minus the ram drag of the engines' air").output().unit("N").display_unit("kN"),
        ThrustGross => Variable::real("thrust.gross", "Gross thrust of the shared nozzle").output().unit("N").display_unit("kN"),
        DragSpillage => Variable::real("drag.spillage", "Spillage (additive) drag with cowl-lip suction").output().unit("N").display_unit("kN"),
        DragBleed => Variable::real("drag.bleed", "Boundary-layer bleed drag").output().unit("N").display_unit("kN"),
        DragBypass => Variable::real("drag.bypass", "Bypass-door drag of the air neither engine takes").output().unit("N").display_unit("kN"),
        DragBase => Variable::real("drag.base", "Nozzle base (boattail) drag").output().unit("N").display_unit("kN"),
        DragTotal => Variable::real("drag.total", "Total installation drag").output().unit("N").display_unit("kN"),
        AirflowCaptured => Variable::real("airflow.captured", "Air entering the cowl").output().unit("kg/s"),
        AirflowTurbofan => Variable::real("airflow.turbofan", "Air through the turbofan").output().unit("kg/s"),
        AirflowRamjet => Variable::real("airflow.ramjet", "Air through the ramjet").output().unit("kg/s"),
        AirflowSpilled => Variable::real("airflow.spilled", "Air spilled ahead of the cowl lip").output().unit("kg/s"),
        AirflowBleed => Variable::real("airflow.bleed", "Boundary-layer bleed air").output().unit("kg/s"),
        AirflowBypass => Variable::real("airflow.bypass", "Air the inlet bypasses overboard: through its bypass doors and, while the terminal shock stands inside the cowl near restart, its throat stability bypass").output().unit("kg/s"),
        FuelMassFlow => Variable::real("fuel.massFlow", "Total fuel flow").output().unit("kg/s"),
        FuelTurbofan => Variable::real("fuel.turbofan", "Turbofan fuel flow (main burner and afterburner)").output().unit("kg/s"),
        FuelRamjet => Variable::real("fuel.ramjet", "Ramjet fuel flow").output().unit("kg/s"),
        SfcInstalled => Variable::real("performance.sfcInstalled", "Installed specific fuel consumption 3600 Wf / F_installed (0 unless the installed thrust is positive)").output().unit("kg/(N.h)"),
        IspInstalled => Variable::real("performance.ispInstalled", "Installed specific impulse F_installed / (Wf g0) (0 unless thrust is positive and fuel flows)").output().unit("s"),
        InletRecovery => Variable::real("inlet.recovery", "Total-pressure recovery Pt2/Pt0: shock system times subsonic diffuser").output().unit("1"),
        InletShockRecovery => Variable::real("inlet.shockRecovery", "Total-pressure recovery of the shock system alone").output().unit("1"),
        InletTt2 => Variable::real("inlet.Tt2", "Engine-face total temperature (station 2)").output().unit("K").display_unit("degC"),
        InletPt2 => Variable::real("inlet.Pt2", "Engine-face total pressure (station 2)").output().unit("Pa").display_unit("kPa"),
        InletMassFlowRatio => Variable::real("inlet.massFlowRatio", "Captured air over the free-stream flow through the capture area (0 at Mach 0)").output().unit("1"),
        InletUnstarted => Variable::boolean("inlet.unstarted", "The mixed-compression inlet is unstarted (the demand cannot be held with a started inlet)").output(),
        TurbofanN1 => Variable::real("turbofan.N1", "Low-pressure spool speed, percent of design").output().unit("1"),
        TurbofanN2 => Variable::real("turbofan.N2", "High-pressure spool speed, percent of design").output().unit("1"),
        TurbofanTt4 => Variable::real("turbofan.Tt4", "Turbofan burner exit total temperature (free-stream total temperature when shut down)").output().unit("K"),
        TurbofanSurgeMargin => Variable::real("turbofan.surgeMargin", "Smallest constant-speed surge margin of fan, LPC and HPC (0 when not running)").output().unit("1"),
        RamjetTt4 => Variable::real("ramjet.Tt4", "Ramjet combustor exit total temperature (free-stream total temperature when unlit)").output().unit("K"),
        RamjetEquivalenceRatio => Variable::real("ramjet.equivalenceRatio", "Ramjet equivalence ratio (0 when unlit)").output().unit("1"),
        ModeCurrent => Variable::integer("mode.current", "0 turbofan, 1 transition, 2 ramjet, 3 shut down").output().range(0.0, 3.0),
        TransitionFraction => Variable::real("transition.fraction", "Progress of the transition: air-valve position from the turbofan (0) to the ramjet (1) side").output().range(0.0, 1.0).unit("1"),
        LimitsOverTemperature => Variable::boolean("limits.overTemperature", "The running turbofan's fan-face temperature is above limits.Tt2Max or its Tt4 above the definition's limit").output(),
        GasChemistry => Variable::integer("gas.chemistry", "Chemistry of the turbofan's burner and afterburner, the ramjet combustor and the nozzles: 0 frozen complete-combustion products (fast), 1 chemical equilibrium (NASA CEA method, tabulated; built on first use, about 1 s): equilibrium burner exits, nozzles expanding with shifting equilibrium (docs/gas.md 9.7)").parameter(0).range(0.0, 1.0),
        ControlThrottleMeaning => Variable::integer("control.throttleMeaning", "Meaning of control.throttle: 0 per engine (default): the turbofan's power lever, idle to maximum dry, in turbofan mode and the ramjet's equivalence-ratio schedule, lean to rich limit, in ramjet mode; 1 thrust demand (experimental): F_min + throttle (F_max - F_min) of the installed thrust available at the flight condition in every mode, each engine set feed-forward from its tabulated steady thrust (trimmed on first use, about 0.25 s at a new flight condition); not the default: it steps the installed thrust by up to 1.2 % on part-throttle 0.1 Mach/s climbs, and 3 of the 17 transitions that hold it with the per-engine meaning lose it (after-drops of 11.6 and 12.9 % among them; docs/tbcc.md, Throttle)").parameter(0).range(0.0, 1.0),
    }
}

/// The most sub-steps one communication step may take (named in `solver.subStep`'s
/// description): it bounds the time fmi2DoStep takes.
pub const MAX_SUB_STEPS: u32 = 1000;

/// The engine model's state between communication points.
#[derive(Clone, Default, Serialize, Deserialize)]
pub struct TbccEngine {
    /// The sized hardware, shared by the instances of the same parameters; rebuilt from
    /// the parameters after a deserialized FMU state.
    #[serde(skip)]
    plant: Option<Arc<Plant>>,
    /// Where the engine definitions and maps are.
    resources: Option<PathBuf>,
    /// The dynamic state (`None` before initialization).
    engine: Option<EngineState>,
}

impl TbccEngine {
    /// The flight condition of the current inputs ([`tbcc::flight`]), written to the
    /// station 0 outputs; the engine's sub-steps read the same value.
    fn flight_condition(values: &mut Values) -> Result<FlightState, ModelError> {
        let flight = FlightState::new(
            values.real(Var::FlightMach),
            values.real(Var::FlightAltitude),
            values.real(Var::FlightDeltaIsa),
        )
        .map_err(|e| ModelError::error(e.to_string()))?;
        values.set_real(Var::AmbientT, flight.ambient.temperature);
        values.set_real(Var::AmbientP, flight.ambient.pressure);
        values.set_real(Var::AmbientRho, flight.ambient.density);
        values.set_real(Var::AmbientA, flight.ambient.speed_of_sound);
        values.set_real(Var::FreestreamV, flight.speed);
        values.set_real(Var::FreestreamTt, flight.total_temperature);
        values.set_real(Var::FreestreamPt, flight.total_pressure);
        Ok(flight)
    }

    fn plant_parameters(&self, values: &Values) -> Result<PlantParameters, ModelError> {
        let resources = self.resources.clone().ok_or_else(|| {
            ModelError::error(
                "the FMU's resources folder (engine definitions and maps) was not given by \
                 the importer (fmuResourceLocation is missing or not a local file: URI)",
            )
        })?;
        let definition_file = values.string(Var::EngineDefinition);
        resources::engine_definition(&resources, definition_file).map_err(|e| {
            ModelError::error(format!(
                "engine.definition = \"{definition_file}\" is not allowed: {e}; it must be the \
                 plain name of a file in the FMU's resources/{}/ (available: {})",
                resources::ENGINES,
                resources::engine_definitions(&resources).join(", ")
            ))
        })?;
        Ok(PlantParameters {
            resources,
            definition_file: definition_file.to_owned(),
            scale: values.real(Var::EngineScale),
            inlet_design_mach: values.real(Var::InletDesignMach),
            chemistry: match values.integer(Var::GasChemistry) {
                0 => Chemistry::Frozen,
                1 => Chemistry::Equilibrium,
                other => {
                    return Err(ModelError::error(format!(
                        "gas.chemistry = {other} is not allowed: 0 frozen or 1 equilibrium"
                    )))
                }
            },
            throttle_meaning: match values.integer(Var::ControlThrottleMeaning) {
                0 => ThrottleMeaning::PerEngine,
                1 => ThrottleMeaning::ThrustDemand,
                other => {
                    return Err(ModelError::error(format!(
                        "control.throttleMeaning = {other} is not allowed: 0 per engine or 1 \
                         thrust demand"
                    )))
                }
            },
        })
    }

    /// The plant of the current parameters (built or taken from the shared cache).
    fn plant(&mut self, values: &Values) -> Result<Arc<Plant>, ModelError> {
        if let Some(plant) = &self.plant {
            return Ok(Arc::clone(plant));
        }
        let parameters = self.plant_parameters(values)?;
        let plant = Plant::shared(&parameters).map_err(|e| {
            ModelError::error(format!(
                "cannot build the engine from engine.definition = \"{}\" with engine.scale = {} \
                 and inlet.designMach = {}: {e}",
                parameters.definition_file, parameters.scale, parameters.inlet_design_mach
            ))
        })?;
        self.plant = Some(Arc::clone(&plant));
        Ok(plant)
    }

    fn schedule(values: &Values) -> ModeSchedule {
        ModeSchedule {
            transition_mach: values.real(Var::TransitionMach),
            hysteresis: values.real(Var::TransitionHysteresis),
            tt2_max: values.real(Var::LimitsTt2Max),
            valve_rate: values.real(Var::TransitionValveRate),
            ignition_delay: values.real(Var::RamjetIgnitionDelay),
            ramjet_ignition_mach: values.real(Var::RamjetIgnitionMach),
        }
    }

    fn inputs(values: &Values) -> Result<EngineInputs, ModelError> {
        let code = values.integer(Var::ControlMode);
        let command = ModeCommand::from_code(code).ok_or_else(|| {
            ModelError::error(format!("control.mode = {code} is not one of 0, 1, 2"))
        })?;
        Ok(EngineInputs {
            mach: values.real(Var::FlightMach),
            altitude: values.real(Var::FlightAltitude),
            delta_isa: values.real(Var::FlightDeltaIsa),
            throttle: values.real(Var::ControlThrottle),
            afterburner: values.real(Var::ControlAfterburner),
            command,
        })
    }

    /// Writes the engine outputs (times the engine count) and reports the step's notes. What
    /// the engine could not solve in a sub-step (and held or left out, as docs/tbcc.md says)
    /// is logged with fmi2Warning, but the call returns fmi2OK: the step did what the model
    /// defines, and OMSimulator 3 ends a whole run on any fmi2Warning from fmi2DoStep.
    fn publish(
        engine: &EngineState,
        notes: StepNotes,
        values: &mut Values,
        log: &Logger,
    ) -> Status {
        let o = engine.outputs();
        let count = f64::from(values.integer(Var::EngineCount));
        for (var, value) in [
            (Var::ThrustInstalled, o.installed_thrust),
            (Var::ThrustNet, o.net_thrust),
            (Var::ThrustGross, o.gross_thrust),
            (Var::DragSpillage, o.spillage_drag),
            (Var::DragBleed, o.bleed_drag),
            (Var::DragBypass, o.bypass_drag),
            (Var::DragBase, o.base_drag),
            (Var::DragTotal, o.total_drag),
            (Var::AirflowCaptured, o.captured_flow),
            (Var::AirflowTurbofan, o.turbofan_flow),
            (Var::AirflowRamjet, o.ramjet_flow),
            (Var::AirflowSpilled, o.spilled_flow),
            (Var::AirflowBleed, o.bleed_flow),
            (Var::AirflowBypass, o.bypass_door_flow),
            (Var::FuelMassFlow, o.fuel_flow),
            (Var::FuelTurbofan, o.turbofan_fuel_flow),
            (Var::FuelRamjet, o.ramjet_fuel_flow),
        ] {
            values.set_real(var, count * value);
        }
        for (var, value) in [
            (Var::SfcInstalled, o.installed_sfc),
            (Var::IspInstalled, o.installed_isp),
            (Var::InletRecovery, o.inlet_recovery),
            (Var::InletShockRecovery, o.inlet_shock_recovery),
            (Var::InletTt2, o.tt2),
            (Var::InletPt2, o.pt2),
            (Var::InletMassFlowRatio, o.mass_flow_ratio),
            (Var::TurbofanN1, o.n1),
            (Var::TurbofanN2, o.n2),
            (Var::TurbofanTt4, o.turbofan_tt4),
            (Var::TurbofanSurgeMargin, o.surge_margin),
            (Var::RamjetTt4, o.ramjet_tt4),
            (Var::RamjetEquivalenceRatio, o.equivalence_ratio),
            (Var::TransitionFraction, o.transition_fraction),
        ] {
            values.set_real(var, value);
        }
        values.set_boolean(Var::InletUnstarted, o.inlet_unstarted);
        values.set_boolean(Var::LimitsOverTemperature, o.over_temperature);
        values.set_integer(Var::ModeCurrent, o.mode);
        for event in notes.events.iter() {
            log.event(&format!("{event:?}"));
        }
        match notes.warning {
            Some(message) => {
                log.warning(&message);
                Status::Ok
            }
            None => Status::Ok,
        }
    }

    /// Advances the engine by `dt`; with `dt` = 0 (an evaluation between steps) a copy of
    /// the engine is evaluated and dropped, so that what an importer reads between steps
    /// never changes the trajectory.
    fn advance(
        &mut self,
        values: &mut Values,
        log: &Logger,
        flight: &FlightState,
        dt: f64,
    ) -> Result<Status, ModelError> {
        let plant = self.plant(values)?;
        let inputs = Self::inputs(values)?;
        let schedule = Self::schedule(values);
        let mut scratch;
        let engine = match self.engine.as_mut() {
            Some(engine) if dt == 0.0 => {
                scratch = engine.clone();
                &mut scratch
            }
            Some(engine) => engine,
            None => self.engine.insert(EngineState::new(&plant)),
        };
        // A relation that fails at an edge of its range (a round-off at Mach 1, a gas-table
        // bound) leaves this sub-step's outputs at the last solved values, with a warning
        // that names the condition; the dynamic states have moved on with the inputs.
        let notes = engine
            .advance_in(&plant, &inputs, flight, &schedule, dt)
            .unwrap_or_else(|e: TbccError| StepNotes {
                warning: Some(format!(
                    "engine not solved at flight.Mach = {}, flight.altitude = {} m, \
                     flight.deltaISA = {} K, control.throttle = {}, control.afterburner = {}: \
                     {e}; the outputs keep their last solved values this step",
                    inputs.mach,
                    inputs.altitude,
                    inputs.delta_isa,
                    inputs.throttle,
                    inputs.afterburner
                )),
                ..StepNotes::default()
            });
        Ok(Self::publish(engine, notes, values, log))
    }
}

impl FmuModel for TbccEngine {
    fn info() -> ModelInfo {
        ModelInfo {
            name: "TbccEngine",
            description: "Turbine-based combined-cycle engine (parallel turbofan and ramjet \
                          sharing a mixed-compression inlet and a nozzle): installed performance \
                          for vehicle trajectory simulation",
            version: env!("CARGO_PKG_VERSION"),
            variables: Var::definitions(),
            units: fmi_export::units::all(),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 10.0,
                step_size: 0.01,
            },
        }
    }

    fn instantiate(context: &Context) -> Result<Self, ModelError> {
        // Only the importer's resource location: a copy of the repository's folder is in the
        // FMU, and the binary must not depend on where it was built.
        Ok(TbccEngine {
            resources: context.resource_dir.clone(),
            ..TbccEngine::default()
        })
    }

    fn enter_initialization(
        &mut self,
        _context: &Context,
        values: &Values,
        _log: &Logger,
    ) -> Result<Status, ModelError> {
        // Parameters may have changed since instantiation (or a reset).
        self.plant = None;
        self.engine = None;
        self.plant(values)?;
        Ok(Status::Ok)
    }

    fn exit_initialization(
        &mut self,
        _time: f64,
        values: &mut Values,
        log: &Logger,
    ) -> Result<Status, ModelError> {
        Self::flight_condition(values)?;
        // Parameters may also be set in Initialization Mode: the plant of their final values
        // (from the shared cache when they did not change).
        self.plant = None;
        let plant = self.plant(values)?;
        let inputs = Self::inputs(values)?;
        // The steady state of the mode the sequence selects at the initial inputs; a mode
        // that cannot run there refuses initialization, naming the condition.
        let mut engine = EngineState::new(&plant);
        let notes = engine
            .trim(&plant, &inputs, &Self::schedule(values))
            .map_err(|e| {
                ModelError::error(format!(
                    "cannot start the engine at the initial inputs: {e}"
                ))
            })?;
        let status = Self::publish(&engine, notes, values, log);
        self.engine = Some(engine);
        Ok(status)
    }

    fn evaluate(
        &mut self,
        _time: f64,
        values: &mut Values,
        log: &Logger,
    ) -> Result<Status, ModelError> {
        if self.engine.is_none() {
            // Before initialization only the flight condition is known.
            Self::flight_condition(values)?;
            return Ok(Status::Ok);
        }
        let flight = Self::flight_condition(values)?;
        self.advance(values, log, &flight, 0.0)
    }

    fn largest_step(&self, values: &Values) -> Option<f64> {
        Some(f64::from(MAX_SUB_STEPS) * values.real(Var::SolverSubStep))
    }

    fn do_step(
        &mut self,
        _time: f64,
        step: f64,
        values: &mut Values,
        log: &Logger,
    ) -> Result<Status, ModelError> {
        let sub_steps = (step / values.real(Var::SolverSubStep)).ceil().max(1.0);
        let dt = step / sub_steps;
        // The inputs are held over the communication step: one flight condition for all.
        let flight = Self::flight_condition(values)?;
        let mut status = Status::Ok;
        for _ in 0..sub_steps as u64 {
            if self.advance(values, log, &flight, dt)? == Status::Warning {
                status = Status::Warning;
            }
        }
        Ok(status)
    }
}
