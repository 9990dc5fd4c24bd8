//! The comparison of slides 7-9 as OpenGL draws it (slides 24-30, without
//! clipping): project, rasterize, and interpolate the texture coordinates
//! `noperspective` (wrong) or `smooth` (correct).

use crate::{Interpolation, TriangleVaryings};
use barycentric::{Fragment, rasterize};
use canvas::{Picture, UvBuffer};
use glam::Vec2;
use scenes::cli::Request;
pub use scenes::comparison::{DrawError, Mode};
use scenes::comparison::{Labels, draw, quad_title};
use scenes::{NeedsClipping, Scene};

/// The interpolation each panel uses.
pub fn interpolation(mode: Mode) -> Interpolation {
    match mode {
        Mode::Affine => Interpolation::NoPerspective,
        Mode::Correct => Interpolation::Smooth,
    }
}

/// Calls `fragment(i, j, uv)` for every pixel of `scene` that a triangle
/// covers, with the texture coordinates interpolated as `mode` says.
pub fn fill(
    scene: &Scene,
    mode: Mode,
    mut fragment: impl FnMut(u32, u32, Vec2),
) -> Result<(), NeedsClipping> {
    let how = interpolation(mode);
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
                fragment(f.i, f.j, Vec2::from_array(varyings.at(how, f.weights)));
            },
        );
    }
    Ok(())
}

/// The texture coordinates seen at every pixel of `scene`.
pub fn render(scene: &Scene, mode: Mode) -> Result<UvBuffer, NeedsClipping> {
    let vp = scene.viewport;
    let mut buffer = UvBuffer::new(vp.width, vp.height, None);
    fill(scene, mode, |i, j, uv| buffer.set(i, j, Some(uv)))?;
    Ok(buffer)
}

/// The picture a request asks for: one raw panel, or the labelled figure.
pub fn comparison(request: &Request) -> Result<Picture, DrawError> {
    let labels = Labels {
        affine: "noperspective: linear in window coordinates (wrong)",
        correct: "smooth: (v/w) / (1/w) (correct)",
    };
    draw(
        request,
        render,
        labels,
        &quad_title(request, "quad, as OpenGL draws it"),
    )
}
