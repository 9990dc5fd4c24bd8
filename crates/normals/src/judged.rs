//! Exercise mode: each exercise as the crate calls it, the student's own
//! from `exercise.rs`, or the reference's while another exercise is judged
//! alone (`judge::yours`).

use crate::TangentFrame;
use crate::exercise;
use glam::{DVec2, DVec3};

pub fn encode(n: glam::DVec3, max: u32) -> Option<[u32; 3]> {
    if judge::yours(1) {
        exercise::encode(n, max)
    } else {
        crate::encoding::encode(n, max)
    }
}

pub fn decode(code: [u32; 3], max: u32) -> Option<glam::DVec3> {
    if judge::yours(2) {
        exercise::decode(code, max)
    } else {
        crate::encoding::decode(code, max)
    }
}

pub fn tangent_frame(p: [DVec3; 3], uv: [DVec2; 3]) -> Option<TangentFrame> {
    if judge::yours(3) {
        exercise::tangent_frame(p, uv)
    } else {
        crate::encoding::tangent_frame(p, uv)
    }
}
