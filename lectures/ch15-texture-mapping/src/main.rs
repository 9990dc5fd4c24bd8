//! # Chapter 15, texture mapping: the lecture's table of contents
//!
//! *Floor: top. Draws the figures through each crate's `demo::COMPARISON` and its plots; runs the exercises.*
//!
//! Texture coordinates glued to a triangle's vertices must be filled in
//! as functions affine in object coordinates; filled in linearly across
//! the window they bend (left), and OpenGL gets them right (right) by
//! interpolating `v/w` and `1/w` in the window and dividing.
//!
#![doc = include_str!("../../../crates/affine/doc/figure.md")]
//!
//! Read the slides with this table: each row's crate holds the notes
//! (the formula, its derivation, its figure), `cargo run --release -p ch15`
//! writes the figures under `out/ch15/` (`index.html` shows them in order),
//! and `cargo run -p ch15 -- exercises` judges the exercises.
//!
//! | slides | the idea | notes | figures | exercises |
//! | --- | --- | --- | --- | --- |
//! | 4-6 | a texture glued to triangles by texture coordinates; the texel as colour or as diffuse colour | [`scenes`] | 01 | |
//! | 7-9 | texture coordinates interpolated in the window (bent) and on the surface (foreshortened) | [`affine`] | 02-04 | rational 1 `noperspective` |
//! | 10-15 | affine functions `v = a x + b y + c`, fixed by three values; incremental evaluation; in 3D | [`affine`] | 05, 07 | affine 1 `interpolant_2d`, 2 `eval_row`, 3 `interpolant_3d` |
//! | 12-17 | barycentric coordinates, the three affine functions that are 1 at one vertex; the rasterizer | [`barycentric`] | 06 | barycentric 1 `barycentric_functions`, 2 `is_top_left`, 3 `barycentric_3d` |
//! | 16-18 | every varying (colours, even positions) affine in object or eye coordinates | [`affine`] | 08 | |
//! | 19-23 | `v/w` and `1/w` are affine in window coordinates | [`rational`] | 09-10 | rational 4 `window_fraction` |
//! | 24 | clipping in clip space, before the divide | [`clipping`] | 14 | clipping 1 `signed_distance`, 2 `intersect`, 3 `clip_against` |
//! | 24-30 | OpenGL's stages: internal variables, divide, viewport, rasterizer, depth test, the divide per pixel | [`rational`], [`pipeline`], [`opengl`] | 11-13, 15-18 | rational 2 `internal`, 3 `smooth`; opengl 1 `perspective_by_hand` (GLSL) |
//! | 32-33 | normal maps, `n = 2 rgb - 1` | [`normals`], [`opengl`] | 19-20 | normals 1 `encode`, 2 `decode`, 3 `tangent_frame`; opengl 2 `normal_map` (GLSL) |
//! | 34-36 | environment maps from a mirrored ball, the camera removed | [`reflection`] | 21 | reflection 1 `bounce` |
//! | 37-39 | cube maps looked up with a direction | [`cubemap`] | 22-23 | cubemap 1 `face`, 2 `face_coordinates` |
//! | 40-43 | the mirror `B(w) = 2 (w · n) n - w`, the frame change `V⁻¹`, glass | [`reflection`], [`opengl`] | 24-27 | reflection 2 `refract`; opengl 3 `mirror`, 4 `glass` (GLSL) |
//!
//! The commands:
//!
//! ```text
//! cargo run --release -p ch15                  # all figures, under out/ch15/
//! cargo run --release -p ch15 -- figure 16     # one of them
//! cargo run --release -p ch15 -- doc-figures   # the figures the README and the docs embed
//! cargo run -p ch15 -- exercises                # every exercise, its status, and the next one
//! cargo run -p ch15 -- exercises rational --json  # one crate's, as JSON
//! cargo run -p ch15 -- exercises --watch          # again each time a student file is saved
//! cargo run -p ch15 -- hint rational 3            # a hint, one level more each time
//! cargo run -p ch15 -- compare rational           # your picture against the reference's
//! cargo run -p ch15 -- reset rational 3           # exercise 3 as it came (yours kept under out/backups/)
//! cargo run -p ch15 -- notes                      # these notes, built in order, opened
//! cargo run -p opengl -- --scene floor            # a scene drawn by OpenGL from the lecture's GLSL
//! ```
//!
//! The notes of the lecture, section by section (the package's README):
//!
#![doc = include_str!("../README.md")]

/// `println!` that does not panic when the reader has gone (`... | head`).
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

mod animation;
mod applications;
mod catalogue;
mod compare;
mod exercises;
mod figures;
mod filtering;
mod harness;
mod hints;
mod history;
mod manifest;
mod notes;
mod planes;
mod plots;
mod registry;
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
    /// Build the notes (cargo doc, crate after crate so every link resolves) and open them here
    Notes {
        /// Only build them and print where this page is
        #[arg(long)]
        no_open: bool,
    },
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
        Command::Notes { no_open } => notes::build(Path::new(ROOT), !no_open),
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
