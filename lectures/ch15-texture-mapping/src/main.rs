//! `cargo run --release -p ch15`: every figure of the lecture, in slide order.
//!
//! *Floor: top. Draws the figures through each crate's `demo::COMPARISON` and its plots; runs the exercises.*
//!
//! ```text
//! cargo run --release -p ch15                  # all figures, under out/ch15/
//! cargo run --release -p ch15 -- doc-figures   # the figures the README and the docs embed
//! cargo run -p ch15 -- exercises                # every exercise, its status, and the next one
//! cargo run -p ch15 -- exercises rational --json  # one crate's, as JSON
//! cargo run -p ch15 -- exercises --watch          # again each time a student file is saved
//! cargo run -p ch15 -- hint rational 3            # a hint, one level more each time
//! cargo run -p ch15 -- compare rational           # your picture against the reference's
//! cargo run -p ch15 -- reset rational 3           # exercise 3 as it came (yours kept under out/backups/)
//! ```

/// `println!` that does not panic when the reader has gone (`... | head`).
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

mod animation;
mod compare;
mod exercises;
mod figures;
mod filtering;
mod harness;
mod hints;
mod history;
mod manifest;
mod plots;
mod reset;
mod scanline;
mod slides;
mod state;
mod varyings;
mod watch;

use clap::{Parser, Subcommand};
use std::path::Path;
use std::process::ExitCode;
use std::time::Duration;

#[derive(Parser)]
#[command(
    name = "ch15",
    about = "Chapter 15, texture mapping: the lecture's figures"
)]
struct Args {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Write every figure under out/ch15/ (the default)
    Figures {
        /// A picture (PNG or JPEG) for the quad and the floor in place of the checkerboard
        #[arg(long)]
        texture: Option<std::path::PathBuf>,
    },
    /// Rewrite the small figures committed for the README and the crate docs
    DocFigures,
    /// List every exercise with its status (runs each crate's tests on your files)
    Exercises {
        /// Only these crates (all of them when none is named)
        crates: Vec<String>,
        /// An array of {"crate", "number", "function", "status", "report"}, for grading
        #[arg(long, conflicts_with = "watch")]
        json: bool,
        /// Judge a crate again each time its student file is saved (Ctrl-C stops)
        #[arg(long)]
        watch: bool,
        /// Seconds one exercise's test may run, after the build, before it is stopped as timed out
        #[arg(long, value_name = "SECONDS", default_value_t = exercises::TIME_LIMIT.as_secs_f64(), value_parser = seconds)]
        time_limit: f64,
    },
    /// A hint for one exercise, one level more each time it is asked (no exercise named: the first unfinished one)
    Hint {
        /// The crate, e.g. `rational` (none: the first crate with an unfinished exercise)
        #[arg(value_name = "CRATE")]
        krate: Option<String>,
        /// The exercise's number (none: the crate's first unfinished exercise)
        number: Option<u32>,
        /// This level (1 to 3) instead of the next one
        #[arg(long)]
        level: Option<u32>,
    },
    /// Put a student file back as it came (git's copy), or one exercise of it; yours is kept under out/backups/
    Reset {
        /// The crate, e.g. `rational`
        #[arg(value_name = "CRATE")]
        krate: String,
        /// Only this exercise (the whole file when none is named)
        number: Option<u32>,
    },
    /// Draw a crate's comparison with your code and with the reference, and count the pixels that differ
    Compare {
        /// The crate, e.g. `rational`
        #[arg(value_name = "CRATE")]
        krate: String,
    },
    /// Write one figure, by its number (e.g. `figure 03`)
    Figure {
        /// The figure's number, as in out/ch15/NN-....png
        number: String,
        /// A picture (PNG or JPEG) for the quad and the floor in place of the checkerboard
        #[arg(long)]
        texture: Option<std::path::PathBuf>,
    },
}

/// `--texture PATH`, read once first: a picture that cannot be read is
/// refused before anything is drawn.
fn take_texture(texture: Option<std::path::PathBuf>) -> Result<(), String> {
    if let Some(path) = texture {
        canvas::read_texture(&path, "texture")?;
        let _ = figures::TEXTURE.set(path);
    }
    Ok(())
}

/// A time limit in seconds: a positive number, at most a day.
fn seconds(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(s) if s > 0.0 && s <= 86_400.0 => Ok(s),
        _ => Err(format!("`{text}` is not a number of seconds in (0, 86400]")),
    }
}

/// clap's error in one line: its first line, and the lines under it that
/// name what it is about (the missing arguments), without `error: ` and
/// the usage.
fn one_line(text: &str) -> String {
    let mut lines = text.lines();
    let first = lines
        .next()
        .unwrap_or("bad arguments")
        .trim_start_matches("error: ");
    let named: Vec<&str> = lines
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .collect();
    if named.is_empty() {
        first.to_string()
    } else {
        format!("{} {}", first, named.join(" "))
    }
}

/// The workspace's root, where the crates' student files are.
const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn main() -> ExitCode {
    let args = match Args::try_parse() {
        Ok(a) => a,
        Err(e) if !e.use_stderr() => {
            print!("{e}");
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("ch15: {}", one_line(&e.to_string()));
            return ExitCode::from(2);
        }
    };
    // `CH15_ROOT`: another workspace's student files (the runner's own tests).
    let root =
        std::env::var_os("CH15_ROOT").map_or_else(|| Path::new(ROOT).to_path_buf(), Into::into);
    let command = args.command.unwrap_or(Command::Figures { texture: None });
    if matches!(
        command,
        Command::Figures { .. } | Command::Figure { .. } | Command::DocFigures
    ) {
        // Stopped half-way, a run leaves none of its temporaries (the
        // watch mode sets its own handler).
        command::remove_unfinished_on_signal();
    }
    let result = match command {
        Command::Figures { texture } => {
            take_texture(texture).and_then(|()| figures::write_all(Path::new("out/ch15")))
        }
        Command::Figure { number, texture } => {
            take_texture(texture).and_then(|()| figures::write_one(Path::new("out/ch15"), &number))
        }
        Command::DocFigures => figures::write_doc_figures(Path::new(ROOT)),
        Command::Hint {
            krate,
            number,
            level,
        } => hints::next(&root, krate, number).and_then(|(krate, number)| {
            hints::show(&krate, number, level, &root.join("out/hints-seen.txt"))
        }),
        Command::Compare { krate } => compare::compare(&root, &krate),
        Command::Reset { krate, number } => reset::reset(&root, &krate, number),
        Command::Exercises {
            crates,
            watch: true,
            time_limit,
            ..
        } => watch::watch(&root, &crates, Duration::from_secs_f64(time_limit)),
        Command::Exercises {
            crates,
            json,
            time_limit,
            ..
        } => match exercises::run(&root, &crates, json, Duration::from_secs_f64(time_limit)) {
            Ok(true) => Ok(()),
            Ok(false) => return ExitCode::from(1), // like a failing test run
            Err(e) => Err(e),
        },
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("ch15: {e}");
            ExitCode::from(2)
        }
    }
}
