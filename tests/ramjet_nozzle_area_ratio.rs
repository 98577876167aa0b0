//! The ramjet nozzle's area-ratio cap (issue 13 item 5): the area ratio full expansion
//! needs and the net thrust the default cap costs, Mach 3.5-5 on the 20-90 kPa
//! dynamic-pressure band, frozen and with equilibrium chemistry (burner and nozzle), for
//! the ramjet alone behind the inlet (the combustor sized at Mach 2.5 / 20 km, phi 0.8).
//! The uncapped nozzle must reach full expansion everywhere on the band.

mod support;

use tbcc::atmosphere::constant_q_point;
use tbcc::flight::FlightState;
use tbcc::gas::{Chemistry, GasModel, NozzleRegime};
use tbcc::inlet::{EngineDemand, Inlet};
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
