//! Equal-strength (Oswatitsch) design of the five-shock inlet, checked against the
//! optimum of the equal-strength system computed here independently:
//!
//! * calorically perfect air (gamma = 1.4): a brute-force scan of the common normal
//!   Mach number with the closed-form oblique- and normal-shock relations of NACA
//!   Report 1135 (`tbcc::gas::perfect`), sharing no code with the inlet's solver;
//! * thermally perfect air: each oblique shock solved for its deflection with
//!   `gas::shock::oblique_shock` (deflection found by bisection so that
//!   `M sin(beta)` equals the normal Mach number), the chain scanned over the normal
//!   Mach number.
//!
//! Criterion: Oswatitsch, NACA TM 1140 (1947), equal normal Mach numbers across the
//! oblique shocks, the common value chosen for the highest recovery.

use tbcc::gas::perfect;
use tbcc::gas::shock::{normal_shock, oblique_shock};
use tbcc::gas::{FlowStation, GasModel};
use tbcc::inlet::{Inlet, InletParameters, OBLIQUE_SHOCKS};

/// Recovery of four equal-strength oblique shocks plus a normal shock in a gamma = 1.4
/// gas at Mach `mach` with normal Mach `normal_mach`, from the NACA 1135 closed forms;
/// `None` when the flow turns subsonic.
fn closed_form_chain(mach: f64, normal_mach: f64) -> Option<(f64, [f64; OBLIQUE_SHOCKS])> {
    let gamma = 1.4;
    let mut m = mach;
    let mut recovery = 1.0;
    let mut deflections = [0.0; OBLIQUE_SHOCKS];
    for deflection in deflections.iter_mut() {
        if m <= normal_mach {
            return None;
        }
        let beta = (normal_mach / m).asin();
        let theta = perfect::deflection_angle(gamma, m, beta).ok()?;
        let jump = perfect::normal_shock(gamma, normal_mach).ok()?;
        recovery *= jump.total_pressure_ratio;
        m = jump.mach / (beta - theta).sin();
        *deflection = theta;
        if m <= 1.0 {
            return None;
        }
    }
    let terminal = perfect::normal_shock(gamma, m).ok()?;
    Some((recovery * terminal.total_pressure_ratio, deflections))
}

#[test]
fn calorically_perfect_design_is_the_equal_strength_optimum() {
    let inlet = Inlet::new(
        GasModel::calorically_perfect_jet_a(),
        InletParameters::default(),
    )
    .unwrap();
    let design = inlet.design();
    // Brute-force scan of the normal Mach number, step 1e-5.
    let (mut best_recovery, mut best_mn, mut best_deflections) = (0.0, 0.0, [0.0; 4]);
    for i in 0..=100_000 {
        let normal_mach = 1.0 + 1e-5 * i as f64;
        if let Some((recovery, deflections)) = closed_form_chain(4.0, normal_mach) {
            if recovery > best_recovery {
                (best_recovery, best_mn, best_deflections) = (recovery, normal_mach, deflections);
            }
        }
    }
    println!(
        "gamma 1.4, Mach 4: inlet Mn {:.6} recovery {:.6}; scan Mn {:.5} recovery {:.6}",
        design.normal_mach, design.shock_system.recovery, best_mn, best_recovery
    );
    // The scan's step limits the optimum's abscissa to 1e-5; the recovery is flat there.
    assert!((design.shock_system.recovery - best_recovery).abs() < 1e-8);
    assert!((design.normal_mach - best_mn).abs() < 2e-3);
    for (inlet_deflection, scanned) in design.deflections.iter().zip(best_deflections) {
        assert!(
            (inlet_deflection - scanned).abs() < 2e-4,
            "{inlet_deflection} vs {scanned}"
        );
    }
}

/// Thermally perfect free stream of the default design point (20 km, 216.65 K).
fn design_stream() -> (FlowStation, f64) {
    let air = tbcc::atmosphere::at_geometric_altitude(20_000.0, 0.0).unwrap();
    let gas = GasModel::thermally_perfect_jet_a().air();
    let station = FlowStation::from_static(gas, 1.0, air.pressure, air.temperature, 4.0).unwrap();
    (station, 4.0)
}

/// Oblique shock of upstream normal Mach `normal_mach` by bisection on the deflection.
fn shock_with_normal_mach(
    station: &FlowStation,
    mach: f64,
    normal_mach: f64,
) -> Option<tbcc::gas::ShockSolution> {
    let (mut low, mut high) = (0.0f64, 0.7f64);
    let normal_of = |theta: f64| {
        oblique_shock(station, mach, theta)
            .ok()
            .map(|s| (mach * s.wave_angle.sin(), s))
    };
    for _ in 0..60 {
        let middle = 0.5 * (low + high);
        match normal_of(middle) {
            Some((mn, _)) if mn < normal_mach => low = middle,
            _ => high = middle,
        }
    }
    normal_of(0.5 * (low + high)).map(|(_, s)| s)
}

/// Recovery of the thermally perfect equal-strength chain at `normal_mach`.
fn thermally_perfect_chain(station: &FlowStation, mach: f64, normal_mach: f64) -> Option<f64> {
    let (mut stream, mut m) = (*station, mach);
    for _ in 0..OBLIQUE_SHOCKS {
        if m <= normal_mach {
            return None;
        }
        let shock = shock_with_normal_mach(&stream, m, normal_mach)?;
        stream = shock.downstream;
        m = shock.downstream_static.mach;
        if m <= 1.0 {
            return None;
        }
    }
    let terminal = normal_shock(&stream, m).ok()?;
    Some(terminal.downstream.total_pressure() / station.total_pressure())
}

#[test]
fn thermally_perfect_design_has_equal_normal_mach_and_is_optimal() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    let design = inlet.design();
    let (station, mach) = design_stream();
    // Replay the design deflections through gas::shock: equal normal Mach numbers and
    // the same recovery.
    let (mut stream, mut m, mut recovery) = (station, mach, 1.0);
    for theta in design.deflections {
        let shock = oblique_shock(&stream, m, theta).unwrap();
        assert!(
            (m * shock.wave_angle.sin() - design.normal_mach).abs() < 1e-7,
            "normal Mach {} vs {}",
            m * shock.wave_angle.sin(),
            design.normal_mach
        );
        recovery *= shock.total_pressure_ratio;
        stream = shock.downstream;
        m = shock.downstream_static.mach;
    }
    recovery *= normal_shock(&stream, m).unwrap().total_pressure_ratio;
    assert!((recovery - design.shock_system.recovery).abs() < 1e-9);
    // Independent scan of the normal Mach number, step 0.005 around the optimum.
    let mut best = (0.0, 0.0);
    for i in 0..=80 {
        let normal_mach = 1.3 + 0.005 * i as f64;
        if let Some(r) = thermally_perfect_chain(&station, mach, normal_mach) {
            if r > best.0 {
                best = (r, normal_mach);
            }
        }
    }
    println!(
        "thermally perfect, Mach 4, 20 km: inlet Mn {:.6} recovery {:.6}; scan Mn {:.3} recovery {:.6}; deflections {:?} deg",
        design.normal_mach,
        design.shock_system.recovery,
        best.1,
        best.0,
        design.deflections.map(f64::to_degrees)
    );
    // The inlet's optimum is at least the best scanned point (less the 1e-8 solver noise)
    // and within 1e-4 of it (the recovery varies by ~1e-4 per 0.005 of normal Mach).
    assert!(design.shock_system.recovery >= best.0 - 1e-8);
    assert!(design.shock_system.recovery - best.0 < 1e-4);
    assert!((design.normal_mach - best.1).abs() <= 0.005);
}

#[test]
fn thermally_perfect_and_perfect_gas_designs_agree_within_two_percent() {
    // At the design total temperature of ~910 K gamma falls from 1.40 toward ~1.36.
    // HiTECC (Gamble et al., AIAA-2009-5298) finds the calorically perfect model within
    // 2 % of real gas only at low total temperature: the two designs must agree to that
    // order, and the thermally perfect one is the model's answer (measured: 1.1 %).
    let thermal = Inlet::default_thermally_perfect().unwrap();
    let perfect_gas = Inlet::new(
        GasModel::calorically_perfect_jet_a(),
        InletParameters::default(),
    )
    .unwrap();
    let (a, b) = (
        thermal.design().shock_system.recovery,
        perfect_gas.design().shock_system.recovery,
    );
    println!("design recovery: thermally perfect {a:.5}, calorically perfect {b:.5}");
    assert!((a - b).abs() < 0.02 * b);
}

#[test]
fn shock_on_lip_at_design() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    let flight = tbcc::flight::FlightState::new(4.0, 20_000.0, 0.0).unwrap();
    let solution = inlet
        .solve(&flight, tbcc::inlet::EngineDemand::Critical)
        .unwrap();
    let ratio = solution.mass_flow_ratio.unwrap();
    // All ramp shocks focus on the lip: full capture, to round-off.
    assert!((ratio - 1.0).abs() < 1e-9, "mass-flow ratio {ratio}");
    assert!((solution.shock_recovery - inlet.design().shock_system.recovery).abs() < 1e-12);
}
