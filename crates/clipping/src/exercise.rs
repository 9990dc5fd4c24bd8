//! # Your file: the exercises of slide 24
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p clipping --features exercise --test exercises
//! ```
//!
//! Each exercise is judged alone, so you can pass them in any order; a
//! wrong answer is shown with its case and, where it is a classic
//! mistake, its name. `cargo run -p ch15 -- hint clipping N` gives hints. When they all pass,
//! `cargo run -p clipping --features exercise` draws the floor through
//! your clipper.
#![allow(unused_variables, unused_imports)]

use crate::{ClipVertex, Plane, Polygon};

/// Exercise 1: the signed distance of a clip-space point to a plane of the
/// view volume, up to a positive factor: positive inside, zero on it.
///
/// Task: return it for each of the six planes, as `w` plus or minus one
/// clip coordinate, `>= 0` inside: no division, since clip space is where
/// `w` may still be negative.
///
/// Stuck? `cargo run -p ch15 -- hint clipping 1` gives a hint, one
/// level more each time you ask.
pub fn signed_distance(plane: Plane, clip: glam::DVec4) -> f64 {
    todo!("exercise 1: clipping::signed_distance in crates/clipping/src/exercise.rs")
}

/// Exercise 2 (slide 24): the vertex where the edge from `a` to `b`
/// crosses the plane, given the signed distances `da`, `db` of its ends
/// (of opposite signs).
///
/// Task: return the new vertex, clip coordinates and varyings.
///
/// Stuck? `cargo run -p ch15 -- hint clipping 2` gives a hint, one
/// level more each time you ask.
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
/// Call your exercises 1 and 2 as `crate::signed_distance` and
/// `crate::intersect`: while this exercise is judged alone they are the
/// reference's, so it can pass before they do. Two triangles that share
/// an edge must make the very same crossing vertex on it: how?
///
/// Stuck? `cargo run -p ch15 -- hint clipping 3` gives a hint, one
/// level more each time you ask.
pub fn clip_against<const N: usize>(polygon: &Polygon<N>, plane: Plane) -> Polygon<N> {
    todo!("exercise 3: clipping::clip_against in crates/clipping/src/exercise.rs")
}
