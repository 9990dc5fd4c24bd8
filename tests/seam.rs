//! The house keeps its one seam (ARCHITECTURE.md): no concept library
//! uses the command line, and every comparison binary is its crate's
//! `COMPARISON` run by `command::run`.

use std::path::Path;

const CONCEPTS: [&str; 8] = [
    "affine",
    "barycentric",
    "rational",
    "clipping",
    "pipeline",
    "normals",
    "cubemap",
    "reflection",
];

fn sources(dir: &Path) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).expect("a src folder") {
        let path = entry.expect("an entry").path();
        if path.is_dir() {
            out.extend(sources(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path).expect("UTF-8 source");
            out.push((path.display().to_string(), text));
        }
    }
    out
}

#[test]
fn no_concept_library_uses_the_command_line() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for krate in CONCEPTS {
        let src = root.join("crates").join(krate).join("src");
        for (path, text) in sources(&src) {
            if path.ends_with("main.rs") || path.ends_with("_command.rs") {
                continue; // the binary's own files
            }
            assert!(
                !text.contains("command::"),
                "{path} uses the command line: a library takes a scenes::View"
            );
        }
    }
}

#[test]
fn every_binary_runs_its_crate_s_comparison() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for krate in CONCEPTS {
        let main = root.join("crates").join(krate).join("src/main.rs");
        let text = std::fs::read_to_string(&main).expect("a main.rs");
        let run = format!("command::run(&{krate}::demo::COMPARISON)");
        assert!(text.contains(&run), "{}: no {run}", main.display());
    }
}
