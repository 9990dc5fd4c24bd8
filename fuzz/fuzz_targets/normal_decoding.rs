//! Normal encoding and decoding fed arbitrary codes and vectors: every
//! code decodes to a unit vector or to `None`, never NaN; every vector
//! encodes to codes within range or to `None`; octahedral decoding is
//! always a unit vector.
#![no_main]

use glam::DVec3;
use libfuzzer_sys::fuzz_target;
use normals::{decode, decode_octahedral, encode, encode_octahedral};

fuzz_target!(|data: &[u8]| {
    if data.len() < 31 {
        return;
    }
    let u = |k: usize| u32::from_le_bytes(data[4 * k..4 * k + 4].try_into().unwrap());
    let max = [255, 65535, u(3)][data[30] as usize % 3];
    if let Some(n) = decode([u(0), u(1), u(2)], max) {
        assert!((n.length() - 1.0).abs() < 1e-9, "{n}");
    }
    let f = |k: usize| f32::from_le_bytes(data[16 + 4 * k..20 + 4 * k].try_into().unwrap()) as f64;
    let v = DVec3::new(f(0), f(1), f(2));
    if let Some(code) = encode(v, 255) {
        assert!(code.iter().all(|&c| c <= 255));
    }
    let bits = 1 + (data[28] as u32 % 16);
    if let Some(code) = encode_octahedral(v, bits) {
        let n = decode_octahedral(code, bits);
        assert!((n.length() - 1.0).abs() < 1e-9, "{n}");
    }
});
