//! The ramjet nozzle's area-ratio cap (issue 13 item 5): the area ratio full expansion
//! needs and the net thrust the default cap costs, Mach 3.5-5 on the 20-90 kPa
//! dynamic-pressure band, frozen and with equilibrium chemistry (burner and nozzle), for
//! the ramjet alone behind the inlet (the combustor sized at Mach 2.5 / 20 km, phi 0.8).
//! The uncapped nozzle must reach full expansion everywhere on the band. Installed: the
//! cap's cost in installed thrust through the shared nozzle (whose exit is also held to
//! 1.5 capture areas), Mach 4.4-5.

mod support;

use tbcc::atmosphere::constant_q_point;
use tbcc::flight::FlightState;
use tbcc::gas::{Chemistry, GasModel, NozzleRegime};
use tbcc::inlet::{EngineDemand, Inlet};
use tbcc::installation::ramjet_mode::{
    constant_dynamic_pressure_altitude, size_ramjet_and_nozzle, InstalledRamjetMode, RamjetMode,
    DEFAULT_DYNAMIC_PRESSURE, NOZZLE_EXIT_TO_CAPTURE_AREA,
};
use tbcc::installation::{SharedNozzle, SharedNozzleParameters};
use tbcc::ramjet::{Ramjet, RamjetParameters, RamjetSolution};

const DYNAMIC_PRESSURES_PA: [f64; 3] = [20e3, 50e3, 90e3];

#[test]
fn full_expansion_area_ratio_and_the_cost_of_the_cap() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    let area = support::ramjet::combustor_area(&inlet);
    let capped = RamjetParameters::with_combustor_area(area);
    let uncapped = RamjetParameters {
        max_nozzle_area_ratio: 100.0,
        ..capped
    };
    let mut largest_needed = 0.0f64;
    let mut worst_cost = (0.0f64, String::new());
    for chemistry in [Chemistry::Frozen, Chemistry::Equilibrium] {
        let model = GasModel::thermally_perfect_jet_a().with_chemistry(chemistry);
        let (with_cap, without) = (
            Ramjet::new(model, capped).unwrap(),
            Ramjet::new(model, uncapped).unwrap(),
        );
        println!(
            "{chemistry:?}: needed A9/A8 and net-thrust cost of the cap {}",
            capped.max_nozzle_area_ratio
        );
        for q in DYNAMIC_PRESSURES_PA {
            for i in 0..=6 {
                let mach = 3.5 + 0.25 * i as f64;
                let altitude = constant_q_point(q, mach, 0.0, 20_000.0).unwrap().altitude;
                let flight = FlightState::new(mach, altitude, 0.0).unwrap();
                let s = inlet.solve(&flight, EngineDemand::Critical).unwrap();
                let run = |ramjet: &Ramjet| -> RamjetSolution {
                    ramjet
                        .solve(
                            &s.engine_face,
                            s.free_stream_static.velocity,
                            flight.ambient.pressure,
                            0.8,
                        )
                        .unwrap()
                };
                let (a, b) = (run(&with_cap), run(&without));
                let needed = b.nozzle_exit_area / b.nozzle_throat_area;
                assert_eq!(b.nozzle.regime, NozzleRegime::Design, "q {q}, M {mach}");
                let cost = 1.0 - a.net_thrust / b.net_thrust;
                assert!(cost >= -1e-9, "the cap cannot add thrust: {cost}");
                largest_needed = largest_needed.max(needed);
                if cost > worst_cost.0 {
                    worst_cost = (cost, format!("{chemistry:?}, q {q} Pa, M {mach}"));
                }
                println!(
                    "  q {:.0} kPa, M {mach:.2}, {:.1} km: A9/A8 {needed:.2}, cost {:.2} %",
                    q / 1e3,
                    altitude / 1e3,
                    100.0 * cost
                );
            }
        }
    }
    println!(
        "largest needed A9/A8 {largest_needed:.2}; largest cost of the cap {:.2} % ({})",
        100.0 * worst_cost.0,
        worst_cost.1
    );
    // The figures docs/gas.md states for the cap (a design choice, item 5).
    assert!(largest_needed < 22.0, "{largest_needed}");
    assert!(worst_cost.0 < 0.03, "{worst_cost:?}");
}

/// The default installed ramjet mode (installation::ramjet_mode: combustor sized at Mach 2.5
/// on the 50 kPa path, entry Mach 0.15, phi 0.8) with `chemistry` and the largest nozzle
/// area ratio `max_area_ratio` (ramjet and shared nozzle).
fn installed(chemistry: Chemistry, max_area_ratio: f64) -> InstalledRamjetMode {
    let model = GasModel::thermally_perfect_jet_a().with_chemistry(chemistry);
    let default = InstalledRamjetMode::default_thermally_perfect().unwrap();
    let altitude = constant_dynamic_pressure_altitude(2.5, DEFAULT_DYNAMIC_PRESSURE).unwrap();
    let flight = FlightState::new(2.5, altitude, 0.0).unwrap();
    let sizing = default
        .inlet
        .solve(&flight, EngineDemand::Critical)
        .unwrap();
    let (ramjet, shared) = size_ramjet_and_nozzle(model, &default.inlet, &sizing, 0.15).unwrap();
    let ramjet = Ramjet::new(
        model,
        RamjetParameters {
            max_nozzle_area_ratio: max_area_ratio,
            ..*ramjet.parameters()
        },
    )
    .unwrap();
    let shared_nozzle = SharedNozzle::new(
        model,
        SharedNozzleParameters {
            max_area_ratio,
            ..*shared.parameters()
        },
    )
    .unwrap();
    InstalledRamjetMode {
        ramjet,
        shared_nozzle,
        ..default
    }
}

#[test]
fn installed_cost_of_the_cap_through_the_shared_nozzle() {
    let mut worst = (0.0f64, String::new());
    for chemistry in [Chemistry::Frozen, Chemistry::Equilibrium] {
        let (capped, uncapped) = (installed(chemistry, 12.0), installed(chemistry, 100.0));
        let capture = capped.inlet.parameters().capture_area;
        println!(
            "{chemistry:?}: installed-thrust cost of the cap 12 (exit held to {NOZZLE_EXIT_TO_CAPTURE_AREA} capture areas)"
        );
        for q in DYNAMIC_PRESSURES_PA {
            for i in 0..=6 {
                let mach = 4.4 + 0.1 * i as f64;
                let run = |mode: &InstalledRamjetMode| match mode
                    .solve_on_path(mach, q)
                    .unwrap()
                    .ramjet
                {
                    RamjetMode::Running(point) => *point,
                    other => panic!("q {q}, M {mach}: ramjet not running: {other:?}"),
                };
                let (a, b) = (run(&capped), run(&uncapped));
                let cost = 1.0 - a.performance.installed_thrust / b.performance.installed_thrust;
                assert!(a.performance.installed_thrust > 0.0, "q {q}, M {mach}");
                assert!(cost >= -1e-9, "the cap cannot add installed thrust: {cost}");
                let largest_exit = capped.shared_nozzle.parameters().max_exit_area;
                let binds = |point: &tbcc::installation::ramjet_mode::RamjetModePoint, cap: f64| {
                    let n = &point.nozzle;
                    if n.nozzle.regime == NozzleRegime::Design {
                        "full expansion"
                    } else if n.exit_area >= largest_exit * (1.0 - 1e-9) {
                        "exit-area limit"
                    } else if n.exit_area >= cap * n.effective_throat_area * (1.0 - 1e-9) {
                        "area-ratio cap"
                    } else {
                        "other"
                    }
                };
                println!(
                    "  q {:.0} kPa, M {mach:.1}: A9/A* {:.2} ({}) / uncapped {:.2} ({}, {:.3} capture areas), installed thrust {:.0} / {:.0} N, cost {:.2} %",
                    q / 1e3,
                    a.nozzle.exit_area / a.nozzle.effective_throat_area,
                    binds(&a, 12.0),
                    b.nozzle.exit_area / b.nozzle.effective_throat_area,
                    binds(&b, 100.0),
                    b.nozzle.exit_area / capture,
                    a.performance.installed_thrust,
                    b.performance.installed_thrust,
                    100.0 * cost
                );
                if cost > worst.0 {
                    worst = (cost, format!("{chemistry:?}, q {q} Pa, M {mach:.1}"));
                }
            }
        }
    }
    println!(
        "largest installed-thrust cost of the cap {:.2} % ({})",
        100.0 * worst.0,
        worst.1
    );
    // The figure docs/gas.md 9.7 states for the cap's installed cost.
    assert!(worst.0 < INSTALLED_COST_BOUND, "{worst:?}");
}

/// Largest installed-thrust cost of the cap measured on the band (docs/gas.md 9.7: 2.10 %,
/// equilibrium, 20 kPa, Mach 5), with margin for round-off.
const INSTALLED_COST_BOUND: f64 = 0.0215;
