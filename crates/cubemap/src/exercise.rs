//! # Your file: the exercises of slides 37-39
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p cubemap --features exercise --test exercises
//! ```
//!
//! Each exercise is judged alone, so you can pass them in any order; a
//! wrong answer is shown with its case and, where it is a classic
//! mistake, its name. `cargo run -p ch15 -- hint cubemap N` gives hints. When they all pass,
//! `cargo run -p cubemap --features exercise` looks around the skybox
//! through your lookup.
#![allow(unused_variables, unused_imports)]

use crate::Face;
use glam::DVec3;

/// Exercise 1 (slide 38): the face a direction `r` points at.
///
/// Task: return the face `r` points at (slide 38): which of the six does
/// `(0.2, -0.9, 0.3)` pick, and why? Where two magnitudes tie, `SCENES.md`
/// prefers `z`, then `y`. `None` for the zero vector or a non-finite `r`.
///
/// Stuck? `cargo run -p ch15 -- hint cubemap 1` gives a hint, one
/// level more each time you ask.
pub fn face(r: DVec3) -> Option<Face> {
    todo!("exercise 1: cubemap::face in crates/cubemap/src/exercise.rs")
}

/// Exercise 2 (slide 38): where `r` meets `face`, as `(s, t)` in `[0, 1]²`.
///
/// Task: return where `r` meets the face, `(s, t)` in `[0, 1]²`, by
/// OpenGL's table (`SCENES.md`, "Cube maps"). Before you write it, work
/// out by hand where `(1, 0.5, -0.5)` lands on `+x`, and `(0.5, -1, 0)`
/// on `-y`.
///
/// Stuck? `cargo run -p ch15 -- hint cubemap 2` gives a hint, one
/// level more each time you ask.
pub fn face_coordinates(face: Face, r: DVec3) -> (f64, f64) {
    todo!("exercise 2: cubemap::face_coordinates in crates/cubemap/src/exercise.rs")
}
