//! Calorically perfect relations (gamma = 1.4) against the tables of NACA Report 1135,
//! *Equations, Tables, and Charts for Compressible Flow* (Ames Research Staff, 1953),
//! and the Rayleigh/Fanno tables of Anderson, *Modern Compressible Flow*, 3rd ed.
//! (2003), appendices. Tolerances are the tables' printed rounding (half a unit of
//! the last printed digit, rounded up), stated per test as relative or absolute.

use tbcc::gas::expansion::{mach_from_prandtl_meyer_angle, prandtl_meyer_angle};
use tbcc::gas::shock::{max_deflection, normal_shock, oblique_shock};
use tbcc::gas::{perfect, FlowBranch, FlowStation, Gas, GasError};

const GAMMA: f64 = 1.4;

fn relative(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// NACA 1135 Table I: (M, p/pt, T/Tt, A/A*), five significant figures.
const ISENTROPIC: [(f64, f64, f64, f64); 6] = [
    (0.5, 0.84302, 0.95238, 1.3398),
    (1.0, 0.52828, 0.83333, 1.0000),
    (1.5, 0.27240, 0.68966, 1.1762),
    (2.0, 0.12780, 0.55556, 1.6875),
    (3.0, 0.027224, 0.35714, 4.2346),
    (5.0, 0.0018900, 0.16667, 25.000),
];

#[test]
fn isentropic_ratios_match_naca_1135_table_i() {
    // Relative tolerance 5e-5 (five printed figures); both the closed forms and the
    // station solver of the calorically perfect gas.
    let station =
        FlowStation::from_total_temperature(Gas::calorically_perfect_air(), 1.0, 1e5, 3000.0)
            .unwrap();
    let mut worst: f64 = 0.0;
    for (mach, p, t, area) in ISENTROPIC {
        let closed = [
            perfect::pressure_ratio(GAMMA, mach).unwrap(),
            perfect::temperature_ratio(GAMMA, mach).unwrap(),
            perfect::area_ratio(GAMMA, mach).unwrap(),
        ];
        let state = station.static_from_mach(mach).unwrap();
        let solved = [
            state.pressure / 1e5,
            state.temperature / 3000.0,
            station.area_ratio(mach).unwrap(),
        ];
        for (value, table) in closed
            .iter()
            .chain(solved.iter())
            .zip([p, t, area, p, t, area])
        {
            worst = worst.max(relative(*value, table));
            assert!(
                relative(*value, table) < 5e-5,
                "M {mach}: {value} vs {table}"
            );
        }
        // Area -> Mach on the right branch.
        if mach != 1.0 {
            let branch = if mach < 1.0 {
                FlowBranch::Subsonic
            } else {
                FlowBranch::Supersonic
            };
            let w = station.with_mass_flow(2.0).unwrap();
            let back = w
                .static_from_area(area * w.choked_area().unwrap(), branch)
                .unwrap();
            assert!(
                relative(back.mach, mach) < 5e-5,
                "M from A/A*: {} vs {mach}",
                back.mach
            );
        }
    }
    println!("largest isentropic deviation against NACA 1135 Table I: {worst:.2e}");
}

/// NACA 1135 Table II: (M1, M2, p2/p1, T2/T1, rho2/rho1, pt2/pt1).
const NORMAL_SHOCK: [(f64, f64, f64, f64, f64, f64); 4] = [
    (1.5, 0.70109, 2.4583, 1.3202, 1.8621, 0.92978),
    (2.0, 0.57735, 4.5000, 1.6875, 2.6667, 0.72087),
    (3.0, 0.47519, 10.333, 2.6790, 3.8571, 0.32834),
    (5.0, 0.41523, 29.000, 5.8000, 5.0000, 0.061716),
];

#[test]
fn normal_shock_matches_naca_1135_table_ii() {
    // Relative tolerance 5e-5 (five printed figures), closed forms and station level.
    let free_stream = |mach| {
        FlowStation::from_static(Gas::calorically_perfect_air(), 1.0, 1e4, 220.0, mach).unwrap()
    };
    let mut worst: f64 = 0.0;
    for (m1, m2, p, t, rho, pt) in NORMAL_SHOCK {
        let r = perfect::normal_shock(GAMMA, m1).unwrap();
        let shock = normal_shock(&free_stream(m1), m1).unwrap();
        let station = [
            shock.downstream_static.mach,
            shock.downstream_static.pressure / shock.upstream_static.pressure,
            shock.downstream_static.temperature / shock.upstream_static.temperature,
            shock.downstream_static.density / shock.upstream_static.density,
            shock.total_pressure_ratio,
        ];
        let closed = [
            r.mach,
            r.pressure_ratio,
            r.temperature_ratio,
            r.density_ratio,
            r.total_pressure_ratio,
        ];
        for (value, table) in closed
            .iter()
            .chain(station.iter())
            .zip([m2, p, t, rho, pt, m2, p, t, rho, pt])
        {
            worst = worst.max(relative(*value, table));
            assert!(
                relative(*value, table) < 5e-5,
                "M1 {m1}: {value} vs {table}"
            );
        }
    }
    println!("largest normal-shock deviation against NACA 1135 Table II: {worst:.2e}");
}

#[test]
fn oblique_shock_matches_naca_1135_charts() {
    // NACA 1135 Charts 1-2 / Table of oblique shocks (gamma 1.4): M1 = 2, theta = 10 deg:
    // weak beta = 39.31 deg, M2 = 1.640; theta_max(M1 = 2) = 22.97 deg at beta 64.67 deg;
    // M1 = 3, theta = 20 deg: beta = 37.76 deg. Tolerances: 0.01 deg on angles, 0.001 on M2.
    let station =
        FlowStation::from_static(Gas::calorically_perfect_air(), 1.0, 1e4, 220.0, 2.0).unwrap();
    let beta = perfect::oblique_shock_wave_angle(GAMMA, 2.0, 10f64.to_radians()).unwrap();
    assert!(
        (beta.to_degrees() - 39.31).abs() < 0.01,
        "{}",
        beta.to_degrees()
    );
    let shock = oblique_shock(&station, 2.0, 10f64.to_radians()).unwrap();
    assert!((shock.wave_angle.to_degrees() - 39.31).abs() < 0.01);
    assert!(
        (shock.downstream_static.mach - 1.640).abs() < 1e-3,
        "{}",
        shock.downstream_static.mach
    );
    let (theta_max, beta_max) = perfect::max_deflection(GAMMA, 2.0).unwrap();
    assert!(
        (theta_max.to_degrees() - 22.97).abs() < 0.01,
        "{}",
        theta_max.to_degrees()
    );
    assert!(
        (beta_max.to_degrees() - 64.67).abs() < 0.01,
        "{}",
        beta_max.to_degrees()
    );
    let max = max_deflection(&station, 2.0).unwrap();
    assert_eq!(max.deflection, theta_max);
    let beta3 = perfect::oblique_shock_wave_angle(GAMMA, 3.0, 20f64.to_radians()).unwrap();
    assert!(
        (beta3.to_degrees() - 37.76).abs() < 0.01,
        "{}",
        beta3.to_degrees()
    );
    // Consistency: the wave angle reproduces the deflection to round-off.
    let theta = perfect::deflection_angle(GAMMA, 3.0, beta3).unwrap();
    assert!((theta - 20f64.to_radians()).abs() < 1e-12);
    // Detachment is an error carrying the maximum deflection.
    match oblique_shock(&station, 2.0, 23f64.to_radians()) {
        Err(GasError::ShockDetached { max_deflection, .. }) => {
            assert_eq!(max_deflection, theta_max)
        }
        other => panic!("expected detachment, got {other:?}"),
    }
}

#[test]
fn prandtl_meyer_matches_naca_1135_table_i() {
    // NACA 1135 Table I, nu in degrees to 0.001 deg (printed to three decimals):
    // nu(1.5) = 11.905, nu(2) = 26.380, nu(3) = 49.757, nu(5) = 76.920.
    let station =
        FlowStation::from_total_temperature(Gas::calorically_perfect_air(), 1.0, 1e5, 3000.0)
            .unwrap();
    for (mach, nu_deg) in [(1.5, 11.905), (2.0, 26.380), (3.0, 49.757), (5.0, 76.920)] {
        let nu = prandtl_meyer_angle(&station, mach).unwrap();
        assert!(
            (nu.to_degrees() - nu_deg).abs() < 1e-3,
            "nu({mach}) = {}",
            nu.to_degrees()
        );
        let back = mach_from_prandtl_meyer_angle(&station, nu).unwrap();
        assert!(relative(back, mach) < 1e-10);
    }
}

#[test]
fn rayleigh_and_fanno_match_anderson_tables() {
    // Anderson, Modern Compressible Flow, 3rd ed., appendix tables (gamma 1.4), five
    // figures: relative tolerance 5e-5.
    // Rayleigh (M, Tt/Tt*, p/p*, T/T*, pt/pt*).
    for (mach, tt, p, t, pt) in [
        (0.5, 0.69136, 1.7778, 0.79012, 1.1141),
        (2.0, 0.79339, 0.36364, 0.52893, 1.5031),
    ] {
        let r = perfect::rayleigh(GAMMA, mach).unwrap();
        for (value, table) in [
            (r.total_temperature_ratio, tt),
            (r.pressure_ratio, p),
            (r.temperature_ratio, t),
            (r.total_pressure_ratio, pt),
        ] {
            assert!(
                relative(value, table) < 5e-5,
                "Rayleigh M {mach}: {value} vs {table}"
            );
        }
        let branch = if mach < 1.0 {
            FlowBranch::Subsonic
        } else {
            FlowBranch::Supersonic
        };
        let back = perfect::mach_from_rayleigh_total_temperature_ratio(
            GAMMA,
            r.total_temperature_ratio,
            branch,
        )
        .unwrap();
        assert!(relative(back, mach) < 1e-12);
    }
    // Fanno (M, 4fL*/D, p/p*, T/T*, pt/pt*).
    for (mach, friction, p, t, pt) in [
        (0.5, 1.0691, 2.1381, 1.1429, 1.3398),
        (2.0, 0.30499, 0.40825, 0.66667, 1.6875),
    ] {
        let f = perfect::fanno(GAMMA, mach).unwrap();
        for (value, table) in [
            (f.friction_parameter, friction),
            (f.pressure_ratio, p),
            (f.temperature_ratio, t),
            (f.total_pressure_ratio, pt),
        ] {
            assert!(
                relative(value, table) < 5e-5,
                "Fanno M {mach}: {value} vs {table}"
            );
        }
        let branch = if mach < 1.0 {
            FlowBranch::Subsonic
        } else {
            FlowBranch::Supersonic
        };
        let back = perfect::mach_from_fanno_friction(GAMMA, f.friction_parameter, branch).unwrap();
        assert!(relative(back, mach) < 1e-10);
    }
}

/// A Mach number below 1 by round-off only (flight at Mach 1 carried through the station
/// relations: 1 - 2e-16 was met decelerating through Mach 1) is the sonic limit of every
/// supersonic relation; a real subsonic value is still refused.
#[test]
fn supersonic_relations_take_sonic_round_off_as_mach_1() {
    let below = 1.0 - 2.0 * f64::EPSILON;
    let at_one = perfect::normal_shock(GAMMA, 1.0).unwrap();
    let near = perfect::normal_shock(GAMMA, below).unwrap();
    assert_eq!(near.total_pressure_ratio, at_one.total_pressure_ratio);
    assert_eq!(
        perfect::max_deflection(GAMMA, below).unwrap(),
        perfect::max_deflection(GAMMA, 1.0).unwrap()
    );
    assert_eq!(perfect::prandtl_meyer_angle(GAMMA, below).unwrap(), 0.0);
    assert!(perfect::deflection_angle(GAMMA, below, std::f64::consts::FRAC_PI_2).is_ok());
    for refused in [0.999, 1.0 - 1e-9] {
        assert!(matches!(
            perfect::normal_shock(GAMMA, refused),
            Err(GasError::OutOfRange(_))
        ));
    }
}
