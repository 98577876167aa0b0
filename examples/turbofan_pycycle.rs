//! Prints the deltas of the turbofan against pyCycle's published `mixedflow_turbofan`
//! DESIGN and OD points, with the default monotone-cubic maps and with pyCycle's own
//! multilinear (`slinear`) interpolation.
//!
//! `cargo run --release --example turbofan_pycycle [-- --json OUT]`: with `--json`, also
//! times the OD point (cold: a fresh solver from the design point; warm: from a point 1 K
//! of Tt4 away) and writes the times and the OD figures there, for
//! `scripts/pycycle_side_by_side.py`.

use tbcc::resources;
use tbcc::turbofan::definition::MapInterpolation;
use tbcc::turbofan::validation::{deltas, table};
use tbcc::turbofan::{EngineDefinition, Turbofan, TurbofanError};

use std::time::Instant;

/// Median of `runs` timings of `solve`, s.
fn median_seconds(runs: usize, mut solve: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            solve();
            start.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[runs / 2]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let reference_path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/reference/pycycle-mixedflow-turbofan.json");
    let json_out = std::env::args()
        .skip_while(|a| a != "--json")
        .nth(1)
        .map(std::path::PathBuf::from);
    let reference: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(reference_path)?)?;
    let points = &reference["points"];
    let od_tt4 = reference["design_inputs"]["od_point"]["T4_R"]
        .as_f64()
        .ok_or("reference lacks the OD T4")?
        * 5.0
        / 9.0;
    for interpolation in [
        MapInterpolation::MonotoneCubic,
        MapInterpolation::Multilinear,
    ] {
        let mut definition = EngineDefinition::from_json_path(
            resources::repository().join("engines/pycycle_mixedflow.json"),
        )?;
        definition.map_interpolation = interpolation;
        let engine = Turbofan::design(definition)?;
        let mut solver = engine.off_design_solver();
        let mut point = engine.design_point();
        point.tt4_k = od_tt4;
        let od = engine.solve(&mut solver, &point)?;
        for (name, performance, published) in [
            ("DESIGN", engine.design_performance(), &points["DESIGN"]),
            ("OD (T4 = 3100 R)", &od.performance, &points["OD"]),
        ] {
            let rows = deltas(performance, published).ok_or(TurbofanError::MissingDesignValue {
                quantity: "reference field",
            })?;
            println!("## {name}, maps {interpolation:?} (* = accepted within tolerance)\n");
            println!("{}", table(&rows));
        }
        if let (Some(path), MapInterpolation::MonotoneCubic) = (&json_out, interpolation) {
            let cold = median_seconds(201, || {
                let mut fresh = engine.off_design_solver();
                engine.solve(&mut fresh, &point).expect("OD point");
            });
            let neighbour = tbcc::turbofan::OperatingPoint {
                tt4_k: point.tt4_k + 1.0,
                ..point
            };
            let mut toggle = false;
            let warm = median_seconds(2001, || {
                toggle = !toggle;
                let target = if toggle { &neighbour } else { &point };
                engine.solve(&mut solver, target).expect("OD point");
            });
            let p = &od.performance;
            let figures = serde_json::json!({
                "od_cold_s": cold,
                "od_warm_s": warm,
                "net_thrust_n": p.net_thrust_n,
                "fuel_flow_kg_s": p.fuel_flow_kg_s,
                "airflow_kg_s": p.airflow_kg_s,
            });
            std::fs::write(path, serde_json::to_string_pretty(&figures)?)?;
        }
    }
    Ok(())
}
