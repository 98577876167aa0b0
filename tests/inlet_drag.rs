//! Installation drags of the inlet, each against an independent computation:
//!
//! * supersonic additive drag (pressure on the dividing streamline) against the momentum
//!   theorem on the captured stream tube (free stream in, lip plane out, ramp force), and
//!   the trace's capture against mass conservation through the lip plane;
//! * subsonic additive drag against its incompressible limit `0.5 rho0 A_c (V0 - V1)^2`
//!   (Seddon & Goldsmith, *Intake Aerodynamics*, 2nd ed., 1999);
//! * bleed and bypass drag against the NACA 1135 closed forms of a sonic exit in a
//!   calorically perfect gas.

use tbcc::flight::FlightState;
use tbcc::inlet::drag::{
    bleed_drag, bypass_drag, installation_drag, lip_suction_factor, spillage_drag,
    DEFAULT_BLEED_EXIT_ANGLE, DEFAULT_BYPASS_EXIT_ANGLE,
};
use tbcc::inlet::{
    EngineDemand, Inlet, InletParameters, InletSolution, OperatingRegime, RAMP_SHOCKS,
};

fn solve(inlet: &Inlet, mach: f64, altitude: f64, demand: EngineDemand) -> InletSolution {
    let flight = FlightState::new(mach, altitude, 0.0).unwrap();
    inlet.solve(&flight, demand).unwrap()
}

/// Additive drag and captured flow of the external compression from the momentum and
/// mass balance of the captured stream tube (per capture area, in N and kg/s).
fn momentum_balance(inlet: &Inlet, s: &InletSolution) -> (f64, f64) {
    let geometry = inlet.geometry();
    let deflections = s.shock_system.deflections;
    let mut ramp_angle = [0.0; RAMP_SHOCKS];
    let mut sum = 0.0;
    for i in 0..RAMP_SHOCKS {
        sum += deflections[i];
        ramp_angle[i] = sum;
    }
    // Corners of the hinged panels.
    let mut corners = [(0.0f64, 0.0f64); RAMP_SHOCKS];
    for i in 1..RAMP_SHOCKS {
        let (x, y) = corners[i - 1];
        let length = geometry.panel_lengths[i - 1];
        corners[i] = (
            x + length * ramp_angle[i - 1].cos(),
            y + length * ramp_angle[i - 1].sin(),
        );
    }
    let lip_x = geometry.lip_distance;
    assert!(corners[RAMP_SHOCKS - 1].0 < lip_x);
    let ramp_at_lip = corners[2].1 + (lip_x - corners[2].0) * ramp_angle[2].tan();
    // Height of each ramp shock line at the lip plane.
    let shock_height: Vec<f64> = (0..RAMP_SHOCKS)
        .map(|i| {
            let upstream = if i == 0 { 0.0 } else { ramp_angle[i - 1] };
            let angle = upstream + s.shock_system.oblique[i].wave_angle;
            corners[i].1 + (lip_x - corners[i].0) * angle.tan()
        })
        .collect();
    let mut breaks: Vec<f64> = shock_height
        .iter()
        .copied()
        .filter(|&y| y > ramp_at_lip && y < 1.0)
        .collect();
    breaks.push(ramp_at_lip);
    breaks.push(1.0);
    breaks.sort_by(f64::total_cmp);
    let p0 = s.flight.ambient.pressure;
    let (mut mass, mut momentum) = (0.0, 0.0);
    for pair in breaks.windows(2) {
        let middle = 0.5 * (pair[0] + pair[1]);
        let zone = shock_height.iter().filter(|&&y| y > middle).count();
        let state = s.shock_system.oblique[zone - 1].state;
        let axial_velocity = state.velocity * ramp_angle[zone - 1].cos();
        let height = pair[1] - pair[0];
        mass += state.density * axial_velocity * height;
        momentum +=
            (state.density * axial_velocity * axial_velocity + state.pressure - p0) * height;
    }
    let ramp_rise = [
        geometry.panel_lengths[0] * ramp_angle[0].sin(),
        geometry.panel_lengths[1] * ramp_angle[1].sin(),
        (lip_x - corners[2].0) * ramp_angle[2].tan(),
    ];
    let ramp_force: f64 = (0..RAMP_SHOCKS)
        .map(|j| (s.shock_system.oblique[j].state.pressure - p0) * ramp_rise[j])
        .sum();
    let free = s.free_stream_static;
    let area = inlet.parameters().capture_area;
    let captured = free.density * free.velocity * s.capture.mass_flow_ratio;
    let drag = momentum - captured * free.velocity + ramp_force;
    (drag * area, mass * area)
}

#[test]
fn supersonic_additive_drag_satisfies_the_momentum_theorem() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    for mach in [1.6, 2.0, 2.5, 3.0, 3.5, 3.9] {
        let s = solve(&inlet, mach, 16_000.0, EngineDemand::Critical);
        let drag = spillage_drag(&inlet, &s).unwrap();
        let (momentum_drag, lip_plane_flow) = momentum_balance(&inlet, &s);
        println!(
            "M {mach}: lip zone {}, additive drag {:.2} N, momentum theorem {:.2} N; capture {:.4} kg/s, lip-plane flow {:.4} kg/s",
            s.capture.lip_zone, drag.supersonic_additive_drag, momentum_drag, s.geometric_capture_flow, lip_plane_flow
        );
        // Exact within the straight-shock model: only round-off separates the two.
        assert!((lip_plane_flow / s.geometric_capture_flow - 1.0).abs() < 1e-9);
        assert!(
            (drag.supersonic_additive_drag - momentum_drag).abs()
                < 1e-7 * s.capture_area_flow * s.free_stream_static.velocity
        );
        assert!(drag.supersonic_additive_drag > 0.0);
        assert_eq!(drag.subsonic_additive_drag, 0.0);
    }
}

#[test]
fn subsonic_additive_drag_tends_to_the_incompressible_limit() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    let mach = 0.1;
    let critical = solve(&inlet, mach, 0.0, EngineDemand::Critical);
    let corrected_per_physical = critical.engine_corrected_flow / critical.engine_flow;
    for fraction in [0.5, 0.7, 0.9] {
        let wanted = fraction * critical.capture_area_flow;
        let s = solve(
            &inlet,
            mach,
            0.0,
            EngineDemand::CorrectedFlow(wanted * corrected_per_physical),
        );
        let drag = spillage_drag(&inlet, &s).unwrap();
        let free = s.free_stream_static;
        let lip_velocity = free.velocity * fraction;
        let incompressible = 0.5 * free.density * 1.0 * (free.velocity - lip_velocity).powi(2);
        println!(
            "A0/Ac {fraction}: additive drag {:.4} N, incompressible {:.4} N",
            drag.subsonic_additive_drag, incompressible
        );
        // Compressibility corrections are O(M0^2) = 1 %; tolerance 2 %.
        assert!((drag.subsonic_additive_drag / incompressible - 1.0).abs() < 0.02);
        assert_eq!(drag.lip_suction_factor, lip_suction_factor(mach));
        assert!((drag.drag - 0.4 * drag.subsonic_additive_drag).abs() < 1e-12 * drag.drag);
    }
    // No spillage when the engines take more than the capture-area flow.
    let drag = spillage_drag(&inlet, &critical).unwrap();
    assert_eq!(drag.drag, 0.0);
}

#[test]
fn expelled_shock_spillage_grows_with_the_spilled_flow() {
    // Above a demand the doors and the over-turned first ramp can match the inlet stays
    // started (critical, or supercritical where the over-turned ramp's capture falls just
    // below the demand); below it, it unstarts and spills more, and costs more, the
    // less the engines take.
    let inlet = Inlet::default_thermally_perfect().unwrap();
    for (mach, altitude) in [(3.0, 18_000.0), (4.5, 25_000.0)] {
        let critical = solve(&inlet, mach, altitude, EngineDemand::Critical);
        let w2c = critical.engine_corrected_flow;
        let mut previous = -1.0;
        let mut unstarted = 0;
        for step in 0..=16 {
            let fraction = 0.8 - 0.05 * f64::from(step);
            let s = solve(
                &inlet,
                mach,
                altitude,
                EngineDemand::CorrectedFlow(fraction * w2c),
            );
            if !s.unstart {
                assert_eq!(
                    unstarted, 0,
                    "M {mach} {fraction}: restarted at a lower demand"
                );
                assert_ne!(
                    s.regime,
                    OperatingRegime::Subcritical,
                    "M {mach} {fraction}"
                );
                continue;
            }
            unstarted += 1;
            let drag = spillage_drag(&inlet, &s).unwrap();
            assert!(drag.drag > previous, "M {mach} {fraction}: {drag:?}");
            previous = drag.drag;
        }
        println!("M {mach}: {unstarted} of 17 demands from 80 % down to 0 % unstart");
        assert!(unstarted >= 2, "M {mach}: {unstarted} unstarted demands");
    }
}

/// Drag of `flow` dumped through a sonic exit from total pressure `pt`, total
/// temperature `tt`, in a gamma = 1.4 gas: NACA 1135 eqs. 43-45.
fn sonic_dump_drag(flow: f64, pt: f64, tt: f64, p0: f64, v0: f64, angle: f64) -> f64 {
    let (gamma, r) = (1.4, 1004.5 * 0.4 / 1.4);
    let t = tt * 2.0 / (gamma + 1.0);
    let p = pt * (2.0f64 / (gamma + 1.0)).powf(gamma / (gamma - 1.0));
    let v = (gamma * r * t).sqrt();
    let area = flow / (p / (r * t) * v);
    assert!(p > p0);
    flow * v0 - angle.cos() * (flow * v + (p - p0) * area)
}

#[test]
fn bleed_and_bypass_drag_match_the_sonic_exit_closed_form() {
    let inlet = Inlet::new(
        tbcc::gas::GasModel::calorically_perfect_jet_a(),
        InletParameters::default(),
    )
    .unwrap();
    let critical = solve(&inlet, 3.0, 18_000.0, EngineDemand::Critical);
    let s = solve(
        &inlet,
        3.0,
        18_000.0,
        EngineDemand::CorrectedFlow(0.93 * critical.engine_corrected_flow),
    );
    assert!(s.bypass_flow > 0.0);
    let (p0, v0, tt) = (
        s.flight.ambient.pressure,
        s.free_stream_static.velocity,
        s.free_stream.total_temperature(),
    );
    let bleed = bleed_drag(&s, DEFAULT_BLEED_EXIT_ANGLE).unwrap();
    let expected_bleed = sonic_dump_drag(
        s.bleed_flow,
        s.throat.state.pressure,
        tt,
        p0,
        v0,
        DEFAULT_BLEED_EXIT_ANGLE,
    );
    let bypass = bypass_drag(&s, s.bypass_flow, DEFAULT_BYPASS_EXIT_ANGLE).unwrap();
    let expected_bypass = sonic_dump_drag(
        s.bypass_flow,
        s.engine_face.total_pressure(),
        tt,
        p0,
        v0,
        DEFAULT_BYPASS_EXIT_ANGLE,
    );
    println!("bleed {bleed:.3} N (closed form {expected_bleed:.3}), bypass {bypass:.3} N (closed form {expected_bypass:.3})");
    assert!((bleed / expected_bleed - 1.0).abs() < 1e-9);
    assert!((bypass / expected_bypass - 1.0).abs() < 1e-9);
    // Linear in the dumped flow, zero without flow.
    let double = bypass_drag(&s, 2.0 * s.bypass_flow, DEFAULT_BYPASS_EXIT_ANGLE).unwrap();
    assert!((double / (2.0 * bypass) - 1.0).abs() < 1e-9);
    assert_eq!(
        bypass_drag(&s, 0.0, DEFAULT_BYPASS_EXIT_ANGLE).unwrap(),
        0.0
    );
    let total = installation_drag(&inlet, &s).unwrap();
    assert!(
        (total.total - (total.spillage.drag + bleed + bypass)).abs() < 1e-9 * total.total.abs()
    );
}

#[test]
fn dumped_air_that_cannot_leave_loses_its_ram_momentum() {
    let inlet = Inlet::default_thermally_perfect().unwrap();
    let s = solve(&inlet, 1.2, 11_000.0, EngineDemand::Critical);
    // Bypassing 1 kg/s at a total pressure below ambient is impossible: all ram drag.
    let mut low = s;
    low.engine_face = s
        .engine_face
        .with_total_pressure(0.9 * s.flight.ambient.pressure)
        .unwrap();
    let drag = bypass_drag(&low, 1.0, DEFAULT_BYPASS_EXIT_ANGLE).unwrap();
    assert!((drag - s.free_stream_static.velocity).abs() < 1e-12);
    assert!(bypass_drag(&s, -1.0, DEFAULT_BYPASS_EXIT_ANGLE).is_err());
    assert!(bypass_drag(&s, 1.0, 2.0).is_err());
}

#[test]
fn lip_suction_factor_fades_out_through_transonic_speeds() {
    assert_eq!(lip_suction_factor(0.0), 0.4);
    assert_eq!(lip_suction_factor(0.8), 0.4);
    assert_eq!(lip_suction_factor(1.3), 1.0);
    assert_eq!(lip_suction_factor(4.0), 1.0);
    let mut previous = 0.0;
    for i in 0..=100 {
        let k = lip_suction_factor(0.7 + 0.007 * i as f64);
        assert!(k >= previous);
        previous = k;
    }
}
