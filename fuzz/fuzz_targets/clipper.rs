//! The clipper fed arbitrary triangles: no panic, at most 3 + 6 vertices
//! (never out of room),
//! every vertex finite and inside the view volume, within 1e-9 of the
//! input's size. (Not of the new vertex's own size: a vertex made near the
//! eye, `w ≈ 0`, from far-away ends carries their rounding error, which is
//! large relative to itself; the first run of this target found one at
//! 6e-7 of its own `w`.)
#![no_main]

use clipping::{ClipVertex, Plane, clip_triangle, signed_distance};
use glam::DVec4;
use libfuzzer_sys::fuzz_target;

fn coordinate(bytes: &[u8]) -> f64 {
    match bytes[0] % 10 {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => -1e30,
        3 => 0.0,
        _ => (i16::from_le_bytes([bytes[1], bytes[2]]) as f64) / 64.0 * 10f64.powi((bytes[0] % 7) as i32 - 3),
    }
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 36 {
        return;
    }
    let t: [ClipVertex<2>; 3] = std::array::from_fn(|k| {
        let c = |a: usize| coordinate(&data[12 * k + 3 * a..]);
        ClipVertex { clip: DVec4::new(c(0), c(1), c(2), c(3)), varyings: [c(1), c(2)] }
    });
    let size = t.iter().map(|v| v.clip.abs().max_element()).fold(0.0, f64::max);
    let out = clip_triangle(t);
    assert!(out.len() <= 9 && !out.overflowed());
    for v in out.vertices() {
        assert!(v.clip.is_finite() && v.varyings.iter().all(|x| x.is_finite()), "{v:?}");
        for p in Plane::ALL {
            assert!(signed_distance(p, v.clip) >= -1e-9 * size, "{v:?} outside {p:?}");
        }
    }
});
