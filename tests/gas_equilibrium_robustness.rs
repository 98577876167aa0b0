//! The equilibrium solver over its whole declared range: 200-6000 K, 10 Pa-100 MPa,
//! fuel-air ratio 0-0.15 (to 2.2 times stoichiometric). Every TP solve converges from
//! the cold start with finite properties and the element balance; HP and SP solves of
//! the same state's enthalpy and entropy return its temperature. Prints the worst case.

use tbcc::gas::equilibrium::data::SPECIES;
use tbcc::gas::equilibrium::{
    equilibrate_hp, equilibrate_sp, equilibrate_tp, EquilibriumFuel, Reactants,
};

#[test]
fn every_state_in_the_declared_range_converges_consistently() {
    let mut worst_balance: f64 = 0.0;
    let mut worst_hp: (f64, String) = (0.0, String::new());
    let mut worst_sp: (f64, String) = (0.0, String::new());
    let mut count = 0;
    for far in [0.0, 0.005, 0.03, 0.0676, 0.08, 0.15] {
        let elements = Reactants::air_and_fuel(300.0, &EquilibriumFuel::JET_A, far)
            .unwrap()
            .elements;
        let b0 = elements.amounts();
        for log10_p in [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0] {
            let p = 10f64.powf(log10_p);
            for t in [
                200.0, 250.0, 400.0, 700.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0, 3500.0, 4000.0,
                5000.0, 6000.0,
            ] {
                let at = format!("T {t} K, p {p:.0e} Pa, f {far}");
                let state =
                    equilibrate_tp(&elements, t, p, None).unwrap_or_else(|e| panic!("{at}: {e}"));
                for value in [
                    state.enthalpy(),
                    state.entropy(),
                    state.cp_frozen(),
                    state.cp_equilibrium(),
                    state.gamma_s(),
                    state.molar_mass(),
                    state.speed_of_sound(),
                ] {
                    assert!(value.is_finite(), "{at}: {value}");
                }
                assert!(
                    state.cp_equilibrium() >= state.cp_frozen() * (1.0 - 1e-9),
                    "{at}"
                );
                assert!(state.gamma_s() > 1.0 && state.gamma_s() < 1.7, "{at}");
                let moles = state.moles();
                for (e, amount) in b0.iter().enumerate() {
                    let sum: f64 = SPECIES.iter().zip(moles).map(|(s, n)| s.atoms[e] * n).sum();
                    worst_balance = worst_balance.max((sum - amount).abs() / amount.max(1e-3));
                }
                // Inverses, from the cold start (the range ends are the records' limits).
                if t > 200.0 && t < 6000.0 {
                    let hp = equilibrate_hp(&elements, state.enthalpy(), p, None)
                        .unwrap_or_else(|e| panic!("HP {at}: {e}"));
                    let sp = equilibrate_sp(&elements, state.entropy(), p, None)
                        .unwrap_or_else(|e| panic!("SP {at}: {e}"));
                    let (dh, ds) = (hp.temperature() - t, sp.temperature() - t);
                    if dh.abs() > worst_hp.0.abs() {
                        worst_hp = (dh, at.clone());
                    }
                    if ds.abs() > worst_sp.0.abs() {
                        worst_sp = (ds, at.clone());
                    }
                }
                count += 1;
            }
        }
    }
    println!("{count} TP states: worst element balance {worst_balance:.1e} (relative)");
    println!(
        "  HP round trip worst {:+.2e} K at {}",
        worst_hp.0, worst_hp.1
    );
    println!(
        "  SP round trip worst {:+.2e} K at {}",
        worst_sp.0, worst_sp.1
    );
    assert!(worst_balance < 1e-9);
    assert!(worst_hp.0.abs() < 1e-5 && worst_sp.0.abs() < 1e-5);
}
