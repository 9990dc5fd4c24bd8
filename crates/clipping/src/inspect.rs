//! The pixel inspector of `cargo run -p clipping -- --inspect X,Y`: at one
//! pixel of the floor, the triangle, the piece of it clipping kept (slides
//! 24-26), and the interpolation of slides 25-29 on that piece. Every
//! value comes from [`crate::demo::render_seen`], the code that draws the
//! panels.

use crate::ClipVertex;
use crate::drawing::{Seen, render_seen, written};
use rational::inspect::lines as uv_lines;
use scenes::Interpolation;
use scenes::comparison::Inspector;
use scenes::inspection::{Line, Value, triangle_line};

/// A clipped piece's lines: its triangle, which piece of how many, and
/// its vertices in clip coordinates.
pub fn piece_lines<const N: usize>(
    triangle: usize,
    piece: usize,
    pieces: usize,
    clip: &[ClipVertex<N>; 3],
) -> Vec<Line> {
    vec![
        triangle_line(triangle),
        Line::new(
            "piece",
            format!("piece after clipping (from 0, of {pieces})"),
            Value::Count(piece as u64),
        ),
        Line::new(
            "pieces",
            "pieces clipping made of the triangle",
            Value::Count(pieces as u64),
        ),
        Line::new(
            "clip",
            "clip (x, y, z, w) at the piece's vertices",
            Value::Table(clip.iter().map(|v| v.clip.to_array().to_vec()).collect()),
        ),
    ]
}

/// One panel's lines at the fragment `s`.
pub fn lines(mode: Interpolation, s: &Seen, texels: (u32, u32)) -> Vec<Line> {
    let mut out = piece_lines(s.triangle, s.piece, s.pieces, &s.clip);
    out.push(Line::table(
        "window",
        "window (x, y, z) = viewport(clip (x, y, z) / w)",
        s.window.map(|w| w.to_array()),
    ));
    let (weights, value) = (s.fragment.weights, s.value);
    out.extend(uv_lines(mode, &s.varyings, weights, value, texels));
    out
}

/// The pixel inspector: [`render_seen`]'s fragment at the pixel, laid out
/// by [`lines`].
pub const INSPECTOR: Inspector<Seen> = Inspector::new(
    |scene, mode, observe| {
        render_seen(scene, mode, observe);
        Ok(())
    },
    lines,
    written,
);
