//! `ch15 notes`: the workspace's notes built by `cargo doc`, floor by
//! floor, and opened at this page, the lecture's table of contents.
//!
//! Documented all at once (`cargo doc --workspace --no-deps`), the crates
//! are written side by side, and rustdoc shows a link into a crate whose
//! docs are not written yet as plain text, silently. Documented floor by
//! floor, each crate after every crate it links to, every link resolves;
//! and with `--no-deps` the 120-odd dependencies are not documented at
//! all, which is most of what `cargo doc --workspace` spends its minutes on.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace's packages by floor: each depends only on packages of
/// lower floors (tested against every `Cargo.toml`).
pub const FLOORS: &[&[&str]] = &[
    &["canvas", "judge"],
    &["scenes"],
    &["command"],
    &["affine"],
    &["barycentric"],
    &["rational"],
    &["clipping"],
    &["pipeline"],
    &["cubemap", "normals"],
    &["reflection"],
    &["opengl"],
    &["ch15", "texture-mapping", "viewer"],
];

/// Runs `cargo doc --no-deps` once per floor in the workspace at `root`,
/// then prints the table of contents' path and, if `open`, opens it.
pub fn build(root: &Path, open: bool) -> Result<(), String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    for floor in FLOORS {
        let mut doc = Command::new(&cargo);
        doc.current_dir(root).args(["doc", "--no-deps", "--quiet"]);
        for package in *floor {
            doc.args(["-p", package]);
        }
        let status = doc
            .status()
            .map_err(|e| format!("cannot run cargo doc: {e}"))?;
        if !status.success() {
            return Err(format!(
                "cargo doc failed on {} ({status})",
                floor.join(", ")
            ));
        }
    }
    let page = target_dir(root).join("doc").join("ch15").join("index.html");
    say!("{}", page.display());
    if open && !opened(&page) {
        say!("(open it in a browser: no program to open it with was found)");
    }
    Ok(())
}

/// Where cargo writes: `CARGO_TARGET_DIR`, or `target/` at the root.
fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) => root.join(dir),
        None => root.join("target"),
    }
}

/// Opens `page` with the system's opener; whether one ran.
fn opened(page: &Path) -> bool {
    let (program, first): (&str, &[&str]) = if cfg!(target_os = "macos") {
        ("open", &[])
    } else if cfg!(windows) {
        ("cmd", &["/C", "start", ""])
    } else {
        ("xdg-open", &[])
    };
    Command::new(program)
        .args(first)
        .arg(page)
        .status()
        .is_ok_and(|s| s.success())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The workspace packages a manifest's `[dependencies]` names.
    fn dependencies(manifest: &str, members: &[&str]) -> Vec<String> {
        let mut inside = false;
        let mut found = Vec::new();
        for line in manifest.lines() {
            let line = line.trim();
            if line.starts_with('[') {
                inside = line == "[dependencies]";
                continue;
            }
            let name = line.split(['.', ' ', '=']).next().unwrap_or("");
            if inside && members.contains(&name) {
                found.push(name.to_string());
            }
        }
        found
    }

    /// Every package of the workspace is on a floor, once, above every
    /// workspace package it depends on.
    #[test]
    fn each_floor_stands_on_the_ones_below() {
        let root = Path::new(crate::ROOT);
        let members: Vec<&str> = FLOORS.iter().flat_map(|f| f.iter().copied()).collect();
        let floor_of = |name: &str| FLOORS.iter().position(|f| f.contains(&name));
        let mut manifests = vec![root.join("Cargo.toml")];
        for dir in ["crates", "lectures"] {
            for entry in std::fs::read_dir(root.join(dir)).unwrap() {
                let manifest = entry.unwrap().path().join("Cargo.toml");
                if manifest.is_file() {
                    manifests.push(manifest);
                }
            }
        }
        assert_eq!(manifests.len(), members.len(), "a package without a floor");
        for manifest in manifests {
            let text = std::fs::read_to_string(&manifest).unwrap();
            let name = text
                .lines()
                .find_map(|l| l.strip_prefix("name = "))
                .map(|n| n.trim_matches('"'))
                .unwrap();
            let here = floor_of(name).unwrap_or_else(|| panic!("{name} has no floor"));
            for dep in dependencies(&text, &members) {
                assert!(
                    floor_of(&dep).unwrap() < here,
                    "{name} (floor {here}) depends on {dep}, not below it"
                );
            }
        }
    }

    /// The table of contents names every figure by its number and every
    /// exercise by its function.
    #[test]
    fn the_table_of_contents_names_every_figure_and_exercise() {
        let page = include_str!("main.rs");
        let table: Vec<&str> = page
            .lines()
            .filter(|l| {
                l.strip_prefix("//! | ")
                    .is_some_and(|r| r.starts_with(|c: char| c.is_ascii_digit()))
            })
            .collect();
        let figures: String = table
            .iter()
            .map(|row| row.split(" | ").nth(4).unwrap_or(""))
            .collect::<Vec<_>>()
            .join(", ");
        let mut listed = Vec::new();
        for part in figures.split(", ").filter(|p| !p.trim().is_empty()) {
            let ends: Vec<usize> = part.trim().split('-').map(|n| n.parse().unwrap()).collect();
            listed.extend(ends[0]..=*ends.last().unwrap());
        }
        listed.sort_unstable();
        let all: Vec<usize> = (1..=crate::catalogue::FIGURES.len()).collect();
        assert_eq!(listed, all, "each figure in one row");
        for krate in crate::exercises::CRATES {
            for e in crate::exercises::registry(krate).unwrap() {
                let named = format!("{krate} {} `{}`", e.number, e.function);
                let also = format!(", {} `{}`", e.number, e.function);
                assert!(
                    table.iter().any(|r| r.contains(&named))
                        || table.iter().any(|r| r.contains(krate) && r.contains(&also)),
                    "{named} is not in the table"
                );
            }
        }
    }
}
