//! # canvas: where a panel is drawn
//!
//! *Floor: ground (support). Uses no crate of the workspace; every other crate uses it.*
//!
//! Support for every other crate of the workspace; nothing here is the
//! lecture's subject. It holds
//!
//! - [`Raster`], an image addressed the way OpenGL addresses the window:
//!   pixel `(i, j)` is column `i` from the left and row `j` **from the bottom**,
//!   and its centre is the window point `(i + 0.5, j + 0.5)`;
//! - the procedural checkerboard and the uv encoding of `SCENES.md`
//!   ([`checker`], [`uv_rgb16`]), and the shading of a buffer of texture
//!   coordinates into a picture ([`shade_checker`], [`shade_uv`]);
//! - [`figure`], panels side by side with a label over each (text from the
//!   public-domain 8x8 font of the `font8x8` crate, lines with `tiny-skia`);
//! - [`Picture`] and [`Picture::save`], which writes a PNG to a temporary file
//!   beside the target and renames it, so a failed run never leaves a
//!   half-written file.
//!
//! A PNG's first row is the top of the window (`j = height - 1`), so
//! [`Raster`] flips its rows when it becomes an image.

mod figure;
mod mipmap;
pub mod parallel;
mod png;
mod raster;
mod read;
mod texture;
pub mod unfinished;
pub mod widest;

pub use figure::{draw_label, draw_text, figure, from_pixmap, text_width, to_pixmap};
pub use mipmap::{Mipmap, UvLod, UvSteps, level_of_detail, rgb_bytes};
pub use png::{Picture, SaveError};
pub use raster::Raster;
pub use read::{
    MAX_TEXTURE_BYTES, MAX_TEXTURE_SIDE, decode_image, decode_texture, decode_texture_exposed,
    max_alloc, read_file, read_texture, read_texture_exposed, rgb8, tone_map, untone,
};
pub use texture::{
    BACKGROUND, DARK, LIGHT, UV_BACKGROUND, UvBuffer, checker, checker_four, nearest_four,
    round_byte, round_byte_f64, round_bytes, sample_nearest, set_uv, shade_checker, shade_texture,
    shade_uv, uv_rgb16,
};
pub use tiny_skia;

/// A path as messages show it: quoted, with a newline, a quote or a
/// byte that is not UTF-8 escaped, so that a message stays one line and
/// says exactly which file (`"out/x.png"`).
pub fn quoted(path: &std::path::Path) -> String {
    format!("{path:?}")
}

/// What the crate's tests share.
#[cfg(test)]
mod testing {
    /// A xorshift in `[lo, hi)`: the same cases every run.
    pub(crate) fn numbers(lo: f32, hi: f32) -> impl FnMut() -> f32 {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            lo + (hi - lo) * ((seed >> 40) as f32 / (1u64 << 24) as f32)
        }
    }
}
