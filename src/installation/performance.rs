//! Installed performance of the TBCC (Wang et al., Journal of Propulsion Technology
//! 32(3), 2011, eqs. 3-4):
//!
//! ```text
//! F_N,ins = F_N - D,   D = D_spill + D_bleed + D_bypass + D_base          (eq. 3)
//! SFC_ins = 3600 W_f / F_N,ins     kg/(N h), W_f in kg/s                  (eq. 4)
//! I_sp,ins = F_N,ins / (W_f g0)    s, g0 = 9.80665 m/s^2
//! ```
//!
//! Guards: the fuel consumption and the specific impulse are defined only for a
//! positive installed thrust (`None` otherwise, with `installed_thrust_positive` false);
//! the specific impulse also needs fuel (`None` without it, when `SFC_ins = 0`); a
//! quotient that would overflow is `None` too.

use super::InstallationError;
use crate::error::RangeError;
use crate::ramjet::STANDARD_GRAVITY;

/// Seconds per hour, for SFC in kg/(N h).
const SECONDS_PER_HOUR: f64 = 3600.0;

/// The installation drags, N.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InstallationDrags {
    /// Inlet spillage drag.
    pub spillage: f64,
    /// Boundary-layer bleed drag.
    pub bleed: f64,
    /// Bypass-door drag.
    pub bypass: f64,
    /// Nozzle base drag.
    pub base: f64,
}

impl InstallationDrags {
    /// Sum of the four drags, N.
    pub fn total(&self) -> f64 {
        self.spillage + self.bleed + self.bypass + self.base
    }
}

/// Installed thrust and fuel figures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InstalledPerformance {
    /// Net (uninstalled) thrust F_N, N.
    pub net_thrust: f64,
    /// The installation drags.
    pub drags: InstallationDrags,
    /// Total installation drag D, N.
    pub total_drag: f64,
    /// Installed thrust F_N,ins, N (may be negative).
    pub installed_thrust: f64,
    /// Whether the installed thrust is positive.
    pub installed_thrust_positive: bool,
    /// Fuel flow, kg/s.
    pub fuel_flow: f64,
    /// Installed SFC, kg/(N h); None unless the installed thrust is positive.
    pub installed_sfc: Option<f64>,
    /// Installed specific impulse, s; None unless thrust is positive and fuel flows.
    pub installed_specific_impulse: Option<f64>,
}

/// Installed figures of net thrust `net_thrust` (N) with `drags` at fuel flow
/// `fuel_flow` (kg/s).
pub fn installed_performance(
    net_thrust: f64,
    drags: InstallationDrags,
    fuel_flow: f64,
) -> Result<InstalledPerformance, InstallationError> {
    const LIMIT: f64 = 1e9;
    RangeError::check("net thrust, N", net_thrust, -LIMIT, LIMIT)?;
    for (quantity, drag) in [
        ("spillage drag, N", drags.spillage),
        ("bleed drag, N", drags.bleed),
        ("bypass drag, N", drags.bypass),
        ("base drag, N", drags.base),
    ] {
        RangeError::check(quantity, drag, -LIMIT, LIMIT)?;
    }
    RangeError::check("fuel flow, kg/s", fuel_flow, 0.0, 1e5)?;
    let total_drag = drags.total();
    let installed_thrust = net_thrust - total_drag;
    let positive = installed_thrust > 0.0;
    Ok(InstalledPerformance {
        net_thrust,
        drags,
        total_drag,
        installed_thrust,
        installed_thrust_positive: positive,
        fuel_flow,
        installed_sfc: positive
            .then(|| SECONDS_PER_HOUR * fuel_flow / installed_thrust)
            .filter(|sfc| sfc.is_finite()),
        installed_specific_impulse: (positive && fuel_flow > 0.0)
            .then(|| installed_thrust / (fuel_flow * STANDARD_GRAVITY))
            .filter(|isp| isp.is_finite()),
    })
}
