//! # clipping: clipping in clip space (slide 24)
//!
//! ## Why before the divide
//!
//! A vertex behind the eye has `w_c < 0`. Divide by it and it lands on the
//! wrong side of the screen, mirrored through the centre: a triangle with
//! one such vertex is drawn as a shape that has nothing to do with what
//! the eye sees (the middle panel below). So OpenGL clips every triangle
//! *before* the divide, in clip coordinates, against the view volume
//!
//! ```text
//! -w <= x <= w,    -w <= y <= w,    -w <= z <= w.
//! ```
//!
//! The near plane `z = -w` alone already removes everything with `w <= 0`.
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
//! In `src/exercise.rs`, each with its task and a hint:
//!
//! 1. [`signed_distance`]: the six planes as `something >= 0`.
//! 2. [`intersect`]: the new vertex and its varyings.
//! 3. [`clip_against`]: one Sutherland-Hodgman pass.
//!
//! ```text
//! cargo test -p clipping --features exercise
//! cargo run  -p clipping --features exercise
//! ```

#[cfg_attr(feature = "exercise", path = "exercise.rs")]
mod clip;
pub mod demo;
mod polygon;

pub use clip::{clip_against, intersect, signed_distance};
pub use polygon::{ClipVertex, MAX_VERTICES, Plane, Polygon};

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
