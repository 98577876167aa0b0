//! Lookup speed of the pyCycle maps: prints ns per call, median over repeats.
//! Run: `cargo bench --bench maps`.

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

use tbcc::turbofan::map::{
    CompressorMap, DesignPoint, Interpolation, ScaledCompressorMap, TurbineMap,
};

const POINTS: usize = 1024;
const PASSES: usize = 200;
const REPEATS: usize = 21;

fn map_file(name: &str) -> PathBuf {
    tbcc::resources::repository()
        .join(tbcc::resources::MAPS)
        .join(format!("{name}.json"))
}

/// Deterministic points spread over ((x0, x1), (y0, y1)) (a linear congruential sequence).
fn points(((x0, x1), (y0, y1)): ((f64, f64), (f64, f64))) -> Vec<(f64, f64)> {
    let mut state: u64 = 0x2545_F491_4F6C_DD1D;
    let mut next = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..POINTS)
        .map(|_| (x0 + (x1 - x0) * next(), y0 + (y1 - y0) * next()))
        .collect()
}

/// Median ns per call of `call` over the points, `passes` passes per repeat.
fn median_ns(label: &str, points: &[(f64, f64)], passes: usize, call: impl Fn(f64, f64) -> f64) {
    let mut per_call: Vec<f64> = (0..REPEATS)
        .map(|_| {
            let start = Instant::now();
            let mut sum = 0.0;
            for _ in 0..passes {
                for &(x, y) in points {
                    sum += call(black_box(x), black_box(y));
                }
            }
            black_box(sum);
            start.elapsed().as_nanos() as f64 / (passes * points.len()) as f64
        })
        .collect();
    per_call.sort_by(f64::total_cmp);
    println!(
        "{label:<52} {:8.1} ns/call (median of {REPEATS})",
        per_call[REPEATS / 2]
    );
}

fn main() {
    for interpolation in [Interpolation::MonotoneCubic, Interpolation::Multilinear] {
        let fan = CompressorMap::from_json_path(map_file("AXI5"))
            .expect("AXI5")
            .with_interpolation(interpolation);
        let hpt = TurbineMap::from_json_path(map_file("HPTMap"))
            .expect("HPTMap")
            .with_interpolation(interpolation);
        let fan_points = points(fan.bounds());
        let hpt_points = points(hpt.bounds());
        median_ns(
            &format!("compressor lookup AXI5, {interpolation:?}"),
            &fan_points,
            PASSES,
            |x, y| {
                let p = fan.lookup(x, y).expect("lookup");
                p.corrected_flow.value + p.pressure_ratio.d_second_axis + p.efficiency.d_speed
            },
        );
        median_ns(
            &format!("turbine lookup HPTMap, {interpolation:?}"),
            &hpt_points,
            PASSES,
            |x, y| {
                let p = hpt.lookup(x, y).expect("lookup");
                p.flow_parameter.value + p.efficiency.d_second_axis
            },
        );
        median_ns(
            &format!("surge margins AXI5 (SMN + SMW), {interpolation:?}"),
            &fan_points,
            PASSES / 20,
            |x, y| {
                let m = fan.surge_margins(x, y).expect("surge margins");
                m.constant_speed + m.constant_flow
            },
        );
    }
    let design = DesignPoint {
        corrected_speed: 5040.9,
        flow: 140.5,
        pressure_ratio: 3.3,
        efficiency: 0.8948,
    };
    let fan = CompressorMap::from_json_path(map_file("AXI5")).expect("AXI5");
    let ((x0, x1), rline) = fan.bounds();
    let scaled = ScaledCompressorMap::from_design(fan, &design).expect("scaled");
    let speed_points = points((
        (x0 * design.corrected_speed, x1 * design.corrected_speed),
        rline,
    ));
    median_ns(
        "scaled compressor lookup AXI5, MonotoneCubic",
        &speed_points,
        PASSES,
        |n, r| scaled.lookup(n, r).expect("lookup").pressure_ratio.value,
    );
}
