//! What `cargo run -p clipping` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{
    LABELS, Seen, clip_triangles, divided_before_clipping, render, render_seen, window,
};
use canvas::Raster;
use scenes::Scene;
use scenes::comparison::{Shading, UvComparison};
use scenes::{Memory, Offer, SceneName};

/// What `cargo run -p clipping` draws: [`render`]'s panels, coloured as
/// `SCENES.md` says.
pub const COMPARISON: UvComparison = UvComparison {
    offer: Offer {
        binary: "clipping",
        about: "The floor that runs behind the eye: clipped in clip space before the divide",
        scenes: &[SceneName::Floor],
        memory: Memory {
            panel: 21,
            figure: 35,
        },
        inspects: true,
    },
    render,
    what: "clip space, then the divide",
    labels: LABELS,
    before: Some(divided_first),
    inspect: Some(&crate::inspect::INSPECTOR),
};

/// The figure's first panel: the floor divided before clipping (wrong).
fn divided_first(scene: &Scene, shading: &Shading) -> Vec<(&'static str, Raster<[u8; 3]>)> {
    vec![(
        "divided before clipping (wrong)",
        shading.display(&divided_before_clipping(scene)),
    )]
}
