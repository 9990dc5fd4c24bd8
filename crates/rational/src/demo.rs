//! What `cargo run -p rational` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{LABELS, Seen, fill, render, render_seen};
use scenes::comparison::UvComparison;
use scenes::{Memory, Offer, SceneName};

const ABOUT: &str =
    "The tilted checkerboard: noperspective (wrong) or smooth, v = (v/w)/(1/w) (correct)";

/// What `cargo run -p rational` offers.
const OFFER: Offer = Offer::new("rational", ABOUT, &[SceneName::Quad], Memory::new(21, 26));

/// What `cargo run -p rational` draws: [`render`]'s panels, coloured as
/// `SCENES.md` says.
pub const COMPARISON: UvComparison =
    UvComparison::new(OFFER, render, "quad, as OpenGL draws it", LABELS)
        .inspected(&crate::inspect::INSPECTOR);
