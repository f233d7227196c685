//! The committed documentation generated from the variable tables is current: docs/variables.md,
//! docs/ship-variables.md and the variable tables in README.md.

use cablerobot::fmi::{docs, registry, robot};
use std::path::Path;

const REGENERATE: &str = "cargo run --release --bin fmu-package -- --write-model-description";

fn read(path: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path))
        .unwrap_or_else(|e| panic!("{path}: {e}; regenerate with `{REGENERATE}`"))
}

#[test]
fn generated_variable_docs_are_current() {
    let robot = (registry::find_by_identifier(robot::MODEL_IDENTIFIER)
        .unwrap()
        .info)();
    let ship = (registry::find_by_identifier("ShipMotion").unwrap().info)();
    for (path, fresh) in [
        ("docs/variables.md", docs::markdown_table(robot)),
        ("docs/ship-variables.md", docs::markdown_table(ship)),
    ] {
        assert!(
            read(path) == fresh,
            "{path} is stale: regenerate it with `{REGENERATE}`"
        );
    }
    let readme = read("README.md");
    let fresh = docs::splice_readme(&readme, &docs::readme_section(&[robot, ship]))
        .expect("README.md has the generated-variables markers");
    assert!(
        readme == fresh,
        "the variable tables in README.md are stale: regenerate them with `{REGENERATE}`"
    );
}
