//! Compressor and turbine performance maps in NASA pyCycle's form: smooth lookups with
//! partial derivatives, design-point map scaling and surge (stall) margins.
//!
//! # Data
//! The maps are pyCycle's published maps (package `om-pycycle` 4.4.0, `pycycle/maps/`,
//! themselves Python versions of NPSS map files), converted to JSON by
//! `scripts/convert_maps.py` into `fmu/tbcc_engine/resources/maps/`. Reference for pyCycle:
//! E. S. Hendricks and J. S. Gray, "pyCycle: A Tool for Efficient Optimization of Gas
//! Turbine Engine Cycles", Aerospace 6(8):87, 2019.
//!
//! * Compressor map: tables `WcMap`, `PRmap`, `effMap` over corrected speed `NcMap`
//!   (fraction of map design speed) and the auxiliary R-line coordinate `RlineMap`.
//! * Turbine map: tables `WpMap` (flow parameter W·√Tt/Pt) and `effMap` over referred
//!   speed `NpMap` (N/√Tt) and map pressure ratio `PRmap`.
//!
//! Both carry a vane-angle axis `alphaMap`; a map is loaded as one tabulated alpha slice
//! (pyCycle's design alpha by default: 0 for compressors, 1 for turbines).
//!
//! # Interpolation
//! pyCycle evaluates its maps with OpenMDAO's `MetaModelStructuredComp`, method `slinear`
//! (its compressor and turbine elements default `map_interp_method = 'slinear'`): a
//! tensor-product (multi)linear interpolant, continuous but with jumps in its first
//! derivatives on every grid line; with `map_extrap = True` it extrapolates with the slope
//! of the end cell. [`Interpolation::Multilinear`] reproduces that exactly.
//!
//! The default, [`Interpolation::MonotoneCubic`], is a bicubic Hermite patch per grid cell
//! (the tensor product of cubic Hermite bases, e.g. C. de Boor, *A Practical Guide to
//! Splines*, 2001, ch. XVII), which is C¹ on the whole grid because neighbouring patches share
//! their nodal value, both first derivatives and the cross derivative:
//! * first derivatives at the nodes along each grid line are the shape-preserving tangents
//!   of F. N. Fritsch and R. E. Carlson, SIAM J. Numer. Anal. 17(2):238-246, 1980, in the
//!   weighted-harmonic-mean form of F. N. Fritsch and J. Butland, SIAM J. Sci. Stat.
//!   Comput. 5(2):300-304, 1984 (with the three-point end formula limited as in C. Moler,
//!   *Numerical Computing with MATLAB*, 2004, §3.4), so along every grid line the interpolant
//!   is monotone wherever the data are and has no overshoot (a tabulated efficiency peak is
//!   never exceeded along a line);
//! * cross derivatives are the mean of the three-point (parabolic) derivatives of the
//!   speed-tangents along the second axis and of the second-axis tangents along speed.
//!
//! It takes the same values as pyCycle's interpolant on every grid node, differs between
//! nodes by about the linear interpolation error ½·t(1−t)·h²·|f''| per axis, and has
//! continuous first derivatives, so a Newton solver sees a smooth residual. Each cell's
//! patch is stored in monomial form (c = M·G·Mᵀ with M the Hermite-to-monomial matrix and
//! G the cell's nodal data), so a lookup locates two cells (a bucket index per axis) and
//! evaluates one bicubic polynomial per table, without allocation.
//!
//! Outside the grid both interpolants extend linearly: `Multilinear` with the end cell as
//! pyCycle does, `MonotoneCubic` with the C¹ extension
//! f(x, y) = f(xb, yb) + Δx·fx + Δy·fy + Δx·Δy·fxy from the nearest boundary point
//! (xb, yb), Δ being the distance beyond the bound. Either way the [`GridPosition`] of the
//! result says which bound was passed: there is no silent extrapolation.
//!
//! # Scaling (pyCycle `elements/compressor_map.py`, `elements/turbine_map.py`,
//! components `MapScalars` and `ScaledMapValues`)
//! From the design values (subscript des) and the unscaled map at the design map point:
//! * compressor: s_Nc = Nc_des / NcMap_des, s_PR = (PR_des − 1)/(PRmap_des − 1),
//!   s_Wc = Wc_des / WcMap_des, s_eff = eff_des / effMap_des;
//! * turbine: s_Np = Np_des / NpMap_des, s_PR = (PR_des − 1)/(PRmap_des − 1),
//!   s_Wp = Wp_des / WpMap_des, s_eff = eff_des / effMap_des.
//!
//! Off design: Nc = s_Nc·NcMap, PR = 1 + s_PR·(PRmap − 1), Wc = s_Wc·WcMap,
//! eff = s_eff·effMap (turbines alike with Np, Wp). The scaling is linear, so the scaled
//! maps return the units of the design values given to them: give SI design values
//! (flows in kg/s or kg·√K/(s·Pa), speeds in the unit the engine model uses) to get SI out.
//!
//! # Surge margins (pyCycle `elements/compressor_map.py`, component `StallCalcs`)
//! The stall line is the map's R-line `RlineStall` (1.0 in every pyCycle map). On the
//! *unscaled* map, for an operating point (NcMap, RlineMap) with values WcMap, PRmap:
//! * SMN = 100·[(WcMap / Wc_N)/(PRmap / PR_N) − 1], (Wc_N, PR_N) the stall-line point at the
//!   same NcMap (constant speed);
//! * SMW = 100·(PR_W − PRmap)/PRmap, PR_W the stall-line pressure ratio at the NcMap where
//!   the stall-line corrected flow equals WcMap (constant flow). pyCycle finds that NcMap
//!   with a Newton balance; here each speed cell of the stall line is bracketed and solved
//!   by safeguarded Newton iteration (the crossing nearest the operating speed is taken if
//!   there are several), past the grid exactly on the linear extension.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::RangeError;

/// Errors of map loading, lookup and scaling.
#[derive(Debug, thiserror::Error)]
pub enum MapError {
    #[error("cannot read map file {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("map JSON does not parse: {0}")]
    Json(#[from] serde_json::Error),
    #[error("map {map}: {problem}")]
    InvalidMap { map: String, problem: String },
    #[error("{quantity} = {value} is not finite (valid: a finite number)")]
    NonFiniteInput { quantity: &'static str, value: f64 },
    #[error(transparent)]
    OutOfRange(#[from] RangeError),
    #[error(
        "map {map}: lookup at ({speed}, {second_axis}) overflows (valid: points whose \
         linear extrapolation stays finite)"
    )]
    NonFiniteResult {
        map: String,
        speed: f64,
        second_axis: f64,
    },
    #[error(
        "map {map}: corrected flow {corrected_flow} is not reached on the stall line \
         (its flow spans {min} to {max} on the grid and its end slopes do not extend to it)"
    )]
    StallLineNotReached {
        map: String,
        corrected_flow: f64,
        min: f64,
        max: f64,
    },
}

/// Where a lookup coordinate lies relative to its grid axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AxisPosition {
    /// Below the first node: the value is extrapolated.
    Below,
    /// Within the tabulated range (bounds included).
    #[default]
    Inside,
    /// Above the last node: the value is extrapolated.
    Above,
}

/// The `outside` flag of a lookup: the position on the speed axis and on the second axis
/// (R-line for compressors, map pressure ratio for turbines).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct GridPosition {
    pub speed: AxisPosition,
    pub second_axis: AxisPosition,
}

impl GridPosition {
    /// True when the lookup was extrapolated on either axis.
    pub fn is_outside(&self) -> bool {
        self.speed != AxisPosition::Inside || self.second_axis != AxisPosition::Inside
    }
}

/// A map quantity with its partial derivatives with respect to the two lookup coordinates
/// (the speed coordinate, and the R-line for compressors or the pressure ratio for turbines).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MapValue {
    pub value: f64,
    pub d_speed: f64,
    pub d_second_axis: f64,
}

/// How a map is interpolated between its nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// Bicubic Hermite with shape-preserving tangents, C¹ everywhere (the default).
    #[default]
    MonotoneCubic,
    /// pyCycle's own `slinear` interpolant: exact pyCycle parity, derivatives jump on grid lines.
    Multilinear,
}

/// Where a map's data came from, as recorded by `scripts/convert_maps.py`.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
pub struct MapSource {
    pub package: String,
    pub version: String,
    pub module: String,
    pub object: String,
    pub origin: String,
    pub reference: String,
}

/// A point on an unscaled compressor map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompressorMapCoordinates {
    /// `NcMap`, corrected speed as a fraction of the map's design speed.
    pub speed: f64,
    /// `RlineMap`.
    pub rline: f64,
}

/// A point on an unscaled turbine map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurbineMapCoordinates {
    /// `NpMap`, referred speed N/√Tt in map units.
    pub speed: f64,
    /// `PRmap`, total-pressure ratio Pt_in/Pt_out on the map.
    pub pressure_ratio: f64,
}

/// Unscaled compressor map values at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompressorMapPoint {
    /// `WcMap` (map units, lbm/s in pyCycle's maps).
    pub corrected_flow: MapValue,
    /// `PRmap`.
    pub pressure_ratio: MapValue,
    /// `effMap`, adiabatic (isentropic) efficiency.
    pub efficiency: MapValue,
    pub outside: GridPosition,
}

/// Unscaled turbine map values at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurbineMapPoint {
    /// `WpMap`, flow parameter W·√Tt/Pt (map units).
    pub flow_parameter: MapValue,
    /// `effMap`, adiabatic (isentropic) efficiency.
    pub efficiency: MapValue,
    pub outside: GridPosition,
}

/// Surge margins in percent, as pyCycle's `StallCalcs` defines them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurgeMargins {
    /// SMN, at constant corrected speed.
    pub constant_speed: f64,
    /// SMW, at constant corrected flow.
    pub constant_flow: f64,
    /// The stall-line point at the operating speed (used by SMN).
    pub stall_at_speed: CompressorMapCoordinates,
    /// The stall-line point at the operating flow (used by SMW).
    pub stall_at_flow: CompressorMapCoordinates,
}

/// Monomial coefficients c[q][p] of one table on one cell: f = Σ c[q][p]·t^p·u^q with
/// t, u ∈ [0, 1] the local coordinates along speed and the second axis.
type CellPolynomial = [[f64; 4]; 4];

/// N tables on one rectilinear grid: node values (multilinear) and, per cell, the
/// bicubic Hermite patch in monomial form (cubic).
#[derive(Debug, Clone)]
struct MapGrid<const N: usize> {
    speed: Axis,
    second: Axis,
    /// Row-major over (speed index, second-axis index).
    nodes: Vec<[f64; N]>,
    /// Row-major over (speed cell, second-axis cell).
    cells: Vec<[CellPolynomial; N]>,
}

/// A coordinate located on an axis: its cell, the clamped local coordinate t in [0, 1],
/// the inverse cell width and the distance beyond the axis bounds (zero inside).
#[derive(Debug, Clone, Copy)]
struct AxisLocation {
    cell: usize,
    t: f64,
    per_width: f64,
    excess: f64,
    position: AxisPosition,
}

/// A grid axis with a bucket index for locating cells: the buckets are no wider than the
/// narrowest cell, so a coordinate lies in its bucket's first cell or the next one.
#[derive(Debug, Clone)]
struct Axis {
    nodes: Vec<f64>,
    /// 1 / (cell width), per cell: lookups multiply instead of dividing.
    inverse_widths: Vec<f64>,
    buckets_per_unit: f64,
    first_cell: Vec<usize>,
}

impl Axis {
    /// At most this many buckets per cell (more only for extremely uneven axes, where the
    /// location falls back to stepping).
    const MAX_BUCKETS_PER_CELL: usize = 64;

    /// `nodes` must be finite and strictly increasing, at least two of them.
    fn new(nodes: Vec<f64>) -> Self {
        let cells = nodes.len() - 1;
        let span = nodes[cells] - nodes[0];
        let narrowest = nodes
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        let buckets =
            ((span / narrowest).ceil() as usize).clamp(1, Self::MAX_BUCKETS_PER_CELL * cells);
        let buckets_per_unit = buckets as f64 / span;
        let first_cell = (0..buckets)
            .map(|b| {
                let start = nodes[0] + b as f64 / buckets_per_unit;
                nodes[1..cells]
                    .iter()
                    .filter(|&&node| node <= start)
                    .count()
            })
            .collect();
        Axis {
            inverse_widths: nodes.windows(2).map(|w| 1.0 / (w[1] - w[0])).collect(),
            nodes,
            buckets_per_unit,
            first_cell,
        }
    }

    #[inline]
    fn first(&self) -> f64 {
        self.nodes[0]
    }

    #[inline]
    fn last(&self) -> f64 {
        self.nodes[self.nodes.len() - 1]
    }

    #[inline]
    fn cell_of(&self, x: f64) -> usize {
        let last_cell = self.nodes.len() - 2;
        let bucket =
            (((x - self.first()) * self.buckets_per_unit) as usize).min(self.first_cell.len() - 1);
        let mut cell = self.first_cell[bucket];
        // One step at most with the bucket sizing above; the loops also absorb rounding.
        while cell < last_cell && x >= self.nodes[cell + 1] {
            cell += 1;
        }
        while cell > 0 && x < self.nodes[cell] {
            cell -= 1;
        }
        cell
    }

    #[inline]
    fn locate(&self, x: f64) -> AxisLocation {
        let nodes = &self.nodes;
        let (cell, position) = if x < self.first() {
            (0, AxisPosition::Below)
        } else if x > self.last() {
            (nodes.len() - 2, AxisPosition::Above)
        } else {
            (self.cell_of(x), AxisPosition::Inside)
        };
        let clamped = x.clamp(self.first(), self.last());
        let per_width = self.inverse_widths[cell];
        AxisLocation {
            cell,
            t: (clamped - nodes[cell]) * per_width,
            per_width,
            excess: x - clamped,
            position,
        }
    }
}

/// Cubic Hermite basis in monomial form: row p holds the t^p coefficients of the weights of
/// (value at 0, value at 1, slope·h at 0, slope·h at 1).
const HERMITE_TO_MONOMIAL: [[f64; 4]; 4] = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [-3.0, 3.0, -2.0, -1.0],
    [2.0, -2.0, 1.0, 1.0],
];

/// c = (M·G·Mᵀ)ᵀ, G the nodal Hermite data of the cell (rows: speed basis, columns:
/// second-axis basis); stored transposed, indexed [u power][t power].
fn cell_polynomial(hermite: &[[f64; 4]; 4]) -> CellPolynomial {
    let m = &HERMITE_TO_MONOMIAL;
    let mut mg = [[0.0; 4]; 4];
    for p in 0..4 {
        for b in 0..4 {
            mg[p][b] = (0..4).map(|a| m[p][a] * hermite[a][b]).sum();
        }
    }
    let mut c = [[0.0; 4]; 4];
    for p in 0..4 {
        for q in 0..4 {
            c[q][p] = (0..4).map(|b| mg[p][b] * m[q][b]).sum();
        }
    }
    c
}

/// Value, d/dt, d/du and d²/dtdu of a cell polynomial. The u-polynomials of the four
/// t-powers are formed side by side (contiguous, so they vectorise), then combined in t;
/// powers are formed alongside the sums (Estrin's scheme) for a short dependency chain.
#[inline]
fn evaluate_polynomial(c: &CellPolynomial, t: f64, u: f64) -> [f64; 4] {
    let (t2, u2) = (t * t, u * u);
    let mut along_u = [0.0; 4];
    let mut along_u_slope = [0.0; 4];
    for p in 0..4 {
        along_u[p] = (c[0][p] + c[1][p] * u) + (c[2][p] + c[3][p] * u) * u2;
        along_u_slope[p] = (c[1][p] + 2.0 * u * c[2][p]) + 3.0 * u2 * c[3][p];
    }
    let cubic = |a: &[f64; 4]| (a[0] + a[1] * t) + (a[2] + a[3] * t) * t2;
    let slope = |a: &[f64; 4]| (a[1] + 2.0 * t * a[2]) + 3.0 * t2 * a[3];
    [
        cubic(&along_u),
        slope(&along_u),
        cubic(&along_u_slope),
        slope(&along_u_slope),
    ]
}

impl<const N: usize> MapGrid<N> {
    fn new(speed: Vec<f64>, second: Vec<f64>, tables: [Vec<f64>; N]) -> Self {
        let (nx, ny) = (speed.len(), second.len());
        let mut nodes = vec![[0.0; N]; nx * ny];
        let mut cells = vec![[[[0.0; 4]; 4]; N]; (nx - 1) * (ny - 1)];
        for (k, values) in tables.iter().enumerate() {
            let d_speed = along_speed(values, nx, ny, |line, out| {
                monotone_tangents(&speed, line, out)
            });
            let d_second = along_second(values, nx, ny, |line, out| {
                monotone_tangents(&second, line, out)
            });
            let cross_a = along_second(&d_speed, nx, ny, |line, out| {
                parabolic_tangents(&second, line, out)
            });
            let cross_b = along_speed(&d_second, nx, ny, |line, out| {
                parabolic_tangents(&speed, line, out)
            });
            for (node, value) in nodes.iter_mut().zip(values) {
                node[k] = *value;
            }
            for i in 0..nx - 1 {
                let hx = speed[i + 1] - speed[i];
                for j in 0..ny - 1 {
                    let hy = second[j + 1] - second[j];
                    let at = |a: usize, b: usize| (i + a) * ny + j + b;
                    let mut hermite = [[0.0; 4]; 4];
                    for a in 0..2 {
                        for b in 0..2 {
                            let node = at(a, b);
                            hermite[a][b] = values[node];
                            hermite[a][b + 2] = hy * d_second[node];
                            hermite[a + 2][b] = hx * d_speed[node];
                            hermite[a + 2][b + 2] = hx * hy * 0.5 * (cross_a[node] + cross_b[node]);
                        }
                    }
                    cells[i * (ny - 1) + j][k] = cell_polynomial(&hermite);
                }
            }
        }
        MapGrid {
            speed: Axis::new(speed),
            second: Axis::new(second),
            nodes,
            cells,
        }
    }

    fn bounds(&self) -> ((f64, f64), (f64, f64)) {
        let bounds = |axis: &Axis| (axis.first(), axis.last());
        (bounds(&self.speed), bounds(&self.second))
    }

    /// Values and first derivatives of all N tables at (x, y); no allocation.
    fn evaluate(
        &self,
        x: f64,
        y: f64,
        interpolation: Interpolation,
    ) -> ([MapValue; N], GridPosition) {
        let lx = self.speed.locate(x);
        let ly = self.second.locate(y);
        let values = match interpolation {
            Interpolation::MonotoneCubic => self.cubic(&lx, &ly),
            Interpolation::Multilinear => self.multilinear(&lx, &ly),
        };
        let position = GridPosition {
            speed: lx.position,
            second_axis: ly.position,
        };
        (values, position)
    }

    /// The cell's patch at the nearest point of the grid, extended C¹ past the bounds by
    /// f + Δx·fx + Δy·fy + Δx·Δy·fxy.
    fn cubic(&self, lx: &AxisLocation, ly: &AxisLocation) -> [MapValue; N] {
        let cell = &self.cells[lx.cell * (self.second.nodes.len() - 1) + ly.cell];
        let (per_x, per_y) = (lx.per_width, ly.per_width);
        let (ex, ey) = (lx.excess, ly.excess);
        std::array::from_fn(|k| {
            let [value, d_t, d_u, d_tu] = evaluate_polynomial(&cell[k], lx.t, ly.t);
            let (d_x, d_y, d_xy) = (d_t * per_x, d_u * per_y, d_tu * per_x * per_y);
            MapValue {
                value: value + ex * d_x + ey * d_y + ex * ey * d_xy,
                d_speed: d_x + ey * d_xy,
                d_second_axis: d_y + ex * d_xy,
            }
        })
    }

    /// pyCycle's `slinear`: bilinear on the cell, the end cell carried on past the bounds.
    fn multilinear(&self, lx: &AxisLocation, ly: &AxisLocation) -> [MapValue; N] {
        let ny = self.second.nodes.len();
        let t = lx.t + lx.excess * lx.per_width;
        let u = ly.t + ly.excess * ly.per_width;
        let corner = |a: usize, b: usize| &self.nodes[(lx.cell + a) * ny + ly.cell + b];
        let (f00, f10, f01, f11) = (corner(0, 0), corner(1, 0), corner(0, 1), corner(1, 1));
        std::array::from_fn(|k| {
            let low = f00[k] + t * (f10[k] - f00[k]);
            let high = f01[k] + t * (f11[k] - f01[k]);
            MapValue {
                value: low + u * (high - low),
                d_speed: ((1.0 - u) * (f10[k] - f00[k]) + u * (f11[k] - f01[k])) * lx.per_width,
                d_second_axis: (high - low) * ly.per_width,
            }
        })
    }
}

/// Applies a 1-D tangent rule to every line of constant second-axis index (along speed).
fn along_speed(
    values: &[f64],
    nx: usize,
    ny: usize,
    rule: impl Fn(&[f64], &mut [f64]),
) -> Vec<f64> {
    let mut result = vec![0.0; nx * ny];
    let mut line = vec![0.0; nx];
    let mut slopes = vec![0.0; nx];
    for j in 0..ny {
        for i in 0..nx {
            line[i] = values[i * ny + j];
        }
        rule(&line, &mut slopes);
        for i in 0..nx {
            result[i * ny + j] = slopes[i];
        }
    }
    result
}

/// Applies a 1-D tangent rule to every line of constant speed index (along the second axis).
fn along_second(
    values: &[f64],
    nx: usize,
    ny: usize,
    rule: impl Fn(&[f64], &mut [f64]),
) -> Vec<f64> {
    let mut result = vec![0.0; nx * ny];
    for (line, slopes) in values.chunks_exact(ny).zip(result.chunks_exact_mut(ny)) {
        rule(line, slopes);
    }
    result
}

/// Derivative at the first node of the parabola through three points, h0 and h1 the
/// interval widths and d0, d1 the secant slopes.
fn three_point_end_slope(h0: f64, h1: f64, d0: f64, d1: f64) -> f64 {
    ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1)
}

/// Fritsch-Butland shape-preserving tangents (with Moler's limited end formula).
fn monotone_tangents(x: &[f64], f: &[f64], slopes: &mut [f64]) {
    let n = x.len();
    let secant = |k: usize| (f[k + 1] - f[k]) / (x[k + 1] - x[k]);
    if n == 2 {
        slopes.fill(secant(0));
        return;
    }
    for k in 1..n - 1 {
        let (d0, d1) = (secant(k - 1), secant(k));
        slopes[k] = if d0 * d1 > 0.0 {
            let (h0, h1) = (x[k] - x[k - 1], x[k + 1] - x[k]);
            let (w0, w1) = (2.0 * h1 + h0, h1 + 2.0 * h0);
            (w0 + w1) / (w0 / d0 + w1 / d1)
        } else {
            0.0
        };
    }
    let limited_end = |h0: f64, h1: f64, d0: f64, d1: f64| {
        let slope = three_point_end_slope(h0, h1, d0, d1);
        if slope * d0 <= 0.0 {
            0.0
        } else if d0 * d1 < 0.0 && slope.abs() > 3.0 * d0.abs() {
            3.0 * d0
        } else {
            slope
        }
    };
    slopes[0] = limited_end(x[1] - x[0], x[2] - x[1], secant(0), secant(1));
    slopes[n - 1] = limited_end(
        x[n - 1] - x[n - 2],
        x[n - 2] - x[n - 3],
        secant(n - 2),
        secant(n - 3),
    );
}

/// Tangents of the parabola through each node and its neighbours (one-sided at the ends).
fn parabolic_tangents(x: &[f64], f: &[f64], slopes: &mut [f64]) {
    let n = x.len();
    let secant = |k: usize| (f[k + 1] - f[k]) / (x[k + 1] - x[k]);
    if n == 2 {
        slopes.fill(secant(0));
        return;
    }
    for k in 1..n - 1 {
        let (h0, h1) = (x[k] - x[k - 1], x[k + 1] - x[k]);
        slopes[k] = (h1 * secant(k - 1) + h0 * secant(k)) / (h0 + h1);
    }
    slopes[0] = three_point_end_slope(x[1] - x[0], x[2] - x[1], secant(0), secant(1));
    slopes[n - 1] = three_point_end_slope(
        x[n - 1] - x[n - 2],
        x[n - 2] - x[n - 3],
        secant(n - 2),
        secant(n - 3),
    );
}

fn finite(quantity: &'static str, value: f64) -> Result<f64, MapError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(MapError::NonFiniteInput { quantity, value })
    }
}

fn positive(quantity: &'static str, value: f64) -> Result<f64, MapError> {
    finite(quantity, value)?;
    Ok(RangeError::check_positive(quantity, value)?)
}

fn invalid(map: &str, problem: String) -> MapError {
    MapError::InvalidMap {
        map: map.to_string(),
        problem,
    }
}

fn check_axis(map: &str, axis_name: &str, axis: &[f64]) -> Result<(), MapError> {
    if axis.len() < 2 {
        return Err(invalid(
            map,
            format!("axis {axis_name} needs at least 2 nodes"),
        ));
    }
    if axis.iter().any(|v| !v.is_finite()) || axis.windows(2).any(|w| w[1] <= w[0]) {
        return Err(invalid(
            map,
            format!("axis {axis_name} must be finite and strictly increasing"),
        ));
    }
    Ok(())
}

impl<const N: usize> MapCore<N> {
    /// Checks a parsed map file (its `kind` against the expected one, the design values
    /// for finiteness, the axes and the table shapes) and builds the grid of one alpha slice.
    #[allow(clippy::too_many_arguments)]
    fn new(
        (file_kind, expected_kind): (&str, &str),
        name: String,
        source: MapSource,
        alpha_axis: &[f64],
        alpha: f64,
        design_values: &[(&'static str, f64)],
        axes: [(&str, Vec<f64>); 2],
        tables: [(&str, &[Vec<Vec<f64>>]); N],
    ) -> Result<Self, MapError> {
        if file_kind != expected_kind {
            return Err(invalid(
                &name,
                format!("kind is '{file_kind}', expected '{expected_kind}'"),
            ));
        }
        for &(quantity, value) in design_values {
            finite(quantity, value)?;
        }
        if alpha_axis.is_empty()
            || alpha_axis.iter().any(|v| !v.is_finite())
            || alpha_axis.windows(2).any(|w| w[1] <= w[0])
        {
            return Err(invalid(
                &name,
                "axis alphaMap must be non-empty, finite and strictly increasing".into(),
            ));
        }
        let [(speed_name, speed), (second_name, second)] = axes;
        check_axis(&name, speed_name, &speed)?;
        check_axis(&name, second_name, &second)?;
        let slice = alpha_axis.iter().position(|&a| a == alpha).ok_or_else(|| {
            invalid(
                &name,
                format!("alphaMap = {alpha} is not a tabulated slice (slices: {alpha_axis:?})"),
            )
        })?;
        let mut checked: [Vec<f64>; N] = std::array::from_fn(|_| Vec::new());
        for (slot, (table_name, table)) in checked.iter_mut().zip(tables) {
            let shape_ok = table.len() == alpha_axis.len()
                && table.iter().all(|s| {
                    s.len() == speed.len() && s.iter().all(|row| row.len() == second.len())
                });
            if !shape_ok {
                return Err(invalid(
                    &name,
                    format!(
                        "table {table_name} must be [{}][{}][{}] (alphaMap, {speed_name}, {second_name})",
                        alpha_axis.len(),
                        speed.len(),
                        second.len()
                    ),
                ));
            }
            *slot = table[slice].iter().flatten().copied().collect();
            if slot.iter().any(|v| !v.is_finite()) {
                return Err(invalid(
                    &name,
                    format!("table {table_name} holds non-finite values"),
                ));
            }
        }
        Ok(MapCore {
            name,
            source,
            alpha,
            grid: MapGrid::new(speed, second, checked),
        })
    }

    fn evaluate(
        &self,
        speed: f64,
        second: f64,
        interpolation: Interpolation,
        names: (&'static str, &'static str),
    ) -> Result<([MapValue; N], GridPosition), MapError> {
        finite(names.0, speed)?;
        finite(names.1, second)?;
        let (values, position) = self.grid.evaluate(speed, second, interpolation);
        // Inside the grid the patches are bounded by the (finite) data; only an
        // extrapolation far enough out can overflow.
        let all_finite = !position.is_outside()
            || values.iter().all(|v| {
                v.value.is_finite() && v.d_speed.is_finite() && v.d_second_axis.is_finite()
            });
        if all_finite {
            Ok((values, position))
        } else {
            Err(MapError::NonFiniteResult {
                map: self.name.clone(),
                speed,
                second_axis: second,
            })
        }
    }
}

fn read_file(path: &Path) -> Result<String, MapError> {
    std::fs::read_to_string(path).map_err(|source| MapError::Io {
        path: path.to_path_buf(),
        source,
    })
}

#[allow(non_snake_case)]
#[derive(Deserialize)]
struct CompressorDesignPointFile {
    alphaMap: f64,
    NcMap: f64,
    RlineMap: f64,
}

#[allow(non_snake_case)]
#[derive(Deserialize)]
struct CompressorMapFile {
    name: String,
    kind: String,
    source: MapSource,
    design_point: CompressorDesignPointFile,
    alphaMap: Vec<f64>,
    NcMap: Vec<f64>,
    RlineMap: Vec<f64>,
    RlineStall: f64,
    WcMap: Vec<Vec<Vec<f64>>>,
    PRmap: Vec<Vec<Vec<f64>>>,
    effMap: Vec<Vec<Vec<f64>>>,
}

#[allow(non_snake_case)]
#[derive(Deserialize)]
struct TurbineDesignPointFile {
    alphaMap: f64,
    NpMap: f64,
    PRmap: f64,
}

#[allow(non_snake_case)]
#[derive(Deserialize)]
struct TurbineMapFile {
    name: String,
    kind: String,
    source: MapSource,
    design_point: TurbineDesignPointFile,
    alphaMap: Vec<f64>,
    NpMap: Vec<f64>,
    PRmap: Vec<f64>,
    WpMap: Vec<Vec<Vec<f64>>>,
    effMap: Vec<Vec<Vec<f64>>>,
}

const COMPRESSOR_AXES: (&str, &str) = ("compressor map speed NcMap", "compressor RlineMap");
const TURBINE_AXES: (&str, &str) = (
    "turbine map speed NpMap",
    "turbine map pressure ratio PRmap",
);

use sealed::MapCore;

/// Items the public generic types need in their bounds but callers cannot name or implement.
mod sealed {
    use super::{MapError, MapGrid, MapSource};

    /// The parts of a map file common to compressors and turbines, checked and reduced to
    /// one alpha slice.
    pub struct MapCore<const N: usize> {
        pub(super) name: String,
        pub(super) source: MapSource,
        pub(super) alpha: f64,
        pub(super) grid: MapGrid<N>,
    }

    /// What tells a compressor map from a turbine map: its file format and the data kept
    /// beside the tables. Implemented in this module only.
    pub trait MapKind<const N: usize>: Sized {
        fn parse(json: &str, alpha: Option<f64>) -> Result<(MapCore<N>, Self), MapError>;
    }

    /// A map that can be scaled: where its design map point is, and its speed, pressure
    /// ratio, flow and efficiency at a map point. Implemented in this module only.
    pub trait Scalable {
        type Coordinates: Copy;
        fn design_point(&self) -> Self::Coordinates;
        fn map_values(&self, at: Self::Coordinates) -> Result<[f64; 4], MapError>;
    }
}

/// An unscaled performance map (one alpha slice): [`CompressorMap`] or [`TurbineMap`].
pub struct PerformanceMap<Kind, const N: usize> {
    core: MapCore<N>,
    kind: Kind,
    interpolation: Interpolation,
}

/// What a compressor map keeps beside its tables.
pub struct CompressorKind {
    design_point: CompressorMapCoordinates,
    stall_rline: f64,
}

/// What a turbine map keeps beside its tables.
pub struct TurbineKind {
    design_point: TurbineMapCoordinates,
}

/// An unscaled compressor map: WcMap, PRmap, effMap over (NcMap, RlineMap).
pub type CompressorMap = PerformanceMap<CompressorKind, 3>;
/// An unscaled turbine map: WpMap, effMap over (NpMap, PRmap).
pub type TurbineMap = PerformanceMap<TurbineKind, 2>;

impl<Kind: sealed::MapKind<N>, const N: usize> PerformanceMap<Kind, N> {
    /// Loads a map written by `scripts/convert_maps.py`, at pyCycle's design alphaMap.
    pub fn from_json_str(json: &str) -> Result<Self, MapError> {
        Self::parse(json, None)
    }

    /// Loads a map at a tabulated vane angle `alpha` (one of the file's alphaMap values).
    pub fn from_json_str_at_alpha(json: &str, alpha: f64) -> Result<Self, MapError> {
        Self::parse(json, Some(alpha))
    }

    /// Reads and loads a map file, at pyCycle's design alphaMap.
    pub fn from_json_path(path: impl AsRef<Path>) -> Result<Self, MapError> {
        Self::from_json_str(&read_file(path.as_ref())?)
    }

    fn parse(json: &str, alpha: Option<f64>) -> Result<Self, MapError> {
        let (core, kind) = Kind::parse(json, alpha)?;
        Ok(PerformanceMap {
            core,
            kind,
            interpolation: Interpolation::default(),
        })
    }
}

impl<Kind, const N: usize> PerformanceMap<Kind, N> {
    /// The same map with another interpolation.
    pub fn with_interpolation(mut self, interpolation: Interpolation) -> Self {
        self.interpolation = interpolation;
        self
    }

    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }

    pub fn name(&self) -> &str {
        &self.core.name
    }

    pub fn source(&self) -> &MapSource {
        &self.core.source
    }

    /// The alphaMap (vane angle) of the loaded slice.
    pub fn alpha(&self) -> f64 {
        self.core.alpha
    }

    /// Tabulated ranges: ((speed min, max), (second axis min, max)).
    pub fn bounds(&self) -> ((f64, f64), (f64, f64)) {
        self.core.grid.bounds()
    }
}

impl sealed::MapKind<3> for CompressorKind {
    fn parse(json: &str, alpha: Option<f64>) -> Result<(MapCore<3>, Self), MapError> {
        let file: CompressorMapFile = serde_json::from_str(json)?;
        let design = &file.design_point;
        let core = MapCore::new(
            (&file.kind, "compressor"),
            file.name,
            file.source,
            &file.alphaMap,
            alpha.unwrap_or(design.alphaMap),
            &[
                ("design alphaMap", design.alphaMap),
                ("design NcMap", design.NcMap),
                ("design RlineMap", design.RlineMap),
                ("RlineStall", file.RlineStall),
            ],
            [("NcMap", file.NcMap), ("RlineMap", file.RlineMap)],
            [
                ("WcMap", &file.WcMap),
                ("PRmap", &file.PRmap),
                ("effMap", &file.effMap),
            ],
        )?;
        let kind = CompressorKind {
            design_point: CompressorMapCoordinates {
                speed: design.NcMap,
                rline: design.RlineMap,
            },
            stall_rline: file.RlineStall,
        };
        Ok((core, kind))
    }
}

impl sealed::MapKind<2> for TurbineKind {
    fn parse(json: &str, alpha: Option<f64>) -> Result<(MapCore<2>, Self), MapError> {
        let file: TurbineMapFile = serde_json::from_str(json)?;
        let design = &file.design_point;
        let core = MapCore::new(
            (&file.kind, "turbine"),
            file.name,
            file.source,
            &file.alphaMap,
            alpha.unwrap_or(design.alphaMap),
            &[
                ("design alphaMap", design.alphaMap),
                ("design NpMap", design.NpMap),
                ("design PRmap", design.PRmap),
            ],
            [("NpMap", file.NpMap), ("PRmap", file.PRmap)],
            [("WpMap", &file.WpMap), ("effMap", &file.effMap)],
        )?;
        let kind = TurbineKind {
            design_point: TurbineMapCoordinates {
                speed: design.NpMap,
                pressure_ratio: design.PRmap,
            },
        };
        Ok((core, kind))
    }
}

impl CompressorMap {
    /// The design map point pyCycle evaluates in design mode (its `defaults`).
    pub fn design_point(&self) -> CompressorMapCoordinates {
        self.kind.design_point
    }

    /// The R-line pyCycle takes as the stall line (`RlineStall`).
    pub fn stall_rline(&self) -> f64 {
        self.kind.stall_rline
    }

    /// WcMap, PRmap, effMap at (NcMap, RlineMap) with derivatives; extrapolates linearly
    /// outside the grid and says so in `outside`.
    #[inline]
    pub fn lookup(&self, speed: f64, rline: f64) -> Result<CompressorMapPoint, MapError> {
        let ([corrected_flow, pressure_ratio, efficiency], outside) =
            self.core
                .evaluate(speed, rline, self.interpolation, COMPRESSOR_AXES)?;
        Ok(CompressorMapPoint {
            corrected_flow,
            pressure_ratio,
            efficiency,
            outside,
        })
    }

    /// SMN and SMW at the map point (NcMap, RlineMap), on the unscaled map as pyCycle does.
    pub fn surge_margins(&self, speed: f64, rline: f64) -> Result<SurgeMargins, MapError> {
        let operating = self.lookup(speed, rline)?;
        let flow = operating.corrected_flow.value;
        let pressure_ratio = operating.pressure_ratio.value;
        let at_speed = self.lookup(speed, self.kind.stall_rline)?;
        let stall_speed = self.stall_line_speed_for_flow(flow, speed)?;
        let at_flow = self.lookup(stall_speed, self.kind.stall_rline)?;
        let ratio_to_stall = (flow / at_speed.corrected_flow.value)
            / (pressure_ratio / at_speed.pressure_ratio.value);
        Ok(SurgeMargins {
            constant_speed: (ratio_to_stall - 1.0) * 100.0,
            constant_flow: (at_flow.pressure_ratio.value - pressure_ratio) / pressure_ratio * 100.0,
            stall_at_speed: CompressorMapCoordinates {
                speed,
                rline: self.kind.stall_rline,
            },
            stall_at_flow: CompressorMapCoordinates {
                speed: stall_speed,
                rline: self.kind.stall_rline,
            },
        })
    }

    /// The NcMap at which the stall line passes the corrected flow `flow`. Of several
    /// crossings the one nearest `near_speed` is taken; past the grid the stall line's
    /// flow is linear in speed, so the crossing there is exact.
    fn stall_line_speed_for_flow(&self, flow: f64, near_speed: f64) -> Result<f64, MapError> {
        let flow_at = |speed: f64| -> Result<MapValue, MapError> {
            Ok(self.lookup(speed, self.kind.stall_rline)?.corrected_flow)
        };
        let nodes = &self.core.grid.speed.nodes;
        let last = nodes.len() - 1;
        let mut best: Option<f64> = None;
        let mut consider = |speed: f64| {
            if best.is_none_or(|b| (speed - near_speed).abs() < (b - near_speed).abs()) {
                best = Some(speed);
            }
        };
        let mut lower = flow_at(nodes[0])?;
        let first = lower;
        if first.d_speed != 0.0 {
            let speed = nodes[0] + (flow - first.value) / first.d_speed;
            if speed <= nodes[0] {
                consider(speed);
            }
        }
        for i in 0..last {
            let upper = flow_at(nodes[i + 1])?;
            if (lower.value - flow) * (upper.value - flow) <= 0.0 {
                consider(self.solve_stall_flow_in_cell(
                    flow,
                    nodes[i],
                    nodes[i + 1],
                    lower.value,
                )?);
            }
            lower = upper;
        }
        if lower.d_speed != 0.0 {
            let speed = nodes[last] + (flow - lower.value) / lower.d_speed;
            if speed >= nodes[last] {
                consider(speed);
            }
        }
        best.ok_or_else(|| MapError::StallLineNotReached {
            map: self.core.name.clone(),
            corrected_flow: flow,
            min: first.value.min(lower.value),
            max: first.value.max(lower.value),
        })
    }

    /// Safeguarded Newton iteration (bisection when a step leaves the bracket) for the stall
    /// line flow = `flow` in one speed cell whose end values bracket it.
    fn solve_stall_flow_in_cell(
        &self,
        flow: f64,
        mut low: f64,
        mut high: f64,
        flow_low: f64,
    ) -> Result<f64, MapError> {
        let rising = flow_low <= flow;
        let mut speed = 0.5 * (low + high);
        let tolerance = 1e-14 * (high - low).max(1.0);
        for _ in 0..100 {
            let at = self.lookup(speed, self.kind.stall_rline)?.corrected_flow;
            let residual = at.value - flow;
            if residual == 0.0 {
                break;
            }
            if (residual < 0.0) == rising {
                low = speed;
            } else {
                high = speed;
            }
            let newton = speed - residual / at.d_speed;
            let next = if newton > low && newton < high {
                newton
            } else {
                0.5 * (low + high)
            };
            let converged = (next - speed).abs() <= tolerance;
            speed = next;
            if converged {
                break;
            }
        }
        Ok(speed)
    }
}

impl TurbineMap {
    /// The design map point pyCycle evaluates in design mode (its `defaults`).
    pub fn design_point(&self) -> TurbineMapCoordinates {
        self.kind.design_point
    }

    /// WpMap and effMap at (NpMap, PRmap) with derivatives; extrapolates linearly outside
    /// the grid and says so in `outside`.
    #[inline]
    pub fn lookup(&self, speed: f64, pressure_ratio: f64) -> Result<TurbineMapPoint, MapError> {
        let ([flow_parameter, efficiency], outside) =
            self.core
                .evaluate(speed, pressure_ratio, self.interpolation, TURBINE_AXES)?;
        Ok(TurbineMapPoint {
            flow_parameter,
            efficiency,
            outside,
        })
    }
}

/// Physical value and derivatives of a map quantity scaled by `scalar`, with the speed
/// derivative taken per unit physical speed (map speed = speed / speed_scalar) and the
/// second-axis derivative multiplied by `second_axis_chain`.
fn scale(value: MapValue, scalar: f64, speed_scalar: f64, second_axis_chain: f64) -> MapValue {
    MapValue {
        value: value.value * scalar,
        d_speed: value.d_speed * scalar / speed_scalar,
        d_second_axis: value.d_second_axis * scalar * second_axis_chain,
    }
}

/// 1 + s_PR (PRmap − 1) with its derivatives.
fn scale_pressure_ratio(map: MapValue, scalar: f64, speed_scalar: f64) -> MapValue {
    MapValue {
        value: 1.0 + scalar * (map.value - 1.0),
        ..scale(map, scalar, speed_scalar, 1.0)
    }
}

/// A component's design values, pyCycle's design-mode inputs, in the units the scaled map
/// shall return (SI in this project).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DesignPoint {
    /// Compressor: corrected speed Nc. Turbine: referred speed Np = N/√Tt_in.
    pub corrected_speed: f64,
    /// Compressor: corrected flow Wc. Turbine: flow parameter Wp = W·√Tt_in/Pt_in.
    pub flow: f64,
    /// Total-pressure ratio (compressor Pt_out/Pt_in, turbine Pt_in/Pt_out).
    pub pressure_ratio: f64,
    /// Adiabatic (isentropic) efficiency.
    pub efficiency: f64,
}

/// pyCycle's map scalars (compressor s_Nc, s_PR, s_Wc, s_eff; turbine s_Np, s_PR, s_Wp, s_eff).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapScalars {
    /// s_Nc = Nc_des / NcMap_des, s_Np = Np_des / NpMap_des.
    pub speed: f64,
    /// s_PR = (PR_des − 1)/(PRmap_des − 1).
    pub pressure_ratio: f64,
    /// s_Wc = Wc_des / WcMap_des, s_Wp = Wp_des / WpMap_des.
    pub flow: f64,
    /// s_eff = eff_des / effMap_des.
    pub efficiency: f64,
}

impl MapScalars {
    /// The scalars from the design values and the unscaled map's speed, pressure ratio,
    /// flow and efficiency at the design map point.
    fn from_map_values(design: &DesignPoint, map: [f64; 4]) -> Result<Self, MapError> {
        let [speed, pressure_ratio, flow, efficiency] = map;
        let ratio =
            |design_quantity, design_value, map_quantity, map_value| -> Result<f64, MapError> {
                Ok(positive(design_quantity, design_value)? / positive(map_quantity, map_value)?)
            };
        Ok(MapScalars {
            speed: ratio(
                "design corrected speed",
                design.corrected_speed,
                "design map speed",
                speed,
            )?,
            pressure_ratio: ratio(
                "design pressure ratio − 1",
                design.pressure_ratio - 1.0,
                "map pressure ratio − 1 at the design map point",
                pressure_ratio - 1.0,
            )?,
            flow: ratio(
                "design flow",
                design.flow,
                "map flow at the design map point",
                flow,
            )?,
            efficiency: ratio(
                "design efficiency",
                design.efficiency,
                "map efficiency at the design map point",
                efficiency,
            )?,
        })
    }

    fn check(&self) -> Result<(), MapError> {
        positive("speed scalar", self.speed)?;
        positive("pressure-ratio scalar", self.pressure_ratio)?;
        positive("flow scalar", self.flow)?;
        positive("efficiency scalar", self.efficiency)?;
        Ok(())
    }
}

impl sealed::Scalable for CompressorMap {
    type Coordinates = CompressorMapCoordinates;

    fn design_point(&self) -> CompressorMapCoordinates {
        CompressorMap::design_point(self)
    }

    fn map_values(&self, at: CompressorMapCoordinates) -> Result<[f64; 4], MapError> {
        let p = self.lookup(at.speed, at.rline)?;
        Ok([
            at.speed,
            p.pressure_ratio.value,
            p.corrected_flow.value,
            p.efficiency.value,
        ])
    }
}

impl sealed::Scalable for TurbineMap {
    type Coordinates = TurbineMapCoordinates;

    fn design_point(&self) -> TurbineMapCoordinates {
        TurbineMap::design_point(self)
    }

    fn map_values(&self, at: TurbineMapCoordinates) -> Result<[f64; 4], MapError> {
        let p = self.lookup(at.speed, at.pressure_ratio)?;
        Ok([
            at.speed,
            at.pressure_ratio,
            p.flow_parameter.value,
            p.efficiency.value,
        ])
    }
}

/// A map scaled to an engine's design point: [`ScaledCompressorMap`] or [`ScaledTurbineMap`].
pub struct ScaledMap<Map> {
    map: Map,
    scalars: MapScalars,
}

/// A compressor map scaled to an engine's design point.
pub type ScaledCompressorMap = ScaledMap<CompressorMap>;
/// A turbine map scaled to an engine's design point.
pub type ScaledTurbineMap = ScaledMap<TurbineMap>;

impl<Map: sealed::Scalable> ScaledMap<Map> {
    /// Scales `map` so that its design map point gives `design` (pyCycle design mode).
    pub fn from_design(map: Map, design: &DesignPoint) -> Result<Self, MapError> {
        let at = map.design_point();
        Self::from_design_at(map, design, at)
    }

    /// Scales `map` so that the map point `at` gives `design`.
    pub fn from_design_at(
        map: Map,
        design: &DesignPoint,
        at: Map::Coordinates,
    ) -> Result<Self, MapError> {
        let scalars = MapScalars::from_map_values(design, map.map_values(at)?)?;
        Ok(ScaledMap { map, scalars })
    }

    /// Uses given scalars (e.g. from a design run elsewhere); each must be positive.
    pub fn new(map: Map, scalars: MapScalars) -> Result<Self, MapError> {
        scalars.check()?;
        Ok(ScaledMap { map, scalars })
    }

    pub fn scalars(&self) -> MapScalars {
        self.scalars
    }

    pub fn map(&self) -> &Map {
        &self.map
    }
}

/// Physical compressor values at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScaledCompressorPoint {
    /// NcMap = Nc / s_Nc.
    pub map_speed: f64,
    /// Wc = s_Wc·WcMap; derivatives per unit corrected speed and per unit R-line.
    pub corrected_flow: MapValue,
    /// PR = 1 + s_PR·(PRmap − 1).
    pub pressure_ratio: MapValue,
    /// eff = s_eff·effMap.
    pub efficiency: MapValue,
    pub outside: GridPosition,
}

impl ScaledCompressorMap {
    /// Physical Wc, PR, eff at corrected speed Nc (units of the design speed) and R-line.
    pub fn lookup(
        &self,
        corrected_speed: f64,
        rline: f64,
    ) -> Result<ScaledCompressorPoint, MapError> {
        let s = &self.scalars;
        let map_speed = finite("corrected speed", corrected_speed)? / s.speed;
        let point = self.map.lookup(map_speed, rline)?;
        Ok(ScaledCompressorPoint {
            map_speed,
            corrected_flow: scale(point.corrected_flow, s.flow, s.speed, 1.0),
            pressure_ratio: scale_pressure_ratio(point.pressure_ratio, s.pressure_ratio, s.speed),
            efficiency: scale(point.efficiency, s.efficiency, s.speed, 1.0),
            outside: point.outside,
        })
    }

    /// SMN and SMW (percent) at corrected speed Nc and R-line, on the unscaled map as pyCycle does.
    pub fn surge_margins(
        &self,
        corrected_speed: f64,
        rline: f64,
    ) -> Result<SurgeMargins, MapError> {
        let map_speed = finite("corrected speed", corrected_speed)? / self.scalars.speed;
        self.map.surge_margins(map_speed, rline)
    }
}

/// Physical turbine values at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScaledTurbinePoint {
    /// NpMap = Np / s_Np.
    pub map_speed: f64,
    /// PRmap = 1 + (PR − 1)/s_PR.
    pub map_pressure_ratio: f64,
    /// Wp = s_Wp·WpMap; derivatives per unit referred speed and per unit pressure ratio.
    pub flow_parameter: MapValue,
    /// eff = s_eff·effMap.
    pub efficiency: MapValue,
    pub outside: GridPosition,
}

impl ScaledTurbineMap {
    /// Physical Wp and eff at referred speed Np (units of the design speed) and pressure ratio PR.
    pub fn lookup(
        &self,
        corrected_speed: f64,
        pressure_ratio: f64,
    ) -> Result<ScaledTurbinePoint, MapError> {
        let s = &self.scalars;
        let map_speed = finite("turbine referred speed", corrected_speed)? / s.speed;
        let map_pressure_ratio =
            1.0 + (finite("turbine pressure ratio", pressure_ratio)? - 1.0) / s.pressure_ratio;
        let point = self.map.lookup(map_speed, map_pressure_ratio)?;
        let per_pressure_ratio = 1.0 / s.pressure_ratio;
        Ok(ScaledTurbinePoint {
            map_speed,
            map_pressure_ratio,
            flow_parameter: scale(point.flow_parameter, s.flow, s.speed, per_pressure_ratio),
            efficiency: scale(point.efficiency, s.efficiency, s.speed, per_pressure_ratio),
            outside: point.outside,
        })
    }
}
