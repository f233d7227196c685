//! Documentation generated from the variable table: a Markdown table (docs/variables.md) and
//! the FMU's documentation/index.html.

use super::model::ModelInfo;
use super::variables::{Causality, Variable};

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn start_text(v: &Variable) -> String {
    v.start_xml().unwrap_or_default()
}

const ORDER: [(Causality, &str); 4] = [
    (Causality::Input, "Inputs"),
    (Causality::Output, "Outputs"),
    (Causality::Parameter, "Parameters"),
    (Causality::CalculatedParameter, "Calculated parameters"),
];

/// The variables grouped by causality, in [`ORDER`], leaving out empty groups.
fn groups(info: &ModelInfo) -> Vec<(&'static str, Vec<&Variable>)> {
    ORDER
        .iter()
        .map(|&(c, title)| {
            let rows: Vec<&Variable> = info
                .table
                .variables()
                .iter()
                .filter(|v| v.causality == c)
                .collect();
            (title, rows)
        })
        .filter(|(_, rows)| !rows.is_empty())
        .collect()
}

/// The variable table in Markdown, grouped by causality.
pub fn markdown_table(info: &ModelInfo) -> String {
    let mut s = format!(
        "# {} variables\n\nGenerated from the Rust variable table (`{}`); GUID `{}`. {} variables.\n",
        info.model_identifier,
        super::xml::REGENERATE,
        info.guid,
        info.table.len()
    );
    for (title, rows) in groups(info) {
        s.push_str(&format!("\n## {title}\n\n| name | vr | type | variability | start | unit | description |\n| --- | --- | --- | --- | --- | --- | --- |\n"));
        for v in rows {
            s.push_str(&format!(
                "| `{}` | {} | {} | {} | {} | {} | {} |\n",
                v.name,
                v.vr,
                v.var_type.name(),
                v.variability.name(),
                start_text(v),
                v.unit.unwrap_or(""),
                v.description.replace('|', "\\|")
            ));
        }
    }
    s
}

/// documentation/index.html: what the FMU is, the model's own sections
/// ([`ModelInfo::documentation`]) and every variable.
pub fn index_html(info: &ModelInfo) -> String {
    let mut s = String::new();
    s.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{id}</title>\
<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}code{{background:#f4f4f4}}</style></head><body>\n\
<h1>{id}</h1>\n<p>{desc}.</p>\n<p>FMI 2.0 Co-Simulation, GUID <code>{guid}</code>, {n} variables.</p>\n",
        id = info.model_identifier,
        desc = html_escape(info.description),
        guid = info.guid,
        n = info.table.len()
    ));
    s.push_str(info.documentation);
    for (title, rows) in groups(info) {
        s.push_str(&format!("<h2>{title}</h2>\n<table><tr><th>name</th><th>vr</th><th>type</th><th>variability</th><th>start</th><th>unit</th><th>description</th></tr>\n"));
        for v in rows {
            s.push_str(&format!(
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                html_escape(&v.name),
                v.vr,
                v.var_type.name(),
                v.variability.name(),
                html_escape(&start_text(v)),
                v.unit.unwrap_or(""),
                html_escape(&v.description)
            ));
        }
        s.push_str("</table>\n");
    }
    s.push_str("</body></html>\n");
    s
}
