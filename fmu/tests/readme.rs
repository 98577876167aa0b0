//! The README's generated variable tables are the ones the packager writes from the models'
//! variable tables (`cargo run --release -p fmu` rewrites them).

use fmi_export::{FmuModel, ModelInfo};
use std::path::Path;

fn assert_current(info: ModelInfo) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../README.md");
    let readme = std::fs::read_to_string(path).unwrap();
    let name = info.name;
    assert!(
        fmu::readme::with_variable_table(&readme, &info).unwrap() == readme,
        "README.md's {name} variable table is stale: run `cargo run --release -p fmu` and commit it"
    );
}

#[test]
fn the_tbcc_engine_table_is_current() {
    assert_current(tbcc_engine_model::TbccEngine::info());
}

#[test]
fn the_hypersonic_vehicle_table_is_current() {
    assert_current(hypersonic_vehicle_model::HypersonicVehicle::info());
}
