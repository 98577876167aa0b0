//! The inlet without steps in flight Mach number (issue 14 item 3): at a fixed corrected-flow
//! demand the engine-face recovery, the flows and the installation drag (spillage + bleed +
//! bypass, as a coefficient on q0 A_c) change by bounded amounts between Mach numbers 0.001
//! apart from Mach 0.3 to 4.5 on the 50 kPa path, through Mach 1 (subsonic spillage to
//! supersonic capture) and the start of the ramp schedule. Demands from 30 % to 110 % of the
//! critical supply at Mach 1, with the default bypass capacity and the plant's (0.5). The
//! unstart of the mixed-compression inlet (the terminal shock reaching the lip above the
//! schedule start) and the restart are held to the same bounds: the terminal shock moves
//! between the throat and the lip over the stability-bypass band, so neither is a jump.
//! The number of unstart changes is printed.

use tbcc::flight::FlightState;
use tbcc::inlet::drag::installation_drag;
use tbcc::inlet::{EngineDemand, Inlet, InletParameters, InletSolution};
use tbcc::installation::constant_dynamic_pressure_altitude;

/// Mach step of the sweep.
const MACH_STEP: f64 = 0.001;
/// Largest change of the drag coefficient D/(q0 A_c) per Mach step (a slope of 5 per unit
/// Mach number).
const MAX_DRAG_COEFFICIENT_STEP: f64 = 5e-3;
/// Largest change of the recovery and of the flows over the critical supply per Mach step.
const MAX_FRACTION_STEP: f64 = 5e-3;

fn solve(inlet: &Inlet, mach: f64, demand: f64) -> InletSolution {
    let altitude = constant_dynamic_pressure_altitude(mach, 50e3).unwrap();
    let flight = FlightState::new(mach, altitude, 0.0).unwrap();
    inlet
        .solve(&flight, EngineDemand::CorrectedFlow(demand))
        .unwrap()
}

/// Drag coefficient, recovery and flow fractions of one point.
fn figures(inlet: &Inlet, solution: &InletSolution) -> [f64; 4] {
    let drag = installation_drag(inlet, solution).unwrap().total;
    let free = &solution.free_stream_static;
    let q = 0.5 * free.density * free.velocity * free.velocity;
    let area = inlet.parameters().capture_area;
    // Flows over the critical supply of the same flight condition, which (unlike the
    // capture-area flow) does not vanish at low Mach numbers.
    let reference_flow = inlet
        .solve(&solution.flight, EngineDemand::Critical)
        .unwrap()
        .engine_flow;
    [
        drag / (q * area),
        solution.total_pressure_recovery,
        solution.engine_flow / reference_flow,
        solution.captured_flow / reference_flow,
    ]
}

#[test]
fn inlet_figures_are_continuous_in_flight_mach_number() {
    const NAMES: [&str; 4] = [
        "drag coefficient",
        "recovery",
        "engine flow ratio",
        "captured flow ratio",
    ];
    let mut failures = Vec::new();
    for bypass_capacity in [InletParameters::default().bypass_capacity, 0.5] {
        let inlet = Inlet::new(
            tbcc::gas::GasModel::thermally_perfect_jet_a(),
            InletParameters {
                bypass_capacity,
                ..InletParameters::default()
            },
        )
        .unwrap();
        let sonic_supply = {
            let altitude = constant_dynamic_pressure_altitude(1.0, 50e3).unwrap();
            let flight = FlightState::new(1.0, altitude, 0.0).unwrap();
            inlet
                .solve(&flight, EngineDemand::Critical)
                .unwrap()
                .engine_corrected_flow
        };
        for fraction in [0.3, 0.5, 0.65, 0.8, 0.9, 1.0, 1.1] {
            let demand = fraction * sonic_supply;
            let mut worst = [(0.0, 0.0); 4];
            let mut unstarts = 0;
            let mut previous = solve(&inlet, 0.3, demand);
            for k in 1..=4200 {
                let mach = 0.3 + MACH_STEP * f64::from(k);
                let solution = solve(&inlet, mach, demand);
                if solution.unstart != previous.unstart {
                    unstarts += 1;
                }
                let (a, b) = (figures(&inlet, &previous), figures(&inlet, &solution));
                for (j, w) in worst.iter_mut().enumerate() {
                    let change = (b[j] - a[j]).abs();
                    if change > w.0 {
                        *w = (change, mach);
                    }
                }
                previous = solution;
            }
            println!(
                "bypass capacity {bypass_capacity}, demand {fraction} of the Mach-1 supply: \
                 unstart changes {unstarts}"
            );
            for (j, (change, mach)) in worst.iter().enumerate() {
                println!("  largest {} step {change:.2e} at Mach {mach:.3}", NAMES[j]);
                let bound = if j == 0 {
                    MAX_DRAG_COEFFICIENT_STEP
                } else {
                    MAX_FRACTION_STEP
                };
                if *change > bound {
                    failures.push(format!(
                        "capacity {bypass_capacity} demand {fraction}: {} steps by {change:.2e} \
                         at Mach {mach:.3}",
                        NAMES[j]
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Demand fraction step of the restart sweep.
const DEMAND_STEP: f64 = 1e-3;

/// The restart and the unstart are continuous in the engines' demand: at fixed flight
/// conditions (Mach 1.2-3, 50 kPa path, plant bypass capacity 0.5) a demand falling from
/// 110 % to 5 % of the critical supply moves the terminal shock from the throat through the
/// stability-bypass band to the lip without a jump in recovery, flows or drag, nothing
/// spills while the shock is inside the cowl, and the stability bypass takes the excess
/// the doors cannot.
#[test]
fn terminal_shock_travels_continuously_from_the_throat_to_the_lip() {
    let inlet = Inlet::new(
        tbcc::gas::GasModel::thermally_perfect_jet_a(),
        InletParameters {
            bypass_capacity: 0.5,
            ..InletParameters::default()
        },
    )
    .unwrap();
    let mut failures = Vec::new();
    for mach in [1.2, 1.6, 2.0, 3.0] {
        let altitude = constant_dynamic_pressure_altitude(mach, 50e3).unwrap();
        let flight = FlightState::new(mach, altitude, 0.0).unwrap();
        let supply = inlet
            .solve(&flight, EngineDemand::Critical)
            .unwrap()
            .engine_corrected_flow;
        let mut previous = solve(&inlet, mach, 1.1 * supply);
        let mut worst = [0.0f64; 4];
        let (mut inside, mut expelled) = (0, 0);
        for k in 1..=1050 {
            let demand = (1.1 - DEMAND_STEP * f64::from(k)) * supply;
            let solution = solve(&inlet, mach, demand);
            let (a, b) = (figures(&inlet, &previous), figures(&inlet, &solution));
            for (w, (x, y)) in worst.iter_mut().zip(a.iter().zip(&b)) {
                *w = w.max((y - x).abs());
            }
            let doors = inlet.parameters().bypass_capacity * solution.geometric_capture_flow;
            if solution.terminal_shock_expelled {
                expelled += 1;
            } else if solution.bypass_flow > doors * (1.0 + 1e-9) {
                inside += 1;
                let lip_flow = solution.geometric_capture_flow;
                if (solution.captured_flow - lip_flow).abs() > 1e-9 * lip_flow {
                    failures.push(format!(
                        "Mach {mach}, demand {demand:.2}: the shock is inside the cowl but \
                         {:.3} kg/s spill behind it",
                        lip_flow - solution.captured_flow
                    ));
                }
            }
            previous = solution;
        }
        println!(
            "Mach {mach}: {inside} demands with the shock inside the cowl and the stability \
             bypass open, {expelled} expelled; largest change per {DEMAND_STEP} of the supply: \
             drag coefficient {:.2e}, recovery {:.2e}, engine flow {:.2e}, captured flow {:.2e}",
            worst[0], worst[1], worst[2], worst[3]
        );
        if worst[0] > MAX_DRAG_COEFFICIENT_STEP || worst[1..].iter().any(|w| *w > MAX_FRACTION_STEP)
        {
            failures.push(format!("Mach {mach}: a jump in demand: {worst:?}"));
        }
        if inside == 0 || expelled == 0 {
            failures.push(format!(
                "Mach {mach}: {inside} demands with the stability bypass open, {expelled} expelled"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
