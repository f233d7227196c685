//! modelDescription.xml, generated from a model's [`ModelInfo`] with quick-xml.

use super::model::{Category, ModelInfo};
use super::variables::{base_units, format_real, Causality, Initial, Kind};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

/// The command that regenerates the committed `modelDescription/modelDescription.xml`.
pub const REGENERATE: &str = "cargo run --release --bin fmu-package -- --write-model-description";

type Attrs<'a> = Vec<(&'a str, String)>;

fn element<W: io::Write>(w: &mut Writer<W>, name: &str, attrs: &Attrs<'_>) -> io::Result<()> {
    w.create_element(name)
        .with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
        .write_empty()?;
    Ok(())
}

fn with_children<W: io::Write>(
    w: &mut Writer<W>,
    name: &str,
    attrs: &Attrs<'_>,
    inner: impl FnOnce(&mut Writer<W>) -> io::Result<()>,
) -> io::Result<()> {
    w.create_element(name)
        .with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
        .write_inner_content(inner)?;
    Ok(())
}

/// The units the table uses, in first-use order.
fn used_units(info: &ModelInfo) -> Vec<&'static str> {
    let mut units = Vec::new();
    for v in info.table.variables() {
        if let Some(u) = v.unit {
            if !units.contains(&u) {
                units.push(u);
            }
        }
    }
    units
}

/// The modelDescription.xml text of a model.
pub fn model_description(info: &ModelInfo) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write(&mut w, info).expect("writing XML to memory cannot fail");
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    s
}

fn write<W: io::Write>(w: &mut Writer<W>, info: &ModelInfo) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let root: Attrs = vec![
        ("fmiVersion", "2.0".into()),
        ("modelName", info.model_identifier.into()),
        ("guid", info.guid.clone()),
        ("description", info.description.into()),
        ("version", env!("CARGO_PKG_VERSION").into()),
        // the package that builds the FMUs (the root's, this crate's version: the workspace's),
        // as the step log names it (tests/changelog.rs checks the name)
        (
            "generationTool",
            concat!("two-stage-cable-robot ", env!("CARGO_PKG_VERSION")).into(),
        ),
        ("variableNamingConvention", "structured".into()),
        ("numberOfEventIndicators", "0".into()),
    ];
    let vars = info.table.variables();
    with_children(w, "fmiModelDescription", &root, |w| {
        let b = |x: bool| x.to_string();
        element(
            w,
            "CoSimulation",
            &vec![
                ("modelIdentifier", info.model_identifier.into()),
                ("needsExecutionTool", b(false)),
                ("canHandleVariableCommunicationStepSize", b(true)),
                ("canInterpolateInputs", b(info.can_interpolate_inputs)),
                ("maxOutputDerivativeOrder", "0".into()),
                ("canRunAsynchronuously", b(false)),
                ("canBeInstantiatedOnlyOncePerProcess", b(false)),
                ("canNotUseMemoryManagementFunctions", b(true)),
                ("canGetAndSetFMUstate", b(true)),
                ("canSerializeFMUstate", b(true)),
                ("providesDirectionalDerivative", b(false)),
            ],
        )?;
        let units = used_units(info);
        if !units.is_empty() {
            with_children(w, "UnitDefinitions", &vec![], |w| {
                for u in &units {
                    let e = base_units(u).unwrap_or_else(|| panic!("unit {u} has no definition"));
                    let mut base: Attrs = Vec::new();
                    for (k, name) in ["kg", "m", "s", "rad"].iter().enumerate() {
                        if e[k] != 0 {
                            base.push((name, e[k].to_string()));
                        }
                    }
                    with_children(w, "Unit", &vec![("name", (*u).into())], |w| {
                        element(w, "BaseUnit", &base)
                    })?;
                }
                Ok(())
            })?;
        }
        with_children(w, "LogCategories", &vec![], |w| {
            for c in Category::ALL {
                element(
                    w,
                    "Category",
                    &vec![
                        ("name", c.name().into()),
                        ("description", c.description().into()),
                    ],
                )?;
            }
            Ok(())
        })?;
        let (start, stop, step) = info.default_experiment;
        element(
            w,
            "DefaultExperiment",
            &vec![
                ("startTime", format_real(start)),
                ("stopTime", format_real(stop)),
                ("tolerance", format_real(info.default_tolerance)),
                ("stepSize", format_real(step)),
            ],
        )?;
        with_children(w, "ModelVariables", &vec![], |w| {
            for v in vars {
                let mut a: Attrs = vec![
                    ("name", v.name.clone()),
                    ("valueReference", v.vr.to_string()),
                ];
                if !v.description.is_empty() {
                    a.push(("description", v.description.clone()));
                }
                a.push(("causality", v.causality.name().into()));
                a.push(("variability", v.variability.name().into()));
                if let Some(i) = v.initial {
                    a.push(("initial", i.name().into()));
                }
                let mut t: Attrs = Vec::new();
                if let Some(s) = v.start_xml() {
                    t.push(("start", s));
                }
                if let Some(u) = v.unit {
                    t.push(("unit", u.into()));
                }
                let bound = |x: f64| match v.var_type {
                    Kind::Integer => (x as i64).to_string(),
                    _ => format_real(x),
                };
                if let Some(m) = v.min {
                    t.push(("min", bound(m)));
                }
                if let Some(m) = v.max {
                    t.push(("max", bound(m)));
                }
                with_children(w, "ScalarVariable", &a, |w| {
                    element(w, v.var_type.name(), &t)
                })?;
            }
            Ok(())
        })?;
        with_children(w, "ModelStructure", &vec![], |w| {
            let outputs: Vec<_> = vars
                .iter()
                .enumerate()
                .filter(|(_, v)| v.causality == Causality::Output)
                .collect();
            if !outputs.is_empty() {
                with_children(w, "Outputs", &vec![], |w| {
                    // Outputs are values at the end of the last step: setting inputs at a
                    // communication point does not change them (no direct feedthrough).
                    for (k, _) in &outputs {
                        element(
                            w,
                            "Unknown",
                            &vec![
                                ("index", (k + 1).to_string()),
                                ("dependencies", String::new()),
                            ],
                        )?;
                    }
                    Ok(())
                })?;
            }
            let initial: Vec<_> = vars
                .iter()
                .enumerate()
                .filter(|(_, v)| {
                    (v.causality == Causality::Output
                        && v.initial.unwrap_or(Initial::Calculated) != Initial::Exact)
                        || v.causality == Causality::CalculatedParameter
                })
                .collect();
            if !initial.is_empty() {
                with_children(w, "InitialUnknowns", &vec![], |w| {
                    // At initialization they depend on every known (parameters and inputs).
                    for (k, _) in &initial {
                        element(w, "Unknown", &vec![("index", (k + 1).to_string())])?;
                    }
                    Ok(())
                })?;
            }
            Ok(())
        })
    })?;
    Ok(())
}
