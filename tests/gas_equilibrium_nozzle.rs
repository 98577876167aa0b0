//! Nozzle expansion with shifting equilibrium (issue 13 item 2): the tabulated isentrope
//! against direct minimum-Gibbs SP solves, the sonic point as the largest mass flux, a
//! nozzle sized and solved at equilibrium, and the ramjet's thrust frozen and at
//! equilibrium. Prints the worst case of each comparison.

mod support;

use tbcc::cycle::nozzle;
use tbcc::flight::FlightState;
use tbcc::gas::equilibrium::{
    equilibrate_sp, equilibrate_tp, EquilibriumFuel, Reactants, ShiftingIsentrope,
};
use tbcc::gas::{Chemistry, FlowBranch, FlowStation, GasModel, Isentrope, NozzleRegime};
use tbcc::inlet::{EngineDemand, Inlet};
use tbcc::ramjet::{Ramjet, RamjetParameters};

fn station(total_temperature: f64, total_pressure: f64, fuel_air_ratio: f64) -> FlowStation {
    let gas = GasModel::thermally_perfect_jet_a()
        .gas(fuel_air_ratio)
        .unwrap();
    FlowStation::from_total_temperature(gas, 10.0, total_pressure, total_temperature).unwrap()
}

/// Exit velocity and temperature from direct equilibrium solves (no table).
fn direct_expansion(tt: f64, pt: f64, f: f64, p: f64) -> (f64, f64) {
    let elements = Reactants::air_and_fuel(300.0, &EquilibriumFuel::JET_A, f)
        .unwrap()
        .elements;
    let total = equilibrate_tp(&elements, tt, pt, None).unwrap();
    let exit = equilibrate_sp(&elements, total.entropy(), p, None).unwrap();
    (
        (2.0 * (total.enthalpy() - exit.enthalpy())).sqrt(),
        exit.temperature(),
    )
}

#[test]
fn tabulated_isentrope_matches_direct_gibbs_solves() {
    let (mut worst_velocity, mut worst_temperature) = (0.0f64, 0.0f64);
    let mut at = String::new();
    for tt in [900.0, 1400.0, 1900.0, 2300.0, 2700.0] {
        for pt in [30e3, 200e3, 2e6] {
            for f in [0.0, 0.02, 0.045, 0.066] {
                let isentrope = ShiftingIsentrope::new(&station(tt, pt, f)).unwrap();
                for ratio in [2.0, 8.0, 30.0] {
                    let p = pt / ratio;
                    if p < 1e3 {
                        continue;
                    }
                    let (velocity, temperature) = direct_expansion(tt, pt, f, p);
                    let state = isentrope.static_from_pressure(p).unwrap();
                    let dv = state.velocity / velocity - 1.0;
                    let dt = state.temperature - temperature;
                    if dv.abs() > worst_velocity.abs() {
                        worst_velocity = dv;
                        at = format!("Tt {tt} K, pt {pt} Pa, f {f}, pt/p {ratio}");
                    }
                    worst_temperature = worst_temperature.max(dt.abs());
                }
            }
        }
    }
    println!(
        "exit velocity within {:.3} % ({at}), exit temperature within {worst_temperature:.2} K",
        100.0 * worst_velocity
    );
    assert!(worst_velocity.abs() < 2e-3, "{worst_velocity} at {at}");
    assert!(worst_temperature < 1.5, "{worst_temperature} K");
}

#[test]
fn equilibrium_sonic_point_carries_the_largest_mass_flux() {
    let mut worst = 0.0f64;
    for (tt, pt, f) in [
        (900.0, 1e5, 0.01),
        (1300.0, 3e5, 0.025),
        (1900.0, 3e5, 0.045),
        (2500.0, 1e5, 0.066),
    ] {
        let isentrope = ShiftingIsentrope::new(&station(tt, pt, f)).unwrap();
        let sonic = isentrope.sonic_state().unwrap();
        assert!((sonic.mach - 1.0).abs() < 1e-8, "M* {}", sonic.mach);
        let frozen = station(tt, pt, f).sonic_state().unwrap();
        println!(
            "Tt {tt} K, pt {pt} Pa, f {f}: sonic mass flux {:+.3} %, p* {:+.3} %, T* {:+.2} K (equilibrium - frozen)",
            100.0 * (sonic.mass_flux / frozen.mass_flux - 1.0),
            100.0 * (sonic.pressure / frozen.pressure - 1.0),
            sonic.temperature - frozen.temperature
        );
        let largest = (0..=400)
            .map(|i| {
                let p = pt * (0.4 + 0.001 * i as f64);
                isentrope.static_from_pressure(p).unwrap().mass_flux
            })
            .fold(0.0, f64::max);
        let shortfall = 1.0 - sonic.mass_flux / largest;
        worst = worst.max(shortfall);
        // Areas on both branches return the flow's own mass flux.
        for branch in [FlowBranch::Subsonic, FlowBranch::Supersonic] {
            let state = isentrope
                .static_from_area(1.0, 1.5 / sonic.mass_flux, branch)
                .unwrap();
            assert!((state.mass_flux * 1.5 / sonic.mass_flux - 1.0).abs() < 1e-8);
            assert_eq!(state.mach > 1.0, branch == FlowBranch::Supersonic);
        }
    }
    println!("sonic mass flux below the sampled largest by at most {worst:.2e}");
    assert!(worst < 1e-4, "{worst}");
}

#[test]
fn nozzle_sized_at_equilibrium_runs_at_design_and_recovers_recombination() {
    for (tt, f, gain_low, gain_high) in [
        // Cold exhaust: no dissociation, frozen and equilibrium within the species data.
        (900.0, 0.012, -0.005, 0.005),
        // Hot exhaust: recombination returns the dissociation energy to the jet.
        (2300.0, 0.06, 0.005, 0.05),
    ] {
        let inlet = station(tt, 4e5, f);
        let ambient = 2e4;
        let (_, frozen) =
            nozzle::design_with_chemistry(Chemistry::Frozen, &inlet, ambient, 0.98).unwrap();
        let (sized, shifting) =
            nozzle::design_with_chemistry(Chemistry::Equilibrium, &inlet, ambient, 0.98).unwrap();
        assert_eq!(sized.chemistry(), Chemistry::Equilibrium);
        assert_eq!(shifting.flow.regime, NozzleRegime::Design);
        assert!(
            shifting.flow_residual.abs() < 1e-8,
            "{}",
            shifting.flow_residual
        );
        assert!((shifting.flow.exit.pressure / ambient - 1.0).abs() < 1e-6);
        let gain = shifting.flow.gross_thrust / frozen.flow.gross_thrust - 1.0;
        println!(
            "Tt {tt} K, f {f}: equilibrium gross thrust {:+.2} % of frozen",
            100.0 * gain
        );
        assert!(gain > gain_low && gain < gain_high, "Tt {tt}: {gain}");
        // The same nozzle off design: unchoked above the subsonic exit pressure, a shock
        // in the divergent part (solved frozen) between it and the sonic pressure,
        // under-expanded below the design pressure.
        let isentrope = Isentrope::new(&inlet, Chemistry::Equilibrium).unwrap();
        let subsonic_exit = isentrope
            .static_from_area(inlet.mass_flow(), sized.exit_area(), FlowBranch::Subsonic)
            .unwrap();
        let pt = inlet.total_pressure();
        let unchoked = sized
            .solve(&inlet, 0.5 * (subsonic_exit.pressure + pt))
            .unwrap();
        assert_eq!(unchoked.regime, NozzleRegime::Unchoked);
        assert!(unchoked.mass_flow < inlet.mass_flow());
        assert!(unchoked.exit.mach < 1.0 && unchoked.throat.mach < 1.0);
        let shocked = sized.solve(&inlet, 0.98 * subsonic_exit.pressure).unwrap();
        assert_eq!(shocked.regime, NozzleRegime::ShockInDivergent);
        let under = sized.solve(&inlet, 0.5 * ambient).unwrap();
        assert_eq!(under.regime, NozzleRegime::UnderExpanded);
        assert!((under.mass_flow / inlet.mass_flow() - 1.0).abs() < 1e-8);
    }
}

#[test]
fn ramjet_thrust_frozen_and_at_equilibrium() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    let area = support::ramjet::combustor_area(&inlet);
    let parameters = RamjetParameters::with_combustor_area(area);
    let frozen = Ramjet::new(GasModel::thermally_perfect_jet_a(), parameters).unwrap();
    let equilibrium = Ramjet::new(
        GasModel::thermally_perfect_jet_a().with_chemistry(Chemistry::Equilibrium),
        parameters,
    )
    .unwrap();
    for phi in [0.5, 0.8] {
        for i in 0..=5 {
            let mach = 2.5 + 0.5 * i as f64;
            let flight = FlightState::new(mach, 20_000.0, 0.0).unwrap();
            let s = inlet.solve(&flight, EngineDemand::Critical).unwrap();
            let run = |ramjet: &Ramjet| {
                ramjet
                    .solve(
                        &s.engine_face,
                        s.free_stream_static.velocity,
                        flight.ambient.pressure,
                        phi,
                    )
                    .unwrap()
            };
            let (a, b) = (run(&frozen), run(&equilibrium));
            let gain = b.net_thrust / a.net_thrust - 1.0;
            println!(
                "phi {phi}, M {mach:.1}: Tt4 {:.0} / {:.0} K, F {:.0} / {:.0} N ({:+.2} %), A9/A8 {:.2} / {:.2}",
                a.combustor_exit.total_temperature(),
                b.combustor_exit.total_temperature(),
                a.net_thrust,
                b.net_thrust,
                100.0 * gain,
                a.nozzle_exit_area / a.nozzle_throat_area,
                b.nozzle_exit_area / b.nozzle_throat_area,
            );
            assert!(b.net_thrust.is_finite() && b.net_thrust > 0.0);
            assert!(b.nozzle.choked);
            assert!((b.nozzle.mass_flow / b.combustor_exit.mass_flow() - 1.0).abs() < 1e-8);
        }
    }
}

/// The combined engine with equilibrium chemistry trims where the turbofan's nozzle throat
/// (sized with shifting equilibrium) feeds the shared nozzle, whose throat state must use
/// the same isentrope (a frozen one found that throat 1e-6 too small for its flow).
#[test]
fn combined_engine_with_equilibrium_trims_on_the_ground_and_in_flight() {
    use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
    use tbcc::tbcc::{EngineInputs, EngineState, Plant, PlantParameters};
    let plant = Plant::build(&PlantParameters {
        chemistry: Chemistry::Equilibrium,
        ..PlantParameters::repository_default()
    })
    .unwrap();
    for (mach, altitude, afterburner) in [
        (0.0, 0.0, 0.0),
        (0.8, 0.0, 0.0),
        (0.3, 0.0, 1.0),
        (2.0, 12_500.0, 1.0),
    ] {
        let inputs = EngineInputs {
            mach,
            altitude,
            delta_isa: 0.0,
            throttle: 1.0,
            afterburner,
            command: ModeCommand::Automatic,
        };
        let mut engine = EngineState::new(&plant);
        engine
            .trim(&plant, &inputs, &ModeSchedule::default())
            .unwrap_or_else(|e| panic!("Mach {mach}, {altitude} m: {e}"));
        assert!(engine.outputs().installed_thrust.is_finite());
    }
}

#[test]
fn a_kept_isentrope_is_the_one_a_new_solve_gives() {
    // ShiftingIsentrope::new keeps the last few isentropes of a thread: building one again
    // returns the same states; a station one ulp away is solved anew and agrees to the
    // root tolerance; more stations than it keeps still give the same answers.
    let stations: Vec<FlowStation> = (0..6)
        .map(|i| station(1500.0 + 150.0 * f64::from(i), 3e5, 0.04))
        .collect();
    let first: Vec<_> = stations
        .iter()
        .map(|s| ShiftingIsentrope::new(s).unwrap().sonic_state().unwrap())
        .collect();
    for (s, sonic) in stations.iter().zip(&first).rev() {
        let again = ShiftingIsentrope::new(s).unwrap();
        assert_eq!(again.sonic_state().unwrap(), *sonic);
        let exit = again
            .static_from_pressure(0.2 * s.total_pressure())
            .unwrap();
        let fresh = ShiftingIsentrope::new(&station(
            f64::from_bits(s.total_temperature().to_bits() + 1),
            s.total_pressure(),
            0.04,
        ))
        .unwrap();
        assert!((fresh.sonic_state().unwrap().pressure / sonic.pressure - 1.0).abs() < 1e-9);
        let fresh_exit = fresh
            .static_from_pressure(0.2 * s.total_pressure())
            .unwrap();
        assert!((fresh_exit.velocity / exit.velocity - 1.0).abs() < 1e-9);
    }
}
