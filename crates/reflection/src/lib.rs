//! # reflection: mirrors, glass and light probes (slides 34-43)
//!
//! *Floor 7, the last concept. Uses `cubemap` and `pipeline`; `ch15` and the viewer use every floor.*
//!
//! ## The bounce
//!
//! A perfect mirror shows, at each point, what lies in one direction: the
//! direction to the eye, bounced about the normal. With `w` the unit
//! vector from the surface towards the eye and `n` the unit normal,
//!
//! ```text
//! B(w) = 2 (w · n) n - w
//! ```
//!
//! ([`bounce`]): the part of `w` along `n` is kept, the part across it
//! flipped, so `|B(w)| = |w|`, `n · B(w) = n · w` (angle in equals angle
//! out), and `B(B(w)) = w`. GLSL's built-in `reflect(I, N) = I - 2 (N · I) N`
//! takes the *incident* direction instead, `I = -w`: `B(w) = reflect(-w, n)`
//! ([`reflect`]). Glass bends the ray instead, by Snell's law
//! `sin θ_t = η sin θ_i`; where `η sin θ_i > 1` no refracted ray exists
//! (total internal reflection): GLSL's `refract(I, N, η)` then returns the
//! zero vector, and [`refract`] returns `None`.
//! [`schlick`] is the usual estimate of how much a glass surface reflects.
//!
//! ## Light probes (slides 34-36)
//!
//! What a mirror shows can be photographed: a mirrored ball seen from far
//! away shows the whole sphere of directions on one disk ([`probe`]). The
//! ball's point with normal `n = (u, v, √(1 - u² - v²))` shows the
//! direction `B((0, 0, 1))`, so the direction `d` is seen at
//! `(d_x, d_y) / √(2 (1 + d_z))`. Slide 35 asks how to remove the camera,
//! which every probe shows at its centre: photograph a second probe from
//! 90° away and take the directions near each camera (and near each rim)
//! from the other probe ([`probe::combine`]).
//!
//! `cargo run -p reflection -- probe ball.jpg --out cube/` does it to a
//! photograph (PNG or JPEG): the ball's circle given (`--circle X,Y,R`,
//! pixels, `y` down) or found against a plain background, the camera
//! looking along `-z`, a second photograph from 90° to the right
//! (`--second`) to remove the camera and the rim; `--cubemap cube/` then
//! reads the result. Resolution runs out towards `-z`: a pixel of a ball
//! of radius `r` spans `2 / (r cos(θ/2))` radians at `θ` from the camera,
//! 1.5° at 30° from `-z` for `r = 300`, 8.8° at 5°.
//!
//! ## Environment maps (slides 37-43)
//!
//! Looking the bounced direction up in a cube map of the distant
//! surroundings makes a surface look like a mirror (slide 41's fragment
//! shader, [`demo::shade`]). The shader works in eye coordinates and the
//! cube map is indexed in world coordinates, so the direction is turned
//! back by the view's rotation first (slide 42, [`demo::world_from_eye`]).
//!
//! ### Slide 41's shader, corrected
//!
//! The fragment shader on slide 41 does not compile as printed, and one of
//! its lines misleads even where it does:
//!
//! 1. `uniform sampler2D uTexUnit0;` is then read with `textureCube`,
//!    which takes a `samplerCube`: a cube map is six textures looked up
//!    with a direction, not one looked up with `(s, t)`.
//! 2. `in vec3 nNormal;` is declared, but `main` reads `vNormal`, which
//!    nothing declares.
//! 3. `vec3 reflect(vec3 w, vec3 n)` computes the bounce
//!    `B(w) = 2 (w · n) n - w`, with `w` pointing *away* from the surface,
//!    under the name of a built-in that means the opposite. Desktop GLSL
//!    lets a shader replace a built-in (GLSL ES does not), so it runs, but
//!    the built-in `reflect(I, N) = I - 2 (N · I) N` takes the *incident*
//!    direction: given the slide's `w` it returns `-B(w)`, the mirror
//!    direction turned around, and `B(w) = reflect(-w, n)`. A reader who
//!    knows the built-in reads the line backwards. Name it for what it
//!    computes.
//!
//! With the three mended (and the cube map indexed in world coordinates,
//! slide 42), the shader [`demo::shade`] runs is
//!
//! ```glsl
//! #version 130
//! uniform samplerCube uEnvironment;
//! uniform mat3 uWorldFromEye;          // the view's rotation, inverted (slide 42)
//! in vec3 vNormal;                      // eye space
//! in vec4 vPosition;                    // eye space
//! out vec4 fragColor;
//!
//! vec3 bounce(vec3 w, vec3 n) {         // B(w) = 2 (w . n) n - w
//!     return 2.0 * dot(w, n) * n - w;
//! }
//!
//! void main() {
//!     vec3 n = normalize(vNormal);
//!     vec3 w = normalize(-vPosition.xyz);  // towards the eye
//!     vec3 r = uWorldFromEye * bounce(w, n);
//!     fragColor = vec4(texture(uEnvironment, r).rgb, 1.0);
//! }
//! ```
//!
//! (`texture` is `textureCube`'s name since GLSL 1.30; the built-in would
//! give the same `r` as `reflect(-w, n)`.)
//!
#![doc = include_str!("../doc/figure.md")]
//!
//! ## In GLSL
//!
//! Slide 41's shader as the `opengl` crate runs it (`shaders/mirror.frag`;
//! the slide's own text, with its three bugs marked, is `slide41.frag`
//! beside it), with [`bounce`] as its Rust, and glass with [`refract`]:
//!
//! ```glsl
//! vec3 w = normalize(-vPosition);                      // towards the eye
//! vec3 d = 2.0 * dot(w, uNormal) * uNormal - w;        // B(w), slide 34
//! fragColor = vec4(texture(uEnvironment, d).rgb, 1.0);
//!
//! vec3 d = refract(-w, uNormal, uEta);                 // glass, slide 43
//! if (d == vec3(0.0)) d = 2.0 * dot(w, uNormal) * uNormal - w;
//! ```
//!
//! ## Four fragments at a time
//!
//! A GPU runs this shader for many fragments at once, each instruction
//! for all of them. The viewer does the same four at a time ([`lanes`]):
//! `w`, its square root and divide, the bounce and `V⁻¹` for four eye
//! positions in the lanes of one vector, then the texels, four side by
//! side where the four directions point at one face (the cube map's
//! lanes, [`cubemap::lanes::nearest_four`] and
//! [`cubemap::lanes::bilinear_four`]), else a lane at a time. It is
//! the same arithmetic in the same order as [`bounce`] a fragment at a
//! time, so the same pixels (`tests/properties.rs` holds the two to the
//! bit), and the viewer's mirror frames take a quarter to a half less
//! time for it (BENCHMARKS.md, issue 30). With the `exercise` feature the
//! viewer runs your [`bounce`], a fragment at a time.
//!
//! ## The figure
//!
//! `cargo run -p reflection` draws the `mirror` scene ([`demo`]): the quad
//! of `quad` as a mirror (or `--material glass --eta E`) in the procedural
//! cube map (or `--cubemap DIR`), its eye-space position interpolated
//! `noperspective` (wrong) and `smooth` (correct).
//!
//! ## Exercises
//!
//! In `src/exercise.rs`, each with its task (hints on request: `cargo run
//! -p ch15 -- hint reflection N`), judged alone by `tests/exercises.rs`:
//!
//! 1. [`bounce`]: `B(w) = 2 (w · n) n - w`.
//! 2. [`refract`]: Snell's law, GLSL's way.
//!
//! ```text
//! cargo test -p reflection --features exercise --test exercises
//! cargo run  -p reflection --features exercise
//! ```

// The reference solution. Exercise mode keeps it compiled: while one
// exercise is judged, the others are the reference's (`judge::yours`).
// Only `cargo test --doc` leaves it out there, so that its examples do
// not run against the student file.
#[cfg(not(all(feature = "exercise", doctest)))]
mod bounce;
#[cfg(not(feature = "exercise"))]
pub use bounce::{bounce, refract};

#[cfg(feature = "exercise")]
mod exercise;
#[cfg(all(feature = "exercise", doctest))]
pub use exercise::{bounce, refract};
#[cfg(all(feature = "exercise", not(doctest)))]
mod judged;
#[cfg(all(feature = "exercise", not(doctest)))]
pub use judged::{bounce, refract};
pub mod demo;
mod drawing;
pub mod inspect;
pub mod lanes;
pub mod probe;

use glam::DVec3;

/// GLSL's `reflect(I, N) = I - 2 (N · I) N`, for the incident direction
/// `I`: the same as [`bounce`] of `-I`.
pub fn reflect(i: DVec3, n: DVec3) -> DVec3 {
    i - 2.0 * n.dot(i) * n
}

/// Schlick's approximation of the Fresnel reflectance at the angle with
/// cosine `cos_theta`: `R0 + (1 - R0) (1 - cos θ)⁵`, with
/// `R0 = ((1 - η) / (1 + η))²`.
pub fn schlick(cos_theta: f64, eta: f64) -> f64 {
    let r0 = ((1.0 - eta) / (1.0 + eta)).powi(2);
    r0 + (1.0 - r0) * (1.0 - cos_theta).powi(5)
}

/// The most reflections inside a ball that [`through_ball`] follows.
pub const MAX_INSIDE: usize = 8;

/// The direction a ray leaves a glass ball in: the ray from the eye (at
/// the origin of eye space) meets the ball of radius 1 around `centre` at
/// `q`, refracts in (`refract(i, n, eta)` with `i = q / |q|` and the
/// outward normal `n` at `q`), crosses the ball to the far side, where
/// the chord from `p` along `d` ends at `p + t d` with
/// `t = -b + √(b² - c)`, `b = d · (p - centre)`, `c = |p - centre|² - 1`
/// (`t = -2b` for a `p` on the sphere), and refracts out
/// (`refract(d, -n', 1 / eta)`, `n'` the outward normal there). Where
/// refraction is impossible the ray reflects (outside: [`bounce`] of
/// `-i`; inside: [`reflect`] off the far side, then on to the next chord),
/// at most [`MAX_INSIDE`] times inside. For a sphere the angle inside at
/// the exit equals the angle of the entry, so the first exit never
/// reflects totally; the loop is there for what is not a sphere to
/// rounding. `None` for a `q` or `n` that is zero or not finite.
pub fn through_ball(q: DVec3, n: DVec3, centre: DVec3, eta: f64) -> Option<DVec3> {
    let i = q.try_normalize()?;
    let n = n.try_normalize()?;
    let Some(mut d) = refract(i, n, eta) else {
        return Some(reflect(i, n));
    };
    let mut p = q;
    for _ in 0..MAX_INSIDE {
        let (b, c) = (d.dot(p - centre), (p - centre).length_squared() - 1.0);
        p += (-b + (b * b - c).max(0.0).sqrt()) * d;
        let out = (p - centre).try_normalize()?;
        match refract(d, -out, 1.0 / eta) {
            Some(leaving) => return Some(leaving),
            None => d = reflect(d, -out),
        }
    }
    Some(d)
}

/// The exercises of `src/exercise.rs`, in the order of its file: the one
/// place each is named (its tests, `cargo run -p ch15 -- exercises` and
/// `ch15 hint` read it).
pub const EXERCISES: &[judge::Exercise] = &[
    judge::Exercise {
        krate: "reflection",
        number: 1,
        function: "bounce",
        slides: "34, 40",
        hints: &[
            "Slide 34: split w into its part along n and its part along the surface. Which part does a mirror flip?",
            "The part along n, (w · n) n, stays; the part along the surface, w - (w · n) n, is negated.",
            "B(w) = 2 (w · n) n - w.",
        ],
    },
    judge::Exercise {
        krate: "reflection",
        number: 2,
        function: "refract",
        slides: "43",
        hints: &[
            "Slide 43, Snell's law: η₁ sin θ₁ = η₂ sin θ₂. When has it no solution?",
            "With cos = n · i (negative: i travels towards the surface), k = 1 - η² (1 - cos²) is cos² of the refracted angle; k < 0 is total internal reflection.",
            "None if k < 0, else η i - (η cos + √k) n, with η = eta.",
        ],
    },
];
