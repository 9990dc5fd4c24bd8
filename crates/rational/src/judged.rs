//! Exercise mode: each exercise as the crate calls it, the student's own
//! from `exercise.rs`, or the reference's while another exercise is judged
//! alone (`judge::yours`).

use crate::{Internal, exercise};

pub fn noperspective<const N: usize>(weights: [f64; 3], varyings: &[[f64; N]; 3]) -> [f32; N] {
    if judge::yours(1) {
        exercise::noperspective(weights, varyings)
    } else {
        crate::perspective::noperspective(weights, varyings)
    }
}

pub fn internal<const N: usize>(varying: [f64; N], w: f64) -> Option<Internal<N>> {
    if judge::yours(2) {
        exercise::internal(varying, w)
    } else {
        crate::perspective::internal(varying, w)
    }
}

pub fn smooth<const N: usize>(weights: [f64; 3], vertices: &[Internal<N>; 3]) -> [f32; N] {
    if judge::yours(3) {
        exercise::smooth(weights, vertices)
    } else {
        crate::perspective::smooth(weights, vertices)
    }
}

pub fn window_fraction(v: f64, ends: [(f64, f64); 2]) -> Option<f64> {
    if judge::yours(4) {
        exercise::window_fraction(v, ends)
    } else {
        crate::perspective::window_fraction(v, ends)
    }
}
