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
//! ## In GLSL
//!
//! The qualifier is all a shader writes: `smooth` (the default) asks the
//! rasterizer for [`smooth`], `noperspective` for [`noperspective`]. The
//! `opengl` crate's `shaders/uv.vert` declares its varying with either,
//! and `shaders/perspective.vert` and `.frag` do `smooth`'s work by hand
//! with two `noperspective` varyings, [`internal`] in the vertex shader and
//! the divide in the fragment shader (the shader exercise 1):
//!
//! ```glsl
//! noperspective out vec2 vUvOverW;          // vertex shader: v/w ...
//! noperspective out float vInvW;            // ... and 1/w (slide 25)
//! vUvOverW = aTexCoord / gl_Position.w;
//! vInvW = 1.0 / gl_Position.w;
//!
//! vec2 uv = vUvOverW / vInvW;               // fragment shader: slide 29
//! ```
//!
//! ## One pixel, number by number (slides 28-29)
//!
//! `cargo run -p rational -- --inspect 256,256` prints what [`demo`] held
//! when it wrote the centre pixel of the default quad ([`inspect`];
//! `--json` for a program). Slides 28 (the blend) and 29 (the divide)
//! at a pixel with window weights `λ`:
//!
//! ```text
//! v = (Σ λ_k v_k / w_k) / (Σ λ_k / w_k)
//! ```
//!
//! The pixel lies in triangle 1, whose vertices have `w = (2.133975,
//! 3.866025, 3.866025)`: the near corner at `(u, v) = (0, 0)`, the two far
//! ones at `(1, 1)` and `(0, 1)`. The rasterizer's window weights there are
//! `λ = (0.352561, 0.645259, 0.002180)`.
//!
//! - `noperspective` blends the vertices' `(u, v)` with `λ` as they are:
//!   `(0.645259, 0.647439)`, texel `(5, 5)` of the 8 x 8 checks.
//! - `smooth` blends `1/w_k = (0.468609, 0.258664, 0.258664)` into `1/w =
//!   0.332682`, and `(u_k/w_k, v_k/w_k)` into `(u/w, v/w) = (0.166905,
//!   0.167469)`; the quotient is `(u, v) = (0.501695, 0.503390)`, texel
//!   `(4, 4)`: the middle of the board, where the eye looks.
//!
//! The divide amounts to other weights, `λ_k (1/w_k) / (1/w) = (0.496610,
//! 0.501695, 0.001695)`: the near vertex, whose `1/w` is largest, gets
//! more than `λ` gave it (0.50 instead of 0.35). The affine answer is off
//! by `|Δ(u, v)| = 0.203`, 1.6 checks (both squares happen to be light
//! here; a pixel or two away they are not). The numbers are held by this
//! doctest:
//!
//! ```
//! use scenes::Interpolation::{NoPerspective, Smooth};
//! let quad = scenes::Quad::default().scene();
//! let wrong = rational::inspect::INSPECTOR.seen(&quad, NoPerspective, (256, 256)).unwrap().unwrap();
//! let right = rational::inspect::INSPECTOR.seen(&quad, Smooth, (256, 256)).unwrap().unwrap();
//! let near = |a: f64, b: f64| (a - b).abs() < 5e-7;
//! let [l0, l1, l2] = right.fragment.weights;
//! assert!(near(l0, 0.352561) && near(l1, 0.645259) && near(l2, 0.002180));
//! let inv_w: f64 = (0..3).map(|k| right.fragment.weights[k] * right.varyings.internal()[k].inv_w).sum();
//! assert!(near(inv_w, 0.332682));
//! assert!(near(right.value[0].into(), 0.501695) && near(right.value[1].into(), 0.503390));
//! assert!(near(wrong.value[0].into(), 0.645259) && near(wrong.value[1].into(), 0.647439));
//! ```
//!
//! `pipeline --inspect` shows the same pixel after clipping as well;
//! every comparison binary takes `--inspect X,Y`, and the viewer shows
//! the values at a clicked pixel.
//!
//! ## How real hardware does this
//!
//! The path above is one pixel at a time, as the slides argue it. A GPU
//! runs the same arithmetic on many pixels at once. Many set up `1/w` and
//! `v/w` once per triangle, as planes in window coordinates, and step
//! them; others blend weights after all: AMD's GCN interpolates each
//! attribute from the perspective-corrected barycentrics `I` and `J`
//! (`V_INTERP_P1_F32` and `V_INTERP_P2_F32`), and Intel's hardware hands
//! such barycentrics to the shader. The pipeline every program draws
//! through runs this crate's formulas that way, four pixels a step
//! ([`TriangleVaryings::at_lanes`], in the `pipeline` crate's lanes):
//! each lane does [`smooth`]'s arithmetic for its pixel in the same order,
//! so the pictures are the same to the bit (`BENCHMARKS.md`).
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
//! cargo test -p rational --features exercise --test exercises
//! cargo run  -p rational --features exercise
//! ```

pub mod demo;
mod drawing;
pub mod inspect;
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

/// The exercises of `src/exercise.rs`, in the order of its file: the one
/// place each is named (its tests, `cargo run -p ch15 -- exercises` and
/// `ch15 hint` read it).
pub const EXERCISES: &[judge::Exercise] = &[
    judge::Exercise {
        krate: "rational",
        number: 1,
        function: "noperspective",
        slides: "7-9",
        hints: &[
            "Slide 7: the wrong way blends the vertices' values exactly as the rasterizer's window weights say.",
            "Each varying j on its own: weight k times vertex k's value, added up.",
            "std::array::from_fn(|j| (l0 * v0[j] + l1 * v1[j] + l2 * v2[j]) as f32).",
        ],
    },
    judge::Exercise {
        krate: "rational",
        number: 2,
        function: "internal",
        slides: "24-25",
        hints: &[
            "Slides 22 and 25: which two per-vertex numbers are affine in window coordinates?",
            "v/w for each varying, and 1/w. A vertex with w <= 0 is behind the eye: OpenGL clips it before this point, so refuse it.",
            "None unless w > 0 and every input is finite; else inv_w = 1/w and v_over_w[j] = v[j] * inv_w.",
        ],
    },
    judge::Exercise {
        krate: "rational",
        number: 3,
        function: "smooth",
        slides: "28-29",
        hints: &[
            "Slide 28: blend what is affine in window coordinates, then undo the division.",
            "Blend v/w and 1/w with the window weights, each on its own.",
            "v = (Σ λ_k v_k/w_k) / (Σ λ_k / w_k), one division a pixel, converted to f32 at the end.",
        ],
    },
    judge::Exercise {
        krate: "rational",
        number: 4,
        function: "window_fraction",
        slides: "18-23, 28",
        hints: &[
            "Slide 28 gives v at window fraction s along the edge: blend v/w and 1/w with weights (1 - s) and s, then divide. Set that equal to v.",
            "Multiply out: (1 - s) v_a/w_a + s v_b/w_b = v ((1 - s)/w_a + s/w_b). Move everything to one side and group by (1 - s) and s.",
            "With d_k = (v_k - v) / w_k the equation is (1 - s) d_a + s d_b = 0, so s = d_a / (d_a - d_b): a clip crossing again.",
        ],
    },
];
