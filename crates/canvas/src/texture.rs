//! The checkerboard texture and the uv encoding of `SCENES.md`.

use crate::Raster;
use glam::{Vec2, Vec4};

/// The light checker colour, `k` even.
pub const LIGHT: [u8; 3] = [240, 240, 240];
/// The dark checker colour, `k` odd.
pub const DARK: [u8; 3] = [40, 40, 40];
/// Every 8-bit raw panel's colour where nothing is drawn.
pub const BACKGROUND: [u8; 3] = [90, 110, 140];
/// The 16-bit uv panel's colour where nothing is drawn.
pub const UV_BACKGROUND: [u16; 3] = [0, 0, 65535];

/// The texture coordinates `(u, v)` seen at each pixel, `None` where no
/// triangle covers the pixel centre.
pub type UvBuffer = Raster<Option<Vec2>>;

/// Writes the `(u, v)` a fragment wrote at its pixel `(i, j)` into `panel`.
pub fn set_uv(panel: &mut UvBuffer, ((i, j), uv): ((u32, u32), [f32; 2])) {
    panel.set(i, j, Some(Vec2::from_array(uv)));
}

/// The procedural checkerboard with `checks` squares a side:
/// `k = floor(u checks) + floor(v checks)`, light where `k` is even, dark
/// where it is odd. Outside `[0, 1]²` the pattern simply continues.
#[inline]
pub fn checker(uv: Vec2, checks: u32) -> [u8; 3] {
    let n = checks as f32;
    let k = floor(uv.x * n) + floor(uv.y * n);
    if k.rem_euclid(2) == 0 { LIGHT } else { DARK }
}

/// [`checker`] at four points, `uv[n]` giving lane `n`, each step taken
/// for the four in one vector's lanes (a pixel at a time, the floors'
/// conversions and comparisons were most of a nearest frame's shading).
/// Each lane does `checker`'s operations: the same `f32` products, the
/// same truncation toward zero and the same comparison, so the same
/// colours. `None` where a product is NaN or `2^30` or more in magnitude,
/// past which a lane's 32-bit truncation is not `checker`'s 64-bit one:
/// those four are for `checker` itself.
#[inline]
pub fn checker_four(uv: [Vec2; 4], checks: u32) -> Option<[[u8; 3]; 4]> {
    let n = checks as f32;
    let [ab, cd] = scaled_pairs(uv, [n, n], 0.0)?;
    // floor(x) = t - (t > x), t = x truncated; only k's parity counts.
    let parities = |x: wide::f32x4| {
        let t = x.fast_trunc_int();
        let above = t.round_float().simd_gt(x).to_bitmask();
        let t = t.to_array();
        let pixel = |l: usize| ((t[l] ^ t[l + 1]) as u32 ^ (above >> l) ^ (above >> (l + 1))) & 1;
        [pixel(0), pixel(2)]
    };
    let ([a, b], [c, d]) = (parities(ab), parities(cd));
    Some([a, b, c, d].map(|odd| if odd == 0 { LIGHT } else { DARK }))
}

/// Four points' `(u, v)` two to a vector, as they are stored: `(u0, v0,
/// u1, v1)` and `(u2, v2, u3, v3)`, each lane `x scale - offset` with
/// `u` scaled by `scale[0]` and `v` by `scale[1]` (the product and the
/// difference the reads take a point at a time; a vector of four `u`
/// gathered from four points went through memory and stalled on it).
/// `None` where a lane is NaN or `2^30` or more in magnitude, past which
/// a lane's 32-bit truncation is not the reads' floor.
#[inline(always)]
pub(crate) fn scaled_pairs(
    uv: [Vec2; 4],
    [su, sv]: [f32; 2],
    offset: f32,
) -> Option<[wide::f32x4; 2]> {
    use wide::f32x4;
    let (scale, offset) = (f32x4::from([su, sv, su, sv]), f32x4::splat(offset));
    let pair = |p: Vec2, q: Vec2| f32x4::from([p.x, p.y, q.x, q.y]) * scale - offset;
    let (ab, cd) = (pair(uv[0], uv[1]), pair(uv[2], uv[3]));
    let limit = f32x4::splat((1u32 << 30) as f32);
    let within = ab.abs().simd_lt(limit) & cd.abs().simd_lt(limit);
    (within.to_bitmask() == 0b1111).then_some([ab, cd])
}

/// `floor(x)` as an integer, for the finite `x` of texture lookups. The
/// same value as `x.floor() as i64`, without the call into the C library
/// that `f32::floor` becomes on a baseline x86-64 target: this is the
/// innermost line of every textured pixel.
#[inline]
fn floor(x: f32) -> i64 {
    let t = x as i64; // rounds toward zero
    t - i64::from((t as f32) > x)
}

/// The 16-bit encoding of texture coordinates:
/// `R = round(u · 65535)`, `G = round(v · 65535)`, `B = 0`, each clamped to
/// `[0, 65535]` (halves round away from zero, as `f32::round`).
#[inline]
pub fn uv_rgb16(uv: Vec2) -> [u16; 3] {
    let channel = |x: f32| (x * 65535.0).round().clamp(0.0, 65535.0) as u16;
    [channel(uv.x), channel(uv.y), 0]
}

/// Each covered pixel coloured by [`checker`], the rest [`BACKGROUND`].
pub fn shade_checker(uv: &UvBuffer, checks: u32) -> Raster<[u8; 3]> {
    uv.map(|p| p.map_or(BACKGROUND, |t| checker(t, checks)))
}

/// `x.round().clamp(0.0, 255.0) as u8` (halves away from zero, NaN to 0),
/// without the call into libm that `f32::round` is on a baseline x86-64
/// target: the whole part, and one more where the fraction (exact) is a
/// half or more. A colour channel's last step.
#[inline]
pub fn round_byte(x: f32) -> u8 {
    let whole = x as u8; // saturating: below 0 and NaN give 0, above 255 gives 255
    whole.saturating_add(u8::from(x - f32::from(whole) >= 0.5))
}

/// [`round_byte`] of an `f64`: `x.round().clamp(0.0, 255.0) as u8`, bit
/// for bit, without the call into libm.
#[inline]
pub fn round_byte_f64(x: f64) -> u8 {
    let whole = x as u8; // saturating: below 0 and NaN give 0, above 255 gives 255
    whole.saturating_add(u8::from(x - f64::from(whole) >= 0.5))
}

/// [`round_byte`] of each of the four lanes of `x`, the steps done four
/// at a time: the whole part clamped to `[0, 255]` (`max` gives 0 for
/// NaN), one more where the fraction is a half or more, clamped again.
#[inline]
pub fn round_bytes(x: Vec4) -> [u8; 4] {
    let top = Vec4::splat(255.0);
    let whole = x.max(Vec4::ZERO).min(top).trunc();
    let up = (x - whole).cmpge(Vec4::splat(0.5));
    let rounded = (whole + Vec4::select(up, Vec4::ONE, Vec4::ZERO)).min(top);
    // Whole numbers in [0, 255]: one truncating conversion of the lanes is exact.
    let bytes = wide::f32x4::from(rounded.to_array()).fast_trunc_int();
    bytes.to_array().map(|c| c as u8)
}

/// Nearest sampling of a 2D texture at `(u, v)` (`SCENES.md`): texel
/// `i = floor(u W)`, `j = floor(v H)`, each clamped to the image, row 0 at
/// the bottom.
pub fn sample_nearest<P: Copy>(map: &Raster<P>, uv: Vec2) -> P {
    // `as u32` truncates, which floors every t >= 0 and sends t < 0 (and NaN)
    // to 0, the clamp: floor and clamp without a call into libm per pixel.
    let texel = |t: f32, n: u32| ((t * n as f32) as u32).min(n - 1);
    map.get(texel(uv.x, map.width()), texel(uv.y, map.height()))
}

/// [`sample_nearest`] at four points, `uv[n]` giving lane `n`: the texel
/// indices in a vector's lanes, two points a vector as they are stored.
/// Each lane does `sample_nearest`'s product and truncation, and `as
/// u32`'s clamp below 0, so the same texels. `None` where a product is
/// NaN or `2^30` or more in magnitude: those four are for
/// `sample_nearest` itself.
#[inline]
pub fn nearest_four<P: Copy>(map: &Raster<P>, uv: [Vec2; 4]) -> Option<[P; 4]> {
    use wide::{f32x4, i32x4};
    let (w, h) = (map.width(), map.height());
    let [ab, cd] = scaled_pairs(uv, [w as f32, h as f32], 0.0)?;
    let last = i32x4::from([w as i32 - 1, h as i32 - 1, w as i32 - 1, h as i32 - 1]);
    let texels = |x: f32x4| x.fast_trunc_int().max(i32x4::ZERO).min(last).to_array();
    let (ab, cd) = (texels(ab), texels(cd));
    let at = |t: [i32; 4], l: usize| map.get(t[l] as u32, t[l + 1] as u32);
    Some([at(ab, 0), at(ab, 2), at(cd, 0), at(cd, 2)])
}

/// Each covered pixel coloured by the texel [`sample_nearest`] reads from
/// `texture`, the rest [`BACKGROUND`].
pub fn shade_texture(uv: &UvBuffer, texture: &Raster<[u8; 3]>) -> Raster<[u8; 3]> {
    uv.map(|p| p.map_or(BACKGROUND, |t| sample_nearest(texture, t)))
}

/// Each covered pixel coloured by [`uv_rgb16`], the rest [`UV_BACKGROUND`].
pub fn shade_uv(uv: &UvBuffer) -> Raster<[u16; 3]> {
    uv.map(|p| p.map_or(UV_BACKGROUND, uv_rgb16))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::numbers;

    /// [`nearest_four`] is [`sample_nearest`] in each lane, or declines:
    /// at and either side of every texel's edges, below 0 and past 1, far
    /// outside, at the specials and at random points, on a square and an
    /// oblong texture.
    #[test]
    fn nearest_four_is_sample_nearest_in_every_lane() {
        for (w, h) in [(8, 8), (37, 5)] {
            let map = Raster::from_rows(w, h, (0..w * h).collect());
            let edges = (-10..=50).flat_map(|k| {
                let e = k as f32 / w as f32;
                [e, e.next_down(), e.next_up()]
            });
            let specials = [
                f32::NAN,
                f32::INFINITY,
                f32::NEG_INFINITY,
                -0.0,
                1e8,
                -1e8,
                3e8,
            ];
            let random = std::iter::repeat_with(numbers(-0.5, 1.5)).take(100_000);
            let values: Vec<f32> = edges.chain(specials).chain(random).collect();
            let mut declined = 0;
            for (k, v) in values.windows(5).enumerate() {
                let uv: [Vec2; 4] = std::array::from_fn(|n| Vec2::new(v[n], v[(n + 1 + k) % 5]));
                match nearest_four(&map, uv) {
                    Some(four) => assert_eq!(four, uv.map(|uv| sample_nearest(&map, uv)), "{uv:?}"),
                    None => declined += 1,
                }
            }
            assert!(declined < 100, "{declined} fours declined");
        }
    }

    /// [`checker_four`] is [`checker`] in each lane, or declines: at the
    /// check boundaries (each side of every `k / checks`), at negative
    /// coordinates and far outside `[0, 1]`, where a product nears `2^30`,
    /// at the specials, and at a million random points.
    #[test]
    fn checker_four_is_checker_in_every_lane() {
        let edges = (-40..=40).flat_map(|k| {
            let e = k as f32 / 8.0;
            [e, e.next_down(), e.next_up()]
        });
        let far = [1e6, -1e6, 2.5e7, -3.3e7, 1.3e8, -1.3e8, 1.4e8, 2e8];
        let specials = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, 0.0];
        let random = std::iter::repeat_with(numbers(-1.0, 3.0)).take(1 << 20);
        let values: Vec<f32> = edges.chain(far).chain(specials).chain(random).collect();
        let mut declined = 0;
        for checks in [1, 8, 100] {
            for (k, w) in values.windows(5).enumerate() {
                let uv: [Vec2; 4] = std::array::from_fn(|n| Vec2::new(w[n], w[(n + 1 + k) % 5]));
                match checker_four(uv, checks) {
                    Some(four) => {
                        assert_eq!(four, uv.map(|uv| checker(uv, checks)), "{uv:?} {checks}")
                    }
                    None => declined += 1,
                }
            }
        }
        // It declines only near the specials and the far products.
        assert!(declined < 200, "{declined} fours declined");
    }

    /// [`round_byte`] is `round`, clamped: at every step of 1/1024 in
    /// `[-2, 258)`, at each side of every half, and at the odd values.
    #[test]
    fn round_byte_is_f32_round_clamped() {
        let halves = (-2..258).flat_map(|k| {
            let h = k as f32 + 0.5;
            [h, h.next_down(), h.next_up()]
        });
        let odd = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, 1e9, -1e9];
        let steps = (-2 * 1024..258 * 1024).map(|k| k as f32 / 1024.0);
        for x in steps.chain(halves).chain(odd) {
            assert_eq!(round_byte(x), x.round().clamp(0.0, 255.0) as u8, "{x}");
            // Each lane of `round_bytes` is `round_byte`, whatever its neighbours.
            let lanes = Vec4::new(x, -x, x + 0.25, f32::NAN);
            let want = lanes.to_array().map(round_byte);
            assert_eq!(round_bytes(lanes), want, "{x}");
        }
    }

    /// [`round_byte_f64`] is `f64::round`, clamped, on the same values.
    #[test]
    fn round_byte_f64_is_f64_round_clamped() {
        let halves = (-2..258).flat_map(|k| {
            let h = k as f64 + 0.5;
            [h, h.next_down(), h.next_up()]
        });
        let odd = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -0.0,
            1e300,
            -1e300,
        ];
        let steps = (-2 * 1024..258 * 1024).map(|k| k as f64 / 1024.0);
        for x in steps.chain(halves).chain(odd) {
            assert_eq!(round_byte_f64(x), x.round().clamp(0.0, 255.0) as u8, "{x}");
        }
    }

    #[test]
    fn checker_alternates_and_starts_light() {
        assert_eq!(checker(Vec2::new(0.01, 0.01), 8), LIGHT);
        assert_eq!(checker(Vec2::new(0.13, 0.01), 8), DARK);
        assert_eq!(checker(Vec2::new(0.13, 0.13), 8), LIGHT);
        assert_eq!(checker(Vec2::new(-0.01, 0.01), 8), DARK);
    }

    #[test]
    fn floor_is_floor() {
        for x in [
            -2.5f32, -2.0, -1.0e-7, -0.0, 0.0, 0.3, 1.0, 7.999_999, 8.0, 1.0e9, -1.0e9,
        ] {
            assert_eq!(floor(x), x.floor() as i64, "{x}");
        }
    }

    #[test]
    fn uv_encoding_rounds_and_clamps() {
        assert_eq!(uv_rgb16(Vec2::new(0.0, 1.0)), [0, 65535, 0]);
        assert_eq!(uv_rgb16(Vec2::new(-0.5, 1.5)), [0, 65535, 0]);
        assert_eq!(uv_rgb16(Vec2::new(0.75 / 65535.0, 0.5)), [1, 32768, 0]);
    }
}
