//! The pixel inspector of `cargo run -p barycentric -- --inspect X,Y`: the
//! pixel's window weights `λ` (what the rasterizer hands it) and the 3D
//! barycentric coordinates `β` of the point seen there (slides 14-21).
//! Every value comes from [`crate::demo::render_seen`], the code that
//! draws the panels.

use crate::drawing::{Seen, render_seen};
use scenes::Interpolation;
use scenes::comparison::Inspector;
use scenes::inspection::{Line, Value, texel_line};

/// One panel's lines at the fragment `s`.
pub fn lines(mode: Interpolation, s: &Seen, texels: (u32, u32)) -> Vec<Line> {
    let rows = |r: Vec<Vec<f64>>| Value::Table(r);
    let l = s.fragment.weights;
    let mut out = vec![
        Line::new(
            "triangle",
            "triangle (its index in the scene)",
            Value::Count(s.triangle as u64),
        ),
        Line::new(
            "window",
            "window (x, y, z) at the vertices",
            rows(s.window.iter().map(|w| w.to_array().to_vec()).collect()),
        ),
        Line::new(
            "uv_at_vertices",
            "(u, v) at the vertices",
            rows(s.uv.iter().map(|t| t.to_array().to_vec()).collect()),
        ),
        Line::new(
            "weights",
            format!("window weights λ (sum {:.12})", l[0] + l[1] + l[2]),
            Value::Numbers(l.to_vec()),
        ),
    ];
    let uv = Value::Numbers(s.value.map(f64::from).to_vec());
    match mode {
        Interpolation::NoPerspective => {
            out.push(Line::new("uv", "(u, v) = Σ λ_k (u_k, v_k)", uv));
        }
        Interpolation::Smooth => {
            out.push(Line::new(
                "object",
                "object (x, y, z) at the vertices",
                rows(s.object.iter().map(|p| p.to_array().to_vec()).collect()),
            ));
            if let Some(p) = s.seen_point {
                out.push(Line::new(
                    "seen_point",
                    "the object point p seen through the pixel centre",
                    Value::Numbers(p.to_array().to_vec()),
                ));
            }
            let b = s.weights;
            out.push(Line::new(
                "barycentric_3d",
                format!(
                    "its barycentric coordinates β in 3D (sum {:.12})",
                    b[0] + b[1] + b[2]
                ),
                Value::Numbers(b.to_vec()),
            ));
            out.push(Line::new("uv", "(u, v) = Σ β_k (u_k, v_k)", uv));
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
        (self.fragment.i, self.fragment.j)
    }
    fn uv(&self) -> [f32; 2] {
        self.value
    }
}
