//! # Your file: the exercises of slides 10-17
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p affine --features exercise --test exercises
//! ```
//!
//! Each exercise is judged alone, so you can pass them in any order; a
//! wrong answer is shown with its case and, where it is a classic
//! mistake, its name. `cargo run -p ch15 -- hint affine N` gives hints. When they all pass,
//! `cargo run -p affine --features exercise` draws the comparison with
//! your functions. The reference solution is `interpolate.rs`: try not to
//! read it first.
#![allow(unused_variables, unused_imports)]

use crate::{AffineFunction2, AffineFunction3, FLAT};
use glam::{DVec2, DVec3};

/// Exercise 1 (slide 13): the linear interpolant of `values` at three
/// non-collinear `points`: the affine `v(x, y) = a x + b y + c` with
/// `v(points[k]) = values[k]`.
///
/// Task: return the coefficients, or `None` when the points are collinear
/// or any input is not finite (never NaN, never a panic).
///
/// Stuck? `cargo run -p ch15 -- hint affine 1` gives a hint, one
/// level more each time you ask.
pub fn interpolant_2d(points: [DVec2; 3], values: [f64; 3]) -> Option<AffineFunction2> {
    todo!("exercise 1: affine::interpolant_2d in crates/affine/src/exercise.rs")
}

/// Exercise 2 (slide 12): incremental evaluation along a row.
///
/// Task: write `out[k] = v(start.x + k, start.y)` for every `k`.
///
/// Stuck? `cargo run -p ch15 -- hint affine 2` gives a hint, one
/// level more each time you ask.
pub fn eval_row(f: &AffineFunction2, start: DVec2, out: &mut [f64]) {
    todo!("exercise 2: affine::eval_row in crates/affine/src/exercise.rs")
}

/// Exercise 3 (slide 14): the affine `v(x, y, z) = a x + b y + c z + d`
/// that takes `values[k]` at the four vertices of a tetrahedron.
///
/// Task: return the coefficients, or `None` when the four points are
/// coplanar or any input is not finite.
///
/// Stuck? `cargo run -p ch15 -- hint affine 3` gives a hint, one
/// level more each time you ask.
pub fn interpolant_3d(points: [DVec3; 4], values: [f64; 4]) -> Option<AffineFunction3> {
    todo!("exercise 3: affine::interpolant_3d in crates/affine/src/exercise.rs")
}
