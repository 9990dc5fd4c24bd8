//! `cargo run -p ch15 -- reset CRATE [N]`: a student file as it came with
//! the workspace (git's copy), whole or one exercise of it; what it
//! replaces is kept under `out/backups/` first.

use std::path::Path;
use std::process::Command;

/// The revisions the untouched file is taken from, in order: the branch
/// this one follows, then the clone's origin, then the last commit.
const REVISIONS: [&str; 4] = ["@{upstream}", "origin/HEAD", "origin/main", "HEAD"];

/// `path` (relative to `root`) as git holds it at the first of
/// [`REVISIONS`] that has it, and that revision.
fn untouched(root: &Path, path: &str) -> Result<(&'static str, String), String> {
    for rev in REVISIONS {
        let out = Command::new("git")
            .arg("-C")
            .arg(root)
            .args(["show", &format!("{rev}:{path}")])
            .output()
            .map_err(|e| format!("cannot run git, which keeps the untouched files: {e}"))?;
        if out.status.success() {
            let text = String::from_utf8(out.stdout)
                .map_err(|_| format!("git's {path} at {rev} is not UTF-8"))?;
            return Ok((rev, text));
        }
    }
    Err(format!(
        "git has no copy of {path} here (tried {}): reset needs the workspace as a git clone",
        REVISIONS.join(", ")
    ))
}

/// The lines of the item `pub fn name` in `text`: from its `pub fn` line
/// to the first line that is `}` alone.
fn item(text: &str, name: &str) -> Option<std::ops::Range<usize>> {
    let lines: Vec<&str> = text.lines().collect();
    let start = lines.iter().position(|l| {
        l.strip_prefix("pub fn ")
            .and_then(|r| r.strip_prefix(name))
            .is_some_and(|r| r.starts_with(['(', '<']))
    })?;
    let end = start + lines[start..].iter().position(|l| *l == "}")?;
    Some(start..end + 1)
}

/// `current` with the item `pub fn name` as it is in `pristine`.
fn with_item(current: &str, pristine: &str, name: &str) -> Result<String, String> {
    let mine = item(current, name).ok_or_else(|| {
        format!(
            "cannot find `pub fn {name}` in your file; reset the whole file (leave out the number)"
        )
    })?;
    let theirs =
        item(pristine, name).ok_or_else(|| format!("git's copy has no `pub fn {name}`"))?;
    let (a, b): (Vec<&str>, Vec<&str>) = (current.lines().collect(), pristine.lines().collect());
    let mut out: Vec<&str> = a[..mine.start].to_vec();
    out.extend(&b[theirs]);
    out.extend(&a[mine.end..]);
    Ok(out.join("\n") + "\n")
}

/// Resets `krate`'s student file (only exercise `number`, when given) to
/// git's copy, keeping the current file under `out/backups/` first.
pub fn reset(root: &Path, krate: &str, number: Option<u32>) -> Result<(), String> {
    let registry = crate::exercises::registry(krate).ok_or_else(|| {
        format!(
            "no crate `{krate}` has exercises (they are: {})",
            crate::exercises::CRATES.join(", ")
        )
    })?;
    if krate == "opengl" {
        // The shader exercises: whole files, exercise `number`'s or all.
        let paths: Vec<String> = crate::exercises::student_paths(krate)
            .into_iter()
            .filter(|p| number.is_none_or(|n| p.contains(&format!("/exercise/{n}-"))))
            .collect();
        if paths.is_empty() {
            return Err(format!("{krate} has no exercise {}", number.unwrap_or(0)));
        }
        for path in paths {
            let current = std::fs::read_to_string(root.join(&path))
                .map_err(|e| format!("cannot read {path}: {e}"))?;
            let (rev, pristine) = untouched(root, &path)?;
            replace(root, krate, &path, &current, &pristine, rev, &path)?;
        }
        return Ok(());
    }
    let path = format!("crates/{krate}/src/exercise.rs");
    let file = root.join(&path);
    let current = std::fs::read_to_string(&file).map_err(|e| format!("cannot read {path}: {e}"))?;
    let (rev, pristine) = untouched(root, &path)?;
    let (new, what) = match number {
        None => (pristine, path.clone()),
        Some(n) => {
            let ex = registry
                .iter()
                .find(|e| e.number == n)
                .ok_or_else(|| format!("{krate} has no exercise {n}"))?;
            (
                with_item(&current, &pristine, ex.function)?,
                format!("exercise {n} (`{}`) of {path}", ex.function),
            )
        }
    };
    replace(root, krate, &path, &current, &new, rev, &what)
}

/// Writes `new` over the student file at `path` (from `root`), keeping
/// `current` under `out/backups/` first; nothing when they are equal.
fn replace(
    root: &Path,
    krate: &str,
    path: &str,
    current: &str,
    new: &str,
    rev: &str,
    what: &str,
) -> Result<(), String> {
    let file = root.join(path);
    let stem = Path::new(path)
        .file_name()
        .map_or("exercise.rs".into(), |n| n.to_string_lossy().into_owned());
    let (base, ext) = stem.rsplit_once('.').unwrap_or((&stem, "rs"));
    if new == current {
        say!("{what} is already as it came (git's {rev}): nothing to do");
        return Ok(());
    }
    let backups = root.join("out/backups");
    std::fs::create_dir_all(&backups)
        .map_err(|e| format!("cannot create {}: {e}", backups.display()))?;
    let stamp = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    // A name not taken yet: a backup is never written over.
    let name = (1..)
        .map(|k| match k {
            1 => format!("{krate}-{base}-{stamp}.{ext}"),
            k => format!("{krate}-{base}-{stamp}-{k}.{ext}"),
        })
        .find(|n| !backups.join(n).exists())
        .unwrap_or_default();
    let backup = backups.join(&name);
    std::fs::write(&backup, current)
        .map_err(|e| format!("cannot keep your file as {}: {e}", backup.display()))?;
    let dir = file.parent().unwrap_or(root);
    let mut staged = canvas::unfinished::temporary_in(dir, ".exercise.rs.", ".tmp")
        .map_err(|e| format!("cannot write in {}: {e}", dir.display()))?;
    std::io::Write::write_all(&mut staged, new.as_bytes())
        .map_err(|e| format!("cannot write {path}: {e}"))?;
    staged
        .persist(&file)
        .map_err(|e| format!("cannot replace {path}: {e}"))?;
    say!("reset {what} to git's {rev}; your version is kept in out/backups/{name}");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILE: &str = "\
/// Exercise 1.
pub fn face(r: DVec3) -> Option<Face> {
    panic!(\"exercise 1 as it came\")
}

/// Exercise 2.
pub fn face_coordinates(face: Face, r: DVec3) -> (f64, f64) {
    panic!(\"exercise 2 as it came\")
}
";

    #[test]
    fn one_exercise_or_the_whole_file_comes_back_and_the_old_is_kept() {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path();
        let git = |args: &[&str]| {
            let ok = Command::new("git")
                .arg("-C")
                .arg(root)
                .args(["-c", "user.name=t", "-c", "user.email=t@t"])
                .args(args)
                .output()
                .is_ok_and(|o| o.status.success());
            assert!(ok, "git {args:?}");
        };
        let file = root.join("crates/cubemap/src/exercise.rs");
        std::fs::create_dir_all(file.parent().unwrap()).unwrap();
        std::fs::write(&file, FILE).unwrap();
        git(&["init", "-q"]);
        git(&["add", "."]);
        git(&["commit", "-q", "-m", "untouched"]);
        let mine = FILE
            .replace("panic!(\"exercise 1 as it came\")", "None")
            .replace("panic!(\"exercise 2 as it came\")", "(0.5, 0.5)");
        std::fs::write(&file, &mine).unwrap();

        reset(root, "cubemap", Some(1)).unwrap();
        let now = std::fs::read_to_string(&file).unwrap();
        assert!(
            now.contains("panic!(\"exercise 1 as it came\")") && now.contains("(0.5, 0.5)"),
            "{now}"
        );
        let kept = || std::fs::read_dir(root.join("out/backups")).unwrap().count();
        assert_eq!(kept(), 1);

        reset(root, "cubemap", None).unwrap();
        assert_eq!(std::fs::read_to_string(&file).unwrap(), FILE);
        assert_eq!(kept(), 2, "a backup is never written over");
        assert!(reset(root, "cubemap", Some(9)).is_err());
        assert!(reset(root, "canvas", None).is_err());
    }
}
