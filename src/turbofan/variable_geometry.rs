//! Variable compressor geometry (inlet guide vanes, stator reset) as scheduled map
//! modifiers: the stage's map flow, pressure rise and efficiency multiplied by factors
//! scheduled over its relative corrected speed Nc/Nc,design, the way NPSS and pyCycle
//! model variable vanes without a map per vane angle (Walsh & Fletcher, *Gas Turbine
//! Performance*, 2nd ed., 2004, on variable stators: a vane reset moves the speed lines
//! in flow, pressure ratio and efficiency, and is scheduled on corrected speed; the
//! J58's movable inlet guide vanes were scheduled on compressor-inlet temperature,
//! which at a given mechanical speed is corrected speed).
//!
//! At corrected speed fraction n the scaled map values become
//!   Wc = k_W(n) Wc_map,  PR = 1 + k_PR(n) (PR_map - 1),  eta = k_eta(n) eta_map,
//! with each factor linear between the schedule's points and held at its ends. The
//! factors are 1 at n = 1, so the design point and the map scaling stay those of the
//! fixed-geometry map.

use serde::{Deserialize, Serialize};

/// One point of the schedule.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometryPoint {
    /// Corrected speed over the design corrected speed, Nc/Nc,design.
    pub relative_corrected_speed: f64,
    /// Map corrected-flow factor k_W.
    pub flow: f64,
    /// Factor k_PR on the map's pressure rise PR - 1.
    pub pressure_rise: f64,
    /// Map efficiency factor k_eta.
    pub efficiency: f64,
}

/// The map modifiers at one corrected speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapModifiers {
    pub flow: f64,
    pub pressure_rise: f64,
    pub efficiency: f64,
}

/// A vane schedule: points in increasing corrected speed, every factor positive and 1 at
/// the design speed (checked when the definition is read).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Vec<GeometryPoint>", into = "Vec<GeometryPoint>")]
pub struct VariableGeometry {
    points: Vec<GeometryPoint>,
}

/// How far from 1 a factor at the design speed may be (round-off in the file).
const DESIGN_FACTOR_TOLERANCE: f64 = 1e-9;

impl TryFrom<Vec<GeometryPoint>> for VariableGeometry {
    type Error = String;

    fn try_from(points: Vec<GeometryPoint>) -> Result<Self, String> {
        if points.is_empty() {
            return Err("variable_geometry: the schedule has no points".into());
        }
        for pair in points.windows(2) {
            let (lower, upper) = (
                pair[0].relative_corrected_speed,
                pair[1].relative_corrected_speed,
            );
            // NaN compares as unordered and is refused too.
            if upper.partial_cmp(&lower) != Some(std::cmp::Ordering::Greater) {
                return Err(format!(
                    "variable_geometry: relative_corrected_speed must increase, but {} follows {}",
                    pair[1].relative_corrected_speed, pair[0].relative_corrected_speed
                ));
            }
        }
        for p in &points {
            for (name, factor) in [
                ("flow", p.flow),
                ("pressure_rise", p.pressure_rise),
                ("efficiency", p.efficiency),
            ] {
                if !(factor.is_finite() && factor > 0.0) {
                    return Err(format!(
                        "variable_geometry: {name} = {factor} at relative_corrected_speed {} \
                         must be a positive number",
                        p.relative_corrected_speed
                    ));
                }
            }
        }
        let schedule = VariableGeometry { points };
        let design = schedule.modifiers(1.0);
        for (name, factor) in [
            ("flow", design.flow),
            ("pressure_rise", design.pressure_rise),
            ("efficiency", design.efficiency),
        ] {
            if (factor - 1.0).abs() > DESIGN_FACTOR_TOLERANCE {
                return Err(format!(
                    "variable_geometry: {name} = {factor} at the design speed \
                     (relative_corrected_speed 1) must be 1, the map is scaled there"
                ));
            }
        }
        Ok(schedule)
    }
}

impl From<VariableGeometry> for Vec<GeometryPoint> {
    fn from(schedule: VariableGeometry) -> Self {
        schedule.points
    }
}

impl VariableGeometry {
    /// The factors at `relative_speed` (linear between points, held beyond the ends).
    pub fn modifiers(&self, relative_speed: f64) -> MapModifiers {
        let at = |p: &GeometryPoint| MapModifiers {
            flow: p.flow,
            pressure_rise: p.pressure_rise,
            efficiency: p.efficiency,
        };
        let first = &self.points[0];
        let last = &self.points[self.points.len() - 1];
        if relative_speed <= first.relative_corrected_speed {
            return at(first);
        }
        if relative_speed >= last.relative_corrected_speed {
            return at(last);
        }
        let upper = self
            .points
            .iter()
            .position(|p| p.relative_corrected_speed > relative_speed)
            .unwrap_or(self.points.len() - 1);
        let (a, b) = (&self.points[upper - 1], &self.points[upper]);
        let s = (relative_speed - a.relative_corrected_speed)
            / (b.relative_corrected_speed - a.relative_corrected_speed);
        let blend = |x: f64, y: f64| x + s * (y - x);
        MapModifiers {
            flow: blend(a.flow, b.flow),
            pressure_rise: blend(a.pressure_rise, b.pressure_rise),
            efficiency: blend(a.efficiency, b.efficiency),
        }
    }
}

/// Applies `modifiers` to a scaled map's pressure ratio, corrected flow and efficiency.
pub fn modified(
    modifiers: MapModifiers,
    pressure_ratio: f64,
    flow: f64,
    efficiency: f64,
) -> (f64, f64, f64) {
    (
        1.0 + modifiers.pressure_rise * (pressure_ratio - 1.0),
        modifiers.flow * flow,
        modifiers.efficiency * efficiency,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(n: f64, flow: f64) -> GeometryPoint {
        GeometryPoint {
            relative_corrected_speed: n,
            flow,
            pressure_rise: 1.0,
            efficiency: 1.0,
        }
    }

    #[test]
    fn interpolates_and_holds_the_ends() {
        let s = VariableGeometry::try_from(vec![point(1.0, 1.0), point(1.2, 1.1)]).unwrap();
        assert_eq!(s.modifiers(0.5).flow, 1.0);
        assert!((s.modifiers(1.1).flow - 1.05).abs() < 1e-12);
        assert_eq!(s.modifiers(2.0).flow, 1.1);
    }

    #[test]
    fn refuses_a_schedule_that_moves_the_design_point_or_is_unordered() {
        let moved = VariableGeometry::try_from(vec![point(0.9, 1.0), point(1.1, 1.1)]);
        assert!(moved.unwrap_err().contains("design speed"));
        let unordered = VariableGeometry::try_from(vec![point(1.2, 1.0), point(1.0, 1.0)]);
        assert!(unordered.unwrap_err().contains("must increase"));
        let negative = VariableGeometry::try_from(vec![point(1.0, 1.0), point(1.2, -1.0)]);
        assert!(negative.unwrap_err().contains("positive"));
    }
}
