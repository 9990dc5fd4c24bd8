//! # command: the command line every comparison binary shares
//!
//! Support, top floor: the concept crates' binaries, `ch15` and the viewer
//! use it; no concept *library* does (a concept crate lists it for its
//! `main.rs` alone, and its tests for `check`).
//!
//! - [`parse`] reads `SCENES.md`'s flag table against a binary's
//!   [`Offer`](scenes::Offer) and gives a [`Request`]: the
//!   [`View`](scenes::View) to draw, the panel, the file; [`args`] is
//!   its inverse, a view's flags written out (tested as a round trip);
//! - [`run`] is a comparison binary's whole `main`: parse, draw through
//!   the crate's [`Comparison`], write, or say why not in one line with
//!   exit status 2 (stopped by a signal, it removes its unfinished file
//!   and exits with 130);
//! - `check` (feature `testing`) is what every binary's tests assert
//!   of it, run as a student runs it.
//!
//! A concept crate's `main.rs` is therefore one line,
//! `command::run(&crate::demo::COMPARISON)`.

mod args;
mod budget;
#[cfg(feature = "testing")]
pub mod check;
mod flags;
mod grammar;
mod output;
mod request;

pub use args::args;
pub use budget::{INPUT_BYTES, MAX_REQUEST_BYTES};
pub use flags::{CliError, parse, parse_or_exit};
pub use grammar::Panel;
pub use output::{fail, write};
pub use request::{MAX_CHECKS, MAX_SIZE, Request};
use scenes::Comparison;
use std::process::ExitCode;

/// A comparison binary's `main`: the request the process's arguments make
/// for `comparison`'s offer, its panel or figure drawn, the PNG written
/// and its path printed; on any error one line and exit status 2.
pub fn run(comparison: &dyn Comparison) -> ExitCode {
    remove_unfinished_on_signal();
    let offer = comparison.offer();
    let request = parse_or_exit(&offer);
    if let Some(at) = request.inspect {
        return inspect(comparison, &request, at);
    }
    write(&offer, &request, draw(comparison, &request))
}

/// `--inspect X,Y`: the comparison's inspector printed, or one line and
/// exit status 2 where it has none.
fn inspect(comparison: &dyn Comparison, request: &Request, at: (u32, u32)) -> ExitCode {
    let binary = comparison.offer().binary;
    match comparison.inspect(&request.view, at) {
        Some(Ok(inspection)) => {
            use std::io::Write;
            let text = if request.json {
                inspection.json() + "\n"
            } else {
                inspection.text()
            };
            let _ = write!(std::io::stdout(), "{text}");
            ExitCode::SUCCESS
        }
        Some(Err(e)) => fail(binary, e),
        None => fail(
            binary,
            "--inspect: this binary has no pixel inspector yet (cargo run -p pipeline -- --inspect X,Y has)",
        ),
    }
}

/// What `request` asks of `comparison`: one raw panel, or the figure.
pub fn draw(
    comparison: &dyn Comparison,
    request: &Request,
) -> Result<canvas::Picture, scenes::DrawError> {
    match request.panel.interpolation() {
        Some(interpolation) => comparison.panel(&request.view, interpolation),
        None => comparison.figure(&request.view),
    }
}

/// On Ctrl-C, SIGTERM or SIGHUP: the file being written is removed
/// ([`canvas::unfinished`]), then the program exits with status 130.
pub fn remove_unfinished_on_signal() {
    // Err only if a handler is set already: that one is in charge.
    let _ = ctrlc::set_handler(|| {
        canvas::unfinished::remove_unfinished();
        std::process::exit(130);
    });
}
