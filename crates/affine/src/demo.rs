//! What `cargo run -p affine` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{LABELS, Seen, render, render_seen};
use scenes::comparison::UvComparison;
use scenes::{Memory, Offer, SceneName};

/// What `cargo run -p affine` draws: [`render`]'s panels, coloured as
/// `SCENES.md` says.
pub const COMPARISON: UvComparison = UvComparison {
    offer: Offer {
        binary: "affine",
        about: "The tilted checkerboard: u, v affine in window coordinates (wrong) or in object coordinates (correct)",
        scenes: &[SceneName::Quad],
        memory: Memory {
            panel: 21,
            figure: 26,
        },
        inspects: true,
    },
    render,
    what: "quad",
    labels: LABELS,
    before: None,
    inspect: Some(&crate::inspect::INSPECTOR),
};
