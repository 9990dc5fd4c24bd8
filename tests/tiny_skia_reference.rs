//! The affine panel held against a renderer nobody here wrote: tiny-skia
//! filling the same window-space triangles with a pattern of the
//! checkerboard under the affine map that takes each triangle's texture
//! coordinates to its window positions. That is exactly "texture
//! coordinates affine in window coordinates", done by a 2D library.

use canvas::{BACKGROUND, DARK, LIGHT, shade_checker};
use glam::{DMat3, DVec3};
use scenes::Quad;
use scenes::comparison::Mode;
use tiny_skia::{
    FillRule, FilterQuality, Paint, PathBuilder, Pattern, Pixmap, SpreadMode, Transform,
};

/// The checkerboard as a `checks × checks` texture, one texel per square.
fn checker_texture(checks: u32) -> Pixmap {
    let mut tex = Pixmap::new(checks, checks).unwrap();
    for (k, px) in tex.pixels_mut().iter_mut().enumerate() {
        let (a, b) = (k as u32 % checks, k as u32 / checks);
        let [r, g, bl] = if (a + b) % 2 == 0 { LIGHT } else { DARK };
        *px = tiny_skia::ColorU8::from_rgba(r, g, bl, 255).premultiply();
    }
    tex
}

/// tiny-skia's picture of the quad, rows top down as tiny-skia keeps them.
fn tiny_skia_panel(q: &Quad) -> Pixmap {
    let scene = q.scene();
    let (w, h) = (q.width, q.height);
    let mut target = Pixmap::new(w, h).unwrap();
    let [r, g, b] = BACKGROUND;
    target.fill(tiny_skia::Color::from_rgba8(r, g, b, 255));
    let texture = checker_texture(q.checks);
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
        target.fill_path(
            &path.finish().unwrap(),
            &paint,
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }
    target
}

#[test]
fn the_affine_panel_is_tiny_skias_affine_pattern_fill() {
    let sweep = [
        Quad::default(),
        Quad {
            width: 333,
            height: 217,
            tilt_deg: 35.0,
            fov_deg: 75.0,
            ..Quad::default()
        },
        Quad {
            width: 300,
            height: 300,
            tilt_deg: -50.0,
            fov_deg: 50.0,
            distance: 4.0,
            checks: 6,
        },
        Quad {
            width: 400,
            height: 250,
            tilt_deg: 75.0,
            fov_deg: 90.0,
            distance: 2.0,
            checks: 10,
        },
    ];
    for q in sweep {
        let ours = shade_checker(
            &rational::demo::render(&q.scene(), Mode::Affine).unwrap(),
            q.checks,
        );
        let theirs = tiny_skia_panel(&q);
        let (mut both, mut colour_mismatch, mut coverage_mismatch, mut edge_pixels) = (0, 0, 0, 0);
        for j in 0..q.height {
            for i in 0..q.width {
                let p = theirs.pixel(i, q.height - 1 - j).unwrap().demultiply();
                let t = [p.red(), p.green(), p.blue()];
                let o = ours.get(i, j);
                match (o != BACKGROUND, t != BACKGROUND) {
                    (true, true) => {
                        both += 1;
                        if o != t {
                            colour_mismatch += 1;
                        }
                    }
                    (false, false) => {}
                    _ => coverage_mismatch += 1,
                }
                if o != BACKGROUND {
                    // Covered pixels with an uncovered 4-neighbour: the outline.
                    let out = |di: i64, dj: i64| {
                        let (a, b) = (i as i64 + di, j as i64 + dj);
                        a < 0
                            || b < 0
                            || a >= q.width as i64
                            || b >= q.height as i64
                            || ours.get(a as u32, b as u32) == BACKGROUND
                    };
                    if out(1, 0) || out(-1, 0) || out(0, 1) || out(0, -1) {
                        edge_pixels += 1;
                    }
                }
            }
        }
        eprintln!(
            "{q:?}: {both} pixels both cover, {colour_mismatch} colours differ, {coverage_mismatch} coverage differences, {edge_pixels} outline pixels"
        );
        assert!(both > 1000, "{q:?}: only {both} pixels in common");
        assert_eq!(
            colour_mismatch, 0,
            "{q:?}: {colour_mismatch} of {both} common pixels differ in colour"
        );
        // tiny-skia snaps vertices to 1/64 px and walks edges in fixed point,
        // so its outline may differ from ours by a pixel here and there:
        // at most 2% of the outline (0.9% is the most this sweep shows).
        assert!(
            coverage_mismatch * 50 <= edge_pixels,
            "{q:?}: {coverage_mismatch} coverage differences against {edge_pixels} outline pixels"
        );
    }
}
