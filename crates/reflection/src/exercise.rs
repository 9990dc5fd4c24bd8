//! # Your file: the exercises of slides 34-43
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p reflection --features exercise
//! ```
//!
//! Each failing test names the exercise it checks. When they all pass,
//! `cargo run -p reflection --features exercise` shows your mirror.
#![allow(unused_variables)]

use glam::DVec3;

/// Exercise 1 (slide 34): the mirror bounce.
///
/// Task: return `B(w) = 2 (w · n) n - w` for a unit normal `n`.
///
/// Hint: `w · n` is the length of `w`'s shadow on `n`; `(w · n) n` is that
/// shadow as a vector. Going from `w` to the shadow and as far again gives
/// `2 (w · n) n`; subtracting `w` keeps the part along `n` and flips the
/// part across it.
pub fn bounce(w: DVec3, n: DVec3) -> DVec3 {
    todo!("exercise 1: reflection::bounce in crates/reflection/src/exercise.rs")
}

/// Exercise 2 (slide 43): GLSL's `refract(i, n, eta)`.
///
/// Task: for the unit incident direction `i` (towards the surface), the
/// unit normal `n` and `eta = η₁ / η₂`, return `None` when
/// `k = 1 - η² (1 - (n · i)²)` is negative (total internal reflection),
/// else `η i - (η (n · i) + √k) n`.
///
/// Hint: `1 - (n · i)²` is `sin²` of the angle of incidence, so `k` is
/// `cos²` of the refracted angle by Snell's law; it goes negative exactly
/// when no refracted angle exists.
pub fn refract(i: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {
    todo!("exercise 2: reflection::refract in crates/reflection/src/exercise.rs")
}
