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
use glam::{DVec2, DVec3};
use scenes::{Interpolation, NeedsClipping, Scene};

/// What [`render`] holds at a pixel it writes (the pixel inspector shows
/// it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seen {
    /// Which triangle of the scene.
    pub triangle: usize,
    /// Its vertices in window coordinates.
    pub window: [DVec3; 3],
    /// Its vertices in object coordinates.
    pub object: [DVec3; 3],
    /// `(u, v)` at its vertices.
    pub uv: [DVec2; 3],
    /// The pixel and its window weights `λ`.
    pub fragment: Fragment,
    /// `smooth`: the object point `p` seen through the pixel centre.
    pub seen_point: Option<DVec3>,
    /// The weights blended: `λ` (`noperspective`) or `β` (`smooth`).
    pub weights: [f64; 3],
    /// `(u, v)` written at the pixel.
    pub value: [f32; 2],
}

/// The fragments of `scene` drawn in `mode`, each handed to `observe`
/// with what it holds there ([`render`] writes their `(u, v)`).
pub fn render_seen(
    scene: &Scene,
    mode: Interpolation,
    mut observe: impl FnMut(&Seen),
) -> Result<(), NeedsClipping> {
    let vp = scene.viewport;
    let object_from_ndc = affine::object_from_ndc(scene);
    for (triangle, &tri) in scene.triangles.iter().enumerate() {
        let projected = scene.project_unclipped(tri)?;
        let object = tri.map(|k| scene.positions[k].as_dvec3());
        let uv = tri.map(|k| scene.tex_coords[k].as_dvec2());
        let blend = |w: [f64; 3]| w[0] * uv[0] + w[1] * uv[1] + w[2] * uv[2];
        let window = projected.map(|v| v.window);
        rasterize(window, vp, |f: Fragment| {
            let (seen_point, weights) = match mode {
                Interpolation::NoPerspective => (None, Some(f.weights)),
                Interpolation::Smooth => {
                    let centre = DVec2::new(f.i as f64 + 0.5, f.j as f64 + 0.5);
                    let p = seen_through(object_from_ndc, object, vp.ndc(centre));
                    (p, p.and_then(|p| barycentric_3d(object, p)))
                }
            };
            if let Some(weights) = weights {
                observe(&Seen {
                    triangle,
                    window,
                    object,
                    uv,
                    fragment: f,
                    seen_point,
                    weights,
                    value: blend(weights).as_vec2().to_array(),
                });
            }
        });
    }
    Ok(())
}

/// The texture coordinates seen at every pixel of `scene`.
pub fn render(scene: &Scene, mode: Interpolation) -> Result<UvBuffer, NeedsClipping> {
    let vp = scene.viewport;
    let mut panel = UvBuffer::new(vp.width, vp.height, None);
    render_seen(scene, mode, |s| canvas::set_uv(&mut panel, written(s)))?;
    Ok(panel)
}

/// The two panels' labels: the wrong one, then the right one.
pub const LABELS: [&str; 2] = [
    "window barycentric weights (wrong)",
    "3D barycentric coordinates of the point seen (correct)",
];

/// Where a fragment was written, `(i, j)`, and the `(u, v)` it wrote.
pub fn written(s: &Seen) -> ((u32, u32), [f32; 2]) {
    ((s.fragment.i, s.fragment.j), s.value)
}
