//! The pixel inspector of `cargo run -p barycentric -- --inspect X,Y`: the
//! pixel's window weights `λ` (what the rasterizer hands it) and the 3D
//! barycentric coordinates `β` of the point seen there (slides 14-21).
//! Every value comes from [`crate::demo::render_seen`], the code that
//! draws the panels.

use crate::drawing::{Seen, render_seen, written};
use scenes::Interpolation;
use scenes::comparison::Inspector;
use scenes::inspection::{Line, Value, texel_line, triangle_line, window_line};

/// One panel's lines at the fragment `s`.
pub fn lines(mode: Interpolation, s: &Seen, texels: (u32, u32)) -> Vec<Line> {
    let l = s.fragment.weights;
    let mut out = vec![
        triangle_line(s.triangle),
        window_line(s.window),
        Line::table(
            "uv_at_vertices",
            "(u, v) at the vertices",
            s.uv.map(|t| t.to_array()),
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
            out.push(Line::table(
                "object",
                "object (x, y, z) at the vertices",
                s.object.map(|p| p.to_array()),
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
pub const INSPECTOR: Inspector<Seen> =
    Inspector::new(|scene, mode, o| render_seen(scene, mode, o), lines, written);
