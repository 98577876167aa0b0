//! The high-Mach TBCC turbofan (`tbcc_turbofan.json`, issue 12 part 3) against NASA pyCycle
//! running the same cycle (tests/data/pycycle_highmach/, made by
//! scripts/pycycle_highmach.py: same maps, design point, losses and efficiencies; CEA
//! equilibrium thermodynamics): the design point, station by station, and the Mach sweep
//! along the 50 kPa path (up at the design Tt4, down at the maximum-dry Tt4), with frozen
//! and with equilibrium burner chemistry and with the definition's monotone-cubic and
//! pyCycle's slinear (`Multilinear`) map interpolation. Tables the deviation per quantity
//! (net thrust, fuel flow, airflow, OPR, bypass ratio, N1, N2) and asserts the bounds
//! below. Points pyCycle did not converge are left out and named (the last of each
//! direction is where pyCycle stops). `cargo test --release --test
//! turbofan_pycycle_highmach -- --nocapture`.

use serde_json::Value;
use tbcc::gas::Chemistry;
use tbcc::resources;
use tbcc::turbofan::definition::{AltitudeKind, MapInterpolation};
use tbcc::turbofan::{EngineDefinition, Performance, Turbofan};

const LBF: f64 = 4.448_221_615_260_5;
const LBM: f64 = 0.453_592_37;
const FOOT: f64 = 0.3048;
const RANKINE: f64 = 5.0 / 9.0;

const QUANTITIES: [&str; 7] = ["Fn", "Wfuel", "W", "OPR", "BPR", "N1", "N2"];
/// Largest |deviation| allowed over the design point and the sweep, per quantity of
/// QUANTITIES, with equilibrium chemistry (the one comparable with pyCycle's CEA: burner
/// fuel-air ratio -0.04 % at design, frozen -1.5 %), for the definition's monotone-cubic maps
/// and for pyCycle's slinear ones: the measured worst case rounded up (BOUND_REASONS).
const BOUNDS: [(MapInterpolation, [f64; 7]); 2] = [
    (
        MapInterpolation::MonotoneCubic,
        [0.0063, 0.0065, 0.0028, 0.0053, 0.0172, 0.0031, 0.0006],
    ),
    (
        MapInterpolation::Multilinear,
        [0.0029, 0.0032, 0.0048, 0.0035, 0.0124, 0.0031, 0.0005],
    ),
];
const BOUND_REASONS: &str = "the measured worst case rounded up. With the turbines expanding \
    at equilibrium (eq-turbine) the design bypass ratio is +0.17 % of pyCycle's (it was -4.9 % \
    with frozen turbines: HPT pressure ratio +0.22 %, the LPT's specific work -0.8 %, which the \
    LP balance at a bypass ratio of 0.36 turned into +1.3 % core flow and fuel), fuel flow \
    -0.08 %. Along the path (Mach 2.2-3.1, where pyCycle converges) the largest deviations are \
    at its low end, Mach 2.2 (Fn -0.62 %, Wfuel -0.64 %, bypass ratio +1.71 % with the \
    definition's monotone-cubic maps; with pyCycle's slinear maps 0.28, 0.31 and 1.23 %)";

fn data(name: &str) -> Value {
    let path = format!(
        "{}/tests/data/pycycle_highmach/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn definition() -> EngineDefinition {
    EngineDefinition::from_json_path(resources::repository().join("engines/tbcc_turbofan.json"))
        .unwrap()
}

/// The definition's map interpolation (monotone cubic) and pyCycle's (`slinear`, its
/// Compressor and Turbine default, which scripts/pycycle_highmach.py keeps).
const INTERPOLATIONS: [MapInterpolation; 2] = [
    MapInterpolation::MonotoneCubic,
    MapInterpolation::Multilinear,
];

/// tbcc_turbofan.json designed with `chemistry` and `interpolation`.
fn engine(chemistry: Chemistry, interpolation: MapInterpolation) -> Turbofan {
    let mut definition = definition();
    definition.fuel.chemistry = chemistry;
    definition.map_interpolation = interpolation;
    Turbofan::design(definition).unwrap()
}

/// (ours / pyCycle - 1) per quantity of QUANTITIES.
fn deviations(p: &Performance, point: &Value) -> [f64; 7] {
    let field = |key: &str| point[key].as_f64().unwrap();
    let pairs = [
        (p.net_thrust_n, field("Fn_lbf") * LBF),
        (p.fuel_flow_kg_s, field("Wfuel_lbm_s") * LBM),
        (p.airflow_kg_s, field("W_inlet_lbm_s") * LBM),
        (p.overall_pressure_ratio, field("OPR")),
        (p.bypass_ratio, field("BPR")),
        (p.n1_rpm, field("LP_Nmech_rpm")),
        (p.n2_rpm, field("HP_Nmech_rpm")),
    ];
    pairs.map(|(ours, theirs)| ours / theirs - 1.0)
}

fn row(at: &str, deviations: &[f64; 7]) -> String {
    let cells: Vec<String> = deviations
        .iter()
        .map(|d| format!("{:+.2} %", 100.0 * d))
        .collect();
    format!("| {at} | {} |", cells.join(" | "))
}

/// The design point and every converged sweep point, as (label, deviations).
fn compare(engine: &Turbofan) -> Vec<(String, [f64; 7])> {
    let design = data("design");
    assert!(design["point"]["converged"].as_bool().unwrap());
    let mut rows = vec![(
        "design M 2.5".to_string(),
        deviations(engine.design_performance(), &design["point"]),
    )];
    for direction in ["up", "down"] {
        let mut solver = engine.off_design_solver();
        for point in data(&format!("mach_50kPa_{direction}"))["points"]
            .as_array()
            .unwrap()
        {
            let at = format!("M {} / {:.0} ft", point["MN"], point["alt_ft"]);
            if !point["converged"].as_bool().unwrap() {
                println!("  {at}: pyCycle stops here (not converged), left out");
                continue;
            }
            let mut target = engine.design_point();
            target.flight.mach = point["MN"].as_f64().unwrap();
            target.flight.altitude_m = point["alt_ft"].as_f64().unwrap() * FOOT;
            target.flight.altitude_kind = AltitudeKind::Geopotential;
            target.tt4_k = point["T4_R"].as_f64().unwrap() * RANKINE;
            let solution = engine
                .solve_continued(&mut solver, &target)
                .unwrap_or_else(|e| panic!("{at}: {e}"));
            rows.push((at, deviations(&solution.performance, point)));
        }
    }
    rows
}

#[test]
fn high_mach_turbofan_against_pycycle_at_design_and_along_the_50_kpa_path() {
    let mut largest = [[0.0_f64; 7]; BOUNDS.len()];
    for (chemistry, interpolation) in [Chemistry::Frozen, Chemistry::Equilibrium]
        .into_iter()
        .flat_map(|c| INTERPOLATIONS.map(|i| (c, i)))
    {
        let engine = engine(chemistry, interpolation);
        println!(
            "{chemistry:?}, {interpolation:?} maps: deviation from pyCycle (ours / pyCycle - 1)"
        );
        println!("| point | {} |", QUANTITIES.join(" | "));
        println!("|---|{}", "---|".repeat(QUANTITIES.len()));
        let (ours, theirs) = (engine.design_performance(), &data("design")["point"]);
        println!(
            "design turbine pressure ratios (ours / pyCycle): HPT {:.4} / {:.4}, LPT {:.4} / {:.4}; bypass ratio {:.4} / {:.4}",
            ours.hpt_pressure_ratio,
            theirs["hpt_PR"].as_f64().unwrap(),
            ours.lpt_pressure_ratio,
            theirs["lpt_PR"].as_f64().unwrap(),
            ours.bypass_ratio,
            theirs["BPR"].as_f64().unwrap()
        );
        let rows = compare(&engine);
        let mut worst: [(f64, String); 7] = Default::default();
        for (at, deviations) in &rows {
            println!("{}", row(at, deviations));
            for (worst, d) in worst.iter_mut().zip(deviations) {
                if d.abs() > worst.0.abs() {
                    *worst = (*d, at.clone());
                }
            }
        }
        for (name, (d, at)) in QUANTITIES.iter().zip(&worst) {
            println!("  worst {name}: {:+.2} % at {at}", 100.0 * d);
        }
        let bounded = BOUNDS.iter().position(|(i, _)| *i == interpolation);
        if let (Chemistry::Equilibrium, Some(case)) = (chemistry, bounded) {
            largest[case] = worst.map(|(d, _)| d.abs());
        }
    }
    println!("bounds: {BOUND_REASONS}");
    for ((interpolation, bounds), largest) in BOUNDS.iter().zip(largest) {
        for ((name, largest), bound) in QUANTITIES.iter().zip(largest).zip(bounds) {
            assert!(
                largest <= *bound,
                "{interpolation:?} maps, {name}: |deviation| {largest} above {bound}"
            );
        }
    }
}

/// psi in Pa, for pyCycle's turbine flow scalar s_Wp (lbm sqrt(R)/(s psi)).
const PSI: f64 = 6_894.757_293_168_361;

/// The design comparison's groups: name, largest |deviation| allowed (the measured worst
/// over frozen and equilibrium chemistry and both map interpolations, rounded up) and what
/// the group holds.
const DESIGN_GROUPS: [(&str, f64, &str); 9] = [
    (
        "upstream",
        3e-4,
        "stations 0-21, every quantity (measured 0.023 %: Tt, the air's thermodynamic data)",
    ),
    (
        "compression",
        3e-4,
        "stations 22-4 and 13-16: Pt, Tt, Ps, Mach (0.022 %)",
    ),
    (
        "split flows",
        0.041,
        "stations 22-55 and 13-16: W and area (bypass -4.04 %, core +1.51 %: the bypass ratio)",
    ),
    (
        "turbine exits",
        0.0062,
        "stations 44-55: Pt, Tt, Ps, Mach (LPT exit Tt -0.602 %, HPT exit Pt -0.262 %: frozen expansion)",
    ),
    (
        "mixed",
        0.0014,
        "stations 6-7, every quantity, nozzle throat, Fg, Fn (mixer exit area -0.133 %, the \
         sum of the entry areas, which follow the split)",
    ),
    (
        "bypass ratio",
        0.055,
        "the splitter's bypass ratio (-5.455 % frozen, -4.860 % equilibrium)",
    ),
    (
        "mixer balance",
        1e-3,
        "mixer ER, core- and bypass-entry static pressure, core-entry Mach (-0.093 %)",
    ),
    (
        "bleeds",
        0.016,
        "cooling flows (the core flow, +1.51 %) and pressure",
    ),
    (
        "compressor scalers",
        2e-4,
        "fan, LPC, HPC s_PR, s_eff, s_Nc with pyCycle's slinear maps (0.012 %); with monotone \
         cubic maps they are tabled, not bounded (fan s_PR -0.16 %: the design map point is \
         between the map's lines)",
    ),
];

/// The design point station by station against pyCycle's
/// (tests/data/pycycle_highmach/design_stations.json, `scripts/pycycle_highmach.py
/// stations`): Pt, Tt, W, Ps, Mach and area at every station 0-7, the splitter's bypass
/// ratio, the mixer's entry static pressures, the machines (pressure ratio, efficiency,
/// power, map scalers), the bleeds, the nozzle throat, thrust and fuel, with frozen and
/// equilibrium chemistry and both map interpolations. Tables every deviation (ours /
/// pyCycle - 1) and asserts DESIGN_GROUPS.
#[test]
fn high_mach_design_point_station_by_station_against_pycycle() {
    let data = data("design_stations");
    assert!(data["residual_norm"].as_f64().unwrap() < 1e-6);
    let theirs = |v: &Value, key: &str| v[key].as_f64().unwrap();
    // From pyCycle's English-unit scalars to ours (SI, maps in their published units).
    let scaler_unit = |key: &str| match key {
        "s_Wc" => LBM,
        "s_Wp" => LBM * RANKINE.sqrt() / PSI,
        "s_Np" => 1.0 / RANKINE.sqrt(),
        _ => 1.0,
    };
    let mut worst: Vec<Worst> = vec![Worst::default(); DESIGN_GROUPS.len()];
    let mut see = |group: &str, deviation: f64, at: &str| {
        let index = DESIGN_GROUPS.iter().position(|g| g.0 == group).unwrap();
        worst[index].see(deviation, at);
    };
    for (chemistry, interpolation) in [Chemistry::Frozen, Chemistry::Equilibrium]
        .into_iter()
        .flat_map(|c| INTERPOLATIONS.map(|i| (c, i)))
    {
        let engine = engine(chemistry, interpolation);
        let state = engine.sizing().design_state();
        let ours = state.stations();
        let performance = engine.design_performance();
        let case = format!("{chemistry:?}, {interpolation:?}");
        println!("{case} maps: design stations, ours / pyCycle - 1");
        println!("| station | pyCycle port | Pt | Tt | W | Ps | Mach | area |");
        println!("|---|---|---|---|---|---|---|---|");
        for station in data["stations"].as_array().unwrap() {
            let name = station["station"].as_str().unwrap();
            let mut mine = *ours.iter().find(|s| s.station == name).unwrap();
            if name == "55" {
                // Our 55 reports the mixer's core entry (compared below); pyCycle's port
                // is the LPT duct exit at its design Mach number.
                let duct = &state.lpt_duct;
                let statics = duct.static_state.unwrap();
                (mine.area_m2, mine.static_pressure_pa, mine.mach) =
                    (Some(duct.area), Some(statics.pressure), Some(statics.mach));
            }
            let d = |ours: Option<f64>, key: &str| Some(ours? / station[key].as_f64()? - 1.0);
            let cells = [
                d(Some(mine.total_pressure_pa), "Pt_Pa"),
                d(Some(mine.total_temperature_k), "Tt_K"),
                d(Some(mine.mass_flow_kg_s), "W_kg_s"),
                d(mine.static_pressure_pa, "Ps_Pa"),
                d(mine.mach, "MN"),
                d(mine.area_m2, "area_m2"),
            ];
            let text: Vec<String> = cells
                .iter()
                .map(|c| c.map_or("-".into(), |d| format!("{:+.3} %", 100.0 * d)))
                .collect();
            println!(
                "| {name} | {} | {} |",
                station["port"].as_str().unwrap(),
                text.join(" | ")
            );
            let at = format!("station {name}, {case}");
            for (quantity, cell) in cells.iter().enumerate() {
                let flow_or_area = quantity == 2 || quantity == 5;
                let group = match name {
                    "0" | "1" | "2" | "21" => "upstream",
                    "6" | "61" | "7" => "mixed",
                    _ if flow_or_area => "split flows",
                    "44" | "45" | "5" | "55" => "turbine exits",
                    _ => "compression",
                };
                see(group, cell.unwrap_or(0.0), &at);
            }
        }
        let core_entry = state.mixer.core.static_state.unwrap();
        let bypass_entry = state.mixer.bypass.static_state.unwrap();
        let mixer = &data["mixer_core_entry"];
        let bleeds = &data["bleeds"];
        let cycle = [
            (
                "bypass ratio",
                "BPR",
                performance.bypass_ratio,
                theirs(&data, "BPR"),
            ),
            (
                "mixer balance",
                "mixer ER",
                performance.mixer_extraction_ratio,
                theirs(&data, "mixer_ER"),
            ),
            (
                "mixer balance",
                "mixer core entry Ps",
                core_entry.pressure,
                theirs(mixer, "Ps_Pa"),
            ),
            (
                "mixer balance",
                "mixer bypass entry Ps",
                bypass_entry.pressure,
                theirs(&data["stations"][16], "Ps_Pa"),
            ),
            (
                "mixer balance",
                "mixer core entry Mach",
                core_entry.mach,
                theirs(mixer, "MN"),
            ),
            (
                "split flows",
                "mixer core entry area",
                state.mixer.core.area,
                theirs(mixer, "area_m2"),
            ),
            (
                "bleeds",
                "LPT cooling W",
                state.hpc.bleeds[0].mass_flow(),
                theirs(&bleeds["lpt_cooling"], "W_kg_s"),
            ),
            (
                "bleeds",
                "LPT cooling Pt",
                state.hpc.bleeds[0].total_pressure(),
                theirs(&bleeds["lpt_cooling"], "Pt_Pa"),
            ),
            (
                "bleeds",
                "HPT cooling W",
                state.bleed.bleeds[0].mass_flow(),
                theirs(&bleeds["hpt_cooling"], "W_kg_s"),
            ),
            (
                "mixed",
                "nozzle throat area",
                performance.nozzle_throat_area_m2,
                theirs(&data, "nozzle_throat_area_m2"),
            ),
            (
                "mixed",
                "Fg",
                performance.gross_thrust_n,
                theirs(&data, "Fg_N"),
            ),
            (
                "mixed",
                "Fn",
                performance.net_thrust_n,
                theirs(&data, "Fn_N"),
            ),
            // Tabled, not bounded here: the sweep bounds fuel flow.
            (
                "",
                "burner FAR",
                performance.burner_fuel_air_ratio,
                theirs(&data, "burner_FAR"),
            ),
            (
                "",
                "Wfuel",
                performance.fuel_flow_kg_s,
                theirs(&data, "Wfuel_kg_s"),
            ),
        ];
        for (group, name, ours, theirs) in cycle {
            let d = ours / theirs - 1.0;
            println!("  {name}: {ours:.6} / {theirs:.6} ({:+.3} %)", 100.0 * d);
            if !group.is_empty() {
                see(group, d, &format!("{name}, {case}"));
            }
        }
        let maps = engine.maps();
        let p = performance;
        let machines = [
            (
                "fan",
                maps.fan.scalars(),
                p.fan_pressure_ratio,
                p.fan_efficiency,
                p.fan_power_w,
            ),
            (
                "lpc",
                maps.lpc.scalars(),
                p.lpc_pressure_ratio,
                p.lpc_efficiency,
                p.lpc_power_w,
            ),
            (
                "hpc",
                maps.hpc.scalars(),
                p.hpc_pressure_ratio,
                p.hpc_efficiency,
                p.hpc_power_w,
            ),
            (
                "hpt",
                maps.hpt.scalars(),
                p.hpt_pressure_ratio,
                p.hpt_efficiency,
                p.hpt_power_w,
            ),
            (
                "lpt",
                maps.lpt.scalars(),
                p.lpt_pressure_ratio,
                p.lpt_efficiency,
                p.lpt_power_w,
            ),
        ];
        for (name, scalars, pressure_ratio, efficiency, power) in machines {
            let machine = &data["machines"][name];
            let compressor = !name.ends_with('t');
            let (flow, speed) = if compressor {
                ("s_Wc", "s_Nc")
            } else {
                ("s_Wp", "s_Np")
            };
            let rows = [
                ("PR", pressure_ratio, theirs(machine, "PR")),
                ("eff", efficiency, theirs(machine, "eff")),
                ("power", power, theirs(machine, "power_W").abs()),
                ("s_PR", scalars.pressure_ratio, theirs(machine, "s_PR")),
                ("s_eff", scalars.efficiency, theirs(machine, "s_eff")),
                (
                    flow,
                    scalars.flow,
                    theirs(machine, flow) * scaler_unit(flow),
                ),
                (
                    speed,
                    scalars.speed,
                    theirs(machine, speed) * scaler_unit(speed),
                ),
            ];
            let cells: Vec<String> = rows
                .iter()
                .map(|(key, ours, theirs)| {
                    let d = ours / theirs - 1.0;
                    let bounded = compressor
                        && interpolation == MapInterpolation::Multilinear
                        && ["s_PR", "s_eff", "s_Nc"].contains(key);
                    if bounded {
                        see("compressor scalers", d, &format!("{name} {key}, {case}"));
                    }
                    format!("{key} {:+.3} %", 100.0 * d)
                })
                .collect();
            println!("  {name}: {}", cells.join(", "));
        }
    }
    println!("worst per group over both chemistries and interpolations:");
    for ((name, bound, what), worst) in DESIGN_GROUPS.iter().zip(&worst) {
        println!(
            "  {name}: {:+.3} % at {} (bound {:.3} %: {what})",
            100.0 * worst.deviation,
            worst.at,
            100.0 * bound
        );
    }
    for ((name, bound, _), worst) in DESIGN_GROUPS.iter().zip(&worst) {
        assert!(
            worst.deviation.abs() <= *bound,
            "{name}: {} at {} above {bound}",
            worst.deviation,
            worst.at
        );
    }
}

/// The largest |deviation| seen and where.
#[derive(Debug, Default, Clone)]
struct Worst {
    deviation: f64,
    at: String,
}

impl Worst {
    fn see(&mut self, deviation: f64, at: &str) {
        if deviation.abs() > self.deviation.abs() {
            *self = Worst {
                deviation,
                at: at.to_string(),
            };
        }
    }
}
