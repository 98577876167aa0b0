//! Shared divergent nozzle: constant-pressure mixing of the two exhausts (mass, energy
//! and momentum conserved to 1e-10; Keenan, Neumann & Lustwerk 1950 mixing model), the
//! one-stream limits equal to the single-stream `gas::Nozzle`, and the lossless mixing of
//! two identical streams; with equilibrium chemistry the same, the mixing on the streams'
//! sensible enthalpies with the mixed stream at equilibrium.

use tbcc::flight::FlightState;
use tbcc::gas::{Chemistry, FlowStation, GasModel, Isentrope, Nozzle};
use tbcc::inlet::{EngineDemand, Inlet};
use tbcc::installation::{InstallationError, NozzleStream, SharedNozzle, SharedNozzleParameters};
use tbcc::ramjet::{Ramjet, RamjetParameters};

const AMBIENT_PRESSURE: f64 = 8_000.0;

fn model() -> GasModel {
    GasModel::thermally_perfect_jet_a()
}

fn nozzle(max_exit_area: f64) -> SharedNozzle {
    nozzle_with(model(), max_exit_area)
}

fn nozzle_with(model: GasModel, max_exit_area: f64) -> SharedNozzle {
    SharedNozzle::new(
        model,
        SharedNozzleParameters {
            max_exit_area,
            max_area_ratio: 12.0,
            gross_thrust_coefficient: 0.98,
        },
    )
    .unwrap()
}

/// A choked stream: flow, total pressure, total temperature, fuel-air ratio.
fn stream(flow: f64, pt: f64, tt: f64, fuel_air_ratio: f64) -> NozzleStream {
    let station =
        FlowStation::from_total_temperature(model().gas(fuel_air_ratio).unwrap(), flow, pt, tt)
            .unwrap();
    NozzleStream {
        station,
        throat_area: station.choked_area().unwrap(),
    }
}

fn turbofan() -> NozzleStream {
    stream(50.0, 2.0e5, 900.0, 0.02)
}

fn ramjet() -> NozzleStream {
    stream(40.0, 1.5e5, 2200.0, 0.05)
}

fn relative(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn mixing_conserves_mass_energy_and_momentum() {
    let (t, r) = (turbofan(), ramjet());
    let solution = nozzle(10.0)
        .solve(Some(&t), Some(&r), AMBIENT_PRESSURE)
        .unwrap();
    let (at_t, at_r) = (
        solution.turbofan_at_mixing.unwrap(),
        solution.ramjet_at_mixing.unwrap(),
    );
    let (wt, wr) = (t.station.mass_flow(), r.station.mass_flow());
    let mixed = solution.mixed;
    // Mass exactly; energy and momentum to 1e-10 relative.
    assert_eq!(mixed.mass_flow(), wt + wr);
    let energy_in = wt * t.station.total_enthalpy() + wr * r.station.total_enthalpy();
    assert!(relative(mixed.mass_flow() * mixed.total_enthalpy(), energy_in) < 1e-10);
    let momentum_in = wt * at_t.velocity + wr * at_r.velocity;
    assert!(
        relative(
            mixed.mass_flow() * solution.mixed_static.velocity,
            momentum_in
        ) < 1e-10
    );
    // Constant pressure: both streams and the mixture at the lower throat pressure.
    let lower_throat = t
        .station
        .sonic_state()
        .unwrap()
        .pressure
        .min(r.station.sonic_state().unwrap().pressure);
    assert!(relative(solution.mixing_pressure, lower_throat) < 1e-12);
    for p in [at_t.pressure, at_r.pressure, solution.mixed_static.pressure] {
        assert!(relative(p, solution.mixing_pressure) < 1e-10);
    }
    // Composition: fuel over air of the two streams.
    let air = wt / 1.02 + wr / 1.05;
    let fuel = wt - wt / 1.02 + wr - wr / 1.05;
    assert!(relative(mixed.fuel_air_ratio(), fuel / air) < 1e-12);
    // Mixing of unequal streams loses total pressure against the mass-averaged value
    // and leaves the hot and cold temperatures bracketing the mixture.
    assert!(mixed.total_pressure() < (wt * 2.0e5 + wr * 1.5e5) / (wt + wr));
    assert!(mixed.total_temperature() > 900.0 && mixed.total_temperature() < 2200.0);
    // The expansion passes the mixed flow (effective throat choked).
    assert!(relative(solution.nozzle.mass_flow, wt + wr) < 1e-10);
    assert!(solution.exit_area >= solution.effective_throat_area);
    assert!(solution.nozzle.gross_thrust.is_finite() && solution.nozzle.gross_thrust > 0.0);
}

#[test]
fn one_stream_reduces_to_its_own_nozzle() {
    for single in [turbofan(), ramjet()] {
        for max_exit_area in [10.0, 1.2 * single.throat_area] {
            let shared = nozzle(max_exit_area);
            let alone = |s: NozzleStream| {
                let a = shared.solve(Some(&s), None, AMBIENT_PRESSURE).unwrap();
                let b = shared.solve(None, Some(&s), AMBIENT_PRESSURE).unwrap();
                assert_eq!(a.nozzle.gross_thrust, b.nozzle.gross_thrust);
                a
            };
            let solution = alone(single);
            let reference = Nozzle::new(single.throat_area, solution.exit_area, 0.98)
                .unwrap()
                .solve(&single.station, AMBIENT_PRESSURE)
                .unwrap();
            // Same nozzle to 1e-10: thrust, exit state, flow; effective throat = A8.
            assert!(relative(solution.effective_throat_area, single.throat_area) < 1e-10);
            assert!(relative(solution.nozzle.gross_thrust, reference.gross_thrust) < 1e-10);
            assert!(relative(solution.nozzle.exit.pressure, reference.exit.pressure) < 1e-10);
            assert!(relative(solution.nozzle.mass_flow, reference.mass_flow) < 1e-10);
            assert!(
                relative(
                    solution.mixed.total_pressure(),
                    single.station.total_pressure()
                ) < 1e-10
            );
            // A zero-flow partner is the same as none.
            let idle = NozzleStream {
                station: turbofan().station.with_mass_flow(0.0).unwrap(),
                throat_area: 0.1,
            };
            let with_idle = shared
                .solve(Some(&idle), Some(&single), AMBIENT_PRESSURE)
                .unwrap();
            assert_eq!(with_idle.nozzle.gross_thrust, solution.nozzle.gross_thrust);
            // A vanishing partner flow tends to the limit (1e-6 of flow: 1e-5 of thrust).
            let trickle = stream(1e-6 * single.station.mass_flow(), 2.0e5, 900.0, 0.02);
            let near = shared
                .solve(Some(&trickle), Some(&single), AMBIENT_PRESSURE)
                .unwrap();
            assert!(relative(near.nozzle.gross_thrust, solution.nozzle.gross_thrust) < 1e-5);
        }
    }
}

#[test]
fn identical_streams_mix_without_loss() {
    // Two halves of one stream: the mixture is the stream itself, so the shared nozzle
    // equals the single stream of twice the flow through twice the throat.
    let half = stream(30.0, 1.8e5, 1500.0, 0.03);
    let whole = stream(60.0, 1.8e5, 1500.0, 0.03);
    let shared = nozzle(10.0);
    let mixed = shared
        .solve(Some(&half), Some(&half), AMBIENT_PRESSURE)
        .unwrap();
    let single = shared.solve(Some(&whole), None, AMBIENT_PRESSURE).unwrap();
    assert!(relative(mixed.mixed.total_pressure(), 1.8e5) < 1e-10);
    assert!(relative(mixed.mixed.total_temperature(), 1500.0) < 1e-10);
    assert!(relative(mixed.nozzle.gross_thrust, single.nozzle.gross_thrust) < 1e-10);
}

#[test]
fn ramjet_alone_through_the_shared_nozzle_matches_the_ramjet_nozzle() {
    // Behind the default inlet at Mach 3, 18 km; shared section as large as the ramjet's
    // own variable nozzle (area ratio 12, no geometric cap); frozen and equilibrium.
    let inlet = Inlet::default_thermally_perfect().unwrap();
    let flight = FlightState::new(3.0, 18_000.0, 0.0).unwrap();
    let solution = inlet.solve(&flight, EngineDemand::Critical).unwrap();
    let entry = solution.engine_face;
    let area = entry
        .static_from_mach(0.15)
        .unwrap()
        .flow_area(entry.mass_flow())
        .unwrap();
    for (chemistry, tolerance) in [(Chemistry::Frozen, 1e-9), (Chemistry::Equilibrium, 1e-7)] {
        let model = model().with_chemistry(chemistry);
        let ramjet = Ramjet::new(model, RamjetParameters::with_combustor_area(area)).unwrap();
        let run = ramjet
            .solve(
                &entry,
                solution.free_stream_static.velocity,
                flight.ambient.pressure,
                0.8,
            )
            .unwrap();
        let stream = NozzleStream {
            station: run.combustor_exit,
            throat_area: run.nozzle_throat_area,
        };
        let shared = nozzle_with(model, 1e4)
            .solve(None, Some(&stream), flight.ambient.pressure)
            .unwrap();
        assert!(
            relative(shared.exit_area, run.nozzle_exit_area) < tolerance,
            "{chemistry:?}"
        );
        assert!(
            relative(shared.nozzle.gross_thrust, run.nozzle.gross_thrust) < tolerance,
            "{chemistry:?}: {} {}",
            shared.nozzle.gross_thrust,
            run.nozzle.gross_thrust
        );
    }
}

/// A choked stream of equilibrium chemistry (throat at the shifting-equilibrium sonic
/// point): flow, total pressure, total temperature, fuel-air ratio.
fn equilibrium_stream(flow: f64, pt: f64, tt: f64, fuel_air_ratio: f64) -> NozzleStream {
    let gas = model().gas(fuel_air_ratio).unwrap();
    let station =
        FlowStation::from_total_temperature_in(Chemistry::Equilibrium, gas, flow, pt, tt).unwrap();
    let throat_area = Isentrope::new(&station, Chemistry::Equilibrium)
        .unwrap()
        .sonic_state()
        .unwrap()
        .flow_area(flow)
        .unwrap();
    NozzleStream {
        station,
        throat_area,
    }
}

#[test]
fn equilibrium_mixing_conserves_and_reduces_to_one_stream() {
    let equilibrium = model().with_chemistry(Chemistry::Equilibrium);
    let shared = nozzle_with(equilibrium, 10.0);
    let (t, r) = (
        equilibrium_stream(50.0, 2.0e5, 900.0, 0.02),
        equilibrium_stream(40.0, 1.5e5, 2200.0, 0.05),
    );
    // The turbofan's air stream frozen (a windmilling turbofan's duct), the ramjet's at
    // equilibrium: one sensible scale; the engine sizes every throat on the shifting
    // isentrope.
    let mut cold = stream(50.0, 2.0e5, 600.0, 0.0);
    cold.throat_area = Isentrope::new(&cold.station, Chemistry::Equilibrium)
        .unwrap()
        .sonic_state()
        .unwrap()
        .flow_area(50.0)
        .unwrap();
    for (first, label) in [
        (t, "equilibrium + equilibrium"),
        (cold, "frozen air + equilibrium"),
    ] {
        let solution = shared
            .solve(Some(&first), Some(&r), AMBIENT_PRESSURE)
            .unwrap();
        let (at_t, at_r) = (
            solution.turbofan_at_mixing.unwrap(),
            solution.ramjet_at_mixing.unwrap(),
        );
        let (wt, wr) = (first.station.mass_flow(), r.station.mass_flow());
        let mixed = solution.mixed;
        assert_eq!(mixed.chemistry(), Chemistry::Equilibrium);
        assert_eq!(mixed.mass_flow(), wt + wr);
        let energy_in = wt * first.station.total_enthalpy() + wr * r.station.total_enthalpy();
        assert!(
            relative(mixed.mass_flow() * mixed.total_enthalpy(), energy_in) < 1e-10,
            "{label}"
        );
        let momentum_in = wt * at_t.velocity + wr * at_r.velocity;
        let momentum = mixed.mass_flow() * solution.mixed_static.velocity;
        assert!(
            relative(momentum, momentum_in) < 1e-7,
            "{label}: {momentum} {momentum_in}"
        );
        for p in [at_t.pressure, at_r.pressure, solution.mixed_static.pressure] {
            assert!(relative(p, solution.mixing_pressure) < 1e-10, "{label}");
        }
        assert!(
            mixed.total_pressure() < (wt * first.station.total_pressure() + wr * 1.5e5) / (wt + wr)
        );
        assert!(
            relative(solution.nozzle.mass_flow, wt + wr) < 1e-7,
            "{label}"
        );
        let frozen = nozzle(10.0)
            .solve(
                Some(&stream(
                    wt,
                    first.station.total_pressure(),
                    first.station.total_temperature(),
                    first.station.fuel_air_ratio(),
                )),
                Some(&stream(wr, 1.5e5, 2200.0, 0.05)),
                AMBIENT_PRESSURE,
            )
            .unwrap();
        println!(
            "{label}: mixed Tt {:.2} K, pt {:.0} Pa, gross thrust {:.0} N (frozen mixing and expansion: {:.2} K, {:.0} Pa, {:.0} N)",
            mixed.total_temperature(),
            mixed.total_pressure(),
            solution.nozzle.gross_thrust,
            frozen.mixed.total_temperature(),
            frozen.mixed.total_pressure(),
            frozen.nozzle.gross_thrust
        );
    }
    // One stream: its own nozzle.
    let alone = shared.solve(None, Some(&r), AMBIENT_PRESSURE).unwrap();
    let reference = Nozzle::new(r.throat_area, alone.exit_area, 0.98)
        .unwrap()
        .with_chemistry(Chemistry::Equilibrium)
        .solve(&r.station, AMBIENT_PRESSURE)
        .unwrap();
    assert!(relative(alone.effective_throat_area, r.throat_area) < 1e-7);
    assert!(relative(alone.mixed.total_pressure(), r.station.total_pressure()) < 1e-8);
    assert!(relative(alone.nozzle.gross_thrust, reference.gross_thrust) < 1e-7);
    // Two halves of one stream mix without loss.
    let half = equilibrium_stream(30.0, 1.8e5, 1500.0, 0.03);
    let halves = shared
        .solve(Some(&half), Some(&half), AMBIENT_PRESSURE)
        .unwrap();
    assert!(relative(halves.mixed.total_pressure(), 1.8e5) < 1e-8);
    assert!(relative(halves.mixed.total_temperature(), 1500.0) < 1e-8);
}

#[test]
fn no_flow_and_bad_inputs_are_errors() {
    let shared = nozzle(10.0);
    assert_eq!(
        shared.solve(None, None, AMBIENT_PRESSURE),
        Err(InstallationError::NoNozzleFlow)
    );
    assert!(shared.solve(Some(&turbofan()), None, f64::NAN).is_err());
    let mut blocked = turbofan();
    blocked.throat_area *= 0.5;
    assert!(shared
        .solve(Some(&blocked), None, AMBIENT_PRESSURE)
        .is_err());
    assert!(SharedNozzle::new(
        model(),
        SharedNozzleParameters {
            max_exit_area: -1.0,
            max_area_ratio: 12.0,
            gross_thrust_coefficient: 0.98
        }
    )
    .is_err());
}

#[test]
fn hostile_stream_combinations_give_errors_or_finite_results() {
    let shared = nozzle(2.0);
    let mut solved = 0;
    for pt in [1e3, 3e4, 2e5, 5e6] {
        for tt in [250.0, 900.0, 2900.0] {
            for flow in [1e-9, 1.0, 300.0] {
                for throat_scale in [1.0, 1.5, 10.0] {
                    for ambient in [1e-3, 5e3, 1e5, 9e6] {
                        let mut s = stream(flow, pt, tt, 0.03);
                        s.throat_area *= throat_scale;
                        let other = ramjet();
                        for (a, b) in [(Some(&s), None), (Some(&s), Some(&other))] {
                            if let Ok(solution) = shared.solve(a, b, ambient) {
                                solved += 1;
                                let n = solution.nozzle;
                                for value in [
                                    n.gross_thrust,
                                    n.mass_flow,
                                    n.exit.pressure,
                                    n.exit.velocity,
                                    solution.exit_area,
                                    solution.mixed.total_pressure(),
                                    solution.mixed_static.velocity,
                                ] {
                                    assert!(value.is_finite(), "pt {pt} tt {tt} W {flow}");
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(solved > 100, "only {solved} cases solved");
}
