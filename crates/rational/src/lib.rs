//! # rational: rational-linear interpolation (slides 18-30)
//!
//! *Floor 3. Uses `barycentric`'s rasterizer and weights; `clipping` builds on it.*
//!
//! ## The claim
//!
//! A varying `v` that is affine in object coordinates is *not* affine in
//! window coordinates, but `v / w` and `1 / w` are. So OpenGL blends those
//! two with the window weights at each pixel and divides:
//!
//! ```text
//! v = (v / w) / (1 / w)
//! ```
//!
//! This is **rational-linear interpolation**, GLSL's default `smooth`
//! ([`smooth`]). Blending `v` itself with the window weights is GLSL's
//! `noperspective` ([`noperspective`]): right only when every vertex has
//! the same `w`, and the bent checkerboard otherwise.
//!
#![doc = include_str!("../doc/figure.md")]
//!
//! ## The derivation (slides 19-23)
//!
//! The vertex shader computes `[x_n w_n, y_n w_n, z_n w_n, w_n]ᵗ = P M
//! [x_o, y_o, z_o, 1]ᵗ`; read backwards, `[x_o, y_o, z_o, 1]ᵗ = M⁻¹ P⁻¹
//! [x_n w_n, y_n w_n, z_n w_n, w_n]ᵗ`. If `v = a x_o + b y_o + c z_o + d`
//! is affine in object coordinates, stack it on top of the constant 1
//! (which is affine too):
//!
//! ```text
//! [v]   [a b c d]            [x_n w_n]   [e f g h] [x_n w_n]
//! [1] = [0 0 0 1] M⁻¹ P⁻¹    [y_n w_n] = [i j k l] [y_n w_n]
//!                            [z_n w_n]             [z_n w_n]
//!                            [  w_n  ]             [  w_n  ]
//! ```
//!
//! for some numbers `e ... l`. Divide both sides by `w_n`:
//! `v / w_n = e x_n + f y_n + g z_n + h` and `1 / w_n = i x_n + j y_n +
//! k z_n + l`, both affine in NDC. The viewport is an affine change of
//! frame, so they are affine in window coordinates `(x_w, y_w, z_w)`; and
//! on a triangle, `z_w` is itself affine in `(x_w, y_w)`, so finally `v/w`
//! and `1/w` are affine in `(x_w, y_w)`: the rasterizer's window weights
//! interpolate them exactly. The derivation can now be forgotten; only
//! its conclusion is used. (`tests/steps.rs` checks each step, from
//! slide 16's object coordinates as varyings to the rows `e ... l`; the
//! conclusion is `tests/properties.rs`'s central claim.)
//!
//! ## What OpenGL does (slides 24-30)
//!
//! 1. The vertex shader gives each vertex its clip coordinates and its
//!    varyings.
//! 2. Clipping (the `clipping` crate) may make new vertices; their
//!    varyings are interpolated linearly in clip coordinates.
//! 3. Per vertex, OpenGL makes `v / w_n` for each varying and one `1 / w_n`
//!    ([`internal`], [`Internal`]).
//! 4. The divide, `x_n = x_c / w_c` (and `y`, `z`), then the viewport:
//!    window coordinates position the triangle.
//! 5. Per pixel, `z_w`, every `v / w_n` and `1 / w_n` are interpolated
//!    linearly; `z_w` goes to the z-buffer ([`barycentric::rasterize`]).
//! 6. Per pixel, `v = (v/w) / (1/w)` ([`smooth`]), and `v` goes to the
//!    fragment shader.
//!
//! [`TriangleVaryings`] holds a triangle's varyings ready for either mode,
//! any number `N` of them at once, so the two modes stand side by side.
//! The binary, `cargo run -p rational`, runs steps 1 and 3-6 on the `quad`
//! scene ([`demo`]); it refuses a quad that reaches the near plane, which
//! needs step 2.
//!
//! ## Exercises
//!
//! In `src/exercise.rs`, each with its task (hints on request: `cargo run
//! -p ch15 -- hint rational N`), judged alone by `tests/exercises.rs`:
//!
//! 1. [`noperspective`]: the wrong way, to see the bend yourself.
//! 2. [`internal`]: `v/w` and `1/w` for a vertex.
//! 3. [`smooth`]: the divide that makes it right.
//! 4. [`window_fraction`]: where on the screen an edge shows a given value
//!    (derive it: the floor's middle line is not halfway up the screen).
//!
//! ```text
//! cargo test -p rational --features exercise
//! cargo run  -p rational --features exercise
//! ```

pub mod demo;
// The reference solution. Exercise mode keeps it compiled: while one
// exercise is judged, the others are the reference's (`judge::yours`).
// Only `cargo test --doc` leaves it out there, so that its examples do
// not run against the student file.
#[cfg(not(all(feature = "exercise", doctest)))]
mod perspective;
mod varyings;

#[cfg(not(feature = "exercise"))]
pub use perspective::{internal, noperspective, smooth, window_fraction};

#[cfg(feature = "exercise")]
mod exercise;
#[cfg(all(feature = "exercise", doctest))]
pub use exercise::{internal, noperspective, smooth, window_fraction};
#[cfg(all(feature = "exercise", not(doctest)))]
mod judged;
#[cfg(all(feature = "exercise", not(doctest)))]
pub use judged::{internal, noperspective, smooth, window_fraction};
pub use varyings::{Internal, Interpolation, TriangleVaryings};
