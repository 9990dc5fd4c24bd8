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
/// and renamed, like every PNG here.
pub fn write(path: &Path) -> Result<(), String> {
    let tmp = path.with_extension("gif.tmp");
    let file =
        std::fs::File::create(&tmp).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    let mut encoder = GifEncoder::new_with_speed(file, 30);
    encoder
        .set_repeat(Repeat::Infinite)
        .map_err(|e| e.to_string())?;
    for k in 0..=20 {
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
            return Err("the figure is 8-bit".into());
        };
        let rgba = RgbaImage::from_fn(rgb.width(), rgb.height(), |x, y| {
            let [r, g, b] = rgb.get_pixel(x, y).0;
            image::Rgba([r, g, b, 255])
        });
        let delay = Delay::from_numer_denom_ms(if k == 0 || k == 20 { 900 } else { 120 }, 1);
        encoder
            .encode_frame(Frame::from_parts(rgba, 0, 0, delay))
            .map_err(|e| e.to_string())?;
    }
    drop(encoder);
    std::fs::rename(&tmp, path).map_err(|e| format!("cannot write {}: {e}", path.display()))
}
