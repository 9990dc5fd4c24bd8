//! # Your file: the exercises of slides 32-33
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p normals --features exercise --test exercises
//! ```
//!
//! Each exercise is judged alone, so you can pass them in any order; a
//! wrong answer is shown with its case and, where it is a classic
//! mistake, its name. `cargo run -p ch15 -- hint normals N` gives hints. When they all pass,
//! `cargo run -p normals --features exercise` lights the quad with your
//! decoding.
#![allow(unused_variables, unused_imports)]

use crate::TangentFrame;
use glam::{DVec2, DVec3};

/// Exercise 1 (slide 33): the texel that stores the normal `n`, with
/// `max + 1` levels a channel (255 for 8 bits, 65535 for 16).
///
/// Task: return the texel, one code in `0..=max` a channel, that stores
/// the direction of `n` (slide 33 says how a channel in `[0, 1]` holds a
/// coordinate in `[-1, 1]`); `None` for a zero or non-finite `n`.
///
/// Stuck? `cargo run -p ch15 -- hint normals 1` gives a hint, one
/// level more each time you ask.
pub fn encode(n: DVec3, max: u32) -> Option<[u32; 3]> {
    todo!("exercise 1: normals::encode in crates/normals/src/exercise.rs")
}

/// Exercise 2 (slide 33): the normal a texel stores.
///
/// Task: return the unit normal a texel stores (undo exercise 1);
/// `None` if a code exceeds `max`, `max` is 0, or the vector is zero.
///
/// Stuck? `cargo run -p ch15 -- hint normals 2` gives a hint, one
/// level more each time you ask.
pub fn decode(code: [u32; 3], max: u32) -> Option<DVec3> {
    todo!("exercise 2: normals::decode in crates/normals/src/exercise.rs")
}

/// Exercise 3 (slides 32-33): the tangent frame of a textured triangle.
///
/// Task: return `T` (the direction `u` grows across the surface), `B` (the
/// direction `v` grows) and `N`, orthonormal, and whether the texture is
/// mirrored; `None` for a degenerate triangle or texture mapping.
///
/// Stuck? `cargo run -p ch15 -- hint normals 3` gives a hint, one
/// level more each time you ask.
pub fn tangent_frame(p: [DVec3; 3], uv: [DVec2; 3]) -> Option<TangentFrame> {
    todo!("exercise 3: normals::tangent_frame in crates/normals/src/exercise.rs")
}
