//! The stall line of a compressor map and the surge margins measured from it.
//!
//! # Surge margins (pyCycle `elements/compressor_map.py`, component `StallCalcs`)
//! The stall line is the map's R-line `RlineStall` (1.0 in every pyCycle map). On the
//! *unscaled* map, for an operating point (NcMap, RlineMap) with values WcMap, PRmap:
//! * SMN = 100·[(WcMap / Wc_N)/(PRmap / PR_N) − 1], (Wc_N, PR_N) the stall-line point at the
//!   same NcMap (constant speed);
//! * SMW = 100·(PR_W − PRmap)/PRmap, PR_W the stall-line pressure ratio at the NcMap where
//!   the stall-line corrected flow equals WcMap (constant flow). pyCycle finds that NcMap
//!   with a Newton balance; here each speed cell of the stall line is bracketed and solved
//!   by the crate's safeguarded Newton iteration (`crate::gas::solve`, Press et al.,
//!   *Numerical Recipes*, 3rd ed., 2007, section 9.4, `rtsafe`; the crossing nearest the
//!   operating speed is taken if there are several), past the grid exactly on the linear
//!   extension.

use super::{
    CompressorMap, CompressorMapCoordinates, CompressorMapPoint, MapError, MapValue, SurgeMargins,
};
use crate::gas::solve::newton_increasing;

impl CompressorMap {
    /// SMN and SMW at the map point (NcMap, RlineMap), on the unscaled map as pyCycle does.
    pub fn surge_margins(&self, speed: f64, rline: f64) -> Result<SurgeMargins, MapError> {
        let (operating, constant_speed) = self.operating_and_constant_speed_margin(speed, rline)?;
        let flow = operating.corrected_flow.value;
        let pressure_ratio = operating.pressure_ratio.value;
        let stall_speed = self.stall_line_speed_for_flow(flow, speed)?;
        let at_flow = self.lookup(stall_speed, self.kind.stall_rline)?;
        Ok(SurgeMargins {
            constant_speed,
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

    /// SMN alone (percent) at the map point (NcMap, RlineMap): two lookups, without the
    /// stall line's crossing of the operating flow that SMW needs.
    pub fn constant_speed_surge_margin(&self, speed: f64, rline: f64) -> Result<f64, MapError> {
        Ok(self.operating_and_constant_speed_margin(speed, rline)?.1)
    }

    /// The map point (NcMap, RlineMap) and its SMN (percent): the ratio of Wc/PR on the
    /// stall line at the same speed to the operating point's.
    fn operating_and_constant_speed_margin(
        &self,
        speed: f64,
        rline: f64,
    ) -> Result<(CompressorMapPoint, f64), MapError> {
        let operating = self.lookup(speed, rline)?;
        let at_speed = self.lookup(speed, self.kind.stall_rline)?;
        let ratio_to_stall = (operating.corrected_flow.value / at_speed.corrected_flow.value)
            / (operating.pressure_ratio.value / at_speed.pressure_ratio.value);
        Ok((operating, (ratio_to_stall - 1.0) * 100.0))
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

    /// The speed at which the stall line passes `flow` in one speed cell whose end values
    /// bracket it: the crate's safeguarded Newton iteration (bisection where a step leaves
    /// the bracket) on the flow residual, oriented to rise across the cell.
    fn solve_stall_flow_in_cell(
        &self,
        flow: f64,
        low: f64,
        high: f64,
        flow_low: f64,
    ) -> Result<f64, MapError> {
        let orientation = if flow_low <= flow { 1.0 } else { -1.0 };
        let mut lookup_error = None;
        let residual = |speed: f64| match self.lookup(speed, self.kind.stall_rline) {
            Ok(point) => {
                let at = point.corrected_flow;
                (orientation * (at.value - flow), orientation * at.d_speed)
            }
            Err(error) => {
                // A zero residual ends the iteration; the error is returned below.
                lookup_error.get_or_insert(error);
                (0.0, 1.0)
            }
        };
        let speed = newton_increasing(
            "stall-line map speed NcMap",
            residual,
            low,
            high,
            0.5 * (low + high),
        );
        if let Some(error) = lookup_error {
            return Err(error);
        }
        speed.map_err(|_| MapError::StallLineNotConverged {
            map: self.core.name.clone(),
            corrected_flow: flow,
        })
    }
}
