//! The comparison of slides 7-9 as OpenGL draws it (slides 24-30, without
//! clipping): project, rasterize, and interpolate the texture coordinates
//! `noperspective` (wrong) or `smooth` (correct).
use crate::TriangleVaryings;
use barycentric::{Fragment, rasterize};
use canvas::UvBuffer;
use glam::{DVec3, Vec2};
use scenes::{Interpolation, NeedsClipping, Scene};

/// What [`fill`] holds at a pixel it fills: the triangle, its window
/// vertices and `w`, the pixel's window weights, the varyings with their
/// `v/w` and `1/w`, and the interpolated `(u, v)` (the pixel inspector
/// shows them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seen {
    /// Which triangle of the scene.
    pub triangle: usize,
    /// Its vertices in window coordinates.
    pub window: [DVec3; 3],
    /// Their clip coordinate `w`.
    pub w: [f64; 3],
    /// The pixel and its window weights.
    pub fragment: Fragment,
    /// The texture coordinates at the vertices, with `v/w` and `1/w`.
    pub varyings: TriangleVaryings<2>,
    /// `(u, v)` at the pixel, interpolated as the mode says.
    pub value: [f32; 2],
}

/// Calls `fragment(i, j, uv)` for every pixel of `scene` that a triangle
/// covers, with the texture coordinates interpolated as `mode` says.
pub fn fill(
    scene: &Scene,
    mode: Interpolation,
    mut fragment: impl FnMut(u32, u32, Vec2),
) -> Result<(), NeedsClipping> {
    render_seen(scene, mode, |s| {
        fragment(s.fragment.i, s.fragment.j, Vec2::from_array(s.value))
    })
}

/// [`fill`], handing `observe` everything it holds at each pixel.
pub fn render_seen(
    scene: &Scene,
    mode: Interpolation,
    mut observe: impl FnMut(&Seen),
) -> Result<(), NeedsClipping> {
    for (triangle, &tri) in scene.triangles.iter().enumerate() {
        let projected = scene.project_unclipped(tri)?;
        let uv = tri.map(|k| scene.tex_coords[k].as_dvec2().to_array());
        let w = projected.map(|v| v.clip.w);
        let Some(varyings) = TriangleVaryings::new(uv, w) else {
            continue; // unreachable once project_unclipped accepted the triangle
        };
        let window = projected.map(|v| v.window);
        rasterize(window, scene.viewport, |fragment: Fragment| {
            observe(&Seen {
                triangle,
                window,
                w,
                fragment,
                varyings,
                value: varyings.at(mode, fragment.weights),
            });
        });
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

/// The two panels' labels: the wrong one, then the right one.
pub const LABELS: [&str; 2] = [
    "noperspective: linear in window coordinates (wrong)",
    "smooth: (v/w) / (1/w) (correct)",
];
