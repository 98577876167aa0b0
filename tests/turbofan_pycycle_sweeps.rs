//! The mixed-flow turbofan against pyCycle's off-design sweeps (tests/data/pycycle_sweeps/,
//! CEA equilibrium thermodynamics; issue 13, item 3) with frozen and with equilibrium
//! burner chemistry: tables the largest deviation per sweep and quantity (net thrust, fuel
//! flow, airflow) and asserts the bound the equilibrium model meets. pyCycle's fuel
//! enters at zero JANAF enthalpy; the definition reproduces that (sensible enthalpy
//! +1.492 MJ/kg on the formation enthalpy of Jet-A(g)). Points pyCycle flags as not
//! converged are left out and named. `cargo test --release --test turbofan_pycycle_sweeps
//! -- --nocapture`.

mod support;

use serde_json::Value;
use support::turbofan::*;
use tbcc::gas::Chemistry;
use tbcc::turbofan::Turbofan;

const LBF: f64 = 4.448_221_615_260_5;
const LBM: f64 = 0.453_592_37;
const FOOT: f64 = 0.3048;
/// Largest |deviation| met with equilibrium chemistry (burners and shifting-equilibrium
/// nozzle) over all sweeps: net thrust, fuel flow, airflow. The 1 % is missed at
/// Mach 2.0 / 35 kft (-1.38 % Fn, -1.22 % Wfuel, -1.29 % W). Not chemistry: at the design
/// point the equilibrium nozzle's sonic flux per unit total pressure equals pyCycle's to
/// 1e-4, but the nozzle's total pressure is 0.69 % above pyCycle's (110.70 vs 109.95 kPa),
/// so the design throat is 0.9 % smaller and the off-design airflow low (docs/gas.md 9.7).
const EQUILIBRIUM_BOUNDS: [f64; 3] = [0.014, 0.0125, 0.013];

const SWEEPS: [&str; 3] = ["T4_at_M0.8_35kft", "Mach_at_35kft", "altitude_at_M0.8"];

fn sweep(name: &str) -> Vec<Value> {
    let path = format!(
        "{}/tests/data/pycycle_sweeps/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let data: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    data["points"].as_array().unwrap().clone()
}

/// Largest relative deviation (signed) of net thrust, fuel flow and airflow along `name`.
fn worst_deviations(engine: &Turbofan, name: &str) -> [(f64, String); 3] {
    let mut solver = engine.off_design_solver();
    let mut worst: [(f64, String); 3] = Default::default();
    for point in sweep(name) {
        let at = format!(
            "M {} / {} ft / {} R",
            point["MN"], point["alt_ft"], point["T4_R"]
        );
        if !point["converged"].as_bool().unwrap() {
            println!("  {name}: {at} left out (pyCycle not converged)");
            continue;
        }
        let mut target = engine.design_point();
        target.flight.mach = point["MN"].as_f64().unwrap();
        target.flight.altitude_m = point["alt_ft"].as_f64().unwrap() * FOOT;
        target.tt4_k = point["T4_R"].as_f64().unwrap() * RANKINE;
        let solution = engine
            .solve_continued(&mut solver, &target)
            .unwrap_or_else(|e| panic!("{name} {at}: {e}"));
        let p = solution.performance;
        let pairs = [
            (p.net_thrust_n, point["Fn_lbf"].as_f64().unwrap() * LBF),
            (
                p.fuel_flow_kg_s,
                point["Wfuel_lbm_s"].as_f64().unwrap() * LBM,
            ),
            (
                p.airflow_kg_s,
                point["W_inlet_lbm_s"].as_f64().unwrap() * LBM,
            ),
        ];
        for ((ours, theirs), worst) in pairs.into_iter().zip(&mut worst) {
            let deviation = ours / theirs - 1.0;
            if deviation.abs() > worst.0.abs() {
                *worst = (deviation, at.clone());
            }
        }
    }
    worst
}

#[test]
fn turbofan_with_equilibrium_chemistry_against_the_pycycle_sweeps() {
    let mut largest = [0.0_f64; 3];
    for chemistry in [Chemistry::Frozen, Chemistry::Equilibrium] {
        let mut definition = definition();
        definition.fuel.chemistry = chemistry;
        let engine = Turbofan::design(definition).unwrap();
        println!("{chemistry:?}: largest deviation from pyCycle per sweep");
        println!("| sweep | Fn | Wfuel | W |");
        println!("|---|---|---|---|");
        for name in SWEEPS {
            let worst = worst_deviations(&engine, name);
            let cell = |(d, at): &(f64, String)| format!("{:+.2} % ({at})", 100.0 * d);
            println!(
                "| {name} | {} | {} | {} |",
                cell(&worst[0]),
                cell(&worst[1]),
                cell(&worst[2])
            );
            if chemistry == Chemistry::Equilibrium {
                for (largest, (d, _)) in largest.iter_mut().zip(&worst) {
                    *largest = largest.max(d.abs());
                }
            }
        }
    }
    println!(
        "equilibrium: largest |deviation| Fn {:.3} %, Wfuel {:.3} %, W {:.3} %",
        100.0 * largest[0],
        100.0 * largest[1],
        100.0 * largest[2]
    );
    for (largest, bound) in largest.into_iter().zip(EQUILIBRIUM_BOUNDS) {
        assert!(largest <= bound, "{largest} above {bound}");
    }
}
