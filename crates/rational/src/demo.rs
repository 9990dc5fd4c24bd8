//! What `cargo run -p rational` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{LABELS, Seen, fill, render, render_seen};
use scenes::comparison::UvComparison;
use scenes::{Memory, Offer, SceneName};

/// What `cargo run -p rational` draws: [`render`]'s panels, coloured as
/// `SCENES.md` says.
pub const COMPARISON: UvComparison = UvComparison {
    offer: Offer {
        binary: "rational",
        about: "The tilted checkerboard: noperspective (wrong) or smooth, v = (v/w)/(1/w) (correct)",
        scenes: &[SceneName::Quad],
        memory: Memory {
            panel: 21,
            figure: 26,
        },
        inspects: true,
    },
    render,
    what: "quad, as OpenGL draws it",
    labels: LABELS,
    before: None,
    inspect: Some(&crate::inspect::INSPECTOR),
};
