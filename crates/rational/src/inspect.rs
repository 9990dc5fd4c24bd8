//! The pixel inspector of `cargo run -p rational -- --inspect X,Y`:
//! slides 25-29 at one pixel of the quad, number by number, in both modes.
//! Every value comes from [`crate::demo::render_seen`], the code that draws
//! the panels, at the moment it writes the pixel.

use crate::TriangleVaryings;
use crate::drawing::{Seen, render_seen};
use scenes::comparison::{Inspect, Inspector};
use scenes::inspection::{
    Inspection, Line, Value, texel_line, triangle_line, two_panels, window_line,
};
use scenes::{Interpolation, NeedsClipping, Scene};

/// How the inspector writes a varying: its JSON key, and its symbol at
/// the pixel, at vertex `k`, over `w` at the pixel and at vertex `k`.
#[derive(Clone, Copy, Debug)]
pub struct Symbol {
    /// The JSON key (`uv`).
    pub key: &'static str,
    /// `(u, v)`.
    pub v: &'static str,
    /// `(u_k, v_k)`.
    pub v_k: &'static str,
    /// `(u/w, v/w)`.
    pub v_over_w: &'static str,
    /// `(u_k/w_k, v_k/w_k)`.
    pub v_k_over_w_k: &'static str,
}

/// The texture coordinates.
pub const UV: Symbol = Symbol {
    key: "uv",
    v: "(u, v)",
    v_k: "(u_k, v_k)",
    v_over_w: "(u/w, v/w)",
    v_k_over_w_k: "(u_k/w_k, v_k/w_k)",
};

/// Slides 25-29 for one fragment whose `N` varyings are written `symbol`:
/// their values at the vertices, the window weights,
/// and in `smooth` the internal variables `1/w`, `v/w`, their blends and
/// quotient; then the varyings at the pixel.
pub fn varying_lines<const N: usize>(
    mode: Interpolation,
    symbol: Symbol,
    varyings: &TriangleVaryings<N>,
    weights: [f64; 3],
    value: [f32; N],
) -> Vec<Line> {
    let (key, name) = (symbol.key, symbol.v);
    let l = weights;
    let table = |f: &dyn Fn(usize) -> Vec<f64>| Value::Table((0..3).map(f).collect());
    let v = varyings.vertices();
    let n = varyings.internal();
    let mut out = vec![
        Line::new(
            format!("{key}_at_vertices"),
            format!("{name} at the vertices"),
            table(&|k| v[k].to_vec()),
        ),
        Line::new(
            "weights",
            format!("window weights λ (sum {:.12})", l[0] + l[1] + l[2]),
            Value::Numbers(l.to_vec()),
        ),
    ];
    let here = Value::Numbers(value.map(f64::from).to_vec());
    match mode {
        Interpolation::NoPerspective => out.push(Line::new(
            key,
            format!("{name} = Σ λ_k {}", symbol.v_k),
            here,
        )),
        Interpolation::Smooth => {
            let blend = |f: &dyn Fn(usize) -> f64| (0..3).map(|k| l[k] * f(k)).sum::<f64>();
            let inv_w = blend(&|k| n[k].inv_w);
            let over_w: Vec<f64> = (0..N).map(|c| blend(&|k| n[k].v_over_w[c])).collect();
            out.extend([
                Line::new(
                    "inv_w_at_vertices",
                    "1/w at the vertices",
                    Value::Numbers(n.iter().map(|n| n.inv_w).collect()),
                ),
                Line::new(
                    format!("{key}_over_w_at_vertices"),
                    format!("{} at the vertices", symbol.v_over_w),
                    table(&|k| n[k].v_over_w.to_vec()),
                ),
                Line::new(
                    "inv_w",
                    "1/w = Σ λ_k (1/w_k), affine in window coordinates",
                    Value::Number(inv_w),
                ),
                Line::new(
                    format!("{key}_over_w"),
                    format!(
                        "{} = Σ λ_k {}, affine too",
                        symbol.v_over_w, symbol.v_k_over_w_k
                    ),
                    Value::Numbers(over_w),
                ),
                Line::new(key, format!("{name} = {} / (1/w)", symbol.v_over_w), here),
                Line::new(
                    "corrected_weights",
                    "the weights that amounts to, λ_k (1/w_k) / (1/w)",
                    Value::Numbers((0..3).map(|k| l[k] * n[k].inv_w / inv_w).collect()),
                ),
            ]);
        }
    }
    out
}

/// [`varying_lines`] of the texture coordinates `(u, v)`, then the
/// texel they address in a texture `texels` in size.
pub fn lines(
    mode: Interpolation,
    varyings: &TriangleVaryings<2>,
    weights: [f64; 3],
    value: [f32; 2],
    texels: (u32, u32),
) -> Vec<Line> {
    let mut out = varying_lines(mode, UV, varyings, weights, value);
    out.push(texel_line(value, texels));
    out
}

/// One panel's lines at the fragment `s`: its triangle, the window
/// coordinates and `w` at its vertices, then [`lines`].
pub fn seen_lines(mode: Interpolation, s: &Seen, texels: (u32, u32)) -> Vec<Line> {
    let mut out = vec![
        triangle_line(s.triangle),
        window_line(s.window),
        Line::new(
            "w",
            "w at the vertices (clip coordinates)",
            Value::Numbers(s.w.to_vec()),
        ),
    ];
    let (weights, value) = (s.fragment.weights, s.value);
    out.extend(lines(mode, &s.varyings, weights, value, texels));
    out
}

/// The pixel inspector: [`render_seen`]'s fragment at the pixel, laid out
/// by [`seen_lines`].
pub const INSPECTOR: Inspector<Seen> = Inspector::new(
    |scene, mode, o| render_seen(scene, mode, o),
    seen_lines,
    |s| ((s.fragment.i, s.fragment.j), s.value),
);

/// Both panels at `at` as `cargo run -p rational -- --inspect X,Y` prints
/// them (the checkerboard's texels: `texels`), without the colour lines.
pub fn inspection(
    scene: &Scene,
    texels: (u32, u32),
    at: (u32, u32),
) -> Result<Inspection, NeedsClipping> {
    let titles = crate::drawing::LABELS;
    two_panels(at, titles, texels, |mode| {
        INSPECTOR.panel(scene, mode, at, texels)
    })
}
