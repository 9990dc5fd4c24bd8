//! Beyond the slides: how hardware and games lived with affine texture
//! mapping before the divide per pixel was cheap, measured.
//!
//! - **Subdivision** (as early consoles did): cut the quad into `k × k`
//!   pieces, each with its exact texture coordinates at its corners, and
//!   interpolate affinely inside each: the error falls as `1/k²`, the
//!   triangles grow as `2 k²`.
//! - **Spans** (as early PC games did): along each row, divide exactly
//!   every `L` pixels and step affinely in between: one divide per `L`
//!   pixels instead of one per pixel.

use crate::plots::line;
use canvas::tiny_skia::{Color, Pixmap};
use canvas::{Picture, Raster, UvBuffer, draw_text, figure, from_pixmap, shade_checker};
use glam::{DVec2, Vec2, Vec3};
use scenes::Interpolation;
use scenes::{Quad, Scene};

/// The quad turned about the vertical axis instead of tipped back, so that
/// `w` changes along every row (it is constant along the rows of the
/// tipped quad, where spans would be exact).
pub fn turned(quad: &Quad) -> Scene {
    let mut scene = quad.scene();
    scene.model_view = glam::Mat4::from_translation(Vec3::new(0.0, 0.0, -quad.distance))
        * glam::Mat4::from_rotation_y(quad.tilt_deg.to_radians());
    scene
}

/// `scene`'s unit square cut into `k × k` pieces with exact texture coordinates.
pub fn subdivided(scene: &Scene, k: usize) -> Scene {
    let mut scene = scene.clone();
    let (mut positions, mut tex_coords, mut triangles) = (Vec::new(), Vec::new(), Vec::new());
    for b in 0..=k {
        for a in 0..=k {
            let t = Vec2::new(a as f32 / k as f32, b as f32 / k as f32);
            tex_coords.push(t);
            positions.push(Vec3::new(2.0 * t.x - 1.0, 2.0 * t.y - 1.0, 0.0));
        }
    }
    let at = |a: usize, b: usize| b * (k + 1) + a;
    for b in 0..k {
        for a in 0..k {
            triangles.push([at(a, b), at(a + 1, b), at(a + 1, b + 1)]);
            triangles.push([at(a, b), at(a + 1, b + 1), at(a, b + 1)]);
        }
    }
    (scene.positions, scene.tex_coords, scene.triangles) = (positions, tex_coords, triangles);
    scene
}

/// The correct texture coordinates divided out only every `span` pixels
/// along each row of covered pixels, stepped linearly in between.
pub fn spans(correct: &UvBuffer, span: usize) -> UvBuffer {
    let mut out = correct.clone();
    for j in 0..correct.height() {
        let row = correct.row(j);
        let mut i = 0;
        while i < row.len() {
            if row[i].is_none() {
                i += 1;
                continue;
            }
            let start = i;
            while i < row.len() && row[i].is_some() {
                i += 1;
            }
            // The covered run start..i: exact at start, start + span, ..., and at its last pixel.
            let mut a = start;
            while a + 1 < i {
                let b = (a + span).min(i - 1);
                let (ua, ub) = (row[a].expect("covered"), row[b].expect("covered"));
                for x in a..=b {
                    let t = (x - a) as f32 / (b - a) as f32;
                    out.set(x as u32, j, Some(ua + t * (ub - ua)));
                }
                a = b;
            }
        }
    }
    out
}

/// Largest and mean `|uv - uv_correct|` (texture units) over the pixels both cover.
pub fn error(a: &UvBuffer, correct: &UvBuffer) -> (f64, f64) {
    let (mut max, mut sum, mut n) = (0f64, 0f64, 0usize);
    for (x, y) in a.pixels().iter().zip(correct.pixels()) {
        if let (Some(x), Some(y)) = (x, y) {
            let e = (*x - *y).abs().max_element() as f64;
            max = max.max(e);
            sum += e;
            n += 1;
        }
    }
    (max, sum / n.max(1) as f64)
}

/// The figure: the errors of both fixes against their cost, and a picture
/// of each at a middling setting.
pub fn historical_fixes() -> Result<Picture, String> {
    let quad = Quad::default();
    let base = turned(&quad);
    let correct =
        rational::demo::render(&base, Interpolation::Smooth).map_err(|e| e.to_string())?;
    let ks = [1usize, 2, 4, 8, 16, 32];
    let ls = [64usize, 32, 16, 8, 4, 2];
    let sub: Vec<(f64, f64)> = ks
        .iter()
        .map(|&k| {
            rational::demo::render(&subdivided(&base, k), Interpolation::NoPerspective)
                .map(|uv| error(&uv, &correct))
        })
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    let span: Vec<(f64, f64)> = ls
        .iter()
        .map(|&l| error(&spans(&correct, l), &correct))
        .collect();
    let plot_sub = log_plot(
        "k x k pieces (2 k^2 triangles)",
        &ks.map(|k| format!("{k}")),
        &sub,
    )?;
    let plot_span = log_plot(
        "a divide every L pixels",
        &ls.map(|l| format!("{l}")),
        &span,
    )?;
    // The pictures at the coarsest settings, where the error still shows.
    let two = rational::demo::render(&subdivided(&base, 2), Interpolation::NoPerspective)
        .map_err(|e| e.to_string())?;
    let sixty_four = spans(&correct, 64);
    let (two_error, span_error) = (error(&two, &correct).0, error(&sixty_four, &correct).0);
    let two = shade_checker(&two, quad.checks);
    let sixty_four = shade_checker(&sixty_four, quad.checks);
    let two_label = format!("2 x 2 pieces, affine in each: largest error {two_error:.2}");
    let span_label = format!("a divide every 64 pixels: largest error {span_error:.3}");
    Ok(Picture::Rgb8(figure(
        "beyond the slides: the quad turned 60 deg about y, subdivided into k x k pieces or divided exactly every L pixels of a row (error in texture units, log scale: red the largest, printed under each setting; blue the mean)",
        &[
            ("error against k", &plot_sub),
            ("error against L", &plot_span),
            (&two_label, &two),
            (&span_label, &sixty_four),
        ],
    )))
}

/// A small log-scale plot of `(max, mean)` errors over labelled settings.
fn log_plot(
    what: &str,
    labels: &[String],
    errors: &[(f64, f64)],
) -> Result<Raster<[u8; 3]>, String> {
    let (w, h) = (512u32, 512u32);
    let mut plot = Pixmap::new(w, h).ok_or("plot")?;
    plot.fill(Color::WHITE);
    let (x0, x1, y0, y1) = (80.0, w as f64 - 50.0, 40.0, h as f64 - 110.0);
    let (lo, hi) = (-5.0f64, 0.0f64); // log10 of the error
    let at = |k: usize, e: f64| {
        let x = x0 + k as f64 / (labels.len() - 1) as f64 * (x1 - x0);
        let y = y1 - ((e.max(1e-7).log10() - lo) / (hi - lo)).clamp(0.0, 1.0) * (y1 - y0);
        DVec2::new(x, h as f64 - y)
    };
    for p in lo as i32..=hi as i32 {
        let y = y1 - (p as f64 - lo) / (hi - lo) * (y1 - y0);
        line(
            &mut plot,
            DVec2::new(x0, h as f64 - y),
            DVec2::new(x1, h as f64 - y),
            [225; 3],
            1.0,
        );
        draw_text(&mut plot, 8, y as u32 - 8, 2, &format!("1e{p}"), [90; 3]);
    }
    for (series, colour) in [(0usize, [200, 60, 60]), (1, [60, 90, 200])] {
        let value = |k: usize| {
            if series == 0 {
                errors[k].0
            } else {
                errors[k].1
            }
        };
        for k in 1..labels.len() {
            line(
                &mut plot,
                at(k - 1, value(k - 1)),
                at(k, value(k)),
                colour,
                2.0,
            );
        }
    }
    for (k, label) in labels.iter().enumerate() {
        let p = at(k, 1e-7);
        let centred = |text: &str| (p.x as u32).saturating_sub(canvas::text_width(text, 2) / 2);
        draw_text(&mut plot, centred(label), y1 as u32 + 16, 2, label, [0; 3]);
        let text = format!("{:.0e}", errors[k].0);
        draw_text(
            &mut plot,
            centred(&text),
            y1 as u32 + 38 + 20 * (k as u32 % 2),
            2,
            &text,
            [200, 60, 60],
        );
    }
    draw_text(&mut plot, 8, h - 24, 2, what, [0; 3]);
    Ok(from_pixmap(&plot))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Figure 13's claims, from its data: the largest error falls as
    /// `1/k²` with subdivision and as `L²` with the span length (each
    /// halving divides it by about 4).
    #[test]
    fn errors_fall_as_the_square() {
        let base = turned(&Quad::default());
        let correct = rational::demo::render(&base, Interpolation::Smooth).unwrap();
        let sub = |k: usize| {
            error(
                &rational::demo::render(&subdivided(&base, k), Interpolation::NoPerspective)
                    .unwrap(),
                &correct,
            )
            .0
        };
        for k in [2, 4, 8] {
            let ratio = sub(k) / sub(2 * k);
            assert!((3.0..5.0).contains(&ratio), "k = {k}: {ratio}");
        }
        let span = |l: usize| error(&spans(&correct, l), &correct).0;
        for l in [16, 8] {
            let ratio = span(l) / span(l / 2);
            assert!((3.0..5.0).contains(&ratio), "L = {l}: {ratio}");
        }
    }
}
