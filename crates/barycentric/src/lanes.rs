//! The rasterizer a few pixels at a time, as hardware runs it: the same
//! coverage and the same numbers as [`crate::rasterize_scissored`], handed over
//! [`LANES`] neighbouring pixels of a row at once.
//!
//! Every pixel of a span is plugged in on its own (`λ + k a`, no running
//! sum), so the pixels of one step do not wait for each other and the
//! compiler can make all of them with one instruction per operation.

use crate::raster::{Row, Stepping};
use crate::{Scissor, spans};
use glam::DVec3;
use scenes::Viewport;
/// Pixels a step.
pub const LANES: usize = 4;

/// A number for each of a step's pixels: [`LANES`] `f64` lanes, one
/// 256-bit register's worth, held as two 128-bit halves in every build:
/// `wide` picks its registers when it is compiled, for the baseline
/// processor, so `pipeline`'s AVX2 build gets the three-operand forms and
/// more registers but not 256-bit arithmetic (BENCHMARKS.md, issue 30's
/// third round). Eight lanes (`f64x8`) measured 1.6% fewer instructions
/// on the floor and no faster.
pub type Lane = wide::f64x4;

/// Up to [`LANES`] neighbouring pixels of one row that a triangle covers:
/// columns `i .. i + count` of row `j`. Lane `n` holds column `i + n`;
/// lanes from `count` on lie past the span and hold no pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes {
    /// The first column.
    pub i: u32,
    /// The row, from the bottom.
    pub j: u32,
    /// How many lanes hold a covered pixel, `1..=LANES`.
    pub count: usize,
    /// `weights[k]`: the window weight `λ_k` of each lane's centre.
    pub weights: [Lane; 3],
    /// `z_w` of each lane.
    pub z_w: Lane,
}

/// [`crate::rasterize_scissored`]'s pixels, row by row from the bottom and left
/// to right, [`LANES`] at a time: each pixel gets the very weights and
/// `z_w` it gets there (the tests hold the two to the bit).
#[inline(always)] // into the pipeline's loop, which may be compiled for wider registers
pub fn rasterize_lanes(
    window: [DVec3; 3],
    viewport: Viewport,
    scissor: Scissor,
    mut visit: impl FnMut(&Lanes),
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
                visit(&lanes(&row, i, span.j, LANES));
                i += LANES as u32;
            }
            if i < span.end {
                visit(&lanes(&row, i, span.j, (span.end - i) as usize));
            }
        },
    );
}

/// The lanes of `row` from column `i`: [`Row::at`] in each lane, one
/// vector operation for all of them.
#[inline(always)]
fn lanes(row: &Row, i: u32, j: u32, count: usize) -> Lanes {
    // k = i - first + n, exactly (an integer far below 2^53).
    let offsets = Lane::from_array(std::array::from_fn(|n| n as f64));
    let k = Lane::splat((i - row.first) as f64) + offsets;
    let l1 = Lane::splat(row.l[0]) + k * Lane::splat(row.step[0]);
    let l2 = Lane::splat(row.l[1]) + k * Lane::splat(row.step[1]);
    Lanes {
        i,
        j,
        count,
        weights: [Lane::splat(1.0) - l1 - l2, l1, l2],
        z_w: Lane::splat(row.z_w) + k * Lane::splat(row.z_step),
    }
}
