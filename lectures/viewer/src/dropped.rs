//! A file dropped on the window: an environment (a Radiance `.hdr` or
//! OpenEXR `.exr` cross, a
//! horizontal cross, 4 x 3 faces, or a folder of six faces) becomes the
//! cube map of `skybox` and `mirror`; any other picture (PNG or JPEG)
//! becomes the texture of `quad` and `floor`. The view switches to a scene
//! that shows it. A file that cannot be read changes nothing: its one-line
//! reason goes to the overlay.

use crate::{Assets, State};
use scenes::SceneName;
use std::path::Path;

/// Whether `path` names an environment rather than a 2D texture.
fn is_environment(path: &Path) -> bool {
    if path.is_dir() {
        return true;
    }
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("hdr") || e.eq_ignore_ascii_case("exr"))
    {
        return true;
    }
    // A horizontal cross: 4 faces wide and 3 high, its six cells beside the
    // faces each of one plain colour (a 4:3 photograph, as phones take
    // them, is not).
    let Ok(bytes) = canvas::read_file(path) else {
        return false;
    };
    let reader = image::ImageReader::new(std::io::Cursor::new(&bytes[..])).with_guessed_format();
    let Ok((w, h)) = reader
        .map_err(image::ImageError::from)
        .and_then(|r| r.into_dimensions())
    else {
        return false;
    };
    if w == 0 || 3 * w != 4 * h {
        return false;
    }
    let limit = 4 * cubemap::MAX_FACE;
    let Ok(img) = canvas::decode_image(&bytes, limit, limit).map(|i| i.into_rgb8()) else {
        return false;
    };
    let s = w / 4;
    let plain = |cx: u32, cy: u32| {
        let first = img.get_pixel(cx * s, cy * s);
        (0..s).all(|y| (0..s).all(|x| img.get_pixel(cx * s + x, cy * s + y) == first))
    };
    [(0, 0), (2, 0), (3, 0), (0, 2), (2, 2), (3, 2)]
        .iter()
        .all(|&(cx, cy)| plain(cx, cy))
}

/// The state and textures after `path` is dropped on the window showing
/// `state`, or why the file cannot be used (one line).
pub fn dropped(state: &State, path: &Path) -> Result<(State, Assets), String> {
    let mut next = state.clone();
    if is_environment(path) {
        if !next.view().has_environment() {
            next.scene = SceneName::Skybox;
        }
        next.view_mut().set_environment(Some(path.to_path_buf()));
    } else {
        if !next.view().has_texture() {
            next.scene = SceneName::Quad;
        }
        next.view_mut().texture = Some(path.to_path_buf());
    }
    let assets = Assets::load(&next)?;
    Ok((next, assets))
}
