//! The cube-map lookup fed arbitrary directions: no panic; a finite
//! non-zero direction has a face and `(s, t)` in `[0, 1]²`; the samplers
//! answer for exactly the directions that have a face.
#![no_main]

use cubemap::{CubeMap, face, face_coordinates};
use glam::DVec3;
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

fuzz_target!(|data: &[u8]| {
    if data.len() < 24 {
        return;
    }
    let f = |k: usize| f64::from_le_bytes(data[8 * k..8 * k + 8].try_into().unwrap());
    let r = DVec3::new(f(0), f(1), f(2));
    static MAP: OnceLock<CubeMap> = OnceLock::new();
    let map = MAP.get_or_init(|| CubeMap::procedural(16));
    match face(r) {
        Some(fc) => {
            let (s, t) = face_coordinates(fc, r);
            if r.length().is_finite() && r.length() > 1e-150 {
                assert!((0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t), "{r} -> ({s}, {t})");
            }
            assert!(map.sample_nearest(r).is_some());
            assert!(map.sample_bilinear(r).is_some());
        }
        None => {
            assert!(!r.is_finite() || r == DVec3::ZERO, "{r} has no face");
            assert!(map.sample_nearest(r).is_none());
        }
    }
});
