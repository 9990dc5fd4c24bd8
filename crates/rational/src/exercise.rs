//! # Your file: the exercises of slides 18-30
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p rational --features exercise
//! ```
//!
//! Each failing test names the exercise it checks. When they all pass,
//! `cargo run -p rational --features exercise` draws the comparison with
//! your interpolation.
#![allow(unused_variables)]

use crate::Internal;

/// Exercise 1 (slide 7, the wrong way): GLSL's `noperspective`.
///
/// Task: return, for each varying `j`, the blend
/// `λ0 v0[j] + λ1 v1[j] + λ2 v2[j]` of the three vertices' values with the
/// window barycentric weights.
///
/// Hint: `std::array::from_fn(|j| ...)` builds the `[f32; N]`; add up in
/// `f64` and convert to `f32` (the fragment shader's precision) once at the end.
pub fn noperspective<const N: usize>(weights: [f64; 3], varyings: &[[f64; N]; 3]) -> [f32; N] {
    todo!("exercise 1: rational::noperspective in crates/rational/src/exercise.rs")
}

/// Exercise 2 (slide 25): the internal variables of one vertex.
///
/// Task: return `v/w` for each varying and `1/w`, or `None` unless `w > 0`
/// and all inputs are finite.
///
/// Hint: a vertex with `w <= 0` is behind the eye; OpenGL clips it away
/// before it gets here, so refuse it rather than divide by it. Compute
/// `1/w` once and multiply.
pub fn internal<const N: usize>(varying: [f64; N], w: f64) -> Option<Internal<N>> {
    todo!("exercise 2: rational::internal in crates/rational/src/exercise.rs")
}

/// Exercise 3 (slides 28-29): GLSL's `smooth`, rational-linear
/// interpolation.
///
/// Task: return `v = (Σ λ_k v_k/w_k) / (Σ λ_k / w_k)` for each varying.
///
/// Hint: slide 22 proves that `v/w` and `1/w` are affine in window
/// coordinates, so the window weights interpolate them correctly (unlike
/// `v` itself). Blend both, then divide.
pub fn smooth<const N: usize>(weights: [f64; 3], vertices: &[Internal<N>; 3]) -> [f32; N] {
    todo!("exercise 3: rational::smooth in crates/rational/src/exercise.rs")
}
