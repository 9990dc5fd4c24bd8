//! Exercise mode: each exercise as the crate calls it, the student's own
//! from `exercise.rs`, or the reference's while another exercise is judged
//! alone (`judge::yours`).

use crate::exercise;
use crate::{ClipVertex, Plane, Polygon};

pub fn signed_distance(plane: Plane, clip: glam::DVec4) -> f64 {
    if judge::yours(1) {
        exercise::signed_distance(plane, clip)
    } else {
        crate::clip::signed_distance(plane, clip)
    }
}

pub fn intersect<const N: usize>(
    a: &ClipVertex<N>,
    b: &ClipVertex<N>,
    da: f64,
    db: f64,
) -> ClipVertex<N> {
    if judge::yours(2) {
        exercise::intersect(a, b, da, db)
    } else {
        crate::clip::intersect(a, b, da, db)
    }
}

pub fn clip_against<const N: usize>(polygon: &Polygon<N>, plane: Plane) -> Polygon<N> {
    if judge::yours(3) {
        exercise::clip_against(polygon, plane)
    } else {
        crate::clip::clip_against(polygon, plane)
    }
}
