//! What the integration tests share, one module per concern (each test binary uses its own
//! part): the packed TbccEngine FMU loaded as an importer loads it (here), the fixed climb
//! ([`climb`]), the converted pyCycle maps ([`maps`]), the ramjet tests' combustor
//! ([`ramjet`]) and the pyCycle reference turbofan ([`turbofan`]).

#![allow(dead_code)] // each test binary uses its own part of this module

pub mod climb;
pub mod maps;
pub mod ramjet;
pub mod turbofan;

/// One TbccEngine FMU loaded for the whole test binary.
pub fn engine() -> &'static fmi_importer::Fmu {
    fmi_importer::packed::shared("TbccEngine")
}
