//! Value references are a contract: every variable of the three FMUs as released keeps its
//! name, value reference, type, causality and variability in every later build
//! (docs/fmi.md). The released model descriptions are committed under
//! `modelDescription/released/<version>/`; this test reads each with an XML parser and holds the
//! model built now to it. The committed model descriptions of today's build are checked too.

use cablerobot::fmi::{registry, xml};
use quick_xml::events::Event;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// What a host relies on for one variable: (value reference, type, causality, variability).
type Contract = (u32, String, String, String);

/// The contract of every variable of a model description, by name.
fn contracts(text: &str) -> BTreeMap<String, Contract> {
    let mut reader = quick_xml::Reader::from_str(text);
    let mut out = BTreeMap::new();
    // The open ScalarVariable: name, vr, causality, variability; its type is the child element.
    let mut open: Option<(String, u32, String, String)> = None;
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Start(e) | Event::Empty(e) if e.name().as_ref() == "ScalarVariable" => {
                let attr = |key: &str| {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == key)
                        .map(|a| {
                            a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                                .unwrap()
                                .into_owned()
                        })
                };
                let name = attr("name").expect("name");
                let vr = attr("valueReference").expect("vr").parse().expect("vr");
                // FMI 2.0 defaults (sec. 2.2.7): causality local, variability continuous.
                let causality = attr("causality").unwrap_or_else(|| "local".into());
                let variability = attr("variability").unwrap_or_else(|| "continuous".into());
                open = Some((name, vr, causality, variability));
            }
            Event::Start(e) | Event::Empty(e)
                if matches!(
                    e.name().as_ref(),
                    "Real" | "Integer" | "Boolean" | "String" | "Enumeration"
                ) =>
            {
                if let Some((name, vr, c, v)) = open.take() {
                    let ty = e.name().as_ref().to_string();
                    assert!(
                        out.insert(name.clone(), (vr, ty, c, v)).is_none(),
                        "{name} twice"
                    );
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every released version's directory.
fn releases() -> Vec<PathBuf> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root().join("modelDescription/released"))
        .expect("modelDescription/released")
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    // by version number, not by text ("0.10.0" after "0.9.0")
    let version = |p: &PathBuf| -> Vec<u32> {
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        name.split('.')
            .map(|n| {
                n.parse()
                    .unwrap_or_else(|_| panic!("release directory {name:?}"))
            })
            .collect()
    };
    dirs.sort_by_key(version);
    dirs
}

fn fresh(id: &str) -> String {
    let info = (registry::find_by_identifier(id)
        .unwrap_or_else(|| panic!("{id} registered"))
        .info)();
    xml::model_description(&info)
}

#[test]
fn every_released_variable_keeps_its_reference_type_causality_and_variability() {
    let releases = releases();
    for version in ["0.1.0", "0.2.0"] {
        assert!(
            releases.iter().any(|d| d.ends_with(version)),
            "the {version} model descriptions are committed"
        );
    }
    let mut checked = 0;
    for dir in &releases {
        for entry in registry::registry() {
            let id = (entry.info)().model_identifier;
            let path = dir.join(format!("{id}.xml"));
            let released = std::fs::read_to_string(&path)
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let released = contracts(&released);
            let now = contracts(&fresh(id));
            assert!(
                !released.is_empty(),
                "{}: no variables read",
                path.display()
            );
            for (name, was) in &released {
                let is = now.get(name).unwrap_or_else(|| {
                    panic!(
                        "{id}: {name}, released in {}, is gone (removing a variable is a major \
                         version change)",
                        rel(dir)
                    )
                });
                assert_eq!(
                    is,
                    was,
                    "{id}: {name} (value reference, type, causality, variability) changed since {}",
                    rel(dir)
                );
                checked += 1;
            }
            // A new variable never takes a released reference.
            let taken: std::collections::HashSet<u32> = released.values().map(|c| c.0).collect();
            for (name, c) in &now {
                if !released.contains_key(name) {
                    assert!(
                        !taken.contains(&c.0),
                        "{id}: new variable {name} took value reference {}, released for another",
                        c.0
                    );
                }
            }
        }
    }
    // 0.1.0: the robot's 353, the ShipMotion's 67 and the Vessel's 63 variables; 0.2.0: 489,
    // 114 and 63
    assert!(
        checked >= (353 + 67 + 63) + (489 + 114 + 63),
        "checked {checked} variables"
    );
}

#[test]
fn the_three_committed_model_descriptions_are_up_to_date() {
    for entry in registry::registry() {
        let id = (entry.info)().model_identifier;
        let path = root().join(registry::committed_path(id));
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == fresh(id),
            "{} is stale: regenerate it with `{}`",
            rel(&path),
            xml::REGENERATE
        );
    }
}

#[test]
fn the_pins_are_the_last_release() {
    // The pin files list exactly the variables of the newest release with its references (the
    // release step writes both; a hand edit of one alone is caught here).
    let newest = releases().pop().expect("a release");
    for entry in registry::registry() {
        let id = (entry.info)().model_identifier;
        let released =
            contracts(&std::fs::read_to_string(newest.join(format!("{id}.xml"))).unwrap());
        let pins = std::fs::read_to_string(
            root().join(format!("modelDescription/value-references/{id}.txt")),
        )
        .unwrap();
        let pinned: BTreeMap<String, u32> = pins
            .lines()
            .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
            .map(|l| {
                let (vr, name) = l.split_once(' ').unwrap();
                (name.to_owned(), vr.parse().unwrap())
            })
            .collect();
        let expected: BTreeMap<String, u32> =
            released.iter().map(|(n, c)| (n.clone(), c.0)).collect();
        assert_eq!(pinned, expected, "{id}: pins differ from {}", rel(&newest));
    }
}

#[test]
fn a_variable_added_after_the_last_release_is_numbered_above_every_pin() {
    // A variable the newest release does not name gets a reference above the highest pinned
    // one, so that no later insertion of a row can move a released variable, nor fill a gap.
    let newest = releases().pop().expect("a release");
    for entry in registry::registry() {
        let id = (entry.info)().model_identifier;
        let released =
            contracts(&std::fs::read_to_string(newest.join(format!("{id}.xml"))).unwrap());
        let highest = released.values().map(|c| c.0).max().expect("variables");
        let now = contracts(&fresh(id));
        for (name, c) in &now {
            if !released.contains_key(name) {
                assert!(
                    c.0 > highest,
                    "{id}: {name}, added after {}, has value reference {} at or below the highest \
                     pinned one, {highest}",
                    rel(&newest),
                    c.0
                );
            }
        }
        // and the references stay dense: the build numbers every variable 0..n
        let mut refs: Vec<u32> = now.values().map(|c| c.0).collect();
        refs.sort_unstable();
        assert!(
            refs.iter().enumerate().all(|(i, &vr)| vr == i as u32),
            "{id}: value references are not 0..{}",
            refs.len()
        );
    }
}

fn rel(p: &Path) -> String {
    p.strip_prefix(root()).unwrap_or(p).display().to_string()
}
