//! Exercise mode: each exercise as the crate calls it, the student's own
//! from `exercise.rs`, or the reference's while another exercise is judged
//! alone (`judge::yours`).

use crate::exercise;
use glam::DVec3;

pub fn bounce(w: DVec3, n: DVec3) -> DVec3 {
    if judge::yours(1) {
        exercise::bounce(w, n)
    } else {
        crate::bounce::bounce(w, n)
    }
}

pub fn refract(i: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {
    if judge::yours(2) {
        exercise::refract(i, n, eta)
    } else {
        crate::bounce::refract(i, n, eta)
    }
}
