//! Design-point scaling of the maps and lookups in physical units.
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

use super::sealed;
use super::{
    finite, positive, CompressorMap, CompressorMapCoordinates, GridPosition, MapError, MapValue,
    SurgeMargins, TurbineMap, TurbineMapCoordinates,
};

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
        self.map
            .surge_margins(self.map_speed(corrected_speed)?, rline)
    }

    /// SMN alone (percent) at corrected speed Nc and R-line (what a running engine reports;
    /// the cheap half of [`ScaledCompressorMap::surge_margins`]).
    pub fn constant_speed_surge_margin(
        &self,
        corrected_speed: f64,
        rline: f64,
    ) -> Result<f64, MapError> {
        self.map
            .constant_speed_surge_margin(self.map_speed(corrected_speed)?, rline)
    }

    /// NcMap of corrected speed Nc (on the unscaled map, where the surge margins are taken).
    fn map_speed(&self, corrected_speed: f64) -> Result<f64, MapError> {
        Ok(finite("corrected speed", corrected_speed)? / self.scalars.speed)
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
