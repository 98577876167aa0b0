//! Drives the HypersonicVehicle model in plain Rust through its FmuModel implementation,
//! exactly as the export layer does, without any FMI machinery.

#![allow(dead_code)] // each test binary uses its own part of this module

use fmi_export::{Context, FmuModel, Logger, Record, Status, Values, VariableId};
use hypersonic_vehicle_model::HypersonicVehicle;
use hypersonic_vehicle_model::Var;
use std::sync::{Arc, Mutex};

/// One vehicle with its value store, clock and captured log.
pub struct Flight {
    pub model: HypersonicVehicle,
    pub values: Values,
    pub time: f64,
    pub log: Logger,
    pub records: Arc<Mutex<Vec<Record>>>,
}

impl Flight {
    /// A vehicle with the given Real parameters changed from their defaults, initialized.
    pub fn new(parameters: &[(Var, f64)]) -> Self {
        let info = HypersonicVehicle::info();
        let mut values = Values::start(&info.variables);
        for &(var, x) in parameters {
            values.set_real(var, x);
        }
        let (log, records) = Logger::capture("test");
        let context = Context::default();
        let mut model = HypersonicVehicle::instantiate(&context).unwrap();
        model.enter_initialization(&context, &values, &log).unwrap();
        model.exit_initialization(0.0, &mut values, &log).unwrap();
        Flight {
            model,
            values,
            time: 0.0,
            log,
            records,
        }
    }

    pub fn get(&self, var: Var) -> f64 {
        self.values.real(var)
    }

    pub fn phase(&self) -> i32 {
        self.values.integer(Var::GuidancePhase)
    }

    pub fn set(&mut self, var: Var, x: f64) {
        self.values.set_real(var, x);
    }

    /// The engine inputs of one engine.
    pub fn set_engine(&mut self, thrust: f64, fuel_flow: f64) {
        self.set(Var::EngineThrust, thrust);
        self.set(Var::EngineFuelFlow, fuel_flow);
    }

    pub fn step(&mut self, h: f64) -> Status {
        let status = self
            .model
            .do_step(self.time, h, &mut self.values, &self.log)
            .unwrap_or_else(|e| panic!("step at t = {}: {}", self.time, e.message));
        self.time += h;
        status
    }

    /// Every Real output, in value-reference order.
    pub fn outputs(&self) -> Vec<f64> {
        HypersonicVehicle::info()
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == fmi_export::Causality::Output)
            .filter_map(|(vr, _)| match self.values.scalar(vr as u32) {
                Some(fmi_export::Scalar::Real(x)) => Some(*x),
                _ => None,
            })
            .collect()
    }

    pub fn warnings(&self) -> Vec<String> {
        self.records
            .lock()
            .unwrap()
            .iter()
            .filter(|r| r.status == Status::Warning)
            .map(|r| r.message.clone())
            .collect()
    }
}

/// The value reference of a variable, for messages.
pub fn vr(var: Var) -> u32 {
    var.value_reference()
}

/// A small deterministic generator (64-bit LCG, Knuth's MMIX constants) so that the random
/// tests repeat exactly.
pub struct Random(u64);

impl Random {
    pub fn new(seed: u64) -> Self {
        Random(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// Uniform in [0, 1).
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Log-uniform in [low, high).
    pub fn log_uniform(&mut self, low: f64, high: f64) -> f64 {
        low * (high / low).powf(self.next())
    }
}
