//! Thermally perfect air and combustion products against published gas tables, and the
//! accuracy of the inverses T(h), T(s0).

use tbcc::error::RangeError;
use tbcc::gas::{Fuel, Gas, GasError, GasKind, GasModel};

/// Ideal-gas properties of air, Cengel & Boles, *Thermodynamics: An Engineering
/// Approach*, Table A-17 (after Keenan, Chao & Kaye, *Gas Tables*, 1983):
/// (T K, h kJ/kg, s0 kJ/(kg K)).
const CENGEL_A17: [(f64, f64, f64); 8] = [
    (200.0, 199.97, 1.29559),
    (300.0, 300.19, 1.70203),
    (500.0, 503.02, 2.21952),
    (800.0, 821.95, 2.71787),
    (1000.0, 1046.04, 2.96770),
    (1500.0, 1635.97, 3.44516),
    (2000.0, 2252.1, 3.79783),
    (2200.0, 2503.2, 3.91853),
];

/// Specific heat of air, Cengel & Boles Table A-2(b): (T K, cp kJ/(kg K)).
const CENGEL_A2B: [(f64, f64); 7] = [
    (250.0, 1.003),
    (300.0, 1.005),
    (400.0, 1.013),
    (500.0, 1.029),
    (600.0, 1.051),
    (800.0, 1.099),
    (1000.0, 1.142),
];

#[test]
fn air_cp_matches_cengel_table_a2b() {
    // Tolerance 0.2 %: the table is printed to 4 digits and derives from an older fit.
    let air = Gas::thermally_perfect_air();
    let mut worst: f64 = 0.0;
    for (t, cp_table) in CENGEL_A2B {
        let deviation = air.cp(t).unwrap() / (cp_table * 1e3) - 1.0;
        worst = worst.max(deviation.abs());
        assert!(deviation.abs() < 2e-3, "cp({t}) off by {deviation}");
    }
    println!(
        "largest cp deviation against Cengel A-2(b): {:.3} %",
        worst * 100.0
    );
}

#[test]
fn air_enthalpy_and_entropy_differences_match_cengel_table_a17() {
    // h(T) - h(300 K) within 0.2 % and s0(T) - s0(300 K) within 0.001 kJ/(kg K).
    let air = Gas::thermally_perfect_air();
    let (_, h300, s300) = CENGEL_A17[1];
    let (mut worst_h, mut worst_s): (f64, f64) = (0.0, 0.0);
    for (t, h_table, s_table) in CENGEL_A17 {
        if t == 300.0 {
            continue;
        }
        let dh = (air.enthalpy(t).unwrap() - air.enthalpy(300.0).unwrap()) / 1e3;
        let ds = (air.entropy_function(t).unwrap() - air.entropy_function(300.0).unwrap()) / 1e3;
        let dh_error = dh / (h_table - h300) - 1.0;
        let ds_error = ds - (s_table - s300);
        worst_h = worst_h.max(dh_error.abs());
        worst_s = worst_s.max(ds_error.abs());
        assert!(dh_error.abs() < 2e-3, "h({t}) - h(300) off by {dh_error}");
        assert!(ds_error.abs() < 1e-3, "s0({t}) - s0(300) off by {ds_error}");
    }
    println!(
        "largest deviations against Cengel A-17: h-difference {:.3} %, s0-difference {:.5} kJ/(kg K)",
        worst_h * 100.0,
        worst_s
    );
}

#[test]
fn air_gas_constant_matches_us_standard_atmosphere() {
    // US Standard Atmosphere 1976: M0 = 28.9644 g/mol, R = 287.053 J/(kg K); the
    // normalised four-species composition is within 2e-5 of it.
    let air = Gas::thermally_perfect_air();
    assert!(
        (air.gas_constant() / 287.053 - 1.0).abs() < 2e-5,
        "{}",
        air.gas_constant()
    );
    assert_eq!(air.kind(), GasKind::ThermallyPerfect);
    // Sensible-enthalpy reference.
    assert!(air.enthalpy(298.15).unwrap().abs() < 1e-9);
}

#[test]
fn enthalpy_and_entropy_round_trips_over_the_valid_range() {
    // T -> h -> T and T -> s0 -> T to 1e-12 relative, h -> T -> h to 1e-12 relative
    // (of the enthalpy scale cp T), for air and for stoichiometric products.
    let model = GasModel::thermally_perfect_jet_a();
    let products = model.gas(model.stoichiometric_fuel_air_ratio()).unwrap();
    for gas in [model.air(), products, Gas::calorically_perfect_air()] {
        let mut t = 180.0;
        while t <= 3000.0 {
            let h = gas.enthalpy(t).unwrap();
            let back = gas.temperature_from_enthalpy(h).unwrap();
            assert!((back / t - 1.0).abs() < 1e-12, "T(h({t})) = {back}");
            let again = gas.enthalpy(back).unwrap();
            assert!(
                (again - h).abs() < 1e-12 * gas.cp(t).unwrap() * t,
                "h round trip at {t}"
            );
            let s0 = gas.entropy_function(t).unwrap();
            let back = gas.temperature_from_entropy_function(s0).unwrap();
            assert!((back / t - 1.0).abs() < 1e-12, "T(s0({t})) = {back}");
            t += 7.3;
        }
    }
}

#[test]
fn outside_the_range_is_an_error_naming_the_quantity() {
    let air = Gas::thermally_perfect_air();
    for t in [119.9, 3000.1, f64::NAN, -1.0] {
        match air.cp(t) {
            Err(GasError::OutOfRange(RangeError { min, max, .. })) => {
                assert_eq!((min, max), (120.0, 3000.0))
            }
            other => panic!("cp({t}) gave {other:?}"),
        }
    }
    let too_hot = air.enthalpy(3000.0).unwrap() + 1.0;
    assert!(matches!(
        air.temperature_from_enthalpy(too_hot),
        Err(GasError::OutOfRange(_))
    ));
    let model = GasModel::thermally_perfect_jet_a();
    let rich = model.stoichiometric_fuel_air_ratio() * 1.0001;
    match model.gas(rich) {
        Err(GasError::OutOfRange(RangeError { quantity, max, .. })) => {
            assert_eq!(quantity, "fuel-air ratio");
            assert_eq!(max, model.stoichiometric_fuel_air_ratio());
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn low_temperature_extension_stays_close_to_the_table() {
    // Below 200 K cp is held at cp(200 K); Cengel A-2(b) gives cp(250 K) = 1.003 and
    // the tables are flat to 0.1 % down to 180 K. Check continuity and monotonicity.
    let air = Gas::thermally_perfect_air();
    let cp180 = air.cp(180.0).unwrap();
    assert!((cp180 / 1003.0 - 1.0).abs() < 1e-3);
    assert!(air.enthalpy(180.0).unwrap() < air.enthalpy(199.0).unwrap());
}

#[test]
fn jet_a_stoichiometric_ratio_and_products() {
    // C12H23 in dry air: f_st = 0.0682 (e.g. Mattingly, Elements of Propulsion, 2006,
    // quotes 0.0676-0.068 for kerosene), tolerance 0.0005.
    let fuel = Fuel::JET_A;
    assert!((fuel.stoichiometric_fuel_air_ratio() - 0.0682).abs() < 5e-4);
    // Products are linear blends: R and cp of f = f_st/2 lie between air and f_st.
    let model = GasModel::thermally_perfect(fuel);
    let half = model
        .gas(0.5 * model.stoichiometric_fuel_air_ratio())
        .unwrap();
    let full = model.gas(model.stoichiometric_fuel_air_ratio()).unwrap();
    let air = model.air();
    for t in [300.0, 1000.0, 2000.0] {
        let (a, h, f) = (air.cp(t).unwrap(), half.cp(t).unwrap(), full.cp(t).unwrap());
        assert!(a < h && h < f, "cp ordering at {t}: {a} {h} {f}");
    }
    // Hydrogen-rich fuel carries more water: larger R of the products.
    let methane_like = GasModel::thermally_perfect(Fuel::new(4.0, 50.0e6).unwrap());
    let r_ch4 = methane_like
        .gas(methane_like.stoichiometric_fuel_air_ratio())
        .unwrap()
        .gas_constant();
    assert!(r_ch4 > full.gas_constant());
}

/// The inverses T(h), T(s0) (Halley steps ended at 1e-5, src/gas/thermo.rs) against the
/// polynomials, scanned every 0.01 K over the whole range 120 K to 3000 K for air and for
/// products from lean to stoichiometric: the worst relative error must stay below 1e-12
/// (the bound the inverses are claimed to hold is 1e-9; the estimate is 1e-14).
#[test]
fn inverses_hold_1e_12_over_a_dense_scan_of_the_range() {
    let model = GasModel::thermally_perfect_jet_a();
    let stoichiometric = model.stoichiometric_fuel_air_ratio();
    let mut worst = (0.0_f64, "", 0.0, 0.0);
    for share in [0.0, 0.1, 0.25, 0.5, 0.75, 1.0] {
        let gas = model.gas(share * stoichiometric).unwrap();
        let steps = 288_000;
        for i in 0..=steps {
            let t = 120.0 + 2880.0 * i as f64 / steps as f64;
            let from_h = gas
                .temperature_from_enthalpy(gas.enthalpy(t).unwrap())
                .unwrap();
            let from_s0 = gas
                .temperature_from_entropy_function(gas.entropy_function(t).unwrap())
                .unwrap();
            for (which, back) in [("T(h)", from_h), ("T(s0)", from_s0)] {
                let error = (back / t - 1.0).abs();
                if error > worst.0 {
                    worst = (error, which, share, t);
                }
            }
        }
    }
    println!(
        "worst relative error {:.2e} of {} at {:.2} of stoichiometric, {:.2} K",
        worst.0, worst.1, worst.2, worst.3
    );
    assert!(worst.0 < 1e-12, "{worst:?}");
}
