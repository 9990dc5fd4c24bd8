//! Exercise mode: each exercise as the crate calls it, the student's own
//! from `exercise.rs`, or the reference's while another exercise is judged
//! alone (`judge::yours`).

use crate::exercise;
use crate::{AffineFunction2, AffineFunction3};
use glam::{DVec2, DVec3};

pub fn interpolant_2d(points: [DVec2; 3], values: [f64; 3]) -> Option<AffineFunction2> {
    if judge::yours(1) {
        exercise::interpolant_2d(points, values)
    } else {
        crate::interpolate::interpolant_2d(points, values)
    }
}

pub fn eval_row(f: &AffineFunction2, start: DVec2, out: &mut [f64]) {
    if judge::yours(2) {
        exercise::eval_row(f, start, out)
    } else {
        crate::interpolate::eval_row(f, start, out)
    }
}

pub fn interpolant_3d(points: [DVec3; 4], values: [f64; 4]) -> Option<AffineFunction3> {
    if judge::yours(3) {
        exercise::interpolant_3d(points, values)
    } else {
        crate::interpolate::interpolant_3d(points, values)
    }
}
