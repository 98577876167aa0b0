//! The equilibrium table against direct equilibrium solves at the centres of its cells
//! (the points farthest from the nodes) over the whole default grid: temperature of HP
//! and SP states, cp_eq and gamma_s. Prints the worst case of each.

use std::time::Instant;

use tbcc::gas::equilibrium::{
    equilibrate_tp, EquilibriumFuel, EquilibriumTable, Reactants, TableGrid,
};

/// The stated error bounds of the default table (docs/gas.md).
/// Temperature of HP and SP states, K: up to 3000 K and from 3000 K to 4000 K.
const TEMPERATURE_BOUND_K: [f64; 2] = [0.75, 1.0];
const CP_BOUND: f64 = 3e-3;
const GAMMA_BOUND: f64 = 1e-3;

#[derive(Default)]
struct Worst {
    value: f64,
    at: String,
}

impl Worst {
    fn update(&mut self, deviation: f64, at: impl FnOnce() -> String) {
        if deviation.abs() > self.value.abs() {
            self.value = deviation;
            self.at = at();
        }
    }
}

#[test]
fn default_table_meets_its_error_bound_at_every_cell_centre() {
    let grid = TableGrid::default_for(&EquilibriumFuel::JET_A);
    let start = Instant::now();
    let table = EquilibriumTable::new(&EquilibriumFuel::JET_A, grid.clone()).unwrap();
    println!(
        "built the default table in {:.2} s ({:.1} MB)",
        start.elapsed().as_secs_f64(),
        table.size_bytes() as f64 / 1e6
    );
    // Worst deviations up to 3000 K (the flame range) and from 3000 K to 4000 K.
    let mut bands = [(); 2].map(|_| [(); 5].map(|_| Worst::default()));
    let mut checked = 0;
    let centres =
        |nodes: &[f64]| -> Vec<f64> { nodes.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect() };
    for f in centres(&grid.fuel_air_ratio) {
        let elements = Reactants::air_and_fuel(300.0, &EquilibriumFuel::JET_A, f)
            .unwrap()
            .elements;
        for log10_p in centres(&grid.log10_pressure) {
            let p = 10f64.powf(log10_p);
            let mut previous = None;
            for t in centres(&grid.temperature) {
                let direct = equilibrate_tp(&elements, t, p, previous.as_ref()).unwrap();
                let at = || format!("T {t} K, p {:.3e} Pa, f {f:.4}", p);
                let worst = &mut bands[usize::from(t > 3000.0)];
                let tp = table.state_tp(t, p, f).unwrap();
                worst[0].update(tp.cp_equilibrium / direct.cp_equilibrium() - 1.0, at);
                worst[1].update(tp.gamma_s / direct.gamma_s() - 1.0, at);
                worst[2].update(tp.molar_mass / direct.molar_mass() - 1.0, at);
                let hp = table.state_hp(direct.enthalpy(), p, f).unwrap();
                worst[3].update(hp.temperature - t, at);
                let sp = table.state_sp(direct.entropy(), p, f).unwrap();
                worst[4].update(sp.temperature - t, at);
                previous = Some(direct);
                checked += 1;
            }
        }
    }
    println!("{checked} cell centres against direct solves; worst deviations:");
    for (band, worst) in ["200-3000 K", "3000-4000 K"].iter().zip(&bands) {
        println!(" {band}:");
        for (name, w, scale, unit) in [
            ("cp_eq", &worst[0], 100.0, "%"),
            ("gamma_s", &worst[1], 100.0, "%"),
            ("molar mass", &worst[2], 100.0, "%"),
            ("T of HP", &worst[3], 1.0, "K"),
            ("T of SP", &worst[4], 1.0, "K"),
        ] {
            println!("  {name:10} {:+.4} {unit} at {}", w.value * scale, w.at);
        }
    }
    for (worst, temperature_bound) in bands.iter().zip(TEMPERATURE_BOUND_K) {
        assert!(worst[0].value.abs() <= CP_BOUND, "cp");
        assert!(worst[1].value.abs() <= GAMMA_BOUND, "gamma_s");
        assert!(worst[3].value.abs() <= temperature_bound, "HP temperature");
        assert!(worst[4].value.abs() <= temperature_bound, "SP temperature");
    }
}

#[test]
fn table_rejects_states_outside_its_grid() {
    let grid = TableGrid {
        temperature: vec![200.0, 600.0, 1000.0, 1400.0, 1800.0],
        log10_pressure: vec![4.0, 5.0],
        fuel_air_ratio: vec![0.0, 0.03],
    };
    let table = EquilibriumTable::new(&EquilibriumFuel::JET_A, grid.clone()).unwrap();
    assert_eq!(
        table.state_tp(2000.0, 1e5, 0.01).unwrap_err().quantity,
        "temperature, K"
    );
    assert_eq!(
        table.state_tp(1000.0, 1e3, 0.01).unwrap_err().quantity,
        "pressure, Pa"
    );
    assert_eq!(
        table.state_tp(1000.0, 1e5, 0.05).unwrap_err().quantity,
        "fuel-air ratio"
    );
    assert_eq!(
        table.state_hp(f64::NAN, 1e5, 0.01).unwrap_err().quantity,
        "enthalpy, J/kg"
    );
    assert_eq!(
        table.state_sp(1e9, 1e5, 0.01).unwrap_err().quantity,
        "entropy, J/(kg K)"
    );
    let single = TableGrid {
        temperature: vec![200.0],
        ..grid.clone()
    };
    assert!(EquilibriumTable::new(&EquilibriumFuel::JET_A, single).is_err());
    let descending = TableGrid {
        temperature: vec![600.0, 200.0],
        ..grid
    };
    assert!(EquilibriumTable::new(&EquilibriumFuel::JET_A, descending).is_err());
}

/// The rich limit phi = 1 computed as phi f_st by the frozen gas model lands on the
/// table's last node up to round-off and is accepted (it was refused one ulp above it).
#[test]
fn stoichiometric_fuel_air_ratio_from_the_frozen_model_is_inside_the_table() {
    let table = EquilibriumTable::jet_a().unwrap();
    let f = tbcc::gas::GasModel::thermally_perfect_jet_a().stoichiometric_fuel_air_ratio();
    for phi in [1.0, 1.0 - 1e-15, 1.0 + 1e-14] {
        let state = table.state_tp(2500.0, 3e5, phi * f).unwrap();
        assert!(state.enthalpy.is_finite());
    }
    assert!(table.state_tp(2500.0, 3e5, 1.001 * f).is_err());
}
