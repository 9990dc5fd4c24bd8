//! Beyond the slides: octahedral normal encoding (Cigolle et al., "A
//! Survey of Efficient Representations for Independent Unit Vectors",
//! JCGT 2014). Project the unit sphere onto the octahedron
//! `|x| + |y| + |z| = 1`, unfold the lower half over the upper, and store
//! the square's two coordinates: two channels instead of three, and far
//! less error for the same number of bits.

use glam::{DVec2, DVec3, Vec2Swizzles};

/// `±1` by sign, with `+1` for zero (so that the unfolding is defined).
fn sign_not_zero(v: DVec2) -> DVec2 {
    DVec2::new(
        if v.x >= 0.0 { 1.0 } else { -1.0 },
        if v.y >= 0.0 { 1.0 } else { -1.0 },
    )
}

/// The point of the square `[-1, 1]²` for the unit direction `n`:
/// `p = (n.x, n.y) / (|n.x| + |n.y| + |n.z|)`, and for `n.z < 0` the
/// lower half folded out: `p = (1 - |p.yx|) sign(p)`. `None` for a zero or
/// non-finite `n`.
pub fn octahedral_point(n: DVec3) -> Option<DVec2> {
    let l1 = n.x.abs() + n.y.abs() + n.z.abs();
    if !(l1 > 0.0 && l1.is_finite()) {
        return None;
    }
    let p = n.truncate() / l1;
    Some(if n.z >= 0.0 {
        p
    } else {
        (DVec2::ONE - p.yx().abs()) * sign_not_zero(p)
    })
}

/// The unit direction of a point of the square: the inverse of
/// [`octahedral_point`].
pub fn octahedral_direction(p: DVec2) -> DVec3 {
    let z = 1.0 - p.x.abs() - p.y.abs();
    let xy = if z >= 0.0 {
        p
    } else {
        (DVec2::ONE - p.yx().abs()) * sign_not_zero(p)
    };
    DVec3::new(xy.x, xy.y, z).normalize()
}

/// `n` stored in two channels of `bits_per_channel` bits each:
/// `round((p / 2 + 1/2) (2^bits - 1))` for the square's point `p`.
pub fn encode_octahedral(n: DVec3, bits_per_channel: u32) -> Option<[u32; 2]> {
    let max = ((1u64 << bits_per_channel) - 1) as f64;
    let p = octahedral_point(n)?;
    let q = |x: f64| ((x / 2.0 + 0.5) * max).round() as u32;
    Some([q(p.x), q(p.y)])
}

/// The direction two octahedral channels store.
pub fn decode_octahedral(code: [u32; 2], bits_per_channel: u32) -> DVec3 {
    let max = ((1u64 << bits_per_channel) - 1) as f64;
    let p = DVec2::new(code[0] as f64, code[1] as f64) / max * 2.0 - 1.0;
    octahedral_direction(p)
}
