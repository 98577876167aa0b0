//! The HypersonicVehicle FMU binary: the FMI 2.0 co-simulation entry points for
//! [`hypersonic_vehicle_model::HypersonicVehicle`], emitted by the generic export layer. A
//! crate of its own so that the packager and the tests can link the model without these
//! exported symbols.

use hypersonic_vehicle_model::HypersonicVehicle;

fmi_export::export_fmu!(HypersonicVehicle);
