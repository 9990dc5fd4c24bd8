//! The comparison of slides 7-9 as OpenGL draws it (slides 24-30, without
//! clipping): project, rasterize, and interpolate the texture coordinates
//! `noperspective` (wrong) or `smooth` (correct).

use crate::TriangleVaryings;
use barycentric::{Fragment, rasterize};
use canvas::UvBuffer;
use glam::Vec2;
use scenes::comparison::UvComparison;
use scenes::{Interpolation, Memory, NeedsClipping, Offer, Scene, SceneName};

/// Calls `fragment(i, j, uv)` for every pixel of `scene` that a triangle
/// covers, with the texture coordinates interpolated as `mode` says.
pub fn fill(
    scene: &Scene,
    mode: Interpolation,
    mut fragment: impl FnMut(u32, u32, Vec2),
) -> Result<(), NeedsClipping> {
    for &tri in &scene.triangles {
        let projected = scene.project_unclipped(tri)?;
        let uv = tri.map(|k| scene.tex_coords[k].as_dvec2().to_array());
        let Some(varyings) = TriangleVaryings::new(uv, projected.map(|v| v.clip.w)) else {
            continue; // unreachable once project_unclipped accepted the triangle
        };
        rasterize(
            projected.map(|v| v.window),
            scene.viewport,
            |f: Fragment| {
                fragment(f.i, f.j, Vec2::from_array(varyings.at(mode, f.weights)));
            },
        );
    }
    Ok(())
}

/// The texture coordinates seen at every pixel of `scene`.
pub fn render(scene: &Scene, mode: Interpolation) -> Result<UvBuffer, NeedsClipping> {
    let vp = scene.viewport;
    let mut buffer = UvBuffer::new(vp.width, vp.height, None);
    fill(scene, mode, |i, j, uv| buffer.set(i, j, Some(uv)))?;
    Ok(buffer)
}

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
        inspects: false,
    },
    render,
    what: "quad, as OpenGL draws it",
    labels: [
        "noperspective: linear in window coordinates (wrong)",
        "smooth: (v/w) / (1/w) (correct)",
    ],
    before: None,
    inspect: None,
};
