//! A triangle's varyings, ready to be interpolated either way.

use crate::{internal, noperspective, smooth};
use barycentric::{LANES, Lane};
use fearless_simd::Simd;
use fearless_simd::prelude::*;
pub use scenes::Interpolation;

/// The internal variables of one vertex (slide 25): `v/w` for each of its
/// `N` varyings, and `1/w`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Internal<const N: usize> {
    /// `v/w` for each varying `v`.
    pub v_over_w: [f64; N],
    /// `1/w`.
    pub inv_w: f64,
}

/// A triangle's `N` varyings at its three vertices, with the internal
/// variables `v/w`, `1/w` made once per triangle (slide 25), so that each
/// pixel costs only the blend and, for `smooth`, one divide (however
/// many varyings).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleVaryings<const N: usize> {
    varyings: [[f64; N]; 3],
    internal: [Internal<N>; 3],
}

impl<const N: usize> TriangleVaryings<N> {
    /// The varyings of the three vertices with their clip coordinates
    /// `w`. `None` if a `w` is not positive (the triangle needs clipping)
    /// or an input is not finite.
    pub fn new(varyings: [[f64; N]; 3], w: [f64; 3]) -> Option<Self> {
        let internal = [
            internal(varyings[0], w[0])?,
            internal(varyings[1], w[1])?,
            internal(varyings[2], w[2])?,
        ];
        Some(TriangleVaryings { varyings, internal })
    }

    /// The varyings `v_k` at the three vertices.
    pub fn vertices(&self) -> &[[f64; N]; 3] {
        &self.varyings
    }

    /// The internal variables `v_k / w_k` and `1 / w_k` of the three vertices (slide 25).
    pub fn internal(&self) -> &[Internal<N>; 3] {
        &self.internal
    }

    /// The varyings at a pixel with window barycentric weights `weights`.
    #[inline] // called once a pixel from the rasterizer's loop in another crate
    pub fn at(&self, mode: Interpolation, weights: [f64; 3]) -> [f32; N] {
        match mode {
            Interpolation::Smooth => smooth(weights, &self.internal),
            Interpolation::NoPerspective => noperspective(weights, &self.varyings),
        }
    }

    /// [`TriangleVaryings::at_lanes`] with each varying left in a vector's
    /// lanes, `lanes[j][n]` varying `j` at pixel `n`: the value `at` gives,
    /// rounded to `f32` as it does, held as an `f64` (which it is exactly),
    /// for a fragment shader that runs in the lanes too. With the
    /// `exercise` feature, the student's functions, a pixel at a time.
    #[inline(always)]
    pub fn at_lanes_widened<S: Simd>(
        &self,
        mode: Interpolation,
        weights: &[Lane<S>; 3],
    ) -> [Lane<S>; N] {
        let simd = weights[0].simd;
        if cfg!(feature = "exercise") {
            let values = self.at_lanes(mode, weights);
            return std::array::from_fn(|j| {
                let lanes = [values[0][j], values[1][j], values[2][j], values[3][j]];
                Lane::simd_from(simd, lanes.map(f64::from))
            });
        }
        let mut out = self.unrounded(mode, weights);
        for v in &mut out {
            // `v as f32` in every lane, then back to f64 (exactly).
            *v = simd.widen_f32x8(simd.narrow_f64x4(*v, *v)).0;
        }
        out
    }

    /// [`TriangleVaryings::at`] at [`LANES`] pixels at once, `weights[k]`
    /// the weights `λ_k` of each: the same formulas with the same
    /// roundings (`smooth`: `(Σ λ_k v_k/w_k) · 1/(Σ λ_k/w_k)`), each
    /// operation one vector instruction for all of them. With the `exercise`
    /// feature, the student's [`smooth`] and [`noperspective`], a pixel at
    /// a time.
    #[inline(always)]
    pub fn at_lanes<S: Simd>(
        &self,
        mode: Interpolation,
        weights: &[Lane<S>; 3],
    ) -> [[f32; N]; LANES] {
        if cfg!(feature = "exercise") {
            let w = weights.map(|w| *w);
            return std::array::from_fn(|n| self.at(mode, [w[0][n], w[1][n], w[2][n]]));
        }
        // out[n][j]: varying j at lane n, rounded to f32 as `at` does.
        let mut out = [[0.0; N]; LANES];
        for (j, v) in self.unrounded(mode, weights).iter().enumerate() {
            for (pixel, v) in out.iter_mut().zip(**v) {
                pixel[j] = v as f32;
            }
        }
        out
    }

    /// The reference's interpolation of each varying in `f64` at the
    /// lanes' weights, before its rounding to `f32`.
    #[inline(always)]
    fn unrounded<S: Simd>(&self, mode: Interpolation, weights: &[Lane<S>; 3]) -> [Lane<S>; N] {
        let [la, lb, lc] = *weights;
        // Every step written out or in a loop, no closure: each must be
        // compiled in the caller's build, whose registers it picks.
        let simd = la.simd;
        let mut out = [Lane::splat(simd, 0.0); N];
        match mode {
            Interpolation::Smooth => {
                let [a, b, c] = &self.internal;
                // Σ λ_k x_k in every lane, added in the reference's order.
                let q = la * Lane::splat(simd, a.inv_w)
                    + lb * Lane::splat(simd, b.inv_w)
                    + lc * Lane::splat(simd, c.inv_w);
                let w = Lane::splat(simd, 1.0) / q;
                let by_varying = a.v_over_w.iter().zip(&b.v_over_w).zip(&c.v_over_w);
                for (out, ((&a, &b), &c)) in out.iter_mut().zip(by_varying) {
                    *out = (la * Lane::splat(simd, a)
                        + lb * Lane::splat(simd, b)
                        + lc * Lane::splat(simd, c))
                        * w;
                }
            }
            Interpolation::NoPerspective => {
                let [a, b, c] = &self.varyings;
                for (out, ((&a, &b), &c)) in out.iter_mut().zip(a.iter().zip(b).zip(c)) {
                    *out = la * Lane::splat(simd, a)
                        + lb * Lane::splat(simd, b)
                        + lc * Lane::splat(simd, c);
                }
            }
        }
        out
    }
}
