//! Tabulated equilibrium properties of air and fuel products for the hot path.
//!
//! The equilibrium states of air burning one fuel are tabulated once over temperature
//! T, ln p and the fuel-air ratio f (by TP solves of [`super::equilibrate_tp`]):
//! absolute enthalpy h, entropy s, equilibrium cp, gamma_s and molar mass at each node.
//! Between nodes h and s are cubic Hermite polynomials in T with the exact slopes
//! dh/dT = cp_eq and ds/dT = cp_eq/T at both ends (so cp is the derivative of the
//! interpolated h, and the HP and SP inverses are consistent with it); all quantities
//! are linear in ln p and in f. The inverses T(h) and T(s) find the temperature cell by
//! bisection on the interpolant's node values (which are the weighted node values), then
//! iterate Newton on the cubic inside that cell with a bisection fallback.
//!
//! Default grid ([`TableGrid::default_for`]): T 200-4000 K every 50 K, p 1 kPa-10 MPa
//! at 8 per decade, f from 0 to stoichiometric on 33 nodes crowded at both ends (77 x 33
//! x 33 nodes, 3.4 MB, built in about 1.3 s). Error bound, asserted by
//! tests/gas_equilibrium_table.rs against direct solves at all 77 824 cell centres (the
//! points farthest from the nodes): temperature of an HP or SP state within 0.75 K up
//! to 3000 K and 1 K to 4000 K, cp_eq within 0.3 %, gamma_s within 0.1 %.

use std::cmp::Ordering::Greater;
use std::sync::OnceLock;

use super::reactants::{EquilibriumFuel, Reactants};
use super::{equilibrate_tp, EquilibriumError, EquilibriumState};
use crate::error::RangeError;
use crate::gas::error::{GasError, GasResult};

/// Relative excess over the last fuel-air ratio node accepted as that node (round-off of
/// the stoichiometric ratio computed by another path, e.g. phi f_st at phi = 1).
const FUEL_AIR_RATIO_ROUND_OFF: f64 = 1e-12;

/// Grid of the table: the node values of T (K), log10 p (Pa) and f, each ascending.
#[derive(Debug, Clone, PartialEq)]
pub struct TableGrid {
    /// Temperature nodes, K.
    pub temperature: Vec<f64>,
    /// log10 of the pressure nodes in Pa.
    pub log10_pressure: Vec<f64>,
    /// Fuel-air ratio nodes, kg fuel per kg air.
    pub fuel_air_ratio: Vec<f64>,
}

impl TableGrid {
    /// The default grid for `fuel`: 200-4000 K every 50 K; 1 kPa-10 MPa at 8 per
    /// decade; f at 0, 0.0005, 0.001, 0.002, then every 0.004 up to 0.9 of
    /// stoichiometric and closer towards it (0.93, 0.96, 0.98, 0.99, 0.995, 1). The f
    /// nodes crowd at both ends because the properties are least linear in f there:
    /// the products' mixing entropy goes as f ln f near f = 0, and at stoichiometric
    /// the composition switches from excess O2 to CO and H2.
    pub fn default_for(fuel: &EquilibriumFuel) -> TableGrid {
        let stoichiometric = fuel.stoichiometric_fuel_air_ratio();
        let mut fuel_air_ratio = vec![0.0, 0.00025, 0.0005, 0.001, 0.0015, 0.002, 0.003];
        let mut f = 0.004;
        while f < 0.8 * stoichiometric - 1e-4 {
            fuel_air_ratio.push(f);
            f += if f < 0.02 { 0.002 } else { 0.004 };
        }
        for fraction in [0.8, 0.85, 0.9, 0.93, 0.96, 0.98, 0.99, 0.995, 1.0] {
            fuel_air_ratio.push(fraction * stoichiometric);
        }
        TableGrid {
            temperature: (0..77).map(|i| 200.0 + 50.0 * i as f64).collect(),
            log10_pressure: (0..33).map(|i| 3.0 + 0.125 * i as f64).collect(),
            fuel_air_ratio,
        }
    }
}

/// Properties at one state interpolated from the table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TabulatedState {
    /// Temperature, K.
    pub temperature: f64,
    /// Absolute enthalpy, J/kg.
    pub enthalpy: f64,
    /// Entropy, J/(kg K).
    pub entropy: f64,
    /// Equilibrium cp, J/(kg K).
    pub cp_equilibrium: f64,
    /// Isentropic exponent with shifting equilibrium.
    pub gamma_s: f64,
    /// Molar mass, g/mol.
    pub molar_mass: f64,
}

/// Node values: h, s, cp_eq, gamma_s, molar mass.
type Node = [f64; 5];

/// Equilibrium properties of air and one fuel's products over (T, p, f).
#[derive(Debug, Clone)]
pub struct EquilibriumTable {
    grid: TableGrid,
    nodes: Vec<Node>,
    /// Pressure range of the grid, Pa.
    pressure_range: (f64, f64),
    /// Node spacing of the temperature and log10 pressure axes.
    temperature_spacing: Spacing,
    pressure_spacing: Spacing,
}

/// How the cell of a value is found on one axis: by its index for evenly spaced nodes
/// (the default grid's T and log10 p), else by binary search.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Spacing {
    first: f64,
    inverse_step: f64,
    even: bool,
}

impl Spacing {
    fn of(nodes: &[f64]) -> Spacing {
        let step = nodes[1] - nodes[0];
        let even = nodes
            .windows(2)
            .all(|pair| ((pair[1] - pair[0]) - step).abs() <= 1e-12 * step.abs());
        Spacing {
            first: nodes[0],
            inverse_step: 1.0 / step,
            even,
        }
    }
}

/// Index of the cell holding `x` (within the axis) and the fraction across it.
fn cell(x: f64, nodes: &[f64]) -> (usize, f64) {
    let index = nodes
        .partition_point(|&node| node <= x)
        .clamp(1, nodes.len() - 1)
        - 1;
    fraction_in(x, nodes, index)
}

/// [`cell`] on an axis of known spacing.
fn cell_on(x: f64, nodes: &[f64], spacing: Spacing) -> (usize, f64) {
    if !spacing.even {
        return cell(x, nodes);
    }
    let position = ((x - spacing.first) * spacing.inverse_step).floor();
    // The cast saturates (NaN to 0); the clamp keeps the last cell for the last node.
    let index = (position.max(0.0) as usize).min(nodes.len() - 2);
    fraction_in(x, nodes, index)
}

fn fraction_in(x: f64, nodes: &[f64], index: usize) -> (usize, f64) {
    let (a, b) = (nodes[index], nodes[index + 1]);
    (index, ((x - a) / (b - a)).clamp(0.0, 1.0))
}

fn axis_range(nodes: &[f64]) -> (f64, f64) {
    (nodes[0], nodes[nodes.len() - 1])
}

impl EquilibriumTable {
    /// The table of air burning `fuel` on `grid` (T within 200-6000 K, p within
    /// 10 Pa-100 MPa, f within 0-0.15, at least two nodes per axis).
    pub fn new(fuel: &EquilibriumFuel, grid: TableGrid) -> Result<Self, EquilibriumError> {
        for (name, axis) in [
            ("table temperature node count", &grid.temperature),
            ("table pressure node count", &grid.log10_pressure),
            ("table fuel-air ratio node count", &grid.fuel_air_ratio),
        ] {
            RangeError::check(name, axis.len() as f64, 2.0, 1e4)?;
            let ascending = |pair: &&[f64]| pair[1].partial_cmp(&pair[0]) == Some(Greater);
            if let Some(pair) = axis.windows(2).find(|pair| !ascending(pair)) {
                return Err(RangeError {
                    quantity: "table node (ascending)",
                    value: pair[1],
                    min: pair[0],
                    max: f64::MAX,
                }
                .into());
            }
        }
        let nodes_per_axis = grid.temperature.len() * grid.log10_pressure.len();
        let mut nodes = Vec::with_capacity(nodes_per_axis * grid.fuel_air_ratio.len());
        for &f in &grid.fuel_air_ratio {
            let elements = Reactants::air_and_fuel(300.0, fuel, f)?.elements;
            for &log10_p in &grid.log10_pressure {
                let p = 10f64.powf(log10_p);
                let mut previous: Option<EquilibriumState> = None;
                for &t in &grid.temperature {
                    let state = equilibrate_tp(&elements, t, p, previous.as_ref())
                        .or_else(|_| equilibrate_tp(&elements, t, p, None))?;
                    nodes.push([
                        state.enthalpy(),
                        state.entropy(),
                        state.cp_equilibrium(),
                        state.gamma_s(),
                        state.molar_mass(),
                    ]);
                    previous = Some(state);
                }
            }
        }
        let (p_min, p_max) = axis_range(&grid.log10_pressure);
        Ok(Self {
            pressure_range: (10f64.powf(p_min), 10f64.powf(p_max)),
            temperature_spacing: Spacing::of(&grid.temperature),
            pressure_spacing: Spacing::of(&grid.log10_pressure),
            grid,
            nodes,
        })
    }

    /// The table of Jet-A ([`EquilibriumFuel::JET_A`]) on the default grid, built on
    /// first use (0.4-1.5 s) and shared by every caller afterwards.
    pub fn jet_a() -> Result<&'static EquilibriumTable, EquilibriumError> {
        static TABLE: OnceLock<Result<EquilibriumTable, EquilibriumError>> = OnceLock::new();
        let fuel = EquilibriumFuel::JET_A;
        TABLE
            .get_or_init(|| EquilibriumTable::new(&fuel, TableGrid::default_for(&fuel)))
            .as_ref()
            .map_err(|e| *e)
    }

    /// The grid.
    pub fn grid(&self) -> &TableGrid {
        &self.grid
    }

    /// Lowest and highest pressure of the grid, Pa.
    pub fn pressure_range(&self) -> (f64, f64) {
        self.pressure_range
    }

    /// Memory of the node values, bytes.
    pub fn size_bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<Node>()
    }

    fn node(&self, i: usize, j: usize, k: usize) -> &Node {
        let (nt, np) = (self.grid.temperature.len(), self.grid.log10_pressure.len());
        &self.nodes[(k * np + j) * nt + i]
    }

    /// The (p, f) cell and weights after range checks.
    fn pressure_and_fuel(
        &self,
        pressure: f64,
        fuel_air_ratio: f64,
    ) -> Result<[(usize, usize, f64); 4], RangeError> {
        let (p_min, p_max) = self.pressure_range;
        RangeError::check("pressure, Pa", pressure, p_min, p_max)?;
        let (f_min, f_max) = axis_range(&self.grid.fuel_air_ratio);
        // phi f_st computed at phi = 1 may land an ulp above the last node.
        RangeError::check(
            "fuel-air ratio",
            fuel_air_ratio,
            f_min,
            f_max * (1.0 + FUEL_AIR_RATIO_ROUND_OFF),
        )?;
        let (j, wp) = cell_on(
            pressure.log10(),
            &self.grid.log10_pressure,
            self.pressure_spacing,
        );
        let (k, wf) = cell(fuel_air_ratio, &self.grid.fuel_air_ratio);
        Ok([
            (j, k, (1.0 - wp) * (1.0 - wf)),
            (j + 1, k, wp * (1.0 - wf)),
            (j, k + 1, (1.0 - wp) * wf),
            (j + 1, k + 1, wp * wf),
        ])
    }

    /// Interpolated state at temperature `t` in the (p, f) cell `corners`.
    fn at(&self, t: f64, corners: &[(usize, usize, f64); 4]) -> TabulatedState {
        let (i, u) = cell_on(t, &self.grid.temperature, self.temperature_spacing);
        let (t0, t1) = (self.grid.temperature[i], self.grid.temperature[i + 1]);
        let step = t1 - t0;
        // Cubic Hermite basis on [t0, t1] and its derivative.
        let (u2, u3) = (u * u, u * u * u);
        let (h00, h10, h01, h11) = (
            2.0 * u3 - 3.0 * u2 + 1.0,
            u3 - 2.0 * u2 + u,
            -2.0 * u3 + 3.0 * u2,
            u3 - u2,
        );
        let (d00, d10, d01, d11) = (
            (6.0 * u2 - 6.0 * u) / step,
            (3.0 * u2 - 4.0 * u + 1.0) / step,
            (-6.0 * u2 + 6.0 * u) / step,
            (3.0 * u2 - 2.0 * u) / step,
        );
        let mut out = TabulatedState {
            temperature: t,
            enthalpy: 0.0,
            entropy: 0.0,
            cp_equilibrium: 0.0,
            gamma_s: 0.0,
            molar_mass: 0.0,
        };
        for &(j, k, w) in corners {
            if w == 0.0 {
                continue;
            }
            let (a, b) = (self.node(i, j, k), self.node(i + 1, j, k));
            let (slope_a, slope_b) = (a[2] * step, b[2] * step);
            out.enthalpy += w * (h00 * a[0] + h10 * slope_a + h01 * b[0] + h11 * slope_b);
            out.cp_equilibrium += w * (d00 * a[0] + d10 * slope_a + d01 * b[0] + d11 * slope_b);
            let (ds_a, ds_b) = (a[2] / t0 * step, b[2] / t1 * step);
            out.entropy += w * (h00 * a[1] + h10 * ds_a + h01 * b[1] + h11 * ds_b);
            out.gamma_s += w * (a[3] + u * (b[3] - a[3]));
            out.molar_mass += w * (a[4] + u * (b[4] - a[4]));
        }
        out
    }

    /// State at temperature `temperature` (K), pressure `pressure` (Pa) and fuel-air
    /// ratio `fuel_air_ratio`.
    pub fn state_tp(
        &self,
        temperature: f64,
        pressure: f64,
        fuel_air_ratio: f64,
    ) -> Result<TabulatedState, RangeError> {
        self.at_pressure(pressure, fuel_air_ratio)?
            .state(temperature)
    }

    /// The (p, f) cell of `pressure` (Pa) and `fuel_air_ratio`, for states at several
    /// temperatures (the cell is found once).
    pub(crate) fn at_pressure(
        &self,
        pressure: f64,
        fuel_air_ratio: f64,
    ) -> Result<PressureCell<'_>, RangeError> {
        Ok(PressureCell {
            table: self,
            corners: self.pressure_and_fuel(pressure, fuel_air_ratio)?,
        })
    }

    /// State of absolute enthalpy `enthalpy` (J/kg) at `pressure` and `fuel_air_ratio`.
    pub fn state_hp(
        &self,
        enthalpy: f64,
        pressure: f64,
        fuel_air_ratio: f64,
    ) -> Result<TabulatedState, RangeError> {
        let corners = self.pressure_and_fuel(pressure, fuel_air_ratio)?;
        self.invert(enthalpy, "enthalpy, J/kg", &corners, 0, |s| {
            s.cp_equilibrium
        })
    }

    /// State of entropy `entropy` (J/(kg K)) at `pressure` and `fuel_air_ratio`.
    pub fn state_sp(
        &self,
        entropy: f64,
        pressure: f64,
        fuel_air_ratio: f64,
    ) -> Result<TabulatedState, RangeError> {
        let corners = self.pressure_and_fuel(pressure, fuel_air_ratio)?;
        self.invert(entropy, "entropy, J/(kg K)", &corners, 1, |s| {
            s.cp_equilibrium / s.temperature
        })
    }

    /// Value of node component `component` (0 h, 1 s) at temperature node `i`, weighted
    /// over the (p, f) cell `corners`: the interpolant's value there.
    fn node_value(&self, i: usize, corners: &[(usize, usize, f64); 4], component: usize) -> f64 {
        corners
            .iter()
            .map(|&(j, k, w)| w * self.node(i, j, k)[component])
            .sum()
    }

    /// T where node component `component` (0 h, 1 s, both rising with T) of the
    /// interpolant equals `target`: the temperature cell by bisection on the node values,
    /// then Newton iteration inside it on the cubic, safeguarded by bisection.
    fn invert(
        &self,
        target: f64,
        quantity: &'static str,
        corners: &[(usize, usize, f64); 4],
        component: usize,
        slope: fn(&TabulatedState) -> f64,
    ) -> Result<TabulatedState, RangeError> {
        let nodes = &self.grid.temperature;
        let last = nodes.len() - 1;
        let (v_low, v_high) = (
            self.node_value(0, corners, component),
            self.node_value(last, corners, component),
        );
        RangeError::check(quantity, target, v_low, v_high)?;
        // Largest node i with value(i) <= target, below the last.
        let (mut i, mut above) = (0, last);
        while above - i > 1 {
            let middle = (i + above) / 2;
            if self.node_value(middle, corners, component) <= target {
                i = middle;
            } else {
                above = middle;
            }
        }
        let (mut low, mut high) = (nodes[i], nodes[i + 1]);
        let (a, b) = (
            self.node_value(i, corners, component),
            self.node_value(i + 1, corners, component),
        );
        let mut t = low + (high - low) * (target - a) / (b - a);
        let mut state = self.at(t, corners);
        let value = |s: &TabulatedState| {
            if component == 0 {
                s.enthalpy
            } else {
                s.entropy
            }
        };
        for _ in 0..60 {
            let residual = value(&state) - target;
            if residual > 0.0 {
                high = t;
            } else {
                low = t;
            }
            let newton = t - residual / slope(&state);
            let next = if newton > low && newton < high {
                newton
            } else {
                0.5 * (low + high)
            };
            let done = (next - t).abs() <= 1e-9 * t;
            t = next;
            state = self.at(t, corners);
            if done {
                break;
            }
        }
        Ok(state)
    }
}

/// One (p, f) cell of a table: states at one pressure and fuel-air ratio.
pub(crate) struct PressureCell<'a> {
    table: &'a EquilibriumTable,
    corners: [(usize, usize, f64); 4],
}

impl PressureCell<'_> {
    /// State at temperature `temperature` (K).
    pub(crate) fn state(&self, temperature: f64) -> Result<TabulatedState, RangeError> {
        let (t_min, t_max) = axis_range(&self.table.grid.temperature);
        RangeError::check("temperature, K", temperature, t_min, t_max)?;
        Ok(self.table.at(temperature, &self.corners))
    }
}

/// The shared Jet-A table ([`EquilibriumTable::jet_a`]) with its build failure as a
/// [`GasError`], for the gas-dynamics elements.
pub(crate) fn shared_table() -> GasResult<&'static EquilibriumTable> {
    EquilibriumTable::jet_a().map_err(|e| match e {
        EquilibriumError::OutOfRange(range) => GasError::OutOfRange(range),
        EquilibriumError::NotConverged { iterations } => GasError::NoConvergence {
            quantity: "equilibrium table",
            residual: iterations as f64,
        },
    })
}
