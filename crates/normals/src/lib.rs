//! # normals: normal maps (slides 32-33)
//!
//! *Floor 6 (beside `cubemap`). Draws through `pipeline`.*
//!
//! ## A texture that stores directions
//!
//! A texel's three channels need not be a colour. In a **normal map** they
//! are the three coordinates of the surface normal at that point, which the
//! fragment shader then lights with: fine relief without more triangles.
//! A unit normal's coordinates lie in `[-1, 1]`, a texel's channels in
//! `[0, 1]` (bytes `0..=255`), hence the two conversions of slide 33:
//!
//! ```text
//! rgb = n / 2 + 0.5            (encode, then round to the nearest code)
//! n   = 2 rgb - 1              (decode, then renormalize)
//! ```
//!
//! ([`encode`], [`decode`], at 8 or 16 bits a channel.) Red is `x`
//! (right), green `y` (up), blue `z` (out of the surface), so a flat map is
//! the familiar lilac `(128, 128, 255)`.
//!
#![doc = include_str!("../doc/figure.md")]
//!
//! ## Which frame
//!
//! The usual map is written in **tangent space**: `x` along the texture's
//! `u`, `y` along `v`, `z` along the surface normal. The shader turns a
//! decoded `n_t` into eye space with the surface's tangent frame,
//! `n = normalize(n_t.x T + n_t.y B + n_t.z N)` ([`TangentFrame`]), where
//! `T = ∂p/∂u` and `B = ∂p/∂v` come from a triangle's positions and texture
//! coordinates ([`tangent_frame`]). Two conventions exist: OpenGL and glTF
//! store `+y` in green, DirectX stores `-y` ([`flip_green`], its own
//! inverse). Reading one as the other negates the `v` component of every
//! normal: the slopes that face up or down the texture swap their
//! lighting, those that face left or right keep theirs. Under a light with
//! a component along `B` the bevels along `v` look dented; under a light
//! with none (`l · B = 0`) the mistake cannot be seen at all, which is why
//! the figure's light comes from above (`l · B ≈ 0.49`).
//!
//! ## In GLSL
//!
//! The `opengl` crate's `shaders/normal_map.frag`, the fragment shader that
//! [`decode`] and [`TangentFrame::to_frame`] are the Rust of (slide 33):
//!
//! ```glsl
//! vec3 c = texture(uNormalMap, vTexCoord).rgb;   // each channel in [0, 1]
//! vec3 n_t = 2.0 * c - 1.0;                      // n = 2 rgb - 1
//! if (uDirectX) n_t.y = -n_t.y;                  // green stored down
//! vec3 n = normalize(n_t.x * uT + n_t.y * uB + n_t.z * uN);
//! ```
//!
//! ## Precision, beyond the slides
//!
//! Rounding a channel to the nearest code moves it by at most half a
//! code, which is `1/max` in `n`'s units (a code spans `2/max` of
//! `[-1, 1]`); three channels together move `n` by at most `√3/max`, and
//! renormalizing at most doubles that. So `decode(encode(n))` lies within
//! `2√3 / max` of `n`: 0.0136 at 8 bits, 5.3e-5 at 16.
//! Octahedral encoding ([`encode_octahedral`], Cigolle et al. 2014) stores
//! the same direction in two channels, far more precisely for the same
//! bits. Measured over 10⁶ directions spread evenly over the sphere
//! (`cargo run --release -p normals --example encoding_table`):
//!
#![doc = include_str!("../doc/table.md")]
//!
//! ## The figure
//!
//! `cargo run -p normals` draws the `bumps` scene of `SCENES.md` ([`demo`]):
//! the tilted quad with one bevelled tile a checker square (a map made
//! from a height field, [`normal_map_from_heights`]; or yours with
//! `--normal-map FILE.png`, `--convention gl|dx`), lit by one directional
//! light, with the texture coordinates `noperspective` (wrong) and `smooth`
//! (correct), and the two mistakes: decoding without `2 rgb - 1`, and the
//! green channel read the wrong way. `--shade normal` writes the eye-space
//! normal as `round((n / 2 + 0.5) 255)`.
//!
//! ## Exercises
//!
//! In `src/exercise.rs`, each with its task (hints on request: `cargo run
//! -p ch15 -- hint normals N`), judged alone by `tests/exercises.rs`:
//!
//! 1. [`encode`]: `rgb = n / 2 + 0.5`, rounded.
//! 2. [`decode`]: `n = 2 rgb - 1`, renormalized.
//! 3. [`tangent_frame`]: `T` and `B` from a textured triangle.
//!
//! ```text
//! cargo test -p normals --features exercise --test exercises
//! cargo run  -p normals --features exercise
//! ```

pub mod demo;
mod drawing;
pub mod inspect;
// The reference solution. Exercise mode keeps it compiled: while one
// exercise is judged, the others are the reference's (`judge::yours`).
// Only `cargo test --doc` leaves it out there, so that its examples do
// not run against the student file.
#[cfg(not(all(feature = "exercise", doctest)))]
mod encoding;
#[cfg(not(feature = "exercise"))]
pub use encoding::{decode, encode, tangent_frame};

#[cfg(feature = "exercise")]
mod exercise;
#[cfg(all(feature = "exercise", doctest))]
pub use exercise::{decode, encode, tangent_frame};
#[cfg(all(feature = "exercise", not(doctest)))]
mod judged;
#[cfg(all(feature = "exercise", not(doctest)))]
pub use judged::{decode, encode, tangent_frame};
mod frame;
mod maps;
mod octahedral;

pub use frame::{TangentFrame, flip_green};
pub use maps::{
    MAX_SIDE, MapError, bevelled_tiles, decode_normal_map, normal_map_from_heights,
    read_normal_map, sample_nearest,
};
pub use octahedral::{
    decode_octahedral, encode_octahedral, octahedral_direction, octahedral_point,
};

/// The exercises of `src/exercise.rs`, in the order of its file: the one
/// place each is named (its tests, `cargo run -p ch15 -- exercises` and
/// `ch15 hint` read it).
pub const EXERCISES: &[judge::Exercise] = &[
    judge::Exercise {
        krate: "normals",
        number: 1,
        function: "encode",
        slides: "32-33",
        hints: &[
            "Slide 33: a channel stores a number in [0, 1]; a unit normal's coordinates run over [-1, 1].",
            "Make n unit length first (a zero or non-finite n has no direction: None), then map [-1, 1] to [0, 1] and scale to 0..max.",
            "rgb = round((n̂ / 2 + 1/2) · max) per channel, n̂ = n.try_normalize()?.",
        ],
    },
    judge::Exercise {
        krate: "normals",
        number: 2,
        function: "decode",
        slides: "32-33",
        hints: &[
            "Slide 33: undo exercise 1. A code above max is no texel.",
            "c = code / max per channel, then n = 2c - 1; quantization leaves it a little off unit length.",
            "None if max == 0 or a code exceeds max; else DVec3::new(2c_r - 1, 2c_g - 1, 2c_b - 1).try_normalize().",
        ],
    },
    judge::Exercise {
        krate: "normals",
        number: 3,
        function: "tangent_frame",
        slides: "32-33",
        hints: &[
            "T is the direction in which u grows across the surface, ∂p/∂u; B the one of v. Both edges and their uv differences are needed.",
            "p_k - p_0 = T (u_k - u_0) + B (v_k - v_0) for k = 1, 2: a 2x2 system [T B] = [e1 e2] [Δuv1 Δuv2]⁻¹.",
            "N = normalize(e1 × e2); T = normalize(∂p/∂u - N (N · ∂p/∂u)); mirrored = (N × T) · ∂p/∂v < 0; B = ±N × T.",
        ],
    },
];
