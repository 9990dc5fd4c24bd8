//! `cargo run -p ch15 -- compare CRATE`: the crate's raw panels drawn with
//! the student's code and with the reference, from the code as it is now,
//! in every view its exercises reach, and the pixels that differ.

use crate::harness::cargo;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The views a crate's pictures are compared in: the flags of each (the
/// default view alone, except the sky box, which is looked at face by
/// face: the default view shows three of the six).
pub fn views(krate: &str) -> Vec<(&'static str, Vec<&'static str>)> {
    match krate {
        "cubemap" => vec![
            ("-z", vec!["--yaw", "0", "--pitch", "0"]),
            ("+x", vec!["--yaw", "90", "--pitch", "0"]),
            ("+z", vec!["--yaw", "180", "--pitch", "0"]),
            ("-x", vec!["--yaw", "-90", "--pitch", "0"]),
            ("+y", vec!["--yaw", "0", "--pitch", "-90"]),
            ("-y", vec!["--yaw", "0", "--pitch", "90"]),
        ],
        _ => vec![("", vec![])],
    }
}

/// Draws one raw panel of `krate` into `out`, with the student's code
/// when `yours`: the file is removed first and must be there, newly
/// written, after a run that succeeded.
fn draw(root: &Path, krate: &str, yours: bool, flags: &[&str], out: &Path) -> Result<(), String> {
    let who = if yours { "your code" } else { "the reference" };
    if out.exists() {
        std::fs::remove_file(out).map_err(|e| format!("cannot remove {}: {e}", out.display()))?;
    }
    let features: &[&str] = if yours {
        &["--features", "exercise"]
    } else {
        &[]
    };
    let run = Command::new(cargo())
        .args(["run", "-q", "-p", krate])
        .args(features)
        .arg("--")
        .args(flags)
        .arg("--out")
        .arg(out)
        .current_dir(root)
        .stdin(Stdio::null())
        .output()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !run.status.success() {
        let err = String::from_utf8_lossy(&run.stderr);
        let lines = || err.lines().map(str::trim).filter(|l| !l.is_empty());
        let why = lines()
            .find(|l| l.starts_with("not yet implemented"))
            .or_else(|| lines().rfind(|l| !l.starts_with("note:")))
            .unwrap_or("it failed");
        return Err(format!("{krate} with {who} could not draw: {why}"));
    }
    if !out.is_file() {
        return Err(format!(
            "{krate} with {who} exited without writing {} (did the code call std::process::exit?)",
            out.display()
        ));
    }
    Ok(())
}

/// The pictures of `krate` (each view, each panel) drawn with the
/// student's code and the reference under `out/compare/`, and the number
/// of pixels that differ (0 for a correct solution).
pub fn compare(root: &Path, krate: &str) -> Result<(), String> {
    crate::registry::chosen(&[krate.to_string()])?;
    if krate == "opengl" {
        return Err("the shader exercises are judged by their pictures already: `cargo run -p ch15 -- exercises opengl` says where yours differs".to_string());
    }
    let dir = root.join("out/compare");
    let created = !dir.exists();
    let result = compare_in(root, krate, &dir);
    if result.is_err() && created {
        // A failed first run leaves no empty folder behind.
        let _ = std::fs::remove_dir(&dir);
    }
    result
}

fn compare_in(root: &Path, krate: &str, dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let mut differing = 0;
    for (view, flags) in views(krate) {
        for panel in ["affine", "correct"] {
            let name = |side: &str| -> PathBuf {
                let view = view.replace('+', "p").replace('-', "n");
                let view = if view.is_empty() {
                    String::new()
                } else {
                    format!("-{view}")
                };
                dir.join(format!("{krate}{view}-{panel}-{side}.png"))
            };
            let mut args = flags.clone();
            args.extend(["--panel", panel]);
            eprintln!(
                "drawing the {panel} panel of {krate} {view} with your code and the reference ..."
            );
            draw(root, krate, true, &args, &name("yours"))?;
            draw(root, krate, false, &args, &name("reference"))?;
            let load = |p: &Path| {
                canvas::read_file(p)
                    .and_then(|bytes| image::load_from_memory(&bytes).map_err(|e| e.to_string()))
                    .map(|i| i.to_rgba16())
                    .map_err(|e| format!("cannot read {}: {e}", p.display()))
            };
            let (yours, reference) = (load(&name("yours"))?, load(&name("reference"))?);
            let n = if yours.dimensions() != reference.dimensions() {
                (reference.width() * reference.height()) as usize
            } else {
                yours
                    .pixels()
                    .zip(reference.pixels())
                    .filter(|(a, b)| a != b)
                    .count()
            };
            let shown = name("yours");
            let shown = shown.file_name().unwrap_or_default().to_string_lossy();
            let label = if view.is_empty() {
                String::new()
            } else {
                format!(" {view}")
            };
            say!(
                "{krate}{label} {panel:<8} {n} pixels differ (out/compare/{shown}, -reference.png)"
            );
            differing += n;
        }
    }
    if differing == 0 {
        say!("your {krate} draws the reference's pictures exactly, in every view compared");
    }
    Ok(())
}
