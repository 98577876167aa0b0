//! Robustness over the flight envelope of `pycycle_mixedflow.json`: Mach 0 to 3,
//! altitude 0 to 25 km, throttle idle to maximum dry, afterburner off and at maximum,
//! frozen and equilibrium chemistry. Every point converges with finite performance or
//! returns a named error (a quantity outside its range, an element limit, or a
//! non-converged balance), never a panic or NaN. Warm starts from the previous point,
//! continuation from the last converged point where that fails.

mod support;

use support::turbofan::definition;
use tbcc::gas::Chemistry;
use tbcc::turbofan::definition::{AltitudeKind, FlightCondition};
use tbcc::turbofan::{PowerSetting, Turbofan, TurbofanError};

#[test]
fn envelope_points_converge_or_return_named_limits() {
    for chemistry in [Chemistry::Frozen, Chemistry::Equilibrium] {
        let mut definition = definition();
        definition.fuel.chemistry = chemistry;
        envelope(&Turbofan::design(definition).unwrap(), chemistry);
    }
}

fn envelope(engine: &Turbofan, chemistry: Chemistry) {
    let mut solver = engine.off_design_solver();
    let (mut converged, mut limited, mut exceeding) = (0, 0, 0);
    let mut by_cause = std::collections::BTreeMap::<String, usize>::new();
    for afterburner in [0.0, 1.0] {
        for altitude_km in [0.0, 5.0, 10.0, 15.0, 20.0, 25.0] {
            for mach_tenths in (0..=30).step_by(5) {
                for throttle in [1.0, 0.5, 0.0] {
                    let flight = FlightCondition {
                        mach: f64::from(mach_tenths) / 10.0,
                        altitude_m: altitude_km * 1000.0,
                        altitude_kind: AltitudeKind::Geometric,
                        temperature_offset_k: 0.0,
                    };
                    let point = engine
                        .operating_point(
                            flight,
                            PowerSetting {
                                throttle,
                                afterburner,
                            },
                        )
                        .unwrap();
                    match engine.solve_continued(&mut solver, &point) {
                        Ok(solution) => {
                            let p = solution.performance;
                            let json = serde_json::to_value(p).unwrap();
                            for (key, value) in json.as_object().unwrap() {
                                assert!(
                                    value.is_null() || value.as_f64().unwrap().is_finite(),
                                    "{key} = {value} at {point:?}"
                                );
                            }
                            assert!(p.airflow_kg_s > 0.0 && p.fuel_flow_kg_s > 0.0);
                            converged += 1;
                            if solution.limits_exceeded.any() {
                                exceeding += 1;
                            }
                        }
                        Err(error) => {
                            // The engine's own region around the design point (M 0.8,
                            // 10.7 km) must converge at every power setting.
                            assert!(
                                !((0.5..=2.0).contains(&flight.mach)
                                    && (5.0..=10.0).contains(&altitude_km)),
                                "{chemistry:?} {point:?}: {error}"
                            );
                            let message = error.to_string();
                            assert!(!message.contains("NaN"), "{message}");
                            let cause = match &error {
                                TurbofanError::OutOfRange(range) => range.quantity.to_string(),
                                TurbofanError::Gas(e) => format!("gas: {e}")
                                    .split(" = ")
                                    .next()
                                    .unwrap_or_default()
                                    .to_string(),
                                TurbofanError::Map(_) => "map".to_string(),
                                TurbofanError::NotConverged { balance, .. } => balance.to_string(),
                                other => panic!("unexpected error kind {other}"),
                            };
                            *by_cause.entry(cause).or_default() += 1;
                            limited += 1;
                            println!(
                                "{chemistry:?}: M {:.1} h {altitude_km} km throttle {throttle} ab {afterburner}: {message}",
                                flight.mach
                            );
                        }
                    }
                }
            }
        }
    }
    println!(
        "{chemistry:?}: converged {converged} ({exceeding} beyond a reported limit), named errors {limited}: {by_cause:?}"
    );
    assert_eq!(converged + limited, 2 * 6 * 7 * 3);
}
