//! Figures that are plots rather than renders of a scene.

use affine::{AffineFunction2, interpolant_2d};
use canvas::tiny_skia::{Color, Paint, PathBuilder, Pixmap, Stroke, Transform};
use canvas::{Picture, Raster, draw_label, figure, from_pixmap, to_pixmap};
use glam::DVec2;

const SIZE: u32 = 384;
const TRIANGLE: [DVec2; 3] = [
    DVec2::new(60.0, 70.0),
    DVec2::new(330.0, 120.0),
    DVec2::new(170.0, 330.0),
];
const VALUES: [f64; 3] = [0.0, 1.0, 0.5];

/// Slides 11-13: the interpolant of three values over the whole window,
/// with its level lines (straight, parallel, evenly spaced: it is affine),
/// beside the three edge functions whose signs make the triangle.
pub fn affine_function() -> Result<Picture, String> {
    let v = interpolant_2d(TRIANGLE, VALUES).ok_or("the triangle is degenerate")?;
    let edges =
        [(0, 1), (1, 2), (2, 0)].map(|(p, q)| AffineFunction2::edge(TRIANGLE[p], TRIANGLE[q]));
    let inside = |p: DVec2| edges.iter().all(|e| e.eval(p) >= 0.0);
    let slope = DVec2::new(v.a, v.b).length();

    let field = Raster::new(SIZE, SIZE, [0u8; 3]);
    let mut left = field.clone();
    let mut right = field;
    for j in 0..SIZE {
        for i in 0..SIZE {
            let p = DVec2::new(i as f64 + 0.5, j as f64 + 0.5);
            // Distance in pixels to the nearest level v = k / 8.
            let steps = v.eval(p) * 8.0;
            let on_level_line = (steps - steps.round()).abs() / (8.0 * slope) < 1.1;
            let mut c = ramp(v.eval(p));
            if !inside(p) {
                c = mix(c, [255; 3], 0.55);
            }
            if on_level_line {
                c = mix(c, [0; 3], 0.7);
            }
            left.set(i, j, c);
            let positive = edges.iter().filter(|e| e.eval(p) >= 0.0).count();
            right.set(
                i,
                j,
                [
                    [250, 250, 250],
                    [225, 225, 225],
                    [195, 195, 195],
                    [150, 210, 150],
                ][positive],
            );
        }
    }

    let mut a = to_pixmap(&left).ok_or("empty panel")?;
    outline(&mut a);
    for (k, label) in ["v0 = 0", "v1 = 1", "v2 = 0.5"].iter().enumerate() {
        let p = TRIANGLE[k];
        let x = (p.x as u32).saturating_sub(20).min(SIZE - 80);
        let y = if k == 2 {
            SIZE - p.y as u32 - 22
        } else {
            SIZE - p.y as u32 + 8
        };
        draw_label(&mut a, x, y, 1, label, [0, 0, 0], [255, 255, 255]);
    }
    // Incremental evaluation along one row (slide 12): plug in once at the
    // row's first covered centre, then add a per pixel; a dot every 12 steps.
    let row_y = 160.5;
    let first = (0..SIZE)
        .map(|i| i as f64 + 0.5)
        .find(|&x| inside(DVec2::new(x, row_y)))
        .unwrap_or(0.5);
    let last = (0..SIZE)
        .rev()
        .map(|i| i as f64 + 0.5)
        .find(|&x| inside(DVec2::new(x, row_y)))
        .unwrap_or(first);
    let mut row = vec![0.0; (last - first) as usize + 1];
    affine::eval_row(&v, DVec2::new(first, row_y), &mut row);
    line(
        &mut a,
        DVec2::new(first, row_y),
        DVec2::new(last, row_y),
        [255, 255, 255],
        1.0,
    );
    for (k, value) in row.iter().enumerate().step_by(48) {
        let dot = DVec2::new(first + k as f64, row_y);
        line(
            &mut a,
            dot - DVec2::new(0.0, 3.0),
            dot + DVec2::new(0.0, 3.0),
            [255, 255, 255],
            3.0,
        );
        let label = format!("{value:.2}");
        let half = canvas::text_width(&label, 1) / 2;
        draw_label(
            &mut a,
            (dot.x as u32).saturating_sub(half),
            SIZE - row_y as u32 + 8,
            1,
            &label,
            [255, 255, 255],
            [60, 60, 60],
        );
    }
    draw_label(
        &mut a,
        8,
        8,
        1,
        &format!("white row: v(x+1, y) = v(x, y) + a, a = {:.4}", v.a),
        [0, 0, 0],
        [255, 255, 255],
    );
    let mut b = to_pixmap(&right).ok_or("empty panel")?;
    // E_k is the edge opposite p_k (barycentric's naming): 0 on the line
    // through p_{k+1} and p_{k+2}, positive towards p_k.
    for k in 0..3 {
        let (p, q) = (TRIANGLE[(k + 1) % 3], TRIANGLE[(k + 2) % 3]);
        let d = (q - p) * 4.0;
        line(&mut b, p - d, q + d, [200, 60, 60], 1.0);
        // The label outside the triangle, beside the edge's midpoint.
        let mid = (p + q) / 2.0;
        let away = (mid - TRIANGLE[k]).normalize() * 34.0;
        let label = format!("E{k} = 0");
        let at = mid + away;
        let x = (at.x as i64 - canvas::text_width(&label, 1) as i64 / 2).clamp(2, SIZE as i64 - 60);
        draw_label(
            &mut b,
            x as u32,
            SIZE - at.y as u32 - 4,
            1,
            &label,
            [160, 40, 40],
            [255, 255, 255],
        );
    }
    outline(&mut b);
    draw_label(
        &mut b,
        8,
        8,
        1,
        "green: E0, E1, E2 >= 0",
        [0, 0, 0],
        [255, 255, 255],
    );
    draw_label(
        &mut b,
        8,
        22,
        1,
        "E_k = 0 on the edge opposite v_k",
        [0, 0, 0],
        [255, 255, 255],
    );

    let title = "slides 11-13: v = a x + b y + c through three values; edge functions";
    Ok(Picture::Rgb8(figure(
        title,
        &[
            (
                "v over the whole plane, level lines every 1/8",
                &from_pixmap(&a),
            ),
            ("the three edge functions (affine too)", &from_pixmap(&b)),
        ],
    )))
}

/// A blue-to-yellow ramp over `[0, 1]`.
fn ramp(t: f64) -> [u8; 3] {
    let t = t.clamp(0.0, 1.0);
    mix([40, 70, 170], [250, 210, 60], t)
}

/// `a + (b - a) t`, per channel.
pub fn mix(a: [u8; 3], b: [u8; 3], t: f64) -> [u8; 3] {
    [0, 1, 2].map(|k| (a[k] as f64 + (b[k] as f64 - a[k] as f64) * t).round() as u8)
}

/// A line between two window points (y up) on a pixmap (y down).
pub fn line(pixmap: &mut Pixmap, p: DVec2, q: DVec2, rgb: [u8; 3], width: f32) {
    let h = pixmap.height() as f64;
    let mut path = PathBuilder::new();
    path.move_to(p.x as f32, (h - p.y) as f32);
    path.line_to(q.x as f32, (h - q.y) as f32);
    let Some(path) = path.finish() else { return };
    let mut paint = Paint::default();
    paint.set_color(Color::from_rgba8(rgb[0], rgb[1], rgb[2], 255));
    paint.anti_alias = true;
    let stroke = Stroke {
        width,
        ..Stroke::default()
    };
    pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
}

fn outline(pixmap: &mut Pixmap) {
    for k in 0..3 {
        line(pixmap, TRIANGLE[k], TRIANGLE[(k + 1) % 3], [0, 0, 0], 2.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Figure 05's claims, from its data: the white row's values, stepped
    /// by `a` from one plug-in, are the function's values there; and `E_k`
    /// vanishes on the edge opposite `v_k` and is positive at `v_k`.
    #[test]
    fn the_row_and_the_edge_functions_are_what_the_labels_say() {
        let v = interpolant_2d(TRIANGLE, VALUES).unwrap();
        let start = DVec2::new(100.5, 160.5);
        let mut row = vec![0.0; 150];
        affine::eval_row(&v, start, &mut row);
        for (k, x) in row.iter().enumerate() {
            assert!((x - v.eval(start + DVec2::new(k as f64, 0.0))).abs() < 1e-12);
        }
        for k in 0..3 {
            let e = AffineFunction2::edge(TRIANGLE[(k + 1) % 3], TRIANGLE[(k + 2) % 3]);
            assert!(e.eval(TRIANGLE[k]) > 0.0);
            assert!(
                e.eval(TRIANGLE[(k + 1) % 3]).abs() < 1e-9
                    && e.eval(TRIANGLE[(k + 2) % 3]).abs() < 1e-9
            );
        }
    }
}
