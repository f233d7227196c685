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

/// Marks the start of the generated variable tables in README.md.
pub const README_BEGIN: &str =
    "<!-- BEGIN GENERATED variables: `cargo run --release --bin fmu-package -- --write-model-description` -->";
/// Marks their end.
pub const README_END: &str = "<!-- END GENERATED variables -->";

/// The variable tables of the given models for README.md, headings one level down.
pub fn readme_section(infos: &[&ModelInfo]) -> String {
    let mut s = String::new();
    for info in infos {
        let table = markdown_table(info).replace("\n## ", "\n#### ");
        let table = table.replacen("# ", "### ", 1);
        s.push_str(&table);
        s.push('\n');
    }
    s
}

/// `text` with everything between [`README_BEGIN`] and [`README_END`] replaced by `body`, or
/// None when the markers are missing.
pub fn splice_readme(text: &str, body: &str) -> Option<String> {
    let start = text.find(README_BEGIN)? + README_BEGIN.len();
    let end = text[start..].find(README_END)? + start;
    Some(format!("{}\n\n{}{}", &text[..start], body, &text[end..]))
}

/// documentation/index.html: what the FMU is, frames, equations with the paper's numbers,
/// errata, the stepping and logging rules, and every variable.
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
    s.push_str(r#"<h2>Frames</h2>
<ul>
<li>N: inertial NED frame (north, east, down; gravity +9.81 m/s2 along down).</li>
<li>A: the rotator, fixed to the ship; its pose in N is the input <code>rotator.*</code> (zyx Euler angles roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll), Eq. 1).</li>
<li>B: the upper spreader; C: the end-effector. Their states x = [x_b, Psi_b, x_c, Psi_c] are relative to A, in A.</li>
</ul>
<h2>Model</h2>
<p>Cables 1-6 run from rotator point A_i to spreader point B_i; cables 7-12 run from A_i over a pulley at end-effector point C_(i-6) up to B_i (one tension on both segments). The plant integrates the inertial Newton-Euler equations of B and C (quaternions) with a fixed-step RK4 of at most <code>solver.step</code>; a cable cannot push: commanded tensions are clipped to [<code>cable.tension_min</code>, <code>cable.tension_max</code>] and flagged (<code>cable[i].slack</code>, <code>cable[i].saturated</code>).</p>
<p>Controller (sliding mode, errata fixed): s = (x_dot - x_dot_d) + Lambda (x - x_d) (Eq. 27, 12 rows);
T = J^-1 [ F + D_known + M ( x_ddot_d - Lambda (x_dot - x_dot_d) - K sat(s / Phi) ) ], with k_i = D_bar_i + eta_i from the design sea motion <code>sea.*</code> (Eq. 31, 35) when <code>control.auto_gains</code> is true.</p>
<p>Paper scenario (Sec. 4, the default parameters): m_b = 100 kg, m_c = 500 kg, inertias diag(33.67, 8.66, 41.66) and diag(1550, 180, 1727) kg m2, Table I geometry, lambda = eta = 5, Phi = 0.1, rotator heave z_A = 1 m sin(0.5 pi t), set point z_b = 6 m, z_c = 10 m, start z_b = 5 m, z_c = 8 m at rest. At the set point the static tensions are T1 = T2 = 568.5 N, T3 = T6 = 333.6 N, T4 = T5 = 907.2 N, T7 = T8 = 327.3 N, T9 = T11 = 354.1 N, T10 = T12 = 643.5 N; the condition number of J is about 31.</p>
<h2>Errata of the printed paper (implemented correctly here)</h2>
<ol>
<li>s is 12x1, not 6x1 (Eq. 27); s_dot is x_ddot + Lambda x_dot (Eq. 29).</li>
<li>The control law needs the desired acceleration, Lambda x_dot_d and the known gravity term (Eqs. 30, 33).</li>
<li>The k_i sum runs over j = 1..12; D_bar uses (0.5 pi)^2, not (2 pi)^2 (Sec. 4).</li>
<li>Eq. (24)'s J_c column pattern and Eq. (18)'s +r x w_hat are typos (-w_hat is right).</li>
<li>Phi is not given in the paper (0.1 by default); with sat() the error is bounded, not zero.</li>
</ol>
<h2>Stepping</h2>
<p>fmi2DoStep(t, h) holds the rotator motion given at t with its rates and accelerations (second-order hold) and the targets with their feed-forward terms, and takes ceil(h / solver.step) equal RK4 sub-steps. Rates and accelerations come from <code>rotator.derivatives</code>: 0 = the rate/acceleration inputs, 1 = fmi2SetRealInputDerivatives (orders 1 and 2) on the pose inputs, 2 = finite differences of the pose at the last three communication points, 3 (default) = per axis, inputs if the host set any, else input derivatives if set, else the history. Outputs are the values at the end of the step (no direct feedthrough). A step that breaks the geometry returns fmi2Discard; a non-finite state returns fmi2Error; fmi2GetRealStatus(fmi2LastSuccessfulTime) gives the last good time.</p>
<h2>Logging</h2>
<p>Messages go to the FMI logger under logEvents, logStatusWarning, logStatusError, logStatusFatal and logDebug (fmi2SetDebugLogging filters them; warnings and errors are always sent when debug logging is off). With <code>log.enabled</code> the instance writes an MCAP step log to <code>log.path</code> (empty: &lt;instanceName&gt;.mcap in the working directory), every <code>log.decimation</code>-th step, with the 3D scene at <code>log.scene_rate</code> Hz; <code>log.epoch</code> is the Unix time of t = 0 (0: the wall-clock time at instantiation).</p>
"#);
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
