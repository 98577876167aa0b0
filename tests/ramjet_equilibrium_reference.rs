//! The ramjet with equilibrium chemistry (burner, Rayleigh heat addition of the reacting
//! gas and shifting-equilibrium nozzle) against an
//! independent chemical-equilibrium ramjet cycle (Cantera's solver on the NASA Glenn data,
//! scripts/equilibrium_ramjet_reference.py -> tests/data/equilibrium_ramjet.json) with the
//! same losses, Mach 2-5 at a combustor exit total temperature of 1900 K: fuel-air ratio
//! and specific thrust. Prints the worst deviation of each (issue 13 item 3).

use serde_json::Value;
use tbcc::gas::{Chemistry, FlowStation, GasModel};
use tbcc::ramjet::{Ramjet, RamjetParameters, RamjetSolution};

fn reference() -> Value {
    let path = format!(
        "{}/tests/data/equilibrium_ramjet.json",
        env!("CARGO_MANIFEST_DIR")
    );
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The ramjet at the equivalence ratio whose combustor exit enthalpy is at `target` K at
/// the flame holders' total pressure, as the reference defines Tt4 (bisection; the
/// reacting exit itself sits at the lower pt4, a fraction of a kelvin cooler).
fn at_exit_temperature(
    ramjet: &Ramjet,
    entry: &FlowStation,
    velocity: f64,
    ambient: f64,
    target: f64,
) -> RamjetSolution {
    let run = |phi: f64| ramjet.solve(entry, velocity, ambient, phi).unwrap();
    let (mut low, mut high) = (ramjet.parameters().lean_limit, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (low + high);
        let s = run(mid);
        let burner_exit = s
            .combustor_exit
            .with_total_pressure(s.flame_holder_exit.total_pressure())
            .unwrap();
        if burner_exit.total_temperature() < target {
            low = mid;
        } else {
            high = mid;
        }
    }
    run(0.5 * (low + high))
}

#[test]
fn equilibrium_ramjet_against_an_independent_equilibrium_cycle() {
    let data = reference();
    let model = GasModel::thermally_perfect_jet_a().with_chemistry(Chemistry::Equilibrium);
    let area = data["combustor_area_per_kg_s"].as_f64().unwrap();
    let target = data["total_temperature_4"].as_f64().unwrap();
    let ramjet = Ramjet::new(model, RamjetParameters::with_combustor_area(area)).unwrap();
    let (mut worst_f, mut worst_thrust) = ((0.0f64, 0.0), (0.0f64, 0.0));
    println!("Mach  f ours / ref (dev)            F/W0 ours / ref N s/kg (dev)");
    for point in data["points"].as_array().unwrap() {
        let get = |key: &str| point[key].as_f64().unwrap();
        let entry = FlowStation::from_total_temperature(
            model.air(),
            1.0,
            get("entry_total_pressure"),
            get("entry_total_temperature"),
        )
        .unwrap();
        let s = at_exit_temperature(
            &ramjet,
            &entry,
            get("flight_velocity"),
            get("ambient_pressure"),
            target,
        );
        let mach = get("mach");
        let df = s.fuel_air_ratio / get("fuel_air_ratio") - 1.0;
        let dt = s.net_thrust / get("specific_thrust") - 1.0;
        println!(
            "{mach:.1}   {:.5} / {:.5} ({:+.2} %)   {:.2} / {:.2} ({:+.2} %)",
            s.fuel_air_ratio,
            get("fuel_air_ratio"),
            100.0 * df,
            s.net_thrust,
            get("specific_thrust"),
            100.0 * dt
        );
        if df.abs() > worst_f.0.abs() {
            worst_f = (df, mach);
        }
        if dt.abs() > worst_thrust.0.abs() {
            worst_thrust = (dt, mach);
        }
    }
    println!(
        "largest deviation: fuel-air ratio {:+.2} % (Mach {}), specific thrust {:+.2} % (Mach {})",
        100.0 * worst_f.0,
        worst_f.1,
        100.0 * worst_thrust.0,
        worst_thrust.1
    );
    assert!(worst_f.0.abs() < BOUNDS[0], "{worst_f:?}");
    assert!(worst_thrust.0.abs() < BOUNDS[1], "{worst_thrust:?}");
}

/// Largest |deviation| met: fuel-air ratio, specific thrust (docs/gas.md 9.7).
const BOUNDS: [f64; 2] = [0.005, 0.005];
