//! The cube map's shaders four directions at a time, as a GPU runs
//! them, each step one vector operation for the four: the face of a
//! direction ([`faces`], for the mirror's shader in the `reflection`
//! crate), the heat map's unit direction ([`Direction`]), fragment
//! shaders in a vector's lanes ([`pipeline::LaneShader`]), and the
//! skybox's deferred nearest lookups ([`nearest_rows`],
//! [`nearest_four`]). The skybox's own pass keeps its shader a fragment
//! at a time: choosing a face is too light to gain from the lanes
//! (BENCHMARKS.md, issue 30).

use crate::{CubeMap, Face};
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

/// [`crate::face_coordinates`] of four directions `r` on one face `f`,
/// lane `n` the `n`-th: `s = (sc / |ma| + 1) / 2`, `t = (tc / |ma| + 1) /
/// 2`, each operation the scalar one in every lane (the same bits).
#[inline(always)]
fn face_coordinates<S: Simd>(f: Face, [x, y, z]: [Lane<S>; 3]) -> (Lane<S>, Lane<S>) {
    let (sc, tc, ma) = match f {
        Face::PosX => (-z, -y, x),
        Face::NegX => (z, -y, x),
        Face::PosY => (x, z, y),
        Face::NegY => (x, -z, y),
        Face::PosZ => (x, -y, z),
        Face::NegZ => (-x, -y, z),
    };
    let (one, two) = (Lane::splat(x.simd, 1.0), Lane::splat(x.simd, 2.0));
    let ma = ma.abs();
    ((sc / ma + one) / two, (tc / ma + one) / two)
}

/// The direction in lane `n` of `[x, y, z]`.
#[inline(always)]
fn direction<S: Simd>([x, y, z]: &[Lane<S>; 3], n: usize) -> DVec3 {
    DVec3::new(x[n], y[n], z[n])
}

/// [`CubeMap::nearest_on`] of four directions `r` on one face `f`, lane
/// `n` giving texel `n`: `(s, t)` ([`crate::face_coordinates`]) and the
/// texel `(floor(s size), floor(t size))`, clamped, worked out for the
/// four at once; then the four texels read. Every lane must point at `f`
/// ([`faces`]). The same texels as [`CubeMap::nearest_on`]: `s` is in
/// `[0, 1]`, where truncating is its flooring. With the `exercise`
/// feature, the student's lookup, a direction at a time.
#[inline(always)]
pub fn nearest_four<S: Simd>(map: &CubeMap, f: Face, r: [Lane<S>; 3]) -> [[u8; 3]; 4] {
    if cfg!(feature = "exercise") {
        let one = |n: usize| map.nearest_on(f, direction(&r, n));
        return [one(0), one(1), one(2), one(3)];
    }
    let simd = r[0].simd;
    let (s, t) = face_coordinates(f, r);
    let n = Lane::splat(simd, f64::from(map.size()));
    let last = Lane::splat(simd, f64::from(map.size() - 1));
    let (i, j) = ((s * n).trunc().min(last), (t * n).trunc().min(last));
    // At most 4096 x 4096 texels a face: exact in f64.
    let at = *(j * n + i);
    let bytes = map.face_bytes(f);
    crate::map::four(
        #[inline(always)]
        |k| texel(bytes, 3 * at[k] as usize),
    )
}

/// The three bytes of a face's texel from byte `at` on.
#[inline(always)]
fn texel(bytes: &[u8], at: usize) -> [u8; 3] {
    let t = &bytes[at..at + 3];
    [t[0], t[1], t[2]]
}

/// The skybox's deferred nearest lookups of rows `rows` of `kept` (each
/// pixel's direction `p` and its face, as [`crate::demo::kept_varying`]
/// leaves them), left to right, bottom row first: four neighbouring
/// pixels on one face side by side in a vector's lanes ([`nearest_four`],
/// in the widest build this thread may use), others one at a time. The
/// same bytes as [`CubeMap::nearest_on`] at each pixel,
/// [`canvas::BACKGROUND`] where nothing was kept.
pub fn nearest_rows(
    map: &CubeMap,
    kept: &canvas::Raster<Option<(glam::Vec3, Face)>>,
    rows: std::ops::Range<u32>,
) -> Vec<[u8; 3]> {
    fearless_simd::dispatch!(canvas::widest::level(), simd => nearest_rows_in(
        simd, map, kept, rows
    ))
}

/// [`nearest_rows`] in the build `S`.
#[inline(always)]
fn nearest_rows_in<S: Simd>(
    simd: S,
    map: &CubeMap,
    kept: &canvas::Raster<Option<(glam::Vec3, Face)>>,
    rows: std::ops::Range<u32>,
) -> Vec<[u8; 3]> {
    let read = |p: Option<(glam::Vec3, Face)>| match p {
        None => canvas::BACKGROUND,
        Some((p, f)) => map.nearest_on(f, p.as_dvec3()),
    };
    let mut pixels = canvas::parallel::band_pixels(rows.len() * kept.width() as usize);
    for j in rows {
        let mut fours = kept.row(j).chunks_exact(4);
        for four in &mut fours {
            match *four {
                [Some((a, f)), Some((b, g)), Some((c, h)), Some((d, e))]
                    if f == g && f == h && f == e =>
                {
                    pixels.extend(nearest_four(
                        map,
                        f,
                        [
                            widened(simd, [a.x, b.x, c.x, d.x]),
                            widened(simd, [a.y, b.y, c.y, d.y]),
                            widened(simd, [a.z, b.z, c.z, d.z]),
                        ],
                    ));
                }
                _ => pixels.extend(four.iter().map(|&p| read(p))),
            }
        }
        pixels.extend(fours.remainder().iter().map(|&p| read(p)));
    }
    pixels
}

/// Four `f32` values widened into the `f64` lanes of the build `S`.
#[inline(always)]
fn widened<S: Simd>(simd: S, x: [f32; 4]) -> Lane<S> {
    Lane::simd_from(simd, [x[0], x[1], x[2], x[3]].map(f64::from))
}
