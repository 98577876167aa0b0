//! The TBCC turbine leg (`tbcc_turbofan.json`, issue 12) along the 30, 50 and 70 kPa
//! constant dynamic-pressure paths from take-off to Mach 3.6, throttle idle to maximum,
//! reheat off and at maximum: every point converges with N1, N2 and Tt4 held at or below
//! their limits by the limiter (a limit reached is a lower Tt4, not a failure), finite
//! performance, positive airflow and fuel flow. Prints every point and the worst case.

use tbcc::resources;
use tbcc::turbofan::paths::{constant_q_flight, TBCC_PATH_DYNAMIC_PRESSURES_PA};
use tbcc::turbofan::{EngineDefinition, PowerSetting, Turbofan};

const MACH_STEP: f64 = 0.1;
const MAX_MACH: f64 = 3.6;

#[test]
fn constant_q_paths_converge_with_limits_held() {
    let definition = EngineDefinition::from_json_path(
        resources::repository().join("engines/tbcc_turbofan.json"),
    )
    .unwrap();
    let engine = Turbofan::design(definition).unwrap();
    let limits = engine.definition().limits;
    let mut failures = Vec::new();
    let (mut points, mut held, mut held_by_convergence) = (0, 0, 0);
    let mut worst_fraction = (0.0_f64, String::new());
    let mut hottest_fan_face = (0.0_f64, String::new());
    for q in TBCC_PATH_DYNAMIC_PRESSURES_PA {
        for afterburner in [0.0, 1.0] {
            for throttle in [0.0, 0.5, 1.0] {
                let mut solver = engine.off_design_solver();
                let steps = (MAX_MACH / MACH_STEP).round() as usize;
                for step in 0..=steps {
                    let mach = step as f64 * MACH_STEP;
                    let flight = constant_q_flight(q, mach).unwrap();
                    let altitude_m = flight.altitude_m;
                    let setting = PowerSetting {
                        throttle,
                        afterburner,
                    };
                    let label = format!(
                        "q {:.0} kPa M {mach:.1} h {altitude_m:.0} m throttle {throttle} ab {afterburner}",
                        q / 1000.0
                    );
                    points += 1;
                    match engine.solve_held(&mut solver, flight, setting) {
                        Ok(result) => {
                            let p = result.solution.performance;
                            let json = serde_json::to_value(p).unwrap();
                            for (key, value) in json.as_object().unwrap() {
                                assert!(
                                    value.is_null() || value.as_f64().unwrap().is_finite(),
                                    "{key} = {value} at {label}"
                                );
                            }
                            let fraction = engine.limit_fraction(&result.solution);
                            if result.limited {
                                held += 1;
                                // Held below every named limit: the demand did not
                                // converge (a map edge), so the limiter backed off.
                                if fraction < 0.999 {
                                    held_by_convergence += 1;
                                }
                            }
                            println!(
                                "{label}: Fn {:.0} N, TSFC {:.3e}, Tt2 {:.0} K, Tt4 {:.0} (asked {:.0}) K, N1 {:.1} %, N2 {:.1} %, limit fraction {fraction:.4}",
                                p.net_thrust_n,
                                p.tsfc_kg_n_s.unwrap_or(f64::NAN),
                                p.tt2_k,
                                p.tt4_k,
                                result.demanded_tt4_k,
                                100.0 * p.n1_rpm / engine.definition().spools.low_pressure.design_speed_rpm,
                                100.0 * p.n2_rpm / engine.definition().spools.high_pressure.design_speed_rpm,
                            );
                            if !(p.airflow_kg_s > 0.0 && p.fuel_flow_kg_s > 0.0) {
                                failures
                                    .push(format!("{label}: airflow or fuel flow not positive"));
                            }
                            if fraction > 1.0 {
                                failures.push(format!("{label}: limit fraction {fraction}"));
                            }
                            if fraction > worst_fraction.0 {
                                worst_fraction = (fraction, label.clone());
                            }
                            if p.tt2_k > hottest_fan_face.0 {
                                hottest_fan_face = (p.tt2_k, label.clone());
                            }
                        }
                        Err(error) => {
                            println!("{label}: {error}");
                            failures.push(format!("{label}: {error}"));
                        }
                    }
                }
            }
        }
    }
    println!(
        "{points} points, {held} held by a limit ({held_by_convergence} of them below N1, N2 and Tt4 limits: the demand did not converge), {} failed; highest limit fraction {:.4} at {}; hottest fan face {:.0} K (limit {:.0} K) at {}",
        failures.len(),
        worst_fraction.0,
        worst_fraction.1,
        hottest_fan_face.0,
        limits.max_tt2_k,
        hottest_fan_face.1
    );
    assert!(hottest_fan_face.0 <= limits.max_tt2_k);
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Mach 0-3.6 x altitude 0-25 km at maximum dry and maximum reheat, the limits held:
/// prints a map per setting (`.` converged with every named limit held, `c` held below
/// them because the demand did not converge, `T` Tt2 above its limit, `x` no solution)
/// for the envelope drawn in docs/turbofan.md. Every solution is finite.
#[test]
fn mach_altitude_map_of_named_limits() {
    let definition = EngineDefinition::from_json_path(
        resources::repository().join("engines/tbcc_turbofan.json"),
    )
    .unwrap();
    let engine = Turbofan::design(definition).unwrap();
    let max_tt2 = engine.definition().limits.max_tt2_k;
    for afterburner in [0.0, 1.0] {
        println!(
            "throttle 1, afterburner {afterburner}: rows altitude km, columns Mach 0.0..3.6 by 0.2"
        );
        for altitude_km in (0..=25).rev().step_by(5) {
            let mut solver = engine.off_design_solver();
            let mut row = String::new();
            for step in 0..=18 {
                let flight = tbcc::turbofan::definition::FlightCondition {
                    mach: f64::from(step) * 0.2,
                    altitude_m: f64::from(altitude_km) * 1000.0,
                    altitude_kind: tbcc::turbofan::definition::AltitudeKind::Geometric,
                    temperature_offset_k: 0.0,
                };
                let setting = PowerSetting {
                    throttle: 1.0,
                    afterburner,
                };
                row.push(match engine.solve_held(&mut solver, flight, setting) {
                    Ok(held) => {
                        let p = held.solution.performance;
                        assert!(p.net_thrust_n.is_finite() && p.fuel_flow_kg_s.is_finite());
                        if p.tt2_k > max_tt2 {
                            'T'
                        } else if held.limited && engine.limit_fraction(&held.solution) < 0.999 {
                            'c'
                        } else {
                            '.'
                        }
                    }
                    Err(_) => 'x',
                });
            }
            println!("{altitude_km:>3} {row}");
        }
    }
}
