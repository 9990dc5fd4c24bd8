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
use canvas::{Picture, UvBuffer};
use glam::{DVec3, DVec4, Vec2};
use rational::TriangleVaryings;
use scenes::cli::{Panel, Request};
pub use scenes::comparison::{DrawError, Mode};
use scenes::comparison::{Labels, Surface, display_on, draw, quad_title, uv_scene};
use scenes::{NeedsClipping, Scene};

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

/// The texture coordinates seen at every pixel: clipped, then drawn.
pub fn render(scene: &Scene, mode: Mode) -> Result<UvBuffer, NeedsClipping> {
    let vp = scene.viewport;
    let how = rational::demo::interpolation(mode);
    let mut buffer = UvBuffer::new(vp.width, vp.height, None);
    for triangle in clip_triangles(scene) {
        for fan in clip_triangle_for(triangle, how).fan() {
            let Some(varyings) =
                TriangleVaryings::new(fan.map(|v| v.varyings), fan.map(|v| v.clip.w))
            else {
                continue; // a sliver at the eye, w = 0: nothing to see
            };
            rasterize(fan.map(|v| window(scene, v.clip)), vp, |f: Fragment| {
                buffer.set(
                    f.i,
                    f.j,
                    Some(Vec2::from_array(varyings.at(how, f.weights))),
                );
            });
        }
    }
    Ok(buffer)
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

/// The picture a request asks for: one raw panel, or the labelled figure
/// with the third panel, divided before clipping.
pub fn comparison(request: &Request) -> Result<Picture, DrawError> {
    let labels = Labels {
        affine: "clipped, noperspective (wrong)",
        correct: "clipped, smooth (correct)",
    };
    let title = quad_title(request, "clip space, then the divide");
    if request.panel != Panel::Both {
        return draw(request, render, labels, &title);
    }
    let scene = uv_scene(request)?;
    let surface = Surface::for_request(request, &scene)?;
    let show = |uv: &UvBuffer| display_on(uv, request.shade, &surface);
    let before = show(&divided_before_clipping(&scene));
    let affine = show(&render(&scene, Mode::Affine)?);
    let correct = show(&render(&scene, Mode::Correct)?);
    let panels = [
        ("divided before clipping (wrong)", &before),
        (labels.affine, &affine),
        (labels.correct, &correct),
    ];
    Ok(Picture::Rgb8(canvas::figure(&title, &panels)))
}
