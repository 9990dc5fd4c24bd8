//! Beyond the slides: the quad tilting from 0° to 80°, the affine and the
//! correct panel side by side, as an animated GIF.

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};
use scenes::{Comparison, Quad, SceneRequest, View};
use std::path::Path;

/// The file name of the animation under `out/ch15/`.
pub const NAME: &str = "slides-07-09-beyond-the-slides-the-quad-tilting.gif";

/// Writes the animation: 21 frames, tilt 0° to 80° in steps of 4°, each
/// the `affine` figure at 256 x 256 panels; written to a temporary file
/// (exclusive, unpredictable name) and renamed, like every PNG here.
pub fn write(path: &Path) -> Result<(), String> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    // Created exclusively under an unpredictable name, removed on any error.
    let tmp = canvas::unfinished::temporary_in(dir, ".ch15-gif-", "")
        .map_err(|e| format!("cannot write in {}: {e}", dir.display()))?;
    let _listed = canvas::unfinished::Unfinished::new(tmp.path());
    let mut encoder = GifEncoder::new_with_speed(tmp.as_file(), 30);
    encoder
        .set_repeat(Repeat::Infinite)
        .map_err(|e| e.to_string())?;
    // The frames drawn on every core, then encoded in order.
    let frames = canvas::parallel::each(21, |k| {
        let quad = Quad {
            width: 256,
            height: 256,
            tilt_deg: (4 * k) as f32,
            ..Quad::default()
        };
        let view = View::of(SceneRequest::Quad(quad));
        let canvas::Picture::Rgb8(rgb) = affine::demo::COMPARISON
            .figure(&view)
            .map_err(|e| e.to_string())?
        else {
            return Err("the figure is 8-bit".to_string());
        };
        Ok(RgbaImage::from_fn(rgb.width(), rgb.height(), |x, y| {
            let [r, g, b] = rgb.get_pixel(x, y).0;
            image::Rgba([r, g, b, 255])
        }))
    });
    for (k, rgba) in frames.into_iter().enumerate() {
        let delay = Delay::from_numer_denom_ms(if k == 0 || k == 20 { 900 } else { 120 }, 1);
        encoder
            .encode_frame(Frame::from_parts(rgba?, 0, 0, delay))
            .map_err(|e| e.to_string())?;
    }
    drop(encoder);
    tmp.persist(path)
        .map(drop)
        .map_err(|e| format!("cannot write {}: {}", path.display(), e.error))
}
