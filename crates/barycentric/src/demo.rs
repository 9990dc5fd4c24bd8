//! The comparison of slides 7-9, through the rasterizer.
//!
//! Each triangle of the `quad` scene is projected and handed to
//! [`rasterize`], which visits every covered pixel with its window
//! barycentric weights `λ`.
//!
//! - **wrong**: `uv = Σ λ_k uv_k`, the window weights used as they are;
//! - **correct**: the object-space point `p` seen through the pixel centre
//!   (unprojected with `(P M)⁻¹` and met with the triangle's plane,
//!   slides 19-21), its barycentric coordinates `β` in 3D, and
//!   `uv = Σ β_k uv_k`.

use crate::{Fragment, barycentric_3d, rasterize};
use affine::seen_through;
use canvas::UvBuffer;
use glam::DVec2;
use scenes::comparison::UvComparison;
use scenes::{Interpolation, Memory, NeedsClipping, Offer, Scene, SceneName};

/// The texture coordinates seen at every pixel of `scene`.
pub fn render(scene: &Scene, mode: Interpolation) -> Result<UvBuffer, NeedsClipping> {
    let vp = scene.viewport;
    let object_from_ndc = scene.clip_from_object().as_dmat4().inverse();
    let mut buffer = UvBuffer::new(vp.width, vp.height, None);
    for &tri in &scene.triangles {
        let projected = scene.project_unclipped(tri)?;
        let object = tri.map(|k| scene.positions[k].as_dvec3());
        let uv = tri.map(|k| scene.tex_coords[k].as_dvec2());
        let blend = |w: [f64; 3]| w[0] * uv[0] + w[1] * uv[1] + w[2] * uv[2];
        rasterize(projected.map(|v| v.window), vp, |f: Fragment| {
            let seen = match mode {
                Interpolation::NoPerspective => Some(blend(f.weights)),
                Interpolation::Smooth => {
                    let centre = DVec2::new(f.i as f64 + 0.5, f.j as f64 + 0.5);
                    seen_through(object_from_ndc, object, vp.ndc(centre))
                        .and_then(|p| barycentric_3d(object, p))
                        .map(blend)
                }
            };
            if let Some(t) = seen {
                buffer.set(f.i, f.j, Some(t.as_vec2()));
            }
        });
    }
    Ok(buffer)
}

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
        inspects: false,
    },
    render,
    what: "quad through the rasterizer",
    labels: [
        "window barycentric weights (wrong)",
        "3D barycentric coordinates of the point seen (correct)",
    ],
    before: None,
    inspect: None,
};
