//! The mixer's choked entry (src/cycle/mixer.rs): a stream at or above its entry area's
//! sonic flow enters at Mach 1, the static-pressure balance becomes an inequality and
//! the residual `max(min(b, a_core), -a_bypass)` (b the static-pressure mismatch, a the
//! choke margins 1 - W/W*) is continuous through the choke and zero only at a physical
//! state. Swept over the core flow from 0.90 to 1.02 of the core entry's sonic flow and
//! over the bypass flow likewise, core at 900-1300 K; mass, energy and impulse stay
//! conserved (1e-10) throughout.

use tbcc::cycle::mixer::{self, MixerAreas, MixerSolution};
use tbcc::cycle::SizedStation;
use tbcc::gas::{FlowStation, GasModel};

fn model() -> GasModel {
    GasModel::thermally_perfect_jet_a()
}

fn air(mass_flow: f64, pt: f64, tt: f64) -> FlowStation {
    FlowStation::from_total_temperature(model().air(), mass_flow, pt, tt).unwrap()
}

fn products(mass_flow: f64, pt: f64, tt: f64) -> FlowStation {
    FlowStation::from_total_temperature(model().gas(0.027).unwrap(), mass_flow, pt, tt).unwrap()
}

/// Static-pressure mismatch (p_core - p_bypass)/p_core of a solution.
fn mismatch(solution: &MixerSolution) -> f64 {
    let core = solution.core.statics().unwrap().pressure;
    (core - solution.bypass.statics().unwrap().pressure) / core
}

fn impulse(station: &SizedStation) -> f64 {
    let state = station.statics().unwrap();
    state.pressure * station.area + station.total.mass_flow() * state.velocity
}

fn assert_conserved(solution: &MixerSolution) {
    let relative = |a: f64, b: f64| ((a - b) / b).abs();
    let (core, bypass, exit) = (&solution.core, &solution.bypass, &solution.exit);
    let mass = core.total.mass_flow() + bypass.total.mass_flow();
    assert!(relative(exit.total.mass_flow(), mass) < 1e-10);
    let energy = core.total.mass_flow() * core.total.total_enthalpy()
        + bypass.total.mass_flow() * bypass.total.total_enthalpy();
    assert!(relative(exit.total.mass_flow() * exit.total.total_enthalpy(), energy) < 1e-10);
    assert!(relative(impulse(exit), impulse(core) + impulse(bypass)) < 1e-10);
    assert!((exit.area - core.area - bypass.area).abs() < 1e-12 * exit.area);
}

/// Which entry a sweep chokes.
#[derive(Debug, Clone, Copy)]
enum Entry {
    Core,
    Bypass,
}

/// Sweeps the flow of one entry from 0.90 to 1.02 of its sonic flow in the sized areas
/// and checks margins, entry states, residual and conservation at each flow.
fn sweep(entry: Entry, core_tt: f64) {
    let model = model();
    // A design where the core enters at Mach 0.54, the bypass stream at 0.4463, as in the
    // mixed-flow turbofan's design.
    let core = products(7.45, 123_000.0, core_tt);
    let bypass = air(17.2, 117_300.0, 359.0);
    let design = mixer::design_to_bypass_mach(&model, &core, &bypass, 0.4463).unwrap();
    let areas: MixerAreas = design.areas();
    assert!(design.static_pressure_residual.abs() < 1e-13);
    assert!(design.choke_margins.core > 0.0 && design.choke_margins.bypass > 0.0);
    // The swept stream as designed; the other at a lower pressure and flow, so that its
    // static pressure lies below the swept entry's sonic one (and, when the bypass
    // entry chokes, the mixed-out stream stays subsonic).
    let (stream, core, bypass) = match entry {
        Entry::Core => (core, core, air(8.6, 58_650.0, 359.0)),
        Entry::Bypass => (bypass, products(1.6, 50_000.0, core_tt), bypass),
    };
    let area = match entry {
        Entry::Core => areas.core,
        Entry::Bypass => areas.bypass,
    };
    let sonic_flow = area * stream.choked_mass_flux().unwrap();
    let mut previous: Option<f64> = None;
    for step in 0..=120 {
        let fraction = 0.90 + 0.001 * f64::from(step);
        let flowing = stream.with_mass_flow(fraction * sonic_flow).unwrap();
        let solution = match entry {
            Entry::Core => mixer::off_design(&model, &flowing, &bypass, &areas),
            Entry::Bypass => mixer::off_design(&model, &core, &flowing, &areas),
        }
        .unwrap_or_else(|e| panic!("{entry:?} at {fraction} of its sonic flow: {e}"));
        let (margin, state) = match entry {
            Entry::Core => (solution.choke_margins.core, &solution.core),
            Entry::Bypass => (solution.choke_margins.bypass, &solution.bypass),
        };
        assert!(
            (margin - (1.0 - fraction)).abs() < 1e-12,
            "{margin} at {fraction}"
        );
        let mach = state.statics().unwrap().mach;
        let b = mismatch(&solution);
        let expected = b
            .min(solution.choke_margins.core)
            .max(-solution.choke_margins.bypass);
        assert_eq!(solution.static_pressure_residual, expected);
        if fraction < 1.0 - 1e-9 {
            assert!(
                mach < 1.0,
                "{entry:?} subsonic below its sonic flow: Mach {mach}"
            );
        } else {
            assert!((mach - 1.0).abs() < 1e-9, "{entry:?} choked: Mach {mach}");
            // Choked: the entry's static pressure is the sonic one, above the other
            // stream's here, and the residual is the (non-positive) flow margin.
            match entry {
                Entry::Core => {
                    assert!(b > 0.0);
                    assert_eq!(solution.static_pressure_residual, margin);
                }
                Entry::Bypass => {
                    assert!(b < 0.0);
                    assert_eq!(solution.static_pressure_residual, -margin);
                }
            }
        }
        // Here the residual is the choke margin near the choke: linear in the flow.
        if let Some(last_residual) = previous {
            let change = (solution.static_pressure_residual - last_residual).abs();
            assert!(
                change < 1.001e-3,
                "{entry:?} residual jumps by {change} at {fraction}"
            );
        }
        previous = Some(solution.static_pressure_residual);
        assert_conserved(&solution);
    }
    // At exactly the sonic flow the balance is met with unequal static pressures.
    let choked = stream.with_mass_flow(sonic_flow).unwrap();
    let solution = match entry {
        Entry::Core => mixer::off_design(&model, &choked, &bypass, &areas),
        Entry::Bypass => mixer::off_design(&model, &core, &choked, &areas),
    }
    .unwrap();
    assert!(solution.static_pressure_residual.abs() < 1e-12);
    assert!(mismatch(&solution).abs() > 0.01);
    println!(
        "{entry:?} entry choked, core at {core_tt} K: static-pressure mismatch {:+.4}, residual {:.1e}",
        mismatch(&solution),
        solution.static_pressure_residual
    );
}

#[test]
fn core_entry_chokes_with_a_continuous_residual() {
    for core_tt in [900.0, 1100.0, 1300.0] {
        sweep(Entry::Core, core_tt);
    }
}

#[test]
fn bypass_entry_chokes_with_a_continuous_residual() {
    for core_tt in [900.0, 1100.0, 1300.0] {
        sweep(Entry::Bypass, core_tt);
    }
}
