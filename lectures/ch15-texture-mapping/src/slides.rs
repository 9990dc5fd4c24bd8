//! Figures for slides that have no crate of their own: gluing a texture
//! (4-6) and affine functions in 3D (14-15); `v/w` and `1/w` as affine
//! functions of window coordinates (19-23) are in `planes.rs`.

use crate::plots::line;
use canvas::tiny_skia::{Color, Pixmap};
use canvas::{BACKGROUND, Picture, Raster, draw_label, draw_text, figure, from_pixmap};
use glam::{DVec2, DVec3};
use scenes::Interpolation;
use scenes::Quad;

/// The point light of figure 01, in eye space: 0.9 above the quad, over
/// a point left of and below its centre, so that the shading visibly
/// changes across it.
fn point_light(quad: &Quad) -> DVec3 {
    let m = quad.model().as_dmat4();
    let normal = m.transform_vector3(DVec3::Z);
    m.transform_point3(DVec3::new(-0.3, -0.3, 0.0)) + 0.9 * normal
}

/// How much of the diffuse colour the point light leaves at texture
/// coordinates `uv` of the quad (a flat one: its own normal): Lambert's
/// `max(0, n · l)` with the light's falloff `1.2 / (1 + d² / 2)`, over a
/// little ambient light (at most 1).
pub fn light_at(quad: &Quad, uv: glam::Vec2) -> f64 {
    let m = quad.model().as_dmat4();
    let p = m.transform_point3(DVec3::new(
        2.0 * uv.x as f64 - 1.0,
        2.0 * uv.y as f64 - 1.0,
        0.0,
    ));
    let n = m.transform_vector3(DVec3::Z);
    let to_light = point_light(quad) - p;
    let d2 = to_light.length_squared();
    (0.15 + 0.85 * n.dot(to_light.normalize()).max(0.0) * 1.2 / (1.0 + d2 / 2.0)).min(1.0)
}

/// The two panels of figure 01: the texel at each pixel, and the texel
/// as diffuse colour lit by [`light_at`].
pub fn glued_panels() -> Result<[Raster<[u8; 3]>; 2], String> {
    let quad = Quad::default();
    let uv =
        affine::demo::render(&quad.scene(), Interpolation::Smooth).map_err(|e| e.to_string())?;
    let fetched = uv.map(|t| t.map_or(BACKGROUND, |t| canvas::checker(t, quad.checks)));
    let lit = uv.map(|t| {
        t.map_or(BACKGROUND, |t| {
            let k = light_at(&quad, t);
            canvas::checker(t, quad.checks).map(|c| (c as f64 * k).round() as u8)
        })
    });
    Ok([fetched, lit])
}

/// Slides 4-6: the texture fetched straight into the frame buffer, and the
/// same texels as the diffuse colour of a surface lit by a point light.
pub fn texture_as_colour() -> Result<Picture, String> {
    let [fetched, lit] = glued_panels()?;
    Ok(Picture::Rgb8(figure(
        "slides 4-6: a texture glued to two triangles by their texture coordinates",
        &[
            ("the texel straight to the frame buffer", &fetched),
            (
                "the same texel as diffuse colour, lit by a point light",
                &lit,
            ),
        ],
    )))
}

/// The two panels of figure 03: `(u, v)` as red and green, with a dark
/// line where `floor(checks u)` or `floor(checks v)` changes (the checks'
/// edges): straight lines in the correct panel, bent at the diagonal in
/// the affine one.
pub fn varying_panels() -> Result<[Raster<[u8; 3]>; 2], String> {
    let quad = Quad::default();
    let scene = quad.scene();
    let n = quad.checks as f32;
    let panel = |mode: Interpolation| -> Result<Raster<[u8; 3]>, String> {
        let uv = affine::demo::render(&scene, mode).map_err(|e| e.to_string())?;
        let cell = |i: u32, j: u32| {
            uv.get(i, j)
                .map(|t| ((t.x * n).floor() as i32, (t.y * n).floor() as i32))
        };
        let mut out = Raster::new(uv.width(), uv.height(), BACKGROUND);
        for j in 0..uv.height() {
            for i in 0..uv.width() {
                let Some(t) = uv.get(i, j) else { continue };
                let here = cell(i, j);
                let edge = (i + 1 < uv.width() && cell(i + 1, j).is_some_and(|c| Some(c) != here))
                    || (j + 1 < uv.height() && cell(i, j + 1).is_some_and(|c| Some(c) != here));
                let colour = [t.x, t.y, 0.0].map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8);
                out.set(i, j, if edge { [255, 255, 255] } else { colour });
            }
        }
        Ok(out)
    };
    Ok([
        panel(Interpolation::NoPerspective)?,
        panel(Interpolation::Smooth)?,
    ])
}

/// Slides 7-9: the varyings themselves as colour, with the checks' edges.
pub fn varyings_as_colour() -> Result<Picture, String> {
    let [affine, correct] = varying_panels()?;
    Ok(Picture::Rgb8(figure(
        "slides 7-9: (u, v) as (red, green), white where u or v crosses a multiple of 1/8",
        &[
            ("affine in window coordinates (wrong)", &affine),
            ("affine in object coordinates (correct)", &correct),
        ],
    )))
}

/// Figure 07's data: a triangle `t`, its unit normal `n` and centroid,
/// and three affine functions of `(x, y, z)` that take the same values at
/// its corners (and different ones at the point `n` above the centroid).
struct Three {
    t: [DVec3; 3],
    functions: Vec<affine::AffineFunction3>,
    n: DVec3,
    centroid: DVec3,
}

fn three_functions() -> Result<Three, String> {
    let t = [
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(2.0, 0.3, 0.1),
        DVec3::new(0.4, 1.8, -0.2),
    ];
    let values = [0.2, 0.9, 0.5];
    let n = (t[1] - t[0]).cross(t[2] - t[0]).normalize();
    let centroid = (t[0] + t[1] + t[2]) / 3.0;
    let functions = [-0.6, 0.0, 0.45]
        .iter()
        .map(|&off| {
            let apex = centroid + n;
            let at_apex = values.iter().sum::<f64>() / 3.0 + off;
            affine::interpolant_3d(
                [t[0], t[1], t[2], apex],
                [values[0], values[1], values[2], at_apex],
            )
            .ok_or("flat")
        })
        .collect::<Result<_, _>>()?;
    Ok(Three {
        t,
        functions,
        n,
        centroid,
    })
}

/// Slides 14-15: three values at a triangle's corners, and three of the
/// many affine functions of `(x, y, z)` that take them, plotted along the
/// line through the triangle's centroid along its normal: they differ off
/// the plane and agree on it.
pub fn affine_in_3d() -> Result<Picture, String> {
    let Three {
        t,
        functions,
        n,
        centroid,
    } = three_functions()?;
    let colours = [[200, 60, 60], [40, 120, 40], [60, 90, 200]];
    // Off the plane: along the normal through the centroid.
    let across = plot_lines(
        &functions,
        colours,
        |s| centroid + s * n,
        "distance from the plane along its normal",
        Some("the triangle's plane"),
    )?;
    // On the plane: along the line through v0 (at -1) and v1 (at 1).
    let along = plot_lines(
        &functions,
        colours,
        |s| (t[0] + t[1]) / 2.0 + s / 2.0 * (t[1] - t[0]),
        "along the line v0 v1 (v0 at -1, v1 at 1)",
        None,
    )?;
    Ok(Picture::Rgb8(figure(
        "slides 14-15: three affine v(x, y, z) with the same corner values",
        &[
            ("off the plane they differ (along its normal)", &across),
            ("on the plane they agree (one line: all three)", &along),
        ],
    )))
}

/// A plot of `functions` at the points `at(s)`, `s` from -1.5 to 1.5,
/// thick to thin so that lines that coincide all show; ticks on both
/// axes; `mark` labels the line `s = 0`.
fn plot_lines(
    functions: &[affine::AffineFunction3],
    colours: [[u8; 3]; 3],
    at: impl Fn(f64) -> DVec3,
    axis: &str,
    mark: Option<&str>,
) -> Result<Raster<[u8; 3]>, String> {
    let (w, h) = (460u32, 340u32);
    let mut plot = Pixmap::new(w, h).ok_or("plot")?;
    plot.fill(Color::WHITE);
    let (x0, x1, y0, y1) = (50.0, w as f64 - 20.0, 40.0, h as f64 - 50.0);
    let (v_lo, v_hi) = (-0.5, 1.5);
    // (s, v) to window points (y up): s across, v up.
    let to = |s: f64, v: f64| {
        DVec2::new(
            x0 + (s + 1.5) / 3.0 * (x1 - x0),
            h as f64 - y1 + (v - v_lo) / (v_hi - v_lo) * (y1 - y0),
        )
    };
    line(&mut plot, to(-1.5, v_lo), to(1.5, v_lo), [0; 3], 1.0);
    line(&mut plot, to(-1.5, v_lo), to(-1.5, v_hi), [0; 3], 1.0);
    for k in 0..=4 {
        let v = v_lo + k as f64 * 0.5;
        let p = to(-1.5, v);
        line(&mut plot, p, p - DVec2::new(5.0, 0.0), [0; 3], 1.0);
        draw_text(
            &mut plot,
            8,
            (h as f64 - p.y) as u32 - 4,
            1,
            &format!("{v:4.1}"),
            [0; 3],
        );
    }
    for k in 0..=6 {
        let s = -1.5 + k as f64 * 0.5;
        let p = to(s, v_lo);
        line(&mut plot, p, p - DVec2::new(0.0, 5.0), [0; 3], 1.0);
        let label = format!("{s}");
        let x = (p.x as u32).saturating_sub(canvas::text_width(&label, 1) / 2);
        draw_text(&mut plot, x, (h as f64 - p.y) as u32 + 8, 1, &label, [0; 3]);
    }
    draw_text(
        &mut plot,
        x0 as u32,
        h - 18,
        1,
        &format!("{axis} ->"),
        [0; 3],
    );
    if let Some(mark) = mark {
        line(&mut plot, to(0.0, v_lo), to(0.0, v_hi), [160; 3], 1.0);
        let p = to(0.0, v_hi);
        draw_label(
            &mut plot,
            p.x as u32 + 6,
            (h as f64 - p.y) as u32,
            1,
            mark,
            [90; 3],
            [255; 3],
        );
    }
    for (f, (c, width)) in functions.iter().zip(colours.iter().zip([6.0, 3.5, 1.5])) {
        let v = |s: f64| f.eval(at(s));
        line(&mut plot, to(-1.5, v(-1.5)), to(1.5, v(1.5)), *c, width);
    }
    Ok(from_pixmap(&plot))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Figure 07: the three functions agree on the triangle's plane (here
    /// along the line through v0 and v1, and at random points of the
    /// plane) and differ off it.
    #[test]
    fn three_affine_functions_agree_only_on_the_plane() {
        let Three {
            t,
            functions,
            n,
            centroid,
        } = three_functions().unwrap();
        for k in 0..40 {
            let (a, b) = (k as f64 / 7.0 - 2.0, (k % 9) as f64 / 3.0 - 1.0);
            let p = t[0] + a * (t[1] - t[0]) + b * (t[2] - t[0]);
            let v: Vec<f64> = functions.iter().map(|f| f.eval(p)).collect();
            assert!(v.iter().all(|x| (x - v[0]).abs() < 1e-9), "{v:?} at {p}");
        }
        let off: Vec<f64> = functions
            .iter()
            .map(|f| f.eval(centroid + 1.5 * n))
            .collect();
        let spread = off.iter().cloned().fold(f64::MIN, f64::max)
            - off.iter().cloned().fold(f64::MAX, f64::min);
        assert!(spread > 0.5, "{off:?}");
    }

    /// Figure 01: the lit panel is the fetched panel's own colours, each
    /// scaled by the light there (`k` in `(0, 1]`), and the light changes
    /// visibly across the quad.
    #[test]
    fn the_lit_panel_shades_the_same_texels() {
        let [fetched, lit] = glued_panels().unwrap();
        let (mut lo, mut hi) = (f64::MAX, 0f64);
        for (f, l) in fetched.pixels().iter().zip(lit.pixels()) {
            if *f == BACKGROUND {
                assert_eq!(l, f);
                continue;
            }
            let k = l[0] as f64 / f[0] as f64;
            assert!(k > 0.0 && k <= 1.0 + 1e-9, "{f:?} lit as {l:?}");
            assert!(
                l.iter()
                    .zip(f)
                    .all(|(a, b)| (*a as f64 - *b as f64 * k).abs() <= 1.0)
            );
            if f[0] > 200 {
                lo = lo.min(k);
                hi = hi.max(k);
            }
        }
        assert!(hi - lo > 0.3, "the light only ranges over {lo}..{hi}");
    }

    /// Figure 03: the line `u = 1/2` runs straight up the centre column in
    /// the correct panel (the quad is symmetric about it) and bends in the
    /// affine one.
    #[test]
    fn the_line_u_one_half_bends_only_in_the_affine_panel() {
        let quad = Quad::default();
        let scene = quad.scene();
        let drift = |mode: Interpolation| {
            let uv = affine::demo::render(&scene, mode).unwrap();
            let centre = quad.width as f64 / 2.0;
            (0..quad.height)
                .filter_map(|j| (0..quad.width).find(|&i| uv.get(i, j).is_some_and(|t| t.x >= 0.5)))
                .map(|i| (i as f64 - centre).abs())
                .fold(0f64, f64::max)
        };
        assert!(
            drift(Interpolation::Smooth) <= 1.0,
            "{}",
            drift(Interpolation::Smooth)
        );
        assert!(
            drift(Interpolation::NoPerspective) > 5.0,
            "{}",
            drift(Interpolation::NoPerspective)
        );
        let [affine, correct] = varying_panels().unwrap();
        let white =
            |r: &Raster<[u8; 3]>| r.pixels().iter().filter(|p| **p == [255, 255, 255]).count();
        assert!(white(&affine) > 1000 && white(&correct) > 1000);
    }
}
