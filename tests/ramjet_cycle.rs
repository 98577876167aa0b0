//! Ramjet against the textbook non-ideal ramjet cycle (Mattingly, *Elements of
//! Propulsion*, AIAA 2006, ramjet cycle analysis) in a calorically perfect gas (gamma = 1.4,
//! cp = 1004.5 J/(kg K)), each step from closed forms written here: isentropic A/A*,
//! flame-holder loss `K q`, the burner energy balance, the Rayleigh relations of NACA
//! Report 1135 / Anderson (*Modern Compressible Flow*, 3rd ed., 2003, sec. 3.8) and the
//! fully expanded nozzle `V9 = sqrt(2 cp Tt4 (1 - (p0/pt4)^((g-1)/g)))`,
//! `F = (1 + f) W0 V9 - W0 V0`. Plus thermal choking, the equivalence-ratio limits and a
//! thermally perfect sweep behind the inlet.

mod support;

use tbcc::error::RangeError;
use tbcc::flight::FlightState;
use tbcc::gas::perfect;
use tbcc::gas::{FlowBranch, FlowStation, GasModel};
use tbcc::inlet::{EngineDemand, Inlet};
use tbcc::ramjet::{Ramjet, RamjetError, RamjetParameters, STANDARD_GRAVITY};

const GAMMA: f64 = 1.4;
const CP: f64 = 1004.5;
const REFERENCE_TEMPERATURE: f64 = 298.15;

fn gas_constant() -> f64 {
    CP * (GAMMA - 1.0) / GAMMA
}

/// Subsonic Mach number of `flow` (kg/s) at total state (pt, Tt) on `area`, by
/// bisection on the NACA 1135 A/A*.
fn subsonic_mach(flow: f64, pt: f64, tt: f64, area: f64) -> f64 {
    let g = GAMMA;
    let critical_flux = pt
        * (g / (gas_constant() * tt)).sqrt()
        * (2.0 / (g + 1.0)).powf(0.5 * (g + 1.0) / (g - 1.0));
    let target = area * critical_flux / flow;
    let (mut low, mut high) = (1e-6, 1.0);
    for _ in 0..200 {
        let middle = 0.5 * (low + high);
        if perfect::area_ratio(g, middle).unwrap() > target {
            low = middle;
        } else {
            high = middle;
        }
    }
    0.5 * (low + high)
}

#[test]
fn matches_the_textbook_non_ideal_ramjet_cycle() {
    let model = GasModel::calorically_perfect_jet_a();
    let (mach0, t0, p0) = (3.0, 216.65, 5474.89);
    let air = model.air();
    let free = FlowStation::from_static(air, 50.0, p0, t0, mach0).unwrap();
    let v0 = free.static_from_mach(mach0).unwrap().velocity;
    let inlet_recovery = 0.9;
    let entry = free
        .with_total_pressure(inlet_recovery * free.total_pressure())
        .unwrap();
    let tt3 = entry.total_temperature();
    // Combustor sized for entry Mach 0.2.
    let pt3 = 0.98 * entry.total_pressure();
    let area = entry
        .with_total_pressure(pt3)
        .unwrap()
        .static_from_mach(0.2)
        .unwrap()
        .flow_area(50.0)
        .unwrap();
    let mut parameters = RamjetParameters::with_combustor_area(area);
    parameters.nozzle_gross_thrust_coefficient = 1.0;
    parameters.max_nozzle_area_ratio = 100.0;
    let ramjet = Ramjet::new(model, parameters).unwrap();
    let phi = 0.7;
    let solution = ramjet.solve(&entry, v0, p0, phi).unwrap();

    // Closed forms.
    let f = phi * model.stoichiometric_fuel_air_ratio();
    let mach3 = subsonic_mach(50.0, pt3, tt3, area);
    let p3 = pt3 * perfect::pressure_ratio(GAMMA, mach3).unwrap();
    let pt3_holder = pt3 - 1.2 * 0.5 * GAMMA * p3 * mach3 * mach3;
    let lhv = model.fuel().lower_heating_value();
    let tt4 =
        REFERENCE_TEMPERATURE + ((tt3 - REFERENCE_TEMPERATURE) + f * 0.95 * lhv / CP) / (1.0 + f);
    let tt_mixed = REFERENCE_TEMPERATURE + (tt3 - REFERENCE_TEMPERATURE) / (1.0 + f);
    let mach3_mixed = subsonic_mach(50.0 * (1.0 + f), pt3_holder, tt_mixed, area);
    let entry_ratios = perfect::rayleigh(GAMMA, mach3_mixed).unwrap();
    let exit_ratio = entry_ratios.total_temperature_ratio * tt4 / tt_mixed;
    let mach4 = perfect::mach_from_rayleigh_total_temperature_ratio(
        GAMMA,
        exit_ratio,
        FlowBranch::Subsonic,
    )
    .unwrap();
    let pt4 = pt3_holder
        * perfect::rayleigh(GAMMA, mach4)
            .unwrap()
            .total_pressure_ratio
        / entry_ratios.total_pressure_ratio;
    let v9 = (2.0 * CP * tt4 * (1.0 - (p0 / pt4).powf((GAMMA - 1.0) / GAMMA))).sqrt();
    let thrust = (1.0 + f) * 50.0 * v9 - 50.0 * v0;
    let isp = thrust / (f * 50.0 * STANDARD_GRAVITY);
    println!(
        "M3 {:.5}/{mach3:.5}, M4 {:.5}/{mach4:.5}, Tt4 {:.3}/{tt4:.3} K, pt4/pt2 {:.5}/{:.5}, F {:.1}/{thrust:.1} N, Isp {:.1}/{isp:.1} s",
        solution.combustor_entry_static.mach,
        solution.combustor_exit_static.mach,
        solution.combustor_exit.total_temperature(),
        solution.total_pressure_ratio,
        pt4 / entry.total_pressure(),
        solution.net_thrust,
        solution.specific_impulse
    );
    assert!((solution.fuel_air_ratio - f).abs() < 1e-15);
    assert!((solution.combustor_entry_static.mach - mach3).abs() < 1e-9);
    assert!((solution.flame_holder_exit.total_pressure() / pt3_holder - 1.0).abs() < 1e-9);
    assert!((solution.combustor_exit.total_temperature() / tt4 - 1.0).abs() < 1e-9);
    assert!((solution.combustor_exit_static.mach - mach4).abs() < 1e-7);
    assert!((solution.combustor_exit.total_pressure() / pt4 - 1.0).abs() < 1e-8);
    assert!((solution.net_thrust / thrust - 1.0).abs() < 1e-8);
    assert!((solution.specific_impulse / isp - 1.0).abs() < 1e-8);
    assert!(solution.heat_added < solution.choking_heat_addition.unwrap());
}

fn choking_case(phi: f64) -> Result<tbcc::ramjet::RamjetSolution, RamjetError> {
    // Mach 2 at 11 km, combustor sized for entry Mach 0.25: a cool entry chokes when
    // the heat release passes about 1.3 MJ/kg.
    let model = GasModel::calorically_perfect_jet_a();
    let free = FlowStation::from_static(model.air(), 40.0, 22_632.0, 216.65, 2.0).unwrap();
    let v0 = free.static_from_mach(2.0).unwrap().velocity;
    let entry = free
        .with_total_pressure(0.9 * free.total_pressure())
        .unwrap();
    let area = entry
        .with_total_pressure(0.98 * entry.total_pressure())
        .unwrap()
        .static_from_mach(0.25)
        .unwrap()
        .flow_area(40.0)
        .unwrap();
    Ramjet::new(model, RamjetParameters::with_combustor_area(area))
        .unwrap()
        .solve(&entry, v0, 22_632.0, phi)
}

#[test]
fn thermal_choking_is_reported_with_its_limit() {
    let Err(RamjetError::ThermalChoking {
        heat_added,
        choking_heat_addition,
        entry_mach,
    }) = choking_case(1.0)
    else {
        panic!("expected thermal choking at phi = 1");
    };
    assert!(heat_added > choking_heat_addition && entry_mach > 0.25);
    // The largest equivalence ratio that still burns meets the choking limit.
    let (mut burns, mut chokes) = (0.3, 1.0);
    for _ in 0..50 {
        let middle = 0.5 * (burns + chokes);
        if choking_case(middle).is_ok() {
            burns = middle;
        } else {
            chokes = middle;
        }
    }
    let edge = choking_case(burns).unwrap();
    println!(
        "choking equivalence ratio {burns:.6}: exit Mach {:.6}, heat {:.1} of {:.1} J/kg",
        edge.combustor_exit_static.mach,
        edge.heat_added,
        edge.choking_heat_addition.unwrap()
    );
    assert!((edge.heat_added / edge.choking_heat_addition.unwrap() - 1.0).abs() < 1e-6);
    assert!(edge.combustor_exit_static.mach > 0.99);
}

#[test]
fn equivalence_ratio_limits_are_errors() {
    for phi in [0.2, 1.05, f64::NAN] {
        assert!(matches!(
            choking_case(phi),
            Err(RamjetError::OutOfRange(RangeError {
                quantity: "equivalence ratio",
                ..
            }))
        ));
    }
}

#[test]
fn thermally_perfect_ramjet_behind_the_inlet() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    let area = support::ramjet::combustor_area(&inlet);
    let ramjet = Ramjet::new(
        GasModel::thermally_perfect_jet_a(),
        RamjetParameters::with_combustor_area(area),
    )
    .unwrap();
    for i in 0..=25 {
        let mach = 2.5 + 0.1 * i as f64;
        let flight = FlightState::new(mach, 20_000.0, 0.0).unwrap();
        let s = inlet.solve(&flight, EngineDemand::Critical).unwrap();
        let r = ramjet
            .solve(
                &s.engine_face,
                s.free_stream_static.velocity,
                flight.ambient.pressure,
                0.8,
            )
            .unwrap();
        if i % 5 == 0 {
            println!(
                "M {mach:.1}: W {:.1} kg/s, M3 {:.3}, M4 {:.3}, Tt4 {:.0} K, pt4/pt2 {:.3}, F {:.0} N, Isp {:.0} s",
                s.engine_flow,
                r.combustor_entry_static.mach,
                r.combustor_exit_static.mach,
                r.combustor_exit.total_temperature(),
                r.total_pressure_ratio,
                r.net_thrust,
                r.specific_impulse
            );
        }
        assert!(r.net_thrust > 0.0 && r.net_thrust.is_finite());
        // Kerosene ramjets: specific impulse of order 1000-1600 s between Mach 2.5 and 5
        // (order of magnitude of published ramjet cycle results); a sanity band here.
        assert!(
            r.specific_impulse > 600.0 && r.specific_impulse < 2000.0,
            "M {mach}: {}",
            r.specific_impulse
        );
    }
}
