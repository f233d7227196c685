//! docs/README.md is the index of the documentation: it names every page under docs/ (the
//! Markdown files, and each study's README), and every page it names exists.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every Markdown page under `dir`, relative to docs/ (the index itself left out).
fn pages(docs: &Path, dir: &Path, out: &mut BTreeSet<String>) {
    for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.unwrap().path();
        if path.is_dir() {
            pages(docs, &path, out);
        } else if path.extension().is_some_and(|e| e == "md") {
            let rel = path
                .strip_prefix(docs)
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            if rel != "README.md" {
                out.insert(rel);
            }
        }
    }
}

#[test]
fn the_docs_index_names_every_page_and_only_pages_that_exist() {
    let docs = root().join("docs");
    let index = std::fs::read_to_string(docs.join("README.md")).expect("docs/README.md");
    let mut on_disk = BTreeSet::new();
    pages(&docs, &docs, &mut on_disk);
    assert!(on_disk.len() >= 16, "pages found: {on_disk:?}");
    // the link targets of the index: `](target)`
    let named: BTreeSet<String> = index
        .split("](")
        .skip(1)
        .filter_map(|rest| rest.split(')').next())
        .map(str::to_string)
        .collect();
    let missing: Vec<&String> = on_disk.difference(&named).collect();
    assert!(
        missing.is_empty(),
        "docs/README.md does not name {missing:?}: add a line for each"
    );
    for target in &named {
        assert!(
            docs.join(target).is_file(),
            "docs/README.md names {target}, which does not exist"
        );
    }
}
