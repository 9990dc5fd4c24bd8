//! # Your file: the exercises of slides 12-17
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p barycentric --features exercise
//! ```
//!
//! Each failing test names the exercise it checks. When they all pass,
//! `cargo run -p barycentric --features exercise` draws the comparison
//! through your functions (the rasterizer calls all three).
#![allow(unused_variables)]

use affine::AffineFunction2;
use glam::{DVec2, DVec3};

/// Exercise 1 (slides 12-13): the barycentric coordinates of a triangle in
/// the plane, as functions: the three affine `λ_k(x, y)` with
/// `λ_k(p_k) = 1` and `λ_k(p_m) = 0` for `m ≠ k`.
///
/// Task: return them, or `None` when the points are collinear or not
/// finite.
///
/// Hint: `λ_k` is zero along the edge opposite `p_k`, and so is that edge's
/// edge function `AffineFunction2::edge(p_{k+1}, p_{k+2})` (indices mod 3).
/// At `p_k` that edge function equals twice the triangle's signed area,
/// `2A = (p1 - p0) × (p2 - p0)` (`DVec2::perp_dot`): divide its three
/// coefficients by `2A`. Call the triangle flat when
/// `|2A| <= affine::FLAT · |p1 - p0| |p2 - p0|`.
pub fn barycentric_functions(triangle: [DVec2; 3]) -> Option<[AffineFunction2; 3]> {
    todo!("exercise 1: barycentric::barycentric_functions in crates/barycentric/src/exercise.rs")
}

/// Exercise 2 (coverage): the top-left rule.
///
/// Task: for the directed edge `p → q` of a counter-clockwise triangle in
/// window coordinates (`y` up, inside on the edge's left), say whether a
/// pixel centre lying exactly on the edge belongs to the triangle: yes on a
/// top edge (horizontal, triangle below) and on a left edge (triangle to
/// its right); no otherwise.
///
/// Hint: going counter-clockwise with `y` up, a top edge runs right to left
/// (`q.x < p.x` with `p.y == q.y`) and a left edge runs downward
/// (`q.y < p.y`). Draw a triangle on paper and walk around it.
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
/// Hint: with the normal `n = (p1 - p0) × (p2 - p0)`, the signed area of
/// the small triangle `(p, p1, p2)` measured along `n` is
/// `n · ((p1 - p) × (p2 - p)) / 2`, and the whole triangle's is `n · n / 2`.
/// Their ratio is `λ0`; rotate the indices for `λ1` and `λ2`.
pub fn barycentric_3d(triangle: [DVec3; 3], p: DVec3) -> Option<[f64; 3]> {
    todo!("exercise 3: barycentric::barycentric_3d in crates/barycentric/src/exercise.rs")
}
