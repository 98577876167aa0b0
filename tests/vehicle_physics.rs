//! Tests of the vehicle's physics alone: the winged-cone aerodynamic fits against the
//! published polynomials and their physical range, the inversion for an angle of attack, and
//! the constant-dynamic-pressure altitude.

use tbcc::atmosphere;
use tbcc::vehicle::{aero_coefficients, angle_of_attack_for_lift, constant_q_altitude, DEGREE};

#[test]
fn the_fits_give_the_published_polynomials() {
    // Keshmiri, Colgren & Mirmirani, AIAA 2005-6257, basic winged-cone vehicle: the
    // polynomials evaluated term by term in double precision outside this crate.
    let points = [
        // (Mach, alpha [deg], C_L, C_D)
        (4.0, 4.0, 0.066_244_768, 0.021_972_054_4),
        (0.9, 10.0, 0.121_562_884_6, 0.098_564_130_3),
        (6.0, 2.0, 0.032_703_968, 0.008_790_315_2),
    ];
    for (mach, alpha, lift, drag) in points {
        let c = aero_coefficients(mach, alpha * DEGREE);
        assert!(
            (c.lift - lift).abs() < 1e-10,
            "C_L({mach}, {alpha}) = {}",
            c.lift
        );
        assert!(
            (c.drag - drag).abs() < 1e-10,
            "C_D({mach}, {alpha}) = {}",
            c.drag
        );
    }
}

#[test]
fn the_fits_are_physical_where_they_are_used_and_held_outside() {
    // On Mach 0.3-6 and alpha 0-15 deg: C_D > 0 and not falling with alpha, dC_L/dalpha > 0,
    // and the coefficients inside the ranges declared for aero.CL and aero.CD.
    for i in 0..=114 {
        let mach = 0.3 + 0.05 * f64::from(i);
        let mut previous_drag = 0.0;
        for j in 0..=60 {
            let alpha = 0.25 * f64::from(j) * DEGREE;
            let c = aero_coefficients(mach, alpha);
            assert!(
                c.drag > 0.0 && c.drag <= 0.25,
                "C_D({mach}, {alpha}) = {}",
                c.drag
            );
            assert!((-0.2..=0.4).contains(&c.lift), "C_L({mach}, {alpha})");
            assert!(c.lift_slope > 0.0, "dC_L/dalpha({mach}, {alpha})");
            assert!(
                c.drag >= previous_drag,
                "C_D falls with alpha at Mach {mach}"
            );
            previous_drag = c.drag;
        }
    }
    let alpha = 5.0 * DEGREE;
    assert_eq!(aero_coefficients(0.0, alpha), aero_coefficients(0.3, alpha));
    assert_eq!(aero_coefficients(9.0, alpha), aero_coefficients(6.0, alpha));
    assert_eq!(
        aero_coefficients(2.0, -0.3),
        aero_coefficients(2.0, 0.0),
        "alpha below the fit is held at 0"
    );
    assert_eq!(aero_coefficients(2.0, 0.5), aero_coefficients(2.0, 1.0));
}

#[test]
fn the_angle_of_attack_for_a_lift_coefficient_inverts_the_fit() {
    for mach in [0.3, 0.9, 1.5, 3.0, 4.5, 6.0] {
        for alpha_deg in [0.5, 3.0, 7.0, 11.5] {
            let lift = aero_coefficients(mach, alpha_deg * DEGREE).lift;
            let alpha = angle_of_attack_for_lift(mach, lift, 0.0, 12.0 * DEGREE);
            assert!(
                (alpha / DEGREE - alpha_deg).abs() < 1e-9,
                "Mach {mach}: {} deg for {alpha_deg} deg",
                alpha / DEGREE
            );
        }
        // Out of reach: the nearer limit.
        assert_eq!(angle_of_attack_for_lift(mach, 10.0, 0.0, 0.2), 0.2);
        assert_eq!(angle_of_attack_for_lift(mach, -10.0, 0.01, 0.2), 0.01);
    }
}

#[test]
fn the_constant_q_altitude_has_the_wanted_dynamic_pressure() {
    for delta_isa in [-30.0, 0.0, 25.0] {
        for q in [20_000.0, 50_000.0, 100_000.0] {
            for mach in [0.9, 1.2, 2.0, 3.0, 4.5, 6.0, 10.0] {
                let point = constant_q_altitude(q, mach, delta_isa, 0.0).unwrap();
                let air = atmosphere::at_geometric_altitude(point.altitude, delta_isa).unwrap();
                let velocity = mach * air.speed_of_sound;
                let dynamic_pressure = 0.5 * air.density * velocity * velocity;
                assert!(
                    (dynamic_pressure / q - 1.0).abs() < 1e-9,
                    "q = {q}, Mach {mach}, dISA {delta_isa}: {dynamic_pressure} at {} m",
                    point.altitude
                );
                // Density scale height against a centred difference over +-1 m.
                let density = |h: f64| {
                    atmosphere::at_geometric_altitude(h, delta_isa)
                        .unwrap()
                        .density
                };
                let h = point.altitude;
                let numeric = 2.0 / (density(h - 1.0) / density(h + 1.0)).ln();
                assert!(
                    (point.density_scale_height / numeric - 1.0).abs() < 1e-3,
                    "H_rho at {h} m: {} against {numeric}",
                    point.density_scale_height
                );
            }
        }
    }
    // Below sea-level pressure the path is clamped to the atmosphere's lowest altitude.
    let low = constant_q_altitude(50_000.0, 0.3, 0.0, 0.0).unwrap();
    assert_eq!(low.altitude, atmosphere::GEOMETRIC_ALTITUDE_MIN);
}
