//! Exercise mode: each exercise as the crate calls it, the student's own
//! from `exercise.rs`, or the reference's while another exercise is judged
//! alone (`judge::yours`).

use crate::Face;
use crate::exercise;
use glam::DVec3;

pub fn face(r: DVec3) -> Option<Face> {
    if judge::yours(1) {
        exercise::face(r)
    } else {
        crate::lookup::face(r)
    }
}

pub fn face_coordinates(face: Face, r: DVec3) -> (f64, f64) {
    if judge::yours(2) {
        exercise::face_coordinates(face, r)
    } else {
        crate::lookup::face_coordinates(face, r)
    }
}
