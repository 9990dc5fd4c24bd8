//! Slides 19-23 as a picture: over the tilted quad, `v/w` and `1/w` are
//! planes over the window (affine in window coordinates) and `v` is not.

use crate::plots::mix;
use canvas::{BACKGROUND, Picture, Raster, figure};
use glam::DVec2;
use scenes::{Interpolation, Quad};

/// Figure 09's data: `(v, 1/w)` at every covered pixel of `quad`'s first
/// triangle's plane (the whole quad), `v` as drawn and `w` at the point
/// the pixel sees.
fn window_field(quad: &Quad) -> Result<Raster<Option<(f64, f64)>>, String> {
    let scene = quad.scene();
    let uv = rational::demo::render(&scene, Interpolation::Smooth).map_err(|e| e.to_string())?;
    let pm = scene.clip_from_object().as_dmat4();
    let object_from_ndc = pm.inverse();
    let object = [0, 1, 2].map(|k| scene.positions[k].as_dvec3());
    let mut field = Raster::new(quad.width, quad.height, None);
    for j in 0..quad.height {
        for i in 0..quad.width {
            if let Some(t) = uv.get(i, j) {
                let c = DVec2::new(i as f64 + 0.5, j as f64 + 0.5);
                if let Some(p) =
                    affine::seen_through(object_from_ndc, object, scene.viewport.ndc(c))
                {
                    field.set(i, j, Some((t.y as f64, 1.0 / (pm * p.extend(1.0)).w)));
                }
            }
        }
    }
    Ok(field)
}

/// Slides 19-23: over the tilted quad, the texture coordinate `v` (correct)
/// has level lines that crowd towards the horizon, while `v/w` and `1/w`
/// have level lines that are straight, parallel and evenly spaced: they
/// are affine in window coordinates.
pub fn planes_in_window_space() -> Result<Picture, String> {
    let quad = Quad::default();
    let field = window_field(&quad)?;
    let max_inv_w = field
        .pixels()
        .iter()
        .flatten()
        .map(|p| p.1)
        .fold(0.0, f64::max);
    let shade = |value: &dyn Fn((f64, f64)) -> f64| -> Raster<[u8; 3]> {
        let level = |p: Option<(f64, f64)>| p.map(|p| (value(p) * 10.0).floor());
        let mut out = Raster::new(quad.width, quad.height, BACKGROUND);
        for j in 0..quad.height {
            for i in 0..quad.width {
                let Some(p) = field.get(i, j) else { continue };
                let here = level(Some(p));
                let edge = (i + 1 < quad.width
                    && level(field.get(i + 1, j)).is_some_and(|l| Some(l) != here))
                    || (j + 1 < quad.height
                        && level(field.get(i, j + 1)).is_some_and(|l| Some(l) != here));
                let c = mix([40, 70, 170], [250, 210, 60], value(p).clamp(0.0, 1.0));
                out.set(i, j, if edge { [20, 20, 20] } else { c });
            }
        }
        out
    };
    let v = shade(&|(v, _)| v);
    let v_over_w = shade(&|(v, inv_w)| v * inv_w / max_inv_w);
    let inv_w = shade(&|(_, inv_w)| inv_w / max_inv_w);
    Ok(Picture::Rgb8(figure(
        "slides 19-23: what is affine in window coordinates (level lines every 0.1 of each value as shown)",
        &[
            ("v: not affine, its levels crowd", &v),
            ("v / w, over the largest 1 / w: affine", &v_over_w),
            ("1 / w, over its largest: affine", &inv_w),
        ],
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Figure 09's claim, from its data: `1/w` and `v/w` are affine in
    /// window coordinates (fixed by three pixels, they predict every other
    /// one), `v` is not.
    #[test]
    fn v_over_w_and_inv_w_are_planes_and_v_is_not() {
        let quad = Quad::default();
        let field = window_field(&quad).unwrap();
        let covered: Vec<(DVec2, (f64, f64))> = (0..quad.height)
            .flat_map(|j| (0..quad.width).map(move |i| (i, j)))
            .filter_map(|(i, j)| {
                field
                    .get(i, j)
                    .map(|p| (DVec2::new(i as f64 + 0.5, j as f64 + 0.5), p))
            })
            .collect();
        let (a, b, c) = (
            covered[0],
            covered[covered.len() / 2],
            covered[covered.len() - 1],
        );
        let worst = |f: &dyn Fn((f64, f64)) -> f64| {
            let g = affine::interpolant_2d([a.0, b.0, c.0], [f(a.1), f(b.1), f(c.1)]).unwrap();
            covered
                .iter()
                .map(|(p, x)| (g.eval(*p) - f(*x)).abs())
                .fold(0f64, f64::max)
        };
        let max_inv_w = covered.iter().map(|x| x.1.1).fold(0f64, f64::max);
        assert!(worst(&|(_, inv_w)| inv_w) < 1e-9 * max_inv_w);
        assert!(worst(&|(v, inv_w)| v * inv_w) < 1e-6 * max_inv_w);
        assert!(worst(&|(v, _)| v) > 0.05);
    }
}
