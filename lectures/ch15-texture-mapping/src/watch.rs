//! `cargo run -p ch15 -- exercises --watch`: the list again each time a
//! student file is saved (rustlings' watch mode). Only the saved crate is
//! judged again; editors' swap and backup files (`.exercise.rs.swp`,
//! `exercise.rs~`, `4913`) are not `exercise.rs` and are ignored; events
//! that arrive within 300 ms are one save, and a file whose text is what
//! was judged last (opened, touched, or read by the compiler) is not
//! judged again. Under the table stands what went wrong with each written
//! exercise that does not pass (the judge's report, the compiler's first
//! error, a crash or a time-out); a time-out stops that test, not the
//! watching. Where file events do not arrive
//! (a network file system, a container), Enter judges every crate again.
//! Ctrl-C stops it.

use crate::exercises::{chosen, passing, report, reward, statuses};
use notify_debouncer_mini::notify::RecursiveMode;
use notify_debouncer_mini::{DebounceEventResult, new_debouncer};
use std::path::Path;
use std::sync::mpsc;
use std::time::Duration;

/// What wakes the watcher.
enum Wake {
    /// A crate's student file was saved.
    Saved(&'static str),
    /// Enter: judge every crate again.
    Again,
    /// Ctrl-C.
    Stop,
}

/// The crate whose student file `path` is, among `crates`.
fn student_crate(path: &Path, crates: &[&'static str]) -> Option<&'static str> {
    let name = path.file_name()?;
    crates.iter().copied().find(|c| {
        crate::exercises::student_paths(c)
            .iter()
            .any(|p| Path::new(p).file_name() == Some(name) && path.ends_with(p))
    })
}

/// Watches the student files of the crates in `filter` (every crate when
/// empty) until Ctrl-C.
pub fn watch(root: &Path, filter: &[String], limit: Duration) -> Result<(), String> {
    let crates = chosen(filter)?;
    let (tx, rx) = mpsc::channel();
    let stop = tx.clone();
    ctrlc::set_handler(move || {
        let _ = stop.send(Wake::Stop);
    })
    .map_err(|e| format!("cannot catch Ctrl-C: {e}"))?;
    let again = tx.clone();
    std::thread::spawn(move || {
        for line in std::io::stdin().lines() {
            if line.is_err() || again.send(Wake::Again).is_err() {
                break;
            }
        }
    });
    let saved = tx.clone();
    let watched = crates.clone();
    let debouncer = new_debouncer(
        Duration::from_millis(300),
        move |res: DebounceEventResult| {
            for event in res.unwrap_or_default() {
                if let Some(c) = student_crate(&event.path, &watched) {
                    let _ = saved.send(Wake::Saved(c));
                }
            }
        },
    );
    let _debouncer = match debouncer {
        Ok(mut d) => {
            let mut folders: Vec<std::path::PathBuf> = crates
                .iter()
                .flat_map(|c| crate::exercises::student_files(root, c))
                .filter_map(|f| f.parent().map(Path::to_path_buf))
                .collect();
            folders.dedup();
            for folder in folders {
                d.watcher()
                    .watch(&folder, RecursiveMode::NonRecursive)
                    .map_err(|e| format!("cannot watch {}: {e}", folder.display()))?;
            }
            Some(d)
        }
        Err(e) => {
            say!("(no file events here: {e}; press Enter to judge again)");
            None
        }
    };
    // Only a regular file is read (a FIFO would block), and not past 1 MiB.
    let text = |c: &str| {
        let mut all = String::new();
        for file in crate::exercises::student_files(root, c) {
            let regular = std::fs::metadata(&file).is_ok_and(|m| m.is_file() && m.len() <= 1 << 20);
            all += &regular
                .then(|| std::fs::read_to_string(&file).ok())
                .flatten()?;
        }
        Some(all)
    };
    let mut judged: Vec<(&'static str, Option<String>)> =
        crates.iter().map(|&c| (c, text(c))).collect();
    let mut all = statuses(root, &crates, limit)?;
    report(&crates, &all);
    say!();
    say!("{}", watching(&crates));
    loop {
        let mut again: Vec<&'static str> = Vec::new();
        let mut everything = false;
        // The first wake, then whatever arrived while the last run ran.
        let first = rx.recv().map_err(|e| e.to_string())?;
        for wake in std::iter::once(first).chain(rx.try_iter()) {
            match wake {
                Wake::Stop => {
                    say!("stopped watching");
                    return Ok(());
                }
                Wake::Again => {
                    everything = true;
                    again = crates.clone();
                }
                Wake::Saved(c) if !again.contains(&c) => again.push(c),
                Wake::Saved(_) => {}
            }
        }
        for (c, last) in judged.iter_mut() {
            if !again.contains(c) {
                continue; // its own save, if any, is still on its way
            }
            let now = text(c);
            if *last == now && !everything {
                again.retain(|k| k != c);
            }
            *last = now;
        }
        if again.is_empty() {
            continue;
        }
        say!();
        say!("---- judging {} again ----", again.join(", "));
        let fresh = statuses(root, &again, limit)?;
        if rx.try_iter().any(|w| matches!(w, Wake::Stop)) {
            say!("stopped watching");
            return Ok(());
        }
        let before = passing(&crates, &all);
        all.retain(|r| !again.contains(&r.exercise.krate));
        all.extend(fresh);
        all.sort_by_key(|r| {
            let ex = r.exercise;
            (crates.iter().position(|k| *k == ex.krate), ex.number)
        });
        report(&crates, &all);
        let newly: Vec<&str> = passing(&again, &all)
            .into_iter()
            .filter(|c| !before.contains(c))
            .collect();
        reward(root, &newly, &all);
        say!();
        say!("{}", watching(&crates));
    }
}

fn watching(crates: &[&str]) -> String {
    format!(
        "watching {}: save to judge again, Enter for all, Ctrl-C to stop",
        crates
            .iter()
            .map(|c| match *c {
                "opengl" => "lectures/opengl/exercise/*".to_string(),
                c => format!("crates/{c}/src/exercise.rs"),
            })
            .collect::<Vec<_>>()
            .join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_student_file_wakes_its_crate() {
        let crates = ["rational", "clipping"];
        let at = |p: &str| student_crate(Path::new(p), &crates);
        assert_eq!(at("/w/crates/rational/src/exercise.rs"), Some("rational"));
        assert_eq!(at("/w/crates/rational/src/.exercise.rs.swp"), None);
        assert_eq!(at("/w/crates/rational/src/exercise.rs~"), None);
        assert_eq!(at("/w/crates/rational/src/4913"), None);
        assert_eq!(at("/w/crates/rational/src/perspective.rs"), None);
        assert_eq!(at("/w/crates/affine/src/exercise.rs"), None);
        assert_eq!(at("/w/crates/rational/tests/exercise.rs"), None);
        let shaders = ["opengl"];
        let at = |p: &str| student_crate(Path::new(p), &shaders);
        assert_eq!(
            at("/w/lectures/opengl/exercise/3-mirror.frag"),
            Some("opengl")
        );
        assert_eq!(at("/w/lectures/opengl/exercise/.exercise.rs.x.tmp"), None);
        assert_eq!(at("/w/lectures/opengl/shaders/mirror.frag"), None);
    }
}
