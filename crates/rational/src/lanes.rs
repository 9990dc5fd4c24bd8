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
//! | the divide | one `f64` divide | one `f32` divide for four pixels |
//! | the texel | [`canvas::checker`] | the same rule on four lanes |
//!
//! It covers exactly the pixels the scalar path covers. Its `(u, v)` are
//! `f32` throughout, so they differ from the scalar path's (`f64`, rounded
//! to `f32` once) by a few units in the last place; each group of four is
//! set up again from `f64` at its first pixel, so the error does not grow
//! along a row. Its texel is therefore the scalar path's except where
//! `u checks` or `v checks` lies within about `1e-5` of a whole number, a
//! texel boundary (`tests/lanes.rs` holds both, on random triangles and
//! on the scenes).

use barycentric::{Scissor, Span, barycentric_functions, spans};
use canvas::{DARK, LIGHT, Raster};
use glam::{DVec2, Vec4};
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

    /// `(u, v)` at the four pixel centres `(x + k, y)`, `k = 0..4`, from
    /// the functions' values `at` `(x, y)`: stepped in `f32` lanes and, in
    /// `smooth` mode, divided, `(u/w) (1 / (1/w))` (one reciprocal for
    /// both).
    #[inline]
    pub fn uv4(&self, at: [f64; 3]) -> (Vec4, Vec4) {
        const K: Vec4 = Vec4::new(0.0, 1.0, 2.0, 3.0);
        let lane = |n: usize| Vec4::splat(at[n] as f32) + K * self.a[n] as f32;
        if self.divide {
            let w = lane(0).recip();
            (lane(1) * w, lane(2) * w)
        } else {
            (lane(1), lane(2))
        }
    }
}

/// [`canvas::checker`] on four lanes: light where `floor(u checks) +
/// floor(v checks)` is even.
#[inline]
pub fn checker4(u: Vec4, v: Vec4, checks: f32) -> [[u8; 3]; 4] {
    let k = (u * checks).floor() + (v * checks).floor();
    let k = k.as_ivec4().to_array();
    k.map(|k| if k & 1 == 0 { LIGHT } else { DARK })
}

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
/// functions plugged in at the span's first pixel kept, then stepped four
/// pixels a group in `f64`, and four lanes of `f32` within each group.
#[inline]
fn fill_span(setup: &Setup, span: Span, checks: f32, row: &mut [[u8; 3]]) {
    let mut at = setup.at(span.cut as f64 + 0.5, span.j as f64 + 0.5);
    let step = setup.a.map(|a| 4.0 * a);
    for group in row[span.cut as usize..span.end as usize].chunks_mut(4) {
        let (u, v) = setup.uv4(at);
        let colours = checker4(u, v, checks);
        group.copy_from_slice(&colours[..group.len()]);
        for n in 0..3 {
            at[n] += step[n];
        }
    }
}
