//! Map lookups, map scaling and surge margins against NASA pyCycle's published mixed-flow
//! turbofan (om-pycycle 4.4.0, example `mixedflow_turbofan`; the values below are copied at
//! full precision from ../shared/reference/pycycle-mixedflow-turbofan.json, keys
//! `points.DESIGN` and `points.OD`, `comp.{fan,lpc,hpc}` and `turb.{hpt,lpt}`).
//!
//! pyCycle interpolates its maps multilinearly (`slinear`), so `Interpolation::Multilinear`
//! must reproduce its figures to rounding: tolerance 1e-12 relative for map values and map
//! scalars (a handful of floating-point operations on the same data). The surge margin SMW
//! comes out of a Newton balance in pyCycle (cycle Newton atol 1e-6 on the flow residual
//! in lbm/s), which moves SMW by at most ~1e-5 percentage points: that is its tolerance.
//!
//! The default C¹ interpolant (`Interpolation::MonotoneCubic`) equals pyCycle's on grid
//! nodes (tolerance 1e-12) and differs between them by about the interpolation error of
//! the linear one. Its tolerance is built from the grid data alone: E, the classical
//! linear-interpolation error estimate Σ ½·t(1−t)·h²·|f''| (`RawTable::linear_error_estimate`),
//! doubled, since |cubic − linear| ≤ |f − linear| + |f − cubic| and the shape-preserving
//! cubic's own error is of the same O(h²·f'') order wherever its tangent limiter acts
//! (Fritsch & Carlson 1980), so it is not negligible beside E; then propagated through the
//! scaling and surge-margin formulas.

mod support;

use support::maps::{compressor, turbine, RawTable};
use tbcc::turbofan::map::{
    CompressorMap, CompressorMapCoordinates, DesignPoint, Interpolation, MapScalars,
    ScaledCompressorMap, ScaledTurbineMap,
};

struct CompressorPoint {
    corrected_speed_rpm: f64,
    corrected_flow_lbm_s: f64,
    pressure_ratio: f64,
    efficiency: f64,
    map_speed: f64,
    rline: f64,
    smn: f64,
    smw: f64,
}

struct Scalars {
    s_nc: f64,
    s_pr: f64,
    s_wc: f64,
    s_eff: f64,
}

struct CompressorReference {
    element: &'static str,
    map: &'static str,
    design: CompressorPoint,
    scalars: Scalars,
    off_design: CompressorPoint,
}

struct TurbinePoint {
    referred_speed: f64,
    flow_parameter: f64,
    pressure_ratio: f64,
    efficiency: f64,
}

struct TurbineReference {
    element: &'static str,
    map: &'static str,
    design: TurbinePoint,
    off_design: TurbinePoint,
}

/// pyCycle mixedflow_turbofan, points.DESIGN.comp.* and points.OD.comp.*.
const COMPRESSORS: [CompressorReference; 3] = [
    CompressorReference {
        element: "fan",
        map: "AXI5",
        design: CompressorPoint {
            corrected_speed_rpm: 5040.927256972524,
            corrected_flow_lbm_s: 140.53201711521677,
            pressure_ratio: 3.3,
            efficiency: 0.8948,
            map_speed: 1.0,
            rline: 2.0,
            smn: 19.999951680303994,
            smw: 19.188566433566425,
        },
        scalars: Scalars {
            s_nc: 5040.927256972524,
            s_pr: 0.5476190476190476,
            s_wc: 4.684400570507226,
            s_eff: 1.0514688601645124,
        },
        off_design: CompressorPoint {
            corrected_speed_rpm: 4915.01120742108,
            corrected_flow_lbm_s: 133.35360260415337,
            pressure_ratio: 3.1375937670903458,
            efficiency: 0.9016636771365324,
            map_speed: 0.9750212524139722,
            rline: 1.9336534602782192,
            smn: 20.93356179717396,
            smw: 20.7686217574942,
        },
    },
    CompressorReference {
        element: "lpc",
        map: "LPCMap",
        design: CompressorPoint {
            corrected_speed_rpm: 4180.378665796761,
            corrected_flow_lbm_s: 15.161734045457804,
            pressure_ratio: 1.935,
            efficiency: 0.9243,
            map_speed: 1.0,
            rline: 2.15,
            smn: 15.98724996574874,
            smw: 15.644380430927102,
        },
        scalars: Scalars {
            s_nc: 4180.378665796761,
            s_pr: 1.0,
            s_wc: 0.17294835863810537,
            s_eff: 0.9999729532361452,
        },
        off_design: CompressorPoint {
            corrected_speed_rpm: 4112.443980389706,
            corrected_flow_lbm_s: 14.865395410920298,
            pressure_ratio: 1.903338353684426,
            efficiency: 0.9285270301817855,
            map_speed: 0.9837491550794458,
            rline: 2.0257139027903337,
            smn: 15.798335475114778,
            smw: 15.44317669423604,
        },
    },
    CompressorReference {
        element: "hpc",
        map: "HPCMap",
        design: CompressorPoint {
            corrected_speed_rpm: 11916.011390871898,
            corrected_flow_lbm_s: 8.751710714387666,
            pressure_ratio: 4.9,
            efficiency: 0.8707,
            map_speed: 0.976,
            rline: 2.05,
            smn: 22.59806861441953,
            smw: 22.468003524955666,
        },
        scalars: Scalars {
            s_nc: 12209.028064417927,
            s_pr: 0.4657037823028264,
            s_wc: 0.17696783564716856,
            s_eff: 1.0000758068258304,
        },
        off_design: CompressorPoint {
            corrected_speed_rpm: 11896.775095682005,
            corrected_flow_lbm_s: 8.698974295454503,
            pressure_ratio: 4.843584734602052,
            efficiency: 0.8706904751917525,
            map_speed: 0.974424420429833,
            rline: 2.0645906081936,
            smn: 23.45171172334095,
            smw: 23.34915454967371,
        },
    },
];

/// pyCycle mixedflow_turbofan, points.DESIGN.turb.* and points.OD.turb.* (the JSON gives
/// no turbine map scalars, so they are checked through the off-design values).
const TURBINES: [TurbineReference; 2] = [
    TurbineReference {
        element: "hpt",
        map: "HPTMap",
        design: TurbinePoint {
            referred_speed: 259.9625048023753,
            flow_parameter: 5.376768546473366,
            pressure_ratio: 2.043026558944923,
            efficiency: 0.8888,
        },
        off_design: TurbinePoint {
            referred_speed: 260.62461978811,
            flow_parameter: 5.376782041184356,
            pressure_ratio: 2.0457879372138263,
            efficiency: 0.8888085453577395,
        },
    },
    TurbineReference {
        element: "lpt",
        map: "LPTMap",
        design: TurbinePoint {
            referred_speed: 89.90253602603121,
            flow_parameter: 10.838245607110704,
            pressure_ratio: 4.098132508994927,
            efficiency: 0.8996,
        },
        off_design: TurbinePoint {
            referred_speed: 89.13126006453041,
            flow_parameter: 10.845156083588382,
            pressure_ratio: 4.0103435087158035,
            efficiency: 0.8988756453938637,
        },
    },
];

/// Multilinear results against pyCycle: rounding only.
const PYCYCLE_PARITY: f64 = 1e-12;
/// pyCycle's SMW balance tolerance, in percentage points (see the file header).
const SMW_BALANCE: f64 = 1e-5;
const LB_PER_KG: f64 = 1.0 / 0.453_592_37;

fn relative(value: f64, reference: f64) -> f64 {
    (value - reference).abs() / reference.abs()
}

/// Multilinear value against pyCycle's, within rounding.
fn assert_parity(label: &str, value: f64, published: f64) {
    let deviation = relative(value, published);
    println!("{label}: {value:.15} vs {published:.15} (rel {deviation:.1e})");
    assert!(deviation <= PYCYCLE_PARITY, "{label}");
}

fn design_of(point: &CompressorPoint) -> DesignPoint {
    DesignPoint {
        corrected_speed: point.corrected_speed_rpm,
        flow: point.corrected_flow_lbm_s,
        pressure_ratio: point.pressure_ratio,
        efficiency: point.efficiency,
    }
}

fn coordinates_of(point: &CompressorPoint) -> CompressorMapCoordinates {
    CompressorMapCoordinates {
        speed: point.map_speed,
        rline: point.rline,
    }
}

/// The three tables of a compressor map, read from the JSON for the error estimates.
struct CompressorTables {
    flow: RawTable,
    pressure_ratio: RawTable,
    efficiency: RawTable,
}

impl CompressorTables {
    fn read(map: &str) -> Self {
        CompressorTables {
            flow: RawTable::read(map, "WcMap"),
            pressure_ratio: RawTable::read(map, "PRmap"),
            efficiency: RawTable::read(map, "effMap"),
        }
    }
}

#[test]
fn design_map_point_is_pycycle_default() {
    for reference in &COMPRESSORS {
        let map = compressor(reference.map, Interpolation::MonotoneCubic);
        assert_eq!(
            map.design_point(),
            coordinates_of(&reference.design),
            "{}",
            reference.element
        );
        assert_eq!(map.alpha(), 0.0);
        assert_eq!(map.stall_rline(), 1.0);
    }
}

#[test]
fn multilinear_design_scalars_match_pycycle() {
    for reference in &COMPRESSORS {
        let map = compressor(reference.map, Interpolation::Multilinear);
        let scalars = ScaledCompressorMap::from_design(map, &design_of(&reference.design))
            .unwrap()
            .scalars();
        let expected = &reference.scalars;
        for (name, value, published) in [
            ("s_Nc", scalars.speed, expected.s_nc),
            ("s_PR", scalars.pressure_ratio, expected.s_pr),
            ("s_Wc", scalars.flow, expected.s_wc),
            ("s_eff", scalars.efficiency, expected.s_eff),
        ] {
            assert_parity(
                &format!("{} design multilinear {name}", reference.element),
                value,
                published,
            );
        }
    }
}

#[test]
fn multilinear_surge_margins_match_pycycle() {
    for reference in &COMPRESSORS {
        let map = compressor(reference.map, Interpolation::Multilinear);
        for (label, point) in [
            ("design", &reference.design),
            ("off-design", &reference.off_design),
        ] {
            let margins = map.surge_margins(point.map_speed, point.rline).unwrap();
            let (smn, smw) = (
                margins.constant_speed - point.smn,
                margins.constant_flow - point.smw,
            );
            println!(
                "{} {label} multilinear SMN {:.10} (Δ {smn:.1e}), SMW {:.10} (Δ {smw:.1e})",
                reference.element, margins.constant_speed, margins.constant_flow
            );
            // SMN needs no balance in pyCycle: parity to rounding, in percentage points.
            assert!(
                smn.abs() <= 100.0 * PYCYCLE_PARITY,
                "{} {label} SMN",
                reference.element
            );
            assert!(
                smw.abs() <= SMW_BALANCE,
                "{} {label} SMW",
                reference.element
            );
        }
    }
}

#[test]
fn multilinear_off_design_values_match_pycycle() {
    for reference in &COMPRESSORS {
        let s = &reference.scalars;
        let scalars = MapScalars {
            speed: s.s_nc,
            pressure_ratio: s.s_pr,
            flow: s.s_wc,
            efficiency: s.s_eff,
        };
        let scaled = ScaledCompressorMap::new(
            compressor(reference.map, Interpolation::Multilinear),
            scalars,
        )
        .unwrap();
        let od = &reference.off_design;
        let point = scaled.lookup(od.corrected_speed_rpm, od.rline).unwrap();
        assert!(!point.outside.is_outside());
        for (name, value, published) in [
            ("NcMap", point.map_speed, od.map_speed),
            ("Wc", point.corrected_flow.value, od.corrected_flow_lbm_s),
            ("PR", point.pressure_ratio.value, od.pressure_ratio),
            ("eff", point.efficiency.value, od.efficiency),
        ] {
            assert_parity(
                &format!("{} OD multilinear {name}", reference.element),
                value,
                published,
            );
        }
    }
}

#[test]
fn scaling_is_unit_agnostic_si_design_gives_si_flow() {
    // The same pyCycle design given in kg/s: the scaled map returns kg/s (exact conversion).
    let reference = &COMPRESSORS[0];
    let mut design = design_of(&reference.design);
    design.flow /= LB_PER_KG;
    let scaled = ScaledCompressorMap::from_design(
        compressor(reference.map, Interpolation::Multilinear),
        &design,
    )
    .unwrap();
    let od = &reference.off_design;
    let flow_kg_s = scaled
        .lookup(od.corrected_speed_rpm, od.rline)
        .unwrap()
        .corrected_flow
        .value;
    assert!(relative(flow_kg_s * LB_PER_KG, od.corrected_flow_lbm_s) <= PYCYCLE_PARITY);
}

/// |cubic − linear| ≤ |f − linear| + |f − cubic| ≈ 2E (see the file header).
const CUBIC_VS_LINEAR: f64 = 2.0;

/// The tolerance of the cubic on a map value at a map point.
fn cubic_tolerance(table: &RawTable, speed: f64, second_axis: f64) -> f64 {
    CUBIC_VS_LINEAR * table.linear_error_estimate(speed, second_axis)
}

fn tolerance(table: &RawTable, at: &CompressorPoint) -> f64 {
    cubic_tolerance(table, at.map_speed, at.rline)
}

#[test]
fn cubic_design_scalars_within_interpolation_difference() {
    for reference in &COMPRESSORS {
        let tables = CompressorTables::read(reference.map);
        let design = &reference.design;
        let scaled = ScaledCompressorMap::from_design(
            compressor(reference.map, Interpolation::MonotoneCubic),
            &design_of(design),
        )
        .unwrap();
        let scalars = scaled.scalars();
        let on_map = scaled.map().lookup(design.map_speed, design.rline).unwrap();
        let expected = &reference.scalars;
        // s = design/map value, s_PR = (PR − 1)/(PRmap − 1): relative error = map error / divisor.
        for (name, value, published, map_error, divisor) in [
            ("s_Nc", scalars.speed, expected.s_nc, 0.0, 1.0),
            (
                "s_PR",
                scalars.pressure_ratio,
                expected.s_pr,
                tolerance(&tables.pressure_ratio, design),
                on_map.pressure_ratio.value - 1.0,
            ),
            (
                "s_Wc",
                scalars.flow,
                expected.s_wc,
                tolerance(&tables.flow, design),
                on_map.corrected_flow.value,
            ),
            (
                "s_eff",
                scalars.efficiency,
                expected.s_eff,
                tolerance(&tables.efficiency, design),
                on_map.efficiency.value,
            ),
        ] {
            let allowed = map_error / divisor + PYCYCLE_PARITY;
            let deviation = relative(value, published);
            println!("{} cubic {name}: {value:.12} vs {published:.12} (rel {deviation:.2e}, allowed {allowed:.2e})", reference.element);
            assert!(deviation <= allowed, "{} {name}", reference.element);
        }
    }
}

#[test]
fn cubic_off_design_values_within_interpolation_difference() {
    for reference in &COMPRESSORS {
        let tables = CompressorTables::read(reference.map);
        let scaled = ScaledCompressorMap::from_design(
            compressor(reference.map, Interpolation::MonotoneCubic),
            &design_of(&reference.design),
        )
        .unwrap();
        let (design, od) = (&reference.design, &reference.off_design);
        let point = scaled.lookup(od.corrected_speed_rpm, od.rline).unwrap();
        let at_design = scaled.map().lookup(design.map_speed, design.rline).unwrap();
        let at_od = scaled.map().lookup(point.map_speed, od.rline).unwrap();
        // The scalar (from the design point) and the OD map value each carry their own
        // interpolation difference: relative errors add.
        let both = |table: &RawTable, design_divisor: f64, od_divisor: f64| {
            tolerance(table, design) / design_divisor
                + tolerance(table, od) / od_divisor
                + PYCYCLE_PARITY
        };
        let checks = [
            (
                "Wc",
                point.corrected_flow.value,
                od.corrected_flow_lbm_s,
                0.0,
                both(
                    &tables.flow,
                    at_design.corrected_flow.value,
                    at_od.corrected_flow.value,
                ),
            ),
            (
                "PR − 1",
                point.pressure_ratio.value,
                od.pressure_ratio,
                1.0,
                both(
                    &tables.pressure_ratio,
                    at_design.pressure_ratio.value - 1.0,
                    at_od.pressure_ratio.value - 1.0,
                ),
            ),
            (
                "eff",
                point.efficiency.value,
                od.efficiency,
                0.0,
                both(
                    &tables.efficiency,
                    at_design.efficiency.value,
                    at_od.efficiency.value,
                ),
            ),
        ];
        assert!(relative(point.map_speed, od.map_speed) <= PYCYCLE_PARITY);
        for (name, value, published, offset, allowed) in checks {
            let deviation = relative(value - offset, published - offset);
            println!(
                "{} OD cubic {name}: {:.9} vs {:.9} (rel {deviation:.2e}, allowed {allowed:.2e})",
                reference.element,
                value - offset,
                published - offset
            );
            assert!(deviation <= allowed, "{} {name}", reference.element);
        }
    }
}

/// Relative error bound on (SMN + 100) and (SMW + 100), both products and quotients of map
/// values, from the error estimates at the operating point and the two stall points.
fn surge_margin_tolerances(
    map: &CompressorMap,
    tables: &CompressorTables,
    point: &CompressorPoint,
) -> (f64, f64) {
    let margins = map.surge_margins(point.map_speed, point.rline).unwrap();
    let operating = map.lookup(point.map_speed, point.rline).unwrap();
    let stall = |at: CompressorMapCoordinates| {
        let estimate = |table: &RawTable| cubic_tolerance(table, at.speed, at.rline);
        (
            map.lookup(at.speed, at.rline).unwrap(),
            estimate(&tables.flow),
            estimate(&tables.pressure_ratio),
        )
    };
    let flow_error = tolerance(&tables.flow, point);
    let pressure_error = tolerance(&tables.pressure_ratio, point);
    let (at_speed, speed_flow_error, speed_pressure_error) = stall(margins.stall_at_speed);
    let smn = flow_error / operating.corrected_flow.value
        + pressure_error / operating.pressure_ratio.value
        + speed_flow_error / at_speed.corrected_flow.value
        + speed_pressure_error / at_speed.pressure_ratio.value;
    // SMW: the stall point moves along the stall line by (flow errors)/(dWc/dNc), which
    // changes its PR by dPR/dNc times that.
    let (at_flow, stall_flow_error, stall_pressure_error) = stall(margins.stall_at_flow);
    let pressure_per_flow = (at_flow.pressure_ratio.d_speed / at_flow.corrected_flow.d_speed).abs();
    let stall_pressure = stall_pressure_error + pressure_per_flow * (flow_error + stall_flow_error);
    let smw = stall_pressure / at_flow.pressure_ratio.value
        + pressure_error / operating.pressure_ratio.value;
    (smn, smw)
}

#[test]
fn cubic_surge_margins_within_interpolation_difference() {
    for reference in &COMPRESSORS {
        let map = compressor(reference.map, Interpolation::MonotoneCubic);
        let tables = CompressorTables::read(reference.map);
        for (label, point) in [
            ("design", &reference.design),
            ("off-design", &reference.off_design),
        ] {
            let margins = map.surge_margins(point.map_speed, point.rline).unwrap();
            let (smn_rel, smw_rel) = surge_margin_tolerances(&map, &tables, point);
            let smn_allowed = smn_rel * (100.0 + point.smn) + 100.0 * PYCYCLE_PARITY;
            let smw_allowed = smw_rel * (100.0 + point.smw) + SMW_BALANCE;
            let (smn, smw) = (
                margins.constant_speed - point.smn,
                margins.constant_flow - point.smw,
            );
            println!(
                "{} {label} cubic SMN {:.6} (Δ {smn:+.2e}, allowed {smn_allowed:.2e}), SMW {:.6} (Δ {smw:+.2e}, allowed {smw_allowed:.2e})",
                reference.element, margins.constant_speed, margins.constant_flow
            );
            assert!(
                smn.abs() <= smn_allowed,
                "{} {label} SMN",
                reference.element
            );
            assert!(
                smw.abs() <= smw_allowed,
                "{} {label} SMW",
                reference.element
            );
        }
    }
}

fn turbine_design(point: &TurbinePoint) -> DesignPoint {
    DesignPoint {
        corrected_speed: point.referred_speed,
        flow: point.flow_parameter,
        pressure_ratio: point.pressure_ratio,
        efficiency: point.efficiency,
    }
}

#[test]
fn turbine_off_design_matches_pycycle() {
    for reference in &TURBINES {
        let flow_table = RawTable::read(reference.map, "WpMap");
        let efficiency_table = RawTable::read(reference.map, "effMap");
        for interpolation in [Interpolation::Multilinear, Interpolation::MonotoneCubic] {
            let map = turbine(reference.map, interpolation);
            let design_point = map.design_point();
            assert_eq!(
                (design_point.speed, design_point.pressure_ratio, map.alpha()),
                (100.0, 6.0, 1.0)
            );
            let scaled =
                ScaledTurbineMap::from_design(map, &turbine_design(&reference.design)).unwrap();
            let s = scaled.scalars();
            println!(
                "{} {interpolation:?} scalars: s_Np {:.12}, s_PR {:.12}, s_Wp {:.12}, s_eff {:.12}",
                reference.element, s.speed, s.pressure_ratio, s.flow, s.efficiency
            );
            let od = &reference.off_design;
            let point = scaled.lookup(od.referred_speed, od.pressure_ratio).unwrap();
            // The design map point (100, 6) is a grid node: the scalars are exact in both
            // interpolations, so only the OD lookup carries an interpolation difference.
            let allowed = |table: &RawTable, value: f64| match interpolation {
                Interpolation::Multilinear => PYCYCLE_PARITY,
                Interpolation::MonotoneCubic => {
                    cubic_tolerance(table, point.map_speed, point.map_pressure_ratio) / value
                        + PYCYCLE_PARITY
                }
            };
            let map_values = scaled
                .map()
                .lookup(point.map_speed, point.map_pressure_ratio)
                .unwrap();
            for (name, value, published, tolerance) in [
                (
                    "Wp",
                    point.flow_parameter.value,
                    od.flow_parameter,
                    allowed(&flow_table, map_values.flow_parameter.value),
                ),
                (
                    "eff",
                    point.efficiency.value,
                    od.efficiency,
                    allowed(&efficiency_table, map_values.efficiency.value),
                ),
            ] {
                let deviation = relative(value, published);
                println!(
                    "{} OD {interpolation:?} {name}: {value:.12} vs {published:.12} (rel {deviation:.2e}, allowed {tolerance:.2e}); map point ({:.6}, {:.6})",
                    reference.element, point.map_speed, point.map_pressure_ratio
                );
                assert!(
                    deviation <= tolerance,
                    "{} {interpolation:?} {name}",
                    reference.element
                );
            }
        }
    }
}
