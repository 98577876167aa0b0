//! The design point of NASA pyCycle's published mixed-flow afterburning turbofan
//! example (om-pycycle 4.4.0, `mixedflow_turbofan`, DESIGN point at 35 000 ft, M 0.8;
//! values from ../shared/reference/pycycle-mixedflow-turbofan.json), element by
//! element with this crate's thermally perfect gas and frozen lean Jet-A products.
//!
//! pyCycle uses CEA chemical-equilibrium thermodynamics (janaf data) and its own
//! Jet-A(g) heat of formation; the tolerances below state how far the two thermo
//! models are apart at each station (the measured deviation is printed by each test
//! and quoted in its comment). Inputs are pyCycle's own upstream values, so each
//! element is compared on its own, except in the chained compression test.

use tbcc::cycle::afterburner::{Afterburner, Reheat};
use tbcc::cycle::bleed::{BleedOut, CompressorBleed, CoolingInflow};
use tbcc::cycle::combustor::{Combustor, CombustorSolution, FuelSchedule};
use tbcc::cycle::compressor::Compressor;
use tbcc::cycle::duct::Duct;
use tbcc::cycle::inlet::{FreeStream, RamRecoveryInlet};
use tbcc::cycle::{mixer, nozzle, splitter, turbine};
use tbcc::gas::{Chemistry, FlowStation, GasModel, NozzleRegime};

const RANKINE: f64 = 5.0 / 9.0;
const PSI: f64 = 6_894.757_293_168_361;
const LBM: f64 = 0.453_592_37;
const LBF: f64 = 4.448_221_615_260_5;
const SQUARE_INCH: f64 = 0.000_645_16;
const FOOT: f64 = 0.3048;
const HORSEPOWER: f64 = 745.699_871_582_270_2;

// pyCycle DESIGN point (reference JSON, "points.DESIGN").
const AMBIENT_TS_R: f64 = 393.854;
const AMBIENT_PS_PSIA: f64 = 3.45803;
const FLIGHT_MACH: f64 = 0.8;
const W_INLET_LBM: f64 = 53.833997155569136;
const BPR: f64 = 2.4032739232786313;
const TT2_R: f64 = 444.404402064381;
const PT2_PSIA: f64 = 5.267379935300586;
const TT3_R: f64 = 1287.0847325690922;
const PT3_PSIA: f64 = 160.625811586027;
const T4_R: f64 = 3200.0;
const FAR_CORE: f64 = 0.031124872136377255;
const WFUEL_BURNER_LBM: f64 = 0.43596250297439243;
const WFUEL_AB_LBM: f64 = 2.1020688066903794;
const FAR_AB: f64 = 0.03873356125407508;
const T_AB_R: f64 = 3400.0;
const TT_MIXER_R: f64 = 1075.5650144293704;
const HPT_PR: f64 = 2.043026558944923;
const LPT_PR: f64 = 4.098132508994927;
const COOL1_FRAC_W: f64 = 0.050708;
const COOL3_FRAC_W: f64 = 0.067214;

/// Largest |deviation| with equilibrium chemistry: burner FAR, HPT power, LPT power,
/// mixed Tt, afterburner FAR.
const EQUILIBRIUM_BOUNDS: [f64; 5] = [3.4e-4, 2.7e-5, 3.0e-5, 2.1e-5, 3.7e-4];

fn model() -> GasModel {
    GasModel::thermally_perfect_jet_a()
}

/// Lower heating value of CEA's Jet-A(g) (C12H23, M = 167.31462 g/mol,
/// Hf = -249.657 kJ/mol in NASA/TP-2002-211556) burnt to CO2 (-393.510 kJ/mol) and
/// H2O(g) (-241.826 kJ/mol, JANAF): (12 * 393.510 + 11.5 * 241.826 - 249.657) / 167.31462.
const JET_A_GAS_LHV: f64 = 43.3524e6;
/// pyCycle's `MixFuel` gives the fuel zero enthalpy on the JANAF absolute scale, i.e.
/// minus its heat of formation above the 298.15 K formation state: 249657 / 0.16731462 J/kg.
const PYCYCLE_FUEL_SENSIBLE_ENTHALPY: f64 = 1.49212e6;

/// The gas model and fuel energy as pyCycle's example has them (Jet-A(g) heating value,
/// fuel at zero absolute enthalpy); the products stay frozen, pyCycle's are in
/// chemical equilibrium.
fn pycycle_fuel_model() -> GasModel {
    GasModel::thermally_perfect(tbcc::gas::Fuel::new(23.0 / 12.0, JET_A_GAS_LHV).unwrap())
}

fn relative(ours: f64, theirs: f64) -> f64 {
    (ours - theirs) / theirs
}

fn check(name: &str, ours: f64, theirs: f64, tolerance: f64) {
    let deviation = relative(ours, theirs);
    println!(
        "{name}: ours {ours:.6}, pyCycle {theirs:.6}, deviation {:+.4} %",
        100.0 * deviation
    );
    assert!(
        deviation.abs() <= tolerance,
        "{name}: deviation {deviation:e} above {tolerance:e}"
    );
}

fn air_station(w_lbm: f64, pt_psia: f64, tt_r: f64) -> FlowStation {
    FlowStation::from_total_temperature(model().air(), w_lbm * LBM, pt_psia * PSI, tt_r * RANKINE)
        .unwrap()
}

#[test]
fn free_stream_and_ram_recovery() {
    let free_stream = FreeStream::new(
        model().air(),
        W_INLET_LBM * LBM,
        AMBIENT_PS_PSIA * PSI,
        AMBIENT_TS_R * RANKINE,
        FLIGHT_MACH,
    )
    .unwrap();
    let tt = free_stream.station.total_temperature() / RANKINE;
    let pt = free_stream.station.total_pressure() / PSI;
    // Measured: Tt -0.0007 %, Pt -0.0018 %, V0 and ram drag -0.002 %.
    check("ram Tt", tt, 444.404402064381, 2e-4);
    check("ram Pt", pt, 5.272652587888475, 5e-4);
    check("V0", free_stream.velocity / FOOT, 778.6190756208372, 2e-4);
    check(
        "Fram",
        free_stream.ram_drag() / LBF,
        1302.7965780519683,
        2e-4,
    );
    let inlet = RamRecoveryInlet::new(0.999)
        .unwrap()
        .design(&free_stream, 0.751)
        .unwrap();
    check(
        "Pt2 / Pt0",
        inlet.exit.total.total_pressure() / free_stream.station.total_pressure(),
        PT2_PSIA / 5.272652587888475,
        1e-12,
    );
}

/// Stations of the compression system computed by this crate's elements from
/// pyCycle's station 2.
struct Compression {
    fan: tbcc::cycle::compressor::CompressorSolution<0>,
    lpc: tbcc::cycle::compressor::CompressorSolution<0>,
    hpc: tbcc::cycle::compressor::CompressorSolution<1>,
    bypass: FlowStation,
}

fn compression_chain() -> Compression {
    let station2 = air_station(W_INLET_LBM, PT2_PSIA, TT2_R);
    let inlet_duct = Duct::new(0.0107)
        .unwrap()
        .design(&station2, 0.4463)
        .unwrap();
    let fan = Compressor::new([])
        .unwrap()
        .design(&inlet_duct.total, 3.3, 0.8948, 0.4578)
        .unwrap();
    let split = splitter::design(&fan.exit.total, BPR, 0.3104, 0.4518).unwrap();
    let core_duct = Duct::new(0.0048)
        .unwrap()
        .design(&split.core.total, 0.3121)
        .unwrap();
    let lpc = Compressor::new([])
        .unwrap()
        .design(&core_duct.total, 1.935, 0.9243, 0.3059)
        .unwrap();
    let lpc_duct = Duct::new(0.0101)
        .unwrap()
        .design(&lpc.exit.total, 0.3563)
        .unwrap();
    let cool1 = CompressorBleed::new(COOL1_FRAC_W, 0.5, 0.5).unwrap();
    let hpc = Compressor::new([cool1])
        .unwrap()
        .design(&lpc_duct.total, 4.9, 0.8707, 0.2442)
        .unwrap();
    let bypass = Duct::new(0.0107)
        .unwrap()
        .design(&split.bypass.total, 0.4463)
        .unwrap()
        .total;
    Compression {
        fan,
        lpc,
        hpc,
        bypass,
    }
}

/// Fan, splitter, LPC and HPC with the cool1 bleed, from pyCycle's station 2.
/// Measured: powers within 0.1 %, polytropic efficiencies within 2e-4, Tt3 within 0.05 %.
#[test]
fn compression_chain_to_station_3() {
    let Compression { fan, lpc, hpc, .. } = compression_chain();
    check("fan power", fan.power / HORSEPOWER, 3690.607320139599, 3e-3);
    check(
        "fan eff_poly",
        fan.polytropic_efficiency,
        0.9107638160238675,
        5e-4,
    );
    check(
        "fan corrected flow",
        fan.corrected_flow / LBM,
        140.53201711521677,
        1e-3,
    );
    check("lpc power", lpc.power / HORSEPOWER, 778.8038990160895, 3e-3);
    check(
        "lpc eff_poly",
        lpc.polytropic_efficiency,
        0.9309324890602415,
        5e-4,
    );
    check(
        "hpc power",
        hpc.power / HORSEPOWER,
        2711.0637870759533,
        3e-3,
    );
    check(
        "hpc eff_poly",
        hpc.polytropic_efficiency,
        0.8948797706096056,
        5e-4,
    );
    check(
        "Tt3",
        hpc.exit.total.total_temperature() / RANKINE,
        TT3_R,
        1e-3,
    );
    check("Pt3", hpc.exit.total.total_pressure() / PSI, PT3_PSIA, 1e-9);
}

/// Core stream entering the burner: pyCycle's station 3 less the bld3 bleed-out.
fn burner_inlet() -> (FlowStation, FlowStation) {
    let w_hpc_exit = W_INLET_LBM / (1.0 + BPR) * (1.0 - COOL1_FRAC_W);
    let station3 = air_station(w_hpc_exit, PT3_PSIA, TT3_R);
    let bld3 = BleedOut::new([COOL3_FRAC_W])
        .unwrap()
        .design(&station3, 0.3)
        .unwrap();
    (bld3.exit.total, bld3.bleeds[0])
}

/// Main burner from pyCycle's station 3 to T4 = 3200 R. With this crate's default fuel
/// (liquid Jet-A, LHV 43.2 MJ/kg, delivered at 298.15 K) the FAR is 3.2 % above
/// pyCycle's: pyCycle's fuel enters at zero absolute enthalpy (1.49 MJ/kg above its
/// formation state) and has the gas-phase heating value. With pyCycle's convention the
/// measured deviation is -1.0 %: the frozen products need less fuel than CEA's
/// equilibrium products, whose dissociation (CO, OH, NO at 1778 K) absorbs heat.
#[test]
fn burner_fuel_air_ratio_for_t4() {
    let (inlet, _) = burner_inlet();
    let burner = Combustor::new(1.0, 0.054).unwrap();
    let schedule = FuelSchedule::ExitTemperature(T4_R * RANKINE);
    let default_fuel = burner.design(&model(), &inlet, schedule, 0.1025).unwrap();
    check(
        "burner FAR, default fuel",
        default_fuel.fuel_to_inlet_flow_ratio,
        FAR_CORE,
        3.5e-2,
    );
    let pycycle_burner = burner
        .with_fuel_sensible_enthalpy(PYCYCLE_FUEL_SENSIBLE_ENTHALPY)
        .unwrap();
    let matched = pycycle_burner
        .design(&pycycle_fuel_model(), &inlet, schedule, 0.1025)
        .unwrap();
    check(
        "burner FAR, pyCycle fuel",
        matched.fuel_to_inlet_flow_ratio,
        FAR_CORE,
        1.5e-2,
    );
    check(
        "burner fuel flow, pyCycle fuel",
        matched.fuel_flow / LBM,
        WFUEL_BURNER_LBM,
        1.5e-2,
    );
    check(
        "Pt4",
        matched.exit.total.total_pressure() / PSI,
        PT3_PSIA * (1.0 - 0.054),
        1e-12,
    );
}

/// HPT with `cool3` at its inlet and LPT with cool1 (this crate's HPC) at its inlet,
/// both frac_P = 1, at pyCycle's pressure ratios and efficiencies, with their ducts, and
/// the mixer sized as pyCycle's (bypass stream of this crate's fan at its duct Mach).
fn hot_section(
    model: &GasModel,
    station4: &FlowStation,
    cool3: FlowStation,
) -> (
    turbine::TurbineSolution,
    turbine::TurbineSolution,
    mixer::MixerSolution,
) {
    let cool3 = CoolingInflow::new(cool3, 1.0).unwrap();
    let hpt = turbine::design(model, station4, &[cool3], HPT_PR, 0.8888, 0.365).unwrap();
    let hpt_duct = Duct::new(0.0051)
        .unwrap()
        .design(&hpt.exit.total, 0.3063)
        .unwrap();
    let cool1 = CoolingInflow::new(compression_chain().hpc.bleeds[0], 1.0).unwrap();
    let lpt = turbine::design(model, &hpt_duct.total, &[cool1], LPT_PR, 0.8996, 0.4127).unwrap();
    let lpt_duct = Duct::new(0.0107)
        .unwrap()
        .design(&lpt.exit.total, 0.4463)
        .unwrap();
    let bypass = compression_chain().bypass;
    let mixed = mixer::design_to_bypass_mach(model, &lpt_duct.total, &bypass, 0.4463).unwrap();
    (hpt, lpt, mixed)
}

/// HPT at pyCycle's T4, FAR and PR with cool3 at the HPT inlet; LPT behind it with
/// cool1 (from this crate's HPC) at the LPT inlet, both frac_P = 1; then the mixer
/// design with the bypass stream of this crate's fan. Measured: HPT power -0.17 %,
/// LPT power -0.46 %, mixed Tt -0.38 % (frozen against equilibrium products: the
/// equilibrium gas releases recombination heat as it expands); the mixer extraction
/// ratio 1.05 follows from the published pressure ratios and losses alone.
#[test]
fn turbine_powers_with_cooling() {
    let model = model();
    let (burner_in, cool3) = burner_inlet();
    let station4 = FlowStation::from_total_temperature(
        model.gas(FAR_CORE).unwrap(),
        burner_in.mass_flow() * (1.0 + FAR_CORE),
        PT3_PSIA * (1.0 - 0.054) * PSI,
        T4_R * RANKINE,
    )
    .unwrap();
    let (hpt, lpt, mixed) = hot_section(&model, &station4, cool3);
    check(
        "hpt power",
        hpt.power / HORSEPOWER,
        2711.063787075952,
        1.5e-2,
    );
    check(
        "lpt power",
        lpt.power / HORSEPOWER,
        4469.411219155691,
        1.5e-2,
    );
    check("mixer ER", mixed.extraction_ratio, 1.05, 1e-9);
    check(
        "Tt mixer",
        mixed.exit.total.total_temperature() / RANKINE,
        TT_MIXER_R,
        1e-2,
    );
    check(
        "mixer exit flow",
        mixed.exit.total.mass_flow() / LBM,
        W_INLET_LBM + WFUEL_BURNER_LBM,
        1e-9,
    );
}

/// The afterburner (pyCycle's fuel convention) from pyCycle's mixed state (Tt, flow,
/// core fuel) to 3400 R, in `model`'s chemistry. The mixer exit pressure is not
/// published; the fuel balance hardly depends on it.
fn afterburner_at_mixer_exit(model: &GasModel) -> CombustorSolution {
    let far_in = WFUEL_BURNER_LBM / W_INLET_LBM;
    let inlet = FlowStation::from_total_temperature_in(
        model.chemistry(),
        model.gas(far_in).unwrap(),
        (W_INLET_LBM + WFUEL_BURNER_LBM) * LBM,
        17.0 * PSI,
        TT_MIXER_R * RANKINE,
    )
    .unwrap();
    let mixer_duct = Duct::new(0.0107).unwrap().design(&inlet, 0.4463).unwrap();
    let afterburner = Afterburner::new(1.0, 0.054)
        .unwrap()
        .with_fuel_sensible_enthalpy(PYCYCLE_FUEL_SENSIBLE_ENTHALPY)
        .unwrap();
    let reheat = Reheat::Lit(FuelSchedule::ExitTemperature(T_AB_R * RANKINE));
    afterburner
        .design(model, &mixer_duct.total, reheat, 0.1025)
        .unwrap()
}

/// Afterburner from pyCycle's mixed state (Tt, flow, core fuel) to 3400 R, with
/// pyCycle's fuel convention (see the burner test). Measured deviation: -1.24 %, more
/// than in the main burner as dissociation grows at 1889 K and 1.1 bar.
#[test]
fn afterburner_fuel_air_ratio() {
    let lit = afterburner_at_mixer_exit(&pycycle_fuel_model());
    check(
        "afterburner FAR",
        lit.fuel_to_inlet_flow_ratio,
        FAR_AB,
        1.5e-2,
    );
    check(
        "afterburner fuel",
        lit.fuel_flow / LBM,
        WFUEL_AB_LBM,
        1.5e-2,
    );
}

/// The burner, turbine, mixer and afterburner tests above with equilibrium chemistry
/// (pyCycle's fuel convention; every station from the burner on at equilibrium, as
/// pyCycle's CEA). Measured: burner FAR -0.034 %, HPT power +0.0026 %, LPT power
/// +0.0029 %, mixed Tt +0.0020 %, afterburner FAR -0.036 % (frozen: -1.0, -0.17, -0.46,
/// -0.38, -1.24 %).
#[test]
fn equilibrium_burner_turbines_mixer_and_afterburner() {
    let model = pycycle_fuel_model().with_chemistry(Chemistry::Equilibrium);
    let (inlet, cool3) = burner_inlet();
    let burner = Combustor::new(1.0, 0.054)
        .unwrap()
        .with_fuel_sensible_enthalpy(PYCYCLE_FUEL_SENSIBLE_ENTHALPY)
        .unwrap();
    let schedule = FuelSchedule::ExitTemperature(T4_R * RANKINE);
    let burnt = burner.design(&model, &inlet, schedule, 0.1025).unwrap();
    check(
        "burner FAR, equilibrium",
        burnt.fuel_to_inlet_flow_ratio,
        FAR_CORE,
        EQUILIBRIUM_BOUNDS[0],
    );
    let station4 = FlowStation::from_total_temperature_in(
        Chemistry::Equilibrium,
        model.gas(FAR_CORE).unwrap(),
        inlet.mass_flow() * (1.0 + FAR_CORE),
        PT3_PSIA * (1.0 - 0.054) * PSI,
        T4_R * RANKINE,
    )
    .unwrap();
    let (hpt, lpt, mixed) = hot_section(&model, &station4, cool3);
    check(
        "hpt power, equilibrium",
        hpt.power / HORSEPOWER,
        2711.063787075952,
        EQUILIBRIUM_BOUNDS[1],
    );
    check(
        "lpt power, equilibrium",
        lpt.power / HORSEPOWER,
        4469.411219155691,
        EQUILIBRIUM_BOUNDS[2],
    );
    check(
        "Tt mixer, equilibrium",
        mixed.exit.total.total_temperature() / RANKINE,
        TT_MIXER_R,
        EQUILIBRIUM_BOUNDS[3],
    );
    let lit = afterburner_at_mixer_exit(&model);
    check(
        "afterburner FAR, equilibrium",
        lit.fuel_to_inlet_flow_ratio,
        FAR_AB,
        EQUILIBRIUM_BOUNDS[4],
    );
}

/// Nozzle at pyCycle's nozzle inlet (3400 R, total flow and fuel, PR 4.6115):
/// design sizing and off-design in pyCycle's own areas. Measured: A8 -0.31 %,
/// A9 -0.49 %, exit Mach +0.008 %, V9 -0.22 %, Fg -0.22 %; in pyCycle's areas the
/// capacity is +0.31 % and Fg +0.08 %.
#[test]
fn nozzle_design_and_published_areas() {
    let model = model();
    let w = W_INLET_LBM + WFUEL_BURNER_LBM + WFUEL_AB_LBM;
    let far = (WFUEL_BURNER_LBM + WFUEL_AB_LBM) / W_INLET_LBM;
    let pressure_ratio = 4.611521557688476;
    let inlet = FlowStation::from_total_temperature(
        model.gas(far).unwrap(),
        w * LBM,
        pressure_ratio * AMBIENT_PS_PSIA * PSI,
        T_AB_R * RANKINE,
    )
    .unwrap();
    let ambient = AMBIENT_PS_PSIA * PSI;
    let (sized, design) = nozzle::design(&inlet, ambient, 0.9933).unwrap();
    assert_eq!(design.flow.regime, NozzleRegime::Design);
    check(
        "A8",
        sized.throat_area() / SQUARE_INCH,
        402.1773297694987,
        5e-3,
    );
    check(
        "A9",
        sized.exit_area() / SQUARE_INCH,
        547.3984792447374,
        5e-3,
    );
    check("exit Mach", design.flow.exit.mach, 1.6799298421466295, 5e-3);
    check(
        "exit V",
        design.flow.exit.velocity / FOOT,
        3908.84493832692,
        3e-3,
    );
    check(
        "Fg",
        design.flow.gross_thrust / LBF,
        6802.796554922733,
        3e-3,
    );
    let published = tbcc::gas::Nozzle::new(
        402.1773297694987 * SQUARE_INCH,
        547.3984792447374 * SQUARE_INCH,
        0.9933,
    )
    .unwrap();
    let off = nozzle::off_design(&published, &inlet, ambient).unwrap();
    check(
        "flow capacity of pyCycle's A8",
        off.flow.mass_flow / LBM,
        w,
        5e-3,
    );
    check(
        "Fg in pyCycle's areas",
        off.flow.gross_thrust / LBF,
        6802.796554922733,
        5e-3,
    );
    check("nozzle PR", off.pressure_ratio, pressure_ratio, 1e-12);
}
