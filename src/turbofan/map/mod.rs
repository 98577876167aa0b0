//! Compressor and turbine performance maps in NASA pyCycle's form: smooth lookups with
//! partial derivatives, design-point map scaling and surge (stall) margins, one concern
//! per file:
//!
//! * [`file`]: reading and checking the map files;
//! * [`interpolation`]: the grid and its interpolants (pyCycle's multilinear, the C¹
//!   monotone bicubic);
//! * [`scaling`]: pyCycle's design-point map scaling and the scaled lookups;
//! * [`stall`]: the stall line and the surge margins.
//!
//! # Data
//! The maps are pyCycle's published maps (package `om-pycycle` 4.4.0, `pycycle/maps/`,
//! themselves Python versions of NPSS map files), converted to JSON by
//! `scripts/convert_maps.py` into `resources/maps/`. Reference for pyCycle:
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

use std::path::PathBuf;

use serde::Deserialize;

use crate::error::RangeError;

pub mod file;
pub mod interpolation;
pub mod scaling;
pub mod stall;

use interpolation::MapGrid;
pub use scaling::{
    DesignPoint, MapScalars, ScaledCompressorMap, ScaledCompressorPoint, ScaledMap,
    ScaledTurbineMap, ScaledTurbinePoint,
};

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
    #[error("map {map}: the stall-line speed of corrected flow {corrected_flow} did not converge")]
    StallLineNotConverged { map: String, corrected_flow: f64 },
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

impl<const N: usize> MapCore<N> {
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
