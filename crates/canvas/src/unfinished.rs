//! Files being written and not finished yet, so that a program stopped
//! half-way (Ctrl-C, `kill`) leaves nothing of its own behind; and the
//! temporaries an earlier, killed run could not remove.

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, SystemTime};

static UNFINISHED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// A temporary file or folder being written: listed while the guard
/// lives, for [`remove_unfinished`].
#[must_use = "the path is listed only while the guard lives"]
pub struct Unfinished(PathBuf);

impl Unfinished {
    /// Lists `path` as being written.
    pub fn new(path: &Path) -> Self {
        let mut list = UNFINISHED.lock().unwrap_or_else(|e| e.into_inner());
        list.push(path.to_path_buf());
        Unfinished(path.to_path_buf())
    }
}

impl Drop for Unfinished {
    fn drop(&mut self) {
        let mut list = UNFINISHED.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(k) = list.iter().position(|p| *p == self.0) {
            list.swap_remove(k);
        }
    }
}

/// Removes every file and folder listed as being written: what a signal
/// handler calls before the program exits.
pub fn remove_unfinished() {
    let list = UNFINISHED.lock().unwrap_or_else(|e| e.into_inner());
    for path in list.iter() {
        match std::fs::symlink_metadata(path) {
            Ok(m) if m.is_dir() => drop(std::fs::remove_dir_all(path)),
            Ok(_) => drop(std::fs::remove_file(path)),
            Err(_) => {}
        }
    }
}

/// A new temporary file in `dir`, named `prefix`, this process's id, `-`,
/// six letters or digits, then `suffix`, created exclusively (never through a link planted
/// there), with the permissions any new file gets (`0666` less the
/// umask), so that the file it is renamed to follows the umask like every
/// other tool's output. Dropped, it is removed.
pub fn temporary_in(
    dir: &Path,
    prefix: &str,
    suffix: &str,
) -> std::io::Result<tempfile::NamedTempFile> {
    let mut builder = tempfile::Builder::new();
    let prefix = format!("{prefix}{}-", std::process::id());
    builder.prefix(&prefix).suffix(suffix);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    builder.tempfile_in(dir)
}

/// Whether the file at `path` is empty or starts with one of `signatures`.
fn starts_with_one_of(path: &Path, signatures: &[&[u8]]) -> bool {
    use std::io::Read;
    let mut head = Vec::new();
    let longest = signatures.iter().map(|s| s.len()).max().unwrap_or(0) as u64;
    let read = std::fs::File::open(path).and_then(|f| f.take(longest).read_to_end(&mut head));
    read.is_ok() && (head.is_empty() || signatures.iter().any(|s| head.starts_with(s)))
}

/// The first bytes of a PNG file.
pub const PNG_SIGNATURE: &[u8] = b"\x89PNG\r\n\x1a\n";

/// How old a temporary must be to count as left by a killed run: a live
/// writer finishes long before.
pub const STALE_AFTER: Duration = Duration::from_secs(600);

/// Removes from `dir` the regular files (never folders or links) that
/// are [`stale`] temporaries of `prefix` and `suffix` and whose first
/// bytes are what a writer of this workspace starts with, one of
/// `signatures` (an empty file too: a writer killed before its first
/// byte): a file that only looks like a temporary is left alone.
pub fn remove_stale(dir: &Path, prefix: &str, suffix: &str, signatures: &[&[u8]]) {
    for (path, meta) in stale_in(dir, prefix, suffix) {
        if meta.is_file() && starts_with_one_of(&path, signatures) {
            let _ = std::fs::remove_file(path);
        }
    }
}

/// The entries of `dir` (their paths and their own metadata, a link's
/// not followed) that are [`stale`] for `prefix` and `suffix`.
fn stale_in(dir: &Path, prefix: &str, suffix: &str) -> Vec<(PathBuf, std::fs::Metadata)> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return vec![];
    };
    let entries = entries.flatten().filter_map(|entry| {
        let meta = std::fs::symlink_metadata(entry.path()).ok()?;
        let name = entry.file_name();
        let ours = name
            .to_str()
            .is_some_and(|n| stale(n, prefix, suffix, &meta));
        ours.then(|| (entry.path(), meta))
    });
    entries.collect()
}

/// Removes from `dir` the staging folders (never links) that are
/// [`stale`] for `prefix` and hold nothing but regular files whose names
/// `ours` takes: what a killed writer of several files left. A folder of
/// that name that holds anything else stays.
pub fn remove_stale_folders(dir: &Path, prefix: &str, ours: impl Fn(&str) -> bool) {
    for (path, meta) in stale_in(dir, prefix, "") {
        let only_ours = || {
            std::fs::read_dir(&path).is_ok_and(|e| {
                e.flatten().all(|f| {
                    f.file_type().is_ok_and(|t| t.is_file())
                        && f.file_name().to_str().is_some_and(&ours)
                })
            })
        };
        if meta.is_dir() && only_ours() {
            let _ = std::fs::remove_dir_all(&path);
        }
    }
}

/// Whether `name` is a temporary's name as [`temporary_in`] makes it with
/// `prefix` and `suffix` (the writer's process id, `-`, six letters or
/// digits; or the six alone, as older runs named them) left by a run
/// that has ended: its process is gone (where `/proc` shows processes),
/// or it was last modified more than [`STALE_AFTER`] ago.
pub fn stale(name: &str, prefix: &str, suffix: &str, meta: &std::fs::Metadata) -> bool {
    let Some(middle) = name
        .strip_prefix(prefix)
        .and_then(|rest| rest.strip_suffix(suffix))
    else {
        return false;
    };
    let (pid, random) = match middle.split_once('-') {
        Some((pid, random)) => (pid.parse::<u32>().ok(), random),
        None => (None, middle),
    };
    if random.len() != 6 || !random.bytes().all(|b| b.is_ascii_alphanumeric()) {
        return false;
    }
    if middle.contains('-') && pid.is_none() {
        return false;
    }
    let proc = Path::new("/proc/self").exists();
    let gone = pid.is_some_and(|p| {
        proc && p != std::process::id() && !Path::new(&format!("/proc/{p}")).exists()
    });
    let old = meta
        .modified()
        .ok()
        .and_then(|t| SystemTime::now().duration_since(t).ok())
        .is_some_and(|age| age > STALE_AFTER);
    gone || old
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Only an old regular file that starts as this program's do is swept:
    /// a user's folder or file that merely has such a name stays.
    #[test]
    fn only_a_temporary_of_our_own_is_swept() {
        let dir = tempfile::tempdir().unwrap();
        let old = SystemTime::now() - 2 * STALE_AFTER;
        let at = |n: &str| dir.path().join(n);
        let age = |p: &Path| std::fs::File::open(p).unwrap().set_modified(old).unwrap();
        std::fs::write(at(".affine.png.AAAAAA.tmp"), PNG_SIGNATURE).unwrap();
        std::fs::write(at(".affine.png.BBBBBB.tmp"), b"").unwrap();
        std::fs::write(at(".affine.png.XYZ789.tmp"), b"a user's notes").unwrap();
        std::fs::create_dir(at(".affine.png.ABC123.tmp")).unwrap();
        std::fs::write(at(".affine.png.ABC123.tmp/inside"), b"x").unwrap();
        for n in ["AAAAAA", "BBBBBB", "XYZ789", "ABC123"] {
            age(&at(&format!(".affine.png.{n}.tmp")));
        }
        std::fs::write(at(".affine.png.CCCCCC.tmp"), PNG_SIGNATURE).unwrap(); // young
        // A young one of a process that has ended (killed), and one of a
        // live process (this one).
        let dead = std::process::Command::new("true").spawn().unwrap();
        let gone = dead.id();
        let _ = { dead }.wait();
        std::fs::write(at(&format!(".affine.png.{gone}-DDDDDD.tmp")), PNG_SIGNATURE).unwrap();
        let live = format!(".affine.png.{}-EEEEEE.tmp", std::process::id());
        std::fs::write(at(&live), PNG_SIGNATURE).unwrap();
        remove_stale(dir.path(), ".affine.png.", ".tmp", &[PNG_SIGNATURE]);
        assert!(!at(".affine.png.AAAAAA.tmp").exists());
        assert!(!at(".affine.png.BBBBBB.tmp").exists());
        assert!(at(".affine.png.XYZ789.tmp").exists());
        assert!(at(".affine.png.ABC123.tmp/inside").exists());
        assert!(at(".affine.png.CCCCCC.tmp").exists());
        if Path::new("/proc/self").exists() {
            assert!(!at(&format!(".affine.png.{gone}-DDDDDD.tmp")).exists());
        }
        assert!(at(&live).exists());
    }

    /// A temporary gets the permissions any new file gets here (the
    /// umask's), not tempfile's 0600.
    #[cfg(unix)]
    #[test]
    fn a_temporary_follows_the_umask() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let plain = dir.path().join("plain");
        std::fs::File::create(&plain).unwrap();
        let tmp = temporary_in(dir.path(), ".x.", ".tmp").unwrap();
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(tmp.path()), mode(&plain));
    }
}
