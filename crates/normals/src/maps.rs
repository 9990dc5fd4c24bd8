//! Normal maps as images: made from a height map, read from a file,
//! sampled at texture coordinates.

use crate::encode;
use canvas::Raster;
pub use canvas::sample_nearest;
use glam::DVec3;
use std::fmt;
use std::path::Path;

/// The largest side of a normal map read from a file, in pixels.
pub const MAX_SIDE: u32 = canvas::MAX_TEXTURE_SIDE;

/// The normal map of a height field `h` (one height a texel, row 0 at the
/// bottom), by central differences: `n = normalize(-s ∂h/∂x, -s ∂h/∂y, 1)`
/// with `∂h/∂x = (h[i+1] - h[i-1]) / 2` (clamped at the borders) and the
/// strength `s`, encoded in 8 bits. A flat field gives `(128, 128, 255)`.
pub fn normal_map_from_heights(h: &Raster<f32>, strength: f32) -> Raster<[u8; 3]> {
    let (w, ht) = (h.width(), h.height());
    let mut out = Raster::new(w, ht, [128, 128, 255]);
    let at = |i: i64, j: i64| {
        h.get(
            i.clamp(0, w as i64 - 1) as u32,
            j.clamp(0, ht as i64 - 1) as u32,
        ) as f64
    };
    for j in 0..ht {
        for i in 0..w {
            let (x, y) = (i as i64, j as i64);
            let dx = (at(x + 1, y) - at(x - 1, y)) / 2.0;
            let dy = (at(x, y + 1) - at(x, y - 1)) / 2.0;
            let s = strength as f64;
            let n = DVec3::new(-s * dx, -s * dy, 1.0);
            let code = encode(n, 255).unwrap_or([128, 128, 255]);
            out.set(i, j, code.map(|c| c as u8));
        }
    }
    out
}

/// The procedural map of the `bumps` scene: one bevelled tile per checker
/// square (`checks` a side, `texels` texels a tile), flat on top and
/// sloping down over the outer 15% to each edge, so that the lit
/// checkerboard shows as relief.
pub fn bevelled_tiles(checks: u32, texels: u32) -> Raster<[u8; 3]> {
    let side = checks * texels;
    let mut h = Raster::new(side, side, 0f32);
    for j in 0..side {
        for i in 0..side {
            let f = |k: u32| ((k % texels) as f32 + 0.5) / texels as f32; // position in the tile
            let edge = f(i).min(1.0 - f(i)).min(f(j)).min(1.0 - f(j)); // 0 at an edge, 0.5 in the middle
            h.set(i, j, (edge / 0.15).min(1.0));
        }
    }
    normal_map_from_heights(&h, texels as f32 * 0.15 * 0.5)
}

/// Why a normal map could not be read.
#[derive(Debug, Clone, PartialEq)]
pub struct MapError(pub String);

impl fmt::Display for MapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for MapError {}

/// A normal map read from a PNG file (RGB or RGBA; alpha ignored), rows
/// flipped so that row 0 is the bottom of the image, as OpenGL programs
/// upload it ([`canvas::read_texture`]). Refused before anything large is
/// allocated when the header claims more than [`MAX_SIDE`] pixels a side.
pub fn read_normal_map(path: &Path) -> Result<Raster<[u8; 3]>, MapError> {
    canvas::read_texture(path, "normal map").map_err(MapError)
}

/// [`read_normal_map`] from a file's bytes (`name` is for messages).
pub fn decode_normal_map(bytes: &[u8], name: &str) -> Result<Raster<[u8; 3]>, MapError> {
    canvas::decode_texture(bytes, name, "normal map").map_err(MapError)
}
