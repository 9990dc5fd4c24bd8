//! Slides 34-43 as properties of the reference solution (the exercises
//! are judged in `exercises.rs`).

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use glam::{DMat3, DVec2, DVec3};
use proptest::prelude::*;
use reflection::probe::{combine, cube_from_probe, photograph, probe_direction, probe_position};
use reflection::{bounce, reflect, refract, schlick};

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

proptest! {
    #![proptest_config(config())]

    /// `|B(w)| = |w|`, `n · B(w) = n · w`, `B(B(w)) = w`, `B(w) + w ∥ n`,
    /// and `B(w) = reflect(-w, n)` (GLSL's convention).
    #[test]
    fn the_bounce_keeps_length_and_angle(w in unit(), n in unit(), k in 0.1..10.0f64) {
        let w = k * w;
        let b = bounce(w, n);
        prop_assert!((b.length() - w.length()).abs() < 1e-12 * k);
        prop_assert!((n.dot(b) - n.dot(w)).abs() < 1e-12 * k);
        prop_assert!((bounce(b, n) - w).length() < 1e-12 * k);
        prop_assert!((b + w).cross(n).length() < 1e-12 * k, "B(w) + w is not along n");
        prop_assert!((b - reflect(-w, n)).length() < 1e-12 * k);
    }

    /// Snell's law for the refracted ray, total internal reflection exactly
    /// when `η sin θ_i > 1`, and `η = 1` leaves the ray alone: to rounding,
    /// which at a grazing ray is large, since `k = 1 - (1 - cos²)` is off by
    /// `δ` (a few ulps of 1) and `√k` then by `min(δ / |cos|, √δ)`.
    #[test]
    fn refraction_obeys_snell(i in unit(), n in unit(), eta in 0.2..3.0f64) {
        let i = if i.dot(n) > 0.0 { -i } else { i }; // travelling towards the surface
        let sin_i = (1.0 - i.dot(n).powi(2)).max(0.0).sqrt();
        match refract(i, n, eta) {
            Some(t) => {
                prop_assert!(eta * sin_i <= 1.0 + 1e-12, "refracted although η sin θ = {}", eta * sin_i);
                prop_assert!((t.length() - 1.0).abs() < 1e-9);
                let sin_t = t.cross(n).length();
                prop_assert!((sin_t - eta * sin_i).abs() < 1e-9, "sin θ_t {sin_t} vs η sin θ_i {}", eta * sin_i);
                prop_assert!(t.dot(n) <= 1e-12, "the refracted ray does not cross the surface");
            }
            None => prop_assert!(eta * sin_i > 1.0 - 1e-12, "total internal reflection although η sin θ = {}", eta * sin_i),
        }
        let delta = 4.0 * f64::EPSILON;
        let grazing = (delta / i.dot(n).abs()).min(delta.sqrt());
        let straight = (refract(i, n, 1.0).unwrap() - i).length();
        prop_assert!(straight < 1e-12 + grazing, "η = 1 turned the ray by {straight} at cos θ = {}", i.dot(n));
    }

    /// Every point of the ball shows a direction, and each direction (but
    /// straight behind) is seen at one point, which shows it back.
    #[test]
    fn a_probe_shows_each_direction_once(d in unit()) {
        prop_assume!(d.z > -0.999);
        let p = probe_position(d).unwrap();
        prop_assert!(p.length() <= 1.0 + 1e-12);
        let back = probe_direction(p).unwrap();
        prop_assert!((back - d).length() < 1e-9, "{d} seen at {p} shows {back}");
    }

    #[test]
    fn schlick_runs_from_r0_to_one(c in 0.0..1.0f64, eta in 0.2..3.0f64) {
        let r0 = ((1.0 - eta) / (1.0 + eta)).powi(2);
        prop_assert!((schlick(1.0, eta) - r0).abs() < 1e-12);
        prop_assert!((schlick(0.0, eta) - 1.0).abs() < 1e-12);
        prop_assert!(schlick(c, eta) >= r0 - 1e-12 && schlick(c, eta) <= 1.0 + 1e-12);
    }
}

#[test]
fn the_ball_centre_shows_the_camera_and_the_rim_what_is_behind() {
    assert_eq!(probe_direction(DVec2::ZERO), Some(DVec3::Z));
    let rim = probe_direction(DVec2::new(1.0, 0.0)).unwrap();
    assert!((rim - -DVec3::Z).length() < 1e-12);
    assert_eq!(probe_direction(DVec2::new(0.8, 0.8)), None);
}

/// Cube map -> probe -> cube map agrees with the original away from the
/// rim (directions within 135° of the camera), where the ball squeezes
/// everything behind it into a thin ring.
#[test]
fn a_probe_round_trips_to_the_cube_map() {
    let env = cubemap::CubeMap::procedural(64);
    let front = DMat3::IDENTITY;
    let probe = photograph(&env, front, 1024, 0.0);
    let back = cube_from_probe(&probe, front, 64);
    let (mut same, mut total) = (0, 0);
    for f in cubemap::Face::ALL {
        for j in 0..64 {
            for i in 0..64 {
                let d = cubemap::direction(f, (i as f64 + 0.5) / 64.0, (j as f64 + 0.5) / 64.0)
                    .normalize();
                if d.z.acos().to_degrees() > 135.0 {
                    continue;
                }
                total += 1;
                if back.texel(f, i, j) == env.texel(f, i, j) {
                    same += 1;
                }
            }
        }
    }
    assert!(
        same as f64 >= 0.97 * total as f64,
        "{same} of {total} texels survive the round trip"
    );
}

/// Slide 35: the camera shows at each probe's centre; two probes 90°
/// apart, combined, give an environment without it.
#[test]
fn two_probes_remove_the_camera() {
    let env = cubemap::CubeMap::procedural(64);
    let front = DMat3::IDENTITY; // camera at +z
    let side = DMat3::from_rotation_y(std::f64::consts::FRAC_PI_2); // camera at +x
    let (a, b) = (
        photograph(&env, front, 512, 12.0),
        photograph(&env, side, 512, 12.0),
    );
    let single = cube_from_probe(&a, front, 64);
    let combined = combine((&a, front), (&b, side), 64);
    let black = |m: &cubemap::CubeMap| {
        m.face_image(cubemap::Face::PosZ)
            .pixels()
            .filter(|p| p.0 == [0, 0, 0])
            .count()
    };
    assert!(black(&single) > 100, "one probe shows the camera on +z");
    assert_eq!(
        black(&combined),
        0,
        "two probes combined still show the camera"
    );
}

/// A point on the front of the unit ball around `(0, 0, -3)`, seen from
/// the eye, and its outward normal.
fn front_of_ball() -> impl Strategy<Value = (DVec3, DVec3)> {
    (-0.95..0.95f64, -0.95..0.95f64)
        .prop_filter("on the disk", |(x, y)| x * x + y * y < 0.9)
        .prop_map(|(x, y)| {
            let n = DVec3::new(x, y, (1.0 - x * x - y * y).sqrt());
            (DVec3::new(0.0, 0.0, -3.0) + n, n)
        })
        .prop_filter("facing the eye", |(q, n)| n.dot(*q) < -0.05)
}

proptest! {
    /// Through a glass ball: a unit direction; with `eta = 1` the ray goes
    /// straight on; through glass, a ray that enters above (right of) the
    /// ball's centre leaves heading below (left of) the axis, at least as
    /// steeply as it came in: the ball is a lens, and the picture through
    /// it is upside down. (One refraction alone, into endless glass, would
    /// only flatten the ray towards the axis.)
    #[test]
    fn a_glass_ball_is_a_lens((q, n) in front_of_ball()) {
        let centre = DVec3::new(0.0, 0.0, -3.0);
        let i = q.normalize();
        let straight = reflection::through_ball(q, n, centre, 1.0).unwrap();
        prop_assert!((straight - i).length() < 1e-9, "{straight} vs {i}");
        let out = reflection::through_ball(q, n, centre, 1.0 / 1.5).unwrap();
        prop_assert!((out.length() - 1.0).abs() < 1e-9);
        let off_axis = q - centre - i * i.dot(q - centre);
        if off_axis.length() > 0.2 {
            let e = off_axis.normalize();
            prop_assert!(out.dot(e) < -0.8 * i.dot(e), "{out} does not cross the axis: entered along {i}");
        }
    }
}

/// A fragment shader of the mirror four fragments at a time, in the
/// widest build or the baseline's: its colours (or what it keeps) at
/// each of `q`.
fn in_lanes<F: pipeline::LaneShader<3>>(
    shader: &F,
    q: [DVec3; 4],
    baseline: bool,
) -> [Option<F::Output>; 4] {
    #[inline(always)]
    fn lanes<S: fearless_simd::Simd, F: pipeline::LaneShader<3>>(
        simd: S,
        shader: &F,
        q: [DVec3; 4],
    ) -> [Option<F::Output>; 4] {
        use fearless_simd::SimdFrom;
        let axis = |a: fn(DVec3) -> f64| cubemap::lanes::Lane::simd_from(simd, q.map(a));
        shader.lanes(&[axis(|q| q.x), axis(|q| q.y), axis(|q| q.z)])
    }
    let run = || fearless_simd::dispatch!(canvas::widest::level(), simd => lanes(simd, shader, q));
    match baseline {
        true => canvas::widest::baseline(run),
        false => run(),
    }
}

/// The mirror's shader in lanes is its shader a fragment at a time, bit
/// for bit, in both builds, what it keeps, the texel it reads and the
/// unit direction of the heat map: for the mirror (in the lanes) and glass (a
/// fragment at a time), the identity and a turned camera, normals along
/// an axis and tilted, at random eye positions (each an `f32`, as the
/// varyings are) and at the specials: the eye itself (no `w`), zeros of
/// both signs, infinities, NaN, positions whose bounce ties two axes.
#[test]
fn the_mirror_shader_in_lanes_is_the_shader_a_fragment_at_a_time() {
    use pipeline::LaneShader;
    let env = cubemap::CubeMap::procedural(16);
    let f32s = |v: DVec3| DVec3::from_array(v.to_array().map(|c| c as f32 as f64));
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
    };
    let specials = [
        f64::NEG_INFINITY,
        -1.0,
        -0.0,
        0.0,
        1.0,
        f64::INFINITY,
        f64::NAN,
    ];
    let mut positions = Vec::new();
    for x in specials {
        for y in specials {
            for z in specials {
                positions.push(DVec3::new(x, y, z));
            }
        }
    }
    for _ in 0..20_000 {
        positions.push(f32s(DVec3::new(next(), next(), next() - 3.0)));
    }
    let turned = DMat3::from_rotation_y(0.7) * DMat3::from_rotation_x(-0.3);
    let normals = [
        DVec3::Z,
        DVec3::new(0.0, 0.6, 0.8),
        DVec3::new(0.3, -0.4, 0.5).normalize(),
    ];
    for material in [scenes::Material::Mirror, scenes::Material::Glass] {
        for view in [DMat3::IDENTITY, turned] {
            for n_hat in normals {
                let shader = reflection::lanes::KeptBounce {
                    env: &env,
                    view,
                    n_hat,
                    material,
                    eta: 1.0 / 1.5,
                };
                for baseline in [false, true] {
                    for four in positions.chunks_exact(4) {
                        let q = [four[0], four[1], four[2], four[3]];
                        let one = q.map(|q| shader.one(q.to_array().map(|c| c as f32)));
                        let bits = |k: [Option<Option<(DVec3, cubemap::Face)>>; 4]| {
                            k.map(|k| {
                                k.map(|k| k.map(|(d, f)| (d.to_array().map(f64::to_bits), f)))
                            })
                        };
                        assert_eq!(bits(in_lanes(&shader, q, baseline)), bits(one), "{q:?}");
                        // The heat map's unit direction.
                        let looked = reflection::lanes::Looked(shader);
                        let one = q.map(|q| looked.one(q.to_array().map(|c| c as f32)));
                        let f32_bits = |k: [Option<Option<glam::Vec3>>; 4]| {
                            k.map(|k| k.map(|k| k.map(|d| d.to_array().map(f32::to_bits))))
                        };
                        let lanes = f32_bits(in_lanes(&looked, q, baseline));
                        assert_eq!(lanes, f32_bits(one), "{q:?}");
                        // The texel read too, with either filter.
                        for bilinear in [false, true] {
                            let read = reflection::lanes::Bounced {
                                kept: shader,
                                bilinear,
                            };
                            let one = q.map(|q| read.one(q.to_array().map(|c| c as f32)));
                            assert_eq!(in_lanes(&read, q, baseline), one, "{q:?} {bilinear}");
                        }
                    }
                }
            }
        }
    }
}
