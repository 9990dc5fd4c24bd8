//! # Your file: the exercises of slide 24
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p clipping --features exercise
//! ```
//!
//! Each failing test names the exercise it checks. When they all pass,
//! `cargo run -p clipping --features exercise` draws the floor through
//! your clipper.
#![allow(unused_variables)]

use crate::{ClipVertex, Plane, Polygon};

/// Exercise 1: the signed distance of a clip-space point to a plane of the
/// view volume, up to a positive factor: positive inside, zero on it.
///
/// Task: return it for each of the six planes.
///
/// Hint: the view volume is `-w <= x <= w` (and the same for `y`, `z`).
/// Write each inequality as `something >= 0`: `x <= w` becomes
/// `w - x >= 0`. No division: clip space is where `w` may still be
/// negative.
pub fn signed_distance(plane: Plane, clip: glam::DVec4) -> f64 {
    todo!("exercise 1: clipping::signed_distance in crates/clipping/src/exercise.rs")
}

/// Exercise 2 (slide 24): the vertex where the edge from `a` to `b`
/// crosses the plane, given the signed distances `da`, `db` of its ends
/// (of opposite signs).
///
/// Task: return the new vertex, clip coordinates and varyings.
///
/// Hint: the distance is linear along the edge, so it is zero at
/// `t = da / (da - db)`. Interpolate everything linearly with that `t`,
/// varyings included: clip space is linear in object space, so linear here
/// is exactly right.
pub fn intersect<const N: usize>(
    a: &ClipVertex<N>,
    b: &ClipVertex<N>,
    da: f64,
    db: f64,
) -> ClipVertex<N> {
    todo!("exercise 2: clipping::intersect in crates/clipping/src/exercise.rs")
}

/// Exercise 3: one pass of Sutherland-Hodgman against one plane.
///
/// Task: return the part of the convex `polygon` on the inside of `plane`.
///
/// Hint: walk the edges `(v[k], v[k + 1])`, wrapping around. Keep the
/// first end when it is inside (`d >= 0`). When the two ends lie strictly
/// on opposite sides (one `d > 0`, the other `d < 0`; an end with `d = 0`
/// is its own crossing, already kept), add the crossing point
/// (exercise 2), computed from the inside end to the outside one whichever
/// way you walk: then two triangles that share the edge make the very
/// same vertex, and no crack opens between them. `Polygon::empty` and
/// `Polygon::push` build the result.
pub fn clip_against<const N: usize>(polygon: &Polygon<N>, plane: Plane) -> Polygon<N> {
    todo!("exercise 3: clipping::clip_against in crates/clipping/src/exercise.rs")
}
