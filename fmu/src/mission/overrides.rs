//! Parameter overrides of a mission: `component.variable=value` (for example
//! `TbccEngine.transition.Mach=3.0` or `HypersonicVehicle.guidance.dynamicPressure=30000`), applied to the
//! SSP's parameter values before the run, so that one packed SSP flies any variant of the
//! default mission. The type of each value comes from the component FMU's
//! modelDescription.xml; its range is the FMU's to check (it refuses a value outside
//! `[min, max]` with fmi2Error and a message naming the variable and the range, which the
//! master passes on).

use super::ssd::{SystemStructure, Value};
use std::io::Read;
use std::path::Path;

/// One `component.variable=value` as given on the command line.
#[derive(Clone, Debug, PartialEq)]
pub struct Override {
    pub component: String,
    pub variable: String,
    pub text: String,
}

impl std::str::FromStr for Override {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        let (name, text) = s
            .split_once('=')
            .ok_or_else(|| format!("{s:?} is not component.variable=value"))?;
        let (component, variable) = name
            .split_once('.')
            .filter(|(c, v)| !c.is_empty() && !v.is_empty())
            .ok_or_else(|| format!("{name:?} is not component.variable"))?;
        Ok(Override {
            component: component.into(),
            variable: variable.into(),
            text: text.trim().into(),
        })
    }
}

fn model_description(fmu: &Path) -> Result<fmi_importer::Description, String> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut xml = String::new();
    archive
        .by_name("modelDescription.xml")
        .map_err(|e| format!("{}: modelDescription.xml: {e}", fmu.display()))?
        .read_to_string(&mut xml)
        .map_err(|e| format!("{}: modelDescription.xml: {e}", fmu.display()))?;
    fmi_importer::Description::parse(&xml).map_err(|e| format!("{}: {e}", fmu.display()))
}

/// The value of `o` as the type its variable has.
fn parse_value(o: &Override, type_name: &str) -> Result<Value, String> {
    let bad = |what: &str| format!("{}.{}={}: not {what}", o.component, o.variable, o.text);
    match type_name {
        "Real" => o
            .text
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .map(Value::Real)
            .ok_or_else(|| bad("a finite number (the variable is Real)")),
        "Integer" | "Enumeration" => o
            .text
            .parse()
            .map(Value::Integer)
            .map_err(|_| bad("an integer (the variable is Integer)")),
        "Boolean" => match o.text.as_str() {
            "true" | "1" => Ok(Value::Boolean(true)),
            "false" | "0" => Ok(Value::Boolean(false)),
            _ => Err(bad("true or false (the variable is Boolean)")),
        },
        other => Err(format!(
            "{}.{}: variables of type {other} cannot be set by the mission master",
            o.component, o.variable
        )),
    }
}

/// `system` with the overrides applied to its components' parameter values (replacing a
/// value the SSP gives, or adding one); the FMUs are those the SSP names under `ssp_dir`.
/// Only parameters and inputs can be set; an unknown component or variable is an error
/// naming it and what there is.
pub fn apply(
    system: &mut SystemStructure,
    ssp_dir: &Path,
    overrides: &[Override],
) -> Result<(), String> {
    for o in overrides {
        let names: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
        let names = names.join(", ");
        let component = system
            .components
            .iter_mut()
            .find(|c| c.name == o.component)
            .ok_or_else(|| {
                format!(
                    "{}.{}: no component {} in the system (components: {names})",
                    o.component, o.variable, o.component
                )
            })?;
        let description = model_description(&ssp_dir.join(&component.source))?;
        let variable = description.variable(&o.variable).map_err(|_| {
            format!(
                "{}.{}: {} has no variable {}",
                o.component, o.variable, description.model_name, o.variable
            )
        })?;
        if !matches!(variable.causality.as_str(), "parameter" | "input") {
            return Err(format!(
                "{}.{}: an {} cannot be set (only parameters and inputs)",
                o.component, o.variable, variable.causality
            ));
        }
        let value = parse_value(o, &variable.type_name)?;
        match component
            .parameters
            .iter_mut()
            .find(|(name, _)| *name == o.variable)
        {
            Some(slot) => slot.1 = value,
            None => component.parameters.push((o.variable.clone(), value)),
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_component_variable_value() {
        let o: Override = "TbccEngine.transition.Mach=3.0".parse().unwrap();
        assert_eq!(o.component, "TbccEngine");
        assert_eq!(o.variable, "transition.Mach");
        assert_eq!(o.text, "3.0");
        for bad in [
            "TbccEngine.transition.Mach",
            "transitionMach=3",
            ".x=1",
            "engine.=1",
        ] {
            assert!(bad.parse::<Override>().is_err(), "{bad}");
        }
    }

    #[test]
    fn values_follow_the_variable_type() {
        let o = |text: &str| Override {
            component: "TbccEngine".into(),
            variable: "engine.count".into(),
            text: text.into(),
        };
        assert_eq!(parse_value(&o("2"), "Integer"), Ok(Value::Integer(2)));
        assert!(parse_value(&o("2.5"), "Integer")
            .unwrap_err()
            .contains("TbccEngine.engine.count=2.5"));
        assert_eq!(parse_value(&o("2.5"), "Real"), Ok(Value::Real(2.5)));
        assert!(parse_value(&o("nan"), "Real").is_err());
        assert!(parse_value(&o("inf"), "Real").is_err());
        assert_eq!(parse_value(&o("true"), "Boolean"), Ok(Value::Boolean(true)));
        assert!(parse_value(&o("x"), "String").is_err());
    }
}
