//! Off-design inlet: recovery against MIL-E-5007D and Lu Jie et al. 2019, finiteness on a
//! fine Mach grid at several altitudes, trends, flow bookkeeping and operating regimes.

use tbcc::flight::FlightState;
use tbcc::inlet::drag::installation_drag;
use tbcc::inlet::{EngineDemand, Inlet, InletSolution, OperatingRegime};

fn inlet() -> Inlet {
    Inlet::default_thermally_perfect().unwrap()
}

fn solve(inlet: &Inlet, mach: f64, altitude: f64, demand: EngineDemand) -> InletSolution {
    let flight = FlightState::new(mach, altitude, 0.0).unwrap();
    inlet.solve(&flight, demand).unwrap()
}

/// MIL-E-5007D ram recovery: 1 for M <= 1, 1 - 0.075 (M - 1)^1.35 for 1 < M < 5
/// (as quoted by Mattingly, *Elements of Propulsion*, AIAA 2006, inlet recovery).
fn mil_e_5007d(mach: f64) -> f64 {
    if mach <= 1.0 {
        1.0
    } else {
        1.0 - 0.075 * (mach - 1.0).powf(1.35)
    }
}

#[test]
fn shock_recovery_meets_mil_e_5007d_where_on_schedule() {
    // Mattingly's inlet pressure ratio pi_d = pi_d,max eta_r: the shock system plays
    // eta_r, bounded below by MIL-E-5007D. On design and below it (Mach 1 to 4) the
    // scheduled shock system must be at or above the specification, at every altitude.
    let inlet = inlet();
    for altitude in [10_000.0, 15_000.0, 20_000.0, 25_000.0] {
        for i in 0..=300 {
            let mach = 1.0 + 0.01 * i as f64;
            let solution = solve(&inlet, mach, altitude, EngineDemand::Critical);
            let spec = mil_e_5007d(mach);
            assert!(
                solution.shock_recovery >= spec - 1e-12,
                "M {mach} h {altitude}: {} < MIL {spec}",
                solution.shock_recovery
            );
        }
    }
}

#[test]
fn recovery_above_design_reported_against_mil_e_5007d() {
    // Above the design Mach number the geometry is fixed and the shocks enter the cowl:
    // the recovery falls faster than the specification and crosses it near Mach 4.9
    // (measured 0.509 against 0.513 at Mach 5). Checked here: within 0.01 of it up to
    // Mach 5, at or above it up to Mach 4.8.
    let inlet = inlet();
    for i in 0..=10 {
        let mach = 4.0 + 0.1 * i as f64;
        let solution = solve(&inlet, mach, 25_000.0, EngineDemand::Critical);
        let spec = mil_e_5007d(mach);
        println!(
            "M {mach:.1}: shock recovery {:.4}, MIL-E-5007D {spec:.4}",
            solution.shock_recovery
        );
        assert!(solution.shock_recovery > spec - 0.01);
        if mach <= 4.8 + 1e-9 {
            assert!(solution.shock_recovery >= spec);
        }
    }
}

#[test]
fn total_recovery_compared_with_lu_jie_2019() {
    // Lu Jie et al., Journal of Solid Rocket Technology 42(1), 2019: throat total-pressure
    // recovery of the low-speed (turbine) path of an over/under TBCC inlet, 0.97 at Mach
    // 2.3 and 0.73 at Mach 4 (CFD). Tolerance 0.05. Our figure is the engine-face value
    // pi_shocks * pi_d, which includes the 0.96 diffuser factor their throat value does
    // not: the shock system alone is above theirs at Mach 2.3 and below at Mach 4.
    let inlet = inlet();
    for (mach, altitude, published) in [(2.3, 15_000.0, 0.97), (4.0, 20_000.0, 0.73)] {
        let solution = solve(&inlet, mach, altitude, EngineDemand::Critical);
        println!(
            "Mach {mach}: total {:.4} shock {:.4} (Lu Jie 2019 low-speed path {published})",
            solution.total_pressure_recovery, solution.shock_recovery
        );
        assert!((solution.total_pressure_recovery - published).abs() < 0.05);
    }
}

/// Demands that exercise every regime: critical, a higher, a slightly lower (bypass)
/// and a much lower corrected flow than the critical one.
fn demands(critical: &InletSolution) -> [EngineDemand; 5] {
    let w2c = critical.engine_corrected_flow;
    [
        EngineDemand::Critical,
        EngineDemand::CorrectedFlow(1.3 * w2c),
        EngineDemand::CorrectedFlow(0.95 * w2c),
        EngineDemand::CorrectedFlow(0.5 * w2c),
        EngineDemand::CorrectedFlow(0.0),
    ]
}

#[test]
fn every_output_is_finite_on_a_fine_grid() {
    let inlet = inlet();
    let finite = |x: f64| x.is_finite();
    for altitude in [0.0, 5_000.0, 11_000.0, 20_000.0, 30_000.0] {
        for i in 0..=500 {
            let mach = 0.01 * i as f64;
            let critical = solve(&inlet, mach, altitude, EngineDemand::Critical);
            for demand in demands(&critical) {
                let s = solve(&inlet, mach, altitude, demand);
                let drags = installation_drag(&inlet, &s).unwrap();
                let values = [
                    s.shock_recovery,
                    s.total_pressure_recovery,
                    s.capture_area_flow,
                    s.geometric_capture_flow,
                    s.captured_flow,
                    s.mass_flow_ratio.unwrap_or(0.0),
                    s.spilled_flow,
                    s.bleed_flow,
                    s.bypass_flow,
                    s.engine_flow,
                    s.engine_corrected_flow,
                    s.engine_face.total_pressure(),
                    s.throat.area,
                    s.throat.state.mach,
                    s.throat.state.pressure,
                    s.throat.state.temperature,
                    s.capture.mass_flow_ratio,
                    drags.spillage.drag,
                    drags.bleed,
                    drags.bypass,
                    drags.total,
                ];
                assert!(
                    values.iter().all(|&x| finite(x)),
                    "M {mach} h {altitude} {demand:?}: {values:?}"
                );
                assert!(s.total_pressure_recovery > 0.0 && s.total_pressure_recovery <= 1.0);
                assert!(s.shock_recovery > 0.0 && s.shock_recovery <= 1.0 + 1e-12);
                assert_eq!(s.mass_flow_ratio.is_none(), mach == 0.0);
                // Flow bookkeeping: what enters the cowl goes to the engines, the
                // bypass or the bleed.
                let parts = s.engine_flow + s.bypass_flow + s.bleed_flow;
                assert!((s.captured_flow - parts).abs() <= 1e-9 * s.captured_flow.max(1.0));
                assert!(
                    drags.spillage.drag >= -1e-9 * (1.0 + s.capture_area_flow),
                    "M {mach} h {altitude} {demand:?}: {:?} {:?} zone {}",
                    drags.spillage,
                    s.regime,
                    s.capture.lip_zone
                );
            }
        }
    }
}

#[test]
fn recovery_passes_mach_one_smoothly() {
    let inlet = inlet();
    let at = |mach: f64| solve(&inlet, mach, 11_000.0, EngineDemand::Critical);
    let pi_d = inlet.parameters().subsonic_diffuser_recovery;
    assert!((at(1.0).total_pressure_recovery - pi_d).abs() < 1e-9);
    let mut previous = at(0.9);
    for i in 1..=60 {
        let mach = 0.9 + 0.005 * i as f64;
        let s = at(mach);
        // No jump: steps of 0.005 in Mach change recovery by less than 2e-3 and the
        // mass-flow ratio by less than 0.02 through the transonic range.
        assert!(
            (s.total_pressure_recovery - previous.total_pressure_recovery).abs() < 2e-3,
            "M {mach}"
        );
        let (a, b) = (
            s.mass_flow_ratio.unwrap(),
            previous.mass_flow_ratio.unwrap(),
        );
        assert!((a - b).abs() < 0.02, "M {mach}: {a} vs {b}");
        previous = s;
    }
}

#[test]
fn trends_are_sensible() {
    let inlet = inlet();
    let design_mach = inlet.parameters().design_mach;
    let mut previous_recovery = 1.0;
    for i in 0..=350 {
        let mach = 1.5 + 0.01 * i as f64;
        let s = solve(&inlet, mach, 20_000.0, EngineDemand::Critical);
        // Shock recovery falls with Mach along the equal-strength schedule and beyond.
        assert!(s.shock_recovery <= previous_recovery + 1e-9, "M {mach}");
        previous_recovery = s.shock_recovery;
        let ratio = s.mass_flow_ratio.unwrap();
        if mach < design_mach - 1e-9 {
            // Shocks ahead of the lip below design: spillage.
            assert!(ratio < 1.0 && ratio > 0.7, "M {mach}: {ratio}");
            assert!(s.capture.lip_zone >= 1);
        } else {
            // At and above design the shocks are on or inside the lip.
            assert!((ratio - 1.0).abs() < 1e-9, "M {mach}: {ratio}");
            if mach > design_mach + 1e-9 {
                assert!(s.capture.lip_zone == 0, "M {mach}");
            }
        }
        assert!(s.throat.state.mach > 1.0);
    }
    // Bleed fraction grows with Mach; none in subsonic flight.
    assert_eq!(inlet.bleed_fraction(0.8), 0.0);
    assert!(inlet.bleed_fraction(4.0) > inlet.bleed_fraction(2.0));
}

#[test]
fn regimes_follow_the_corrected_flow_demand() {
    let inlet = inlet();
    let (mach, altitude) = (3.0, 18_000.0);
    let critical = solve(&inlet, mach, altitude, EngineDemand::Critical);
    let w2c = critical.engine_corrected_flow;

    let exact = solve(&inlet, mach, altitude, EngineDemand::CorrectedFlow(w2c));
    assert_eq!(exact.regime, OperatingRegime::Critical);
    assert!((exact.total_pressure_recovery - critical.total_pressure_recovery).abs() < 1e-12);

    // Supercritical: same flow, lower recovery, the demanded corrected flow delivered.
    let high = solve(
        &inlet,
        mach,
        altitude,
        EngineDemand::CorrectedFlow(1.2 * w2c),
    );
    assert_eq!(high.regime, OperatingRegime::Supercritical);
    assert!((high.engine_flow - critical.engine_flow).abs() < 1e-9 * critical.engine_flow);
    assert!((high.engine_corrected_flow / (1.2 * w2c) - 1.0).abs() < 1e-12);
    assert!(
        (high.total_pressure_recovery * 1.2 / critical.total_pressure_recovery - 1.0).abs() < 1e-12
    );
    assert!(!high.unstart);

    // Slightly low demand: the bypass doors dump the excess, the shock stays critical.
    let bypassed = solve(
        &inlet,
        mach,
        altitude,
        EngineDemand::CorrectedFlow(0.95 * w2c),
    );
    assert_eq!(bypassed.regime, OperatingRegime::Critical);
    assert!((bypassed.bypass_flow / critical.engine_flow - 0.05).abs() < 1e-9);
    assert!(
        (bypassed.captured_flow - critical.captured_flow).abs() < 1e-9 * critical.captured_flow
    );

    // Half the demand: more than the doors can dump; the first ramp turns beyond its
    // schedule until the shocks ahead of the lip spill the rest, and the shock stays
    // critical (started).
    let matched = solve(
        &inlet,
        mach,
        altitude,
        EngineDemand::CorrectedFlow(0.5 * w2c),
    );
    assert_eq!(matched.regime, OperatingRegime::Critical);
    assert!(!matched.unstart && !matched.terminal_shock_expelled);
    assert!(matched.shock_system.deflections[0] > critical.shock_system.deflections[0]);
    let capacity = inlet.parameters().bypass_capacity;
    assert!(
        (matched.bypass_flow - capacity * matched.geometric_capture_flow).abs()
            < 1e-6 * matched.bypass_flow
    );
    assert!(matched.captured_flow < critical.captured_flow);
    assert!((matched.engine_corrected_flow / (0.5 * w2c) - 1.0).abs() < 1e-9);

    // Far too low: the over-turned ramp cannot match it; the terminal shock is expelled,
    // the inlet unstarts and spills.
    let low = solve(
        &inlet,
        mach,
        altitude,
        EngineDemand::CorrectedFlow(0.1 * w2c),
    );
    assert_eq!(low.regime, OperatingRegime::Subcritical);
    assert!(low.unstart && low.terminal_shock_expelled);
    assert!(low.shock_recovery < critical.shock_recovery);
    assert!(
        (low.shock_recovery - low.shock_system.expelled_shock_recovery().unwrap()).abs() < 1e-12
    );
    assert!(low.captured_flow < critical.captured_flow);
    assert!((low.engine_corrected_flow / (0.1 * w2c) - 1.0).abs() < 1e-12);

    // Subsonic flight: a low demand spills ahead of the lip, nothing unstarts; a high one
    // chokes the throat (supercritical).
    let cruise = solve(&inlet, 0.8, 10_000.0, EngineDemand::Critical);
    let spill = solve(
        &inlet,
        0.8,
        10_000.0,
        EngineDemand::CorrectedFlow(0.5 * cruise.engine_corrected_flow),
    );
    assert_eq!(spill.regime, OperatingRegime::Subcritical);
    assert!(!spill.unstart);
    assert!(spill.spilled_flow > 0.0);
    assert_eq!(
        spill.total_pressure_recovery,
        cruise.total_pressure_recovery
    );
    let choked = solve(
        &inlet,
        0.8,
        10_000.0,
        EngineDemand::CorrectedFlow(1.1 * cruise.engine_corrected_flow),
    );
    assert_eq!(choked.regime, OperatingRegime::Supercritical);
    assert!(choked.total_pressure_recovery < cruise.total_pressure_recovery);
}

#[test]
fn invalid_inputs_are_errors_not_panics() {
    let inlet = inlet();
    assert!(FlightState::new(2.0, 200_000.0, 0.0).is_err());
    let flight = FlightState::new(2.0, 10_000.0, 0.0).unwrap();
    for mach in [f64::NAN, 7.0] {
        let bad = FlightState { mach, ..flight };
        assert!(inlet.solve(&bad, EngineDemand::Critical).is_err());
    }
    let cold = FlightState {
        ambient: tbcc::atmosphere::AtmosphereState {
            temperature: -1.0,
            ..flight.ambient
        },
        ..flight
    };
    assert!(inlet.solve(&cold, EngineDemand::Critical).is_err());
    assert!(inlet
        .solve(&flight, EngineDemand::CorrectedFlow(f64::NAN))
        .is_err());
    assert!(inlet
        .solve(&flight, EngineDemand::CorrectedFlow(-1.0))
        .is_err());
    let bad = FlightState {
        mach: f64::INFINITY,
        ..flight
    };
    assert!(inlet.solve(&bad, EngineDemand::Critical).is_err());
}

#[test]
fn other_design_mach_numbers_solve_everywhere() {
    // Any design Mach number in the accepted range gives an inlet whose solution and
    // drags exist over the whole flight envelope and every demand branch.
    for design_mach in [1.6, 2.5, 5.0, 6.0] {
        let parameters = tbcc::inlet::InletParameters {
            design_mach,
            ..Default::default()
        };
        let inlet = Inlet::new(tbcc::gas::GasModel::thermally_perfect_jet_a(), parameters).unwrap();
        for i in 0..=120 {
            let mach = 0.05 * i as f64;
            for altitude in [0.0, 15_000.0, 30_000.0] {
                for corrected in [1.0, 50.0, 500.0] {
                    let s = solve(
                        &inlet,
                        mach,
                        altitude,
                        EngineDemand::CorrectedFlow(corrected),
                    );
                    let drags = installation_drag(&inlet, &s).unwrap();
                    assert!(drags.total.is_finite() && s.total_pressure_recovery.is_finite());
                }
            }
        }
    }
}

#[test]
fn weak_waves_just_above_mach_one_cost_almost_nothing() {
    // Loss of the faded-in weak waves grows like (M0 - 1)^3: recovery and capture tend
    // to their Mach 1 values without a jump.
    let inlet = inlet();
    let pi_d = inlet.parameters().subsonic_diffuser_recovery;
    for k in 0..=40 {
        let excess = 10f64.powf(-6.0 + 0.1 * k as f64);
        let s = solve(&inlet, 1.0 + excess, 11_000.0, EngineDemand::Critical);
        assert!(
            pi_d - s.total_pressure_recovery < 2.0 * excess.powi(3) + 1e-12,
            "M 1+{excess}"
        );
        assert!(
            1.0 - s.mass_flow_ratio.unwrap() < 0.01 * excess.sqrt() + 1e-12,
            "M 1+{excess}"
        );
    }
}
