//! The heat map of two panels: how far apart their texture reads land at
//! each pixel, one decade a colour, and where only one panel covers it.

use canvas::{BACKGROUND, Raster};
use glam::Vec4;

/// The heat map's scale, one decade a colour: black up to 1/100 apart, red
/// at 1/10, yellow at 1, white from 10 up; in checks for texture
/// coordinates (the quad parts by about a check, the floor by tens), in
/// degrees for directions (a texel of the procedural cube map is about a
/// third of a degree).
pub const HEAT_DECADES: [f32; 4] = [0.01, 0.1, 1.0, 10.0];
/// A pixel covered in one panel and not in the other.
pub const ONE_PANEL_ONLY: [u8; 3] = [220, 0, 220];

/// The heat map of two panels' texture reads `a` and `c`: each pixel
/// where both read coloured by how far apart they are (`apart`, on the
/// decades of [`HEAT_DECADES`]), [`ONE_PANEL_ONLY`] where one panel covers
/// it and the other does not, the background elsewhere.
pub fn heat_map<T: Copy>(
    a: &Raster<Option<T>>,
    c: &Raster<Option<T>>,
    apart: impl Fn(T, T) -> f32,
) -> Raster<[u8; 3]> {
    let mut out = Raster::new(a.width(), a.height(), BACKGROUND);
    for j in 0..a.height() {
        let row = a.row(j).iter().zip(c.row(j));
        for (pixel, (&p, &q)) in out.row_mut(j).iter_mut().zip(row) {
            *pixel = heat_pixel(p, q, &apart);
        }
    }
    out
}

/// One pixel of [`heat_map`]: the heat of `apart(p, q)` where both panels
/// read, [`ONE_PANEL_ONLY`] where one does, the background where neither.
#[inline]
pub fn heat_pixel<T>(p: Option<T>, q: Option<T>, apart: impl Fn(T, T) -> f32) -> [u8; 3] {
    match (p, q) {
        (Some(p), Some(q)) => heat(decades(apart(p, q))),
        (None, None) => BACKGROUND,
        _ => ONE_PANEL_ONLY,
    }
}

/// Where `x` falls on the heat map's scale: 0 up to the first of
/// [`HEAT_DECADES`], 1 from the last on, a third a decade, linear within
/// each (no logarithm per pixel).
#[inline]
pub fn decades(x: f32) -> f32 {
    for k in 0..3 {
        let (lo, hi) = (HEAT_DECADES[k], HEAT_DECADES[k + 1]);
        if x < hi {
            return (k as f32 + ((x - lo) / (hi - lo)).max(0.0)) / 3.0;
        }
    }
    1.0
}

/// The heat map's colours at `t` = 0, 1/3, 2/3 and 1 (red, green, blue,
/// and a lane unused).
const HEAT_STOPS: [Vec4; 4] = [
    Vec4::new(0.0, 0.0, 0.0, 0.0),
    Vec4::new(190.0, 20.0, 30.0, 0.0),
    Vec4::new(255.0, 200.0, 0.0, 0.0),
    Vec4::new(255.0, 255.0, 255.0, 0.0),
];

/// The heat map's colour for `t` (0: black, then red, yellow, and white from 1 up).
#[inline]
pub fn heat(t: f32) -> [u8; 3] {
    let x = t.clamp(0.0, 1.0) * 3.0;
    // `(x as usize).min(2)` for x in [0, 3] and NaN, by two comparisons
    // (a float's saturating conversion to usize is a dozen instructions).
    let k = usize::from(x >= 1.0) + usize::from(x >= 2.0);
    let f = x - k as f32;
    let (a, b) = (HEAT_STOPS[k], HEAT_STOPS[k + 1]);
    let [r, g, b, _] = canvas::round_bytes(a + f * (b - a));
    [r, g, b]
}

/// `heat(decades(x[n]))` for the four distances `x`, lane `n` the `n`-th:
/// each step of [`decades`] and [`heat`] one operation on four lanes
/// ([`Vec4`] here holds four pixels, not a colour), each lane doing the
/// scalar arithmetic in its order, so the same colours. The decade and
/// the colour segment are chosen by comparisons and selects instead of
/// branches; the lanes a choice leaves out are thrown away.
#[inline]
pub fn heat_four(x: [f32; 4]) -> [[u8; 3]; 4] {
    let x = Vec4::from_array(x);
    // decades: the segment of the first decade x is below, else 1; a
    // decade no lane is in is not worked out (far apart, the common case
    // on the floor, all four are 1).
    let (mut t, mut placed) = (Vec4::ONE, glam::BVec4A::FALSE);
    for k in 0..3 {
        let (lo, hi) = (HEAT_DECADES[k], HEAT_DECADES[k + 1]);
        let below = x.cmplt(Vec4::splat(hi));
        let here = below & !placed;
        if here.any() {
            let within = (k as f32 + ((x - lo) / (hi - lo)).max(Vec4::ZERO)) / 3.0;
            t = Vec4::select(here, within, t);
        }
        placed |= below;
    }
    if !placed.any() {
        return [heat(1.0); 4];
    }
    // heat: the ramp's segment k and the fraction f, then each channel.
    let x = t.clamp(Vec4::ZERO, Vec4::ONE) * 3.0;
    let (one, two) = (x.cmpge(Vec4::ONE), x.cmpge(Vec4::splat(2.0)));
    let k = Vec4::select(one, Vec4::ONE, Vec4::ZERO) + Vec4::select(two, Vec4::ONE, Vec4::ZERO);
    let f = x - k;
    let channel = |c: usize| {
        let stop = |s: usize| Vec4::splat(HEAT_STOPS[s][c]);
        let a = Vec4::select(two, stop(2), Vec4::select(one, stop(1), stop(0)));
        let b = Vec4::select(two, stop(3), Vec4::select(one, stop(2), stop(1)));
        canvas::round_bytes(a + f * (b - a))
    };
    let [r, g, b] = [channel(0), channel(1), channel(2)];
    [0, 1, 2, 3].map(|n| [r[n], g[n], b[n]])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`heat_four`] is [`heat`] of [`decades`] in each lane: at every
    /// 2^-12 of [-1, 30], at the decades' edges and a float either side
    /// of them, at the specials, and at each of them beside the others.
    #[test]
    fn heat_four_is_heat_of_decades_in_each_lane() {
        let sweep = (-(1 << 12)..=(30 << 12)).map(|n| n as f32 / (1 << 12) as f32);
        let edges = HEAT_DECADES.iter().chain(&[0.0, 1.0 / 3.0, 2.0 / 3.0]);
        let edges = edges.flat_map(|&e: &f32| [e.next_down(), e, e.next_up()]);
        let specials = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, f32::MAX];
        let all: Vec<f32> = sweep.chain(edges).chain(specials).collect();
        for k in 0..all.len() {
            let x = [0, 1, 2, 3].map(|n| all[(k + n * 977) % all.len()]);
            assert_eq!(heat_four(x), x.map(|x| heat(decades(x))), "{x:?}");
        }
    }

    /// [`heat`] (its segment by comparisons, its channels in lanes) is the
    /// ramp written channel by channel with the truncation it stands for:
    /// the same colour at every 2^-20 of [-1, 2] and at the specials.
    #[test]
    fn heat_is_the_truncated_segment() {
        let reference = |t: f32| {
            let x = t.clamp(0.0, 1.0) * 3.0;
            let k = (x as usize).min(2);
            let (a, b) = (HEAT_STOPS[k].to_array(), HEAT_STOPS[k + 1].to_array());
            let f = x - k as f32;
            [0, 1, 2].map(|c| canvas::round_byte(a[c] + f * (b[c] - a[c])))
        };
        let sweep = (-(1 << 20)..=(2 << 20)).map(|n| n as f32 / (1 << 20) as f32);
        let specials = [
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            1.0 / 3.0,
            2.0 / 3.0,
        ];
        for t in sweep.chain(specials) {
            assert_eq!(heat(t), reference(t), "t = {t}");
        }
    }
}
