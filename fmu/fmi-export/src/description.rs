//! modelDescription.xml (FMI 2.0.4 specification, chapter 2.2 and section 4.3.1), generated
//! with serde and quick-xml from the model's [`ModelInfo`] alone, and the GUID derived from
//! it: the GUID is a hash of the XML written with an empty GUID, so it changes exactly when
//! the interface changes.

use super::logger::Category;
use super::variables::{Causality, Initial, ModelInfo, Scalar, Variability, Variable};
use super::ExportError;
use serde::Serialize;

/// What the export layer writes for the FMU's capability flags. They are honest: the layer
/// implements each `true` and none of the `false`.
pub const CAN_HANDLE_VARIABLE_STEP: bool = true;
pub const CAN_GET_AND_SET_STATE: bool = true;
pub const CAN_SERIALIZE_STATE: bool = true;
pub const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = false;

/// A model's interface with its derived GUID and XML, computed once per model.
#[derive(Debug)]
pub struct ModelDescription {
    pub info: ModelInfo,
    pub guid: String,
    pub xml: String,
}

impl ModelDescription {
    pub fn new(info: ModelInfo) -> Result<Self, ExportError> {
        info.check()?;
        let unsigned = render(&info, "").map_err(ExportError::ModelDescription)?;
        let guid = guid_from(&unsigned);
        let xml = render(&info, &guid).map_err(ExportError::ModelDescription)?;
        Ok(ModelDescription { info, guid, xml })
    }
}

/// A GUID-shaped FNV-1a 128-bit hash (filesystem-safe: libcosim names a folder after it).
fn guid_from(text: &str) -> String {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    let h = text
        .bytes()
        .fold(OFFSET, |h, b| (h ^ u128::from(b)).wrapping_mul(PRIME));
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// xs:double text: `INF` for infinities as the schema wants, shortest round-trip otherwise.
fn xml_double(x: f64) -> String {
    if x == f64::INFINITY {
        "INF".into()
    } else if x == f64::NEG_INFINITY {
        "-INF".into()
    } else {
        format!("{x:?}")
    }
}

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Document<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'a str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@guid")]
    guid: &'a str,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "@version")]
    version: &'a str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'a str,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation<'a>,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions<'a>,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories<'a>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables<'a>,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    // The standard's own spelling.
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_callbacks: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions<'a> {
    #[serde(rename = "Unit")]
    units: Vec<UnitXml<'a>>,
}

#[derive(Serialize)]
struct UnitXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "BaseUnit", skip_serializing_if = "Option::is_none")]
    base: Option<BaseUnit>,
    #[serde(rename = "DisplayUnit")]
    display_units: Vec<DisplayUnitXml<'a>>,
}

#[derive(Serialize, Default)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none")]
    kg: Option<i32>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none")]
    m: Option<i32>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    s: Option<i32>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none")]
    a: Option<i32>,
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none")]
    k: Option<i32>,
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none")]
    mol: Option<i32>,
    #[serde(rename = "@cd", skip_serializing_if = "Option::is_none")]
    cd: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    rad: Option<i32>,
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none")]
    factor: Option<String>,
}

#[derive(Serialize)]
struct DisplayUnitXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@factor")]
    factor: String,
    #[serde(rename = "@offset")]
    offset: String,
}

#[derive(Serialize)]
struct LogCategories<'a> {
    #[serde(rename = "Category")]
    categories: Vec<CategoryXml<'a>>,
}

#[derive(Serialize)]
struct CategoryXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@description")]
    description: &'a str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start: String,
    #[serde(rename = "@stopTime")]
    stop: String,
    #[serde(rename = "@stepSize")]
    step: String,
}

#[derive(Serialize)]
struct ModelVariables<'a> {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable<'a>>,
}

#[derive(Serialize)]
struct ScalarVariable<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "@causality")]
    causality: &'a str,
    #[serde(rename = "@variability")]
    variability: &'a str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'a str>,
    #[serde(rename = "$value")]
    type_element: TypeElement<'a>,
}

#[derive(Serialize)]
enum TypeElement<'a> {
    Real(NumericAttributes<'a>),
    Integer(NumericAttributes<'a>),
    Boolean(StartOnly),
    String(StartOnly),
}

#[derive(Serialize)]
struct NumericAttributes<'a> {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'a str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'a str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct StartOnly {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Unknowns,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies")]
    dependencies: String,
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

fn type_element(v: &Variable) -> TypeElement<'_> {
    let start = v.has_start();
    let numeric = |bound: fn(f64) -> String, start_text: Option<String>| NumericAttributes {
        unit: v.unit,
        display_unit: v.display_unit,
        min: v.min.map(bound),
        max: v.max.map(bound),
        start: start_text,
    };
    // xs:int bounds of Integer variables: the table's limits are whole numbers there.
    let integer = |x: f64| format!("{}", x as i64);
    match &v.start {
        Scalar::Real(x) => TypeElement::Real(numeric(xml_double, start.then(|| xml_double(*x)))),
        Scalar::Integer(x) => TypeElement::Integer(numeric(integer, start.then(|| x.to_string()))),
        Scalar::Boolean(x) => TypeElement::Boolean(StartOnly {
            start: start.then(|| x.to_string()),
        }),
        Scalar::String(x) => TypeElement::String(StartOnly {
            start: start.then(|| x.clone()),
        }),
    }
}

/// Outputs list the inputs they depend on directly, initial unknowns also the parameters
/// (ModelStructure, FMI 2.0 section 2.2.8), as the variable table declares them. An empty
/// list means no dependency at all; the attribute is always written, because an absent one
/// would mean a dependency on every known.
fn model_structure(info: &ModelInfo) -> ModelStructure {
    // ModelStructure indices count from 1 in ModelVariables order, i.e. value reference + 1.
    let join = |list: Vec<u32>| {
        list.iter()
            .map(|vr| (vr + 1).to_string())
            .collect::<Vec<_>>()
            .join(" ")
    };
    let unknowns = |keep: &dyn Fn(&Variable) -> bool,
                    dependencies: &dyn Fn(&Variable) -> Vec<u32>| Unknowns {
        unknowns: info
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| keep(v))
            .map(|(i, v)| Unknown {
                index: i + 1,
                dependencies: join(dependencies(v)),
            })
            .collect(),
    };
    ModelStructure {
        outputs: unknowns(&|v| v.causality == Causality::Output, &|v| {
            info.output_dependencies(v)
        }),
        initial_unknowns: unknowns(
            &|v| {
                (v.causality == Causality::Output && v.initial() == Some(Initial::Calculated))
                    || v.causality == Causality::CalculatedParameter
            },
            &|v| info.initial_dependencies(v),
        ),
    }
}

fn render(info: &ModelInfo, guid: &str) -> Result<String, String> {
    let document = Document {
        fmi_version: "2.0",
        model_name: info.name,
        guid,
        description: info.description,
        version: info.version,
        generation_tool: format!("tbcc FMI export layer {}", env!("CARGO_PKG_VERSION")),
        naming: "structured",
        event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: info.name,
            needs_execution_tool: false,
            variable_step: CAN_HANDLE_VARIABLE_STEP,
            interpolate_inputs: false,
            max_output_derivative_order: 0,
            asynchronous: false,
            once_per_process: false,
            no_memory_callbacks: true,
            get_set_state: CAN_GET_AND_SET_STATE,
            serialize_state: CAN_SERIALIZE_STATE,
            directional_derivative: PROVIDES_DIRECTIONAL_DERIVATIVE,
        },
        unit_definitions: UnitDefinitions {
            units: info
                .units
                .iter()
                .map(|u| {
                    let e = |i: usize| (u.base[i] != 0).then_some(u.base[i]);
                    let base = BaseUnit {
                        kg: e(0),
                        m: e(1),
                        s: e(2),
                        a: e(3),
                        k: e(4),
                        mol: e(5),
                        cd: e(6),
                        rad: e(7),
                        factor: (u.factor != 1.0).then(|| xml_double(u.factor)),
                    };
                    UnitXml {
                        name: u.name,
                        base: u.base.iter().any(|&x| x != 0).then_some(base),
                        display_units: u
                            .display_units
                            .iter()
                            .map(|d| DisplayUnitXml {
                                name: d.name,
                                factor: xml_double(d.factor),
                                offset: xml_double(d.offset),
                            })
                            .collect(),
                    }
                })
                .collect(),
        },
        log_categories: LogCategories {
            categories: Category::ALL
                .iter()
                .map(|c| CategoryXml {
                    name: c.name(),
                    description: c.description(),
                })
                .collect(),
        },
        default_experiment: DefaultExperiment {
            start: xml_double(info.default_experiment.start_time),
            stop: xml_double(info.default_experiment.stop_time),
            step: xml_double(info.default_experiment.step_size),
        },
        model_variables: ModelVariables {
            variables: info
                .variables
                .iter()
                .enumerate()
                .map(|(vr, v)| ScalarVariable {
                    name: v.name,
                    value_reference: vr as u32,
                    description: v.description,
                    causality: causality_name(v.causality),
                    variability: variability_name(v.variability),
                    // Written only where the standard allows the attribute.
                    initial: match v.causality {
                        Causality::Input => None,
                        _ => v.initial().map(initial_name),
                    },
                    type_element: type_element(v),
                })
                .collect(),
        },
        model_structure: model_structure(info),
    };
    let mut body = String::new();
    let mut serializer = quick_xml::se::Serializer::new(&mut body);
    serializer.indent(' ', 2);
    document
        .serialize(serializer)
        .map_err(|e| format!("modelDescription.xml serialization failed: {e}"))?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

#[cfg(test)]
mod tests {
    use super::guid_from;

    #[test]
    fn guid_is_deterministic_and_interface_sensitive() {
        assert_eq!(guid_from("a"), guid_from("a"));
        assert_ne!(guid_from("a"), guid_from("b"));
        let g = guid_from("x");
        assert_eq!(g.len(), 38);
        assert!(g.starts_with('{') && g.ends_with('}'));
    }
}
