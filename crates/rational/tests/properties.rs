//! The lecture's central claim and its consequences, as properties of the
//! reference solution (the exercises are judged in `exercises.rs`).

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use affine::{interpolant_2d, interpolant_on_triangle, seen_through};
use barycentric::barycentric_2d;
use glam::{DMat4, DVec2, DVec3, Mat4, Vec3};
use proptest::prelude::*;
use rational::{Internal, Interpolation, TriangleVaryings, internal, noperspective, smooth};
use scenes::{Viewport, perspective};

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 256,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// The central claim's cases: 256, or 10⁵ when the environment variable
/// `TEXTURE_MAPPING_SOAK` is set (the soak run).
fn soak_config() -> ProptestConfig {
    let cases = if std::env::var_os("TEXTURE_MAPPING_SOAK").is_some() {
        100_000
    } else {
        256
    };
    ProptestConfig { cases, ..config() }
}

/// A random camera and a random triangle wholly in front of the eye:
/// `P` of any field of view in 20-120° and aspect in 0.5-2, `M` a
/// rotation and a push down the `-z` axis.
#[derive(Debug, Clone)]
struct Setup {
    object: [DVec3; 3],
    values: [f32; 3],
    pm: DMat4,
    viewport: Viewport,
}

fn setup() -> impl Strategy<Value = Setup> {
    let corner = (-1.0..1.0f32, -1.0..1.0f32, -1.0..1.0f32);
    (
        [corner.clone(), corner.clone(), corner],
        [-10.0..10.0f32, -10.0..10.0f32, -10.0..10.0f32],
        (20.0..120.0f32, 0.5..2.0f32),
        (-3.2..3.2f32, -3.2..3.2f32, -3.2..3.2f32),
        2.0..20.0f32,
    )
        .prop_map(|(corners, values, (fov, aspect), (rx, ry, rz), distance)| {
            let object = corners.map(|(x, y, z)| Vec3::new(x, y, z).as_dvec3());
            let m = Mat4::from_translation(Vec3::new(0.0, 0.0, -distance))
                * Mat4::from_euler(glam::EulerRot::XYZ, rx, ry, rz);
            let width = 400;
            let height = (400.0 / aspect).round() as u32;
            let viewport = Viewport { width, height };
            Setup {
                object,
                values,
                pm: (perspective(fov, viewport.aspect()) * m).as_dmat4(),
                viewport,
            }
        })
        .prop_filter("not a sliver", |s| {
            let [p0, p1, p2] = s.object;
            (p1 - p0).cross(p2 - p0).length() > 0.05 * (p1 - p0).length() * (p2 - p0).length()
        })
}

impl Setup {
    fn clip(&self, k: usize) -> glam::DVec4 {
        self.pm * self.object[k].extend(1.0)
    }
    fn window(&self) -> [DVec2; 3] {
        [0, 1, 2].map(|k| {
            let c = self.clip(k);
            self.viewport.window(c.truncate() / c.w).truncate()
        })
    }
    fn w(&self) -> [f64; 3] {
        [0, 1, 2].map(|k| self.clip(k).w)
    }
    /// The window point at window weights `l`.
    fn at(&self, l: [f64; 3]) -> DVec2 {
        let w = self.window();
        l[0] * w[0] + l[1] * w[1] + l[2] * w[2]
    }
    /// The reference: the object-space affine interpolant of the values,
    /// at the point of the triangle seen through the window point `p`.
    fn seen(&self, p: DVec2) -> f64 {
        let q = seen_through(self.pm.inverse(), self.object, self.viewport.ndc(p)).unwrap();
        interpolant_on_triangle(self.object, self.values.map(f64::from))
            .unwrap()
            .eval(q)
    }
    fn w_at(&self, p: DVec2) -> f64 {
        let q = seen_through(self.pm.inverse(), self.object, self.viewport.ndc(p)).unwrap();
        (self.pm * q.extend(1.0)).w
    }
}

/// The internal variables of a vertex, made here rather than by
/// `internal`, so that the tests of `smooth` judge `smooth` alone.
fn by_hand<const N: usize>(v: [f64; N], w: f64) -> Internal<N> {
    Internal {
        v_over_w: v.map(|x| x / w),
        inv_w: 1.0 / w,
    }
}

fn sine_of_smallest_angle(p: [DVec2; 3]) -> f64 {
    (0..3)
        .map(|k| {
            let (a, b) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
            a.perp_dot(b).abs() / (a.length() * b.length())
        })
        .fold(f64::INFINITY, f64::min)
}

fn weights() -> impl Strategy<Value = [f64; 3]> {
    (0.0..1.0f64, 0.0..1.0f64).prop_map(|(a, b)| {
        let (a, b) = if a + b > 1.0 {
            (1.0 - a, 1.0 - b)
        } else {
            (a, b)
        };
        [1.0 - a - b, a, b]
    })
}

proptest! {
    #![proptest_config(soak_config())]

    /// Slides 18-30, the central claim: at every pixel inside the
    /// projected triangle, `(Σ λ v/w) / (Σ λ / w)` equals the interpolant
    /// that is affine in object coordinates, at the point seen through
    /// that pixel. Bound: 2e-6 of the values' size (f32 output).
    #[test]
    fn smooth_equals_the_object_space_interpolant(s in setup(), l in weights()) {
        prop_assume!(s.w().iter().all(|&w| w > 0.1));
        let pixel = s.at(l);
        let window = s.window();
        let lambda = barycentric_2d(window, pixel).expect("not degenerate on screen");
        let vertices = [0, 1, 2].map(|k| by_hand([s.values[k] as f64], s.w()[k]));
        let got = smooth(lambda, &vertices)[0] as f64;
        let want = s.seen(pixel);
        let size = s.values.iter().fold(1f32, |m, v| m.max(v.abs())) as f64;
        prop_assert!((got - want).abs() <= 2e-6 * size, "smooth {got} vs seen {want}");
    }
}

proptest! {
    #![proptest_config(config())]

    /// Slide 22: `v/w` and `1/w` are affine in window coordinates, so their
    /// values at three pixels predict, through `affine`'s interpolant,
    /// their value at any fourth (here, one between the three).
    #[test]
    fn v_over_w_and_inv_w_are_affine_in_window_coordinates(
        s in setup(), la in weights(), lb in weights(), lc in weights(), ld in weights(),
    ) {
        let pts = [s.at(la), s.at(lb), s.at(lc)];
        prop_assume!(sine_of_smallest_angle(pts) > 0.05 && (pts[1] - pts[0]).length() > 1.0);
        let probe = ld[0] * pts[0] + ld[1] * pts[1] + ld[2] * pts[2];
        let at = |p: DVec2| internal([s.seen(p)], s.w_at(p)).unwrap();
        let known = pts.map(at);
        let f_v = interpolant_2d(pts, known.map(|i| i.v_over_w[0])).unwrap();
        let f_inv = interpolant_2d(pts, known.map(|i| i.inv_w)).unwrap();
        let truth = at(probe);
        // The values are f32 varyings: relative 1e-6 of the largest one seen.
        let size = known.iter().map(|i| i.v_over_w[0].abs()).fold(truth.v_over_w[0].abs(), f64::max);
        prop_assert!((f_inv.eval(probe) - truth.inv_w).abs() <= 1e-9 * truth.inv_w, "1/w");
        prop_assert!((f_v.eval(probe) - truth.v_over_w[0]).abs() <= 1e-6 * size.max(1e-3), "v/w");
    }

    /// When every vertex has the same `w`, the two modes agree.
    #[test]
    fn equal_w_makes_the_modes_agree(
        v in prop::array::uniform3(prop::array::uniform2(-10.0..10.0f64)), w in 0.1..50.0f64, l in weights(),
    ) {
        let a = noperspective(l, &v);
        let b = smooth(l, &v.map(|x| by_hand(x, w)));
        for j in 0..2 {
            prop_assert!((a[j] - b[j]).abs() <= 4.0 * f32::EPSILON * 10.0, "{a:?} vs {b:?}");
        }
    }

    /// The affine mode is measurably wrong for a tilted triangle: with `w`
    /// ratios of 3 across it, the error somewhere inside exceeds 5% of the
    /// values' range (so a test would catch the modes swapped).
    #[test]
    fn noperspective_is_wrong_when_w_varies(l in weights(), w0 in 0.5..2.0f64) {
        let v = [[0.0f64], [1.0], [0.0]];
        let w = [w0, 3.0 * w0, w0];
        let wrong = noperspective(l, &v)[0];
        let right = smooth(l, &[0, 1, 2].map(|k| by_hand(v[k], w[k])))[0];
        // The right value: affine in the object-space parameter; here u1 = λ1/w1 / Σ λk/wk.
        let exact = (l[1] / w[1]) / (l[0] / w[0] + l[1] / w[1] + l[2] / w[2]);
        prop_assert!((right as f64 - exact).abs() < 1e-6);
        prop_assert!((wrong as f64 - l[1]).abs() < 1e-6);
        if (0.3..0.7).contains(&l[1]) && l[0] > 0.1 {
            prop_assert!((wrong - right).abs() > 0.05, "noperspective {wrong} vs smooth {right}");
        }
    }

    /// `w <= 0` (or anything not finite) has no internal variables.
    #[test]
    fn w_must_be_positive(v in -10.0..10.0f64, w in -10.0..=0.0f64) {
        prop_assert_eq!(internal([v], w), None);
        prop_assert_eq!(internal([f64::NAN], 1.0), None);
        prop_assert_eq!(internal([v], f64::INFINITY), None);
        prop_assert!(TriangleVaryings::new([[v]; 3], [1.0, w, 1.0]).is_none());
    }

    /// The internal variables are `v/w` and `1/w`, and the triangle's
    /// varyings hand them to `smooth`.
    #[test]
    fn internal_variables_are_v_over_w_and_inv_w(v in prop::array::uniform3(-10.0..10.0f64), w in 0.1..50.0f64, l in weights()) {
        let i = internal(v, w).unwrap();
        prop_assert!((i.inv_w * w - 1.0).abs() < 1e-15);
        for (v_over_w, v) in i.v_over_w.iter().zip(v) {
            prop_assert!((v_over_w * w - v).abs() < 1e-12 * v.abs().max(1.0));
        }
        let t = TriangleVaryings::new([[v[0]], [v[1]], [v[2]]], [w, 2.0 * w, 3.0 * w]).unwrap();
        let expected = smooth(l, &[by_hand([v[0]], w), by_hand([v[1]], 2.0 * w), by_hand([v[2]], 3.0 * w)]);
        prop_assert_eq!(t.at(Interpolation::Smooth, l), expected);
    }
}
