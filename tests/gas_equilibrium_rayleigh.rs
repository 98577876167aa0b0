//! Rayleigh heat addition of the reacting gas (issue 13 item 2, the ramjet combustor with
//! its thermal-choking limit at equilibrium): mass flux and impulse conserved, the exit
//! state against direct minimum-Gibbs solves (no table), choking at the equilibrium Mach
//! number 1, and the frozen line where the gas does not dissociate. Swept over entry Mach
//! 0.1-0.4, entry pressure 0.3-5 bar, fuel-air ratio 0.02-0.0676 and exit total
//! temperature 1300-2600 K. Prints the worst cases.
//! `cargo test --release --test gas_equilibrium_rayleigh -- --nocapture`.

use tbcc::gas::duct::{rayleigh_choking_heat, rayleigh_heat_addition};
use tbcc::gas::equilibrium::{
    equilibrate_tp, reacting_rayleigh_heat_addition, EquilibriumFuel, Reactants,
};
use tbcc::gas::species::UNIVERSAL_GAS_CONSTANT;
use tbcc::gas::{Chemistry, FlowStation, GasError, GasModel, StaticState};

/// Entry total temperature of the fuel-mixed stream, K (a ramjet at Mach 3-4).
const ENTRY_TOTAL_TEMPERATURE: f64 = 1000.0;
/// Largest exit-temperature error of the tabulated line against direct solves, K (the
/// table's HP bound, docs/gas.md 9.4).
const TEMPERATURE_BOUND_K: f64 = 0.75;
/// Largest relative density error, the table's molar mass (docs/gas.md 9.4: 0.045 %).
const DENSITY_BOUND: f64 = 5e-4;

fn model() -> GasModel {
    GasModel::thermally_perfect_jet_a()
}

/// The fuel-mixed entry (frozen products of f at the entry total state) and its static
/// state at Mach `mach`.
fn entry(f: f64, pt: f64, mach: f64) -> (FlowStation, StaticState) {
    let station = FlowStation::from_total_temperature(
        model().gas(f).unwrap(),
        10.0,
        pt,
        ENTRY_TOTAL_TEMPERATURE,
    )
    .unwrap();
    let state = station.static_from_mach(mach).unwrap();
    (station, state)
}

/// Sensible total enthalpy (equilibrium scale) of products of f at `tt`, `pt`.
fn exit_enthalpy(f: f64, tt: f64, pt: f64) -> f64 {
    FlowStation::from_total_temperature_in(
        Chemistry::Equilibrium,
        model().gas(f).unwrap(),
        10.0,
        pt,
        tt,
    )
    .unwrap()
    .total_enthalpy()
}

#[test]
fn reacting_line_conserves_and_matches_direct_solves() {
    let (mut worst_t, mut worst_rho, mut count, mut choked) =
        ((0.0f64, String::new()), (0.0f64, String::new()), 0, 0);
    for f in [0.02, 0.045, 0.0676] {
        let elements = Reactants::air_and_fuel(300.0, &EquilibriumFuel::JET_A, f)
            .unwrap()
            .elements;
        // The sensible scale's zero from a direct solve.
        let zero = equilibrate_tp(&elements, 298.15, 1e5, None)
            .unwrap()
            .enthalpy();
        for pt in [3e4, 2e5, 5e5] {
            for mach in [0.1, 0.2, 0.3, 0.4] {
                let (station, state) = entry(f, pt, mach);
                let impulse = state.pressure + state.mass_flux * state.velocity;
                for tt4 in [1300.0, 1900.0, 2300.0, 2600.0] {
                    let target = exit_enthalpy(f, tt4, pt);
                    let case = format!("f {f}, pt {pt} Pa, M {mach}, Tt4 {tt4} K");
                    let exit = match reacting_rayleigh_heat_addition(&station, &state, target) {
                        Ok(exit) => exit,
                        Err(GasError::ThermalChoking {
                            heat_added,
                            choking_heat_addition,
                        }) => {
                            assert!(heat_added > choking_heat_addition, "{case}");
                            choked += 1;
                            continue;
                        }
                        Err(other) => panic!("{case}: {other}"),
                    };
                    count += 1;
                    let s = exit.exit_static;
                    // Mass flux, impulse and energy.
                    assert!(
                        (s.mass_flux / state.mass_flux - 1.0).abs() < 1e-12,
                        "{case}"
                    );
                    let exit_impulse = s.pressure + s.mass_flux * s.velocity;
                    assert!((exit_impulse / impulse - 1.0).abs() < 1e-12, "{case}");
                    assert!((exit.exit.total_enthalpy() - target).abs() < 1e-6 * target.abs());
                    assert_eq!(exit.exit.chemistry(), Chemistry::Equilibrium);
                    assert!(s.mach > state.mach && s.mach < 1.0, "{case}: {}", s.mach);
                    assert!(exit.exit.total_pressure() < pt, "{case}: Rayleigh loss");
                    if let Some(choking) = exit.choking_heat_addition {
                        assert!(exit.heat_added <= choking, "{case}");
                    }
                    // Direct minimum-Gibbs state at the exit's (T, p): density and energy.
                    let direct =
                        equilibrate_tp(&elements, s.temperature, s.pressure, None).unwrap();
                    let density = s.pressure * direct.molar_mass() * 1e-3
                        / (UNIVERSAL_GAS_CONSTANT * s.temperature);
                    let d_rho = density / s.density - 1.0;
                    let energy_error =
                        direct.enthalpy() - zero + 0.5 * s.velocity * s.velocity - target;
                    let d_t = -energy_error / direct.cp_equilibrium();
                    if d_t.abs() > worst_t.0.abs() {
                        worst_t = (d_t, case.clone());
                    }
                    if d_rho.abs() > worst_rho.0.abs() {
                        worst_rho = (d_rho, case.clone());
                    }
                }
            }
        }
    }
    println!(
        "{count} exits, {choked} choked; exit temperature against direct solves {:+.3} K ({}), density {:+.4} % ({})",
        worst_t.0,
        worst_t.1,
        100.0 * worst_rho.0,
        worst_rho.1
    );
    assert!(count >= 100 && choked > 0, "{count} {choked}");
    assert!(worst_t.0.abs() < TEMPERATURE_BOUND_K, "{worst_t:?}");
    assert!(worst_rho.0.abs() < DENSITY_BOUND, "{worst_rho:?}");
}

#[test]
fn reacting_line_chokes_at_equilibrium_mach_one() {
    let mut largest_gap = 0.0f64;
    for f in [0.03, 0.0676] {
        for mach in [0.3, 0.4, 0.5] {
            let (station, state) = entry(f, 2e5, mach);
            let frozen = rayleigh_choking_heat(&station, mach).unwrap();
            // Heat in plenty (twice the frozen line's choking heat): the error reports
            // the limit.
            let hot = station.total_enthalpy() + 2.0 * frozen;
            let Err(GasError::ThermalChoking {
                heat_added,
                choking_heat_addition,
            }) = reacting_rayleigh_heat_addition(&station, &state, hot)
            else {
                panic!("f {f}, M {mach}: not choked");
            };
            assert!(heat_added > choking_heat_addition);
            // Just below the limit the exit is nearly sonic; just above, choked.
            let start = hot - heat_added;
            let below = reacting_rayleigh_heat_addition(
                &station,
                &state,
                start + (1.0 - 1e-6) * choking_heat_addition,
            )
            .unwrap();
            assert!(below.exit_static.mach > 0.99, "{}", below.exit_static.mach);
            assert!(matches!(
                reacting_rayleigh_heat_addition(
                    &station,
                    &state,
                    start + (1.0 + 1e-6) * choking_heat_addition
                ),
                Err(GasError::ThermalChoking { .. })
            ));
            // Equilibrium against frozen choking heat: dissociation takes heat at the
            // same Mach number, so the reacting line chokes with more heat added.
            largest_gap = largest_gap.max(choking_heat_addition / frozen - 1.0);
            println!(
                "f {f}, entry M {mach}: choking heat equilibrium {:.1} kJ/kg, frozen {:.1} kJ/kg ({:+.2} %)",
                choking_heat_addition / 1e3,
                frozen / 1e3,
                100.0 * (choking_heat_addition / frozen - 1.0)
            );
        }
    }
    assert!(largest_gap > 0.0);
}

#[test]
fn reacting_line_is_the_frozen_line_without_dissociation() {
    // Lean, cool exit (1300 K): no measurable dissociation; the two lines agree to the
    // species fits (the sensible scales within 115 J/kg).
    let mut worst = 0.0f64;
    for mach in [0.1, 0.2, 0.3, 0.4] {
        let (station, state) = entry(0.02, 2e5, mach);
        let target = exit_enthalpy(0.02, 1300.0, 2e5);
        let equilibrium = reacting_rayleigh_heat_addition(&station, &state, target).unwrap();
        let frozen = rayleigh_heat_addition(&station, mach, equilibrium.heat_added).unwrap();
        for (a, b) in [
            (
                equilibrium.exit_static.pressure,
                frozen.exit_static.pressure,
            ),
            (
                equilibrium.exit_static.velocity,
                frozen.exit_static.velocity,
            ),
            (
                equilibrium.exit_static.temperature,
                frozen.exit_static.temperature,
            ),
        ] {
            worst = worst.max((a / b - 1.0).abs());
        }
    }
    println!(
        "equilibrium against frozen line at 1300 K: {:.2e} relative",
        worst
    );
    assert!(worst < 2e-3, "{worst}");
}
