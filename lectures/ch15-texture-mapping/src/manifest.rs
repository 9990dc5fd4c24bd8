//! What `ch15` wrote in `out/ch15/`, and proof of it: the manifest that
//! names each file with its fingerprint, so that a run removes only
//! figures it wrote and that are still as it wrote them; and the sweep
//! of the staging folders a killed run left.

use std::path::Path;

/// The file in `out/ch15/` that lists what `ch15` wrote there, a name
/// and its fingerprint a line: the next run removes those of them that are
/// still as it wrote them, and nothing else.
pub const MANIFEST: &str = ".ch15-wrote";

/// The first bytes of a GIF file.
pub const GIF_SIGNATURES: [&[u8]; 2] = [b"GIF89a", b"GIF87a"];

/// Removes the staging folders (`.ch15-new-PID-XXXXXX`) a killed run left
/// in `dir`: only a real folder that is [`canvas::unfinished::stale`]
/// (its run has ended, or it is old) and holds nothing but regular files
/// `ch15` writes (`known`: figures, the page; and their temporaries).
pub fn remove_stale_staging(dir: &Path, known: &[String]) {
    canvas::unfinished::remove_stale_folders(dir, ".ch15-new-", |name| {
        known.iter().any(|k| k == name)
            || name.starts_with(".ch15-gif-")
            || name.starts_with('.') && name.ends_with(".tmp")
    });
}

/// FNV-1a, 64 bits, of `bytes`: the manifest's proof that a file is the
/// one `ch15` wrote (not a cryptographic hash: it guards against
/// mistakes, not against someone who can write the manifest).
fn fingerprint(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The fingerprint of the regular file `name` in `dir`, if it is one.
fn fingerprint_of(dir: &Path, name: &str) -> Option<u64> {
    let path = dir.join(name);
    let regular = std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_file());
    regular
        .then(|| canvas::read_file(&path).ok().map(|b| fingerprint(&b)))
        .flatten()
}

/// A name `ch15` could have written in `out/ch15/`: `NN-....png`,
/// `NN-....gif` or `index.html`, no folder, not hidden.
fn figure_like(name: &str) -> bool {
    let numbered = name.len() > 3
        && name.as_bytes()[..2].iter().all(u8::is_ascii_digit)
        && name.as_bytes()[2] == b'-'
        && (name.ends_with(".png") || name.ends_with(".gif"));
    (numbered || name == "index.html") && !name.contains(['/', '\\'])
}

/// The names the last run wrote in `dir` that are still as it wrote them,
/// from its [`MANIFEST`] (`NAME FINGERPRINT` a line): a figure-like name
/// whose file's fingerprint is the one recorded. So a planted or corrupt
/// manifest, or a file the student changed or made, never counts. A
/// manifest that cannot be read (a link, a FIFO, too large, not UTF-8)
/// is ignored with a one-line warning.
pub fn wrote_before(dir: &Path) -> Vec<String> {
    let path = dir.join(MANIFEST);
    let text = match crate::state::read(&path) {
        Ok(text) => text.unwrap_or_default(),
        Err(why) => {
            eprintln!("ch15: ignoring {}: {why}", path.display());
            String::new()
        }
    };
    text.lines()
        .filter_map(|line| {
            let (name, hash) = line.rsplit_once(' ')?;
            let hash = u64::from_str_radix(hash, 16).ok()?;
            (figure_like(name) && fingerprint_of(dir, name) == Some(hash)).then(|| name.to_string())
        })
        .collect()
}

/// Writes the [`MANIFEST`]: `names` and their fingerprints, and of
/// `before` (what the last run wrote, still as it wrote it) those still
/// there (a figure written alone, `ch15 figure NN`).
pub fn record(dir: &Path, names: &[String], before: Vec<String>) -> Result<(), String> {
    let mut all: Vec<String> = names.to_vec();
    for old in before {
        if !all.contains(&old) {
            all.push(old);
        }
    }
    let lines: Vec<String> = all
        .iter()
        .filter_map(|n| Some(format!("{n} {:016x}", fingerprint_of(dir, n)?)))
        .collect();
    let path = dir.join(MANIFEST);
    crate::state::write(&path, &(lines.join("\n") + "\n"))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The manifest is trusted only for figure-like names whose files are
    /// still as ch15 wrote them: a user's file, a changed figure, a name
    /// with a folder in it, or a hidden one is never taken from it.
    #[test]
    fn the_manifest_names_only_what_ch15_wrote() {
        let dir = tempfile::tempdir().unwrap();
        let put = |name: &str, text: &str| std::fs::write(dir.path().join(name), text).unwrap();
        for name in ["01-a.png", "02-b.png", "notes.txt", "07-changed.png"] {
            put(name, name);
        }
        let line =
            |name: &str, text: &str| format!("{name} {:016x}\n", fingerprint(text.as_bytes()));
        let manifest = [
            line("01-a.png", "01-a.png"),
            line("notes.txt", "notes.txt"),
            line("07-changed.png", "what ch15 wrote before"),
            line("../02-b.png", "02-b.png"),
            "02-b.png\n".to_string(),
            line(".hidden.png", ""),
        ]
        .concat();
        put(MANIFEST, &manifest);
        assert_eq!(wrote_before(dir.path()), ["01-a.png"]);
        assert!(figure_like("24-slides-7-9-walk.gif") && !figure_like("thesis.tex"));
    }

    /// A stale staging folder is removed only when it holds nothing but
    /// what ch15 writes; a user's folder that looks like one stays.
    #[test]
    fn only_a_staging_folder_of_ch15_s_own_is_swept() {
        let dir = tempfile::tempdir().unwrap();
        let old = std::time::SystemTime::now() - 2 * canvas::unfinished::STALE_AFTER;
        let make = |name: &str, inside: &str| {
            let folder = dir.path().join(name);
            std::fs::create_dir(&folder).unwrap();
            std::fs::write(folder.join(inside), b"x").unwrap();
            std::fs::File::open(&folder)
                .unwrap()
                .set_modified(old)
                .unwrap();
            folder
        };
        let ours = make(".ch15-new-ABC123", "03-third.png");
        let users = make(".ch15-new-XYZ789", "my-notes.txt");
        remove_stale_staging(dir.path(), &["03-third.png".to_string()]);
        assert!(!ours.exists());
        assert!(users.join("my-notes.txt").exists());
    }
}
