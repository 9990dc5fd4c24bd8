//! What `cargo run -p pipeline` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{
    LABELS, draw_textured, draw_uv, draw_uv_both, draw_uv_lod, draw_uv_observed, draw_uv_steps,
    render, render_steps,
};
use crate::live::{Live, LiveUv, Nearest, Texture};
use canvas::{Picture, Raster};
use scenes::comparison::{Shading, Surface, UvComparison, uv_scene};
use scenes::inspection::Inspection;
use scenes::{Comparison, DrawError, Interpolation, Memory, Offer, Scene, SceneName, View};

/// What `cargo run -p pipeline` draws: the view prepared ([`prepared`]),
/// its panel one whole-window pass; the figure and the inspector as
/// [`UvComparison`] lays them out from [`render`].
pub const COMPARISON: PipelineComparison = PipelineComparison(UV_COMPARISON);

/// The pipeline's comparison: [`UvComparison`]'s figure and inspector,
/// its panels drawn by the view prepared ([`prepared`]), as the viewer
/// draws them.
pub struct PipelineComparison(pub UvComparison);

impl Comparison for PipelineComparison {
    fn offer(&self) -> Offer {
        self.0.offer
    }

    fn panel(&self, view: &View, interpolation: Interpolation) -> Result<Picture, DrawError> {
        let scene = uv_scene(view)?;
        let shading = Shading::for_view(view, &scene)?;
        prepared(scene, &shading).panel(interpolation)
    }

    fn figure(&self, view: &View) -> Result<Picture, DrawError> {
        self.0.figure(view)
    }

    fn inspect(&self, view: &View, pixel: (u32, u32)) -> Option<Result<Inspection, DrawError>> {
        self.0.inspect(view, pixel)
    }
}

/// `quad` or `floor` prepared from its scene and shading: the texture
/// read nearest (a binary's panel builds no mipmap).
pub fn prepared(scene: Scene, shading: &Shading) -> LiveUv<'_> {
    let nearest = match &shading.surface {
        Surface::Checks(checks) => Nearest::Checks(*checks),
        Surface::Texture(texels) => Nearest::Texels(texels),
    };
    LiveUv {
        scene,
        shade: shading.shade,
        texture: Texture {
            nearest,
            mipmap: None,
        },
    }
}

/// Its one line of `--help`.
const ABOUT: &str = "The quad or the floor through OpenGL's pipeline: vertex shader, clipping, divide, viewport, rasterizer, interpolation, fragment shader, depth test";

/// What `cargo run -p pipeline` offers.
const OFFER: Offer = Offer::new(
    "pipeline",
    ABOUT,
    &[SceneName::Quad, SceneName::Floor],
    Memory::new(23, 64),
);

/// The figure's and the inspector's layout of [`render`]'s panels.
pub const UV_COMPARISON: UvComparison = UvComparison::new(OFFER, render, "the pipeline", LABELS)
    .before(stages)
    .inspected(&crate::inspect::INSPECTOR);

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
