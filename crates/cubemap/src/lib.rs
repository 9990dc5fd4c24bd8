//! # cubemap: cube maps (slides 37-39)
//!
//! *Floor 6 (beside `normals`). Draws through `pipeline`; `reflection` looks its maps up.*
//!
//! ## Six textures around the scene
//!
//! The environment far from an object (sky, room, horizon) can be stored
//! as six square textures on the faces of a large cube around it: a
//! **cube map**. Each texel is the colour seen along one direction, so a
//! cube map is looked up not with texture coordinates but with a
//! *direction*: GLSL's `textureCube(sampler, r)` (a `samplerCube`).
//!
//! ## The lookup
//!
//! The direction's largest coordinate in magnitude, the *major axis*,
//! picks the face ([`face`]); dividing the other two by it projects `r`
//! onto that face at distance 1, where OpenGL's table turns them into
//! `(s, t)` in `[0, 1]²` ([`face_coordinates`]), and `(s, t)` picks a texel
//! as for any 2D texture, with row 0 at the top of the face's file.
//! OpenGL's table (the GL specification's "Cube Map Texture Selection",
//! section 8.13 of GL 4.6, copied in `SCENES.md`):
//!
//! | major axis | face | `sc` | `tc` | `ma` |
//! | --- | --- | --- | --- | --- |
//! | `+x` | `px` | `-r_z` | `-r_y` | `r_x` |
//! | `-x` | `nx` | `+r_z` | `-r_y` | `r_x` |
//! | `+y` | `py` | `+r_x` | `+r_z` | `r_y` |
//! | `-y` | `ny` | `+r_x` | `-r_z` | `r_y` |
//! | `+z` | `pz` | `+r_x` | `-r_y` | `r_z` |
//! | `-z` | `nz` | `-r_x` | `-r_y` | `r_z` |
//!
//! with `s = (sc / |ma| + 1) / 2` and `t = (tc / |ma| + 1) / 2`. Where two
//! magnitudes tie, the GL specification leaves the face to the
//! implementation; `SCENES.md` fixes it, so that pictures compare pixel
//! for pixel: `z` wins, then `y`. The
//! lookup is the same for `r` and `k r` (`k > 0`): only the direction
//! matters. [`direction`] goes back from a face point to its direction;
//! bilinear filtering that crosses an edge fetches its missing texels from
//! the neighbouring face ([`CubeMap::sample_bilinear`]).
//!
#![doc = include_str!("../doc/figure.md")]
//!
//! ## In GLSL
//!
//! A shader never picks the face: `texture(samplerCube, d)` (GLSL 1.30's
//! `textureCube`) does the lookup above in the driver. The `opengl`
//! crate's `shaders/skybox.frag`, whose Rust is [`CubeMap::sample_nearest`]:
//!
//! ```glsl
//! uniform samplerCube uEnvironment;
//! fragColor = vec4(texture(uEnvironment, vPosition).rgb, 1.0);
//! ```
//!
//! ## The figure
//!
//! `cargo run -p cubemap` draws the `skybox` scene of `SCENES.md`
//! ([`demo`]): the eye at the centre of the cube `[-1, 1]³` (drawn as 12
//! triangles, clipped, since most of the cube is behind the eye), the
//! varying being each vertex's position `p`, and each fragment the cube
//! map at direction `p`. With `p` interpolated `smooth`, every pixel shows
//! the direction of its own ray; `noperspective` bends the cube's straight
//! edges and checks. `--cubemap DIR` takes six faces (`px.png` ...
//! `nz.png`), `--cubemap FILE.png` a horizontal cross.
//!
//! ## Four lookups a step: how real hardware does it
//!
//! [`CubeMap::sample_nearest`] and [`CubeMap::sample_bilinear`] are the
//! lookup for one direction, as the slides give it. A GPU's texture unit
//! takes a quad of neighbouring pixels at once, and so does the viewer:
//! its skybox keeps each pixel's direction and face, then looks up four
//! neighbours on one face side by side ([`lanes::look_up_rows`]):
//!
//! | one direction ([`CubeMap::nearest_on`], [`CubeMap::bilinear_on`]) | four on one face ([`lanes::nearest_four`], [`lanes::bilinear_four`]) |
//! | --- | --- |
//! | `s = (sc / \|ma\| + 1) / 2`, `t` | the same for four directions in the lanes of one vector |
//! | the texel `(floor(s n), floor(t n))`, clamped | four texel addresses at once, then four reads |
//! | bilinear: four texels, a channel at a time blended by `fx`, `fy` | each lane's four texels as two 8-byte reads; each channel of the four pixels in its own vector |
//! | an edge texel from the next face | that lane alone, as on the left |
//!
//! Each lane does its direction's arithmetic in the same order, so both
//! give the same bytes (`tests/properties.rs`, `tests/skybox.rs`).
//!
//! ## Exercises
//!
//! In `src/exercise.rs`, each with its task (hints on request: `cargo run
//! -p ch15 -- hint cubemap N`), judged alone by `tests/exercises.rs`:
//!
//! 1. [`face`]: the major axis and its side, with the tie rule.
//! 2. [`face_coordinates`]: OpenGL's table.
//!
//! ```text
//! cargo test -p cubemap --features exercise --test exercises
//! cargo run  -p cubemap --features exercise
//! ```

pub mod demo;
mod drawing;
mod face;
pub mod inspect;
pub mod lanes;
// The reference solution. Exercise mode keeps it compiled: while one
// exercise is judged, the others are the reference's (`judge::yours`).
// Only `cargo test --doc` leaves it out there, so that its examples do
// not run against the student file.
#[cfg(not(all(feature = "exercise", doctest)))]
mod lookup;
#[cfg(not(feature = "exercise"))]
pub use lookup::{face, face_coordinates};

#[cfg(feature = "exercise")]
mod exercise;
#[cfg(all(feature = "exercise", doctest))]
pub use exercise::{face, face_coordinates};
#[cfg(all(feature = "exercise", not(doctest)))]
mod judged;
#[cfg(all(feature = "exercise", not(doctest)))]
pub use judged::{face, face_coordinates};
mod map;

pub use face::Face;
pub use map::{
    CubeMap, CubeMapError, MAX_FACE, decode_image, decode_image_exposed, direction, read_image,
    read_image_exposed,
};

/// The exercises of `src/exercise.rs`, in the order of its file: the one
/// place each is named (its tests, `cargo run -p ch15 -- exercises` and
/// `ch15 hint` read it).
pub const EXERCISES: &[judge::Exercise] = &[
    judge::Exercise {
        krate: "cubemap",
        number: 1,
        function: "face",
        slides: "37-38",
        hints: &[
            "Slide 38: which of the six faces does (0.2, -0.9, 0.3) point at? Why?",
            "The face of the largest coordinate in magnitude, on that coordinate's side. SCENES.md breaks ties: z first, then y.",
            "Compare |r_z| >= |r_x| and |r_z| >= |r_y| first, then |r_y| >= |r_x|, else x; the sign picks Pos or Neg. None for zero or non-finite.",
        ],
    },
    judge::Exercise {
        krate: "cubemap",
        number: 2,
        function: "face_coordinates",
        slides: "38",
        hints: &[
            "SCENES.md's table gives, per face, sc, tc and ma. Work out one face by hand: where does (1, 0, 0) land on +x?",
            "Divide sc and tc by |ma| (the magnitude: on a negative face ma < 0), which puts them in [-1, 1]; then map to [0, 1].",
            "s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2 with the table's row for the face.",
        ],
    },
];
