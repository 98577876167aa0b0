//! Shaft power balance with mechanical efficiency and power offtake.
//!
//! Steady spool (Walsh & Fletcher, *Gas Turbine Performance*, 2nd ed., 2004, ch. 7,
//! off-design matching; pyCycle `Shaft` with `fracLoss` and `HPX`):
//!
//! ```text
//! P_net = eta_m sum P_turbine - sum P_compressor - HPX
//! ```
//!
//! Off-design, the cycle drives the normalised residual `P_net / (eta_m sum P_turbine)`
//! to zero through the spool speed; at design, [`Shaft::required_turbine_power`] gives
//! the turbine power that balances the spool. Torque `Q = P / omega`.

use crate::error::RangeError;
use crate::gas::{GasError, GasResult};

/// A spool: mechanical efficiency and customer power offtake.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shaft {
    mechanical_efficiency: f64,
    power_offtake: f64,
}

/// Power balance of a spool at one operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShaftBalance {
    /// Net power left to accelerate the spool, W.
    pub net_power: f64,
    /// Net power over the turbine power delivered to the shaft (0 when balanced).
    pub residual: f64,
}

impl Shaft {
    /// Shaft with mechanical efficiency eta_m in (0, 1] and power offtake HPX (W, >= 0).
    pub fn new(mechanical_efficiency: f64, power_offtake: f64) -> GasResult<Shaft> {
        RangeError::check(
            "shaft mechanical efficiency",
            mechanical_efficiency,
            f64::MIN_POSITIVE,
            1.0,
        )?;
        RangeError::check_non_negative("shaft power offtake HPX, W", power_offtake)?;
        Ok(Shaft {
            mechanical_efficiency,
            power_offtake,
        })
    }

    /// Power offtake HPX, W.
    pub fn power_offtake(&self) -> f64 {
        self.power_offtake
    }

    /// Balance of the spool with the turbines' produced and the compressors' absorbed
    /// powers (W, positive). An error if no turbine power reaches the shaft.
    pub fn balance(
        &self,
        turbine_powers: &[f64],
        compressor_powers: &[f64],
    ) -> GasResult<ShaftBalance> {
        let delivered = self.mechanical_efficiency * turbine_powers.iter().sum::<f64>();
        if !(delivered > 0.0 && delivered.is_finite()) {
            return Err(GasError::OutOfRange(RangeError {
                quantity: "turbine power delivered to the shaft, W",
                value: delivered,
                min: f64::MIN_POSITIVE,
                max: f64::MAX,
            }));
        }
        let net_power = delivered - compressor_powers.iter().sum::<f64>() - self.power_offtake;
        Ok(ShaftBalance {
            net_power,
            residual: net_power / delivered,
        })
    }

    /// Design: the turbine power that balances the compressors' absorbed powers and the
    /// offtake, W.
    pub fn required_turbine_power(&self, compressor_powers: &[f64]) -> f64 {
        (compressor_powers.iter().sum::<f64>() + self.power_offtake) / self.mechanical_efficiency
    }
}

/// Torque of `power` (W) at `speed` (rad/s, > 0), N m.
pub fn torque(power: f64, speed: f64) -> GasResult<f64> {
    RangeError::check("shaft speed, rad/s", speed, f64::MIN_POSITIVE, f64::MAX)?;
    Ok(power / speed)
}
