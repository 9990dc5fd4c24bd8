//! Beyond the slides: sampling at grazing angles. Far down the floor one
//! pixel covers many texels; nearest and bilinear sampling pick one (or
//! four) of them and alias. A mipmap keeps the texture at every halved
//! size, and trilinear filtering reads the level whose texels are about a
//! pixel big, chosen from the screen-space derivatives of `(u, v)`
//! (resampling, Gortler's chapter 18).

use canvas::{BACKGROUND, Mipmap, Picture, Raster, figure, lod};
use glam::Vec2;
use scenes::Floor;
use scenes::comparison::Mode;

/// The figure: the floor sampled three ways.
pub fn grazing_angles() -> Result<Picture, String> {
    let floor = Floor {
        checks: 64,
        ..Floor::default()
    };
    let uv = clipping::demo::render(&floor.scene(), Mode::Correct).map_err(|e| e.to_string())?;
    let map = Mipmap::checkerboard(1024, floor.checks);
    let shade = |f: &dyn Fn(u32, u32, Vec2) -> [f32; 3]| -> Raster<[u8; 3]> {
        let mut out = Raster::new(floor.width, floor.height, BACKGROUND);
        for j in 0..floor.height {
            for i in 0..floor.width {
                if let Some(t) = uv.get(i, j) {
                    out.set(i, j, f(i, j, t).map(|c| c.round().clamp(0.0, 255.0) as u8));
                }
            }
        }
        out
    };
    let nearest = shade(&|_, _, t| map.nearest(t));
    let bilinear = shade(&|_, _, t| map.bilinear(0, t));
    let trilinear = shade(&|i, j, t| map.trilinear(lod(&uv, i, j, map.size()).unwrap_or(0.0), t));
    Ok(Picture::Rgb8(figure(
        "beyond the slides: the floor's far half, sampled three ways (a 1024 x 1024 checkerboard texture, 64 checks)",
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
