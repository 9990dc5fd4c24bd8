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

/// Its one line of `--help`.
const ABOUT: &str = "The floor that runs behind the eye: clipped in clip space before the divide";

/// What `cargo run -p clipping` offers.
const OFFER: Offer = Offer::new("clipping", ABOUT, &[SceneName::Floor], Memory::new(21, 35));

/// What `cargo run -p clipping` draws: [`render`]'s panels, coloured as
/// `SCENES.md` says.
pub const COMPARISON: UvComparison =
    UvComparison::new(OFFER, render, "clip space, then the divide", LABELS)
        .before(divided_first)
        .inspected(&crate::inspect::INSPECTOR);

/// The figure's first panel: the floor divided before clipping (wrong).
fn divided_first(scene: &Scene, shading: &Shading) -> Vec<(&'static str, Raster<[u8; 3]>)> {
    vec![(
        "divided before clipping (wrong)",
        shading.display(&divided_before_clipping(scene)),
    )]
}
