//! The cube map's shaders four directions at a time, as a GPU runs
//! them, each step one vector operation for the four: the face of a
//! direction ([`faces`], for the mirror's shader in the `reflection`
//! crate), the heat map's unit direction ([`Direction`]), fragment
//! shaders in a vector's lanes ([`pipeline::LaneShader`]), and the
//! skybox's deferred lookups ([`look_up_rows`], [`nearest_four`],
//! [`bilinear_four`]). The skybox's own pass keeps its shader a fragment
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

/// `read` of each lane's direction of `r`, a direction at a time.
#[inline(always)]
fn each_lane<S: Simd>(r: &[Lane<S>; 3], read: impl Fn(DVec3) -> [u8; 3]) -> [[u8; 3]; 4] {
    crate::map::four(|n| read(direction(r, n)))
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
        return each_lane(&r, |d| map.nearest_on(f, d));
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

/// Four `u64` lanes in the registers of the build `S`.
type Bits<S> = fearless_simd::u64x4<S>;

/// `2^52`: a whole number below it, added to it, is the low bits of the
/// sum's mantissa.
const TWO_52: f64 = 4_503_599_627_370_496.0;

/// `k as f64` in each lane, for `k < 2^52`: `k` as the mantissa under
/// the exponent of `2^52`, less `2^52` (exact).
#[inline(always)]
fn to_f64<S: Simd>(k: Bits<S>) -> Lane<S> {
    (k | 0x4330_0000_0000_0000).bitcast::<Lane<S>>() - Lane::splat(k.simd, TWO_52)
}

/// The whole number `x` in each lane as bits, for whole `0 <= x < 2^52`:
/// the mantissa of `x + 2^52` (exact).
#[inline(always)]
fn to_bits<S: Simd>(x: Lane<S>) -> Bits<S> {
    (x + Lane::splat(x.simd, TWO_52)).bitcast::<Bits<S>>() & 0x000f_ffff_ffff_ffff
}

/// Eight bytes of a face from byte `at` on, as one little-endian number:
/// two texels and two bytes beyond; at the face's end, the six bytes of
/// its two texels.
#[inline(always)]
fn two_texels(bytes: &[u8], at: usize) -> u64 {
    match bytes
        .get(at..at + 8)
        .and_then(|b| <[u8; 8]>::try_from(b).ok())
    {
        Some(eight) => u64::from_le_bytes(eight),
        None => {
            let b = &bytes[at..at + 6];
            u64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], 0, 0])
        }
    }
}

/// Byte `at / 8` of each lane's `texels`, as `f64`.
#[inline(always)]
fn channel<S: Simd>(texels: Bits<S>, at: u32) -> Lane<S> {
    to_f64((texels >> at) & 0xff)
}

/// The bilinear blend of each lane's four texels, a channel at a time:
/// `top` holds a lane's texels `a`, `b` (bytes 0-2, 3-5), `bottom` its `c`,
/// `d`; each channel `top + fy (bottom - top) + 1/2` truncated, with `top
/// = a + fx (b - a)` and `bottom = c + fx (d - c)` (the operations of
/// [`CubeMap::bilinear_on`]'s blend, so the same bytes), packed `r | g <<
/// 8 | b << 16`.
#[inline(always)]
fn blend_lanes<S: Simd>(top: Bits<S>, bottom: Bits<S>, fx: Lane<S>, fy: Lane<S>) -> Bits<S> {
    let simd = fx.simd;
    let mut rgb = Bits::splat(simd, 0);
    for c in 0..3 {
        let (a, b) = (channel(top, 8 * c), channel(top, 24 + 8 * c));
        let (c0, d) = (channel(bottom, 8 * c), channel(bottom, 24 + 8 * c));
        let top = a + fx * (b - a);
        let bottom = c0 + fx * (d - c0);
        let v = top + fy * (bottom - top) + Lane::splat(simd, 0.5);
        // v >= 0: truncating, and at most 255, is `as u8`.
        rgb |= to_bits(v.trunc().min(Lane::splat(simd, 255.0))) << (8 * c);
    }
    rgb
}

/// [`CubeMap::bilinear_on`] of four directions `r` on one face `f`, lane
/// `n` giving colour `n`: `x = s size - 1/2`, `i = floor(x)`, `fx = x -
/// i` (and the same in `t`), the blend of the four texels around, a step
/// for the four lanes at once, each channel in its own vector
/// (`blend_lanes`). A lane whose four texels are not all on the face
/// (it reads the next face's) is looked up alone, as are all four with
/// the `exercise` feature. The same bytes as `bilinear_on`: each lane
/// does its operations.
#[inline(always)]
pub fn bilinear_four<S: Simd>(map: &CubeMap, f: Face, r: [Lane<S>; 3]) -> [[u8; 3]; 4] {
    if cfg!(feature = "exercise") {
        return each_lane(&r, |d| map.bilinear_on(f, d));
    }
    let simd = r[0].simd;
    let (s, t) = face_coordinates(f, r);
    let (half, one) = (Lane::splat(simd, 0.5), Lane::splat(simd, 1.0));
    let n = Lane::splat(simd, f64::from(map.size()));
    let (x, y) = (s * n - half, t * n - half);
    // x, y >= -1/2: floor(x) + 1 is x + 1 truncated.
    let (i0, j0) = ((x + one).trunc() - one, (y + one).trunc() - one);
    let (fx, fy) = (x - i0, y - j0);
    // 0 <= floor(x) < size - 1: all four texel centres on the face.
    let (zero, inner) = (
        Lane::splat(simd, 0.0),
        Lane::splat(simd, f64::from(map.size() - 1)),
    );
    let on_face = i0.simd_ge(zero) & i0.simd_lt(inner) & j0.simd_ge(zero) & j0.simd_lt(inner);
    // Lanes off the face read texel 0, then are looked up alone.
    let at = to_bits(on_face.select(j0 * n + i0, zero));
    let on_face = on_face.to_bitmask() as u32;
    if on_face == 0 {
        // A face of one texel, say: there is no row below to read.
        return each_lane(&r, |d| map.bilinear_on(f, d));
    }
    let (row, bytes) = (3 * map.size() as usize, map.face_bytes(f));
    let at = crate::map::four(
        #[inline(always)]
        |k| 3 * at[k] as usize,
    );
    let top = crate::map::four(
        #[inline(always)]
        |k| two_texels(bytes, at[k]),
    );
    let bottom = crate::map::four(
        #[inline(always)]
        |k| two_texels(bytes, at[k] + row),
    );
    let (top, bottom) = (Bits::simd_from(simd, top), Bits::simd_from(simd, bottom));
    let rgb = blend_lanes(top, bottom, fx, fy).to_array();
    let bytes = |k: usize| [rgb[k] as u8, (rgb[k] >> 8) as u8, (rgb[k] >> 16) as u8];
    if on_face == 0b1111 {
        return [bytes(0), bytes(1), bytes(2), bytes(3)];
    }
    crate::map::four(
        #[inline(always)]
        |k| match on_face & (1 << k) {
            0 => map.bilinear_on(f, direction(&r, k)),
            _ => bytes(k),
        },
    )
}

/// The skybox's deferred lookups of rows `rows` of `kept` (each pixel's
/// direction `p` and its face, as [`crate::demo::kept_varying`] leaves
/// them), left to right, bottom row first: nearest or, with `bilinear`,
/// bilinear. Four neighbouring pixels on one face are looked up side by
/// side in a vector's lanes ([`nearest_four`], [`bilinear_four`]), in the
/// widest build this thread may use; others one at a time. The same
/// bytes as [`CubeMap::nearest_on`] and [`CubeMap::bilinear_on`] at each
/// pixel, [`canvas::BACKGROUND`] where nothing was kept.
pub fn look_up_rows(
    map: &CubeMap,
    kept: &canvas::Raster<Option<(glam::Vec3, Face)>>,
    rows: std::ops::Range<u32>,
    bilinear: bool,
) -> Vec<[u8; 3]> {
    fearless_simd::dispatch!(canvas::widest::level(), simd => look_up_rows_in(
        simd, map, kept, rows, bilinear
    ))
}

/// [`look_up_rows`] in the build `S`.
#[inline(always)]
fn look_up_rows_in<S: Simd>(
    simd: S,
    map: &CubeMap,
    kept: &canvas::Raster<Option<(glam::Vec3, Face)>>,
    rows: std::ops::Range<u32>,
    bilinear: bool,
) -> Vec<[u8; 3]> {
    let read = |p: Option<(glam::Vec3, Face)>| match p {
        None => canvas::BACKGROUND,
        Some((p, f)) if bilinear => map.bilinear_on(f, p.as_dvec3()),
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
                    let r = [
                        widened(simd, [a.x, b.x, c.x, d.x]),
                        widened(simd, [a.y, b.y, c.y, d.y]),
                        widened(simd, [a.z, b.z, c.z, d.z]),
                    ];
                    pixels.extend(match bilinear {
                        true => bilinear_four(map, f, r),
                        false => nearest_four(map, f, r),
                    });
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
