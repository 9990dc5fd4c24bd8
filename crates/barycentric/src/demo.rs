//! What `cargo run -p barycentric` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{LABELS, Seen, render, render_seen};
use scenes::comparison::UvComparison;
use scenes::{Memory, Offer, SceneName};

/// What `cargo run -p barycentric` draws: [`render`]'s panels, coloured as
/// `SCENES.md` says.
pub const COMPARISON: UvComparison = UvComparison {
    offer: Offer {
        binary: "barycentric",
        about: "The tilted checkerboard through the rasterizer: window weights (wrong) or 3D barycentric coordinates (correct)",
        scenes: &[SceneName::Quad],
        memory: Memory {
            panel: 21,
            figure: 26,
        },
        inspects: true,
    },
    render,
    what: "quad through the rasterizer",
    labels: LABELS,
    before: None,
    inspect: Some(&crate::inspect::INSPECTOR),
};
