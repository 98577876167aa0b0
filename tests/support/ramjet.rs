//! The ramjet combustor of the ramjet tests: sized behind the default inlet at the
//! mode-transition Mach number of Wang et al. 2011 (2.5, at 20 km), where the corrected flow
//! is largest, running critical, for an entry Mach number of 0.15 after a 2 % total-pressure
//! loss in the diffuser.

use tbcc::flight::FlightState;
use tbcc::inlet::{EngineDemand, Inlet};

/// Combustor entry area, m^2, behind `inlet`.
pub fn combustor_area(inlet: &Inlet) -> f64 {
    let transition = FlightState::new(2.5, 20_000.0, 0.0).unwrap();
    let sizing = inlet.solve(&transition, EngineDemand::Critical).unwrap();
    sizing
        .engine_face
        .with_total_pressure(0.98 * sizing.engine_face.total_pressure())
        .unwrap()
        .static_from_mach(0.15)
        .unwrap()
        .flow_area(sizing.engine_flow)
        .unwrap()
}
