//! Properties of the map interpolation on every converted pyCycle map (data source:
//! om-pycycle 4.4.0 `pycycle/maps/`, via `scripts/convert_maps.py`): exact at the nodes,
//! derivatives equal to finite differences, C¹ across grid lines, shape preservation along
//! grid lines, flagged finite extrapolation, and errors (never panics or NaN) for bad input.
//! Each tolerance is stated where it is used.

mod support;

use support::maps::{compressor, map_path, turbine, RawTable, COMPRESSOR_MAPS, TURBINE_MAPS};
use tbcc::turbofan::map::{
    AxisPosition, CompressorMap, DesignPoint, GridPosition, Interpolation, MapError, MapValue,
    ScaledCompressorMap, ScaledTurbineMap, TurbineMap,
};

const INTERPOLATIONS: [Interpolation; 2] =
    [Interpolation::MonotoneCubic, Interpolation::Multilinear];
const COMPRESSOR_TABLES: [&str; 3] = ["WcMap", "PRmap", "effMap"];
const TURBINE_TABLES: [&str; 2] = ["WpMap", "effMap"];

/// Any map's lookup: every table's value and derivatives, and the grid position.
type Lookup = Box<dyn Fn(f64, f64) -> Result<(Vec<MapValue>, GridPosition), MapError>>;

/// A map under test seen as "N tables of (speed, second axis)", so each property is
/// written once for compressors and turbines.
struct AnyMap {
    name: &'static str,
    tables: Vec<RawTable>,
    lookup: Lookup,
}

fn all_maps(interpolation: Interpolation) -> Vec<AnyMap> {
    let mut maps = Vec::new();
    for name in COMPRESSOR_MAPS {
        let map = compressor(name, interpolation);
        maps.push(AnyMap {
            name,
            tables: COMPRESSOR_TABLES
                .iter()
                .map(|t| RawTable::read(name, t))
                .collect(),
            lookup: Box::new(move |x, y| {
                map.lookup(x, y).map(|p| {
                    (
                        vec![p.corrected_flow, p.pressure_ratio, p.efficiency],
                        p.outside,
                    )
                })
            }),
        });
    }
    for name in TURBINE_MAPS {
        let map = turbine(name, interpolation);
        maps.push(AnyMap {
            name,
            tables: TURBINE_TABLES
                .iter()
                .map(|t| RawTable::read(name, t))
                .collect(),
            lookup: Box::new(move |x, y| {
                map.lookup(x, y)
                    .map(|p| (vec![p.flow_parameter, p.efficiency], p.outside))
            }),
        });
    }
    maps
}

impl AnyMap {
    fn axes(&self) -> (&[f64], &[f64]) {
        (&self.tables[0].speed, &self.tables[0].second)
    }

    fn values(&self, x: f64, y: f64) -> Vec<MapValue> {
        (self.lookup)(x, y)
            .unwrap_or_else(|e| panic!("{} at ({x}, {y}): {e}", self.name))
            .0
    }

    /// Largest |value| of each table and largest |secant slope| along each axis: scales
    /// for the tolerances.
    fn scales(&self, k: usize) -> (f64, f64, f64) {
        let table = &self.tables[k];
        let value = table
            .values
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let mut slope_x = 0.0f64;
        let mut slope_y = 0.0f64;
        for i in 0..table.speed.len() {
            for j in 0..table.second.len() {
                if i + 1 < table.speed.len() {
                    slope_x = slope_x.max(
                        ((table.values[i + 1][j] - table.values[i][j])
                            / (table.speed[i + 1] - table.speed[i]))
                            .abs(),
                    );
                }
                if j + 1 < table.second.len() {
                    slope_y = slope_y.max(
                        ((table.values[i][j + 1] - table.values[i][j])
                            / (table.second[j + 1] - table.second[j]))
                            .abs(),
                    );
                }
            }
        }
        (value, slope_x, slope_y)
    }
}

fn span(axis: &[f64]) -> f64 {
    axis[axis.len() - 1] - axis[0]
}

/// Points at fractions 0.23 and 0.71 of every cell: away from grid lines.
fn interior_samples(axis: &[f64]) -> Vec<f64> {
    axis.windows(2)
        .flat_map(|w| [0.23, 0.71].map(|f| w[0] + f * (w[1] - w[0])))
        .collect()
}

#[test]
fn every_map_reproduces_its_nodes_exactly() {
    // On a node every Hermite and linear basis weight is 0 or 1: equal to rounding (1e-14 relative).
    for interpolation in INTERPOLATIONS {
        for map in all_maps(interpolation) {
            let (speed, second) = map.axes();
            for (i, &x) in speed.iter().enumerate() {
                for (j, &y) in second.iter().enumerate() {
                    let values = map.values(x, y);
                    for (k, table) in map.tables.iter().enumerate() {
                        let expected = table.values[i][j];
                        assert!(
                            (values[k].value - expected).abs() <= 1e-14 * expected.abs().max(1.0),
                            "{} table {k} node ({x}, {y}): {} vs {expected}",
                            map.name,
                            values[k].value
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn derivatives_match_central_differences() {
    // Central differences with step h = 1e-6 of the axis span: truncation O(h²·f''') stays
    // below 1e-6 of the table's steepest grid slope; rounding adds up to ~ε·|f|/h, allowed
    // as 10·ε·max|f|/h (it dominates on flat tables such as the choked HPT flow).
    let mut worst: f64 = 0.0;
    for interpolation in INTERPOLATIONS {
        for map in all_maps(interpolation) {
            let (speed, second) = map.axes();
            let (hx, hy) = (1e-6 * span(speed), 1e-6 * span(second));
            let mut xs = interior_samples(speed);
            let mut ys = interior_samples(second);
            // Also in the extrapolated regions beyond each bound.
            xs.extend([
                speed[0] - 0.1 * span(speed),
                speed[speed.len() - 1] + 0.1 * span(speed),
            ]);
            ys.extend([
                second[0] - 0.1 * span(second),
                second[second.len() - 1] + 0.1 * span(second),
            ]);
            for &x in &xs {
                for &y in &ys {
                    let at = map.values(x, y);
                    let (left, right) = (map.values(x - hx, y), map.values(x + hx, y));
                    let (below, above) = (map.values(x, y - hy), map.values(x, y + hy));
                    for k in 0..at.len() {
                        let (value, slope_x, slope_y) = map.scales(k);
                        let fd_x = (right[k].value - left[k].value) / (2.0 * hx);
                        let fd_y = (above[k].value - below[k].value) / (2.0 * hy);
                        let allowed_x = 1e-6 * slope_x + 10.0 * f64::EPSILON * value / hx;
                        let allowed_y = 1e-6 * slope_y + 10.0 * f64::EPSILON * value / hy;
                        let error_x = (fd_x - at[k].d_speed).abs() / allowed_x;
                        let error_y = (fd_y - at[k].d_second_axis).abs() / allowed_y;
                        worst = worst.max(error_x).max(error_y);
                        assert!(error_x <= 1.0 && error_y <= 1.0, "{} {interpolation:?} table {k} at ({x}, {y}): d/dx {} vs {fd_x}, d/dy {} vs {fd_y}", map.name, at[k].d_speed, at[k].d_second_axis);
                    }
                }
            }
        }
    }
    println!("worst derivative error / allowed: {worst:.2e}");
}

/// Largest jump of value and of each first derivative across all interior grid lines,
/// relative to the table's value and slope scales, probing at ±1e-9 of the axis span.
fn largest_jumps(map: &AnyMap) -> (f64, f64) {
    let (speed, second) = map.axes();
    let (dx, dy) = (1e-9 * span(speed), 1e-9 * span(second));
    let mut value_jump: f64 = 0.0;
    let mut slope_jump: f64 = 0.0;
    let mut probe = |a: Vec<MapValue>, b: Vec<MapValue>| {
        for k in 0..a.len() {
            let (value, slope_x, slope_y) = map.scales(k);
            value_jump = value_jump.max((a[k].value - b[k].value).abs() / value);
            slope_jump = slope_jump
                .max((a[k].d_speed - b[k].d_speed).abs() / slope_x.max(1e-12))
                .max((a[k].d_second_axis - b[k].d_second_axis).abs() / slope_y.max(1e-12));
        }
    };
    for &x in &speed[1..speed.len() - 1] {
        for &y in &interior_samples(second) {
            probe(map.values(x - dx, y), map.values(x + dx, y));
        }
    }
    for &y in &second[1..second.len() - 1] {
        for &x in &interior_samples(speed) {
            probe(map.values(x, y - dy), map.values(x, y + dy));
        }
    }
    (value_jump, slope_jump)
}

#[test]
fn cubic_is_continuously_differentiable_across_grid_lines() {
    // Over ±1e-9 of the span a C¹ function changes its value and slope by ~1e-9 of their
    // scales (times the local curvature ratio); 1e-6 leaves room for that and rounding.
    // The multilinear interpolant must show slope jumps of order one on the same probes,
    // which proves the probe can see a kink.
    for map in all_maps(Interpolation::MonotoneCubic) {
        let (value_jump, slope_jump) = largest_jumps(&map);
        println!(
            "{} cubic: largest relative jump of value {value_jump:.1e}, of slope {slope_jump:.1e}",
            map.name
        );
        assert!(value_jump <= 1e-6 && slope_jump <= 1e-6, "{}", map.name);
    }
    for map in all_maps(Interpolation::Multilinear) {
        let (value_jump, slope_jump) = largest_jumps(&map);
        println!("{} multilinear: largest relative jump of value {value_jump:.1e}, of slope {slope_jump:.1e}", map.name);
        assert!(value_jump <= 1e-6 && slope_jump > 1e-2, "{}", map.name);
    }
}

#[test]
fn cubic_is_monotone_along_grid_lines_where_the_data_are() {
    // Fritsch-Carlson/Butland tangents keep each grid line's cubic monotone wherever its data
    // are (strictly or not); checked on 40 samples per cell, allowing 1e-12 of the value
    // scale for rounding.
    for map in all_maps(Interpolation::MonotoneCubic) {
        let (speed, second) = map.axes();
        for (k, table) in map.tables.iter().enumerate() {
            let tolerance = 1e-12 * map.scales(k).0;
            let check_line = |nodes: &[f64], data: Vec<f64>, point: &dyn Fn(f64) -> (f64, f64)| {
                let rising = data.windows(2).all(|w| w[1] >= w[0]);
                let falling = data.windows(2).all(|w| w[1] <= w[0]);
                if !(rising || falling) {
                    return;
                }
                let samples: Vec<f64> = nodes
                    .windows(2)
                    .flat_map(|w| (0..40).map(move |s| w[0] + (w[1] - w[0]) * s as f64 / 40.0))
                    .chain([nodes[nodes.len() - 1]])
                    .map(|t| {
                        let (x, y) = point(t);
                        map.values(x, y)[k].value
                    })
                    .collect();
                let ok = samples.windows(2).all(|w| {
                    if rising {
                        w[1] >= w[0] - tolerance
                    } else {
                        w[1] <= w[0] + tolerance
                    }
                });
                assert!(ok, "{} table {k}: not monotone along a grid line", map.name);
            };
            for (i, &x) in speed.iter().enumerate() {
                check_line(second, table.values[i].clone(), &|y| (x, y));
            }
            for (j, &y) in second.iter().enumerate() {
                check_line(
                    speed,
                    table.values.iter().map(|row| row[j]).collect(),
                    &|x| (x, y),
                );
            }
        }
    }
}

#[test]
fn extrapolation_is_finite_flagged_linear_and_c1_at_the_bounds() {
    for map in all_maps(Interpolation::MonotoneCubic) {
        let (speed, second) = map.axes();
        let (x0, x1, y0, y1) = (
            speed[0],
            speed[speed.len() - 1],
            second[0],
            second[second.len() - 1],
        );
        let (sx, sy) = (span(speed), span(second));
        let ym = 0.5 * (y0 + y1);
        let xm = 0.5 * (x0 + x1);
        // Flags: each side and the corners, near and very far (10 spans) outside.
        for distance in [0.01, 10.0] {
            for (x, y, expected_speed, expected_second) in [
                (
                    x0 - distance * sx,
                    ym,
                    AxisPosition::Below,
                    AxisPosition::Inside,
                ),
                (
                    x1 + distance * sx,
                    ym,
                    AxisPosition::Above,
                    AxisPosition::Inside,
                ),
                (
                    xm,
                    y0 - distance * sy,
                    AxisPosition::Inside,
                    AxisPosition::Below,
                ),
                (
                    xm,
                    y1 + distance * sy,
                    AxisPosition::Inside,
                    AxisPosition::Above,
                ),
                (
                    x0 - distance * sx,
                    y1 + distance * sy,
                    AxisPosition::Below,
                    AxisPosition::Above,
                ),
                (
                    x1 + distance * sx,
                    y0 - distance * sy,
                    AxisPosition::Above,
                    AxisPosition::Below,
                ),
            ] {
                let (values, outside) = (map.lookup)(x, y).unwrap();
                assert!(outside.is_outside());
                assert_eq!(
                    (outside.speed, outside.second_axis),
                    (expected_speed, expected_second),
                    "{}",
                    map.name
                );
                assert!(values.iter().all(|v| v.value.is_finite()
                    && v.d_speed.is_finite()
                    && v.d_second_axis.is_finite()));
            }
        }
        // Linear beyond the bound: the second difference of equally spaced samples is zero
        // to rounding (1e-9 of the value scale).
        for (start, step) in [
            ((x1, ym), (0.1 * sx, 0.0)),
            ((x0, ym), (-0.1 * sx, 0.0)),
            ((xm, y1), (0.0, 0.1 * sy)),
            ((xm, y0), (0.0, -0.1 * sy)),
        ] {
            let at = |n: f64| map.values(start.0 + n * step.0, start.1 + n * step.1);
            let (a, b, c) = (at(1.0), at(2.0), at(3.0));
            for k in 0..a.len() {
                let second_difference = (a[k].value - 2.0 * b[k].value + c[k].value).abs();
                assert!(
                    second_difference <= 1e-9 * map.scales(k).0,
                    "{} table {k}: not linear outside",
                    map.name
                );
            }
        }
        // C¹ at the bounds: value and slopes just inside and just outside agree like across
        // an interior grid line (1e-6 of their scales over ±1e-9 of the span).
        for (x, y, dx, dy) in [
            (x0, ym, 1e-9 * sx, 0.0),
            (x1, ym, 1e-9 * sx, 0.0),
            (xm, y0, 0.0, 1e-9 * sy),
            (xm, y1, 0.0, 1e-9 * sy),
        ] {
            let (a, b) = (map.values(x - dx, y - dy), map.values(x + dx, y + dy));
            for k in 0..a.len() {
                let (value, slope_x, slope_y) = map.scales(k);
                assert!((a[k].value - b[k].value).abs() <= 1e-6 * value);
                assert!(
                    (a[k].d_speed - b[k].d_speed).abs() <= 1e-6 * slope_x.max(1e-12),
                    "{} table {k}",
                    map.name
                );
                assert!(
                    (a[k].d_second_axis - b[k].d_second_axis).abs() <= 1e-6 * slope_y.max(1e-12),
                    "{} table {k}",
                    map.name
                );
            }
        }
    }
}

#[test]
fn bad_inputs_are_errors_never_nan_or_panic() {
    for interpolation in INTERPOLATIONS {
        for map in all_maps(interpolation) {
            for (x, y) in [
                (f64::NAN, 1.0),
                (1.0, f64::NAN),
                (f64::INFINITY, 1.0),
                (1.0, f64::NEG_INFINITY),
            ] {
                assert!(
                    matches!((map.lookup)(x, y), Err(MapError::NonFiniteInput { .. })),
                    "{}",
                    map.name
                );
            }
            for (x, y) in [(1e308, 1.0), (-1e308, 1e308), (1.0, -1e308), (1e300, 1e300)] {
                match (map.lookup)(x, y) {
                    Ok((values, outside)) => {
                        assert!(outside.is_outside());
                        assert!(values.iter().all(|v| v.value.is_finite()
                            && v.d_speed.is_finite()
                            && v.d_second_axis.is_finite()));
                    }
                    Err(error) => assert!(
                        matches!(error, MapError::NonFiniteResult { .. }),
                        "{}: {error}",
                        map.name
                    ),
                }
            }
        }
    }
}

fn read_json(name: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(map_path(name)).unwrap()).unwrap()
}

#[test]
fn malformed_map_files_are_rejected_with_errors() {
    let good = read_json("AXI5");
    let mut cases: Vec<(&str, serde_json::Value)> = Vec::new();
    let mut edit = |label: &'static str, change: &dyn Fn(&mut serde_json::Value)| {
        let mut json = good.clone();
        change(&mut json);
        cases.push((label, json));
    };
    edit("wrong kind", &|j| j["kind"] = "turbine".into());
    edit("decreasing axis", &|j| j["NcMap"][1] = 0.3.into());
    edit("short row", &|j| {
        j["WcMap"][0][3].as_array_mut().unwrap().pop();
    });
    edit("missing table", &|j| {
        j.as_object_mut().unwrap().remove("effMap");
    });
    edit("one-node axis", &|j| {
        j["RlineMap"] = serde_json::json!([2.0])
    });
    edit("design alpha not tabulated", &|j| {
        j["design_point"]["alphaMap"] = 45.0.into()
    });
    for (label, json) in cases {
        let result = CompressorMap::from_json_str(&json.to_string());
        assert!(result.is_err(), "{label} was accepted");
        println!("{label}: {}", result.err().unwrap());
    }
    assert!(matches!(
        CompressorMap::from_json_str("{"),
        Err(MapError::Json(_))
    ));
    assert!(matches!(
        TurbineMap::from_json_str(&good.to_string()),
        Err(MapError::Json(_) | MapError::InvalidMap { .. })
    ));
    assert!(matches!(
        CompressorMap::from_json_path("/nonexistent/map.json"),
        Err(MapError::Io { .. })
    ));
}

#[test]
fn tabulated_alpha_slices_load_and_others_are_errors() {
    let text = std::fs::read_to_string(map_path("AXI5")).unwrap();
    let json = read_json("AXI5");
    let map = CompressorMap::from_json_str_at_alpha(&text, 90.0).unwrap();
    assert_eq!(map.alpha(), 90.0);
    // AXI5's alpha = 90 slice differs from the design slice at the lowest speed node.
    let expected = json["WcMap"][1][0][0].as_f64().unwrap();
    assert_eq!(map.lookup(0.4, 1.0).unwrap().corrected_flow.value, expected);
    assert!(CompressorMap::from_json_str_at_alpha(&text, 45.0).is_err());
}

#[test]
fn stall_point_of_smw_carries_the_operating_flow() {
    // SMW's stall-line point is found by a safeguarded Newton iteration to 1e-14 of the
    // cell width: its flow equals the operating flow to 1e-10 relative.
    for interpolation in INTERPOLATIONS {
        for name in COMPRESSOR_MAPS {
            let map = compressor(name, interpolation);
            let ((speed_min, speed_max), (rline_min, rline_max)) = map.bounds();
            for speed in [
                speed_min + 0.3 * (speed_max - speed_min),
                speed_min + 0.8 * (speed_max - speed_min),
            ] {
                for rline in [rline_min + 0.4 * (rline_max - rline_min), rline_max] {
                    let margins = map.surge_margins(speed, rline).unwrap();
                    let operating = map.lookup(speed, rline).unwrap().corrected_flow.value;
                    let stall = margins.stall_at_flow;
                    assert_eq!(stall.rline, map.stall_rline());
                    let at_stall = map
                        .lookup(stall.speed, stall.rline)
                        .unwrap()
                        .corrected_flow
                        .value;
                    assert!(
                        (at_stall - operating).abs() <= 1e-10 * operating,
                        "{name} {interpolation:?} at ({speed}, {rline})"
                    );
                    assert!(
                        margins.constant_speed.is_finite() && margins.constant_flow.is_finite()
                    );
                }
            }
        }
    }
}

/// Central differences of `lookup` at (x, y) with steps 1e-6·x and 1e-6·y against its
/// analytic derivatives; tolerance 1e-6 relative to |derivative| + |value|/coordinate
/// (truncation O(step²) and rounding O(ε/step) both lie well below it).
fn check_derivatives(lookup: impl Fn(f64, f64) -> Vec<MapValue>, x: f64, y: f64) {
    let (hx, hy) = (1e-6 * x, 1e-6 * y);
    let at = lookup(x, y);
    let (left, right) = (lookup(x - hx, y), lookup(x + hx, y));
    let (below, above) = (lookup(x, y - hy), lookup(x, y + hy));
    for k in 0..at.len() {
        let fd_x = (right[k].value - left[k].value) / (2.0 * hx);
        let fd_y = (above[k].value - below[k].value) / (2.0 * hy);
        let value = at[k].value.abs();
        assert!(
            (fd_x - at[k].d_speed).abs() <= 1e-6 * (at[k].d_speed.abs() + value / x),
            "quantity {k} d/dspeed"
        );
        assert!(
            (fd_y - at[k].d_second_axis).abs() <= 1e-6 * (at[k].d_second_axis.abs() + value / y),
            "quantity {k} d/dsecond"
        );
    }
}

#[test]
fn scaled_map_derivatives_are_per_physical_unit() {
    // Physical inputs: corrected speed (rpm) and R-line for the compressor, referred speed
    // and pressure ratio for the turbine; design values of the order of pyCycle's hpc/lpt.
    let compressor_design = DesignPoint {
        corrected_speed: 11916.0,
        flow: 8.75,
        pressure_ratio: 4.9,
        efficiency: 0.8707,
    };
    let scaled_compressor = ScaledCompressorMap::from_design(
        compressor("HPCMap", Interpolation::MonotoneCubic),
        &compressor_design,
    )
    .unwrap();
    check_derivatives(
        |n, r| {
            let p = scaled_compressor.lookup(n, r).unwrap();
            vec![p.corrected_flow, p.pressure_ratio, p.efficiency]
        },
        11500.0,
        2.3,
    );
    let turbine_design = DesignPoint {
        corrected_speed: 90.0,
        flow: 10.8,
        pressure_ratio: 4.1,
        efficiency: 0.8996,
    };
    let scaled_turbine = ScaledTurbineMap::from_design(
        turbine("LPTMap", Interpolation::MonotoneCubic),
        &turbine_design,
    )
    .unwrap();
    check_derivatives(
        |np, pr| {
            let p = scaled_turbine.lookup(np, pr).unwrap();
            vec![p.flow_parameter, p.efficiency]
        },
        84.0,
        3.7,
    );
}

#[test]
fn degenerate_design_points_are_errors() {
    let good = DesignPoint {
        corrected_speed: 5000.0,
        flow: 140.0,
        pressure_ratio: 3.3,
        efficiency: 0.89,
    };
    for bad in [
        DesignPoint {
            pressure_ratio: 1.0,
            ..good
        },
        DesignPoint {
            efficiency: 0.0,
            ..good
        },
        DesignPoint { flow: -1.0, ..good },
        DesignPoint {
            corrected_speed: f64::NAN,
            ..good
        },
    ] {
        let result = ScaledCompressorMap::from_design(
            compressor("AXI5", Interpolation::MonotoneCubic),
            &bad,
        );
        assert!(
            matches!(
                result,
                Err(MapError::OutOfRange(_) | MapError::NonFiniteInput { .. })
            ),
            "{bad:?}"
        );
    }
    let turbine_bad = DesignPoint {
        corrected_speed: 90.0,
        flow: 10.0,
        pressure_ratio: 0.9,
        efficiency: 0.9,
    };
    assert!(ScaledTurbineMap::from_design(
        turbine("LPTMap", Interpolation::MonotoneCubic),
        &turbine_bad
    )
    .is_err());
}
