//! Shared by the turbofan tests: the pyCycle reference case and the engine designed
//! from `pycycle_mixedflow.json`.

use serde_json::Value;
use std::path::{Path, PathBuf};
use tbcc::resources;
use tbcc::turbofan::{EngineDefinition, Turbofan};

/// Published pyCycle mixedflow_turbofan case (om-pycycle 4.4.0), in `../shared` beside the
/// checkout (where CI puts it too).
pub fn reference_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/reference/pycycle-mixedflow-turbofan.json")
}

pub const RANKINE: f64 = 5.0 / 9.0;

pub fn reference() -> Value {
    serde_json::from_str(&std::fs::read_to_string(reference_path()).unwrap()).unwrap()
}

pub fn definition() -> EngineDefinition {
    EngineDefinition::from_json_path(resources::repository().join("engines/pycycle_mixedflow.json"))
        .unwrap()
}

pub fn engine() -> Turbofan {
    Turbofan::design(definition()).unwrap()
}
