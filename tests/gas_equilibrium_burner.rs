//! The burner with equilibrium chemistry (`Chemistry::Equilibrium`) against direct NASA
//! CEA-method HP solves of the same reactants, over inlet 250-1200 K, 0.2-40 atm and exit
//! 1100-2200 K; the frozen burner's fuel flow at the same exit temperature for
//! comparison; and the combined engine's fixed climb with equilibrium on against the
//! frozen default. Prints the worst cases.

use tbcc::gas::equilibrium::{equilibrate_hp, EquilibriumFuel, Reactants};
use tbcc::gas::{Burner, Chemistry, FlowStation, GasModel};
mod support;

use support::climb::{self, inputs, DT};
use tbcc::tbcc::{Plant, PlantParameters};

const ATM: f64 = 101_325.0;
/// The table's stated bound on the temperature of an HP state up to 3000 K (docs/gas.md 9.4).
const TABLE_TEMPERATURE_BOUND_K: f64 = 0.75;

#[test]
fn equilibrium_burner_matches_direct_hp_solves_of_its_reactants() {
    let frozen =
        GasModel::thermally_perfect(tbcc::gas::Fuel::new(23.0 / 12.0, 43.2e6).expect("fuel"));
    let equilibrium = frozen.with_chemistry(Chemistry::Equilibrium);
    let burner = Burner::new(1.0).expect("burner");
    let (mut worst_t, mut worst_t_at) = (0.0_f64, String::new());
    let (mut worst_round_trip, mut largest_extra_fuel) = (0.0_f64, (0.0_f64, String::new()));
    let mut points = 0;
    for t_in in [250.0, 400.0, 600.0, 800.0, 1000.0, 1200.0] {
        for p_atm in [0.2, 1.0, 5.0, 15.0, 40.0] {
            for t_exit in [1100.0, 1400.0, 1700.0, 2000.0, 2200.0] {
                if t_exit < t_in + 200.0 {
                    continue;
                }
                let inlet =
                    FlowStation::from_total_temperature(equilibrium.air(), 10.0, p_atm * ATM, t_in)
                        .expect("inlet");
                let hot = burner
                    .fuel_for_exit_temperature(&equilibrium, &inlet, t_exit)
                    .expect("equilibrium burner");
                let f = hot.fuel_flow / inlet.mass_flow();
                let reactants =
                    Reactants::air_and_fuel(t_in, &EquilibriumFuel::JET_A, f).expect("reactants");
                let direct =
                    equilibrate_hp(&reactants.elements, reactants.enthalpy, p_atm * ATM, None)
                        .expect("direct HP solve");
                let deviation = direct.temperature() - t_exit;
                if deviation.abs() > worst_t.abs() {
                    worst_t = deviation;
                    worst_t_at = format!("inlet {t_in} K, {p_atm} atm, exit {t_exit} K, f {f:.5}");
                }
                // The same fuel flow back to the exit temperature.
                let back = burner
                    .exit_for_fuel_flow(&equilibrium, &inlet, hot.fuel_flow)
                    .expect("exit for fuel flow");
                worst_round_trip = worst_round_trip.max((back.total_temperature() - t_exit).abs());
                assert!((back.mass_flow() - hot.exit.mass_flow()).abs() < 1e-12);
                let cold = burner
                    .fuel_for_exit_temperature(&frozen, &inlet, t_exit)
                    .expect("frozen burner");
                let extra = hot.fuel_flow / cold.fuel_flow - 1.0;
                if extra > largest_extra_fuel.0 {
                    largest_extra_fuel = (
                        extra,
                        format!("inlet {t_in} K, {p_atm} atm, exit {t_exit} K"),
                    );
                }
                points += 1;
            }
        }
    }
    println!(
        "{points} burners: exit T of a direct HP solve of the burner's reactants minus the \
         target: worst {worst_t:+.3} K ({worst_t_at}); fuel flow -> exit T round trip within \
         {worst_round_trip:.1e} K; equilibrium fuel flow over frozen (LHV 43.2 MJ/kg) - 1: \
         largest {:+.2} % ({})",
        100.0 * largest_extra_fuel.0,
        largest_extra_fuel.1
    );
    assert!(
        worst_t.abs() <= TABLE_TEMPERATURE_BOUND_K,
        "worst {worst_t} K at {worst_t_at}"
    );
    // The table's HP inverse stops at a step of 1e-9 T (2e-6 K at 2200 K).
    assert!(worst_round_trip < 1e-5);
}

#[test]
fn equilibrium_burner_reports_a_target_beyond_stoichiometric() {
    let model = GasModel::thermally_perfect_jet_a().with_chemistry(Chemistry::Equilibrium);
    let inlet =
        FlowStation::from_total_temperature(model.air(), 10.0, 10.0 * ATM, 800.0).expect("inlet");
    let burner = Burner::new(1.0).expect("burner");
    let message = burner
        .fuel_for_exit_temperature(&model, &inlet, 3000.0)
        .expect_err("no lean mixture reaches 3000 K from 800 K")
        .to_string();
    assert!(message.contains("3000"), "{message}");
    let cooler = burner.fuel_for_exit_temperature(&model, &inlet, 700.0);
    assert!(cooler.is_err(), "a target below the inlet is refused");
}

fn climb(chemistry: Chemistry) -> Vec<[f64; 4]> {
    let plant = Plant::build(&PlantParameters {
        chemistry,
        ..PlantParameters::repository_default()
    })
    .expect("plant");
    let schedule = climb::schedule();
    let mut engine = climb::trimmed(&plant);
    let mut rows = Vec::new();
    for k in 0..=climb::STEPS {
        let mach = climb::mach(k);
        engine
            .advance(&plant, &inputs(mach), &schedule, DT)
            .expect("step");
        if k % 300 == 0 {
            let o = engine.outputs();
            rows.push([mach, o.installed_thrust, o.fuel_flow, f64::from(o.mode)]);
        }
    }
    rows
}

#[test]
fn fixed_climb_with_equilibrium_chemistry_runs_and_differs_from_frozen() {
    let frozen = climb(Chemistry::Frozen);
    let equilibrium = climb(Chemistry::Equilibrium);
    println!("Mach   mode  thrust eq/frozen - 1   fuel eq/frozen - 1");
    let mut largest_fuel_change = 0.0_f64;
    for (a, b) in frozen.iter().zip(&equilibrium) {
        assert!(b.iter().all(|v| v.is_finite()));
        assert_eq!(a[3], b[3], "same mode at Mach {}", a[0]);
        let thrust = b[1] / a[1] - 1.0;
        let fuel = if a[2] > 0.0 { b[2] / a[2] - 1.0 } else { 0.0 };
        largest_fuel_change = largest_fuel_change.max(fuel.abs());
        println!(
            "{:.1}    {}     {:+.3} %              {:+.3} %",
            a[0],
            a[3],
            100.0 * thrust,
            100.0 * fuel
        );
    }
    // Dissociation absorbs heat, so the equilibrium burners need more fuel somewhere.
    assert!(largest_fuel_change > 1e-4, "{largest_fuel_change}");
    // Ramjet mode at the rich limit: the same fuel to 0.5 % (phi 1 is inside the table),
    // and the shifting-equilibrium nozzle returns most of the dissociation energy.
    for (a, b) in frozen.iter().zip(&equilibrium).filter(|(a, _)| a[3] == 2.0) {
        let (thrust, fuel) = (b[1] / a[1] - 1.0, b[2] / a[2] - 1.0);
        assert!(fuel.abs() < 5e-3, "Mach {}: fuel {fuel}", a[0]);
        assert!(thrust.abs() < 0.02, "Mach {}: thrust {thrust}", a[0]);
    }
}
