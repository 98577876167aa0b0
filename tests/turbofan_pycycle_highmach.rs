//! The high-Mach TBCC turbofan (`tbcc_turbofan.json`, issue 12 part 3) against NASA pyCycle
//! running the same cycle (tests/data/pycycle_highmach/, made by
//! scripts/pycycle_highmach.py: same maps, design point, losses and efficiencies; CEA
//! equilibrium thermodynamics): the design point and the Mach sweep along the 50 kPa path
//! at the design Tt4, with frozen and with equilibrium burner chemistry. Tables the
//! deviation per quantity (net thrust, fuel flow, airflow, OPR, bypass ratio, N1, N2) and
//! asserts the bounds below. Points pyCycle did not converge are left out and named (the
//! first of them is where pyCycle stops). `cargo test --release --test
//! turbofan_pycycle_highmach -- --nocapture`.

use serde_json::Value;
use tbcc::gas::Chemistry;
use tbcc::resources;
use tbcc::turbofan::definition::AltitudeKind;
use tbcc::turbofan::{EngineDefinition, Performance, Turbofan};

const LBF: f64 = 4.448_221_615_260_5;
const LBM: f64 = 0.453_592_37;
const FOOT: f64 = 0.3048;
const RANKINE: f64 = 5.0 / 9.0;

const QUANTITIES: [&str; 7] = ["Fn", "Wfuel", "W", "OPR", "BPR", "N1", "N2"];
/// Largest |deviation| allowed with equilibrium chemistry over the design point and the
/// sweep, per quantity of QUANTITIES: the measured worst case rounded up (BOUND_REASONS).
const EQUILIBRIUM_BOUNDS: [f64; 7] = [0.02, 0.025, 0.01, 0.05, 0.12, 0.035, 0.01];
const BOUND_REASONS: &str = "the measured worst case rounded up, NOT the mixed-flow \
    engine's bounds (1.6 % Fn, 1 % Wfuel, 1.1 % W in tests/turbofan_pycycle_sweeps.rs): at \
    design the bypass ratio is 4.9 % below pyCycle's (HPT pressure ratio +0.26 %, LPT \
    -0.26 %: the HP/LP work split the mixed-flow engine shows too, where it moves its bypass \
    ratio by -1.1 %, amplified at a bypass ratio of 0.36), so the core takes 1.3 % more air \
    and fuel; off design OPR, N1 and bypass ratio drift from pyCycle's with the distance \
    from the design Mach (OPR -4 %, N1 -2.7 % at Mach 3.35; bypass ratio -10 % at 2.2), \
    a difference on the map side whose cause is not identified; thrust stays within 1.7 % \
    and airflow within 0.8 %";

fn data(name: &str) -> Value {
    let path = format!(
        "{}/tests/data/pycycle_highmach/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn definition() -> EngineDefinition {
    EngineDefinition::from_json_path(resources::repository().join("engines/tbcc_turbofan.json"))
        .unwrap()
}

/// (ours / pyCycle - 1) per quantity of QUANTITIES.
fn deviations(p: &Performance, point: &Value) -> [f64; 7] {
    let field = |key: &str| point[key].as_f64().unwrap();
    let pairs = [
        (p.net_thrust_n, field("Fn_lbf") * LBF),
        (p.fuel_flow_kg_s, field("Wfuel_lbm_s") * LBM),
        (p.airflow_kg_s, field("W_inlet_lbm_s") * LBM),
        (p.overall_pressure_ratio, field("OPR")),
        (p.bypass_ratio, field("BPR")),
        (p.n1_rpm, field("LP_Nmech_rpm")),
        (p.n2_rpm, field("HP_Nmech_rpm")),
    ];
    pairs.map(|(ours, theirs)| ours / theirs - 1.0)
}

fn row(at: &str, deviations: &[f64; 7]) -> String {
    let cells: Vec<String> = deviations
        .iter()
        .map(|d| format!("{:+.2} %", 100.0 * d))
        .collect();
    format!("| {at} | {} |", cells.join(" | "))
}

/// The design point and every converged sweep point, as (label, deviations).
fn compare(engine: &Turbofan) -> Vec<(String, [f64; 7])> {
    let design = data("design");
    assert!(design["point"]["converged"].as_bool().unwrap());
    let mut rows = vec![(
        "design M 2.5".to_string(),
        deviations(engine.design_performance(), &design["point"]),
    )];
    for direction in ["up", "down"] {
        let mut solver = engine.off_design_solver();
        for point in data(&format!("mach_50kPa_{direction}"))["points"]
            .as_array()
            .unwrap()
        {
            let at = format!("M {} / {:.0} ft", point["MN"], point["alt_ft"]);
            if !point["converged"].as_bool().unwrap() {
                println!("  {at}: pyCycle stops here (not converged), left out");
                continue;
            }
            let mut target = engine.design_point();
            target.flight.mach = point["MN"].as_f64().unwrap();
            target.flight.altitude_m = point["alt_ft"].as_f64().unwrap() * FOOT;
            target.flight.altitude_kind = AltitudeKind::Geopotential;
            target.tt4_k = point["T4_R"].as_f64().unwrap() * RANKINE;
            let solution = engine
                .solve_continued(&mut solver, &target)
                .unwrap_or_else(|e| panic!("{at}: {e}"));
            rows.push((at, deviations(&solution.performance, point)));
        }
    }
    rows
}

#[test]
fn high_mach_turbofan_against_pycycle_at_design_and_along_the_50_kpa_path() {
    let mut largest = [0.0_f64; 7];
    for chemistry in [Chemistry::Frozen, Chemistry::Equilibrium] {
        let mut definition = definition();
        definition.fuel.chemistry = chemistry;
        let engine = Turbofan::design(definition).unwrap();
        println!("{chemistry:?}: deviation from pyCycle (ours / pyCycle - 1)");
        println!("| point | {} |", QUANTITIES.join(" | "));
        println!("|---|{}", "---|".repeat(QUANTITIES.len()));
        let (ours, theirs) = (engine.design_performance(), &data("design")["point"]);
        println!(
            "design turbine pressure ratios (ours / pyCycle): HPT {:.4} / {:.4}, LPT {:.4} / {:.4}; bypass ratio {:.4} / {:.4}",
            ours.hpt_pressure_ratio,
            theirs["hpt_PR"].as_f64().unwrap(),
            ours.lpt_pressure_ratio,
            theirs["lpt_PR"].as_f64().unwrap(),
            ours.bypass_ratio,
            theirs["BPR"].as_f64().unwrap()
        );
        let rows = compare(&engine);
        let mut worst: [(f64, String); 7] = Default::default();
        for (at, deviations) in &rows {
            println!("{}", row(at, deviations));
            for (worst, d) in worst.iter_mut().zip(deviations) {
                if d.abs() > worst.0.abs() {
                    *worst = (*d, at.clone());
                }
            }
        }
        for (name, (d, at)) in QUANTITIES.iter().zip(&worst) {
            println!("  worst {name}: {:+.2} % at {at}", 100.0 * d);
        }
        if chemistry == Chemistry::Equilibrium {
            largest = worst.map(|(d, _)| d.abs());
        }
    }
    println!("bounds: {BOUND_REASONS}");
    for ((name, largest), bound) in QUANTITIES.iter().zip(largest).zip(EQUILIBRIUM_BOUNDS) {
        assert!(
            largest <= bound,
            "{name}: |deviation| {largest} above {bound}"
        );
    }
}
