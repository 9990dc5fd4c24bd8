//! The `floor` scene, which runs behind the eye: clip, divide, rasterize.
//!
//! Each triangle's vertices go through `P V` to clip coordinates with their
//! texture coordinates as varyings, are clipped against the view volume
//! ([`clip_triangle_for`]), and each clipped polygon is drawn as the fan of
//! triangles from its first vertex, interpolated `noperspective` (wrong)
//! or `smooth` (correct). The third panel of the figure skips clipping and
//! divides every vertex by its `w`, negative or not, to show why the order
//! matters.
use crate::{ClipVertex, clip_triangle_for};
use barycentric::{Fragment, rasterize};
use canvas::UvBuffer;
use glam::{DVec3, DVec4, Vec2};
use rational::TriangleVaryings;
use scenes::{Interpolation, NeedsClipping, Scene};

/// The scene's triangles after the vertex shader: clip coordinates
/// `P V p` and the texture coordinates as the two varyings.
pub fn clip_triangles(scene: &Scene) -> impl Iterator<Item = [ClipVertex<2>; 3]> + '_ {
    let pm = scene.clip_from_object().as_dmat4();
    scene.triangles.iter().map(move |tri| {
        tri.map(|k| ClipVertex {
            clip: pm * scene.positions[k].as_dvec3().extend(1.0),
            varyings: scene.tex_coords[k].as_dvec2().to_array(),
        })
    })
}

/// The divide and the viewport: window coordinates of a clip-space point.
pub fn window(scene: &Scene, clip: DVec4) -> DVec3 {
    scene.viewport.window(clip.truncate() / clip.w)
}

/// What [`render`] holds at a pixel it writes (the pixel inspector shows
/// it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seen {
    /// Which triangle of the scene.
    pub triangle: usize,
    /// Which piece of its clipped polygon's fan, from 0.
    pub piece: usize,
    /// How many pieces clipping made of it.
    pub pieces: usize,
    /// The piece's vertices after clipping: clip coordinates and `(u, v)`.
    pub clip: [ClipVertex<2>; 3],
    /// Their window coordinates.
    pub window: [DVec3; 3],
    /// The pixel and its window weights.
    pub fragment: Fragment,
    /// The piece's `(u, v)` with their `v/w` and `1/w`.
    pub varyings: TriangleVaryings<2>,
    /// `(u, v)` written at the pixel.
    pub value: [f32; 2],
}

/// The texture coordinates seen at every pixel: clipped, then drawn.
pub fn render(scene: &Scene, mode: Interpolation) -> Result<UvBuffer, NeedsClipping> {
    let vp = scene.viewport;
    let mut panel = UvBuffer::new(vp.width, vp.height, None);
    render_seen(scene, mode, |s| canvas::set_uv(&mut panel, written(s)));
    Ok(panel)
}

/// [`render`], handing `observe` what it holds at each pixel it writes.
pub fn render_seen(scene: &Scene, mode: Interpolation, mut observe: impl FnMut(&Seen)) {
    let vp = scene.viewport;
    for (t, triangle) in clip_triangles(scene).enumerate() {
        let polygon = clip_triangle_for(triangle, mode);
        let pieces = polygon.fan().count();
        for (piece, fan) in polygon.fan().enumerate() {
            let Some(varyings) =
                TriangleVaryings::new(fan.map(|v| v.varyings), fan.map(|v| v.clip.w))
            else {
                continue; // a sliver at the eye, w = 0: nothing to see
            };
            let window = fan.map(|v| window(scene, v.clip));
            rasterize(window, vp, |f: Fragment| {
                observe(&Seen {
                    triangle: t,
                    piece,
                    pieces,
                    clip: fan,
                    window,
                    fragment: f,
                    varyings,
                    value: varyings.at(mode, f.weights),
                });
            });
        }
    }
}

/// The wrong order: every vertex divided by its `w`, negative or not, and
/// the triangles drawn as they land, interpolated with the same
/// `(Σ λ v/w) / (Σ λ /w)` but no clipping.
pub fn divided_before_clipping(scene: &Scene) -> UvBuffer {
    let vp = scene.viewport;
    let mut buffer = UvBuffer::new(vp.width, vp.height, None);
    for t in clip_triangles(scene) {
        let inv_w = t.map(|v| 1.0 / v.clip.w);
        rasterize(t.map(|v| window(scene, v.clip)), vp, |f: Fragment| {
            let l = f.weights;
            let blend = |g: &dyn Fn(usize) -> f64| l[0] * g(0) + l[1] * g(1) + l[2] * g(2);
            let q = blend(&|k| inv_w[k]);
            let u = blend(&|k| t[k].varyings[0] * inv_w[k]) / q;
            let v = blend(&|k| t[k].varyings[1] * inv_w[k]) / q;
            buffer.set(f.i, f.j, Some(Vec2::new(u as f32, v as f32)));
        });
    }
    buffer
}

/// The two panels' labels: the wrong one, then the right one.
pub const LABELS: [&str; 2] = [
    "clipped, noperspective (wrong)",
    "clipped, smooth (correct)",
];

/// Where a fragment was written, `(i, j)`, and the `(u, v)` it wrote.
pub fn written(s: &Seen) -> ((u32, u32), [f32; 2]) {
    ((s.fragment.i, s.fragment.j), s.value)
}
