//! The viewer's command line: the flags of `SCENES.md` (read by the same
//! parser as every comparison binary) for the first view, plus the
//! viewer's own `--panel` values and `--filter`.

use crate::state::{DEFAULT_SIZE, Filter, Panel, State};
use command as cli;
use command::CliError;
use scenes::{Offer, SceneName};

/// What the viewer offers to the shared parser: every scene.
pub const OFFER: Offer = Offer {
    binary: "viewer",
    about: "The lecture's scenes live in a window",
    scenes: &SceneName::ALL,
    memory: scenes::Memory {
        panel: VIEW_BYTES_PER_PIXEL,
        figure: VIEW_BYTES_PER_PIXEL,
    },
    inspects: false,
};

/// The viewer's peak memory, bytes a pixel of its window, over every
/// scene, view and filter (measured at 1024 and 2048 pixels a side,
/// textures included: bumps' heat map is the most, 66-69 at 2048 and 3072, rounded up).
pub const VIEW_BYTES_PER_PIXEL: u32 = 72;

/// The viewer's own part of `--help`.
pub const HELP: &str = "\
viewer: the lecture's scenes live in a window, drawn through the workspace's pipeline

Usage: viewer [FLAGS]

The viewer's own flags:
      --panel <PANEL>    affine, correct, split (or both) or difference [default: correct]
      --filter <FILTER>  nearest, bilinear or mipmapped [default: nearest]

Every flag of SCENES.md sets the first view (--scene, --tilt, --fov, ...);
--width and --height set the window [default: 1024 x 768]. In the window,
H shows the keys.

The flags of SCENES.md:
";

/// Reads the viewer's arguments (without the program name) into its first state.
pub fn parse<S: AsRef<str>>(args: &[S]) -> Result<State, CliError> {
    let mut panel = None;
    let mut filter = None;
    let mut rest: Vec<String> = Vec::new();
    let mut sized = false;
    let mut args = args.iter().map(AsRef::as_ref);
    while let Some(arg) = args.next() {
        let (name, inline) = match arg.split_once('=') {
            Some((n, v)) => (n, Some(v.to_string())),
            None => (arg, None),
        };
        if matches!(name, "--panel" | "--filter") {
            let value = match inline {
                Some(v) => v,
                None => args
                    .next()
                    .map(str::to_string)
                    .ok_or_else(|| invalid(format!("{name} needs a value")))?,
            };
            if name == "--panel" {
                panel = Some(panel_named(&value)?);
            } else {
                filter = Some(filter_named(&value)?);
            }
            continue;
        }
        match name {
            "--help" | "-h" => return Err(help()),
            "--out" => {
                return Err(invalid(
                    "--out: the viewer saves with the S key, under out/viewer/".into(),
                ));
            }
            "--width" | "--height" => sized = true,
            _ => {}
        }
        rest.push(arg.to_string());
    }
    if !sized {
        let (w, h) = DEFAULT_SIZE;
        rest.extend(["--width".into(), w.to_string()]);
        rest.extend(["--height".into(), h.to_string()]);
    }
    let request = cli::parse(&OFFER, rest)?;
    let mut state = State {
        panel: panel.unwrap_or(Panel::Correct),
        filter: filter.unwrap_or(Filter::Nearest),
        ..State::default()
    };
    let (width, height) = request.view.size();
    state.resize(width, height);
    state.show(request.view);
    if !state.filters().contains(&state.filter) {
        return Err(invalid(format!(
            "--filter {}: the {} scene offers {}",
            crate::state::name_of_filter(state.filter),
            crate::state::name_of_scene(state.scene),
            state
                .filters()
                .iter()
                .map(|f| crate::state::name_of_filter(*f))
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    Ok(state)
}

fn invalid(message: String) -> CliError {
    CliError::Invalid(format!("viewer: {message}"))
}

fn help() -> CliError {
    let shared = match cli::parse(&OFFER, ["--help"]) {
        Err(CliError::Help(text)) => text,
        _ => String::new(),
    };
    let options = shared
        .split_once("Options:")
        .map_or(shared.as_str(), |(_, o)| o);
    CliError::Help(format!("{HELP}{options}"))
}

fn panel_named(value: &str) -> Result<Panel, CliError> {
    match value {
        "affine" => Ok(Panel::Affine),
        "correct" => Ok(Panel::Correct),
        "split" | "both" => Ok(Panel::Split),
        "difference" => Ok(Panel::Difference),
        _ => Err(invalid(format!(
            "--panel {value}: expected affine, correct, split or difference"
        ))),
    }
}

fn filter_named(value: &str) -> Result<Filter, CliError> {
    match value {
        "nearest" => Ok(Filter::Nearest),
        "bilinear" => Ok(Filter::Bilinear),
        "mipmapped" => Ok(Filter::Mipmapped),
        _ => Err(invalid(format!(
            "--filter {value}: expected nearest, bilinear or mipmapped"
        ))),
    }
}
