//! Flow stations with equilibrium thermodynamics (issue 13 item 3): the equilibrium
//! sensible-enthalpy scale against the frozen one where the two gases are the same, the
//! total-pressure change at constant enthalpy, and a turbine expanding equilibrium
//! products against direct minimum-Gibbs solves (no table). Prints the worst cases.
//! `cargo test --release --test gas_equilibrium_stations -- --nocapture`.

use tbcc::cycle::turbine;
use tbcc::gas::equilibrium::{equilibrate_sp, equilibrate_tp, EquilibriumFuel, Reactants};
use tbcc::gas::{Chemistry, FlowStation, GasModel};

/// Largest |h_s,eq - h_s,frozen| from 300 to 1000 K (no dissociation, no NO), f 0-0.04,
/// 10 kPa-3 MPa, J/kg: the species fits (frozen 7-coefficient, equilibrium 9-coefficient
/// NASA records) and the table's interpolation. Above 1000 K the equilibrium gas forms
/// NO and dissociates: air +0.35 kJ/kg at 1100 K, +5.2 kJ/kg at 1500 K.
const SCALE_BOUND_J_KG: f64 = 115.0;
/// Largest |ideal turbine enthalpy drop, tabulated - direct| relative.
const TURBINE_DROP_BOUND: f64 = 1.5e-3;

fn model() -> GasModel {
    GasModel::thermally_perfect_jet_a().with_chemistry(Chemistry::Equilibrium)
}

fn station(chemistry: Chemistry, tt: f64, pt: f64, f: f64) -> FlowStation {
    let gas = model().gas(f).unwrap();
    FlowStation::from_total_temperature_in(chemistry, gas, 10.0, pt, tt).unwrap()
}

#[test]
fn equilibrium_and_frozen_sensible_enthalpies_share_one_scale() {
    let mut worst = (0.0_f64, String::new());
    for f in [0.0, 0.01, 0.02, 0.04] {
        for pt in [1e4, 1e5, 3e6] {
            for tt in (300..=1000).step_by(25).map(f64::from) {
                let frozen = station(Chemistry::Frozen, tt, pt, f);
                let equilibrium = frozen.in_chemistry(Chemistry::Equilibrium).unwrap();
                let difference = equilibrium.total_enthalpy() - frozen.total_enthalpy();
                if difference.abs() > worst.0.abs() {
                    worst = (difference, format!("{tt} K, {pt} Pa, f {f}"));
                }
                // The round trip h -> Tt on the equilibrium scale.
                let back = FlowStation::from_total_enthalpy_in(
                    Chemistry::Equilibrium,
                    *frozen.gas(),
                    10.0,
                    pt,
                    equilibrium.total_enthalpy(),
                )
                .unwrap();
                assert!((back.total_temperature() - tt).abs() < 1e-5 * tt);
            }
        }
    }
    println!(
        "h_s,eq - h_s,frozen, 300-1000 K: worst {:+.1} J/kg ({})",
        worst.0, worst.1
    );
    assert!(worst.0.abs() <= SCALE_BOUND_J_KG, "{worst:?}");
}

#[test]
fn dissociation_energy_is_in_the_equilibrium_enthalpy_and_pressure_moves_tt() {
    let hot = station(Chemistry::Equilibrium, 2000.0, 1e6, 0.05);
    let frozen = hot.in_chemistry(Chemistry::Frozen).unwrap();
    let dissociation = hot.total_enthalpy() - frozen.total_enthalpy();
    println!("2000 K, 10 bar, f 0.05: dissociation energy {dissociation:.0} J/kg");
    assert!(dissociation > 5e3, "{dissociation}");
    // A pressure loss keeps the enthalpy; more dissociation at the lower pressure
    // takes energy from the sensible part, so Tt falls.
    let after_loss = hot.with_total_pressure(0.5e6).unwrap();
    assert_eq!(after_loss.total_enthalpy(), hot.total_enthalpy());
    let drop = hot.total_temperature() - after_loss.total_temperature();
    println!("10 to 5 bar at constant h: Tt -{drop:.2} K");
    assert!(drop > 0.1 && drop < 20.0, "{drop}");
    // Frozen stations keep Tt.
    let frozen_loss = frozen.with_total_pressure(0.5e6).unwrap();
    assert_eq!(frozen_loss.total_temperature(), frozen.total_temperature());
}

#[test]
fn turbine_expands_equilibrium_products_as_direct_gibbs_solves() {
    let model = model();
    let mut worst = (0.0_f64, String::new());
    let mut largest_recombination = (0.0_f64, String::new());
    for tt in [1300.0, 1700.0, 2000.0] {
        for pt in [3e5, 3e6] {
            for f in [0.02, 0.04] {
                for pressure_ratio in [1.5, 4.0] {
                    let inlet = station(Chemistry::Equilibrium, tt, pt, f);
                    let solution =
                        turbine::design(&model, &inlet, &[], pressure_ratio, 1.0, 0.4).unwrap();
                    let drop = solution.power / inlet.mass_flow();
                    let elements = Reactants::air_and_fuel(300.0, &EquilibriumFuel::JET_A, f)
                        .unwrap()
                        .elements;
                    let start = equilibrate_tp(&elements, tt, pt, None).unwrap();
                    let end = equilibrate_sp(&elements, start.entropy(), pt / pressure_ratio, None)
                        .unwrap();
                    let direct = start.enthalpy() - end.enthalpy();
                    let at = format!("{tt} K, {pt} Pa, f {f}, PR {pressure_ratio}");
                    let deviation = drop / direct - 1.0;
                    if deviation.abs() > worst.0.abs() {
                        worst = (deviation, at.clone());
                    }
                    let frozen = turbine::design(
                        &GasModel::thermally_perfect_jet_a(),
                        &inlet.in_chemistry(Chemistry::Frozen).unwrap(),
                        &[],
                        pressure_ratio,
                        1.0,
                        0.4,
                    )
                    .unwrap();
                    let recombination = solution.power / frozen.power - 1.0;
                    if recombination > largest_recombination.0 {
                        largest_recombination = (recombination, at);
                    }
                    assert!(solution.exit.total.chemistry() == Chemistry::Equilibrium);
                    assert!((solution.polytropic_efficiency - 1.0).abs() < 2e-3);
                }
            }
        }
    }
    println!(
        "ideal turbine drop, tabulated / direct - 1: worst {:+.2e} ({}); equilibrium over \
         frozen work - 1: largest {:+.3} % ({})",
        worst.0,
        worst.1,
        100.0 * largest_recombination.0,
        largest_recombination.1
    );
    assert!(worst.0.abs() <= TURBINE_DROP_BOUND, "{worst:?}");
}
