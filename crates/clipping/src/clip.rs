//! The reference solution of the exercises: distances to a plane, the
//! intersection of an edge with it, one Sutherland-Hodgman pass. The
//! student's version of this file is `exercise.rs`.

use crate::{ClipVertex, Plane, Polygon};

/// Exercise 1: the signed distance of a clip-space point to a plane of
/// the view volume, up to a positive factor: positive inside, zero on the
/// plane. For `x <= w` it is `w - x`; for `-w <= x` it is `w + x`; and so
/// on. It is linear in the clip coordinates, which is why clipping in clip
/// space is exact (slide 24).
pub fn signed_distance(plane: Plane, clip: glam::DVec4) -> f64 {
    match plane {
        Plane::Left => clip.w + clip.x,
        Plane::Right => clip.w - clip.x,
        Plane::Bottom => clip.w + clip.y,
        Plane::Top => clip.w - clip.y,
        Plane::Near => clip.w + clip.z,
        Plane::Far => clip.w - clip.z,
    }
}

/// Exercise 2 (slide 24): where the edge from `a` to `b` crosses `plane`,
/// given their signed distances `da` and `db` of opposite signs. With
/// `t = da / (da - db)` the new vertex is `a + t (b - a)`, for the clip
/// coordinates and for every varying alike: linear interpolation in clip
/// space.
pub fn intersect<const N: usize>(
    a: &ClipVertex<N>,
    b: &ClipVertex<N>,
    da: f64,
    db: f64,
) -> ClipVertex<N> {
    let t = da / (da - db);
    ClipVertex {
        clip: a.clip + t * (b.clip - a.clip),
        varyings: std::array::from_fn(|j| a.varyings[j] + t * (b.varyings[j] - a.varyings[j])),
    }
}

/// Exercise 3: one pass of Sutherland-Hodgman. Walk around `polygon`; for
/// each edge from `a` to `b`, keep `a` if it is inside (`d >= 0`), and add
/// the crossing point if the ends lie strictly on opposite sides
/// (`da > 0 > db` or `da < 0 < db`); an end *on* the plane (`d = 0`) is
/// its own crossing and is kept, not doubled. The crossing is always
/// computed from the inside end, so two triangles that share the edge
/// (and walk it in opposite directions) make the very same vertex.
pub fn clip_against<const N: usize>(polygon: &Polygon<N>, plane: Plane) -> Polygon<N> {
    let mut out = Polygon::empty();
    let v = polygon.vertices();
    for k in 0..v.len() {
        let (a, b) = (&v[k], &v[(k + 1) % v.len()]);
        let (da, db) = (
            crate::signed_distance(plane, a.clip),
            crate::signed_distance(plane, b.clip),
        );
        if da >= 0.0 {
            out.push(*a);
        }
        if da > 0.0 && db < 0.0 {
            out.push(crate::intersect(a, b, da, db));
        } else if da < 0.0 && db > 0.0 {
            out.push(crate::intersect(b, a, db, da));
        }
    }
    out
}
