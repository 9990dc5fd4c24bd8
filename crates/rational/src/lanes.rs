//! How real hardware does it: four pixels a step.
//!
//! [`crate::demo::fill`] is the lecture's path, one pixel at a time: the
//! rasterizer hands over each pixel's window weights `λ`, and
//! [`crate::smooth`] blends `1/w` and `v/w` with them and divides. A GPU
//! does the same arithmetic, but on many pixels at once (a 2x2 quad of
//! pixels at least, in lanes of 32 or 64), and it never blends weights:
//! since `1/w` and `v/w` are affine in window coordinates (slides 19-23),
//! it sets each up once per triangle as `q(x, y) = a x + b y + c` and
//! steps it across the screen.
//!
//! [`fill_checker`] draws the checkerboard that way on the CPU, four
//! pixels a step in [`glam::Vec4`]'s lanes (SSE2 on x86-64):
//!
//! | step | scalar path ([`crate::demo::fill`]) | here |
//! | --- | --- | --- |
//! | coverage | [`barycentric::rasterize`] | the same spans, [`barycentric::spans`] |
//! | per pixel | `λ`, then `Σ λ_k (1/w_k)`, `Σ λ_k (v_k/w_k)` in `f64` | `1/w`, `u/w`, `v/w` as affine functions of `x`, four lanes of `f32` |
//! | the divide | one `f64` divide | two `f32` divides for four pixels, `(u/w) / (1/w)` and `(v/w) / (1/w)` |
//! | the texel | [`canvas::checker`] | the same rule on four lanes, its parity in the lanes too ([`checker4`]) |
//!
//! It covers exactly the pixels the scalar path covers. Each span (a
//! row's run of covered pixels) plugs `x, y` into the three functions
//! once, in `f64`, at its first pixel; from there each pixel's value is
//! `q + a dx` in `f32`, `dx` its distance from that first pixel, a whole
//! number and exact. No sum runs along the row, so no error is carried
//! from pixel to pixel: each value is four roundings of `f32` from the
//! exact one (`q`, `a`, the product and the sum), a few units in the last
//! place of the larger of `q` and `a dx`, and the divide adds one more.
//! Its texel is therefore the scalar path's except where `u checks` or
//! `v checks` lies within about `1e-5` of a whole number, a texel boundary
//! (`tests/lanes.rs` holds both, on random triangles and on the scenes,
//! some 2400 pixels wide, with spans over a thousand pixels long).
//!
//! What the right answer costs here is the divide and nothing else:
//! `smooth` fills the bench's quad in 1.27 times `noperspective`'s time,
//! and `noperspective` made to divide too (by its first function, which
//! is 1) takes exactly `smooth`'s (`BENCHMARKS.md`). The loop is bound by
//! its lane operations, about twenty a group of four, and `1/w` stepped
//! and the two divides are four more; a fill that does more per pixel
//! (a texture fetch, the depth test) pays a smaller share for them. A GPU spends a
//! reciprocal unit of its own on `1/(1/w)`, one per pixel, beside its
//! arithmetic lanes, shared by every varying of the pixel, so
//! perspective-correct interpolation costs next to nothing there.

use barycentric::{Scissor, Span, barycentric_functions, spans};
use canvas::{DARK, LIGHT, Raster};
use glam::{BVec4A, DVec2, Vec4};
use scenes::{Interpolation, NeedsClipping, Scene};

/// Three affine functions of window `(x, y)` stepped together: in
/// `smooth` mode `1/w`, `u/w` and `v/w`, divided at each pixel; in
/// `noperspective` mode `1`, `u` and `v`, not divided.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setup {
    /// `∂/∂x` of each.
    pub a: [f64; 3],
    /// `∂/∂y` of each.
    pub b: [f64; 3],
    /// Each at `(0, 0)`.
    pub c: [f64; 3],
    /// Whether `u` and `v` are divided by the first function (`smooth`).
    pub divide: bool,
}

impl Setup {
    /// The functions for a triangle with window vertices `window` (their
    /// `x, y`), clip `w` and texture coordinates `uv`; `None` for a
    /// triangle the rasterizer would not draw.
    pub fn new(
        window: [DVec2; 3],
        w: [f64; 3],
        uv: [[f64; 2]; 3],
        mode: Interpolation,
    ) -> Option<Setup> {
        let lambda = barycentric_functions(window)?;
        let q: [[f64; 3]; 3] = std::array::from_fn(|k| match mode {
            Interpolation::Smooth => [1.0 / w[k], uv[k][0] / w[k], uv[k][1] / w[k]],
            Interpolation::NoPerspective => [1.0, uv[k][0], uv[k][1]],
        });
        let blend = |f: &dyn Fn(usize) -> f64, n: usize| (0..3).map(|k| f(k) * q[k][n]).sum();
        Some(Setup {
            a: std::array::from_fn(|n| blend(&|k| lambda[k].a, n)),
            b: std::array::from_fn(|n| blend(&|k| lambda[k].b, n)),
            c: std::array::from_fn(|n| blend(&|k| lambda[k].c, n)),
            divide: mode == Interpolation::Smooth,
        })
    }

    /// The three functions at `(x, y)`, in `f64`.
    #[inline]
    pub fn at(&self, x: f64, y: f64) -> [f64; 3] {
        std::array::from_fn(|n| self.a[n] * x + self.b[n] * y + self.c[n])
    }

    /// `(u, v)` from the three functions' values `q` at four pixels: in
    /// `smooth` mode divided, `v = (v/w) / (1/w)`.
    #[inline]
    pub fn uv4(&self, q: [Vec4; 3]) -> (Vec4, Vec4) {
        if self.divide {
            (q[1] / q[0], q[2] / q[0])
        } else {
            (q[1], q[2])
        }
    }
}

/// [`canvas::checker`] on four lanes: light where `k = floor(u checks) +
/// floor(v checks)` is even, so dark where exactly one of the two floors
/// is even. Each parity without a floor: with `y = x/2` and `r` the whole
/// number nearest `y`, `floor(x)` is even exactly when `0 <= y - r < 1/2`
/// (`x` in `[2m, 2m + 1)` puts `y` in `[m, m + 1/2)`; `x` in `[2m + 1,
/// 2m + 2)` puts `y - r` in `[-1/2, 0)`, or at `+1/2` on a tie).
/// `(y + 1.5·2^23) - 1.5·2^23` is that `r` for `|y| < 2^22`, and `y - r`
/// is exact, so each lane agrees with the scalar rule while `|u checks|`
/// and `|v checks|` are below `2^23`, as they are on a texture. The four
/// answers are four bits, which pick the four colours from a table.
#[inline]
pub fn checker4(u: Vec4, v: Vec4, checks: f32) -> [[u8; 3]; 4] {
    let half = checks * 0.5;
    let odd = floor_is_even(u * half) ^ floor_is_even(v * half);
    CHECKER4[odd.bitmask() as usize]
}

/// In each lane, whether `floor(x)` is even, given `y = x/2`: `0 <= y - r
/// < 1/2`, `r` the whole number nearest `y` (see [`checker4`]).
#[inline]
fn floor_is_even(y: Vec4) -> BVec4A {
    const ROUND: Vec4 = Vec4::splat(1.5 * (1u32 << 23) as f32);
    let d = y - ((y + ROUND) - ROUND);
    d.cmpge(Vec4::ZERO) & d.cmplt(Vec4::splat(0.5))
}

/// The four colours [`checker4`] writes for each set of four "odd" bits
/// (bit `k` for lane `k`).
const CHECKER4: [[[u8; 3]; 4]; 16] = {
    let mut table = [[LIGHT; 4]; 16];
    let mut bits = 0;
    while bits < 16 {
        let mut k = 0;
        while k < 4 {
            if bits >> k & 1 == 1 {
                table[bits][k] = DARK;
            }
            k += 1;
        }
        bits += 1;
    }
    table
};

/// The checkerboard of `checks` squares on `scene`'s triangles, as
/// [`crate::demo::fill`] with [`canvas::checker`] draws it, four pixels a
/// step (see the module's notes for how the two may differ).
pub fn fill_checker(
    scene: &Scene,
    mode: Interpolation,
    checks: u32,
    target: &mut Raster<[u8; 3]>,
) -> Result<(), NeedsClipping> {
    let all = Scissor::all(scene.viewport);
    for &tri in &scene.triangles {
        let projected = scene.project_unclipped(tri)?;
        let uv = tri.map(|k| scene.tex_coords[k].as_dvec2().to_array());
        let window = projected.map(|v| v.window);
        let xy = window.map(|p| p.truncate());
        let Some(setup) = Setup::new(xy, projected.map(|v| v.clip.w), uv, mode) else {
            continue;
        };
        spans(window, scene.viewport, all, |span| {
            fill_span(&setup, span, checks as f32, target.row_mut(span.j));
        });
    }
    Ok(())
}

/// One span's pixels, four at a time (the last group cut short): the
/// functions plugged in at the span's first pixel in `f64`, and from
/// there `q + a dx` in `f32` lanes, `dx` the pixel's distance from that
/// first pixel (a whole number, exact).
#[inline]
fn fill_span(setup: &Setup, span: Span, checks: f32, row: &mut [[u8; 3]]) {
    let first = setup.at(span.cut as f64 + 0.5, span.j as f64 + 0.5);
    let first = first.map(|q| Vec4::splat(q as f32));
    let a = setup.a.map(|a| Vec4::splat(a as f32));
    let mut dx = Vec4::new(0.0, 1.0, 2.0, 3.0);
    let mut groups = row[span.cut as usize..span.end as usize].chunks_exact_mut(4);
    let mut next = || {
        let q = std::array::from_fn(|n| first[n] + a[n] * dx);
        dx += 4.0;
        let (u, v) = setup.uv4(q);
        checker4(u, v, checks)
    };
    for group in &mut groups {
        group.copy_from_slice(&next());
    }
    let rest = groups.into_remainder();
    if !rest.is_empty() {
        rest.copy_from_slice(&next()[..rest.len()]);
    }
}
