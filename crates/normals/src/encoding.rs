//! The reference solution of the exercises: a unit normal to a texel and
//! back (slide 33), and the tangent frame of a textured triangle. The
//! student's version of this file is `exercise.rs`.

use crate::TangentFrame;
use glam::{DMat2, DVec2, DVec3};

/// Exercise 1 (slide 33): the texel that stores the normal `n`, with
/// `max + 1` levels a channel (255 for 8 bits, 65535 for 16):
/// `rgb = round((n̂ / 2 + 1/2) · max)` per channel, `n̂ = n / |n|`.
/// `None` for a zero or non-finite `n`.
///
/// ```
/// assert_eq!(normals::encode(glam::DVec3::Z, 255), Some([128, 128, 255]));
/// ```
pub fn encode(n: glam::DVec3, max: u32) -> Option<[u32; 3]> {
    let n = n.try_normalize()?;
    let channel = |x: f64| ((x / 2.0 + 0.5) * max as f64).round() as u32;
    Some([channel(n.x), channel(n.y), channel(n.z)])
}

/// Exercise 2 (slide 33): the normal a texel stores, `n = 2 c - 1` with
/// `c = code / max` per channel, renormalized (quantization shortens it).
/// `None` when a code exceeds `max` or the vector is zero.
///
/// ```
/// let n = normals::decode([128, 128, 255], 255).unwrap();
/// assert!((n - glam::DVec3::Z).length() < 0.01);
/// ```
pub fn decode(code: [u32; 3], max: u32) -> Option<glam::DVec3> {
    if max == 0 || code.iter().any(|&c| c > max) {
        return None;
    }
    let channel = |c: u32| 2.0 * c as f64 / max as f64 - 1.0;
    DVec3::new(channel(code[0]), channel(code[1]), channel(code[2])).try_normalize()
}

/// Exercise 3: the tangent frame of a triangle with positions `p` and
/// texture coordinates `uv`: `T = ∂p/∂u` and `B = ∂p/∂v`, the directions in
/// which the texture's `u` and `v` run across the surface.
///
/// Along the edges, `p_k - p_0 = T (u_k - u_0) + B (v_k - v_0)` for
/// `k = 1, 2`: a 2×2 system, `[T B] = [e1 e2] [Δuv1 Δuv2]⁻¹`. Then
/// `N = normalize(e1 × e2)`, `T` is made orthogonal to `N`
/// (Gram-Schmidt), and `B = ±N × T`, minus where the texture is mirrored
/// (`(N × T) · ∂p/∂v < 0`). `None` for a degenerate triangle or texture
/// mapping.
pub fn tangent_frame(p: [DVec3; 3], uv: [DVec2; 3]) -> Option<TangentFrame> {
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let duv = DMat2::from_cols(uv[1] - uv[0], uv[2] - uv[0]);
    if duv.determinant().abs() <= 1e-12 * (uv[1] - uv[0]).length() * (uv[2] - uv[0]).length() {
        return None;
    }
    let inv = duv.inverse();
    // [T B] = [e1 e2] inv, column by column.
    let dp_du = e1 * inv.x_axis.x + e2 * inv.x_axis.y;
    let dp_dv = e1 * inv.y_axis.x + e2 * inv.y_axis.y;
    let n = e1.cross(e2).try_normalize()?;
    let t = (dp_du - n * n.dot(dp_du)).try_normalize()?;
    let mirrored = n.cross(t).dot(dp_dv) < 0.0;
    let b = if mirrored { -n.cross(t) } else { n.cross(t) };
    Some(TangentFrame { t, b, n, mirrored })
}
