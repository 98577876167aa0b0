//! Helpers shared by the map tests: loading the converted pyCycle maps, and an
//! implementation-independent estimate of how far a smooth interpolant may lie from
//! pyCycle's multilinear one.
use std::path::PathBuf;

use tbcc::turbofan::map::{CompressorMap, Interpolation, TurbineMap};

pub const COMPRESSOR_MAPS: [&str; 6] = ["AXI5", "AXI3_2", "NCP01", "FanMap", "LPCMap", "HPCMap"];
pub const TURBINE_MAPS: [&str; 4] = ["HPTMap", "LPTMap", "HPT1269", "LPT2269"];

pub fn map_path(name: &str) -> PathBuf {
    tbcc::resources::repository()
        .join(tbcc::resources::MAPS)
        .join(format!("{name}.json"))
}

pub fn compressor(name: &str, interpolation: Interpolation) -> CompressorMap {
    CompressorMap::from_json_path(map_path(name))
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .with_interpolation(interpolation)
}

pub fn turbine(name: &str, interpolation: Interpolation) -> TurbineMap {
    TurbineMap::from_json_path(map_path(name))
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .with_interpolation(interpolation)
}

/// One table of a map file read straight from the JSON (first alpha slice, which is the
/// design slice of every pyCycle map), independent of the module under test.
pub struct RawTable {
    pub speed: Vec<f64>,
    pub second: Vec<f64>,
    pub values: Vec<Vec<f64>>,
}

impl RawTable {
    pub fn read(map: &str, table: &str) -> RawTable {
        let text = std::fs::read_to_string(map_path(map)).expect("map file");
        let json: serde_json::Value = serde_json::from_str(&text).expect("map JSON");
        let (speed_axis, second_axis) = if json["kind"] == "compressor" {
            ("NcMap", "RlineMap")
        } else {
            ("NpMap", "PRmap")
        };
        let floats = |v: &serde_json::Value| -> Vec<f64> {
            v.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        };
        RawTable {
            speed: floats(&json[speed_axis]),
            second: floats(&json[second_axis]),
            values: json[table][0]
                .as_array()
                .unwrap()
                .iter()
                .map(floats)
                .collect(),
        }
    }

    /// Estimate of the multilinear interpolation error at (x, y), inside the grid:
    /// Σ over both axes of ½·t(1−t)·h²·max|f''|, the classical bound for linear
    /// interpolation (e.g. Burden & Faires, Numerical Analysis, Thm 3.3 with n = 1), with
    /// f'' estimated by the second divided differences 2·f[x_(k−1), x_k, x_(k+1)] at the
    /// cell's nodes on the cell's two grid lines. Zero on a grid line of that axis.
    pub fn linear_error_estimate(&self, x: f64, y: f64) -> f64 {
        let columns: Vec<Vec<f64>> = (0..self.second.len())
            .map(|j| self.values.iter().map(|row| row[j]).collect())
            .collect();
        let (i, tx, hx) = cell(&self.speed, x);
        let (j, ty, hy) = cell(&self.second, y);
        let curvature_x = [j, j + 1]
            .iter()
            .map(|&jj| max_second_difference(&self.speed, &columns[jj], i))
            .fold(0.0, f64::max);
        let curvature_y = [i, i + 1]
            .iter()
            .map(|&ii| max_second_difference(&self.second, &self.values[ii], j))
            .fold(0.0, f64::max);
        0.5 * tx * (1.0 - tx) * hx * hx * curvature_x
            + 0.5 * ty * (1.0 - ty) * hy * hy * curvature_y
    }
}

fn cell(axis: &[f64], x: f64) -> (usize, f64, f64) {
    let last = axis.len() - 1;
    let i = axis[1..last].partition_point(|&a| a <= x);
    let h = axis[i + 1] - axis[i];
    (i, (x - axis[i]) / h, h)
}

/// max |2·f[x_(k−1), x_k, x_(k+1)]| over the nodes k = i, i+1 of cell i (interior nodes only).
fn max_second_difference(x: &[f64], f: &[f64], i: usize) -> f64 {
    let n = x.len();
    [i, i + 1]
        .iter()
        .map(|&k| k.clamp(1, n - 2))
        .map(|k| {
            let left = (f[k] - f[k - 1]) / (x[k] - x[k - 1]);
            let right = (f[k + 1] - f[k]) / (x[k + 1] - x[k]);
            (2.0 * (right - left) / (x[k + 1] - x[k - 1])).abs()
        })
        .fold(0.0, f64::max)
}
