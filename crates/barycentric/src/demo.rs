//! What `cargo run -p barycentric` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{LABELS, Seen, render, render_seen};
use scenes::comparison::UvComparison;
use scenes::{Memory, Offer, SceneName};

/// Its one line of `--help`.
const ABOUT: &str = "The tilted checkerboard through the rasterizer: window weights (wrong) or 3D barycentric coordinates (correct)";

/// What `cargo run -p barycentric` offers.
const OFFER: Offer = Offer::new(
    "barycentric",
    ABOUT,
    &[SceneName::Quad],
    Memory::new(21, 26),
);

/// What `cargo run -p barycentric` draws: [`render`]'s panels, coloured as
/// `SCENES.md` says.
pub const COMPARISON: UvComparison =
    UvComparison::new(OFFER, render, "quad through the rasterizer", LABELS)
        .inspected(&crate::inspect::INSPECTOR);
