//! Beyond the slides: sampling at grazing angles. Far down the floor one
//! pixel covers many texels; nearest and bilinear sampling pick one (or
//! four) of them and alias. A mipmap keeps the texture at every halved
//! size, and trilinear filtering reads the level whose texels are about a
//! pixel big, chosen from the screen-space derivatives of `(u, v)`
//! (resampling, Gortler's chapter 18).

use canvas::{BACKGROUND, Mipmap, Picture, Raster, UvSteps, figure};
use scenes::Floor;
use scenes::Interpolation;

const TITLE: &str = "beyond the slides: the floor sampled three ways from a 1024 x 1024 checkerboard texture of 64 checks; below each, the 64 rows under its horizon (the middle quarter), enlarged 4 x";

/// Rows between a panel and its enlarged strip, and the enlargement.
const ZOOM_GAP: u32 = 8;
const ZOOM: u32 = 4;

/// The figure: the floor sampled three ways.
pub fn grazing_angles() -> Result<Picture, String> {
    let [nearest, bilinear, trilinear] = sampled_three_ways()?;
    Ok(Picture::Rgb8(figure(
        TITLE,
        &[
            ("nearest: aliasing, moire", &nearest),
            ("bilinear: still aliasing far away", &bilinear),
            (
                "mipmapped, trilinear: the far checks blur to grey, as they should",
                &trilinear,
            ),
        ],
    )))
}

/// The three panels of the figure: nearest, bilinear, trilinear, each
/// with its enlarged strip under the horizon at the bottom.
fn sampled_three_ways() -> Result<[Raster<[u8; 3]>; 3], String> {
    let floor = Floor {
        checks: 64,
        ..Floor::default()
    };
    // Each pixel's (u, v) with its steps across its 2 x 2 quad (dFdx, dFdy).
    let uv = pipeline::demo::render_steps(&floor.scene(), Interpolation::Smooth)
        .map_err(|e| e.to_string())?;
    let map = Mipmap::checkerboard(1024, floor.checks);
    let shade = |f: &dyn Fn(UvSteps) -> [f32; 3]| -> Raster<[u8; 3]> {
        let mut out = Raster::new(floor.width, floor.height, BACKGROUND);
        for j in 0..floor.height {
            for i in 0..floor.width {
                if let Some(t) = uv.get(i, j) {
                    let [r, g, b] = f(t);
                    out.set(i, j, [r, g, b].map(canvas::round_byte));
                }
            }
        }
        out
    };
    // Where the three differ: the rows just below the horizon, where one
    // pixel covers many texels. Under each panel, the middle quarter of the
    // 64 rows below the horizon, enlarged 4 times.
    let horizon = (0..floor.height)
        .rev()
        .find(|&j| (0..floor.width).any(|i| uv.get(i, j).is_some()))
        .unwrap_or(0);
    let with_zoom = |full: Raster<[u8; 3]>| -> Raster<[u8; 3]> {
        let (w, h) = (full.width(), full.height());
        let mut out = Raster::new(w, h + ZOOM_GAP + 64 * ZOOM, [255, 255, 255]);
        for j in 0..h {
            for i in 0..w {
                out.set(i, j + ZOOM_GAP + 64 * ZOOM, full.get(i, j));
            }
        }
        let (i0, j0) = (w / 2 - w / 8, horizon.saturating_sub(63));
        for j in 0..64 * ZOOM {
            for i in 0..(w / 4) * ZOOM {
                let (si, sj) = (i0 + i / ZOOM, j0 + j / ZOOM);
                if si < w && sj < h && i < w {
                    out.set(i, j, full.get(si, sj));
                }
            }
        }
        out
    };
    let nearest = with_zoom(shade(&|t| map.nearest(t.uv)));
    let bilinear = with_zoom(shade(&|t| map.bilinear(0, t.uv)));
    let trilinear = with_zoom(shade(&|t| map.trilinear(t.lod(map.size()), t.uv)));
    Ok([nearest, bilinear, trilinear])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Figure 18's claim, from its panels: in the enlarged strip's top rows
    /// (the farthest floor) nearest and bilinear sampling still show
    /// full-contrast checks (aliasing), the mipmap blurs them towards grey.
    #[test]
    fn far_away_only_the_mipmap_turns_grey() {
        let panels = sampled_three_ways().unwrap();
        // Mean distance from mid-grey over the strip's top 16 enlarged rows.
        let contrast = |r: &Raster<[u8; 3]>| {
            let top = 64 * ZOOM;
            let rows = (top - 16 * ZOOM)..top;
            let values: Vec<f64> = rows
                .flat_map(|j| (0..r.width()).map(move |i| (i, j)))
                .map(|(i, j)| (r.get(i, j)[0] as f64 - 140.0).abs())
                .collect();
            values.iter().sum::<f64>() / values.len() as f64
        };
        let [n, b, t] = panels.each_ref().map(contrast);
        assert!(n > 70.0 && b > 50.0, "nearest {n}, bilinear {b}");
        assert!(t < 0.5 * b, "trilinear {t} against bilinear {b}");
    }
}
