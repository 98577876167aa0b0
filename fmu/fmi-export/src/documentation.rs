//! The variable list for people, generated from the variable table: the HTML page
//! `documentation/index.html` inside the FMU and a Markdown table (a project may include it in
//! its own documentation).

use super::variables::{Causality, ModelInfo, Scalar, Variability, Variable};

fn kind(v: &Variable) -> &'static str {
    match (v.causality, v.variability) {
        (Causality::Input, _) => "input",
        (Causality::Output, _) => "output",
        (Causality::Parameter, Variability::Tunable) => "tunable parameter",
        (Causality::Parameter, _) => "parameter",
        (Causality::CalculatedParameter, _) => "calculated parameter",
        (Causality::Local, _) => "local",
    }
}

fn type_name(v: &Variable) -> &'static str {
    match v.start {
        Scalar::Real(_) => "Real",
        Scalar::Integer(_) => "Integer",
        Scalar::Boolean(_) => "Boolean",
        Scalar::String(_) => "String",
    }
}

fn start_text(v: &Variable) -> String {
    if !v.has_start() {
        return String::new();
    }
    match &v.start {
        Scalar::Real(x) => format!("{x}"),
        Scalar::Integer(x) => x.to_string(),
        Scalar::Boolean(x) => x.to_string(),
        Scalar::String(x) => format!("\"{x}\""),
    }
}

fn range_text(v: &Variable) -> String {
    if v.min.is_none() && v.max.is_none() {
        String::new()
    } else {
        v.range_text()
    }
}

/// One row per variable: name, kind, type, unit, start, range, description.
fn rows(info: &ModelInfo) -> Vec<[String; 7]> {
    info.variables
        .iter()
        .map(|v| {
            [
                v.name.to_string(),
                kind(v).to_string(),
                type_name(v).to_string(),
                v.unit.unwrap_or("").to_string(),
                start_text(v),
                range_text(v),
                v.description.to_string(),
            ]
        })
        .collect()
}

const HEADINGS: [&str; 7] = [
    "Variable",
    "Kind",
    "Type",
    "Unit",
    "Start",
    "Range",
    "Description",
];

/// The Markdown variable table: one row per variable.
pub fn markdown_table(info: &ModelInfo) -> String {
    let mut out = format!(
        "| {} |\n|{}\n",
        HEADINGS.join(" | "),
        "---|".repeat(HEADINGS.len())
    );
    for row in rows(info) {
        let cells: Vec<String> = row.iter().map(|c| c.replace('|', "\\|")).collect();
        out.push_str(&format!(
            "| `{}` | {} |\n",
            cells[0],
            cells[1..].join(" | ")
        ));
    }
    out
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `documentation/index.html`: what the FMU is and its variables with units.
pub fn html_page(info: &ModelInfo, guid: &str, overview: &str) -> String {
    let mut table = String::new();
    for row in rows(info) {
        table.push_str("<tr>");
        for (i, cell) in row.iter().enumerate() {
            if i == 0 {
                table.push_str(&format!("<td><code>{}</code></td>", escape(cell)));
            } else {
                table.push_str(&format!("<td>{}</td>", escape(cell)));
            }
        }
        table.push_str("</tr>\n");
    }
    let headings: String = HEADINGS.iter().map(|h| format!("<th>{h}</th>")).collect();
    let e = info.default_experiment;
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{name}</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #ccc;padding:0.2em 0.5em;text-align:left;vertical-align:top}}</style></head>\n\
         <body>\n<h1>{name}</h1>\n<p>{description}</p>\n{overview}\n\
         <p>FMI 2.0 Co-Simulation, version {version}, GUID <code>{guid}</code>. Default experiment: \
         {start} s to {stop} s with a {step} s step. All values are in SI units.</p>\n\
         <h2>Variables</h2>\n<table>\n<tr>{headings}</tr>\n{table}</table>\n</body>\n</html>\n",
        name = escape(info.name),
        description = escape(info.description),
        version = escape(info.version),
        guid = escape(guid),
        start = e.start_time,
        stop = e.stop_time,
        step = e.step_size,
    )
}
