//! 2D textures read from files (`SCENES.md`, "Textures read from files"):
//! PNG or JPEG, RGB or RGBA (alpha ignored), rows flipped so that row 0 is
//! the file's bottom row, as OpenGL programs upload them.

use crate::Raster;
use std::path::Path;

/// Largest side of a texture read from a file, in pixels.
pub const MAX_TEXTURE_SIDE: u32 = 8192;
/// The most a decoder may allocate for one texture.
pub const MAX_TEXTURE_BYTES: u64 = 512 * 1024 * 1024;

/// The texture in the file at `path`; `what` names it in the one-line
/// error ("texture", "normal map"). Only a regular file is opened (a FIFO
/// would block forever); a header claiming more than
/// [`MAX_TEXTURE_SIDE`] pixels a side is refused before anything large is
/// allocated.
pub fn read_texture(path: &Path, what: &str) -> Result<Raster<[u8; 3]>, String> {
    let fail = |why: String| format!("cannot read {what} {}: {why}", path.display());
    let meta = std::fs::metadata(path).map_err(|e| fail(e.to_string()))?;
    if !meta.is_file() {
        return Err(fail("not a regular file".into()));
    }
    let file = std::fs::File::open(path).map_err(|e| fail(e.to_string()))?;
    decode_texture(
        std::io::BufReader::new(file),
        &path.display().to_string(),
        what,
    )
}

/// [`read_texture`] from any reader (`name` is for messages).
pub fn decode_texture<R: std::io::BufRead + std::io::Seek>(
    source: R,
    name: &str,
    what: &str,
) -> Result<Raster<[u8; 3]>, String> {
    let fail = |why: String| format!("cannot read {what} {name}: {why}");
    let mut reader = image::ImageReader::new(source)
        .with_guessed_format()
        .map_err(|e| fail(e.to_string()))?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_TEXTURE_SIDE);
    limits.max_image_height = Some(MAX_TEXTURE_SIDE);
    limits.max_alloc = Some(MAX_TEXTURE_BYTES);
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
