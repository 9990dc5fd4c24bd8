//! Exercise mode: each exercise as the crate calls it, the student's own
//! from `exercise.rs`, or the reference's while another exercise is judged
//! alone (`judge::yours`).

use crate::exercise;
use affine::AffineFunction2;
use glam::{DVec2, DVec3};

pub fn barycentric_functions(triangle: [DVec2; 3]) -> Option<[AffineFunction2; 3]> {
    if judge::yours(1) {
        exercise::barycentric_functions(triangle)
    } else {
        crate::coordinates::barycentric_functions(triangle)
    }
}

pub fn is_top_left(p: DVec2, q: DVec2) -> bool {
    if judge::yours(2) {
        exercise::is_top_left(p, q)
    } else {
        crate::coordinates::is_top_left(p, q)
    }
}

pub fn barycentric_3d(triangle: [DVec3; 3], p: DVec3) -> Option<[f64; 3]> {
    if judge::yours(3) {
        exercise::barycentric_3d(triangle, p)
    } else {
        crate::coordinates::barycentric_3d(triangle, p)
    }
}
