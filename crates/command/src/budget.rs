//! The memory a request may take: refused before anything is allocated
//! when its panels and inputs would pass [`MAX_REQUEST_BYTES`].

use crate::grammar::Panel;
use crate::request::Request;

use scenes::Offer;
/// The most memory a request may take at its peak, in bytes.
pub const MAX_REQUEST_BYTES: u64 = 2_000_000_000;
/// What a request's inputs may take of that: a texture decoded within
/// [`canvas::MAX_TEXTURE_BYTES`] and its 8-bit copy, a normal map, six
/// cube faces.
pub const INPUT_BYTES: u64 = 750_000_000;

/// Refuses, before anything is drawn, a request whose panels would take
/// more than [`MAX_REQUEST_BYTES`] with its inputs: the offer's measured
/// bytes a pixel times the panel's pixels, plus [`INPUT_BYTES`].
pub(crate) fn within_memory(offer: &Offer, request: &Request) -> Result<(), String> {
    let (width, height) = request.view.scene.size();
    let figure = request.panel == Panel::Both;
    let per_pixel = u64::from(if figure {
        offer.memory.figure
    } else {
        offer.memory.panel
    });
    let need = u64::from(width) * u64::from(height) * per_pixel;
    let budget = MAX_REQUEST_BYTES - INPUT_BYTES;
    if need <= budget {
        return Ok(());
    }
    let side = ((budget / per_pixel) as f64).sqrt() as u64;
    let panel = if figure && offer.memory.panel < offer.memory.figure {
        " (or draw one --panel)"
    } else {
        ""
    };
    Err(format!(
        "--width {width} --height {height}: the {} would need about {:.2} GB with its inputs ({per_pixel} bytes a pixel), more than the {} GB a request may take: lower --width and --height to about {side} x {side}{panel}",
        if figure { "figure" } else { "panel" },
        (need + INPUT_BYTES) as f64 / 1e9,
        MAX_REQUEST_BYTES as f64 / 1e9,
    ))
}
