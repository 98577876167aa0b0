//! Conservation across shocks for both gas models, entropy rise, agreement of the
//! thermally and calorically perfect models, duct flows, nozzle regimes and the burner
//! energy balance.

use tbcc::error::RangeError;
use tbcc::gas::duct::{
    fanno_choking_friction, fanno_friction, rayleigh_choking_heat, rayleigh_heat_addition,
};
use tbcc::gas::expansion::{expansion_fan, prandtl_meyer_angle};
use tbcc::gas::shock::{normal_shock, oblique_shock, ShockSolution};
use tbcc::gas::{
    perfect, Burner, FlowStation, Gas, GasError, GasKind, GasModel, Nozzle, NozzleRegime,
};

fn gases() -> [Gas; 2] {
    [Gas::calorically_perfect_air(), Gas::thermally_perfect_air()]
}

/// Free stream at 20 km (US 1976: 5474.9 Pa, 216.65 K) and Mach `mach`.
fn free_stream(gas: Gas, mach: f64) -> FlowStation {
    FlowStation::from_static(gas, 100.0, 5474.9, 216.65, mach).unwrap()
}

/// Mass, normal momentum, energy and tangential velocity across a shock, relative to
/// the upstream fluxes; and the entropy rise s2 - s1 in J/(kg K).
fn residuals(gas: &Gas, shock: &ShockSolution) -> ([f64; 4], f64) {
    let (a, b) = (shock.upstream_static, shock.downstream_static);
    let beta = shock.wave_angle;
    let (u1, u2) = (
        a.velocity * beta.sin(),
        b.velocity * (beta - shock.deflection).sin(),
    );
    let (w1, w2) = (
        a.velocity * beta.cos(),
        b.velocity * (beta - shock.deflection).cos(),
    );
    let mass = (a.density * u1 - b.density * u2) / (a.density * u1);
    let momentum_scale = a.pressure + a.density * u1 * u1;
    let momentum = (momentum_scale - b.pressure - b.density * u2 * u2) / momentum_scale;
    let energy_scale = gas.cp(a.temperature).unwrap() * a.temperature + 0.5 * u1 * u1;
    let energy = (a.enthalpy + 0.5 * u1 * u1 - b.enthalpy - 0.5 * u2 * u2) / energy_scale;
    let tangential = (w1 - w2) / a.velocity;
    let r = gas.gas_constant();
    let entropy = gas.entropy_function(b.temperature).unwrap()
        - gas.entropy_function(a.temperature).unwrap()
        - r * (b.pressure / a.pressure).ln();
    ([mass, momentum, energy, tangential], entropy)
}

#[test]
fn shocks_conserve_mass_momentum_energy_and_raise_entropy() {
    // Conservation to 1e-10 relative for both models; entropy strictly rises; total
    // temperature is unchanged to 1e-10 and total pressure falls.
    for gas in gases() {
        for mach in [1.1, 1.5, 2.0, 3.4, 5.0] {
            let upstream = free_stream(gas, mach);
            let mut shocks = vec![normal_shock(&upstream, mach).unwrap()];
            for theta_deg in [2.0, 8.0, 15.0, 25.0] {
                match oblique_shock(&upstream, mach, f64::to_radians(theta_deg)) {
                    Ok(shock) => shocks.push(shock),
                    Err(GasError::ShockDetached { max_deflection, .. }) => {
                        assert!(max_deflection < f64::to_radians(theta_deg))
                    }
                    Err(other) => panic!("M {mach} theta {theta_deg}: {other}"),
                }
            }
            for shock in &shocks {
                let (r, entropy) = residuals(&gas, shock);
                for residual in r {
                    assert!(
                        residual.abs() < 1e-10,
                        "{:?} M {mach} beta {}: {r:?}",
                        gas.kind(),
                        shock.wave_angle
                    );
                }
                assert!(entropy > 0.0, "entropy change {entropy}");
                let tt_change =
                    shock.downstream.total_temperature() / upstream.total_temperature() - 1.0;
                assert!(tt_change.abs() < 1e-10);
                assert!(shock.total_pressure_ratio < 1.0);
            }
        }
    }
}

#[test]
fn thermally_perfect_oblique_shock_is_detached_beyond_its_maximum() {
    let upstream = free_stream(Gas::thermally_perfect_air(), 2.0);
    let max = tbcc::gas::shock::max_deflection(&upstream, 2.0).unwrap();
    // At 216.65 K air is calorically perfect to 0.1 %: theta_max within 0.05 deg of
    // NACA 1135's 22.97 deg.
    assert!(
        (max.deflection.to_degrees() - 22.97).abs() < 0.05,
        "{}",
        max.deflection.to_degrees()
    );
    match oblique_shock(&upstream, 2.0, max.deflection + 1e-3) {
        Err(GasError::ShockDetached { max_deflection, .. }) => {
            assert!((max_deflection - max.deflection).abs() < 1e-9)
        }
        other => panic!("{other:?}"),
    }
    assert!(oblique_shock(&upstream, 2.0, max.deflection - 1e-3).is_ok());
}

#[test]
fn models_agree_at_low_temperature() {
    // Upstream static 216.65 K: cp of air varies by < 0.2 % up to 320 K, so a Mach 1.5
    // shock (T2 = 286 K) agrees between the models within 0.3 % in every ratio.
    let [cpg, tpg] = gases().map(|gas| normal_shock(&free_stream(gas, 1.5), 1.5).unwrap());
    for (a, b) in [
        (cpg.downstream_static.mach, tpg.downstream_static.mach),
        (
            cpg.downstream_static.pressure,
            tpg.downstream_static.pressure,
        ),
        (
            cpg.downstream_static.temperature,
            tpg.downstream_static.temperature,
        ),
        (cpg.total_pressure_ratio, tpg.total_pressure_ratio),
    ] {
        assert!((a / b - 1.0).abs() < 3e-3, "{a} vs {b}");
    }
    let nu = gases().map(|gas| prandtl_meyer_angle(&free_stream(gas, 1.5), 1.5).unwrap());
    assert!((nu[0] - nu[1]).abs() < 0.05f64.to_radians());
}

#[test]
fn models_differ_as_expected_at_mach_3_4() {
    // Flight at Mach 3.4, 20 km. Cengel A-17 (ideal-gas air): h(216.65 K) = 216.61
    // kJ/kg (interpolated), V^2/2 = 503.2 kJ/kg, so h_t = 719.8 kJ/kg and the table
    // gives Tt = 706.1 K; the calorically perfect gas gives 717.6 K. Tolerance 1 K.
    let [cpg, tpg] = gases().map(|gas| free_stream(gas, 3.4));
    assert!(
        (cpg.total_temperature() - 717.6).abs() < 1.0,
        "{}",
        cpg.total_temperature()
    );
    assert!(
        (tpg.total_temperature() - 706.1).abs() < 1.0,
        "{}",
        tpg.total_temperature()
    );
    // Behind a Mach 3.4 normal shock part of the energy goes into vibration: the
    // thermally perfect gas has the lower T2 and the higher density ratio.
    let [s_cpg, s_tpg] = [cpg, tpg].map(|station| normal_shock(&station, 3.4).unwrap());
    assert!(s_tpg.downstream_static.temperature < s_cpg.downstream_static.temperature);
    let density_ratio = |s: &ShockSolution| s.downstream_static.density / s.upstream_static.density;
    assert!(density_ratio(&s_tpg) > density_ratio(&s_cpg));
    println!(
        "M 3.4 normal shock: T2 {:.2} vs {:.2} K, pt2/pt1 {:.5} vs {:.5} (thermally vs calorically perfect)",
        s_tpg.downstream_static.temperature,
        s_cpg.downstream_static.temperature,
        s_tpg.total_pressure_ratio,
        s_cpg.total_pressure_ratio
    );
}

#[test]
fn expansion_fan_keeps_total_pressure() {
    // Expansion is isentropic: turning a Mach 2 stream by 10 deg gives nu = 36.38 deg,
    // Mach 2.385 (NACA 1135 Table I, gamma 1.4), tolerance 0.002.
    let upstream = free_stream(Gas::calorically_perfect_air(), 2.0);
    let after = expansion_fan(&upstream, 2.0, 10f64.to_radians()).unwrap();
    assert!((after.mach - 2.385).abs() < 2e-3, "{}", after.mach);
    let tpg = free_stream(Gas::thermally_perfect_air(), 2.0);
    let after_tpg = expansion_fan(&tpg, 2.0, 10f64.to_radians()).unwrap();
    let nu = prandtl_meyer_angle(&tpg, after_tpg.mach).unwrap()
        - prandtl_meyer_angle(&tpg, 2.0).unwrap();
    assert!((nu - 10f64.to_radians()).abs() < 1e-9);
}

#[test]
fn rayleigh_and_fanno_solvers_reproduce_the_closed_forms() {
    // The conservation-equation solvers run on the calorically perfect gas must give
    // the closed-form Rayleigh and Fanno functions to 1e-9 relative.
    let gas = Gas::calorically_perfect_air();
    let inlet = FlowStation::from_total_temperature(gas, 10.0, 2e5, 800.0).unwrap();
    let cp = 1004.5;
    for mach in [0.3, 0.7, 1.5, 2.5] {
        let r = perfect::rayleigh(1.4, mach).unwrap();
        let choking = rayleigh_choking_heat(&inlet, mach).unwrap();
        let expected = cp * 800.0 * (1.0 / r.total_temperature_ratio - 1.0);
        assert!(
            (choking / expected - 1.0).abs() < 1e-9,
            "M {mach}: {choking} vs {expected}"
        );
        let half = rayleigh_heat_addition(&inlet, mach, 0.5 * choking).unwrap();
        let ratio = r.total_temperature_ratio * half.exit.total_temperature() / 800.0;
        let branch = if mach < 1.0 {
            tbcc::gas::FlowBranch::Subsonic
        } else {
            tbcc::gas::FlowBranch::Supersonic
        };
        let exit_mach =
            perfect::mach_from_rayleigh_total_temperature_ratio(1.4, ratio, branch).unwrap();
        assert!((half.exit_static.mach / exit_mach - 1.0).abs() < 1e-9);
        assert!(matches!(
            rayleigh_heat_addition(&inlet, mach, 1.01 * choking),
            Err(GasError::ThermalChoking { .. })
        ));

        let f = perfect::fanno(1.4, mach).unwrap();
        let friction = fanno_choking_friction(&inlet, mach).unwrap();
        assert!(
            (friction / f.friction_parameter - 1.0).abs() < 1e-9,
            "M {mach}: {friction}"
        );
        let exit = fanno_friction(&inlet, mach, 0.5 * friction).unwrap();
        let exit_mach = perfect::mach_from_fanno_friction(1.4, 0.5 * friction, branch).unwrap();
        assert!((exit.exit_static.mach / exit_mach - 1.0).abs() < 1e-9);
        assert!(matches!(
            fanno_friction(&inlet, mach, 1.01 * friction),
            Err(GasError::FrictionChoking { .. })
        ));
    }
    // Thermally perfect: heat addition conserves mass and impulse exactly.
    let hot = FlowStation::from_total_temperature(Gas::thermally_perfect_air(), 10.0, 2e5, 900.0)
        .unwrap();
    let heated = rayleigh_heat_addition(&hot, 0.3, 4e5).unwrap();
    let (a, b) = (heated.inlet_static, heated.exit_static);
    assert!((a.mass_flux / b.mass_flux - 1.0).abs() < 1e-12);
    let impulse = |s: tbcc::gas::StaticState| s.pressure + s.mass_flux * s.velocity;
    assert!((impulse(a) / impulse(b) - 1.0).abs() < 1e-12);
    assert!((heated.exit.total_enthalpy() - hot.total_enthalpy() - 4e5).abs() < 1e-6);
}

/// Subsonic Mach of area ratio `area` by bisection on the closed form.
fn subsonic_mach(area: f64) -> f64 {
    let (mut lo, mut hi) = (1e-6, 1.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if perfect::area_ratio(1.4, mid).unwrap() > area {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn nozzle_regimes_thrust_and_shock_position() {
    // Calorically perfect, A9/A8 = 1.6875 (design Mach 2, NACA 1135), pt = 3e5 Pa,
    // Tt = 900 K. Choked flux pt sqrt(gamma/(R Tt)) (2/(gamma+1))^3, tolerance 1e-9.
    let gas = Gas::calorically_perfect_air();
    let inlet = FlowStation::from_total_temperature(gas, 50.0, 3e5, 900.0).unwrap();
    let nozzle = Nozzle::new(0.1, 0.16875, 0.98).unwrap();
    let r = gas.gas_constant();
    let flux = 3e5 * (1.4 / (r * 900.0)).sqrt() * (2.0f64 / 2.4).powf(3.0);
    let pe_design = 3e5 * perfect::pressure_ratio(1.4, 2.0).unwrap();
    let design = nozzle.solve(&inlet, pe_design).unwrap();
    assert_eq!(design.regime, NozzleRegime::Design);
    assert!((design.mass_flow / (flux * 0.1) - 1.0).abs() < 1e-9);
    assert!((design.exit.mach - 2.0).abs() < 1e-9);
    assert!((design.gross_thrust / design.ideal_gross_thrust - 0.98).abs() < 1e-15);
    // Thrust coefficient at design (1-D, gamma 1.4, eps 1.6875): W V9/(pt A8).
    let v9 = 2.0 * (1.4 * r * 900.0 * perfect::temperature_ratio(1.4, 2.0).unwrap()).sqrt();
    assert!((design.thrust_coefficient - flux * v9 / 3e5).abs() < 1e-9);
    assert_eq!(
        nozzle.solve(&inlet, 0.5 * pe_design).unwrap().regime,
        NozzleRegime::UnderExpanded
    );
    assert_eq!(
        nozzle.solve(&inlet, 1.5 * pe_design).unwrap().regime,
        NozzleRegime::OverExpanded
    );

    // Shock at As/A8 = 1.3: Ms from the supersonic A/A*, pt ratio from the normal shock,
    // subsonic exit at A9/A2* = 1.6875 * pt2/pt1. Shock position to 1e-8.
    let mut lo = 1.0;
    let mut hi = 3.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if perfect::area_ratio(1.4, mid).unwrap() < 1.3 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let shock = perfect::normal_shock(1.4, 0.5 * (lo + hi)).unwrap();
    let exit_mach = subsonic_mach(1.6875 * shock.total_pressure_ratio);
    let pb = 3e5 * shock.total_pressure_ratio * perfect::pressure_ratio(1.4, exit_mach).unwrap();
    let with_shock = nozzle.solve(&inlet, pb).unwrap();
    assert_eq!(with_shock.regime, NozzleRegime::ShockInDivergent);
    assert!(
        (with_shock.shock_area_ratio.unwrap() - 1.3).abs() < 1e-8,
        "{:?}",
        with_shock.shock_area_ratio
    );
    assert!((with_shock.exit.pressure / pb - 1.0).abs() < 1e-9);

    // Unchoked: back pressure above the subsonic-exit pressure of A9/A8.
    let p_sub = 3e5 * perfect::pressure_ratio(1.4, subsonic_mach(1.6875)).unwrap();
    let unchoked = nozzle.solve(&inlet, 0.5 * (p_sub + 3e5)).unwrap();
    assert_eq!(unchoked.regime, NozzleRegime::Unchoked);
    assert!(!unchoked.choked && unchoked.mass_flow < flux * 0.1);
    assert!(unchoked.throat.mach < 1.0);

    // Thermally perfect nozzle at 1800 K: same regimes, lower exit velocity ratio.
    let hot = FlowStation::from_total_temperature(Gas::thermally_perfect_air(), 50.0, 3e5, 1800.0)
        .unwrap();
    let solution = nozzle.solve(&hot, 1e4).unwrap();
    assert_eq!(solution.regime, NozzleRegime::UnderExpanded);
    assert!(solution.exit.mach > 1.9 && solution.exit.mach < 2.1);
}

#[test]
fn burner_energy_balance_both_ways() {
    // Energy conserved to 1e-12 relative; fuel-for-temperature and temperature-for-fuel
    // are inverse; calorically perfect closed form (1+f) cp (T4 - T0) = cp (T3 - T0) + eta f LHV.
    for model in [
        GasModel::thermally_perfect_jet_a(),
        GasModel::calorically_perfect_jet_a(),
    ] {
        let inlet = FlowStation::from_total_temperature(model.air(), 100.0, 3e6, 850.0).unwrap();
        let burner = Burner::new(0.995).unwrap();
        let solution = burner
            .fuel_for_exit_temperature(&model, &inlet, 1800.0)
            .unwrap();
        let exit = burner
            .exit_for_fuel_flow(&model, &inlet, solution.fuel_flow)
            .unwrap();
        assert!(
            (exit.total_temperature() - 1800.0).abs() < 1e-9,
            "{}",
            exit.total_temperature()
        );
        let energy_in =
            inlet.mass_flow() * inlet.total_enthalpy() + solution.fuel_flow * 0.995 * 43.2e6;
        let energy_out = exit.mass_flow() * exit.total_enthalpy();
        assert!((energy_in / energy_out - 1.0).abs() < 1e-12);
        // Afterburner on the vitiated stream up to 2100 K, still lean.
        let reheat = burner
            .fuel_for_exit_temperature(&model, &exit, 2100.0)
            .unwrap();
        assert!(reheat.exit.fuel_air_ratio() > exit.fuel_air_ratio());
        assert!(reheat.exit.fuel_air_ratio() <= model.stoichiometric_fuel_air_ratio());
        // A target beyond stoichiometric is an error (the calorically perfect gas
        // reaches 3580 K at stoichiometric from 850 K, hence its higher target).
        let beyond = if model.air().kind() == GasKind::ThermallyPerfect {
            2990.0
        } else {
            4000.0
        };
        assert!(matches!(
            burner.fuel_for_exit_temperature(&model, &inlet, beyond),
            Err(GasError::OutOfRange(_))
        ));
    }
    let model = GasModel::calorically_perfect_jet_a();
    let inlet = FlowStation::from_total_temperature(model.air(), 100.0, 3e6, 850.0).unwrap();
    let exit = Burner::new(1.0)
        .unwrap()
        .exit_for_fuel_flow(&model, &inlet, 2.0)
        .unwrap();
    let f = 0.02;
    let t4 = 298.15 + (1004.5 * (850.0 - 298.15) + f * 43.2e6) / ((1.0 + f) * 1004.5);
    assert!((exit.total_temperature() - t4).abs() < 1e-9);
}

#[test]
fn rayleigh_heat_addition_solves_within_the_gas_range_at_low_entry_mach() {
    // Tt 1000 K, entry Mach 0.1, 1.2 MJ/kg: the line's sonic point lies far above
    // 3000 K (T*/T = 17.9 at Mach 0.1 for gamma 1.4, Anderson 2003 table A.3), yet the
    // exit (about 2100 K) is well inside the range and must be solved.
    let gas = tbcc::gas::GasModel::thermally_perfect_jet_a()
        .gas(0.03)
        .unwrap();
    let inlet = FlowStation::from_total_temperature(gas, 20.0, 3e5, 1000.0).unwrap();
    let heated = rayleigh_heat_addition(&inlet, 0.1, 1.2e6).unwrap();
    let (a, b) = (heated.inlet_static, heated.exit_static);
    // Mass, impulse and energy conserved to round-off (1e-12 relative, 1e-6 J/kg).
    assert!((a.mass_flux / b.mass_flux - 1.0).abs() < 1e-12);
    let impulse = |s: tbcc::gas::StaticState| s.pressure + s.mass_flux * s.velocity;
    assert!((impulse(a) / impulse(b) - 1.0).abs() < 1e-12);
    assert!((heated.exit.total_enthalpy() - inlet.total_enthalpy() - 1.2e6).abs() < 1e-6);
    assert!(b.mach > 0.1 && b.mach < 0.3, "exit Mach {}", b.mach);
    assert!(b.temperature > 1800.0 && b.temperature < 2500.0);
    // Continuous in the entry Mach number across the old failure threshold.
    let nearby = rayleigh_heat_addition(&inlet, 0.1001, 1.2e6).unwrap();
    assert!((nearby.exit.total_temperature() / heated.exit.total_temperature() - 1.0).abs() < 1e-9);
    // No choking heat is defined within the range; too much heat is out of the gas
    // range, not thermal choking.
    assert!(matches!(
        rayleigh_choking_heat(&inlet, 0.1),
        Err(GasError::OutOfRange(_))
    ));
    match rayleigh_heat_addition(&inlet, 0.1, 5e6) {
        Err(GasError::OutOfRange(RangeError { max, .. })) => {
            // The largest heat the range holds is solvable; its exit total temperature
            // is the range top.
            let top = rayleigh_heat_addition(&inlet, 0.1, max * (1.0 - 1e-12)).unwrap();
            assert!((top.exit.total_temperature() / 3000.0 - 1.0).abs() < 1e-9);
        }
        other => panic!("expected OutOfRange, got {other:?}"),
    }
    // Where Mach 1 is within the range, choking is still reported as choking.
    let choking = rayleigh_choking_heat(&inlet, 0.3).unwrap();
    assert!(matches!(
        rayleigh_heat_addition(&inlet, 0.3, 1.001 * choking),
        Err(GasError::ThermalChoking { .. })
    ));
    assert!(rayleigh_heat_addition(&inlet, 0.3, 0.999 * choking).is_ok());
}

/// A weak normal shock (normal Mach number 1 + 1e-k, as where a nozzle's shock stands
/// just past its throat) converges in hot products as in air, and its total-pressure
/// ratio tends to 1 from below as the shock vanishes.
#[test]
fn weak_normal_shocks_converge_and_vanish() {
    let model = GasModel::thermally_perfect_jet_a();
    for (fuel_air_ratio, total_temperature) in [(0.0, 300.0), (0.03, 1200.0), (0.06, 2200.0)] {
        let gas = model.gas(fuel_air_ratio).unwrap();
        let upstream =
            FlowStation::from_total_temperature(gas, 10.0, 2e5, total_temperature).unwrap();
        let mut previous = 0.0;
        for k in 1..=15 {
            let mach = 1.0 + 10f64.powi(-k);
            let shock = normal_shock(&upstream, mach)
                .unwrap_or_else(|e| panic!("f {fuel_air_ratio}, Mach 1 + 1e-{k}: {e}"));
            let recovery = shock.downstream.total_pressure() / upstream.total_pressure();
            assert!(
                recovery <= 1.0 + 1e-12 && recovery >= previous - 1e-12,
                "f {fuel_air_ratio}, Mach 1 + 1e-{k}: recovery {recovery} after {previous}"
            );
            previous = recovery;
        }
    }
}
