//! # barycentric: barycentric coordinates and the rasterizer (slides 12-17)
//!
//! *Floor 2. Uses `affine` (its weights are affine functions); `rational` builds on it.*
//!
//! ## Three affine functions that are 1 at one vertex
//!
//! Of all the affine functions over a triangle `p0 p1 p2`, three are
//! special: `λ_k`, which is 1 at `p_k` and 0 at the other two vertices.
//! They are the triangle's **barycentric coordinates**
//! ([`barycentric_functions`]). Any linear interpolant is a blend of them,
//!
//! ```text
//! v(p) = λ0(p) v0 + λ1(p) v1 + λ2(p) v2,
//! ```
//!
//! because the right side is affine and takes the value `v_k` at each
//! `p_k`; so is the point itself, `p = Σ λ_k p_k`, and `Σ λ_k = 1`
//! everywhere. `λ_k` vanishes on the edge opposite `p_k`: it is that
//! edge's **edge function** (affine in window coordinates, slide 12)
//! scaled to be 1 at `p_k`. Its value is the ratio of the signed area of
//! the small triangle `p` makes with that edge to the whole triangle's
//! area, which carries over to a point on the plane of a triangle in 3D
//! ([`barycentric_3d`]).
//!
#![doc = include_str!("../doc/figure.md")]
//!
//! ## The rasterizer
//!
//! [`rasterize`] visits the pixels a window-space triangle covers, each
//! with its window weights `λ` and its depth `z_w = Σ λ_k z_k` (depth is
//! affine in window coordinates, so the weights interpolate it exactly).
//!
//! - Pixel `(i, j)` is tested at its centre `(i + 0.5, j + 0.5)`, over the
//!   triangle's bounding box clamped to the viewport.
//! - A centre is covered when all three edge functions are positive. A
//!   centre exactly on an edge goes to the triangle for which the edge is
//!   a *top* or *left* edge ([`is_top_left`]): two triangles that share the
//!   edge walk it in opposite directions, so exactly one of them gets it.
//! - The edge functions are evaluated in integers on vertices snapped to
//!   `2⁻¹⁶` pixel ([`SUBPIXEL_BITS`]). Along a row each is an affine
//!   function of the column, `E(i) = α i + β`, so the covered columns form
//!   one span whose ends are found exactly by solving `E(i) >= 0` for the
//!   three edges. In integers that is exact, so the rule above holds exactly
//!   and a mesh is drawn **watertight**: no pixel twice, none missed.
//!   Hardware rasterizers work in fixed point too, with fewer bits.
//! - The weights are `f64` affine functions of the unsnapped vertices,
//!   plugged in at the start of each span and then stepped by their `a`
//!   (slide 12's incremental evaluation): the `k`-th pixel of the span
//!   gets `λ + k a`, so no pixel waits for the one before it and a row
//!   can be made several pixels at once (`pipeline`'s lanes).
//!
//! ## The figure
//!
//! `cargo run -p barycentric` draws the `quad` scene through the
//! rasterizer ([`demo`]). The wrong panel blends the texture coordinates
//! with the window weights `λ`. The correct one finds the point of the
//! triangle seen through the pixel centre (slides 19-21), takes *its*
//! barycentric coordinates in 3D, and blends with those: the same picture
//! as `affine`'s, by another road.
//!
//! ## Exercises
//!
//! In `src/exercise.rs`, each with its task (hints on request: `cargo run
//! -p ch15 -- hint barycentric N`), judged alone by `tests/exercises.rs`:
//!
//! 1. [`barycentric_functions`]: the three `λ_k` from the edge functions.
//! 2. [`is_top_left`]: the tie rule on shared edges.
//! 3. [`barycentric_3d`]: coordinates of a point on a 3D triangle.
//!
//! ```text
//! cargo test -p barycentric --features exercise --test exercises
//! cargo run  -p barycentric --features exercise
//! ```

// The reference solution. Exercise mode keeps it compiled: while one
// exercise is judged, the others are the reference's (`judge::yours`).
// Only `cargo test --doc` leaves it out there, so that its examples do
// not run against the student file.
#[cfg(not(all(feature = "exercise", doctest)))]
mod coordinates;
#[cfg(not(feature = "exercise"))]
pub use coordinates::{barycentric_3d, barycentric_functions, is_top_left};

#[cfg(feature = "exercise")]
mod exercise;
#[cfg(all(feature = "exercise", doctest))]
pub use exercise::{barycentric_3d, barycentric_functions, is_top_left};
#[cfg(all(feature = "exercise", not(doctest)))]
mod judged;
#[cfg(all(feature = "exercise", not(doctest)))]
pub use judged::{barycentric_3d, barycentric_functions, is_top_left};
pub mod demo;
mod drawing;
pub mod inspect;
mod lanes;
mod raster;

pub use lanes::{LANES, Lane, Lanes, rasterize_lanes};
pub use raster::{
    Fragment, GUARD_BAND, SUBPIXEL_BITS, Scissor, Span, rasterize, rasterize_scissored, spans,
};

/// The barycentric coordinates `[λ0, λ1, λ2]` of the point `p` with
/// respect to a triangle in the plane: [`barycentric_functions`]
/// evaluated at `p`. `None` for a degenerate triangle.
pub fn barycentric_2d(triangle: [glam::DVec2; 3], p: glam::DVec2) -> Option<[f64; 3]> {
    barycentric_functions(triangle).map(|l| l.map(|f| f.eval(p)))
}

/// The exercises of `src/exercise.rs`, in the order of its file: the one
/// place each is named (its tests, `cargo run -p ch15 -- exercises` and
/// `ch15 hint` read it).
pub const EXERCISES: &[judge::Exercise] = &[
    judge::Exercise {
        krate: "barycentric",
        number: 1,
        function: "barycentric_functions",
        slides: "12-13",
        hints: &[
            "Slide 13: λ_k is 1 at p_k and 0 on the edge opposite p_k. Which affine function you already know is 0 on a whole edge?",
            "An edge function (AffineFunction2::edge) is 0 on its edge; at the opposite vertex it equals twice the triangle's signed area 2A.",
            "λ_k = edge(p_{k+1}, p_{k+2}) / 2A (indices mod 3), with 2A = (p1 - p0).perp_dot(p2 - p0); None when 2A is tiny (affine::FLAT) or not finite.",
        ],
    },
    judge::Exercise {
        krate: "barycentric",
        number: 2,
        function: "is_top_left",
        slides: "12 (and SCENES.md, coverage)",
        hints: &[
            "Two triangles share an edge and walk it in opposite directions; a pixel centre exactly on it must belong to exactly one. Draw both cases: a horizontal edge and a slanted one.",
            "Window y grows upward and the triangle is counter-clockwise, so its inside is on the left of p -> q. A top edge is horizontal with the triangle below it; a left edge has the triangle to its right.",
            "Top: p.y == q.y and q.x < p.x. Left: q.y < p.y. The answer is top || left.",
        ],
    },
    judge::Exercise {
        krate: "barycentric",
        number: 3,
        function: "barycentric_3d",
        slides: "14-17",
        hints: &[
            "Slides 15-17: each weight is a ratio of areas, now in 3D. How do you get a signed area in 3D?",
            "Measure the signed areas along the triangle's normal n = (p1 - p0) × (p2 - p0): the triangle p makes with the edge opposite p_k, over the whole.",
            "λ_k = n · ((p_{k+1} - p) × (p_{k+2} - p)) / (n · n); None for a degenerate triangle (tiny n · n) or a non-finite input.",
        ],
    },
];
