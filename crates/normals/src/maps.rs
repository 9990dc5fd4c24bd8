//! Normal maps as images: made from a height map, read from a file,
//! sampled at texture coordinates.

use crate::encode;
use canvas::Raster;
use glam::{DVec3, Vec2};
use std::fmt;
use std::path::Path;

/// The largest side of a normal map read from a file, in pixels.
pub const MAX_SIDE: u32 = 8192;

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
/// upload it. Refused before anything large is allocated when the header
/// claims more than [`MAX_SIDE`] pixels a side.
pub fn read_normal_map(path: &Path) -> Result<Raster<[u8; 3]>, MapError> {
    let file = std::fs::File::open(path)
        .map_err(|e| MapError(format!("cannot read normal map {}: {e}", path.display())))?;
    decode_normal_map(std::io::BufReader::new(file), &path.display().to_string())
}

/// [`read_normal_map`] from any reader (`name` is for messages).
pub fn decode_normal_map<R: std::io::BufRead + std::io::Seek>(
    source: R,
    name: &str,
) -> Result<Raster<[u8; 3]>, MapError> {
    let fail = |why: String| MapError(format!("cannot read normal map {name}: {why}"));
    let mut reader = image::ImageReader::new(source)
        .with_guessed_format()
        .map_err(|e| fail(e.to_string()))?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_SIDE);
    limits.max_image_height = Some(MAX_SIDE);
    limits.max_alloc = Some(512 * 1024 * 1024);
    reader.limits(limits);
    let image = reader
        .decode()
        .map_err(|e| fail(e.to_string()))?
        .into_rgb8();
    let (w, h) = image.dimensions();
    let mut out = Raster::new(w, h, [0u8; 3]);
    for (x, y, p) in image.enumerate_pixels() {
        out.set(x, h - 1 - y, p.0);
    }
    Ok(out)
}

/// Nearest sampling of a 2D texture at `(u, v)` (`SCENES.md`): texel
/// `i = floor(u W)`, `j = floor(v H)`, each clamped to the image, row 0 at
/// the bottom.
pub fn sample_nearest(map: &Raster<[u8; 3]>, uv: Vec2) -> [u8; 3] {
    // `as u32` truncates, which floors every t >= 0 and sends t < 0 (and NaN)
    // to 0, the clamp: floor and clamp without a call into libm per pixel.
    let texel = |t: f32, n: u32| ((t * n as f32) as u32).min(n - 1);
    map.get(texel(uv.x, map.width()), texel(uv.y, map.height()))
}
