//! Reading the map files: the JSON written by `scripts/convert_maps.py` from pyCycle's
//! published maps, checked (kind, finite design values, strictly increasing axes, table
//! shapes, finite tables) and reduced to one alpha slice.
//! The format and the maps' origin: [`super`].

use std::path::Path;

use serde::Deserialize;

use super::interpolation::MapGrid;
use super::sealed::{self, MapCore};
use super::{
    finite, CompressorKind, CompressorMapCoordinates, Interpolation, MapError, MapSource,
    PerformanceMap, TurbineKind, TurbineMapCoordinates,
};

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
