//! The cube map's face four directions at a time, as a GPU's shader
//! runs it: each step of [`crate::face`] one vector operation for the
//! four ([`faces`]), for a fragment shader in a vector's lanes
//! ([`pipeline::LaneShader`]: the mirror's, in the `reflection` crate).

use crate::Face;
use fearless_simd::prelude::*;
use glam::DVec3;

/// Four `f64` lanes in the registers of the build `S`.
pub type Lane<S> = fearless_simd::f64x4<S>;

/// [`crate::face`] of four directions `(x, y, z)`, lane `n` the `n`-th:
/// its comparisons made for the four at once, then each lane's face
/// read from their bits (the same faces, and `None` for the same
/// directions: a zero or a non-finite one). With the `exercise` feature,
/// the student's [`crate::face`], a direction at a time.
#[inline(always)]
pub fn faces<S: Simd>([x, y, z]: [Lane<S>; 3]) -> [Option<Face>; 4] {
    if cfg!(feature = "exercise") {
        return std::array::from_fn(|n| crate::face(DVec3::new(x[n], y[n], z[n])));
    }
    // No closure works on a lane here: one compiled apart would be
    // compiled for the baseline, each lane operation a call.
    let zero = Lane::splat(x.simd, 0.0);
    let finite = x.is_finite() & y.is_finite() & z.is_finite();
    let looked_up = finite & (x.simd_ne(zero) | y.simd_ne(zero) | z.simd_ne(zero));
    let looked_up = looked_up.to_bitmask() as u32;
    let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
    // The major axis: z where it ties, then y.
    let on_z = (az.simd_ge(ax) & az.simd_ge(ay)).to_bitmask() as u32;
    let on_y = ay.simd_ge(ax).to_bitmask() as u32;
    let x_up = x.simd_ge(zero).to_bitmask() as u32;
    let y_up = y.simd_ge(zero).to_bitmask() as u32;
    let z_up = z.simd_ge(zero).to_bitmask() as u32;
    std::array::from_fn(
        #[inline(always)]
        |n| {
            let bit = |mask: u32| mask & (1 << n) != 0;
            Some(match (bit(on_z), bit(on_y)) {
                _ if !bit(looked_up) => return None,
                (true, _) if bit(z_up) => Face::PosZ,
                (true, _) => Face::NegZ,
                (false, true) if bit(y_up) => Face::PosY,
                (false, true) => Face::NegY,
                (false, false) if bit(x_up) => Face::PosX,
                (false, false) => Face::NegX,
            })
        },
    )
}
