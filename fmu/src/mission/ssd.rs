//! The part of an SSP 1.0 SystemStructure.ssd that a fixed-step master needs: the components
//! and their FMU sources, the parameter values bound to them (inline ssv:ParameterSet, the
//! first binding of each component, as libcosim applies it), the connections, and the default
//! experiment with the step size of the OSP fixed-step annotation.

use quick_xml::events::{BytesStart, Event};

/// A value of an ssv:Parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    pub name: String,
    /// The FMU, relative to the .ssd file.
    pub source: String,
    pub parameters: Vec<(String, Value)>,
}

/// One connection from an output (`from`) to an input (`to`), as (component, variable).
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub from: (String, String),
    pub to: (String, String),
}

#[derive(Clone, Debug, PartialEq)]
pub struct SystemStructure {
    pub name: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub start_time: f64,
    pub stop_time: f64,
    /// Communication step [s].
    pub step_size: f64,
}

fn attribute(e: &BytesStart, key: &str) -> Result<Option<String>, String> {
    for a in e.attributes() {
        let a = a.map_err(|err| format!("SystemStructure.ssd: {err}"))?;
        if a.key.as_ref() == key.as_bytes() {
            let value = a
                .unescape_value()
                .map_err(|err| format!("SystemStructure.ssd: {err}"))?;
            return Ok(Some(value.into_owned()));
        }
    }
    Ok(None)
}

fn required(e: &BytesStart, key: &str) -> Result<String, String> {
    attribute(e, key)?.ok_or_else(|| {
        format!(
            "SystemStructure.ssd: <{}> without {key}",
            String::from_utf8_lossy(e.name().as_ref())
        )
    })
}

fn number<T: std::str::FromStr>(e: &BytesStart, key: &str) -> Result<T, String> {
    let text = required(e, key)?;
    text.parse()
        .map_err(|_| format!("SystemStructure.ssd: {key}=\"{text}\" is not a number"))
}

impl SystemStructure {
    pub fn parse(xml: &str) -> Result<Self, String> {
        let mut reader = quick_xml::Reader::from_str(xml);
        let mut system = SystemStructure {
            name: String::new(),
            components: Vec::new(),
            connections: Vec::new(),
            start_time: 0.0,
            stop_time: f64::NAN,
            step_size: f64::NAN,
        };
        let mut component: Option<Component> = None;
        let mut parameter: Option<String> = None;
        // Only the first parameter binding of a component is applied.
        let mut bindings_seen = 0;
        loop {
            let event = reader
                .read_event()
                .map_err(|e| format!("SystemStructure.ssd: {e}"))?;
            let (e, empty) = match event {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(e) => {
                    match e.local_name().as_ref() {
                        b"Component" => system.components.extend(component.take()),
                        b"Parameter" => parameter = None,
                        _ => {}
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            match e.local_name().as_ref() {
                b"SystemStructureDescription" => system.name = required(&e, "name")?,
                b"Component" => {
                    let c = Component {
                        name: required(&e, "name")?,
                        source: required(&e, "source")?,
                        parameters: Vec::new(),
                    };
                    bindings_seen = 0;
                    if empty {
                        system.components.push(c);
                    } else {
                        component = Some(c);
                    }
                }
                b"ParameterBinding" => {
                    bindings_seen += 1;
                    if attribute(&e, "source")?.is_some() {
                        return Err("SystemStructure.ssd: parameter bindings from .ssv files \
                                    are not supported; give the values inline"
                            .into());
                    }
                }
                b"Parameter" if !empty => parameter = Some(required(&e, "name")?),
                kind @ (b"Real" | b"Integer" | b"Boolean") if parameter.is_some() => {
                    let value = match kind {
                        b"Real" => Value::Real(number(&e, "value")?),
                        b"Integer" => Value::Integer(number(&e, "value")?),
                        _ => Value::Boolean(required(&e, "value")? == "true"),
                    };
                    if let (Some(c), Some(name)) = (component.as_mut(), parameter.as_ref()) {
                        if bindings_seen == 1 {
                            c.parameters.push((name.clone(), value));
                        }
                    }
                }
                b"Connection" => system.connections.push(Connection {
                    from: (
                        required(&e, "startElement")?,
                        required(&e, "startConnector")?,
                    ),
                    to: (required(&e, "endElement")?, required(&e, "endConnector")?),
                }),
                b"DefaultExperiment" => {
                    if attribute(&e, "startTime")?.is_some() {
                        system.start_time = number(&e, "startTime")?;
                    }
                    system.stop_time = number(&e, "stopTime")?;
                }
                b"FixedStepAlgorithm" => system.step_size = number(&e, "baseStepSize")?,
                _ => {}
            }
        }
        if system.stop_time.is_nan() || system.stop_time <= system.start_time {
            return Err(
                "SystemStructure.ssd: the DefaultExperiment needs a stopTime after \
                        its startTime"
                    .into(),
            );
        }
        if system.step_size.is_nan() || system.step_size <= 0.0 {
            return Err(
                "SystemStructure.ssd: no osp:FixedStepAlgorithm baseStepSize (the \
                        communication step)"
                    .into(),
            );
        }
        for c in &system.connections {
            for (element, _) in [&c.from, &c.to] {
                if !system.components.iter().any(|k| &k.name == element) {
                    return Err(format!(
                        "SystemStructure.ssd: a connection names the unknown component {element}"
                    ));
                }
            }
        }
        Ok(system)
    }

    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_mission() {
        let xml = include_str!("../../../ssp/TbccMission/SystemStructure.ssd");
        let s = SystemStructure::parse(xml).unwrap();
        assert_eq!(s.name, "TbccMission");
        assert_eq!(s.step_size, 0.01);
        assert!(s.stop_time > 0.0);
        let vehicle = s.component("HypersonicVehicle").unwrap();
        assert_eq!(vehicle.source, "resources/HypersonicVehicle.fmu");
        assert!(vehicle
            .parameters
            .contains(&("guidance.dynamicPressure".into(), Value::Real(50_000.0))));
        let engine = s.component("TbccEngine").unwrap();
        assert!(engine
            .parameters
            .contains(&("control.mode".into(), Value::Integer(0))));
        assert!(s.connections.contains(&Connection {
            from: ("TbccEngine".into(), "thrust.installed".into()),
            to: ("HypersonicVehicle".into(), "engine.thrust".into()),
        }));
        assert_eq!(s.connections.len(), 6);
    }

    #[test]
    fn refuses_a_system_without_a_step() {
        let xml = r#"<ssd:SystemStructureDescription xmlns:ssd="x" name="a" version="1.0">
            <ssd:System name="a"><ssd:Elements/></ssd:System>
            <ssd:DefaultExperiment startTime="0" stopTime="1"/>
            </ssd:SystemStructureDescription>"#;
        let e = SystemStructure::parse(xml).unwrap_err();
        assert!(e.contains("baseStepSize"), "{e}");
    }
}
