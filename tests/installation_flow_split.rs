//! Air-valve flow split: mass conservation of the inlet's flow through the two ducts,
//! the bypass doors and the bleed, and the bypass drag of the dump.

use tbcc::flight::FlightState;
use tbcc::inlet::drag::{bypass_drag, DEFAULT_BYPASS_EXIT_ANGLE};
use tbcc::inlet::{EngineDemand, Inlet, InletSolution};
use tbcc::installation::{split_engine_flow, DuctAcceptance, InstallationError};

fn solve(inlet: &Inlet, mach: f64, altitude: f64, demand: EngineDemand) -> InletSolution {
    inlet
        .solve(&FlightState::new(mach, altitude, 0.0).unwrap(), demand)
        .unwrap()
}

#[test]
fn captured_flow_is_conserved_through_ducts_bypass_and_bleed() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    for (mach, altitude) in [(0.8, 5_000.0), (2.5, 15_000.0), (3.5, 20_000.0)] {
        let critical = solve(&inlet, mach, altitude, EngineDemand::Critical);
        // A demand of 95 % of the critical corrected flow opens the bypass doors.
        let partial = solve(
            &inlet,
            mach,
            altitude,
            EngineDemand::CorrectedFlow(0.95 * critical.engine_corrected_flow),
        );
        for solution in [critical, partial] {
            let w2 = solution.engine_flow;
            for valve in [0.0, 0.3, 0.5, 1.0] {
                for (turbofan, ramjet) in [
                    (DuctAcceptance::TakesAll, DuctAcceptance::TakesAll),
                    (DuctAcceptance::UpTo(0.4 * w2), DuctAcceptance::TakesAll),
                    (
                        DuctAcceptance::UpTo(0.2 * w2),
                        DuctAcceptance::UpTo(0.1 * w2),
                    ),
                ] {
                    let split = split_engine_flow(&solution, valve, turbofan, ramjet).unwrap();
                    let (wt, wr) = (
                        split.turbofan_duct.mass_flow(),
                        split.ramjet_duct.mass_flow(),
                    );
                    // Conservation to round-off (1e-12 of the captured flow).
                    let captured = wt + wr + split.bypass_door_flow + solution.bleed_flow;
                    assert!(
                        (captured / solution.captured_flow - 1.0).abs() < 1e-12,
                        "M {mach} valve {valve}: {captured} vs {}",
                        solution.captured_flow
                    );
                    assert!(
                        (split.turbofan_offered_flow + split.ramjet_offered_flow - w2).abs()
                            <= 1e-12 * w2
                    );
                    assert!((wt + wr + split.dumped_flow - w2).abs() <= 1e-12 * w2);
                    assert!(split.dumped_flow >= 0.0 && wt >= 0.0 && wr >= 0.0);
                    assert!((split.ramjet_offered_flow - valve * w2).abs() <= 1e-12 * w2);
                    // Both ducts see the engine-face total state.
                    for duct in [split.turbofan_duct, split.ramjet_duct] {
                        assert_eq!(duct.total_pressure(), solution.engine_face.total_pressure());
                        assert_eq!(
                            duct.total_temperature(),
                            solution.engine_face.total_temperature()
                        );
                    }
                    // The bypass drag is the inlet's bypass drag of the door flow.
                    let drag = split
                        .bypass_drag(&solution, DEFAULT_BYPASS_EXIT_ANGLE)
                        .unwrap();
                    let reference =
                        bypass_drag(&solution, split.bypass_door_flow, DEFAULT_BYPASS_EXIT_ANGLE)
                            .unwrap();
                    assert_eq!(drag, reference);
                    assert!(drag.is_finite());
                }
            }
        }
    }
}

#[test]
fn valve_extremes_send_everything_to_one_duct_and_dumping_costs_drag() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    let solution = solve(&inlet, 3.0, 18_000.0, EngineDemand::Critical);
    let all = DuctAcceptance::TakesAll;
    let to_turbofan = split_engine_flow(&solution, 0.0, all, all).unwrap();
    assert_eq!(to_turbofan.turbofan_duct.mass_flow(), solution.engine_flow);
    assert_eq!(to_turbofan.ramjet_duct.mass_flow(), 0.0);
    let to_ramjet = split_engine_flow(&solution, 1.0, all, all).unwrap();
    assert_eq!(to_ramjet.ramjet_duct.mass_flow(), solution.engine_flow);
    assert_eq!(to_ramjet.turbofan_duct.mass_flow(), 0.0);
    // Nothing dumped at critical operation: no bypass drag.
    assert_eq!(to_ramjet.bypass_door_flow, 0.0);
    assert_eq!(
        to_ramjet
            .bypass_drag(&solution, DEFAULT_BYPASS_EXIT_ANGLE)
            .unwrap(),
        0.0
    );
    // A turbofan that takes half of what it is offered: the rest is dumped at a drag.
    let limited = split_engine_flow(
        &solution,
        0.0,
        DuctAcceptance::UpTo(0.5 * solution.engine_flow),
        all,
    )
    .unwrap();
    assert!(
        (limited.dumped_flow - 0.5 * solution.engine_flow).abs() < 1e-12 * solution.engine_flow
    );
    assert!(
        limited
            .bypass_drag(&solution, DEFAULT_BYPASS_EXIT_ANGLE)
            .unwrap()
            > 0.0
    );
}

#[test]
fn invalid_valve_positions_and_capacities_are_errors() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    let solution = solve(&inlet, 2.0, 12_000.0, EngineDemand::Critical);
    let all = DuctAcceptance::TakesAll;
    for valve in [-0.1, 1.1, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            split_engine_flow(&solution, valve, all, all),
            Err(InstallationError::OutOfRange(_))
        ));
    }
    for capacity in [-1.0, f64::NAN] {
        assert!(split_engine_flow(&solution, 0.5, DuctAcceptance::UpTo(capacity), all).is_err());
    }
}
