//! The cube map's shaders four directions at a time, as a GPU runs
//! them, each step one vector operation for the four: the face of a
//! direction ([`faces`], for the mirror's shader in the `reflection`
//! crate) and the heat map's unit direction ([`Direction`]), fragment
//! shaders in a vector's lanes ([`pipeline::LaneShader`]). The skybox's
//! own pass keeps its shader a fragment at a time: choosing a face is too
//! light to gain from the lanes (BENCHMARKS.md, issue 30).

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

/// The skybox's fragment shader of the heat map, in the lanes: the unit
/// direction each fragment looks up, its `p` normalized in `f32` as
/// [`crate::demo::direction`] does (glam's order: `1 / sqrt(p · p)`,
/// then `p` times it), to compare the two modes' lookups.
#[derive(Clone, Copy)]
pub struct Direction;

impl pipeline::LaneShader<3> for Direction {
    type Output = Option<glam::Vec3>;

    fn one(&self, p: [f32; 3]) -> Option<Option<glam::Vec3>> {
        glam::Vec3::from_array(p).try_normalize().map(Some)
    }

    #[inline(always)]
    fn lanes<S: Simd>(&self, p: &[Lane<S>; 3]) -> [Option<Option<glam::Vec3>>; 4] {
        let simd = p[0].simd;
        // Each lane an f32 held as an f64: narrowed exactly.
        let narrow = |v: Lane<S>| simd.split_f32x8(simd.narrow_f64x4(v, v)).0;
        let (x, y, z) = (narrow(p[0]), narrow(p[1]), narrow(p[2]));
        let rcp = fearless_simd::f32x4::splat(simd, 1.0) / ((x * x + y * y) + z * z).sqrt();
        let zero = fearless_simd::f32x4::splat(simd, 0.0);
        let unit = (rcp.is_finite() & rcp.simd_gt(zero)).to_bitmask() as u32;
        let [x, y, z] = [*(x * rcp), *(y * rcp), *(z * rcp)];
        let looked =
            |k: usize| (unit & (1 << k) != 0).then(|| Some(glam::Vec3::new(x[k], y[k], z[k])));
        [looked(0), looked(1), looked(2), looked(3)]
    }
}
