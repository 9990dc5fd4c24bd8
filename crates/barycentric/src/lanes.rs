//! The rasterizer a few pixels at a time, as hardware runs it: the same
//! coverage and the same numbers as [`crate::rasterize_scissored`], handed over
//! [`LANES`] neighbouring pixels of a row at once.
//!
//! Every pixel of a span is plugged in on its own (`λ + k a`, no running
//! sum), so the pixels of one step do not wait for each other and the
//! compiler can make all of them with one instruction per operation.

use crate::raster::{Row, Stepping};
use crate::{Scissor, spans};
use fearless_simd::Simd;
use fearless_simd::prelude::*;
use glam::DVec3;
use scenes::Viewport;
/// Pixels a step.
pub const LANES: usize = 4;

/// A number for each of a step's pixels: [`LANES`] `f64` lanes, in the
/// registers of the build `S` stands for (`fearless_simd`'s token of the
/// processor's features): one 256-bit register with AVX2, two 128-bit
/// halves with SSE2 or NEON. Eight lanes (`f64x8`) measured 1.6% fewer
/// instructions on the floor and no faster.
pub type Lane<S> = fearless_simd::f64x4<S>;

/// Up to [`LANES`] neighbouring pixels of one row that a triangle covers:
/// columns `i .. i + count` of row `j`. Lane `n` holds column `i + n`;
/// lanes from `count` on lie past the span and hold no pixel.
#[derive(Clone, Copy, Debug)]
pub struct Lanes<S: Simd> {
    /// The first column.
    pub i: u32,
    /// The row, from the bottom.
    pub j: u32,
    /// How many lanes hold a covered pixel, `1..=LANES`.
    pub count: usize,
    /// `weights[k]`: the window weight `λ_k` of each lane's centre.
    pub weights: [Lane<S>; 3],
    /// `z_w` of each lane.
    pub z_w: Lane<S>,
}

/// [`crate::rasterize_scissored`]'s pixels, row by row from the bottom and left
/// to right, [`LANES`] at a time in `simd`'s registers: each pixel gets
/// the very weights and `z_w` it gets there (the tests hold the two to
/// the bit).
#[inline(always)] // into the pipeline's loop, compiled for each width of register
pub fn rasterize_lanes<S: Simd>(
    simd: S,
    window: [DVec3; 3],
    viewport: Viewport,
    scissor: Scissor,
    mut visit: impl FnMut(&Lanes<S>),
) {
    let Some(affine) = Stepping::new(window) else {
        return;
    };
    spans(
        window,
        viewport,
        scissor,
        #[inline(always)]
        |span| {
            let row = affine.row(span);
            let mut i = span.cut;
            // Whole steps, then the span's last few pixels.
            while span.end - i >= LANES as u32 {
                visit(&lanes(simd, &row, i, span.j, LANES));
                i += LANES as u32;
            }
            if i < span.end {
                visit(&lanes(simd, &row, i, span.j, (span.end - i) as usize));
            }
        },
    );
}

/// The lanes of `row` from column `i`: [`Row::at`] in each lane, one
/// vector operation for all of them.
#[inline(always)]
fn lanes<S: Simd>(simd: S, row: &Row, i: u32, j: u32, count: usize) -> Lanes<S> {
    // k = i - first + n, exactly (an integer far below 2^53).
    let offsets = Lane::simd_from(simd, [0.0, 1.0, 2.0, 3.0]);
    let k = Lane::splat(simd, (i - row.first) as f64) + offsets;
    let l1 = Lane::splat(simd, row.l[0]) + k * Lane::splat(simd, row.step[0]);
    let l2 = Lane::splat(simd, row.l[1]) + k * Lane::splat(simd, row.step[1]);
    Lanes {
        i,
        j,
        count,
        weights: [Lane::splat(simd, 1.0) - l1 - l2, l1, l2],
        z_w: Lane::splat(simd, row.z_w) + k * Lane::splat(simd, row.z_step),
    }
}
