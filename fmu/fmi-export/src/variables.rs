//! The variable table: the one place where a model declares each variable's name, value
//! reference, causality, variability, unit, start value, range and description.
//!
//! The FMI layer (argument checks, start values, state rules), the modelDescription.xml
//! generator and the generated documentation all read this table; nothing is written twice.
//! Value references are the positions in the table (declared with [`crate::variable_table!`]),
//! so they are dense, unique and stable as long as the table's order is kept.

use crate::ExportError;
use serde::{Deserialize, Serialize};

/// FMI 2.0 causality (specification section 2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VariableType {
    Real,
    Integer,
    Boolean,
    String,
}

/// One value of any FMI base type; the value store holds one per variable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Scalar {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Scalar {
    pub fn variable_type(&self) -> VariableType {
        match self {
            Scalar::Real(_) => VariableType::Real,
            Scalar::Integer(_) => VariableType::Integer,
            Scalar::Boolean(_) => VariableType::Boolean,
            Scalar::String(_) => VariableType::String,
        }
    }
}

/// How far beyond a bound, relative to the range's width, a Real value still counts as the
/// bound (see [`Variable::clamp_round_off`]).
pub const ROUND_OFF: f64 = 1e-6;

/// Which knowns an output or calculated parameter depends on (FMI 2.0 section 2.2.8,
/// ModelStructure): what an importer reads to find algebraic loops between FMUs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Dependencies {
    /// Every input and, at initialization, every parameter: the safe default.
    All,
    /// The listed inputs and, at initialization, every parameter (for values that follow from
    /// the model's states and parameters, where listing parameters one by one gains nothing).
    Inputs(Vec<u32>),
    /// Exactly the listed inputs and parameters, by value reference.
    Only(Vec<u32>),
}

/// One row of the variable table. Built with the constructors and builder methods below,
/// e.g. `Variable::real("flight.Mach", "Flight Mach number").input(0.3).range(0.0, 5.0)`.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    /// Start value; its variant fixes the variable's type. For calculated variables it is only
    /// the value the store holds before the first evaluation and is not written to the XML.
    pub start: Scalar,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Unit name; it must be declared in the model's unit list.
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    /// Dependencies of an output or calculated parameter; unused for other causalities.
    pub dependencies: Dependencies,
}

impl Variable {
    fn new(name: &'static str, description: &'static str, start: Scalar) -> Self {
        let variability = match start {
            Scalar::Real(_) => Variability::Continuous,
            _ => Variability::Discrete,
        };
        Variable {
            name,
            description,
            causality: Causality::Local,
            variability,
            start,
            min: None,
            max: None,
            unit: None,
            display_unit: None,
            dependencies: Dependencies::All,
        }
    }

    pub fn real(name: &'static str, description: &'static str) -> Self {
        Self::new(name, description, Scalar::Real(0.0))
    }
    pub fn integer(name: &'static str, description: &'static str) -> Self {
        Self::new(name, description, Scalar::Integer(0))
    }
    pub fn boolean(name: &'static str, description: &'static str) -> Self {
        Self::new(name, description, Scalar::Boolean(false))
    }
    pub fn string(name: &'static str, description: &'static str) -> Self {
        Self::new(name, description, Scalar::String(String::new()))
    }

    fn with_start(mut self, start: Scalar) -> Self {
        assert_eq!(
            start.variable_type(),
            self.start.variable_type(),
            "start value of {} has the wrong type",
            self.name
        );
        self.start = start;
        self
    }

    /// An input with the given start value (continuous for Real, discrete otherwise).
    pub fn input(mut self, start: impl Into<Scalar>) -> Self {
        self.causality = Causality::Input;
        self.with_start(start.into())
    }

    /// A calculated output.
    pub fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self
    }

    /// A fixed parameter (settable before initialization only).
    pub fn parameter(mut self, start: impl Into<Scalar>) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self.with_start(start.into())
    }

    /// A tunable parameter (settable also between communication steps).
    pub fn tunable_parameter(mut self, start: impl Into<Scalar>) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Tunable;
        self.with_start(start.into())
    }

    /// A parameter the model computes during initialization.
    pub fn calculated_parameter(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self
    }

    pub fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    pub fn display_unit(mut self, display_unit: &'static str) -> Self {
        self.display_unit = Some(display_unit);
        self
    }

    /// Depends directly on exactly these inputs and parameters (none when empty).
    pub fn depends_on<V: VariableId>(mut self, knowns: impl IntoIterator<Item = V>) -> Self {
        self.dependencies = Dependencies::Only(references(knowns));
        self
    }

    /// Depends directly on these inputs only (none when empty), and at initialization also on
    /// the parameters.
    pub fn depends_on_inputs<V: VariableId>(mut self, inputs: impl IntoIterator<Item = V>) -> Self {
        self.dependencies = Dependencies::Inputs(references(inputs));
        self
    }

    pub fn variable_type(&self) -> VariableType {
        self.start.variable_type()
    }

    /// The `initial` attribute the FMI 2.0 rules give this causality and variability.
    pub fn initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Input => None,
            Causality::Parameter => Some(Initial::Exact),
            Causality::CalculatedParameter | Causality::Output => Some(Initial::Calculated),
            Causality::Local if self.variability == Variability::Constant => Some(Initial::Exact),
            Causality::Local => Some(Initial::Calculated),
        }
    }

    /// Whether the XML carries a start value (inputs, parameters, constants).
    pub fn has_start(&self) -> bool {
        !matches!(self.initial(), Some(Initial::Calculated))
    }

    /// Whether a number is finite and inside [min, max].
    pub fn accepts(&self, x: f64) -> bool {
        x.is_finite() && self.min.is_none_or(|m| x >= m) && self.max.is_none_or(|m| x <= m)
    }

    /// For a Real value outside [min, max] by no more than round-off (a loop solver's
    /// perturbation, a single-precision master): the nearest bound. Round-off is
    /// [`ROUND_OFF`] of the range's width, or of the bound's magnitude (at least 1) when the
    /// range is open on one side. None for every other value, NaN and infinities included.
    pub fn clamp_round_off(&self, x: f64) -> Option<f64> {
        if self.variable_type() != VariableType::Real || !x.is_finite() {
            return None;
        }
        let slack = ROUND_OFF
            * match (self.min, self.max) {
                (Some(lo), Some(hi)) => hi - lo,
                (Some(bound), None) | (None, Some(bound)) => bound.abs().max(1.0),
                (None, None) => return None,
            };
        match (self.min, self.max) {
            (Some(lo), _) if x < lo && x >= lo - slack => Some(lo),
            (_, Some(hi)) if x > hi && x <= hi + slack => Some(hi),
            _ => None,
        }
    }

    fn numeric_start(&self) -> Option<f64> {
        match self.start {
            Scalar::Real(x) => Some(x),
            Scalar::Integer(x) => Some(f64::from(x)),
            _ => None,
        }
    }

    /// The valid range as text, for error messages.
    pub fn range_text(&self) -> String {
        let bound = |b: Option<f64>, inf: &str| b.map_or(inf.to_string(), number_text);
        format!("[{}, {}]", bound(self.min, "-inf"), bound(self.max, "+inf"))
    }
}

fn sorted(references: impl Iterator<Item = u32>) -> Vec<u32> {
    let mut list: Vec<u32> = references.collect();
    list.sort_unstable();
    list.dedup();
    list
}

fn references<V: VariableId>(ids: impl IntoIterator<Item = V>) -> Vec<u32> {
    ids.into_iter().map(VariableId::value_reference).collect()
}

impl From<f64> for Scalar {
    fn from(v: f64) -> Self {
        Scalar::Real(v)
    }
}
impl From<i32> for Scalar {
    fn from(v: i32) -> Self {
        Scalar::Integer(v)
    }
}
impl From<bool> for Scalar {
    fn from(v: bool) -> Self {
        Scalar::Boolean(v)
    }
}
impl From<&str> for Scalar {
    fn from(v: &str) -> Self {
        Scalar::String(v.to_string())
    }
}

/// A number as a message shows it: plain where that is short, in exponent form otherwise
/// (so that 1e300 does not print as 301 digits).
pub fn number_text(x: f64) -> String {
    if x.is_finite() && x != 0.0 && !(1e-4..1e7).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A typed handle to a row of a model's variable table (the enum made by
/// [`crate::variable_table!`]); its value reference is its position in the table.
pub trait VariableId: Copy {
    fn value_reference(self) -> u32;
}

/// Declares a model's variables once: an enum whose variants are the model's handles to
/// them, with value references equal to their positions, and `definitions()` giving the
/// table rows in the same order.
#[macro_export]
macro_rules! variable_table {
    ($(#[$meta:meta])* $vis:vis enum $name:ident { $($(#[$vmeta:meta])* $variant:ident => $definition:expr),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        #[repr(u32)]
        $vis enum $name { $($(#[$vmeta])* $variant),+ }

        impl $crate::VariableId for $name {
            fn value_reference(self) -> u32 {
                self as u32
            }
        }

        impl $name {
            /// The rows of the variable table, in value-reference order.
            pub fn definitions() -> Vec<$crate::Variable> {
                vec![$($definition),+]
            }
        }
    };
}

/// A unit of the model: its SI base-unit exponents and the display units it offers.
#[derive(Clone, Debug)]
pub struct Unit {
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad in that order.
    pub base: [i32; 8],
    /// value_in_SI_base_units = factor * value_in_unit (1 for coherent SI units).
    pub factor: f64,
    pub display_units: Vec<DisplayUnit>,
}

/// value_in_display_unit = factor * value_in_unit + offset (FMI 2.0 section 2.2.2).
#[derive(Clone, Debug)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

impl Unit {
    pub fn new(name: &'static str, base: [i32; 8]) -> Self {
        Unit {
            name,
            base,
            factor: 1.0,
            display_units: Vec::new(),
        }
    }

    /// A unit that is not coherent SI: `factor` converts it to SI base units.
    pub fn scaled(mut self, factor: f64) -> Self {
        self.factor = factor;
        self
    }

    pub fn display(mut self, name: &'static str, factor: f64, offset: f64) -> Self {
        self.display_units.push(DisplayUnit {
            name,
            factor,
            offset,
        });
        self
    }
}

/// The default experiment written to the XML and run by the packaging tool.
#[derive(Clone, Copy, Debug)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// Everything the export layer needs to know about a model besides its behaviour.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    /// Model name and modelIdentifier (the binaries are `binaries/linux64/<name>.so` and
    /// `binaries/win64/<name>.dll`).
    pub name: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub variables: Vec<Variable>,
    pub units: Vec<Unit>,
    pub default_experiment: DefaultExperiment,
}

impl ModelInfo {
    pub fn variable(&self, value_reference: u32) -> Option<&Variable> {
        self.variables.get(value_reference as usize)
    }

    pub fn find(&self, name: &str) -> Option<(u32, &Variable)> {
        self.variables
            .iter()
            .enumerate()
            .find(|(_, v)| v.name == name)
            .map(|(i, v)| (i as u32, v))
    }

    /// Checks the table's internal consistency: unique names, declared units, start values
    /// inside their ranges, ranges only on numeric variables. The export layer refuses to
    /// instantiate a model whose table fails this, and a test runs it for every model.
    pub fn check(&self) -> Result<(), ExportError> {
        self.first_inconsistency()
            .map_err(ExportError::VariableTable)
    }

    fn first_inconsistency(&self) -> Result<(), String> {
        for (i, v) in self.variables.iter().enumerate() {
            if self.variables[..i].iter().any(|w| w.name == v.name) {
                return Err(format!("variable name {} is not unique", v.name));
            }
            if let Some(unit) = v.unit {
                let Some(u) = self.units.iter().find(|u| u.name == unit) else {
                    return Err(format!("unit {unit} of {} is not declared", v.name));
                };
                if let Some(d) = v.display_unit {
                    if !u.display_units.iter().any(|x| x.name == d) {
                        return Err(format!("display unit {d} of {} is not declared", v.name));
                    }
                }
            } else if v.display_unit.is_some() {
                return Err(format!("{} has a display unit but no unit", v.name));
            }
            if let (Some(lo), Some(hi)) = (v.min, v.max) {
                if lo > hi {
                    return Err(format!("{} has min {lo} > max {hi}", v.name));
                }
            }
            match v.numeric_start() {
                Some(x) if v.has_start() && !v.accepts(x) => {
                    return Err(format!(
                        "start {x} of {} is outside {}",
                        v.name,
                        v.range_text()
                    ));
                }
                None if v.min.is_some() || v.max.is_some() => {
                    return Err(format!("{} is not numeric and cannot have a range", v.name));
                }
                _ => {}
            }
            if v.variable_type() != VariableType::Real && v.variability == Variability::Continuous {
                return Err(format!("{} is not Real and cannot be continuous", v.name));
            }
            self.check_dependencies(v)?;
        }
        Ok(())
    }

    fn check_dependencies(&self, v: &Variable) -> Result<(), String> {
        let (listed, inputs_only) = match &v.dependencies {
            Dependencies::All => return Ok(()),
            Dependencies::Inputs(list) => (list, true),
            Dependencies::Only(list) => (list, false),
        };
        if !matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        ) {
            return Err(format!(
                "{} declares dependencies but is not an output or calculated parameter",
                v.name
            ));
        }
        for &vr in listed {
            let known = self.variable(vr).filter(|k| {
                k.causality == Causality::Input
                    || (!inputs_only && k.initial() == Some(Initial::Exact))
            });
            if known.is_none() {
                return Err(format!(
                    "{} depends on value reference {vr}, which is not an input{}",
                    v.name,
                    if inputs_only { "" } else { " or parameter" }
                ));
            }
        }
        Ok(())
    }

    /// The value references of the knowns that satisfy `keep`.
    fn knowns(&self, keep: impl Fn(&Variable) -> bool) -> Vec<u32> {
        (0..self.variables.len() as u32)
            .filter(|&vr| keep(&self.variables[vr as usize]))
            .collect()
    }

    /// The inputs an output depends on directly between communication points.
    pub fn output_dependencies(&self, v: &Variable) -> Vec<u32> {
        let is_input = |vr: &u32| self.variables[*vr as usize].causality == Causality::Input;
        match &v.dependencies {
            Dependencies::All => self.knowns(|k| k.causality == Causality::Input),
            Dependencies::Inputs(list) | Dependencies::Only(list) => {
                sorted(list.iter().copied().filter(is_input))
            }
        }
    }

    /// The inputs and parameters an initial unknown depends on at initialization.
    pub fn initial_dependencies(&self, v: &Variable) -> Vec<u32> {
        let parameter =
            |k: &Variable| k.causality != Causality::Input && k.initial() == Some(Initial::Exact);
        match &v.dependencies {
            Dependencies::All => self.knowns(|k| k.causality == Causality::Input || parameter(k)),
            Dependencies::Inputs(list) => {
                sorted(list.iter().copied().chain(self.knowns(parameter)))
            }
            Dependencies::Only(list) => sorted(list.iter().copied()),
        }
    }
}

/// The value store: one [`Scalar`] per variable, indexed by value reference. The model reads
/// its inputs and parameters from it and writes its outputs to it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Values {
    scalars: Vec<Scalar>,
}

impl Values {
    /// The start values of a table.
    pub fn start(variables: &[Variable]) -> Self {
        Values {
            scalars: variables.iter().map(|v| v.start.clone()).collect(),
        }
    }

    pub fn len(&self) -> usize {
        self.scalars.len()
    }

    pub fn is_empty(&self) -> bool {
        self.scalars.is_empty()
    }

    pub fn scalar(&self, value_reference: u32) -> Option<&Scalar> {
        self.scalars.get(value_reference as usize)
    }

    pub(crate) fn scalar_mut(&mut self, value_reference: u32) -> Option<&mut Scalar> {
        self.scalars.get_mut(value_reference as usize)
    }

    /// The value of a Real variable. A wrong handle is a programming error of the model, and
    /// the export layer turns the panic into fmi2Error.
    pub fn real(&self, id: impl VariableId) -> f64 {
        match self.scalars[id.value_reference() as usize] {
            Scalar::Real(x) => x,
            ref other => panic!(
                "variable {} is {:?}, not Real",
                id.value_reference(),
                other.variable_type()
            ),
        }
    }

    pub fn integer(&self, id: impl VariableId) -> i32 {
        match self.scalars[id.value_reference() as usize] {
            Scalar::Integer(x) => x,
            ref other => panic!(
                "variable {} is {:?}, not Integer",
                id.value_reference(),
                other.variable_type()
            ),
        }
    }

    pub fn boolean(&self, id: impl VariableId) -> bool {
        match self.scalars[id.value_reference() as usize] {
            Scalar::Boolean(x) => x,
            ref other => panic!(
                "variable {} is {:?}, not Boolean",
                id.value_reference(),
                other.variable_type()
            ),
        }
    }

    pub fn string(&self, id: impl VariableId) -> &str {
        match &self.scalars[id.value_reference() as usize] {
            Scalar::String(x) => x,
            other => panic!(
                "variable {} is {:?}, not String",
                id.value_reference(),
                other.variable_type()
            ),
        }
    }

    fn set(&mut self, id: impl VariableId, value: Scalar) {
        let slot = &mut self.scalars[id.value_reference() as usize];
        assert_eq!(
            slot.variable_type(),
            value.variable_type(),
            "variable {} set with the wrong type",
            id.value_reference()
        );
        *slot = value;
    }

    pub fn set_real(&mut self, id: impl VariableId, value: f64) {
        self.set(id, Scalar::Real(value));
    }

    pub fn set_integer(&mut self, id: impl VariableId, value: i32) {
        self.set(id, Scalar::Integer(value));
    }

    pub fn set_boolean(&mut self, id: impl VariableId, value: bool) {
        self.set(id, Scalar::Boolean(value));
    }

    pub fn set_string(&mut self, id: impl VariableId, value: &str) {
        self.set(id, Scalar::String(value.to_string()));
    }
}
