//! Packages every model of the library as an FMI 2.0 Co-Simulation .fmu under target/fmu/.
//!
//! `fmu-package [--lib PATH] [--win-lib PATH] [--out DIR]` writes `<out>/<modelIdentifier>.fmu`
//! with modelDescription.xml, `binaries/linux64/<modelIdentifier>.so` (a copy of the one shared
//! library), `binaries/win64/<modelIdentifier>.dll` (a copy of the Windows DLL, when `--win-lib`
//! names one) and documentation/index.html. `make fmu` builds both (docs/platforms.md).
//! `fmu-package --write-model-description` rewrites the committed
//! model descriptions (modelDescription/modelDescription.xml for the robot,
//! modelDescription/ShipMotion.xml, modelDescription/Vessel.xml), docs/variables.md,
//! docs/ship-variables.md, docs/vessel-variables.md and the OSP model descriptions of the
//! examples instead.
//! `fmu-package --release-value-references` is the release step (docs/fmi.md): it pins every
//! variable's value reference as built now in `modelDescription/value-references/<model>.txt`
//! and keeps the model descriptions of this version in `modelDescription/released/<version>/`,
//! which the compatibility test holds every later build to.

#![forbid(unsafe_code)]

use cablerobot_fmi::fmi::{docs, osp, registry, robot, xml};
use std::io::Write;
use std::path::PathBuf;
use zip::write::SimpleFileOptions;

fn fail(msg: String) -> ! {
    eprintln!("fmu-package: {msg}");
    std::process::exit(1)
}

/// Where the OSP model descriptions of the examples live (the plain and the feedback system).
const OSP_DIRS: [&str; 2] = ["examples/osp", "examples/osp/feedback"];

fn main() {
    let mut args = std::env::args().skip(1);
    let mut lib = PathBuf::from("target/release/libcablerobot.so");
    let mut out = PathBuf::from("target/fmu");
    let mut win_lib: Option<PathBuf> = None;
    let mut write_md = false;
    let mut release = false;
    while let Some(a) = args.next() {
        match a.as_str() {
            "--lib" => {
                lib = args
                    .next()
                    .map(PathBuf::from)
                    .unwrap_or_else(|| fail("--lib needs a path".into()))
            }
            "--win-lib" => {
                win_lib = Some(
                    args.next()
                        .map(PathBuf::from)
                        .unwrap_or_else(|| fail("--win-lib needs a path".into())),
                )
            }
            "--out" => {
                out = args
                    .next()
                    .map(PathBuf::from)
                    .unwrap_or_else(|| fail("--out needs a path".into()))
            }
            "--write-model-description" => write_md = true,
            "--release-value-references" => release = true,
            other => fail(format!(
                "unknown argument {other:?} (use --lib PATH, --win-lib PATH, --out DIR, --write-model-description, --release-value-references)"
            )),
        }
    }
    if release {
        let dir = format!("modelDescription/released/{}", env!("CARGO_PKG_VERSION"));
        std::fs::create_dir_all(&dir).unwrap_or_else(|e| fail(format!("{dir}: {e}")));
        for entry in registry::registry() {
            let info = &(entry.info)();
            let id = info.model_identifier;
            let mut pins = format!(
                "# Value references of {id}, pinned at release {} (fmu-package \
                 --release-value-references).\n# A variable named here keeps its reference in every \
                 later build; new variables get the next after the highest (docs/fmi.md).\n",
                env!("CARGO_PKG_VERSION")
            );
            for v in info.table.variables() {
                pins.push_str(&format!("{} {}\n", v.vr, v.name));
            }
            for (path, text) in [
                (format!("modelDescription/value-references/{id}.txt"), pins),
                (format!("{dir}/{id}.xml"), xml::model_description(info)),
            ] {
                std::fs::write(&path, text).unwrap_or_else(|e| fail(format!("{path}: {e}")));
                println!("wrote {path}");
            }
        }
        return;
    }
    if write_md {
        let entry =
            registry::find_by_identifier(robot::MODEL_IDENTIFIER).expect("robot registered");
        let info = &(entry.info)();
        for (path, text) in [
            (
                "modelDescription/modelDescription.xml",
                xml::model_description(info),
            ),
            ("docs/variables.md", docs::markdown_table(info)),
        ] {
            let p = PathBuf::from(path);
            if let Some(d) = p.parent() {
                std::fs::create_dir_all(d)
                    .unwrap_or_else(|e| fail(format!("{}: {e}", d.display())));
            }
            std::fs::write(&p, text).unwrap_or_else(|e| fail(format!("{path}: {e}")));
            println!("wrote {path}");
        }
        for (id, path) in [
            ("ShipMotion", "docs/ship-variables.md"),
            ("Vessel", "docs/vessel-variables.md"),
        ] {
            if let Some(info) = registry::find_by_identifier(id).map(|e| (e.info)()) {
                let md = registry::committed_path(id);
                for (path, text) in [
                    (md.as_str(), xml::model_description(&info)),
                    (path, docs::markdown_table(&info)),
                ] {
                    std::fs::write(path, text).unwrap_or_else(|e| fail(format!("{path}: {e}")));
                    println!("wrote {path}");
                }
            }
        }
        for entry in registry::registry() {
            let info = &(entry.info)();
            let Some(text) = info.osp_description() else {
                continue;
            };
            for dir in OSP_DIRS {
                let path = format!("{dir}/{}", osp::file_name(info.model_identifier));
                std::fs::write(&path, &text).unwrap_or_else(|e| fail(format!("{path}: {e}")));
                println!("wrote {path}");
            }
        }
        return;
    }
    let so = std::fs::read(&lib).unwrap_or_else(|e| {
        fail(format!(
            "{}: {e} (build it first: cargo build --release --lib)",
            lib.display()
        ))
    });
    let dll = win_lib.map(|p| {
        std::fs::read(&p).unwrap_or_else(|e| {
            fail(format!(
                "{}: {e} (build it first: make fmu builds the Windows DLL)",
                p.display()
            ))
        })
    });
    std::fs::create_dir_all(&out).unwrap_or_else(|e| fail(format!("{}: {e}", out.display())));
    for entry in registry::registry() {
        let info = &(entry.info)();
        let id = info.model_identifier;
        let path = out.join(format!("{id}.fmu"));
        let file = std::fs::File::create(&path)
            .unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
        let mut z = zip::ZipWriter::new(file);
        let opts =
            SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let mut files: Vec<(String, Vec<u8>)> = vec![
            (
                "modelDescription.xml".into(),
                xml::model_description(info).into_bytes(),
            ),
            (format!("binaries/linux64/{id}.so"), so.clone()),
            (
                "documentation/index.html".into(),
                docs::index_html(info).into_bytes(),
            ),
        ];
        if let Some(dll) = &dll {
            files.push((format!("binaries/win64/{id}.dll"), dll.clone()));
        }
        for (name, bytes) in files {
            z.start_file(name.as_str(), opts)
                .unwrap_or_else(|e| fail(format!("{name}: {e}")));
            z.write_all(&bytes)
                .unwrap_or_else(|e| fail(format!("{name}: {e}")));
        }
        z.finish()
            .unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
        println!(
            "wrote {} ({} variables, GUID {})",
            path.display(),
            info.table.len(),
            info.guid
        );
    }
}
