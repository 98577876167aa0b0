//! The Newton solver on the turbofan's balances: the engine of
//! `resources/engines/pycycle_mixedflow.json` (pyCycle's `mixedflow_turbofan` inputs),
//! its design balance against pyCycle's published design point, and the off-design
//! balance (9 named unknowns) recovering, sweeping and failing cleanly.

use tbcc::resources;
use tbcc::turbofan::unknowns::{entries, OffDesignUnknowns};
use tbcc::turbofan::{EngineDefinition, OperatingPoint, Turbofan};

const RANKINE: f64 = 5.0 / 9.0;

fn engine() -> Turbofan {
    let path = resources::repository().join("engines/pycycle_mixedflow.json");
    Turbofan::design(EngineDefinition::from_json_path(path).unwrap()).unwrap()
}

/// Largest residual magnitude of the off-design balance at `unknowns`.
fn largest_residual(
    engine: &Turbofan,
    point: &OperatingPoint,
    unknowns: &OffDesignUnknowns<f64>,
    statics: bool,
) -> f64 {
    let residuals = engine
        .off_design_residuals(point, unknowns, statics)
        .unwrap();
    entries(&residuals)
        .into_iter()
        .fold(0.0, |largest, r| largest.max(r.abs()))
}

/// The design balance against pyCycle's published design point (turbine pressure ratios
/// 2.0430 and 4.0981, Fn 24465.2 N); the deviations come from the thermo models (frozen
/// products against CEA equilibrium) and are printed.
#[test]
fn design_balance_against_pycycle() {
    let engine = engine();
    let ratios = engine.design_unknowns().turbine_pressure_ratios;
    let performance = engine.design_performance();
    let deviation = |ours: f64, theirs: f64| 100.0 * (ours - theirs) / theirs;
    println!(
        "HPT PR {:.4} ({:+.2} %), LPT PR {:.4} ({:+.2} %), Fn {:.1} N ({:+.2} %)",
        ratios.hpt,
        deviation(ratios.hpt, 2.043026558944923),
        ratios.lpt,
        deviation(ratios.lpt, 4.098132508994927),
        performance.net_thrust_n,
        deviation(performance.net_thrust_n, 24465.218781048785),
    );
    assert!(deviation(ratios.hpt, 2.043026558944923).abs() < 1.0);
    assert!(deviation(ratios.lpt, 4.098132508994927).abs() < 2.0);
    assert!(deviation(performance.net_thrust_n, 24465.218781048785).abs() < 2.0);
    // The design unknowns balance the off-design residuals at the design point.
    let residual = largest_residual(
        &engine,
        &engine.design_point(),
        engine.design_unknowns(),
        true,
    );
    assert!(residual <= 1e-8, "{residual:e}");
}

#[test]
fn off_design_at_design_conditions_recovers_the_design_point() {
    let engine = engine();
    let design = *engine.design_unknowns();
    let mut start = design;
    start.airflow *= 0.9;
    start.bypass_ratio *= 1.1;
    start.turbine_pressure_ratios.hpt *= 0.95;
    start.turbine_pressure_ratios.lpt *= 1.05;
    let mut solver = engine.off_design_solver();
    solver.set_start(&engine.design_point(), &start);
    let solution = engine.solve(&mut solver, &engine.design_point()).unwrap();
    println!(
        "{} iterations, {} evaluations, {} Jacobians",
        solution.iterations, solution.residual_evaluations, solution.jacobian_evaluations
    );
    let solved = entries(solver.converged_unknowns());
    for (i, (x, d)) in solved.iter().zip(entries(&design)).enumerate() {
        assert!(((x - d) / d).abs() < 1e-6, "unknown {i}: {x} vs {d}");
    }
}

#[test]
fn throttle_sweep_with_warm_starts() {
    let engine = engine();
    let mut solver = engine.off_design_solver();
    // Tt4 from the design 3200 R down to 2950 R in steps of 50 R, each from the previous
    // solution.
    for step in 0..=5 {
        let point = OperatingPoint {
            tt4_k: (3200.0 - f64::from(step) * 50.0) * RANKINE,
            ..engine.design_point()
        };
        let solution = engine
            .solve(&mut solver, &point)
            .unwrap_or_else(|e| panic!("Tt4 {} K: {e}", point.tt4_k));
        let x = solver.converged_unknowns();
        println!(
            "Tt4 {:.1} K: W {:.3} kg/s, BPR {:.4}, Fn {:.1} N, {} evaluations, {} Jacobians",
            point.tt4_k,
            x.airflow,
            x.bypass_ratio,
            solution.performance.net_thrust_n,
            solution.residual_evaluations,
            solution.jacobian_evaluations
        );
        assert!(largest_residual(&engine, &point, x, false) <= 1e-8);
        assert!(solution.performance.net_thrust_n > 0.0);
        assert!(solution.performance.fuel_flow_kg_s > 0.0);
        // A 50 R step from the previous solution needs at most one new Jacobian; the
        // first step has none to reuse (the design point converged at its start), so it
        // takes a fresh one and may refresh it once. Measured: 0, 2, 1, 1, 1, 0.
        let most = if step == 1 { 2 } else { 1 };
        assert!(solution.jacobian_evaluations <= most, "{solution:?}");
    }
}

/// A point the engine cannot reach from its last solution in one warm-started solve must
/// come back as an error naming what failed, with the solver's last converged unknowns
/// kept (finite, unchanged), not as a panic or NaN.
#[test]
fn infeasible_operating_point_fails_cleanly() {
    let engine = engine();
    let mut solver = engine.off_design_solver();
    let kept = *solver.converged_unknowns();
    let mut point = engine.design_point();
    point.flight.mach = 3.5;
    point.flight.altitude_m = 0.0;
    let error = engine
        .solve(&mut solver, &point)
        .expect_err("M 3.5 at sea level is beyond one warm start from the design point");
    let message = error.to_string();
    println!("{message}");
    assert!(!message.contains("NaN"), "{message}");
    assert_eq!(*solver.converged_unknowns(), kept);
    assert!(entries(solver.converged_unknowns())
        .iter()
        .all(|v| v.is_finite()));
}

/// Without the static solves at the element exits the balance is the same (statics do
/// not enter the residuals except at the mixer and nozzle, which keep them).
#[test]
fn statics_off_gives_the_same_balance() {
    let engine = engine();
    let mut solver = engine.off_design_solver();
    let point = OperatingPoint {
        tt4_k: 3100.0 * RANKINE,
        ..engine.design_point()
    };
    engine.solve(&mut solver, &point).unwrap();
    let x = solver.converged_unknowns();
    let with = engine.off_design_residuals(&point, x, true).unwrap();
    let without = engine.off_design_residuals(&point, x, false).unwrap();
    assert_eq!(with, without);
    assert!(largest_residual(&engine, &point, x, true) <= 1e-8);
}
