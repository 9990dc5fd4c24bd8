//! # Your file: the exercises of slides 32-33
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p normals --features exercise
//! ```
//!
//! Each failing test names the exercise it checks. When they all pass,
//! `cargo run -p normals --features exercise` lights the quad with your
//! decoding.
#![allow(unused_variables)]

use crate::TangentFrame;
use glam::{DVec2, DVec3};

/// Exercise 1 (slide 33): the texel that stores the normal `n`, with
/// `max + 1` levels a channel (255 for 8 bits, 65535 for 16).
///
/// Task: return `round((n̂ / 2 + 1/2) · max)` for each channel, where
/// `n̂ = n / |n|`; `None` for a zero or non-finite `n`.
///
/// Hint: a normal's coordinates lie in `[-1, 1]` and a texel's in
/// `[0, 1]`: halve and shift. `DVec3::try_normalize` refuses what cannot be
/// normalized.
pub fn encode(n: DVec3, max: u32) -> Option<[u32; 3]> {
    todo!("exercise 1: normals::encode in crates/normals/src/exercise.rs")
}

/// Exercise 2 (slide 33): the normal a texel stores.
///
/// Task: return `normalize(2 c - 1)` with `c = code / max` per channel;
/// `None` if a code exceeds `max` or the vector is zero.
///
/// Hint: undo exercise 1 channel by channel, then renormalize: rounding to
/// a code shortened (or lengthened) the vector a little.
pub fn decode(code: [u32; 3], max: u32) -> Option<DVec3> {
    todo!("exercise 2: normals::decode in crates/normals/src/exercise.rs")
}

/// Exercise 3: the tangent frame of a textured triangle.
///
/// Task: return `T` (the direction `u` grows across the surface), `B` (the
/// direction `v` grows) and `N`, orthonormal, and whether the texture is
/// mirrored; `None` for a degenerate triangle or texture mapping.
///
/// Hint: along the edges `p_k - p_0 = T Δu_k + B Δv_k` for `k = 1, 2`:
/// solve the 2×2 system for the (unnormalized) `T` and `B`
/// (`glam::DMat2`). Take `N = normalize(e1 × e2)`, remove `T`'s component
/// along `N` and normalize it, then `B = N × T`, negated (and `mirrored`)
/// where that points against the solved `B`.
pub fn tangent_frame(p: [DVec3; 3], uv: [DVec2; 3]) -> Option<TangentFrame> {
    todo!("exercise 3: normals::tangent_frame in crates/normals/src/exercise.rs")
}
