//! Hand-computed cases of every cycle element with the calorically perfect gas
//! (cp = 1004.5 J/(kg K), gamma = 1.4, R = 287.0 J/(kg K)), where the closed forms of
//! NACA Report 1135 and the textbook cycle relations (Mattingly, *Elements of
//! Propulsion*, 2006, ch. 2, 5 and 7) hold exactly. Tolerances are relative 1e-9
//! (iterative solves converge to 1e-13; the rest is rounding).

use tbcc::cycle::afterburner::{Afterburner, Reheat};
use tbcc::cycle::bleed::{BleedOut, CompressorBleed, CoolingInflow};
use tbcc::cycle::combustor::{Combustor, FuelSchedule};
use tbcc::cycle::compressor::Compressor;
use tbcc::cycle::duct::Duct;
use tbcc::cycle::inlet::{FreeStream, RamRecoveryInlet};
use tbcc::cycle::shaft::{torque, Shaft};
use tbcc::cycle::{mixer, nozzle, splitter, turbine};
use tbcc::gas::{FlowStation, GasModel, NozzleRegime};

const CP: f64 = 1004.5;
const GAMMA: f64 = 1.4;
const R: f64 = 287.0;
const TOLERANCE: f64 = 1e-9;

fn model() -> GasModel {
    GasModel::calorically_perfect_jet_a()
}

fn station(mass_flow: f64, pt: f64, tt: f64) -> FlowStation {
    FlowStation::from_total_temperature(model().air(), mass_flow, pt, tt).unwrap()
}

fn close(name: &str, ours: f64, hand: f64) {
    let deviation = ((ours - hand) / hand).abs();
    assert!(
        deviation <= TOLERANCE,
        "{name}: {ours} against {hand} (relative {deviation:e})"
    );
}

/// Static-to-total temperature ratio at Mach m.
fn temperature_ratio(m: f64) -> f64 {
    1.0 / (1.0 + 0.5 * (GAMMA - 1.0) * m * m)
}

/// A/A* at Mach m.
fn area_ratio(m: f64) -> f64 {
    let exponent = (GAMMA + 1.0) / (2.0 * (GAMMA - 1.0));
    (2.0 / (GAMMA + 1.0) / temperature_ratio(m)).powf(exponent) / m
}

/// Choked mass flux at total state (pt, tt).
fn choked_flux(pt: f64, tt: f64) -> f64 {
    let exponent = (GAMMA + 1.0) / (2.0 * (GAMMA - 1.0));
    pt * (GAMMA / (R * tt)).sqrt() * (2.0 / (GAMMA + 1.0)).powf(exponent)
}

#[test]
fn free_stream_inlet_and_ram_drag() {
    let (ps, ts, mach, w) = (30_000.0, 230.0, 2.0, 50.0);
    let free_stream = FreeStream::new(model().air(), w, ps, ts, mach).unwrap();
    close(
        "Tt0",
        free_stream.station.total_temperature(),
        ts / temperature_ratio(mach),
    );
    close(
        "Pt0",
        free_stream.station.total_pressure(),
        ps * temperature_ratio(mach).powf(-GAMMA / (GAMMA - 1.0)),
    );
    let velocity = mach * (GAMMA * R * ts).sqrt();
    close("V0", free_stream.velocity, velocity);
    let inlet = RamRecoveryInlet::new(0.85)
        .unwrap()
        .design(&free_stream, 0.5)
        .unwrap();
    close("ram drag", inlet.ram_drag, w * velocity);
    close(
        "Pt2",
        inlet.exit.total.total_pressure(),
        0.85 * free_stream.station.total_pressure(),
    );
    // Exit area from A/A* at Mach 0.5.
    let pt2 = inlet.exit.total.total_pressure();
    let tt2 = inlet.exit.total.total_temperature();
    close(
        "A2",
        inlet.exit.area,
        w / choked_flux(pt2, tt2) * area_ratio(0.5),
    );
}

#[test]
fn duct_loss_and_off_design_mach_from_area() {
    let inlet = station(20.0, 200_000.0, 400.0);
    let duct = Duct::new(0.03).unwrap();
    let design = duct.design(&inlet, 0.4).unwrap();
    close("Pt out", design.total.total_pressure(), 0.97 * 200_000.0);
    close(
        "A",
        design.area,
        20.0 / choked_flux(0.97 * 200_000.0, 400.0) * area_ratio(0.4),
    );
    // Off-design with 20 % less flow in the same area: A/A* = area_ratio(0.4) / 0.8.
    let lower = duct
        .off_design(&inlet.with_mass_flow(16.0).unwrap(), design.area)
        .unwrap();
    close(
        "A/A* off-design",
        area_ratio(lower.static_state.unwrap().mach),
        area_ratio(0.4) / 0.8,
    );
}

#[test]
fn splitter_flows() {
    let inlet = station(30.0, 150_000.0, 350.0);
    let split = splitter::design(&inlet, 2.0, 0.4, 0.45).unwrap();
    close("core flow", split.core.total.mass_flow(), 10.0);
    close("bypass flow", split.bypass.total.mass_flow(), 20.0);
    close("bypass Pt", split.bypass.total.total_pressure(), 150_000.0);
    let off = splitter::off_design(&inlet, 2.0, &split.areas()).unwrap();
    close("core Mach", off.core.static_state.unwrap().mach, 0.4);
}

#[test]
fn compressor_with_bleed() {
    let inlet = station(10.0, 100_000.0, 300.0);
    let (pr, eta) = (8.0, 0.85);
    let bleed = CompressorBleed::new(0.05, 0.5, 0.4).unwrap();
    let compressor = Compressor::new([bleed]).unwrap();
    let solution = compressor.design(&inlet, pr, eta, 0.3).unwrap();
    let tau = pr.powf((GAMMA - 1.0) / GAMMA);
    let tt_out = 300.0 * (1.0 + (tau - 1.0) / eta);
    close("Tt out", solution.exit.total.total_temperature(), tt_out);
    close("Pt out", solution.exit.total.total_pressure(), 800_000.0);
    close("W out", solution.exit.total.mass_flow(), 9.5);
    let bleed_stream = solution.bleeds[0];
    close("bleed W", bleed_stream.mass_flow(), 0.5);
    close(
        "bleed Pt",
        bleed_stream.total_pressure(),
        100_000.0 + 0.5 * 700_000.0,
    );
    let bleed_tt = 300.0 + 0.4 * (tt_out - 300.0);
    close("bleed Tt", bleed_stream.total_temperature(), bleed_tt);
    let power = 10.0 * CP * (tt_out - 300.0) - 0.5 * CP * (tt_out - bleed_tt);
    close("power", solution.power, power);
    let polytropic = (GAMMA - 1.0) / GAMMA * pr.ln() / (tt_out / 300.0).ln();
    close(
        "polytropic efficiency",
        solution.polytropic_efficiency,
        polytropic,
    );
    close(
        "corrected flow",
        solution.corrected_flow,
        10.0 * (300.0f64 / 288.15).sqrt() / (100_000.0 / 101_325.0),
    );
}

#[test]
fn turbine_with_cooling_at_inlet_and_exit() {
    let model = model();
    let inlet = station(20.0, 2_000_000.0, 1600.0);
    let (pr, eta) = (3.0, 0.9);
    let at_inlet = CoolingInflow::new(station(1.0, 2_100_000.0, 800.0), 1.0).unwrap();
    let at_exit = CoolingInflow::new(station(0.5, 2_100_000.0, 800.0), 0.0).unwrap();
    let solution = turbine::design(&model, &inlet, &[at_inlet, at_exit], pr, eta, 0.4).unwrap();
    let expansion = 1.0 - pr.powf(-(GAMMA - 1.0) / GAMMA);
    // Main flow expands across PR; cooling at the inlet from Pt_in (frac_P = 1) too;
    // cooling at the exit (frac_P = 0) does no work.
    let main_work = 20.0 * CP * eta * 1600.0 * expansion;
    let cooling_work = 1.0 * CP * eta * 800.0 * expansion;
    close("power", solution.power, main_work + cooling_work);
    let enthalpy_in = CP * (20.0 * (1600.0 - 298.15) + 1.5 * (800.0 - 298.15));
    let tt_out = 298.15 + (enthalpy_in - main_work - cooling_work) / (21.5 * CP);
    close("Tt out", solution.exit.total.total_temperature(), tt_out);
    close(
        "Pt out",
        solution.exit.total.total_pressure(),
        2_000_000.0 / pr,
    );
    close("W out", solution.exit.total.mass_flow(), 21.5);
    let main_exit = 1600.0 * (1.0 - eta * expansion);
    let polytropic = (1600.0 / main_exit).ln() / ((GAMMA - 1.0) / GAMMA * pr.ln());
    close(
        "polytropic efficiency",
        solution.polytropic_efficiency,
        polytropic,
    );
}

#[test]
fn burner_both_fuel_schedules() {
    let model = model();
    let lhv = model.fuel().lower_heating_value();
    let inlet = station(12.0, 2_500_000.0, 800.0);
    let burner = Combustor::new(0.99, 0.05).unwrap();
    let t4 = 1700.0;
    let solution = burner
        .design(&model, &inlet, FuelSchedule::ExitTemperature(t4), 0.1)
        .unwrap();
    // W_in cp (T3 - Tr) + W_f eta LHV = (W_in + W_f) cp (T4 - Tr), Tr = 298.15 K.
    let far = CP * (t4 - 800.0) / (0.99 * lhv - CP * (t4 - 298.15));
    close("FAR", solution.fuel_to_inlet_flow_ratio, far);
    close("fuel flow", solution.fuel_flow, 12.0 * far);
    close(
        "Pt4",
        solution.exit.total.total_pressure(),
        0.95 * 2_500_000.0,
    );
    let back = burner
        .off_design(
            &model,
            &inlet,
            FuelSchedule::FuelToInletFlowRatio(far),
            solution.exit.area,
        )
        .unwrap();
    close("T4 from FAR", back.exit.total.total_temperature(), t4);
    close("exit Mach", back.exit.static_state.unwrap().mach, 0.1);
}

#[test]
fn afterburner_lit_and_dry() {
    let model = model();
    let inlet =
        FlowStation::from_total_temperature(model.gas(0.01).unwrap(), 30.0, 300_000.0, 900.0)
            .unwrap();
    let afterburner = Afterburner::new(0.95, 0.04).unwrap();
    let reheat = Reheat::Lit(FuelSchedule::ExitTemperature(2000.0));
    assert!(reheat.is_lit());
    let lit = afterburner.design(&model, &inlet, reheat, 0.2).unwrap();
    // Per kg of inlet flow: cp (T6 - Tr) + x eta LHV = (1 + x) cp (T7 - Tr).
    let lhv = model.fuel().lower_heating_value();
    let ratio = CP * (2000.0 - 900.0) / (0.95 * lhv - CP * (2000.0 - 298.15));
    close("fuel over inlet flow", lit.fuel_to_inlet_flow_ratio, ratio);
    let dry = afterburner
        .off_design(&model, &inlet, Reheat::Dry, lit.exit.area)
        .unwrap();
    assert_eq!(dry.fuel_flow, 0.0);
    close("dry Tt", dry.exit.total.total_temperature(), 900.0);
    close("dry Pt", dry.exit.total.total_pressure(), 0.96 * 300_000.0);
}

#[test]
fn shaft_balance_and_torque() {
    let shaft = Shaft::new(0.99, 150e3).unwrap();
    let required = shaft.required_turbine_power(&[3.0e6, 1.0e6]);
    close("design turbine power", required, 4.15e6 / 0.99);
    let balanced = shaft.balance(&[required], &[3.0e6, 1.0e6]).unwrap();
    assert!(balanced.residual.abs() < 1e-15);
    let short = shaft.balance(&[4.0e6], &[3.0e6, 1.0e6]).unwrap();
    close("net power", short.net_power, 0.99 * 4.0e6 - 4.15e6);
    close(
        "residual",
        short.residual,
        (0.99 * 4.0e6 - 4.15e6) / (0.99 * 4.0e6),
    );
    close("torque", torque(1.0e6, 1000.0).unwrap(), 1000.0);
}

#[test]
fn bleed_out_fractions() {
    let inlet = station(10.0, 1_000_000.0, 700.0);
    let bleed = BleedOut::new([0.05, 0.02])
        .unwrap()
        .design(&inlet, 0.3)
        .unwrap();
    close("main flow", bleed.exit.total.mass_flow(), 9.3);
    close("bleed 1", bleed.bleeds[0].mass_flow(), 0.5);
    close("bleed 2", bleed.bleeds[1].mass_flow(), 0.2);
    close("bleed Tt", bleed.bleeds[1].total_temperature(), 700.0);
}

#[test]
fn mixer_of_identical_streams_keeps_their_state() {
    // Two streams of the same total state at the same Mach number mix to that state.
    let model = model();
    let core = station(10.0, 200_000.0, 700.0);
    let bypass = station(25.0, 200_000.0, 700.0);
    let mixed = mixer::design(&model, &core, &bypass, 0.45).unwrap();
    close("bypass Mach", mixed.bypass.static_state.unwrap().mach, 0.45);
    close("mixed Mach", mixed.exit.static_state.unwrap().mach, 0.45);
    close("mixed Pt", mixed.exit.total.total_pressure(), 200_000.0);
    close("mixed Tt", mixed.exit.total.total_temperature(), 700.0);
    close(
        "area",
        mixed.exit.area,
        35.0 / choked_flux(200_000.0, 700.0) * area_ratio(0.45),
    );
}

#[test]
fn nozzle_design_areas_and_thrust() {
    let (pt, tt, w, pamb, cfg) = (300_000.0, 1800.0, 40.0, 50_000.0, 0.98);
    let inlet = station(w, pt, tt);
    let (sized, solution) = nozzle::design(&inlet, pamb, cfg).unwrap();
    assert_eq!(solution.flow.regime, NozzleRegime::Design);
    close("A8", sized.throat_area(), w / choked_flux(pt, tt));
    let m9 = (2.0 / (GAMMA - 1.0) * ((pt / pamb).powf((GAMMA - 1.0) / GAMMA) - 1.0)).sqrt();
    close(
        "A9",
        sized.exit_area(),
        sized.throat_area() * area_ratio(m9),
    );
    close("M9", solution.flow.exit.mach, m9);
    let v9 = m9 * (GAMMA * R * tt * temperature_ratio(m9)).sqrt();
    close("Fg", solution.flow.gross_thrust, cfg * w * v9);
    assert!(solution.flow_residual.abs() < 1e-12);
    // Below the critical pressure ratio the nozzle is convergent at design.
    let (low, subsonic) = nozzle::design(&inlet, 0.9 * pt, cfg).unwrap();
    close("A8 = A9", low.throat_area(), low.exit_area());
    assert!(!subsonic.flow.choked);
}
