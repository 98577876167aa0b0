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
/// Mach 2.0 / 35 kft (-1.383 % Fn, -1.221 % Wfuel, -1.289 % W). Not chemistry: the
/// nozzle's total pressure at design is 0.69 % above pyCycle's because the mixer sizes
/// its core stream, not its bypass stream, at the design Mach number (the station test
/// below), so the design throat is 0.9 % smaller and the off-design airflow low
/// (docs/gas.md 9.7).
const EQUILIBRIUM_BOUNDS: [f64; 3] = [0.0139, 0.0123, 0.0129];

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

/// Largest |deviation| from pyCycle's design stations upstream of the mixer (free stream
/// to the LPT duct and bypass duct exits), either chemistry: total pressure (HPT exit,
/// -0.146 % frozen), total temperature (LPT exit, -0.593 % frozen: the turbines expand
/// frozen products, pyCycle's CEA gas recombines as it expands) and mass flow (core
/// stream, +0.867 % frozen: the bypass ratio that meets the mixer's extraction ratio 1.05
/// with that turbine is 1.1 % lower).
const UPSTREAM_OF_MIXER_BOUNDS: [f64; 3] = [0.0015, 0.006, 0.009];
/// Largest |total-pressure deviation| from the mixer exit to the nozzle entry (+0.689 %
/// frozen). The mixer sizes the core stream at its design Mach number and matches the
/// bypass area to its static pressure; pyCycle's case (`Mixer(designed_stream=1)`) does
/// the reverse, the bypass at the bypass duct's Mach number and the core area matched
/// (docs/gas.md 9.7).
const MIXER_TO_NOZZLE_PRESSURE_BOUND: f64 = 0.0069;

/// The design point station by station against pyCycle's
/// (tests/data/pycycle_sweeps/design_stations.json, `scripts/pycycle_sweeps.py
/// --design-stations`): total pressure, total temperature and mass flow at every station
/// from the free stream to the afterburner exit (the nozzle's entry), frozen and
/// equilibrium chemistry; tables them and asserts the measured bounds.
#[test]
fn design_point_station_by_station_against_pycycle() {
    let path = format!(
        "{}/tests/data/pycycle_sweeps/design_stations.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let data: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    // The data are the shared reference's design point, solved again.
    let design = &reference()["points"]["DESIGN"];
    for (ours, theirs) in [
        (&data["BPR"], &design["BPR"]),
        (&data["Fn_N"], &design["Fn_N"]),
        (&data["stations"][0]["W_kg_s"], &design["W_inlet_kg_s"]),
    ] {
        let (ours, theirs) = (ours.as_f64().unwrap(), theirs.as_f64().unwrap());
        assert!(
            (ours / theirs - 1.0).abs() < 1e-6,
            "{ours} against {theirs}"
        );
    }
    let mut upstream = [0.0_f64; 3];
    let mut downstream_pressure = 0.0_f64;
    for chemistry in [Chemistry::Frozen, Chemistry::Equilibrium] {
        let mut definition = definition();
        definition.fuel.chemistry = chemistry;
        let engine = Turbofan::design(definition).unwrap();
        let ours = engine.sizing().design_state().stations();
        println!("{chemistry:?}: design stations, ours / pyCycle - 1");
        println!("| station | pyCycle port | Pt | Tt | W |");
        println!("|---|---|---|---|---|");
        for theirs in data["stations"].as_array().unwrap() {
            let name = theirs["station"].as_str().unwrap();
            let station = ours.iter().find(|s| s.station == name).unwrap();
            let d = |ours: f64, key: &str| ours / theirs[key].as_f64().unwrap() - 1.0;
            let deviations = [
                d(station.total_pressure_pa, "Pt_Pa"),
                d(station.total_temperature_k, "Tt_K"),
                d(station.mass_flow_kg_s, "W_kg_s"),
            ];
            println!(
                "| {name} | {} | {:+.3} % | {:+.3} % | {:+.3} % |",
                theirs["port"].as_str().unwrap(),
                100.0 * deviations[0],
                100.0 * deviations[1],
                100.0 * deviations[2],
            );
            if ["6", "61", "7"].contains(&name) {
                downstream_pressure = downstream_pressure.max(deviations[0].abs());
            } else {
                for (worst, d) in upstream.iter_mut().zip(deviations) {
                    *worst = worst.max(d.abs());
                }
            }
        }
    }
    println!(
        "upstream of the mixer: Pt {:.3} %, Tt {:.3} %, W {:.3} %; mixer exit to nozzle entry: Pt {:.3} %",
        100.0 * upstream[0],
        100.0 * upstream[1],
        100.0 * upstream[2],
        100.0 * downstream_pressure
    );
    for (worst, bound) in upstream.into_iter().zip(UPSTREAM_OF_MIXER_BOUNDS) {
        assert!(worst <= bound, "{worst} above {bound}");
    }
    assert!(downstream_pressure <= MIXER_TO_NOZZLE_PRESSURE_BOUND);
}
