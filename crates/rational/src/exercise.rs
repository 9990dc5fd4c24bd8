//! # Your file: the exercises of slides 18-30
//!
//! Fill in each function below, then run
//!
//! ```text
//! cargo test -p rational --features exercise --test exercises
//! ```
//!
//! Each exercise is judged alone, so you can pass them in any order; a
//! wrong answer is shown with its case and, where it is a classic
//! mistake, its name. `cargo run -p ch15 -- hint rational N` gives hints. When they all pass,
//! `cargo run -p rational --features exercise` draws the comparison with
//! your interpolation.
#![allow(unused_variables, unused_imports)]

use crate::Internal;

/// Exercise 1 (slide 7, the wrong way): GLSL's `noperspective`.
///
/// Task: return each varying at the pixel as the wrong way computes it:
/// blended from the three vertices' values with the window weights.
///
/// Stuck? `cargo run -p ch15 -- hint rational 1` gives a hint, one
/// level more each time you ask.
pub fn noperspective<const N: usize>(weights: [f64; 3], varyings: &[[f64; N]; 3]) -> [f32; N] {
    todo!("exercise 1: rational::noperspective in crates/rational/src/exercise.rs")
}

/// Exercise 2 (slide 25): the internal variables of one vertex.
///
/// Task: return `v/w` for each varying and `1/w`, or `None` unless `w > 0`
/// and all inputs are finite.
///
/// Stuck? `cargo run -p ch15 -- hint rational 2` gives a hint, one
/// level more each time you ask.
pub fn internal<const N: usize>(varying: [f64; N], w: f64) -> Option<Internal<N>> {
    todo!("exercise 2: rational::internal in crates/rational/src/exercise.rs")
}

/// Exercise 3 (slides 28-29): GLSL's `smooth`, rational-linear
/// interpolation.
///
/// Task: return each varying at the pixel as it is on the surface, from
/// the vertices' internal variables and the window weights. Slide 22 says
/// which quantities may be blended with window weights; which division
/// turns them back into `v`?
///
/// Stuck? `cargo run -p ch15 -- hint rational 3` gives a hint, one
/// level more each time you ask.
pub fn smooth<const N: usize>(weights: [f64; 3], vertices: &[Internal<N>; 3]) -> [f32; N] {
    todo!("exercise 3: rational::smooth in crates/rational/src/exercise.rs")
}

/// Exercise 4 (slides 18-23, 28): where on the screen is the floor's
/// middle line? An edge runs from `a` to `b`, `ends = [(v_a, w_a), (v_b,
/// w_b)]` (a varying's value and the clip `w` at each end).
///
/// Task: return the window fraction `s` (0 at `a`, 1 at `b`) at which the
/// *surface* shows the value `v`, as OpenGL's `smooth` interpolation draws
/// it. Derive it: write the varying at fraction `s` as slide 28 computes
/// it, set it equal to `v`, and solve for `s`. `None` unless both `w > 0`,
/// every input is finite, `v_a != v_b` and `v` lies between them.
///
/// Stuck? `cargo run -p ch15 -- hint rational 4` gives a hint, one
/// level more each time you ask.
pub fn window_fraction(v: f64, ends: [(f64, f64); 2]) -> Option<f64> {
    todo!("exercise 4: rational::window_fraction in crates/rational/src/exercise.rs")
}
