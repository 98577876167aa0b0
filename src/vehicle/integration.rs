//! The classical fourth-order Runge-Kutta method (Kutta 1901; e.g. E. Hairer, S. P. Nørsett,
//! G. Wanner, *Solving Ordinary Differential Equations I*, Springer, 1993, table 1.2 of
//! section II.1) for the vehicle's states, with the right-hand side allowed to fail.

use super::motion::FlightState;

/// One step of `dt` from `state` with the time derivatives `rates`.
pub fn rk4<E>(
    state: FlightState,
    dt: f64,
    rates: impl Fn(FlightState) -> Result<FlightState, E>,
) -> Result<FlightState, E> {
    let k1 = rates(state)?;
    let k2 = rates(state.plus(&[(0.5 * dt, k1)]))?;
    let k3 = rates(state.plus(&[(0.5 * dt, k2)]))?;
    let k4 = rates(state.plus(&[(dt, k3)]))?;
    Ok(state.plus(&[
        (dt / 6.0, k1),
        (dt / 3.0, k2),
        (dt / 3.0, k3),
        (dt / 6.0, k4),
    ]))
}
