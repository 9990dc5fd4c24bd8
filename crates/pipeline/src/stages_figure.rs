//! Pictures of the stages: where the triangles are before and after
//! clipping, in NDC, and in the window.

use barycentric::{Fragment, rasterize};
use canvas::tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};
use canvas::{Raster, draw_label, from_pixmap, text_width, to_pixmap};
use clipping::clip_triangle;
use clipping::demo::{clip_triangles, window};
use glam::{DVec2, DVec4};
use scenes::Scene;

const PAPER: [u8; 3] = [250, 250, 250];
const PIECES: [[u8; 3]; 6] = [
    [141, 211, 199],
    [190, 186, 218],
    [251, 128, 114],
    [128, 177, 211],
    [253, 180, 98],
    [179, 222, 105],
];

/// Three panels of the scene's size: eye space seen from above (`x_e`
/// across, depth `-z_e` up) with the view volume's sides, the triangles
/// and the clipped pieces; the pieces in NDC; the pixels each piece covers.
pub fn stages(scene: &Scene) -> [Raster<[u8; 3]>; 3] {
    let (w, h) = (scene.viewport.width, scene.viewport.height);
    let blank = Raster::new(w, h, PAPER);
    let eye_from_clip = scene.projection.as_dmat4().inverse();
    let eye_of = |clip: DVec4| {
        let e = eye_from_clip * clip;
        e.truncate() / e.w
    };
    let eye_from_object = scene.model_view.as_dmat4();
    let triangles: Vec<_> = clip_triangles(scene).collect();

    // 1. Eye space from above. Scale so the scene's farthest point fits.
    let reach = scene
        .positions
        .iter()
        .map(|p| eye_from_object.transform_point3(p.as_dvec3()).length())
        .fold(1.0, f64::max)
        .min(scenes::FAR as f64);
    let (pw, ph) = (w as f64, h as f64);
    // One scale for both axes, so that angles are true: the 60-degree
    // frustum is drawn 60 degrees wide.
    let scale = (pw * 0.45).min(ph * 0.85) / reach;
    let top = |x_e: f64, z_e: f64| DVec2::new(pw / 2.0 + x_e * scale, ph * 0.9 + z_e * scale);
    let mut eye = to_pixmap(&blank).expect("panel");
    let half_x = (scene.projection.x_axis.x as f64).recip(); // tan(fov_x / 2)
    for side in [-1.0, 1.0] {
        polyline(
            &mut eye,
            &[
                top(0.0, 0.0),
                top(side * half_x * reach * 2.0, -reach * 2.0),
            ],
            [90, 90, 90],
            false,
        );
    }
    for t in &triangles {
        let outline: Vec<DVec2> = t
            .iter()
            .map(|v| eye_of(v.clip))
            .map(|e| top(e.x, e.z))
            .collect();
        polyline(&mut eye, &outline, [150, 150, 150], true);
    }
    // Each piece (a triangle of a clipped polygon's fan) has one colour in
    // all three panels.
    let mut piece = 0;
    for t in &triangles {
        for fan in clip_triangle(*t).fan() {
            let outline: Vec<DVec2> = fan
                .iter()
                .map(|v| eye_of(v.clip))
                .map(|e| top(e.x, e.z))
                .collect();
            fill(&mut eye, &outline, PIECES[piece % PIECES.len()]);
            polyline(&mut eye, &outline, [40, 40, 40], true);
            piece += 1;
        }
    }
    dot(&mut eye, top(0.0, 0.0), [200, 40, 40]);
    let k = label_scale(w);
    let floor_left = triangles
        .iter()
        .flat_map(|t| t.iter().map(|v| top(eye_of(v.clip).x, eye_of(v.clip).z)))
        .fold(DVec2::splat(f64::MAX), DVec2::min);
    label(&mut eye, top(0.0, 0.0) + DVec2::new(10.0, -4.0), k, "eye");
    label(
        &mut eye,
        floor_left.max(DVec2::ZERO) + DVec2::new(6.0, 6.0),
        k,
        "floor (grey)",
    );
    let side = top(-half_x * reach * 1.2, -reach * 1.2);
    label(&mut eye, side + DVec2::new(8.0, 0.0), k, "view volume");
    label(&mut eye, DVec2::new(6.0, 8.0), k, "x_e across, -z_e up");
    label(
        &mut eye,
        DVec2::new(6.0, 8.0 + 12.0 * k as f64),
        k,
        "colour: kept",
    );

    // 2. NDC: the square [-1, 1]², each clipped piece in its colour.
    let square =
        |x_n: f64, y_n: f64| DVec2::new(pw / 2.0 + x_n * pw * 0.4, ph / 2.0 - y_n * ph * 0.4);
    let mut ndc = to_pixmap(&blank).expect("panel");
    let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].map(|(x, y)| square(x, y));
    polyline(&mut ndc, &corners, [90, 90, 90], true);
    label(&mut ndc, corners[0] + DVec2::new(0.0, 6.0), k, "(-1, -1)");
    let one = "(1, 1)";
    let right = corners[2].x - text_width(one, k) as f64;
    label(
        &mut ndc,
        DVec2::new(right, corners[2].y - 6.0 - 8.0 * k as f64),
        k,
        one,
    );
    let mut piece = 0;
    for t in &triangles {
        for fan in clip_triangle(*t).fan() {
            let outline: Vec<DVec2> = fan
                .iter()
                .map(|v| v.clip.truncate() / v.clip.w)
                .map(|n| square(n.x, n.y))
                .collect();
            fill(&mut ndc, &outline, PIECES[piece % PIECES.len()]);
            polyline(&mut ndc, &outline, [40, 40, 40], true);
            piece += 1;
        }
    }

    // 3. The window: which piece the rasterizer gives each pixel.
    let mut pixels = blank.clone();
    let mut piece = 0;
    for t in &triangles {
        for fan in clip_triangle(*t).fan() {
            let colour = PIECES[piece % PIECES.len()];
            rasterize(
                fan.map(|v| window(scene, v.clip)),
                scene.viewport,
                |f: Fragment| {
                    pixels.set(f.i, f.j, colour);
                },
            );
            piece += 1;
        }
    }
    let mut window_panel = to_pixmap(&pixels).expect("panel");
    inset(&mut window_panel, &pixels, k);
    label(
        &mut window_panel,
        DVec2::new(4.0, ph - 14.0 * k as f64),
        k,
        "(0, 0)",
    );
    let size = format!("({w}, {h})");
    label(
        &mut window_panel,
        DVec2::new(pw - text_width(&size, k) as f64 - 4.0, 4.0),
        k,
        &size,
    );
    [
        from_pixmap(&eye),
        from_pixmap(&ndc),
        from_pixmap(&window_panel),
    ]
}

/// Font pixels a label's pixel takes: 2 on panels 384 wide or more.
fn label_scale(width: u32) -> u32 {
    if width >= 384 { 2 } else { 1 }
}

/// A label with its top-left corner at `at` (pixmap rows, y down).
fn label(pixmap: &mut Pixmap, at: DVec2, scale: u32, text: &str) {
    let (x, y) = (at.x.max(2.0) as u32, at.y.max(2.0) as u32);
    draw_label(pixmap, x, y, scale, text, [20, 20, 20], PAPER);
}

/// The window's pixels, 24 x 24 of them around the first edge between two
/// pieces on the middle row blown up in the panel's top-left corner, so
/// that the staircase of whole pixels the rasterizer fills shows.
fn inset(pixmap: &mut Pixmap, pixels: &Raster<[u8; 3]>, scale: u32) {
    let (n, zoom) = (24u32, 3 * scale);
    let j = pixels.height() / 2;
    let edge = (1..pixels.width())
        .find(|&i| pixels.get(i, j) != pixels.get(i - 1, j))
        .unwrap_or(pixels.width() / 2);
    let i0 = edge
        .saturating_sub(n / 2)
        .min(pixels.width().saturating_sub(n));
    let j0 = j.saturating_sub(n / 2);
    let (x0, y0) = (8.0, 8.0 + 12.0 * scale as f64);
    if pixels.width() < 4 * n || pixels.height() < 4 * n {
        return;
    }
    for dj in 0..n {
        for di in 0..n {
            let c = pixels.get(i0 + di, j0 + dj);
            let (x, y) = (x0 + (di * zoom) as f64, y0 + ((n - 1 - dj) * zoom) as f64);
            let mut paint = paint(c);
            paint.anti_alias = false;
            if let Some(r) = Rect::from_xywh(x as f32, y as f32, zoom as f32, zoom as f32) {
                pixmap.fill_rect(r, &paint, Transform::identity(), None);
            }
        }
    }
    let side = (n * zoom) as f64;
    let frame = [(0.0, 0.0), (side, 0.0), (side, side), (0.0, side)]
        .map(|(a, b)| DVec2::new(x0 + a, y0 + b));
    polyline(pixmap, &frame, [40, 40, 40], true);
    label(
        pixmap,
        DVec2::new(x0, 4.0),
        scale,
        &format!("pixels x{zoom}"),
    );
}

fn paint(rgb: [u8; 3]) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(Color::from_rgba8(rgb[0], rgb[1], rgb[2], 255));
    p.anti_alias = true;
    p
}

fn path(points: &[DVec2], closed: bool) -> Option<canvas::tiny_skia::Path> {
    let finite: Vec<_> = points.iter().filter(|p| p.is_finite()).collect();
    let (first, rest) = finite.split_first()?;
    let mut b = PathBuilder::new();
    b.move_to(first.x as f32, first.y as f32);
    for p in rest {
        b.line_to(p.x as f32, p.y as f32);
    }
    if closed {
        b.close();
    }
    b.finish()
}

fn polyline(pixmap: &mut Pixmap, points: &[DVec2], rgb: [u8; 3], closed: bool) {
    if let Some(p) = path(points, closed) {
        let stroke = Stroke {
            width: 1.5,
            ..Stroke::default()
        };
        pixmap.stroke_path(&p, &paint(rgb), &stroke, Transform::identity(), None);
    }
}

fn fill(pixmap: &mut Pixmap, points: &[DVec2], rgb: [u8; 3]) {
    if let Some(p) = path(points, true) {
        pixmap.fill_path(
            &p,
            &paint(rgb),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }
}

fn dot(pixmap: &mut Pixmap, at: DVec2, rgb: [u8; 3]) {
    if let Some(c) = PathBuilder::from_circle(at.x as f32, at.y as f32, 4.0) {
        pixmap.fill_path(
            &c,
            &paint(rgb),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The window panel's inset is what its label says: 24 x 24 window
    /// pixels around an edge between two pieces, each a square of
    /// `3 scale` identical pixels, with both pieces' colours in it.
    #[test]
    fn the_inset_blows_up_the_pixels_at_an_edge() {
        let scene = scenes::Floor::default().scene();
        let [_, _, window] = stages(&scene);
        let (zoom, h) = (6u32, window.height());
        let (x0, y0) = (8u32, 8 + 12 * 2);
        // Pixmap rows run down from the top; the raster's run up.
        let at = |x: u32, y: u32| window.get(x, h - 1 - y);
        let mut colours = std::collections::BTreeSet::new();
        for by in 0..24 {
            for bx in 0..24 {
                // Inside each square, away from the frame's stroke.
                let (x, y) = (x0 + bx * zoom + 2, y0 + by * zoom + 2);
                let c = at(x, y);
                assert_eq!(at(x + 1, y + 1), c, "square ({bx}, {by})");
                colours.insert(c);
            }
        }
        assert!(
            colours.iter().filter(|c| PIECES.contains(c)).count() >= 2,
            "{colours:?}"
        );
    }
}
