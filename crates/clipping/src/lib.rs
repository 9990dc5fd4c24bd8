//! # clipping: clipping in clip space (slide 24)
//!
//! *Floor 4. Uses `rational`'s varyings and `barycentric`'s rasterizer; `pipeline` builds on it.*
//!
//! ## Why before the divide
//!
//! A vertex behind the eye has `w_c < 0`. Divide by it and it lands on the
//! wrong side of the screen, mirrored through the centre: a triangle with
//! one such vertex is drawn as a shape that has nothing to do with what
//! the eye sees (the left panel below). So OpenGL clips every triangle
//! *before* the divide, in clip coordinates, against the view volume
//!
//! ```text
//! -w <= x <= w,    -w <= y <= w,    -w <= z <= w.
//! ```
//!
//! With `gluPerspective`'s `P`, the near plane `z = -w` alone removes
//! everything with `w <= 0`: there `w_c = -z_e`, and `z_c >= -w_c` works
//! out to `z_e <= -near`, so `w_c >= near > 0`. That is a fact of this
//! `P`, not of clipping: for another `P` only the six planes together
//! keep `w >= 0`.
//!
#![doc = include_str!("../doc/figure.md")]
//!
//! ## How
//!
//! Each plane has a signed distance that is linear in the clip
//! coordinates, `w - x` for `x <= w` and so on ([`signed_distance`]).
//! Sutherland-Hodgman clips a convex polygon against one plane by walking
//! its edges: keep each vertex that is inside, and where an edge crosses
//! the plane, add the point where the distance is zero ([`clip_against`]).
//! Doing this for the six planes in turn leaves a convex polygon of at most
//! `3 + 6` vertices ([`clip_triangle`]), drawn as a fan of triangles
//! ([`Polygon::fan`]).
//!
//! A new vertex on the edge from `a` to `b` is at `t = d_a / (d_a - d_b)`,
//! and its clip coordinates *and its varyings* are `a + t (b - a)`
//! ([`intersect`]). That linear interpolation is exact: clip coordinates
//! are a linear function of object coordinates (`P M`), so the point at
//! parameter `t` along the clip-space edge is the point at the same `t`
//! along the object-space edge, where every varying is affine.
//!
//! ### Why `noperspective` varyings are clipped differently
//!
//! That argument holds for a varying that is affine in object
//! coordinates, GLSL's `smooth`. A `noperspective` varying is linear in
//! *window* coordinates instead, and clip-space `t` is not the window
//! parameter along the edge: the new vertex lands in the window at `s = t
//! w_b / ((1 - t) w_a + t w_b)`. OpenGL therefore gives it `v_a + s (v_b -
//! v_a)` (the GL core specification's "Clipping Shader Outputs",
//! section 13.5.1 of GL 4.5, under "Primitive Clipping"), which is
//! clipping `v w` linearly and dividing by the new `w`
//! ([`clip_triangle_for`]). So clipping never bends
//! a `noperspective` picture of a triangle in front of the eye; it only
//! cuts it at the edges of the view volume. (Interpolated with the
//! clip-space `t`, the wrong panel of a quad that crosses the sides of
//! the window would grow bends of its own that the lecture's mistake does
//! not make.) A triangle reaching behind the eye, as the floor's do, has
//! no window-linear interpolant to keep; there the crate interpolates in
//! clip space for both, and the affine panel shows the fan's bends.
//!
//! ## The figure
//!
//! `cargo run -p clipping` draws the `floor` scene, whose near corners lie
//! behind the eye ([`demo`]): divided before clipping (wrong), the clipped
//! triangles interpolated `noperspective` (wrong too) and `smooth`
//! (correct). Each clipped polygon is split into the fan of triangles from
//! its first vertex; the affine panel depends on that split.
//!
//! ## Exercises
//!
//! In `src/exercise.rs`, each with its task (hints on request: `cargo run
//! -p ch15 -- hint clipping N`), judged alone by `tests/exercises.rs`:
//!
//! 1. [`signed_distance`]: the six planes as `something >= 0`.
//! 2. [`intersect`]: the new vertex and its varyings.
//! 3. [`clip_against`]: one Sutherland-Hodgman pass.
//!
//! ```text
//! cargo test -p clipping --features exercise --test exercises
//! cargo run  -p clipping --features exercise
//! ```

// The reference solution. Exercise mode keeps it compiled: while one
// exercise is judged, the others are the reference's (`judge::yours`).
// Only `cargo test --doc` leaves it out there, so that its examples do
// not run against the student file.
#[cfg(not(all(feature = "exercise", doctest)))]
mod clip;
#[cfg(not(feature = "exercise"))]
pub use clip::{clip_against, intersect, signed_distance};

#[cfg(feature = "exercise")]
mod exercise;
#[cfg(all(feature = "exercise", doctest))]
pub use exercise::{clip_against, intersect, signed_distance};
#[cfg(all(feature = "exercise", not(doctest)))]
mod judged;
#[cfg(all(feature = "exercise", not(doctest)))]
pub use judged::{clip_against, intersect, signed_distance};
pub mod demo;
mod drawing;
pub mod inspect;
mod polygon;

pub use polygon::{ClipVertex, MAX_VERTICES, Plane, Polygon};
use rational::Interpolation;

/// The part of `polygon` inside the view volume: [`clip_against`] each of
/// the six planes in turn. Empty if any coordinate is not finite, and
/// empty (and marked [`overflowed`](Polygon::overflowed)) if a pass ran
/// out of room (the tests find no triangle that does, clipped once or
/// twice): no picture is better than a polygon with a corner missing.
pub fn clip_polygon<const N: usize>(polygon: &Polygon<N>) -> Polygon<N> {
    let finite = polygon
        .vertices()
        .iter()
        .all(|v| v.clip.is_finite() && v.varyings.iter().all(|x| x.is_finite()));
    if !finite {
        return Polygon::empty();
    }
    let mut p = *polygon;
    for plane in Plane::ALL {
        p = clip_against(&p, plane);
        if p.overflowed() {
            return Polygon::overflowed_empty();
        }
        if p.is_empty() {
            break;
        }
    }
    p
}

/// The part of a triangle inside the view volume, as a convex polygon
/// (empty when it lies wholly outside; the triangle itself, unchanged,
/// when it lies wholly inside).
pub fn clip_triangle<const N: usize>(t: [ClipVertex<N>; 3]) -> Polygon<N> {
    clip_polygon(&Polygon::triangle(t))
}

/// [`clip_triangle`] for varyings interpolated with `interpolation`.
///
/// `smooth` varyings are affine in clip coordinates, so a new vertex at
/// `t` along the edge from `a` to `b` gets `v_a + t (v_b - v_a)` (slide 24).
/// A `noperspective` varying is linear in *window* coordinates instead,
/// and OpenGL keeps it so ("Clipping Shader Outputs", section 13.5.1
/// of the GL 4.5 core specification): the new vertex gets
/// `v_a + s (v_b - v_a)` with the window parameter
/// `s = t w_b / ((1 - t) w_a + t w_b)`. That is what clipping `v w`
/// linearly and dividing the result by the new vertex's `w` gives, which
/// is how it is done here. Kept vertices keep their varyings exactly.
/// So where every vertex lies in front of the eye, clipping does not
/// change a `noperspective` picture: it only cuts it at the view volume.
///
/// A triangle with a vertex at or behind the eye (`w <= 0`, the `floor`
/// and `skybox` scenes) has no window-linear varying to keep: its
/// `noperspective` vertices are interpolated in clip space, like `smooth`
/// ones (`SCENES.md` leaves those affine panels to the binary).
pub fn clip_triangle_for<const N: usize>(
    t: [ClipVertex<N>; 3],
    interpolation: Interpolation,
) -> Polygon<N> {
    let in_front = t.iter().all(|v| v.clip.w > 0.0);
    if interpolation == Interpolation::Smooth || !in_front {
        return clip_triangle(t);
    }
    let times_w = |v: ClipVertex<N>| ClipVertex {
        clip: v.clip,
        varyings: v.varyings.map(|x| x * v.clip.w),
    };
    let clipped = clip_triangle(t.map(times_w));
    if clipped.overflowed() {
        return clipped;
    }
    let mut out = Polygon::empty();
    for v in clipped.vertices() {
        out.push(match t.iter().find(|kept| kept.clip == v.clip) {
            Some(kept) => *kept,
            None => ClipVertex {
                clip: v.clip,
                varyings: v.varyings.map(|x| x / v.clip.w),
            },
        });
    }
    out
}

/// The exercises of `src/exercise.rs`, in the order of its file: the one
/// place each is named (its tests, `cargo run -p ch15 -- exercises` and
/// `ch15 hint` read it).
pub const EXERCISES: &[judge::Exercise] = &[
    judge::Exercise {
        krate: "clipping",
        number: 1,
        function: "signed_distance",
        slides: "24",
        hints: &[
            "Slide 24: the view volume is -w <= x <= w, and the same for y and z. Each plane is one of these six inequalities.",
            "Write each inequality as `something >= 0`, without dividing by w (clip space is where w may still be negative).",
            "Left: w + x. Right: w - x. Bottom: w + y. Top: w - y. Near: w + z. Far: w - z.",
        ],
    },
    judge::Exercise {
        krate: "clipping",
        number: 2,
        function: "intersect",
        slides: "24",
        hints: &[
            "Slide 24: the signed distance is linear along the edge. Where is it zero?",
            "At t = da / (da - db). Clip space is linear in object space, so everything, clip coordinates and varyings alike, is interpolated with that same t.",
            "ClipVertex { clip: a.clip + t * (b.clip - a.clip), varyings: from_fn(|j| a.varyings[j] + t * (b.varyings[j] - a.varyings[j])) }.",
        ],
    },
    judge::Exercise {
        krate: "clipping",
        number: 3,
        function: "clip_against",
        slides: "24",
        hints: &[
            "Sutherland-Hodgman walks the polygon's edges once, wrapping around, and decides for each edge what to keep.",
            "For the edge a -> b: keep a if its distance is >= 0; add the crossing if the ends are strictly on opposite sides (an end with distance 0 is its own crossing). Call crate::signed_distance and crate::intersect: they are the reference's while this exercise is judged alone.",
            "Compute a crossing from the inside end to the outside one whichever way you walk (intersect(b, a, db, da) when a is outside), so two triangles sharing the edge make the very same vertex.",
        ],
    },
];
