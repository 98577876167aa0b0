//! The TbccEngine FMU binary: the FMI 2.0 co-simulation entry points for
//! [`tbcc_engine_model::TbccEngine`], emitted by the generic export layer. A crate of its own
//! so that the packager and the tests can link the model without these exported symbols.

use tbcc_engine_model::TbccEngine;

fmi_export::export_fmu!(TbccEngine);
