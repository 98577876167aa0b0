//! The mixed-flow turbofan against pyCycle's off-design sweeps (tests/data/pycycle_sweeps/,
//! CEA equilibrium thermodynamics; issue 13, item 3) with frozen and with equilibrium
//! chemistry (every station downstream of the burner at equilibrium): the definition
//! `pycycle_mixedflow.json` as it is (pyCycle's cycle: the bypass-sized mixer and slinear
//! maps), and, to show what each of those choices is worth, with the mixer sized on its
//! core stream or with monotone cubic maps instead. Tables the largest deviation per
//! sweep and quantity (net thrust, fuel flow, airflow) and the design point station by
//! station, and asserts the measured bounds. pyCycle's fuel enters at zero JANAF
//! enthalpy; the definition reproduces that (sensible enthalpy +1.492 MJ/kg on the
//! formation enthalpy of Jet-A(g)). Points pyCycle flags as not converged are left out
//! and named. `cargo test --release --test turbofan_pycycle_sweeps -- --nocapture`.

mod support;

use serde_json::Value;
use support::turbofan::*;
use tbcc::gas::Chemistry;
use tbcc::turbofan::definition::MapInterpolation;
use tbcc::turbofan::Turbofan;

const LBF: f64 = 4.448_221_615_260_5;
const LBM: f64 = 0.453_592_37;
const FOOT: f64 = 0.3048;

/// How the model is set up for the comparison.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Setup {
    /// `pycycle_mixedflow.json` as it is: pyCycle's `Mixer(designed_stream=1)` (the
    /// bypass stream at its design Mach number, the core area matched) and its `slinear`
    /// map interpolant.
    Definition,
    /// The mixer sized on its core stream instead (`designed_stream=2`; the definition
    /// before this comparison was closed).
    CoreSizedMixer,
    /// The monotone cubic map interpolant instead of `slinear`.
    MonotoneCubicMaps,
}

const SETUPS: [(Setup, Chemistry); 4] = [
    (Setup::Definition, Chemistry::Frozen),
    (Setup::Definition, Chemistry::Equilibrium),
    (Setup::CoreSizedMixer, Chemistry::Equilibrium),
    (Setup::MonotoneCubicMaps, Chemistry::Equilibrium),
];

/// Largest |deviation| from the sweeps, net thrust, fuel flow, airflow, per entry of
/// [`SETUPS`] (measured: docs/gas.md 9.7). The definition with equilibrium
/// thermodynamics at every station meets pyCycle within 0.05 % everywhere (issue 13's
/// 1 %). Each of its choices is needed: the core-sized mixer misses the 1 % at Mach 2.0
/// / 35 kft (design nozzle entry total pressure +0.69 %, throat 0.9 % small), the cubic
/// maps at altitude 10 kft (+1.9 % Fn), where the operating point lies between map nodes
/// and the two interpolants part.
const SWEEP_BOUNDS: [[f64; 3]; 4] = [
    [0.00384, 0.00767, 0.00593],
    [0.00018, 0.00041, 0.00013],
    [0.02110, 0.01882, 0.01843],
    [0.01869, 0.01185, 0.01223],
];

fn engine(setup: Setup, chemistry: Chemistry) -> Turbofan {
    let mut definition = definition();
    definition.fuel.chemistry = chemistry;
    match setup {
        Setup::Definition => {}
        Setup::CoreSizedMixer => definition.mixer_core_mach = definition.mixer_bypass_mach.take(),
        Setup::MonotoneCubicMaps => definition.map_interpolation = MapInterpolation::MonotoneCubic,
    }
    Turbofan::design(definition).unwrap()
}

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
    for ((setup, chemistry), bounds) in SETUPS.into_iter().zip(SWEEP_BOUNDS) {
        let engine = engine(setup, chemistry);
        println!("{setup:?}, {chemistry:?}: largest deviation from pyCycle per sweep");
        println!("| sweep | Fn | Wfuel | W |");
        println!("|---|---|---|---|");
        let mut largest = [0.0_f64; 3];
        for name in SWEEPS {
            let worst = worst_deviations(&engine, name);
            let cell = |(d, at): &(f64, String)| format!("{:+.2} % ({at})", 100.0 * d);
            println!(
                "| {name} | {} | {} | {} |",
                cell(&worst[0]),
                cell(&worst[1]),
                cell(&worst[2])
            );
            for (largest, (d, _)) in largest.iter_mut().zip(&worst) {
                *largest = largest.max(d.abs());
            }
        }
        println!(
            "{setup:?}, {chemistry:?}: largest |deviation| Fn {:.4} %, Wfuel {:.4} %, W {:.4} %",
            100.0 * largest[0],
            100.0 * largest[1],
            100.0 * largest[2]
        );
        for (largest, bound) in largest.into_iter().zip(bounds) {
            assert!(
                largest <= bound,
                "{setup:?} {chemistry:?}: {largest} above {bound}"
            );
        }
    }
}

/// Largest |deviation| from pyCycle's design stations per entry of [`SETUPS`]: upstream
/// of the mixer (free stream to the LPT duct and bypass duct exits) total pressure,
/// total temperature and mass flow; and the total pressure from the mixer exit to the
/// nozzle entry. Frozen, the turbines expand without recombination (LPT exit Tt -0.59 %)
/// and the bypass ratio that meets the mixer's extraction ratio is 1 % lower (core flow
/// +1.1 %); with equilibrium at every station the definition is within 0.02 %. The
/// core-sized mixer gives the nozzle entry +0.69 % total pressure; the map interpolant
/// does not act at design (every map at its design node).
const STATION_BOUNDS: [[f64; 4]; 4] = [
    [0.00147, 0.00594, 0.01092, 0.00033],
    [0.00015, 0.00017, 0.00018, 0.00003],
    [0.00015, 0.00017, 0.00244, 0.00666],
    [0.00015, 0.00017, 0.00018, 0.00003],
];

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
    for ((setup, chemistry), bounds) in SETUPS.into_iter().zip(STATION_BOUNDS) {
        let engine = engine(setup, chemistry);
        let ours = engine.sizing().design_state().stations();
        println!("{setup:?}, {chemistry:?}: design stations, ours / pyCycle - 1");
        println!("| station | pyCycle port | Pt | Tt | W |");
        println!("|---|---|---|---|---|");
        // Upstream of the mixer Pt, Tt, W; mixer exit to nozzle entry Pt.
        let mut worst = [0.0_f64; 4];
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
                worst[3] = worst[3].max(deviations[0].abs());
            } else {
                for (worst, d) in worst.iter_mut().zip(deviations) {
                    *worst = worst.max(d.abs());
                }
            }
        }
        println!(
            "{setup:?}, {chemistry:?}: upstream of the mixer Pt {:.4} %, Tt {:.4} %, W {:.4} %; \
             mixer exit to nozzle entry Pt {:.4} %",
            100.0 * worst[0],
            100.0 * worst[1],
            100.0 * worst[2],
            100.0 * worst[3]
        );
        for (worst, bound) in worst.into_iter().zip(bounds) {
            assert!(
                worst <= bound,
                "{setup:?} {chemistry:?}: {worst} above {bound}"
            );
        }
    }
}
