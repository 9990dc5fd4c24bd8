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
