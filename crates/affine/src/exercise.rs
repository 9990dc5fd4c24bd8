//! # Your file: the exercises of slides 10-17
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p affine --features exercise
//! ```
//!
//! Each failing test names the exercise it checks. When they all pass,
//! `cargo run -p affine --features exercise` draws the comparison with
//! your functions. The reference solution is `interpolate.rs`: try not to
//! read it first.
#![allow(unused_variables)]

use crate::{AffineFunction2, AffineFunction3, FLAT};
use glam::{DVec2, DVec3};

/// Exercise 1 (slide 13): the linear interpolant of `values` at three
/// non-collinear `points`: the affine `v(x, y) = a x + b y + c` with
/// `v(points[k]) = values[k]`.
///
/// Task: return the coefficients, or `None` when the points are collinear
/// or any input is not finite (never NaN, never a panic).
///
/// Hint: write `v = v0 + g · (p - p0)` with the gradient `g = (a, b)`. The
/// vertices `p1` and `p2` give two equations `(p_k - p0) · g = v_k - v0`;
/// solve them (glam's `DMat2` has `determinant` and `inverse`), then
/// `c = v0 - g · p0`. The points are collinear when the determinant is
/// tiny compared with `|p1 - p0| |p2 - p0|` (use `FLAT`).
pub fn interpolant_2d(points: [DVec2; 3], values: [f64; 3]) -> Option<AffineFunction2> {
    todo!("exercise 1: affine::interpolant_2d in crates/affine/src/exercise.rs")
}

/// Exercise 2 (slide 12): incremental evaluation along a row.
///
/// Task: write `out[k] = v(start.x + k, start.y)` for every `k`.
///
/// Hint: plug in once, at `start` (`f.eval(start)`), then move one pixel
/// to the right at a time: `v(x + 1, y) = v(x, y) + a`. One addition a
/// pixel is why rasterizers love affine functions.
pub fn eval_row(f: &AffineFunction2, start: DVec2, out: &mut [f64]) {
    todo!("exercise 2: affine::eval_row in crates/affine/src/exercise.rs")
}

/// Exercise 3 (slide 14): the affine `v(x, y, z) = a x + b y + c z + d`
/// that takes `values[k]` at the four vertices of a tetrahedron.
///
/// Task: return the coefficients, or `None` when the four points are
/// coplanar or any input is not finite.
///
/// Hint: exactly exercise 1 one dimension up: three equations
/// `(p_k - p0) · g = v_k - v0` for `k = 1, 2, 3` (glam's `DMat3`), then
/// `d = v0 - g · p0`. Coplanar means a tiny determinant compared with
/// the product of the three edge lengths.
pub fn interpolant_3d(points: [DVec3; 4], values: [f64; 4]) -> Option<AffineFunction3> {
    todo!("exercise 3: affine::interpolant_3d in crates/affine/src/exercise.rs")
}
