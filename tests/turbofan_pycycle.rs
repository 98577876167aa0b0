//! The turbofan against pyCycle's published `mixedflow_turbofan` case
//! (../shared/reference/pycycle-mixedflow-turbofan.json: om-pycycle 4.4.0, CEA
//! equilibrium thermodynamics). Tolerances: DESIGN 1 % and OD (T4 = 3100 R) 1.5 % on
//! net and gross thrust, fuel flow, TSFC and airflow; the other quantities are printed
//! (`cargo test --test turbofan_pycycle -- --nocapture`).

mod support;

use serde_json::Value;
use support::turbofan::*;
use tbcc::turbofan::validation::{deltas, table};
use tbcc::turbofan::Performance;

fn compare(performance: &Performance, point: &Value, tolerance: f64) {
    let deltas = deltas(performance, point).expect("the reference has every field");
    println!("{}", table(&deltas));
    for d in deltas.iter().filter(|d| d.checked) {
        let deviation = d.relative();
        assert!(
            deviation.abs() <= tolerance,
            "{}: deviation {deviation:e} above {tolerance}",
            d.name
        );
    }
}

#[test]
fn design_reproduces_pycycle_within_one_percent() {
    compare(
        engine().design_performance(),
        &reference()["points"]["DESIGN"],
        0.01,
    );
}

#[test]
fn off_design_reproduces_pycycle_within_one_and_a_half_percent() {
    let engine = engine();
    let r = reference();
    let od = &r["points"]["OD"];
    let mut solver = engine.off_design_solver();
    let mut point = engine.design_point();
    point.tt4_k = od["T4_R"].as_f64().unwrap() * RANKINE;
    let solution = engine.solve(&mut solver, &point).unwrap();
    println!(
        "OD: {} iterations, {} evaluations",
        solution.iterations, solution.residual_evaluations
    );
    compare(&solution.performance, od, 0.015);
}

#[test]
fn off_design_at_the_design_point_returns_the_design() {
    let engine = engine();
    let mut solver = engine.off_design_solver();
    let solution = engine.solve(&mut solver, &engine.design_point()).unwrap();
    let design = engine.design_performance();
    // The off-design balance at the design inputs must land on the design sizing.
    for (name, ours, design) in [
        ("Fn", solution.performance.net_thrust_n, design.net_thrust_n),
        ("W", solution.performance.airflow_kg_s, design.airflow_kg_s),
        ("N1", solution.performance.n1_rpm, design.n1_rpm),
        ("N2", solution.performance.n2_rpm, design.n2_rpm),
    ] {
        assert!(
            ((ours - design) / design).abs() < 1e-6,
            "{name}: {ours} vs design {design}"
        );
    }
}
