//! # affine: functions that are affine, and their interpolants (slides 10-17)
//!
//! *Floor 1 (the first concept). Uses `canvas` and `scenes`; `barycentric` builds on it.*
//!
//! ## The claim
//!
//! A texture coordinate glued to the three vertices of a triangle has to be
//! filled in across the triangle somehow. The lecture's answer: as the one
//! function over the triangle that is **affine in object coordinates** and
//! takes the three given values. Equal steps across the surface are then
//! equal steps across the texture, so a checkerboard foreshortens the way a
//! real one does. Interpolating the same values affinely in *window*
//! coordinates gives the bent checkerboard of slide 7 (left below).
//!
#![doc = include_str!("../doc/figure.md")]
//!
//! ## Affine functions (slide 11)
//!
//! `v` is affine in `x` and `y` when `v(x, y) = a x + b y + c` for constants
//! `a, b, c`; as a row times a column, `v = [a b c] [x y 1]ᵗ`
//! ([`AffineFunction2`]). "Linear" is the usual word, though the constant
//! `c` makes it affine.
//!
//! It can be evaluated two ways (slide 12): by plugging in `x` and `y`
//! ([`AffineFunction2::eval`]), or incrementally, one pixel at a time along
//! a row, since `v(x + 1, y) = v(x, y) + a` ([`eval_row`]). The edge
//! functions that decide which pixels a triangle covers are affine in
//! window coordinates too ([`AffineFunction2::edge`]), as is `z_n` over
//! a triangle's projection.
//!
//! ## Three values fix one (slide 13)
//!
//! Three non-collinear points `p0, p1, p2` with values `v0, v1, v2` fix
//! `a, b, c`: three linear equations in three unknowns. Written around
//! `p0`, `v(p) = v0 + g · (p - p0)` with `g = (a, b)`, two equations remain,
//! `(p1 - p0) · g = v1 - v0` and `(p2 - p0) · g = v2 - v0`, a 2×2 solve
//! ([`interpolant_2d`]). The resulting `v` over the whole plane is the
//! *linear interpolant* of the three values; evaluating it is *linear
//! interpolation*. Collinear points fix nothing: `None`.
//!
//! ## In 3D (slides 14-17)
//!
//! `v(x, y, z) = a x + b y + c z + d` ([`AffineFunction3`]) has four
//! coefficients, so it takes four values at the corners of a tetrahedron
//! ([`interpolant_3d`]). Three values at a triangle's corners leave one
//! degree of freedom, the slope along the normal: many affine functions
//! match them, but they all agree on the triangle's plane, because any
//! two differ by a multiple of `n · (p - p0)`. That common restriction is
//! the linear interpolant over the 3D triangle ([`interpolant_on_triangle`]).
//!
//! Colours at vertices, texture coordinates, even the object coordinates
//! themselves (`x_o` is affine with `a = 1`, `b = c = d = 0`) are such
//! interpolants, which is why OpenGL's default for every varying variable
//! is "affine in object coordinates". An affine change of frame keeps a
//! function affine, so affine in object coordinates is the same as affine
//! in eye coordinates; the projective divide does not, so it is *not* the
//! same as affine in normalized device or window coordinates.
//!
//! ## The figure
//!
//! `cargo run -p affine` draws the `quad` scene both ways with nothing but
//! this crate's functions ([`demo`]): coverage by three edge functions;
//! the wrong panel with `u, v` affine in window coordinates, stepped along
//! each row; the correct panel with `u, v` affine in object coordinates,
//! evaluated at the point of the triangle seen through each pixel centre.
//! The flags are those of `SCENES.md`: `--tilt`, `--fov`, `--distance`,
//! `--width`, `--height`, `--checks`, `--panel affine|correct|both`,
//! `--shade checker|uv`, `--out`.
//!
//! ## Exercises
//!
//! The student file is `src/exercise.rs`; each function has its task
//! (hints on request: `cargo run -p ch15 -- hint affine N`), and
//! `tests/exercises.rs` judges each one alone.
//!
//! 1. [`interpolant_2d`]: the 2×2 solve of slide 13.
//! 2. [`eval_row`]: incremental evaluation along a row, slide 12.
//! 3. [`interpolant_3d`]: the tetrahedron of slide 14.
//!
//! ```text
//! cargo test -p affine --features exercise --test exercises     # red until you are done
//! cargo run  -p affine --features exercise     # your picture
//! ```
//!
//! Arithmetic is `f64`: the wrong and the correct panel must agree bit for
//! bit when all `w` are equal (`--tilt 0`), which `f32` rounding would
//! spoil in the 16-bit uv panels.

pub mod demo;
mod drawing;
mod function;
pub mod inspect;
// The reference solution. Exercise mode keeps it compiled: while one
// exercise is judged, the others are the reference's (`judge::yours`).
// Only `cargo test --doc` leaves it out there, so that its examples do
// not run against the student file.
#[cfg(not(all(feature = "exercise", doctest)))]
mod interpolate;
#[cfg(not(feature = "exercise"))]
pub use interpolate::{eval_row, interpolant_2d, interpolant_3d};

#[cfg(feature = "exercise")]
mod exercise;
#[cfg(all(feature = "exercise", doctest))]
pub use exercise::{eval_row, interpolant_2d, interpolant_3d};
#[cfg(all(feature = "exercise", not(doctest)))]
mod judged;
#[cfg(all(feature = "exercise", not(doctest)))]
pub use judged::{eval_row, interpolant_2d, interpolant_3d};
mod seen;

pub use function::{AffineFunction2, AffineFunction3, FLAT, interpolant_on_triangle};
pub use seen::{object_from_ndc, seen_through};

/// The exercises of `src/exercise.rs`, in the order of its file: the one
/// place each is named (its tests, `cargo run -p ch15 -- exercises` and
/// `ch15 hint` read it).
pub const EXERCISES: &[judge::Exercise] = &[
    judge::Exercise {
        krate: "affine",
        number: 1,
        function: "interpolant_2d",
        slides: "10-13",
        hints: &[
            "Slide 13: three values at three points fix a, b, c. Think of v = v0 + g · (p - p0) with an unknown gradient g = (a, b).",
            "The vertices p1 and p2 give two equations (p_k - p0) · g = v_k - v0: a 2x2 linear system. Collinear points make it singular; compare its determinant with |p1 - p0| |p2 - p0| (affine::FLAT).",
            "glam's DMat2::from_cols(p1 - p0, p2 - p0).transpose() holds the system; solve for g with its inverse, then c = v0 - g · p0. Return None for a tiny determinant or any non-finite input.",
        ],
    },
    judge::Exercise {
        krate: "affine",
        number: 2,
        function: "eval_row",
        slides: "11-12",
        hints: &[
            "Slide 12: an affine function changes by the same amount for every step of one pixel in x.",
            "Plug in once, at start; how much does v change from (x, y) to (x + 1, y)?",
            "out[0] = f.eval(start), and out[k + 1] = out[k] + f.a.",
        ],
    },
    judge::Exercise {
        krate: "affine",
        number: 3,
        function: "interpolant_3d",
        slides: "14",
        hints: &[
            "Slide 14: exercise 1 one dimension up: four values fix a, b, c, d.",
            "Three equations (p_k - p0) · g = v_k - v0 for k = 1, 2, 3, with g = (a, b, c): a 3x3 system (glam's DMat3). Coplanar points make it singular.",
            "Solve for g, then d = v0 - g · p0; None when the determinant is tiny compared with the product of the three edge lengths, or an input is not finite.",
        ],
    },
];
