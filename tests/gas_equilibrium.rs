//! The chemical-equilibrium model against pyCycle's CEA-method solver
//! (tests/data/equilibrium_pycycle.csv, made by scripts/equilibrium_reference.py):
//! adiabatic flame temperatures over fuel-air ratio 0.01-0.067, inlet 300-1200 K,
//! 1-10 atm within 2 K; equilibrium cp and gamma_s within 0.5 % on the flames, on
//! fixed-temperature states from 1000 K to 3000 K at 0.1-10 atm and on isentropic
//! expansions. Each test prints its worst case.

use tbcc::gas::equilibrium::{
    equilibrate_hp, equilibrate_sp, equilibrate_tp, Elements, EquilibriumError, EquilibriumFuel,
    EquilibriumState, Reactants,
};

/// One row of the reference file, by column name.
struct Case {
    columns: Vec<(String, f64)>,
    kind: String,
}

impl Case {
    fn get(&self, name: &str) -> f64 {
        self.columns
            .iter()
            .find(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("column {name} missing"))
            .1
    }

    /// The element amounts pyCycle was given (mol/kg, C H O N Ar).
    fn elements(&self) -> Elements {
        Elements::new(["C", "H", "O", "N", "Ar"].map(|e| self.get(&format!("b0_{e}")))).unwrap()
    }
}

fn reference(kind: &str) -> Vec<Case> {
    let text = include_str!("data/equilibrium_pycycle.csv");
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let cases: Vec<Case> = lines
        .map(|line| {
            let fields: Vec<&str> = line.split(',').collect();
            Case {
                kind: fields[0].to_string(),
                columns: header[1..]
                    .iter()
                    .zip(&fields[1..])
                    .map(|(n, v)| (n.clone(), v.parse().unwrap()))
                    .collect(),
            }
        })
        .filter(|c| c.kind == kind)
        .collect();
    assert!(!cases.is_empty(), "no {kind} cases");
    cases
}

/// Largest deviation of one quantity over a sweep, with where it occurred.
#[derive(Default)]
struct Worst {
    value: f64,
    at: String,
}

impl Worst {
    fn update(&mut self, deviation: f64, at: &str) {
        if deviation.abs() >= self.value.abs() {
            self.value = deviation;
            self.at = at.to_string();
        }
    }
}

fn relative(ours: f64, theirs: f64) -> f64 {
    ours / theirs - 1.0
}

/// Deviations of temperature (K), cp, gamma_s and molar mass (relative).
fn compare(
    state: &EquilibriumState,
    case: &Case,
    at: &str,
    worst: &mut [Worst; 4],
) -> (f64, f64, f64) {
    let dt = state.temperature() - case.get("T");
    let dcp = relative(state.cp_equilibrium(), case.get("cp"));
    let dgamma = relative(state.gamma_s(), case.get("gamma_s"));
    worst[0].update(dt, at);
    worst[1].update(dcp, at);
    worst[2].update(dgamma, at);
    worst[3].update(relative(state.molar_mass(), case.get("molar_mass")), at);
    (dt, dcp, dgamma)
}

fn report(sweep: &str, worst: &[Worst; 4]) {
    println!("{sweep}: worst deviations from pyCycle (CEA method)");
    println!("  T          {:+.3} K   at {}", worst[0].value, worst[0].at);
    println!(
        "  cp_eq      {:+.4} %  at {}",
        100.0 * worst[1].value,
        worst[1].at
    );
    println!(
        "  gamma_s    {:+.4} %  at {}",
        100.0 * worst[2].value,
        worst[2].at
    );
    println!(
        "  molar mass {:+.4} %  at {}",
        100.0 * worst[3].value,
        worst[3].at
    );
}

#[test]
fn adiabatic_flame_temperatures_match_pycycle_within_2_k() {
    let mut worst: [Worst; 4] = Default::default();
    for case in reference("hp") {
        let (t_in, p, far) = (case.get("t_in"), case.get("p"), case.get("far"));
        let at = format!("T_in {t_in} K, p {:.0} kPa, f {far}", p / 1e3);
        let reactants = Reactants::air_and_fuel(t_in, &EquilibriumFuel::JET_A, far).unwrap();
        // Our reactants are pyCycle's: the same element amounts and enthalpy.
        let b0 = case.elements().amounts();
        for (ours, theirs) in reactants.elements.amounts().iter().zip(b0) {
            assert!((ours - theirs).abs() <= 1e-8 * theirs.max(1.0), "{at}");
        }
        assert!(
            (reactants.enthalpy - case.get("h")).abs() < 1e-3 * 1e3,
            "{at}"
        );
        let state = equilibrate_hp(&reactants.elements, reactants.enthalpy, p, None).unwrap();
        let (dt, dcp, dgamma) = compare(&state, &case, &at, &mut worst);
        assert!(
            dt.abs() <= 2.0,
            "{at}: T {} vs {}",
            state.temperature(),
            case.get("T")
        );
        assert!(dcp.abs() <= 5e-3, "{at}: cp {dcp:e}");
        assert!(dgamma.abs() <= 5e-3, "{at}: gamma_s {dgamma:e}");
    }
    report("adiabatic flames (84 cases)", &worst);
}

#[test]
fn fixed_temperature_states_match_pycycle() {
    let mut worst: [Worst; 4] = Default::default();
    let mut worst_enthalpy = Worst::default();
    for case in reference("tp") {
        let (t, p, far) = (case.get("T"), case.get("p"), case.get("far"));
        let at = format!("T {t} K, p {:.1} kPa, f {far}", p / 1e3);
        let state = equilibrate_tp(&case.elements(), t, p, None).unwrap();
        let (_, dcp, dgamma) = compare(&state, &case, &at, &mut worst);
        let dh = state.enthalpy() - case.get("h");
        worst_enthalpy.update(dh, &at);
        assert!(dcp.abs() <= 5e-3, "{at}: cp {dcp:e}");
        assert!(dgamma.abs() <= 5e-3, "{at}: gamma_s {dgamma:e}");
        assert!(
            dh.abs() <= 1e-3 * state.cp_equilibrium() * t,
            "{at}: h off by {dh} J/kg"
        );
    }
    report("fixed T and p (45 cases)", &worst);
    println!(
        "  h          {:+.1} J/kg at {}",
        worst_enthalpy.value, worst_enthalpy.at
    );

    // pyCycle's species standard state is 1 atm, not the data's 1 bar: posed at
    // the pressure divided by 1.01325 (its ln(p/p0) is ln(p/1 atm)), the same states show
    // what remains of the difference.
    let mut shifted: [Worst; 4] = Default::default();
    let mut shifted_enthalpy = Worst::default();
    for case in reference("tp") {
        let (t, p, far) = (case.get("T"), case.get("p"), case.get("far"));
        let at = format!("T {t} K, p {:.1} kPa, f {far}", p / 1e3);
        let state = equilibrate_tp(&case.elements(), t, p / 1.01325, None).unwrap();
        let (_, dcp, dgamma) = compare(&state, &case, &at, &mut shifted);
        let dh = state.enthalpy() - case.get("h");
        shifted_enthalpy.update(dh, &at);
        assert!(
            dcp.abs() <= 1e-4 && dgamma.abs() <= 1e-4,
            "{at}: {dcp:e} {dgamma:e}"
        );
        assert!(dh.abs() <= 10.0, "{at}: h off by {dh} J/kg");
    }
    report(
        "fixed T and p, with pyCycle's 1 atm standard state",
        &shifted,
    );
    println!(
        "  h          {:+.1} J/kg at {}",
        shifted_enthalpy.value, shifted_enthalpy.at
    );
}

#[test]
fn isentropic_expansions_match_pycycle() {
    // Each expansion starts from the flame at 900 K, 10 atm. pyCycle's entropies refer
    // to 1 atm instead of the species data's 1 bar, so the start is our own flame state
    // and the expansion keeps our entropy: the comparison is of the end temperatures.
    let mut worst: [Worst; 4] = Default::default();
    for case in reference("sp") {
        let (p, far) = (case.get("p"), case.get("far"));
        let at = format!("p {:.1} kPa, f {far}", p / 1e3);
        let reactants =
            Reactants::air_and_fuel(case.get("t_in"), &EquilibriumFuel::JET_A, far).unwrap();
        let flame = equilibrate_hp(
            &reactants.elements,
            reactants.enthalpy,
            10.0 * 101_325.0,
            None,
        )
        .unwrap();
        let state = equilibrate_sp(&reactants.elements, flame.entropy(), p, None).unwrap();
        let (dt, dcp, dgamma) = compare(&state, &case, &at, &mut worst);
        assert!(dt.abs() <= 2.0, "{at}: T {dt}");
        assert!(dcp.abs() <= 5e-3 && dgamma.abs() <= 5e-3, "{at}");
    }
    report("isentropic expansions from 10 atm (6 cases)", &worst);
}

#[test]
fn the_three_problems_agree_with_each_other() {
    // An HP state re-solved as TP and SP returns the same state.
    let reactants = Reactants::air_and_fuel(800.0, &EquilibriumFuel::JET_A, 0.05).unwrap();
    let hp = equilibrate_hp(&reactants.elements, reactants.enthalpy, 5e5, None).unwrap();
    let tp = equilibrate_tp(&reactants.elements, hp.temperature(), 5e5, None).unwrap();
    let sp = equilibrate_sp(&reactants.elements, hp.entropy(), 5e5, None).unwrap();
    assert!((tp.enthalpy() - reactants.enthalpy).abs() < 1e-3);
    assert!((sp.temperature() - hp.temperature()).abs() < 1e-6);
    for (a, b) in hp.mole_fractions().iter().zip(tp.mole_fractions()) {
        assert!((a - b).abs() < 1e-10);
    }
    // The element balance holds.
    let moles = hp.moles();
    let b0 = reactants.elements.amounts();
    for (e, amount) in b0.iter().enumerate() {
        let sum: f64 = tbcc::gas::equilibrium::data::SPECIES
            .iter()
            .zip(moles)
            .map(|(s, n)| s.atoms[e] * n)
            .sum();
        assert!(
            (sum - amount).abs() <= 1e-9 * amount.max(1e-3),
            "element {e}"
        );
    }
}

#[test]
fn equilibrium_cp_is_the_temperature_derivative_of_the_enthalpy() {
    // cp_eq and gamma_s from RP-1311's derivative relations against finite differences
    // of TP and SP solves, over the flame range: a check independent of pyCycle.
    let mut worst_cp: f64 = 0.0;
    let mut worst_gamma: f64 = 0.0;
    for far in [0.0, 0.03, 0.0676] {
        let elements = Reactants::air_and_fuel(300.0, &EquilibriumFuel::JET_A, far)
            .unwrap()
            .elements;
        for t in [600.0, 1500.0, 2200.0, 2800.0, 3500.0] {
            for p in [2e3, 1e5, 5e6] {
                let state = equilibrate_tp(&elements, t, p, None).unwrap();
                let dt = 1e-3 * t;
                let up = equilibrate_tp(&elements, t + dt, p, Some(&state)).unwrap();
                let down = equilibrate_tp(&elements, t - dt, p, Some(&state)).unwrap();
                let cp = (up.enthalpy() - down.enthalpy()) / (2.0 * dt);
                worst_cp = worst_cp.max(relative(state.cp_equilibrium(), cp).abs());
                // gamma_s = dln p / dln rho along the isentrope.
                let dp = 1e-4 * p;
                let s = state.entropy();
                let high = equilibrate_sp(&elements, s, p + dp, Some(&state)).unwrap();
                let low = equilibrate_sp(&elements, s, p - dp, Some(&state)).unwrap();
                let gamma = ((p + dp) / (p - dp)).ln() / (high.density() / low.density()).ln();
                worst_gamma = worst_gamma.max(relative(state.gamma_s(), gamma).abs());
            }
        }
    }
    println!(
        "cp_eq vs dh/dT: worst {worst_cp:.2e}; gamma_s vs dln p/dln rho: worst {worst_gamma:.2e}"
    );
    assert!(worst_cp < 1e-4, "{worst_cp}");
    assert!(worst_gamma < 1e-4, "{worst_gamma}");
}

#[test]
fn bad_input_gets_a_range_error_naming_it() {
    let elements = Reactants::air_and_fuel(300.0, &EquilibriumFuel::JET_A, 0.03)
        .unwrap()
        .elements;
    let range = |result: Result<EquilibriumState, EquilibriumError>| match result {
        Err(EquilibriumError::OutOfRange(error)) => error,
        other => panic!("expected a range error, got {other:?}"),
    };
    assert_eq!(
        range(equilibrate_tp(&elements, 150.0, 1e5, None)).quantity,
        "temperature, K"
    );
    assert!(range(equilibrate_tp(&elements, f64::NAN, 1e5, None))
        .value
        .is_nan());
    assert_eq!(
        range(equilibrate_tp(&elements, 1000.0, 0.0, None)).quantity,
        "pressure, Pa"
    );
    assert_eq!(
        range(equilibrate_hp(&elements, f64::INFINITY, 1e5, None)).quantity,
        "enthalpy, J/kg"
    );
    // An enthalpy beyond 6000 K names the enthalpy range.
    let error = range(equilibrate_hp(&elements, 3e7, 1e5, None));
    assert_eq!(error.quantity, "enthalpy, J/kg");
    assert!(error.max < 3e7 && error.min < error.max);
    assert!(Reactants::air_and_fuel(300.0, &EquilibriumFuel::JET_A, 0.2).is_err());
    assert!(Reactants::air_and_fuel(100.0, &EquilibriumFuel::JET_A, 0.02).is_err());
    assert!(Elements::new([0.0, 0.0, 0.0, 10.0, 0.0]).is_err());
    assert!(Elements::new([f64::NAN, 0.0, 10.0, 10.0, 0.0]).is_err());
    assert!(EquilibriumFuel::new(0.0, 4.0, 0.0).is_err());
}

#[test]
fn frozen_flames_are_hotter_than_equilibrium_by_the_dissociation() {
    // The frozen lean-products model with the same heating value (43.35 MJ/kg, that of
    // the equilibrium fuel's formation enthalpy) against the equilibrium flame: equal
    // where nothing dissociates, hotter where dissociation absorbs heat.
    let fuel = EquilibriumFuel::JET_A;
    let frozen = tbcc::gas::GasModel::thermally_perfect(
        tbcc::gas::Fuel::new(23.0 / 12.0, 43.352e6).unwrap(),
    );
    println!("frozen minus equilibrium adiabatic flame temperature, K:");
    println!("  T_in  p atm   f=0.01   f=0.03   f=0.05   f=0.067");
    for t_in in [300.0, 600.0, 900.0, 1200.0] {
        for p_atm in [1.0, 10.0] {
            let mut row = format!("  {t_in:4.0}  {p_atm:5.1}");
            for far in [0.01, 0.03, 0.05, 0.067] {
                let reactants = Reactants::air_and_fuel(t_in, &fuel, far).unwrap();
                let equilibrium = equilibrate_hp(
                    &reactants.elements,
                    reactants.enthalpy,
                    p_atm * 101_325.0,
                    None,
                )
                .unwrap();
                let products = frozen.gas(far).unwrap();
                let h = (frozen.air().enthalpy(t_in).unwrap() + far * 43.352e6) / (1.0 + far);
                // Beyond the frozen model's 3000 K limit it returns a range error.
                match products.temperature_from_enthalpy(h) {
                    Ok(t_frozen) => {
                        let excess = t_frozen - equilibrium.temperature();
                        row += &format!(" {excess:8.1}");
                        assert!(excess > -1.0, "T_in {t_in}, {p_atm} atm, f {far}: {excess}");
                    }
                    Err(_) => row += "  >3000 K",
                }
            }
            println!("{row}");
        }
    }
}
