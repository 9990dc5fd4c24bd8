//! The reference solution of the exercises: which face a direction
//! points at, and where on it (OpenGL's table, `SCENES.md`). The
//! student's version of this file is `exercise.rs`.

use crate::Face;
use glam::DVec3;

/// Exercise 1 (slide 38): the face a direction `r` points at: the one of
/// its largest coordinate in magnitude (the *major axis*), on that
/// coordinate's side. Where two magnitudes tie, `z` wins, then `y`.
/// `None` for the zero vector or a direction that is not finite.
#[inline]
pub fn face(r: DVec3) -> Option<Face> {
    if !r.is_finite() || r == DVec3::ZERO {
        return None;
    }
    let a = r.abs();
    Some(if a.z >= a.x && a.z >= a.y {
        if r.z >= 0.0 { Face::PosZ } else { Face::NegZ }
    } else if a.y >= a.x {
        if r.y >= 0.0 { Face::PosY } else { Face::NegY }
    } else if r.x >= 0.0 {
        Face::PosX
    } else {
        Face::NegX
    })
}

/// Exercise 2 (slide 38): where `r` meets `face`, as `(s, t)` in `[0, 1]²`:
/// `s = (sc / |ma| + 1) / 2`, `t = (tc / |ma| + 1) / 2`, with `sc`, `tc`
/// and `ma` from OpenGL's table:
///
/// | face | `sc` | `tc` | `ma` |
/// | --- | --- | --- | --- |
/// | `+x` | `-r_z` | `-r_y` | `r_x` |
/// | `-x` | `+r_z` | `-r_y` | `r_x` |
/// | `+y` | `+r_x` | `+r_z` | `r_y` |
/// | `-y` | `+r_x` | `-r_z` | `r_y` |
/// | `+z` | `+r_x` | `-r_y` | `r_z` |
/// | `-z` | `-r_x` | `-r_y` | `r_z` |
#[inline]
pub fn face_coordinates(face: Face, r: DVec3) -> (f64, f64) {
    let (sc, tc, ma) = match face {
        Face::PosX => (-r.z, -r.y, r.x),
        Face::NegX => (r.z, -r.y, r.x),
        Face::PosY => (r.x, r.z, r.y),
        Face::NegY => (r.x, -r.z, r.y),
        Face::PosZ => (r.x, -r.y, r.z),
        Face::NegZ => (-r.x, -r.y, r.z),
    };
    ((sc / ma.abs() + 1.0) / 2.0, (tc / ma.abs() + 1.0) / 2.0)
}
