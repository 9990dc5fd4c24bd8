//! The crates with exercises, in the order the lecture teaches them:
//! each one's registry (its `EXERCISES`), where its package and its
//! student's files are, and where its reference solution is.

use judge::Exercise;
use std::path::Path;

/// The concept crates with exercises, in the order the lecture teaches them.
pub const CRATES: [&str; 8] = [
    "affine",
    "barycentric",
    "rational",
    "clipping",
    "normals",
    "cubemap",
    "reflection",
    "opengl",
];

/// Each crate's registry, in the order of [`CRATES`].
const REGISTRIES: [&[Exercise]; 8] = [
    affine::EXERCISES,
    barycentric::EXERCISES,
    rational::EXERCISES,
    clipping::EXERCISES,
    normals::EXERCISES,
    cubemap::EXERCISES,
    reflection::EXERCISES,
    opengl::EXERCISES,
];

/// The exercises of `krate`, as its registry lists them.
pub fn registry(krate: &str) -> Option<&'static [Exercise]> {
    CRATES
        .iter()
        .position(|c| *c == krate)
        .map(|k| REGISTRIES[k])
}

/// The crates named in `filter` (all of them when it is empty), in
/// lecture order; `Err` names one that has no exercises.
pub fn chosen(filter: &[String]) -> Result<Vec<&'static str>, String> {
    for name in filter {
        if !CRATES.contains(&name.as_str()) {
            return Err(format!(
                "no crate `{name}` has exercises (they are: {})",
                CRATES.join(", ")
            ));
        }
    }
    Ok(CRATES
        .iter()
        .copied()
        .filter(|c| filter.is_empty() || filter.iter().any(|f| f == c))
        .collect())
}

/// Where `krate`'s package is: `crates/KRATE`, or `lectures/opengl` for
/// the shader exercises.
pub fn crate_dir(root: &Path, krate: &str) -> std::path::PathBuf {
    match krate {
        "opengl" => root.join("lectures/opengl"),
        _ => root.join("crates").join(krate),
    }
}

/// The student's files of `krate`, from the root: `src/exercise.rs`, or
/// the shader exercises' GLSL files.
pub fn student_paths(krate: &str) -> Vec<String> {
    match krate {
        "opengl" => opengl::STUDENT_FILES
            .iter()
            .map(|f| format!("lectures/opengl/{f}"))
            .collect(),
        _ => vec![format!("crates/{krate}/src/exercise.rs")],
    }
}

/// [`student_paths`] under `root`.
pub fn student_files(root: &Path, krate: &str) -> Vec<std::path::PathBuf> {
    student_paths(krate).iter().map(|p| root.join(p)).collect()
}

/// Where exercise `ex` is written: its file or files, from the root.
pub fn written_in(ex: &Exercise) -> String {
    match ex.krate {
        "opengl" => student_paths("opengl")
            .into_iter()
            .filter(|p| p.contains(&format!("/exercise/{}-", ex.number)))
            .collect::<Vec<_>>()
            .join(" and "),
        krate => format!("crates/{krate}/src/exercise.rs"),
    }
}

/// The file that holds `krate`'s reference solution.
pub fn reference_file(krate: &str) -> &'static str {
    match krate {
        "affine" => "interpolate.rs",
        "barycentric" => "coordinates.rs",
        "rational" => "perspective.rs",
        "clipping" => "clip.rs",
        "normals" => "encoding.rs",
        "cubemap" => "lookup.rs",
        _ => "bounce.rs",
    }
}
