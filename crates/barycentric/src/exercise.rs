//! # Your file: the exercises of slides 12-17
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p barycentric --features exercise --test exercises
//! ```
//!
//! Each exercise is judged alone, so you can pass them in any order; a
//! wrong answer is shown with its case and, where it is a classic
//! mistake, its name. `cargo run -p ch15 -- hint barycentric N` gives hints. When they all pass,
//! `cargo run -p barycentric --features exercise` draws the comparison
//! through your functions (the rasterizer calls all three).
#![allow(unused_variables, unused_imports)]

use affine::AffineFunction2;
use glam::{DVec2, DVec3};

/// Exercise 1 (slides 12-13): the barycentric coordinates of a triangle in
/// the plane, as functions: the three affine `λ_k(x, y)` with
/// `λ_k(p_k) = 1` and `λ_k(p_m) = 0` for `m ≠ k`.
///
/// Task: return them, or `None` when the points are collinear or not
/// finite.
///
/// Stuck? `cargo run -p ch15 -- hint barycentric 1` gives a hint, one
/// level more each time you ask.
pub fn barycentric_functions(triangle: [DVec2; 3]) -> Option<[AffineFunction2; 3]> {
    todo!("exercise 1: barycentric::barycentric_functions in crates/barycentric/src/exercise.rs")
}

/// Exercise 2 (coverage): the top-left rule, derived.
///
/// Two triangles that share an edge walk it in opposite directions, and a
/// pixel centre exactly on it must belong to exactly one of them: no
/// pixel drawn twice, none left out. SCENES.md gives it to the triangle
/// that has the edge on its *top* (a horizontal edge with the triangle
/// below it) or on its *left* (the triangle to the edge's right).
///
/// Task: for the directed edge `p → q` of a counter-clockwise triangle in
/// window coordinates (`y` grows upward, so the inside is on the edge's
/// left), say whether a centre on it belongs to this triangle. Derive the
/// test from two cases drawn on paper: the square `(0,0) (1,0) (1,1)
/// (0,1)` split along its diagonal, and the same split along the other
/// diagonal; which way does each triangle walk each edge, and which edges
/// must it own?
///
/// Stuck? `cargo run -p ch15 -- hint barycentric 2` gives a hint, one
/// level more each time you ask.
pub fn is_top_left(p: DVec2, q: DVec2) -> bool {
    todo!("exercise 2: barycentric::is_top_left in crates/barycentric/src/exercise.rs")
}

/// Exercise 3 (slides 14-17): the barycentric coordinates of a point `p`
/// on the plane of a triangle in 3D: `p = λ0 p0 + λ1 p1 + λ2 p2`,
/// `λ0 + λ1 + λ2 = 1`.
///
/// Task: return `[λ0, λ1, λ2]`, or `None` when the triangle is degenerate
/// or an input is not finite.
///
/// Stuck? `cargo run -p ch15 -- hint barycentric 3` gives a hint, one
/// level more each time you ask.
pub fn barycentric_3d(triangle: [DVec3; 3], p: DVec3) -> Option<[f64; 3]> {
    todo!("exercise 3: barycentric::barycentric_3d in crates/barycentric/src/exercise.rs")
}
