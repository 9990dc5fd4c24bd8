//! The reference solution of the exercises: the two interpolation modes
//! and the internal variables `v/w` and `1/w`. The student's version of
//! this file is `exercise.rs`.

use crate::Internal;

/// Exercise 1 (slide 7, the wrong way): GLSL's `noperspective`. Each
/// varying blended with the window barycentric weights,
/// `v = λ0 v0 + λ1 v1 + λ2 v2`: affine in window coordinates.
///
/// ```
/// let v = rational::noperspective([0.5, 0.25, 0.25], &[[0.0], [1.0], [2.0]]);
/// assert_eq!(v, [0.75]);
/// ```
pub fn noperspective<const N: usize>(weights: [f64; 3], varyings: &[[f64; N]; 3]) -> [f32; N] {
    let [a, b, c] = varyings;
    let [la, lb, lc] = weights;
    std::array::from_fn(|j| (la * a[j] + lb * b[j] + lc * c[j]) as f32)
}

/// Exercise 2 (slide 25): the internal variables OpenGL makes for one
/// vertex: `v/w` for each varying `v`, and `1/w`, where `w = w_c = w_n` is
/// the vertex's fourth clip coordinate. `None` unless `w > 0` and every
/// input is finite (a vertex with `w <= 0` is behind the eye and must be
/// clipped away before this point).
///
/// ```
/// let i = rational::internal([2.0, 6.0], 4.0).unwrap();
/// assert_eq!((i.v_over_w, i.inv_w), ([0.5, 1.5], 0.25));
/// assert!(rational::internal([1.0], 0.0).is_none());
/// ```
pub fn internal<const N: usize>(varying: [f64; N], w: f64) -> Option<Internal<N>> {
    if !(w > 0.0 && w.is_finite() && varying.iter().all(|v| v.is_finite())) {
        return None;
    }
    let inv_w = 1.0 / w;
    Some(Internal {
        v_over_w: varying.map(|v| v * inv_w),
        inv_w,
    })
}

/// Exercise 3 (slides 28-29): GLSL's `smooth`, the default,
/// rational-linear interpolation. `v/w` and `1/w` are affine in window
/// coordinates, so blend each with the window weights, then divide:
/// `v = (Σ λ_k v_k/w_k) / (Σ λ_k / w_k)`.
///
/// ```
/// use rational::{internal, smooth};
/// // Halfway across the window between a near vertex (w = 1) and a far one
/// // (w = 3), the surface point is only a quarter of the way along.
/// let ends = [internal([0.0], 1.0).unwrap(), internal([1.0], 3.0).unwrap(), internal([0.0], 1.0).unwrap()];
/// assert_eq!(smooth([0.5, 0.5, 0.0], &ends), [0.25]);
/// ```
pub fn smooth<const N: usize>(weights: [f64; 3], vertices: &[Internal<N>; 3]) -> [f32; N] {
    let [a, b, c] = vertices;
    let [la, lb, lc] = weights;
    let inv_w = la * a.inv_w + lb * b.inv_w + lc * c.inv_w;
    let w = 1.0 / inv_w; // one divide a pixel, however many varyings
    std::array::from_fn(|j| {
        let v_over_w = la * a.v_over_w[j] + lb * b.v_over_w[j] + lc * c.v_over_w[j];
        (v_over_w * w) as f32
    })
}
