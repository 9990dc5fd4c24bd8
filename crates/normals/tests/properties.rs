//! Slides 32-33 as properties of the reference solution (the exercises
//! are judged in `exercises.rs`).

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use glam::{DVec2, DVec3};
use normals::{
    TangentFrame, decode, decode_octahedral, encode, encode_octahedral, flip_green,
    normal_map_from_heights, tangent_frame,
};
use proptest::prelude::*;

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 256,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn unit() -> impl Strategy<Value = DVec3> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z))
        .prop_filter("not too short", |v| v.length() > 0.1)
        .prop_map(|v| v.normalize())
}

fn angle_deg(a: DVec3, b: DVec3) -> f64 {
    a.dot(b).clamp(-1.0, 1.0).acos().to_degrees()
}

proptest! {
    #![proptest_config(config())]

    /// Rounding moves each channel by at most half a code, `1/max` in `n`'s
    /// units; `√3` channels of that, at most doubled by renormalizing:
    /// `|decode(encode(n)) - n| <= 2√3 / max` (0.0136 at 8 bits, 5.3e-5 at 16).
    #[test]
    fn round_trip_within_the_quantization_bound(n in unit()) {
        for max in [255u32, 65535] {
            let code = encode(n, max).expect("a unit vector encodes");
            prop_assert!(code.iter().all(|&c| c <= max));
            let back = decode(code, max).expect("every code decodes");
            let bound = 2.0 * 3f64.sqrt() / max as f64;
            prop_assert!((back - n).length() <= bound, "{max}: {n} -> {code:?} -> {back}, error {} > {bound}", (back - n).length());
        }
    }

    /// Encoding rounds to the nearest code of `n / 2 + 0.5`, after normalizing.
    #[test]
    fn encodes_the_normalized_vector(n in unit(), scale in 0.01..100.0f64) {
        let code = encode(n * scale, 255).unwrap();
        for k in 0..3 {
            let exact = (n[k] / 2.0 + 0.5) * 255.0;
            prop_assert!((code[k] as f64 - exact).abs() <= 0.5 + 1e-9, "channel {k}: {} vs {exact}", code[k]);
        }
    }

    /// Every code decodes to a unit vector or to `None`, never NaN.
    #[test]
    fn every_code_decodes_to_a_unit_vector(r in 0u32..65536, g in 0u32..65536, b in 0u32..65536) {
        for (code, max) in [([r, g, b], 65535u32), ([r % 256, g % 256, b % 256], 255)] {
            match decode(code, max) {
                Some(n) => prop_assert!((n.length() - 1.0).abs() < 1e-12, "{code:?} -> {n}"),
                None => prop_assert!(false, "{code:?} has no normal"),
            }
        }
        prop_assert_eq!(decode([256, 0, 0], 255), None);
    }

    /// The OpenGL / DirectX conversion undoes itself.
    #[test]
    fn flipping_green_twice_is_the_identity(n in unit()) {
        prop_assert_eq!(flip_green(flip_green(n)), n);
        prop_assert_eq!(flip_green(n).y, -n.y);
    }

    /// The tangent frame is orthonormal, `T` follows `∂p/∂u`, and it is
    /// right-handed (`T × B = N`) exactly where the texture is not mirrored.
    #[test]
    fn tangent_frames_are_orthonormal(
        p in prop::array::uniform3((-5.0..5.0f64, -5.0..5.0f64, -5.0..5.0f64)),
        uv in prop::array::uniform3((0.0..1.0f64, 0.0..1.0f64)),
    ) {
        let p = p.map(|(x, y, z)| DVec3::new(x, y, z));
        let uv = uv.map(|(u, v)| DVec2::new(u, v));
        let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
        prop_assume!(e1.cross(e2).length() > 0.05 * e1.length() * e2.length());
        let (d1, d2) = (uv[1] - uv[0], uv[2] - uv[0]);
        prop_assume!(d1.perp_dot(d2).abs() > 0.05 * d1.length() * d2.length());
        let f: TangentFrame = tangent_frame(p, uv).expect("not degenerate");
        for (a, b) in [(f.t, f.b), (f.b, f.n), (f.n, f.t)] {
            prop_assert!(a.dot(b).abs() < 1e-9);
        }
        for v in [f.t, f.b, f.n] {
            prop_assert!((v.length() - 1.0).abs() < 1e-9);
        }
        let right_handed = (f.t.cross(f.b) - f.n).length() < 1e-9;
        prop_assert_eq!(right_handed, !f.mirrored);
        // Mirroring the texture's v flips the handedness.
        let mirrored = tangent_frame(p, uv.map(|t| DVec2::new(t.x, 1.0 - t.y))).unwrap();
        prop_assert_eq!(mirrored.mirrored, !f.mirrored);
        // u grows along T: the gradient of u over the triangle (affine in
        // object coordinates) points to T's side.
        let u = affine::interpolant_on_triangle(p, uv.map(|t| t.x)).unwrap();
        prop_assert!(u.gradient().dot(f.t) > 0.0);
    }

    /// Tangent space to the frame's space and back is the identity.
    #[test]
    fn tangent_space_round_trip(
        p in prop::array::uniform3((-5.0..5.0f64, -5.0..5.0f64, -5.0..5.0f64)),
        uv in prop::array::uniform3((0.0..1.0f64, 0.0..1.0f64)), n_t in unit(),
    ) {
        let p = p.map(|(x, y, z)| DVec3::new(x, y, z));
        let uv = uv.map(|(u, v)| DVec2::new(u, v));
        let Some(f) = tangent_frame(p, uv) else { return Ok(()) };
        prop_assume!(f.t.is_finite() && f.b.is_finite());
        let back = f.to_tangent(f.to_frame(n_t).unwrap());
        prop_assert!((back - n_t).length() < 1e-9, "{n_t} -> {back}");
    }

    /// Octahedral encoding, within its measured bound (the table of the
    /// front page, plus 10%): 1.04° at 8 + 8 bits, 0.065° at 12 + 12,
    /// 0.0041° at 16 + 16.
    #[test]
    fn octahedral_round_trip_within_its_bound(n in unit()) {
        for (bits, bound) in [(8, 1.04), (12, 0.065), (16, 0.0041)] {
            let back = decode_octahedral(encode_octahedral(n, bits).unwrap(), bits);
            prop_assert!(angle_deg(n, back) <= bound, "{bits} bits: {}°", angle_deg(n, back));
        }
    }
}

#[test]
fn refuses_what_has_no_direction() {
    assert_eq!(encode(DVec3::ZERO, 255), None);
    assert_eq!(encode(DVec3::new(f64::NAN, 0.0, 1.0), 255), None);
    assert_eq!(encode(DVec3::new(f64::INFINITY, 0.0, 1.0), 255), None);
    assert_eq!(encode(DVec3::Z, 255), Some([128, 128, 255]));
}

#[test]
fn a_flat_height_map_is_lilac_everywhere() {
    let flat = canvas::Raster::new(17, 9, 0.25f32);
    let map = normal_map_from_heights(&flat, 3.0);
    assert!(map.pixels().iter().all(|&p| p == [128, 128, 255]));
}

#[test]
fn a_slope_tilts_the_normal_away_from_the_rise() {
    let mut ramp = canvas::Raster::new(8, 8, 0f32);
    for j in 0..8 {
        for i in 0..8 {
            ramp.set(i, j, i as f32 * 0.1);
        }
    }
    let n = decode(
        normal_map_from_heights(&ramp, 1.0).get(4, 4).map(u32::from),
        255,
    )
    .unwrap();
    assert!(n.x < -0.05 && n.y.abs() < 0.01 && n.z > 0.9, "{n}");
}
