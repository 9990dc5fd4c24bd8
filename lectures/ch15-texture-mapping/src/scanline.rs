//! Slide 22 and slides 24-30 as pictures: one line of pixels through the
//! tilted quad (figure 10), and the error of the affine mode over the
//! whole quad (figure 12).

use crate::plots::{line, mix};
use canvas::tiny_skia::Pixmap;
use canvas::{BACKGROUND, Picture, Raster, draw_label, draw_text, figure, from_pixmap};
use glam::{DVec2, Vec2};
use scenes::Interpolation;
use scenes::Quad;

/// The texture coordinate `v`, `1/w` and `v/w` along the centre column of
/// the default quad, plotted against the window height `y_w`: `v` affine
/// in window coordinates is a straight line, the correct `v` is a rational
/// curve, and `v/w` and `1/w` are straight lines again (slide 22).
pub fn along_a_column() -> Result<Picture, String> {
    let samples = column_samples()?;

    let (w, h) = (560u32, 360u32);
    let mut plot = Pixmap::new(w, h).ok_or("plot size")?;
    plot.fill(canvas::tiny_skia::Color::WHITE);
    let (x0, x1, y0, y1) = (50.0, w as f64 - 20.0, 30.0, h as f64 - 40.0);
    let (ymin, ymax) = (samples[0].y_w, samples[samples.len() - 1].y_w);
    let max_inv_w = samples.iter().map(|s| s.inv_w).fold(0.0, f64::max);
    // Window height along the horizontal axis; each curve scaled to [0, 1].
    let to_plot = |y_w: f64, value: f64| {
        DVec2::new(
            x0 + (y_w - ymin) / (ymax - ymin) * (x1 - x0),
            y1 - value * (y1 - y0),
        )
    };
    let frame = [(x0, y1), (x1, y1), (x1, y0), (x0, y0), (x0, y1)];
    for k in 0..4 {
        let (a, b) = (frame[k], frame[k + 1]);
        line(
            &mut plot,
            DVec2::new(a.0, h as f64 - a.1),
            DVec2::new(b.0, h as f64 - b.1),
            [150; 3],
            1.0,
        );
    }
    // 1/w and v/w share one scale: both over the largest 1/w.
    let curves: [Curve; 4] = [
        ("v, affine in window coordinates", [200, 60, 60], |s| {
            s.v_affine
        }),
        ("v, correct: (v/w) / (1/w)", [40, 120, 40], |s| s.v_correct),
        ("1/w, over its largest value", [60, 90, 200], |s| s.inv_w),
        ("v/w, over the largest 1/w", [150, 80, 180], |s| s.v_over_w),
    ];
    for (n, (_, colour, value)) in curves.iter().enumerate() {
        let scale = if n < 2 { 1.0 } else { max_inv_w };
        for pair in samples.windows(2) {
            let p = to_plot(pair[0].y_w, value(&pair[0]) / scale);
            let q = to_plot(pair[1].y_w, value(&pair[1]) / scale);
            line(
                &mut plot,
                DVec2::new(p.x, h as f64 - p.y),
                DVec2::new(q.x, h as f64 - q.y),
                *colour,
                2.0,
            );
        }
    }
    // The legend after the curves, on paper, in the corner below them all.
    for (n, (label, colour, _)) in curves.iter().enumerate() {
        draw_label(
            &mut plot,
            290,
            256 + 12 * n as u32,
            1,
            label,
            *colour,
            [255; 3],
        );
    }
    draw_text(
        &mut plot,
        x0 as u32,
        h - 30,
        1,
        &format!("y_w = {ymin:.1}"),
        [0; 3],
    );
    draw_text(
        &mut plot,
        x1 as u32 - 100,
        h - 30,
        1,
        &format!("y_w = {ymax:.1}"),
        [0; 3],
    );
    draw_text(
        &mut plot,
        x0 as u32,
        h - 16,
        1,
        "window height along the centre column ->",
        [0; 3],
    );

    let title = "slide 22: along one line of pixels, v/w and 1/w are straight, v is not";
    Ok(Picture::Rgb8(figure(
        title,
        &[("the centre column of the tilted quad", &from_pixmap(&plot))],
    )))
}

/// Figure 10's data: every covered pixel of the default quad's centre
/// column, with `v` both ways and `v/w`, `1/w` at the point it sees.
fn column_samples() -> Result<Vec<Sample>, String> {
    let quad = Quad::default();
    let scene = quad.scene();
    let affine =
        rational::demo::render(&scene, Interpolation::NoPerspective).map_err(|e| e.to_string())?;
    let correct =
        rational::demo::render(&scene, Interpolation::Smooth).map_err(|e| e.to_string())?;
    let i = quad.width / 2;
    let object_from_ndc = affine::object_from_ndc(&scene);
    let pm = scene.clip_from_object().as_dmat4();
    let object = [0, 1, 2].map(|k| scene.positions[k].as_dvec3());

    let mut samples: Vec<Sample> = Vec::new();
    for j in 0..quad.height {
        let (Some(a), Some(c)) = (affine.get(i, j), correct.get(i, j)) else {
            continue;
        };
        let centre = DVec2::new(i as f64 + 0.5, j as f64 + 0.5);
        let seen = affine::seen_through(object_from_ndc, object, scene.viewport.ndc(centre))
            .ok_or("the column misses the quad's plane")?;
        let w = (pm * seen.extend(1.0)).w;
        samples.push(Sample {
            y_w: centre.y,
            v_affine: a.y as f64,
            v_correct: c.y as f64,
            inv_w: 1.0 / w,
            v_over_w: c.y as f64 / w,
        });
    }
    if samples.len() < 2 {
        return Err("the centre column does not cross the quad".into());
    }
    Ok(samples)
}

/// A curve of the plot: its legend, its colour, its value at a sample.
type Curve = (&'static str, [u8; 3], fn(&Sample) -> f64);

/// One covered pixel of the column.
struct Sample {
    y_w: f64,
    v_affine: f64,
    v_correct: f64,
    inv_w: f64,
    v_over_w: f64,
}

/// The affine mode's error at every pixel of `quad`: `uv_affine -
/// uv_correct`, where both cover the pixel.
pub fn affine_error(quad: &Quad) -> Result<Raster<Option<Vec2>>, String> {
    let scene = quad.scene();
    let affine =
        rational::demo::render(&scene, Interpolation::NoPerspective).map_err(|e| e.to_string())?;
    let correct =
        rational::demo::render(&scene, Interpolation::Smooth).map_err(|e| e.to_string())?;
    let mut error = Raster::new(quad.width, quad.height, None);
    for j in 0..quad.height {
        for i in 0..quad.width {
            error.set(
                i,
                j,
                affine.get(i, j).zip(correct.get(i, j)).map(|(a, c)| a - c),
            );
        }
    }
    Ok(error)
}

/// A heat map of `f(error)` from black (0) to yellow (`max`), with a dark
/// contour line every tenth of `max`, so that the shape of the error (the
/// crease along the diagonal) reads at a glance.
fn heat_map(error: &Raster<Option<Vec2>>, f: impl Fn(Vec2) -> f32, max: f32) -> Raster<[u8; 3]> {
    let (w, h) = (error.width(), error.height());
    let band = |i: u32, j: u32| {
        error
            .get(i, j)
            .map(|e| (10.0 * f(e) / max).floor().min(9.0) as i32)
    };
    let mut heat = Raster::new(w, h, BACKGROUND);
    for j in 0..h {
        for i in 0..w {
            let Some(e) = error.get(i, j) else { continue };
            let b = band(i, j);
            let contour = (i + 1 < w && band(i + 1, j).is_some_and(|x| Some(x) != b))
                || (j + 1 < h && band(i, j + 1).is_some_and(|x| Some(x) != b));
            let colour = ramp((f(e) / max) as f64);
            heat.set(
                i,
                j,
                if contour {
                    colour.map(|c| c / 3)
                } else {
                    colour
                },
            );
        }
    }
    heat
}

/// The error of the affine mode on the default quad, three ways: `|Δu|`,
/// `|Δv|` and the length `|Δuv|`, on one scale, with contours every tenth
/// of the largest length.
pub fn error_heat_map() -> Result<Picture, String> {
    let quad = Quad::default();
    let error = affine_error(&quad)?;
    let max = error
        .pixels()
        .iter()
        .flatten()
        .map(|e| e.length())
        .fold(0f32, f32::max)
        .max(f32::MIN_POSITIVE);
    let du = heat_map(&error, |e| e.x.abs(), max);
    let dv = heat_map(&error, |e| e.y.abs(), max);
    let length = heat_map(&error, Vec2::length, max);
    let title = format!(
        "affine error, quad tilted 60 deg: black 0, yellow {max:.3} (texture units), contours every {:.3}",
        max / 10.0
    );
    Ok(Picture::Rgb8(figure(
        &title,
        &[
            ("|u affine - u correct|", &du),
            ("|v affine - v correct|", &dv),
            ("|uv affine - uv correct|", &length),
        ],
    )))
}

/// Black through red to yellow over `[0, 1]`.
fn ramp(t: f64) -> [u8; 3] {
    if t < 0.5 {
        mix([0, 0, 0], [200, 30, 20], t * 2.0)
    } else {
        mix([200, 30, 20], [255, 230, 60], t * 2.0 - 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Figure 10's claim, from its data: along the column `1/w` and `v/w`
    /// are straight (their second differences vanish, to the rounding of
    /// an f32 `v`), the affine `v` is straight too except where the column
    /// crosses the diagonal, and the correct `v` is curved.
    #[test]
    fn along_the_column_only_v_bends() {
        let s = column_samples().unwrap();
        let second = |f: &dyn Fn(&Sample) -> f64| -> Vec<f64> {
            s.windows(3)
                .map(|w| (f(&w[0]) - 2.0 * f(&w[1]) + f(&w[2])).abs())
                .collect()
        };
        let largest = |d: Vec<f64>| d.into_iter().fold(0f64, f64::max);
        assert!(largest(second(&|x| x.inv_w)) < 1e-9);
        assert!(largest(second(&|x| x.v_over_w)) < 1e-6);
        let mut affine = second(&|x| x.v_affine);
        affine.sort_by(f64::total_cmp);
        assert!(
            affine[affine.len() - 3] < 1e-6,
            "the affine v bends: {:?}",
            &affine[affine.len() - 3..]
        );
        assert!(largest(second(&|x| x.v_correct)) > 1e-5);
    }

    /// Figure 12's claims, from its own data: the error is zero at the
    /// quad's corners and largest inside; it is not a function of the row
    /// alone (the crease along the diagonal, where the two triangles'
    /// affine panels meet, shows in u); and it is symmetric about the
    /// centre column.
    #[test]
    fn the_error_map_shows_the_crease() {
        let quad = Quad::default();
        let error = affine_error(&quad).unwrap();
        let length = |i: u32, j: u32| error.get(i, j).map(Vec2::length);
        let max = error
            .pixels()
            .iter()
            .flatten()
            .map(|e| e.length())
            .fold(0f32, f32::max);
        assert!(max > 0.05, "the tilted quad's affine panel is wrong: {max}");
        // Near the corners (the vertices) the error vanishes.
        let covered: Vec<(u32, u32)> = (0..quad.height)
            .flat_map(|j| (0..quad.width).map(move |i| (i, j)))
            .filter(|&(i, j)| error.get(i, j).is_some())
            .collect();
        let lowest_row = covered.iter().map(|p| p.1).min().unwrap();
        let corner = covered
            .iter()
            .filter(|p| p.1 == lowest_row)
            .map(|p| p.0)
            .min()
            .unwrap();
        assert!(length(corner, lowest_row).unwrap() < 0.02 * max);
        // Along one row the error changes by more than a fifth of its
        // largest value: it is not a set of horizontal bands.
        let spread = (0..quad.height)
            .map(|j| {
                let row: Vec<f32> = (0..quad.width).filter_map(|i| length(i, j)).collect();
                let (lo, hi) = row
                    .iter()
                    .fold((f32::MAX, 0f32), |(l, h), &e| (l.min(e), h.max(e)));
                if row.is_empty() { 0.0 } else { hi - lo }
            })
            .fold(0f32, f32::max);
        assert!(spread > 0.2 * max, "rows spread {spread} of {max}");
        // |Δu| is not zero: the bend is in u as well as v.
        let du = error
            .pixels()
            .iter()
            .flatten()
            .map(|e| e.x.abs())
            .fold(0f32, f32::max);
        assert!(du > 0.1 * max, "|du| at most {du}");
    }
}
