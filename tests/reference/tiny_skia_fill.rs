//! The reference nobody here wrote: tiny-skia filling the quad's two
//! window-space triangles with the checkerboard as a pattern, under the
//! affine map that takes each triangle's texture coordinates to its window
//! positions: "texture coordinates affine in window coordinates", done by
//! a 2D library. Shared by `tests/tiny_skia_reference.rs` and `benches/fill.rs`.

use canvas::{BACKGROUND, DARK, LIGHT};
use glam::{DMat3, DVec3};
use scenes::Quad;
use tiny_skia::{
    FillRule, FilterQuality, Paint, PathBuilder, Pattern, Pixmap, SpreadMode, Transform,
};

/// The checkerboard as a `checks × checks` texture, one texel per square.
pub fn checker_texture(checks: u32) -> Pixmap {
    let mut tex = Pixmap::new(checks, checks).unwrap();
    for (k, px) in tex.pixels_mut().iter_mut().enumerate() {
        let (a, b) = (k as u32 % checks, k as u32 / checks);
        let [r, g, bl] = if (a + b) % 2 == 0 { LIGHT } else { DARK };
        *px = tiny_skia::ColorU8::from_rgba(r, g, bl, 255).premultiply();
    }
    tex
}

/// tiny-skia's picture of the quad, rows top down as tiny-skia keeps them.
pub fn tiny_skia_panel(q: &Quad) -> Pixmap {
    let mut target = Pixmap::new(q.width, q.height).unwrap();
    let [r, g, b] = BACKGROUND;
    target.fill(tiny_skia::Color::from_rgba8(r, g, b, 255));
    let texture = checker_texture(q.checks);
    for (path, paint) in &quad_fills(q, &texture) {
        target.fill_path(path, paint, FillRule::Winding, Transform::identity(), None);
    }
    target
}

/// Each triangle of the quad as a tiny-skia path, with the paint that fills
/// it with `texture` under the affine map from texel to device coordinates.
pub fn quad_fills<'a>(q: &Quad, texture: &'a Pixmap) -> Vec<(tiny_skia::Path, Paint<'a>)> {
    let scene = q.scene();
    let h = q.height;
    let mut fills = Vec::new();
    for &tri in &scene.triangles {
        let window = scene.project_unclipped(tri).unwrap().map(|v| v.window);
        // tiny-skia's y runs down from the top of the window.
        let device = window.map(|p| DVec3::new(p.x, h as f64 - p.y, 1.0));
        let texel = tri.map(|k| {
            (scene.tex_coords[k] * q.checks as f32)
                .as_dvec2()
                .extend(1.0)
        });
        // The affine map T with T (s, t, 1) = (x, y, 1) at the three vertices.
        let t = DMat3::from_cols(device[0], device[1], device[2])
            * DMat3::from_cols(texel[0], texel[1], texel[2]).inverse();
        let transform = Transform::from_row(
            t.x_axis.x as f32,
            t.x_axis.y as f32,
            t.y_axis.x as f32,
            t.y_axis.y as f32,
            t.z_axis.x as f32,
            t.z_axis.y as f32,
        );
        let mut path = PathBuilder::new();
        path.move_to(device[0].x as f32, device[0].y as f32);
        path.line_to(device[1].x as f32, device[1].y as f32);
        path.line_to(device[2].x as f32, device[2].y as f32);
        path.close();
        let paint = Paint {
            shader: Pattern::new(
                texture.as_ref(),
                SpreadMode::Pad,
                FilterQuality::Nearest,
                1.0,
                transform,
            ),
            anti_alias: false,
            ..Paint::default()
        };
        fills.push((path.finish().unwrap(), paint));
    }
    fills
}
