//! Nozzle base drag (Fleeman, *Tactical Missile Design*, 2nd ed., AIAA 2006, base drag
//! coefficient 0.12 + 0.13 M^2 subsonic, 0.25/M supersonic, blended C1 between Mach 0.9
//! and 1.1, on the base area not filled by the jet) and the installed-performance bookkeeping of Wang et al. 2011, eqs. 3-4.

use tbcc::flight::FlightState;
use tbcc::inlet::{EngineDemand, Inlet};
use tbcc::installation::{
    installed_performance, nozzle_base_drag, BasePressureCorrelation, InstallationDrags,
    InstallationError,
};
use tbcc::ramjet::STANDARD_GRAVITY;

#[test]
fn base_drag_coefficient_follows_the_correlation_and_its_vacuum_bound() {
    let correlation = BasePressureCorrelation::default();
    // Hand values of the correlation, to 1e-15.
    for (mach, expected) in [
        (0.0, 0.12),
        (0.5, 0.1525),
        (0.9, 0.2253),
        (1.1, 0.25 / 1.1),
        (2.0, 0.125),
        (4.0, 0.0625),
        (5.0, 0.05),
    ] {
        let c = correlation.coefficient(mach, 1.4);
        assert!((c - expected).abs() < 1e-15, "M {mach}: {c}");
    }
    // Between Mach 0.9 and 1.1 the C1 blend of the two fits: at Mach 1 the mean of the
    // ends' values plus the blend width times the difference of the ends' slopes over 8,
    // 0.2373017 (below the fits' corner 0.25), and value and slope
    // continuous at both ends (one-sided differences of 1e-6 agree to 1e-5).
    let at_one = correlation.coefficient(1.0, 1.4);
    assert!((at_one - 0.237_301_7).abs() < 1e-7, "M 1: {at_one}");
    let h = 1e-6;
    for end in [0.9, 1.1] {
        let c = |m: f64| correlation.coefficient(m, 1.4);
        let (left, right) = ((c(end) - c(end - h)) / h, (c(end + h) - c(end)) / h);
        assert!(
            (c(end + h) - c(end - h)).abs() < 1e-5,
            "M {end}: value jump"
        );
        assert!(
            (left - right).abs() < 1e-5,
            "M {end}: slope {left} vs {right}"
        );
    }
    // Above Mach 5.6 the fit would exceed the vacuum limit 2/(gamma M^2).
    let vacuum = 2.0 / (1.4 * 36.0);
    assert!((correlation.coefficient(6.0, 1.4) - vacuum).abs() < 1e-15);
}

#[test]
fn base_drag_is_charged_on_the_area_the_jet_leaves_open() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    let solution = inlet
        .solve(
            &FlightState::new(2.0, 12_000.0, 0.0).unwrap(),
            EngineDemand::Critical,
        )
        .unwrap();
    let correlation = BasePressureCorrelation::default();
    let free = solution.free_stream_static;
    let q0 = 0.5 * free.density * free.velocity * free.velocity;
    let base = nozzle_base_drag(&correlation, &solution, 1.5, 0.9).unwrap();
    assert!((base.base_area - 0.6).abs() < 1e-15);
    assert!((base.dynamic_pressure / q0 - 1.0).abs() < 1e-15);
    assert!((base.drag - 0.125 * q0 * 0.6).abs() < 1e-9 * base.drag);
    // A jet filling the whole base leaves no base drag; the drag falls as the exit opens.
    assert_eq!(
        nozzle_base_drag(&correlation, &solution, 1.5, 1.5)
            .unwrap()
            .drag,
        0.0
    );
    assert_eq!(
        nozzle_base_drag(&correlation, &solution, 1.5, 2.0)
            .unwrap()
            .drag,
        0.0
    );
    let half_open = nozzle_base_drag(&correlation, &solution, 1.5, 0.75)
        .unwrap()
        .drag;
    assert!(half_open > base.drag);
    assert!(nozzle_base_drag(&correlation, &solution, f64::NAN, 0.75).is_err());
    // At rest there is no dynamic pressure and no base drag.
    let at_rest = inlet
        .solve(
            &FlightState::new(0.0, 0.0, 0.0).unwrap(),
            EngineDemand::Critical,
        )
        .unwrap();
    assert_eq!(
        nozzle_base_drag(&correlation, &at_rest, 1.5, 0.5)
            .unwrap()
            .drag,
        0.0
    );
}

fn drags() -> InstallationDrags {
    InstallationDrags {
        spillage: 1500.0,
        bleed: 400.0,
        bypass: 250.0,
        base: 350.0,
    }
}

#[test]
fn installed_figures_follow_equations_3_and_4() {
    let performance = installed_performance(90_000.0, drags(), 5.0).unwrap();
    assert_eq!(performance.total_drag, 2500.0);
    assert_eq!(performance.installed_thrust, 87_500.0);
    assert!(performance.installed_thrust_positive);
    // SFC_ins = 3600 W_f / F_ins in kg/(N h); I_sp = F_ins / (W_f g0).
    let sfc = performance.installed_sfc.unwrap();
    assert!((sfc - 3600.0 * 5.0 / 87_500.0).abs() < 1e-15);
    let isp = performance.installed_specific_impulse.unwrap();
    assert!((isp - 87_500.0 / (5.0 * STANDARD_GRAVITY)).abs() < 1e-10);
    // Installed SFC times installed Isp is 3600/g0 for any operating point.
    assert!((sfc * isp - 3600.0 / STANDARD_GRAVITY).abs() < 1e-10);
}

#[test]
fn non_positive_installed_thrust_and_no_fuel_are_flags_not_nan() {
    // Drag above net thrust: the sign is reported, SFC and Isp are undefined.
    let negative = installed_performance(2000.0, drags(), 1.0).unwrap();
    assert_eq!(negative.installed_thrust, -500.0);
    assert!(!negative.installed_thrust_positive);
    assert_eq!(negative.installed_sfc, None);
    assert_eq!(negative.installed_specific_impulse, None);
    let zero = installed_performance(2500.0, drags(), 1.0).unwrap();
    assert!(!zero.installed_thrust_positive);
    assert_eq!(zero.installed_sfc, None);
    // No fuel: SFC 0, Isp undefined.
    let unfuelled = installed_performance(50_000.0, drags(), 0.0).unwrap();
    assert_eq!(unfuelled.installed_sfc, Some(0.0));
    assert_eq!(unfuelled.installed_specific_impulse, None);
    // A vanishing positive thrust never gives an infinite SFC.
    let tiny = installed_performance(
        2500.0 + 1e-300,
        InstallationDrags {
            spillage: 2500.0,
            ..InstallationDrags::default()
        },
        1e4,
    )
    .unwrap();
    assert!(tiny.installed_sfc.is_none_or(f64::is_finite));
    // Non-finite inputs are errors.
    for (net, fuel) in [
        (f64::NAN, 1.0),
        (f64::INFINITY, 1.0),
        (1e4, f64::NAN),
        (1e4, -1.0),
    ] {
        assert!(matches!(
            installed_performance(net, drags(), fuel),
            Err(InstallationError::OutOfRange(_))
        ));
    }
    let nan_drag = InstallationDrags {
        base: f64::NAN,
        ..drags()
    };
    assert!(installed_performance(1e4, nan_drag, 1.0).is_err());
}
