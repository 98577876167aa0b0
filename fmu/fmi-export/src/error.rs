//! The typed failures of the export layer's API. Each carries the message an importer or a
//! model author reads; the kind says which part of the layer refused.

/// What the export layer refuses, by kind.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ExportError {
    /// The model's variable table is inconsistent ([`crate::ModelInfo::check`]).
    #[error("{0}")]
    VariableTable(String),
    /// modelDescription.xml could not be written.
    #[error("{0}")]
    ModelDescription(String),
    /// fmuResourceLocation names no local folder ([`crate::uri::file_uri_to_path`]).
    #[error("{0}")]
    ResourceLocation(String),
    /// Bytes that are not an FMU state of this model, or a state that cannot be encoded.
    #[error("{0}")]
    FmuState(String),
    /// The model refused to be instantiated.
    #[error("{0}")]
    Instantiation(String),
}
