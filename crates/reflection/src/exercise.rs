//! # Your file: the exercises of slides 34-43
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p reflection --features exercise --test exercises
//! ```
//!
//! Each exercise is judged alone, so you can pass them in any order; a
//! wrong answer is shown with its case and, where it is a classic
//! mistake, its name. `cargo run -p ch15 -- hint reflection N` gives hints. When they all pass,
//! `cargo run -p reflection --features exercise` shows your mirror.
#![allow(unused_variables, unused_imports)]

use glam::DVec3;

/// Exercise 1 (slide 34): the mirror bounce.
///
/// Task: return the direction the mirror shows, for `w` pointing from
/// the surface to the eye and the unit normal `n`: the angle in equals
/// the angle out, in the plane of `w` and `n`. (Split `w` into its parts
/// along `n` and along the surface: which one does a mirror flip?)
///
/// Stuck? `cargo run -p ch15 -- hint reflection 1` gives a hint, one
/// level more each time you ask.
pub fn bounce(w: DVec3, n: DVec3) -> DVec3 {
    todo!("exercise 1: reflection::bounce in crates/reflection/src/exercise.rs")
}

/// Exercise 2 (slide 43): GLSL's `refract(i, n, eta)`.
///
/// Task: GLSL's `refract`, for the unit incident direction `i`
/// (travelling towards the surface), the unit normal `n` on its side and
/// `eta = η₁ / η₂`: the refracted unit direction by Snell's law, or
/// `None` where none exists (total internal reflection).
///
/// Stuck? `cargo run -p ch15 -- hint reflection 2` gives a hint, one
/// level more each time you ask.
pub fn refract(i: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {
    todo!("exercise 2: reflection::refract in crates/reflection/src/exercise.rs")
}
