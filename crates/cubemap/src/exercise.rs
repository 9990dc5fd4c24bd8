//! # Your file: the exercises of slides 37-39
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p cubemap --features exercise
//! ```
//!
//! Each failing test names the exercise it checks. When they all pass,
//! `cargo run -p cubemap --features exercise` looks around the skybox
//! through your lookup.
#![allow(unused_variables)]

use crate::Face;
use glam::DVec3;

/// Exercise 1 (slide 38): the face a direction `r` points at.
///
/// Task: return the face of the largest coordinate in magnitude, on that
/// coordinate's side (`+z` for a large positive `r_z`); where magnitudes
/// tie, prefer `z`, then `y`. `None` for the zero vector or a non-finite `r`.
///
/// Hint: compare `r.abs()`'s components with `>=` in the order z, y, x,
/// so that ties fall the right way.
pub fn face(r: DVec3) -> Option<Face> {
    todo!("exercise 1: cubemap::face in crates/cubemap/src/exercise.rs")
}

/// Exercise 2 (slide 38): where `r` meets `face`, as `(s, t)` in `[0, 1]²`.
///
/// Task: `s = (sc / |ma| + 1) / 2` and `t = (tc / |ma| + 1) / 2`, with
/// `sc`, `tc`, `ma` from OpenGL's table (the reference's doc comment,
/// `SCENES.md`, or the OpenGL specification): for `+x`, `sc = -r_z`,
/// `tc = -r_y`, `ma = r_x`.
///
/// Hint: dividing by `|ma|` projects `r` onto the face's plane at
/// distance 1, where the other two coordinates lie in `[-1, 1]`. Get the
/// signs from the table: they make every face read upright when the faces
/// are laid out as a cross.
pub fn face_coordinates(face: Face, r: DVec3) -> (f64, f64) {
    todo!("exercise 2: cubemap::face_coordinates in crates/cubemap/src/exercise.rs")
}
