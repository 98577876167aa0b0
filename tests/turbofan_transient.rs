//! Spool dynamics after a throttle step at the design flight condition (35 000 ft,
//! M 0.8, afterburner off): throttle 0.3 -> 1.0 at t = 0. The speeds must rise
//! monotonically to the steady solution at the new throttle (within 0.2 %), with a
//! 63 % time constant between 0.05 s and 5 s (rotor inertias 2.0 and 0.6 kg m^2 from
//! the definition: assumed values of the order of an engine of this airflow).

mod support;

use support::turbofan::engine;
use tbcc::turbofan::PowerSetting;

#[test]
fn throttle_step_spools_up_with_a_physical_time_constant() {
    let engine = engine();
    let flight = engine.design_point().flight;
    let setting = |throttle| PowerSetting {
        throttle,
        afterburner: 0.0,
    };
    let low = engine.operating_point(flight, setting(0.3)).unwrap();
    let high = engine.operating_point(flight, setting(1.0)).unwrap();
    let mut solver = engine.off_design_solver();
    let target = engine
        .solve_continued(&mut solver, &high)
        .unwrap()
        .performance;
    let start = engine
        .solve_continued(&mut solver, &low)
        .unwrap()
        .performance;
    let mut transient = engine.transient(&solver).unwrap();
    let dt = 0.01;
    let mut samples = Vec::new();
    while transient.time_s() < 8.0 {
        samples.push(transient.step(&engine, &high, dt).unwrap());
    }
    let end = transient.speeds_rpm();
    let spools = [
        ("N1", start.n1_rpm, target.n1_rpm, end.low, 0),
        ("N2", start.n2_rpm, target.n2_rpm, end.high, 1),
    ];
    for (name, from, to, end, index) in spools {
        let speed = |s: &tbcc::turbofan::transient::TransientSample| {
            if index == 0 {
                s.n1_rpm
            } else {
                s.n2_rpm
            }
        };
        let crossing = samples
            .iter()
            .find(|s| (speed(s) - from) >= 0.632 * (to - from))
            .map(|s| s.time_s)
            .unwrap();
        println!("{name}: {from:.1} -> {to:.1} rpm, reached {end:.1}, 63 % at {crossing:.2} s");
        assert!(to > from, "{name} must rise with throttle");
        assert!(
            ((end - to) / to).abs() < 2e-3,
            "{name} ends at {end}, steady {to}"
        );
        assert!(
            (0.05..5.0).contains(&crossing),
            "{name} time constant {crossing} s"
        );
        assert!(
            samples
                .windows(2)
                .all(|w| speed(&w[1]) >= speed(&w[0]) - 1e-6 * to),
            "{name} must rise monotonically"
        );
    }
    let first = samples.first().unwrap();
    println!(
        "thrust {:.0} N -> {:.0} N (steady {:.0} N)",
        first.net_thrust_n,
        samples.last().unwrap().net_thrust_n,
        target.net_thrust_n
    );
}
