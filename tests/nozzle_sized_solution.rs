//! The nozzle sized for full expansion (`Nozzle::fully_expanded`, what the turbofan's chain
//! runs at every point) returns its sizing's throat and exit states as its solution; solving
//! the nozzle so sized again (`Nozzle::solve`, which the chain did before) must give the same
//! point. Swept over total temperature, fuel-air ratio, nozzle pressure ratio (below and
//! above critical) and both chemistries; prints the worst relative difference.

use tbcc::gas::{Chemistry, FlowStation, GasModel, Nozzle, NozzleRegime};

/// Largest relative difference of the quantities of the two solutions.
fn difference(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

#[test]
fn the_sized_nozzle_solved_again_gives_the_sizing_states() {
    let mut worst: (f64, String) = (0.0, String::new());
    let mut points = 0;
    let mut refused = 0;
    for chemistry in [Chemistry::Frozen, Chemistry::Equilibrium] {
        for (total_temperature, fuel_air_ratio) in [
            (400.0, 0.0),
            (900.0, 0.012),
            (1500.0, 0.03),
            (2000.0, 0.045),
            (2300.0, 0.06),
        ] {
            let gas = GasModel::thermally_perfect_jet_a()
                .gas(fuel_air_ratio)
                .unwrap();
            let total_pressure = 3e5;
            let inlet =
                FlowStation::from_total_temperature(gas, 25.0, total_pressure, total_temperature)
                    .unwrap();
            for pressure_ratio in [1.05, 1.3, 1.6, 1.8, 1.95, 2.5, 5.0, 15.0, 40.0] {
                let back_pressure = total_pressure / pressure_ratio;
                // The equilibrium tables end above the coldest exits: such points are
                // refused by the sizing itself (its error names the range), and skipped.
                let Ok((nozzle, sized)) =
                    Nozzle::fully_expanded(&inlet, back_pressure, 0.98, chemistry)
                else {
                    refused += 1;
                    continue;
                };
                let solved = nozzle.solve(&inlet, back_pressure).unwrap();
                let label = format!(
                    "{chemistry:?}, Tt {total_temperature} K, f {fuel_air_ratio}, NPR \
                     {pressure_ratio}"
                );
                assert_eq!(solved.choked, sized.choked, "{label}");
                if sized.choked {
                    assert_eq!(sized.regime, NozzleRegime::Design, "{label}");
                    assert_eq!(solved.regime, NozzleRegime::Design, "{label}");
                } else {
                    assert_eq!(solved.regime, NozzleRegime::Unchoked, "{label}");
                    assert_eq!(nozzle.throat_area(), nozzle.exit_area(), "{label}");
                }
                for (quantity, a, b) in [
                    ("mass flow", sized.mass_flow, solved.mass_flow),
                    ("gross thrust", sized.gross_thrust, solved.gross_thrust),
                    ("exit Mach", sized.exit.mach, solved.exit.mach),
                    ("exit pressure", sized.exit.pressure, solved.exit.pressure),
                    ("throat Mach", sized.throat.mach, solved.throat.mach),
                    (
                        "throat pressure",
                        sized.throat.pressure,
                        solved.throat.pressure,
                    ),
                ] {
                    let d = difference(a, b);
                    if d > worst.0 {
                        worst = (d, format!("{quantity} at {label}"));
                    }
                }
                points += 1;
            }
        }
    }
    println!(
        "{points} points ({refused} refused by the sizing): worst relative difference {:.2e} \
         ({})",
        worst.0, worst.1
    );
    assert!(points >= 70, "only {points} points sized");
    // The two paths agree to the inversions' tolerances: the equilibrium table's T(h) and
    // T(s) end at a 1e-9 relative step, which near the critical pressure ratio the sonic
    // throat's pressure amplifies about tenfold (measured: frozen 9.5e-10, equilibrium 1.01e-8
    // at NPR 1.8, 2000 K, once the table's inverses start from its node values).
    assert!(worst.0 < 1e-7, "{:.3e} ({})", worst.0, worst.1);
}
