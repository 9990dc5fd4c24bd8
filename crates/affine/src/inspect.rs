//! The pixel inspector of `cargo run -p affine -- --inspect X,Y`: at one
//! pixel, the affine functions each panel evaluates there (slides 7-15,
//! 19-21) and what they give. Every value comes from
//! [`crate::demo::render_seen`], the code that draws the panels.

use crate::drawing::{Seen, render_seen};
use scenes::Interpolation;
use scenes::comparison::Inspector;
use scenes::inspection::{Line, Value, texel_line};

/// One panel's lines at the fragment `s`.
pub fn lines(mode: Interpolation, s: &Seen, texels: (u32, u32)) -> Vec<Line> {
    let rows = |r: Vec<Vec<f64>>| Value::Table(r);
    let mut out = vec![
        Line::new(
            "triangle",
            "triangle (its index in the scene)",
            Value::Count(s.triangle as u64),
        ),
        Line::new(
            "window",
            "window (x, y) at the vertices",
            rows(s.window.iter().map(|w| w.to_array().to_vec()).collect()),
        ),
        Line::new(
            "uv_at_vertices",
            "(u, v) at the vertices",
            rows(s.uv.iter().map(|t| t.to_array().to_vec()).collect()),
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
            out.push(Line::new(
                "object",
                "object (x, y, z) at the vertices",
                rows(s.object.iter().map(|p| p.to_array().to_vec()).collect()),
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
pub const INSPECTOR: Inspector<Seen> = Inspector {
    draw: render_seen,
    lines,
};

/// The inspector finds a fragment by its pixel and reads its `(u, v)`.
impl scenes::inspection::Observed for Seen {
    fn pixel(&self) -> (u32, u32) {
        self.at
    }
    fn uv(&self) -> [f32; 2] {
        self.value
    }
}
