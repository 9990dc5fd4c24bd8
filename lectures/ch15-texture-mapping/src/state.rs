//! `ch15`'s own small files (the hints seen, the figures' manifest): read
//! without following a link or blocking on a special file, at most
//! [`MAX_STATE_BYTES`]; written by an atomic replace in the same folder,
//! which replaces a link planted there, never what it points at. A file
//! that cannot be read so is the caller's warning, never a stop.

use std::io::{Read, Write};
use std::path::Path;

/// The most a state file may hold: far more than any run writes.
pub const MAX_STATE_BYTES: u64 = 64 * 1024;

/// The text of the state file at `path`: `Ok(None)` if there is none,
/// `Err` (a reason, to follow the file's name) if it is a link, not a
/// regular file, larger than [`MAX_STATE_BYTES`] or not UTF-8.
pub fn read(path: &Path) -> Result<Option<String>, String> {
    let meta = match std::fs::symlink_metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e.to_string()),
    };
    if meta.file_type().is_symlink() {
        return Err("it is a link, which is not followed".into());
    }
    if !meta.is_file() {
        return Err("it is not a regular file".into());
    }
    let too_large = || format!("it is larger than {} KiB", MAX_STATE_BYTES >> 10);
    if meta.len() > MAX_STATE_BYTES {
        return Err(too_large());
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_STATE_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > MAX_STATE_BYTES {
        return Err(too_large());
    }
    String::from_utf8(bytes)
        .map(Some)
        .map_err(|_| "it is not UTF-8 text".into())
}

/// Writes `text` as the state file at `path`: a temporary in the same
/// folder, then renamed over `path` (a link there is replaced, not
/// followed); `path` is then either as it was or the whole new text. The
/// file follows the umask, as any other tool's.
pub fn write(path: &Path, text: &str) -> Result<(), String> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if std::fs::symlink_metadata(path).is_ok_and(|m| m.is_dir()) {
        return Err("it is a folder".into());
    }
    let mut tmp =
        canvas::unfinished::temporary_in(dir, ".ch15-state.", ".tmp").map_err(|e| e.to_string())?;
    tmp.write_all(text.as_bytes()).map_err(|e| e.to_string())?;
    tmp.persist(path).map_err(|e| e.error.to_string())?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn links_folders_fifos_and_large_files_are_not_read() {
        let dir = tempfile::tempdir().unwrap();
        let at = |n: &str| dir.path().join(n);
        assert_eq!(read(&at("none")).unwrap(), None);
        std::fs::write(at("ok"), "affine 1 2\n").unwrap();
        assert_eq!(read(&at("ok")).unwrap().as_deref(), Some("affine 1 2\n"));
        std::fs::create_dir(at("folder")).unwrap();
        assert!(
            read(&at("folder"))
                .unwrap_err()
                .contains("not a regular file")
        );
        let big = std::fs::File::create(at("sparse")).unwrap();
        big.set_len(600 << 20).unwrap();
        assert!(
            read(&at("sparse"))
                .unwrap_err()
                .contains("larger than 64 KiB")
        );
        std::fs::write(at("latin1"), b"\xff\xfe").unwrap();
        assert!(read(&at("latin1")).unwrap_err().contains("UTF-8"));
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(at("ok"), at("link")).unwrap();
            assert!(read(&at("link")).unwrap_err().contains("link"));
            let fifo = std::process::Command::new("mkfifo")
                .arg(at("fifo"))
                .status();
            if fifo.is_ok_and(|s| s.success()) {
                assert!(
                    read(&at("fifo"))
                        .unwrap_err()
                        .contains("not a regular file")
                );
            }
        }
    }

    #[test]
    fn writing_replaces_a_link_and_never_writes_through_it() {
        let dir = tempfile::tempdir().unwrap();
        let elsewhere = dir.path().join("elsewhere.png");
        std::fs::write(&elsewhere, b"a picture").unwrap();
        let state = dir.path().join("seen.txt");
        #[cfg(unix)]
        std::os::unix::fs::symlink(&elsewhere, &state).unwrap();
        write(&state, "affine 1 1\n").unwrap();
        assert_eq!(std::fs::read(&elsewhere).unwrap(), b"a picture");
        assert_eq!(std::fs::read_to_string(&state).unwrap(), "affine 1 1\n");
        assert!(
            !std::fs::symlink_metadata(&state)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        std::fs::create_dir(dir.path().join("folder")).unwrap();
        assert!(write(&dir.path().join("folder"), "x").is_err());
    }
}
