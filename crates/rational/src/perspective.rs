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

/// Exercise 4 (slides 18-23, 28): where on the screen an edge shows the
/// surface value `v`, the inverse of `smooth` along one edge. With the
/// ends' values and clip `w`, `ends = [(v_a, w_a), (v_b, w_b)]`, the
/// surface value at window fraction `s` from `a` to `b` is
/// `v(s) = ((1 - s) v_a/w_a + s v_b/w_b) / ((1 - s)/w_a + s/w_b)`. Setting
/// `v(s) = v` and collecting terms,
/// `s = d_a / (d_a - d_b)` with `d_k = (v_k - v) / w_k`: the same form as
/// a clip crossing, each end's distance to `v` divided by its `w`.
/// `None` unless both `w > 0`, the inputs are finite, `v_a != v_b`, and
/// `v` lies between them (inclusive).
///
/// ```
/// // The middle line v = 1/2 of an edge from a near end (w = 1) to a far
/// // one (w = 3) is three quarters of the way up the screen: the far half
/// // of the edge fills only the last quarter.
/// let s = rational::window_fraction(0.5, [(0.0, 1.0), (1.0, 3.0)]).unwrap();
/// assert!((s - 0.75).abs() < 1e-15);
/// ```
pub fn window_fraction(v: f64, ends: [(f64, f64); 2]) -> Option<f64> {
    let [(va, wa), (vb, wb)] = ends;
    let finite = [v, va, wa, vb, wb].iter().all(|x| x.is_finite());
    let between = (va.min(vb)..=va.max(vb)).contains(&v);
    if !(finite && wa > 0.0 && wb > 0.0 && va != vb && between) {
        return None;
    }
    let (da, db) = ((va - v) / wa, (vb - v) / wb);
    Some(da / (da - db))
}
