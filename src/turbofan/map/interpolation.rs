//! Interpolation of the map tables on their rectilinear grid.
//!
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

use super::{AxisPosition, GridPosition, Interpolation, MapValue};

/// Monomial coefficients c[q][p] of one table on one cell: f = Σ c[q][p]·t^p·u^q with
/// t, u ∈ [0, 1] the local coordinates along speed and the second axis.
type CellPolynomial = [[f64; 4]; 4];

/// N tables on one rectilinear grid: node values (multilinear) and, per cell, the
/// bicubic Hermite patch in monomial form (cubic).
#[derive(Debug, Clone)]
pub(super) struct MapGrid<const N: usize> {
    pub(super) speed: Axis,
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
pub(super) struct Axis {
    pub(super) nodes: Vec<f64>,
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
    pub(super) fn new(speed: Vec<f64>, second: Vec<f64>, tables: [Vec<f64>; N]) -> Self {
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

    pub(super) fn bounds(&self) -> ((f64, f64), (f64, f64)) {
        let bounds = |axis: &Axis| (axis.first(), axis.last());
        (bounds(&self.speed), bounds(&self.second))
    }

    /// Values and first derivatives of all N tables at (x, y); no allocation.
    pub(super) fn evaluate(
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
