//! Chemical-equilibrium timings: TP, HP and SP solves (cold start, and warm from a
//! neighbouring state as a marching cycle or a nozzle expansion would use), and the
//! tabulated properties; median ns per call over repeated batches, printed.
//! Run with `cargo bench --bench equilibrium`.

use std::hint::black_box;
use std::time::Instant;

use tbcc::gas::equilibrium::{
    equilibrate_hp, equilibrate_sp, equilibrate_tp, EquilibriumFuel, EquilibriumTable, Reactants,
    TableGrid,
};

const CASES: usize = 200;
const REPEATS: usize = 15;

/// Median over `REPEATS` passes of the time per case of `solve`, ns.
fn median_per_case(mut solve: impl FnMut(usize) -> f64) -> f64 {
    let mut passes: Vec<f64> = (0..REPEATS)
        .map(|_| {
            let start = Instant::now();
            let sink: f64 = (0..CASES).map(&mut solve).sum();
            black_box(sink);
            start.elapsed().as_nanos() as f64 / CASES as f64
        })
        .collect();
    passes.sort_by(f64::total_cmp);
    passes[REPEATS / 2]
}

fn main() {
    let fuel = EquilibriumFuel::JET_A;
    // Flames over the validated range: inlet 300-1200 K, f 0.01-0.067, 1-10 atm.
    let cases: Vec<(Reactants, f64)> = (0..CASES)
        .map(|i| {
            let u = i as f64 / CASES as f64;
            let t_in = 300.0 + 900.0 * u;
            let far = 0.01 + 0.057 * ((7 * i) % CASES) as f64 / CASES as f64;
            let p = 101_325.0 * 10f64.powf(((13 * i) % CASES) as f64 / CASES as f64);
            (Reactants::air_and_fuel(t_in, &fuel, far).unwrap(), p)
        })
        .collect();
    let flames: Vec<_> = cases
        .iter()
        .map(|(r, p)| equilibrate_hp(&r.elements, r.enthalpy, *p, None).unwrap())
        .collect();
    let report = |name: &str, ns: f64| println!("{name:<58} {:>9.2} us/call", ns / 1e3);

    report(
        "TP, cold start (complete-combustion estimate)",
        median_per_case(|i| {
            let (r, p) = &cases[i];
            let t = flames[i].temperature();
            equilibrate_tp(&r.elements, t, *p, None)
                .unwrap()
                .cp_equilibrium()
        }),
    );
    report(
        "TP, warm start from a state 20 K away",
        median_per_case(|i| {
            let (r, p) = &cases[i];
            let t = flames[i].temperature() + 20.0;
            equilibrate_tp(&r.elements, t, *p, Some(&flames[i]))
                .unwrap()
                .cp_equilibrium()
        }),
    );
    report(
        "HP (adiabatic flame), cold start",
        median_per_case(|i| {
            let (r, p) = &cases[i];
            equilibrate_hp(&r.elements, r.enthalpy, *p, None)
                .unwrap()
                .temperature()
        }),
    );
    report(
        "HP, warm start from the flame at 1 % lower pressure",
        median_per_case(|i| {
            let (r, p) = &cases[i];
            equilibrate_hp(&r.elements, r.enthalpy, 1.01 * p, Some(&flames[i]))
                .unwrap()
                .temperature()
        }),
    );
    report(
        "SP (nozzle expansion to p/10), cold start",
        median_per_case(|i| {
            let (r, p) = &cases[i];
            equilibrate_sp(&r.elements, flames[i].entropy(), 0.1 * p, None)
                .unwrap()
                .temperature()
        }),
    );
    report(
        "SP, warm start from the flame (expansion to p/2)",
        median_per_case(|i| {
            let (r, p) = &cases[i];
            equilibrate_sp(&r.elements, flames[i].entropy(), 0.5 * p, Some(&flames[i]))
                .unwrap()
                .temperature()
        }),
    );

    let start = Instant::now();
    let table = EquilibriumTable::new(&fuel, TableGrid::default_for(&fuel)).unwrap();
    println!(
        "{:<58} {:>9.2} s ({:.1} MB)",
        "table build (default grid)",
        start.elapsed().as_secs_f64(),
        table.size_bytes() as f64 / 1e6
    );
    let far = |i: usize| 0.01 + 0.057 * ((7 * i) % CASES) as f64 / CASES as f64;
    report(
        "table TP",
        median_per_case(|i| {
            let t = flames[i].temperature();
            table
                .state_tp(t, cases[i].1, far(i))
                .unwrap()
                .cp_equilibrium
        }),
    );
    report(
        "table HP",
        median_per_case(|i| {
            let (r, p) = &cases[i];
            table.state_hp(r.enthalpy, *p, far(i)).unwrap().temperature
        }),
    );
    report(
        "table SP",
        median_per_case(|i| {
            table
                .state_sp(flames[i].entropy(), 0.1 * cases[i].1, far(i))
                .unwrap()
                .temperature
        }),
    );
}
