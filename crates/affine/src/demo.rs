//! What `cargo run -p affine` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{LABELS, Seen, render, render_seen};
use scenes::comparison::UvComparison;
use scenes::{Memory, Offer, SceneName};

/// Its one line of `--help`.
const ABOUT: &str = "The tilted checkerboard: u, v affine in window coordinates (wrong) or in object coordinates (correct)";

/// What `cargo run -p affine` offers.
const OFFER: Offer = Offer::new("affine", ABOUT, &[SceneName::Quad], Memory::new(21, 26));

/// What `cargo run -p affine` draws: [`render`]'s panels, coloured as
/// `SCENES.md` says.
pub const COMPARISON: UvComparison =
    UvComparison::new(OFFER, render, "quad", LABELS).inspected(&crate::inspect::INSPECTOR);
