//! Mass, energy and momentum conservation of the cycle elements with the thermally
//! perfect gas (relative 1e-10), design/off-design consistency (an element run
//! off-design in its own design sizing reproduces the design point) and clean
//! errors for non-physical inputs.

use tbcc::cycle::afterburner::{Afterburner, Reheat};
use tbcc::cycle::bleed::{CompressorBleed, CoolingInflow};
use tbcc::cycle::combustor::{Combustor, FuelSchedule};
use tbcc::cycle::compressor::Compressor;
use tbcc::cycle::duct::Duct;
use tbcc::cycle::inlet::RamRecoveryInlet;
use tbcc::cycle::merge::merge;
use tbcc::cycle::shaft::Shaft;
use tbcc::cycle::{mixer, nozzle, splitter, turbine, SizedStation};
use tbcc::gas::{FlowStation, GasError, GasModel};

const CONSERVATION: f64 = 1e-10;

fn model() -> GasModel {
    GasModel::thermally_perfect_jet_a()
}

fn air(mass_flow: f64, pt: f64, tt: f64) -> FlowStation {
    FlowStation::from_total_temperature(model().air(), mass_flow, pt, tt).unwrap()
}

fn products(far: f64, mass_flow: f64, pt: f64, tt: f64) -> FlowStation {
    FlowStation::from_total_temperature(model().gas(far).unwrap(), mass_flow, pt, tt).unwrap()
}

fn conserved(name: &str, inflow: f64, outflow: f64) {
    let imbalance = ((inflow - outflow) / inflow).abs();
    assert!(
        imbalance <= CONSERVATION,
        "{name}: in {inflow}, out {outflow}, relative {imbalance:e}"
    );
}

/// Fuel mass flow carried by a stream.
fn fuel_flow(station: &FlowStation) -> f64 {
    station.mass_flow() * station.fuel_air_ratio() / (1.0 + station.fuel_air_ratio())
}

fn enthalpy_flow(station: &FlowStation) -> f64 {
    station.mass_flow() * station.total_enthalpy()
}

#[test]
fn compressor_conserves_mass_and_energy() {
    let inlet = air(15.0, 60_000.0, 320.0);
    let bleeds = [
        CompressorBleed::new(0.05, 0.5, 0.5).unwrap(),
        CompressorBleed::new(0.02, 0.55, 0.5).unwrap(),
    ];
    let solution = Compressor::new(bleeds)
        .unwrap()
        .design(&inlet, 12.0, 0.86, 0.3)
        .unwrap();
    let out_flow = solution.exit.total.mass_flow()
        + solution.bleeds.iter().map(|b| b.mass_flow()).sum::<f64>();
    conserved("mass", inlet.mass_flow(), out_flow);
    let out_energy = enthalpy_flow(&solution.exit.total)
        + solution.bleeds.iter().map(enthalpy_flow).sum::<f64>();
    conserved("energy", enthalpy_flow(&inlet) + solution.power, out_energy);
}

#[test]
fn turbine_conserves_mass_fuel_and_energy() {
    let model = model();
    let inlet = products(0.03, 14.0, 1_400_000.0, 1750.0);
    let cooling = [
        CoolingInflow::new(air(0.9, 1_500_000.0, 750.0), 1.0).unwrap(),
        CoolingInflow::new(air(0.4, 900_000.0, 600.0), 0.3).unwrap(),
    ];
    let solution = turbine::design(&model, &inlet, &cooling, 2.2, 0.89, 0.35).unwrap();
    let exit = solution.exit.total;
    conserved("mass", inlet.mass_flow() + 1.3, exit.mass_flow());
    conserved("fuel", fuel_flow(&inlet), fuel_flow(&exit));
    let energy_in = enthalpy_flow(&inlet)
        + cooling
            .iter()
            .map(|c| enthalpy_flow(&c.stream))
            .sum::<f64>();
    conserved("energy", energy_in, enthalpy_flow(&exit) + solution.power);
}

#[test]
fn burners_conserve_mass_fuel_and_energy() {
    let model = model();
    let inlet = air(14.0, 2_500_000.0, 800.0);
    let burner = Combustor::new(0.995, 0.05).unwrap();
    let solution = burner
        .design(&model, &inlet, FuelSchedule::ExitTemperature(1800.0), 0.1)
        .unwrap();
    let exit = solution.exit.total;
    conserved(
        "mass",
        inlet.mass_flow() + solution.fuel_flow,
        exit.mass_flow(),
    );
    conserved("fuel", solution.fuel_flow, fuel_flow(&exit));
    let release = solution.fuel_flow * 0.995 * model.fuel().lower_heating_value();
    conserved(
        "energy",
        enthalpy_flow(&inlet) + release,
        enthalpy_flow(&exit),
    );
    // Afterburner on a vitiated stream.
    let vitiated = products(0.01, 50.0, 250_000.0, 950.0);
    let afterburner = Afterburner::new(0.93, 0.05).unwrap();
    let reheat = Reheat::Lit(FuelSchedule::ExitTemperature(2000.0));
    let lit = afterburner.design(&model, &vitiated, reheat, 0.2).unwrap();
    let exit = lit.exit.total;
    conserved(
        "afterburner mass",
        vitiated.mass_flow() + lit.fuel_flow,
        exit.mass_flow(),
    );
    conserved(
        "afterburner fuel",
        fuel_flow(&vitiated) + lit.fuel_flow,
        fuel_flow(&exit),
    );
    let release = lit.fuel_flow * 0.93 * model.fuel().lower_heating_value();
    conserved(
        "afterburner energy",
        enthalpy_flow(&vitiated) + release,
        enthalpy_flow(&exit),
    );
}

#[test]
fn mixer_conserves_mass_energy_and_momentum() {
    let model = model();
    let core = products(0.025, 16.0, 120_000.0, 1000.0);
    let bypass = air(38.0, 114_000.0, 420.0);
    let design = mixer::design(&model, &core, &bypass, 0.45).unwrap();
    assert!(design.static_pressure_residual.abs() < 1e-13);
    let impulse = |s: &SizedStation| {
        s.static_state.unwrap().pressure * s.area
            + s.total.mass_flow() * s.static_state.unwrap().velocity
    };
    for solution in [
        design,
        // Off-design with a mismatched bypass stream: still conservative.
        mixer::off_design(
            &model,
            &core,
            &bypass.with_mass_flow(36.0).unwrap(),
            &design.areas(),
        )
        .unwrap(),
    ] {
        let exit = solution.exit.total;
        conserved(
            "mass",
            solution.core.total.mass_flow() + solution.bypass.total.mass_flow(),
            exit.mass_flow(),
        );
        conserved("fuel", fuel_flow(&core), fuel_flow(&exit));
        conserved(
            "energy",
            enthalpy_flow(&solution.core.total) + enthalpy_flow(&solution.bypass.total),
            enthalpy_flow(&exit),
        );
        conserved(
            "momentum",
            impulse(&solution.core) + impulse(&solution.bypass),
            impulse(&solution.exit),
        );
        conserved(
            "area",
            solution.core.area + solution.bypass.area,
            solution.exit.area,
        );
        // Mixing is irreversible: the mixed total pressure lies below the mass-averaged one.
        let averaged = (core.total_pressure() * core.mass_flow()
            + bypass.total_pressure() * solution.bypass.total.mass_flow())
            / exit.mass_flow();
        assert!(exit.total_pressure() < averaged);
    }
}

#[test]
fn merge_and_splitter_conserve_mass_and_energy() {
    let model = model();
    let streams = [
        products(0.02, 10.0, 300_000.0, 900.0),
        air(5.0, 310_000.0, 500.0),
    ];
    let merged = merge(&model, &streams, 300_000.0).unwrap();
    conserved("merge mass", 15.0, merged.mass_flow());
    conserved("merge fuel", fuel_flow(&streams[0]), fuel_flow(&merged));
    conserved(
        "merge energy",
        streams.iter().map(enthalpy_flow).sum(),
        enthalpy_flow(&merged),
    );
    let split = splitter::design(&merged, 1.7, 0.4, 0.45).unwrap();
    conserved(
        "split mass",
        merged.mass_flow(),
        split.core.total.mass_flow() + split.bypass.total.mass_flow(),
    );
}

#[test]
fn off_design_in_design_sizing_reproduces_design() {
    let model = model();
    let inlet = air(20.0, 100_000.0, 300.0);
    let duct = Duct::new(0.01).unwrap();
    let d = duct.design(&inlet, 0.45).unwrap();
    let o = duct.off_design(&inlet, d.area).unwrap();
    assert!((o.static_state.unwrap().mach - 0.45).abs() < 1e-10);
    let compressor = Compressor::new([CompressorBleed::new(0.05, 0.5, 0.5).unwrap()]).unwrap();
    let d = compressor.design(&inlet, 5.0, 0.88, 0.3).unwrap();
    let o = compressor
        .off_design(&inlet, 5.0, 0.88, d.exit.area)
        .unwrap();
    assert!((o.exit.static_state.unwrap().mach - 0.3).abs() < 1e-10);
    assert_eq!(o.power, d.power);
    let hot = products(0.03, 20.0, 2_000_000.0, 1700.0);
    let d = turbine::design(&model, &hot, &[], 2.5, 0.9, 0.4).unwrap();
    let o = turbine::off_design(&model, &hot, &[], 2.5, 0.9, d.exit.area).unwrap();
    assert!((o.exit.static_state.unwrap().mach - 0.4).abs() < 1e-10);
    let inlet_element = RamRecoveryInlet::new(0.97).unwrap();
    let free_stream =
        tbcc::cycle::inlet::FreeStream::new(model.air(), 20.0, 20_000.0, 220.0, 1.5).unwrap();
    let d = inlet_element.design(&free_stream, 0.5).unwrap();
    let o = inlet_element.off_design(&free_stream, d.exit.area).unwrap();
    assert!((o.exit.static_state.unwrap().mach - 0.5).abs() < 1e-10);
    let core = products(0.025, 16.0, 120_000.0, 1000.0);
    let bypass = air(38.0, 114_000.0, 420.0);
    let d = mixer::design(&model, &core, &bypass, 0.45).unwrap();
    let o = mixer::off_design(&model, &core, &bypass, &d.areas()).unwrap();
    assert!(
        o.static_pressure_residual.abs() < 1e-10,
        "{}",
        o.static_pressure_residual
    );
    assert!(
        ((o.exit.total.total_pressure() - d.exit.total.total_pressure())
            / d.exit.total.total_pressure())
        .abs()
            < 1e-10
    );
    // More bypass flow raises the bypass static pressure deficit: residual changes sign.
    let more = mixer::off_design(
        &model,
        &core,
        &bypass.with_mass_flow(40.0).unwrap(),
        &d.areas(),
    )
    .unwrap();
    assert!(more.static_pressure_residual > 0.0);
    let (sized, design) = nozzle::design(&hot, 30_000.0, 0.99).unwrap();
    let off = nozzle::off_design(&sized, &hot, 30_000.0).unwrap();
    assert!(off.flow_residual.abs() < 1e-10);
    assert!(
        (off.flow.gross_thrust - design.flow.gross_thrust).abs() < 1e-9 * design.flow.gross_thrust
    );
}

#[test]
fn nonphysical_inputs_are_errors_not_panics() {
    let model = model();
    let inlet = air(20.0, 100_000.0, 300.0);
    assert!(matches!(Duct::new(1.5), Err(GasError::OutOfRange(_))));
    assert!(Duct::new(f64::NAN).is_err());
    assert!(RamRecoveryInlet::new(1.2).is_err());
    assert!(CompressorBleed::new(0.1, 1.5, 0.5).is_err());
    assert!(Compressor::new([CompressorBleed::new(0.6, 0.5, 0.5).unwrap(); 2]).is_err());
    let compressor = Compressor::new([]).unwrap();
    assert!(compressor.design(&inlet, 0.5, 0.9, 0.3).is_err());
    assert!(compressor.design(&inlet, 4.0, 0.0, 0.3).is_err());
    assert!(compressor.design(&inlet, f64::NAN, 0.9, 0.3).is_err());
    assert!(turbine::design(&model, &inlet, &[], 0.9, 0.9, 0.3).is_err());
    assert!(splitter::design(&inlet, -1.0, 0.4, 0.4).is_err());
    assert!(Shaft::new(1.1, 0.0).is_err());
    assert!(Shaft::new(0.99, 0.0)
        .unwrap()
        .balance(&[0.0], &[1.0])
        .is_err());
    // A duct too small for its flow chokes: an error naming the areas.
    let duct = Duct::new(0.01).unwrap();
    let sized = duct.design(&inlet, 0.5).unwrap();
    assert!(matches!(
        duct.off_design(&inlet.with_mass_flow(40.0).unwrap(), sized.area),
        Err(GasError::AreaBelowChoked { .. })
    ));
    // A burner asked for a temperature below its inlet's, or beyond stoichiometric.
    let burner = Combustor::new(1.0, 0.05).unwrap();
    let hot = air(10.0, 1_000_000.0, 800.0);
    assert!(burner
        .design(&model, &hot, FuelSchedule::ExitTemperature(700.0), 0.1)
        .is_err());
    assert!(burner
        .design(&model, &hot, FuelSchedule::ExitTemperature(2900.0), 0.1)
        .is_err());
    // Bypass static pressure cannot reach the core's: mixer design fails cleanly.
    let core = products(0.025, 16.0, 120_000.0, 1000.0);
    assert!(mixer::design(&model, &core, &air(38.0, 80_000.0, 420.0), 0.45).is_err());
    // Far too little bypass area: the bypass entry chokes and the mixed flow with it,
    // an error.
    let d = mixer::design(&model, &core, &air(38.0, 114_000.0, 420.0), 0.45).unwrap();
    let squeezed = mixer::MixerAreas {
        core: d.core.area,
        bypass: 0.2 * d.bypass.area,
    };
    assert!(mixer::off_design(&model, &core, &air(38.0, 114_000.0, 420.0), &squeezed).is_err());
    // Nozzle with back pressure above the inlet total pressure.
    assert!(nozzle::design(&hot, 2_000_000.0, 0.99).is_err());
}
