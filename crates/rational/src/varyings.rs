//! A triangle's varyings, ready to be interpolated either way.

use crate::{internal, noperspective, smooth};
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
}
