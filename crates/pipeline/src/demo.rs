//! What `cargo run -p pipeline` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{
    LABELS, draw_uv, draw_uv_both, draw_uv_lod, draw_uv_observed, draw_uv_steps, render,
    render_steps,
};
use canvas::Raster;
use scenes::Scene;
use scenes::comparison::{Shading, UvComparison};
use scenes::{Memory, Offer, SceneName};

/// What `cargo run -p pipeline` draws: [`render`]'s panels, coloured as
/// `SCENES.md` says.
pub const COMPARISON: UvComparison = UvComparison {
    offer: Offer {
        binary: "pipeline",
        about: "The quad or the floor through OpenGL's pipeline: vertex shader, clipping, divide, viewport, rasterizer, interpolation, fragment shader, depth test",
        scenes: &[SceneName::Quad, SceneName::Floor],
        memory: Memory {
            panel: 23,
            figure: 64,
        },
        inspects: true,
    },
    render,
    what: "the pipeline",
    labels: LABELS,
    before: Some(stages),
    inspect: Some(crate::inspect::panel),
};

/// The figure's first panels: the stages, from eye space to the window.
fn stages(scene: &Scene, _: &Shading) -> Vec<(&'static str, Raster<[u8; 3]>)> {
    let [eye, ndc, window] = crate::stages_figure::stages(scene);
    vec![
        (
            "1. eye space from above: the view volume, the triangles, and what clipping keeps",
            eye,
        ),
        ("2. NDC, after clipping and the divide", ndc),
        ("3. window: the pieces the rasterizer fills", window),
    ]
}
