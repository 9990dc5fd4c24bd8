//! The pixel inspector of `cargo run -p affine -- --inspect X,Y`: at one
//! pixel, the affine functions each panel evaluates there (slides 7-15,
//! 19-21) and what they give. Every value comes from
//! [`crate::demo::render_seen`], the code that draws the panels.

use crate::drawing::{Seen, render_seen, written};
use scenes::Interpolation;
use scenes::comparison::Inspector;
use scenes::inspection::{Line, Value, texel_line, triangle_line};

/// One panel's lines at the fragment `s`.
pub fn lines(mode: Interpolation, s: &Seen, texels: (u32, u32)) -> Vec<Line> {
    let mut out = vec![
        triangle_line(s.triangle),
        Line::table(
            "window",
            "window (x, y) at the vertices",
            s.window.map(|w| w.to_array()),
        ),
        Line::table(
            "uv_at_vertices",
            "(u, v) at the vertices",
            s.uv.map(|t| t.to_array()),
        ),
    ];
    let uv = Value::Numbers(s.value.map(f64::from).to_vec());
    match mode {
        Interpolation::NoPerspective => {
            for (name, f) in ["u", "v"].into_iter().zip(s.in_window) {
                out.push(Line::new(
                    format!("{name}_in_window"),
                    format!("{name} = a x + b y + c in window coordinates, (a, b, c)"),
                    Value::Numbers(vec![f.a, f.b, f.c]),
                ));
            }
            out.push(Line::new(
                "uv",
                "(u, v) at the centre (x, y) = (i + 0.5, j + 0.5), stepped by a along the row",
                uv,
            ));
        }
        Interpolation::Smooth => {
            out.push(Line::table(
                "object",
                "object (x, y, z) at the vertices",
                s.object.map(|p| p.to_array()),
            ));
            for (name, f) in ["u", "v"].into_iter().zip(s.in_object) {
                out.push(Line::new(
                    format!("{name}_in_object"),
                    format!("{name} = a x + b y + c z + d in object coordinates, (a, b, c, d)"),
                    Value::Numbers(vec![f.a, f.b, f.c, f.d]),
                ));
            }
            if let Some(p) = s.seen_point {
                out.push(Line::new(
                    "seen_point",
                    "the object point seen through the pixel centre",
                    Value::Numbers(p.to_array().to_vec()),
                ));
            }
            out.push(Line::new("uv", "(u, v) there", uv));
        }
    }
    out.push(texel_line(s.value, texels));
    out
}

/// The pixel inspector: [`render_seen`]'s fragment at the pixel, laid out
/// by [`lines`].
pub const INSPECTOR: Inspector<Seen> =
    Inspector::new(|scene, mode, o| render_seen(scene, mode, o), lines, written);
