//! `s`: the picture saved as a PNG under `out/viewer/`, and the command
//! lines that draw it again printed in the terminal.

use crate::state::shell_line;
use crate::{Assets, State, frame};
use std::path::{Path, PathBuf};

macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

/// Saves the picture under `out/viewer/` and prints the command lines that
/// draw it again; returns the line for the overlay.
pub fn save(state: &State, assets: &Assets) -> String {
    let saved = frame::picture(state, assets).and_then(|picture| {
        let path = free_path(Path::new("out/viewer"))?;
        picture.save(&path).map_err(|e| e.to_string())?;
        Ok(path)
    });
    match saved {
        Ok(path) => {
            say!("saved {}", path.display());
            let viewer = shell_line("cargo run --release -p viewer --", &state.viewer_args());
            say!("  this view:   {viewer}");
            match state.drawn_by_args() {
                Some((binary, args)) => {
                    let command = format!("cargo run -p {binary} --");
                    say!("  same pixels: {}", shell_line(&command, &args));
                }
                None => say!(
                    "  (no comparison binary draws this panel or filter: only the viewer's line above)"
                ),
            }
            format!("saved {} (commands in the terminal)", path.display())
        }
        Err(e) => {
            eprintln!("viewer: {e}");
            format!("not saved: {e}")
        }
    }
}

/// The first `view-NNN.png` under `dir` that does not exist yet (made if missing).
pub fn free_path(dir: &Path) -> Result<PathBuf, String> {
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("cannot create {}: {e}", canvas::quoted(dir)))?;
    (1..10_000)
        .map(|n| dir.join(format!("view-{n:03}.png")))
        .find(|p| !p.exists())
        .ok_or_else(|| format!("{} is full", dir.display()))
}
