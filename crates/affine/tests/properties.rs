//! The facts of slides 10-17, as properties of the reference solution
//! (the exercises are judged in `exercises.rs`).

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use affine::{
    AffineFunction2, AffineFunction3, eval_row, interpolant_2d, interpolant_3d,
    interpolant_on_triangle,
};
use glam::{DVec2, DVec3};
use proptest::prelude::*;

fn coord() -> impl Strategy<Value = f64> {
    -100.0..100.0f64
}

fn point2() -> impl Strategy<Value = DVec2> {
    (coord(), coord()).prop_map(|(x, y)| DVec2::new(x, y))
}

fn point3() -> impl Strategy<Value = DVec3> {
    (coord(), coord(), coord()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn value() -> impl Strategy<Value = f64> {
    -10.0..10.0f64
}

/// The sine of the smallest angle of a triangle.
fn min_sine(p: [DVec3; 3]) -> f64 {
    (0..3)
        .map(|k| {
            let (a, b) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
            a.cross(b).length() / (a.length() * b.length())
        })
        .fold(f64::INFINITY, f64::min)
}

/// A triangle no thinner than a 0.5° sliver: its interpolant is well conditioned.
fn triangle2() -> impl Strategy<Value = [DVec2; 3]> {
    [point2(), point2(), point2()].prop_filter("not a sliver", |p| {
        min_sine(p.map(|q| q.extend(0.0))) > 0.01
    })
}

fn triangle3() -> impl Strategy<Value = [DVec3; 3]> {
    [point3(), point3(), point3()].prop_filter("not a sliver", |p| min_sine(*p) > 0.01)
}

/// Rounding bound for a value assembled from terms of size `scale`:
/// a few units in the last place of `scale`, times the condition number
/// `1 / sin` of a triangle no thinner than the strategies allow.
fn tol(scale: f64) -> f64 {
    1e-11 * scale.max(1.0)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    /// Slide 13: the linear interpolant takes the three given values.
    #[test]
    fn interpolant_reproduces_its_values(p in triangle2(), v in [value(), value(), value()]) {
        let f = interpolant_2d(p, v).expect("a triangle that is not a sliver has an interpolant");
        for k in 0..3 {
            prop_assert!((f.eval(p[k]) - v[k]).abs() <= tol(100.0), "vertex {k}: {} vs {}", f.eval(p[k]), v[k]);
        }
    }

    /// Slide 13: three collinear points fix no affine function.
    #[test]
    fn collinear_points_have_no_interpolant(
        p0 in point2(), p1 in point2(), v in [value(), value(), value()],
        // Not near 0 or 1: there the third point, rounded, is a tiny but honest triangle.
        t in prop_oneof![-3.0..-0.1f64, 0.1..0.9f64, 1.1..3.0f64],
    ) {
        let p2 = p0 + t * (p1 - p0);
        prop_assert_eq!(interpolant_2d([p0, p1, p2], v), None);
        prop_assert_eq!(interpolant_2d([p0, p0, p1], v), None);
    }

    /// Slide 12: stepping `v(x + 1, y) = v(x, y) + a` along a row agrees
    /// with plugging in. Each step rounds once, so after `k` steps the two
    /// differ by at most about `k` half-ulps of the row's largest term.
    #[test]
    fn incremental_evaluation_agrees_with_plugging_in(
        a in -10.0..10.0f64, b in -10.0..10.0f64, c in -1e3..1e3f64,
        start in point2(), n in 1usize..1024,
    ) {
        let f = AffineFunction2 { a, b, c };
        let mut row = vec![f64::NAN; n];
        eval_row(&f, start, &mut row);
        let size = a.abs() * (start.x.abs() + n as f64) + b.abs() * start.y.abs() + c.abs();
        for (k, &v) in row.iter().enumerate() {
            let plugged = f.eval(start + DVec2::new(k as f64, 0.0));
            let bound = (k as f64 + 4.0) * f64::EPSILON * size;
            prop_assert!((v - plugged).abs() <= bound, "k = {k}: {v} vs {plugged} (bound {bound:e})");
        }
    }

    /// Slide 14: four values at a tetrahedron's corners fix `a, b, c, d`.
    #[test]
    fn tetrahedron_interpolant_reproduces_its_values(
        t in triangle3(), apex in point3(), v in [value(), value(), value(), value()],
    ) {
        let p = [t[0], t[1], t[2], apex];
        let n = (t[1] - t[0]).cross(t[2] - t[0]).normalize();
        prop_assume!(n.dot(apex - t[0]).abs() > 1.0); // well off the plane
        let f = interpolant_3d(p, v).expect("a tetrahedron that is not flat");
        for k in 0..4 {
            prop_assert!((f.eval(p[k]) - v[k]).abs() <= tol(1e3), "vertex {k}");
        }
    }

    /// Slide 14: four coplanar points fix no 3D affine function.
    #[test]
    fn coplanar_points_have_no_interpolant(t in triangle3(), s in -2.0..2.0f64, r in -2.0..2.0f64, v in [value(), value(), value(), value()]) {
        // Away from the vertices, where the rounded fourth point is a tiny but honest tetrahedron.
        prop_assume!([s, r, 1.0 - s - r].iter().all(|x| x.abs() > 0.1) && (s - 1.0).abs() > 0.1 && (r - 1.0).abs() > 0.1);
        let inside = t[0] + s * (t[1] - t[0]) + r * (t[2] - t[0]);
        prop_assert_eq!(interpolant_3d([t[0], t[1], t[2], inside], v), None);
    }

    /// Slide 15: every affine function of `(x, y, z)` that takes the three
    /// values at the triangle's corners agrees with the interpolant on the
    /// triangle's plane, whatever it does off the plane.
    #[test]
    fn all_matching_functions_agree_on_the_plane(
        t in triangle3(), v in [value(), value(), value()],
        apex in point3(), v_apex in -1e3..1e3f64,
        s in -1.0..2.0f64, r in -1.0..2.0f64,
    ) {
        let n = (t[1] - t[0]).cross(t[2] - t[0]).normalize();
        prop_assume!(n.dot(apex - t[0]).abs() > 1.0);
        let canonical = interpolant_on_triangle(t, v).expect("not collinear");
        let other = interpolant_3d([t[0], t[1], t[2], apex], [v[0], v[1], v[2], v_apex]).expect("not flat");
        let on_plane = t[0] + s * (t[1] - t[0]) + r * (t[2] - t[0]);
        let (x, y) = (canonical.eval(on_plane), other.eval(on_plane));
        prop_assert!((x - y).abs() <= tol(1e5), "{x} vs {y}");
        // ... and the canonical one is the one that does not change along the normal.
        prop_assert!(canonical.gradient().dot(n).abs() <= 1e-9 * canonical.gradient().length().max(1.0));
    }

    /// Slide 16: the object coordinate `x_o` is itself affine in
    /// `(x_o, y_o, z_o)`, with `a = 1` and `b = c = d = 0`.
    #[test]
    fn x_is_affine_in_x_y_z(t in triangle3(), apex in point3()) {
        let n = (t[1] - t[0]).cross(t[2] - t[0]).normalize();
        prop_assume!(n.dot(apex - t[0]).abs() > 1.0);
        let p = [t[0], t[1], t[2], apex];
        let f = interpolant_3d(p, p.map(|q| q.x)).expect("not flat");
        let expected = AffineFunction3 { a: 1.0, b: 0.0, c: 0.0, d: 0.0 };
        for (got, want) in [f.a, f.b, f.c, f.d].iter().zip([expected.a, expected.b, expected.c, expected.d]) {
            prop_assert!((got - want).abs() <= 1e-9, "{f:?}");
        }
    }

    /// Degenerate input gives `None`, never NaN and never a panic.
    #[test]
    fn never_return_nan(
        p in [point2(), point2(), point2()], q in [point3(), point3(), point3(), point3()],
        bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(-f64::INFINITY), Just(1e300)],
        which in 0usize..3,
    ) {
        let mut p = p;
        p[which].x = bad;
        if let Some(f) = interpolant_2d(p, [1.0, 2.0, 3.0]) {
            prop_assert!(f.a.is_finite() && f.b.is_finite() && f.c.is_finite());
        }
        prop_assert_eq!(interpolant_2d([p[0], p[1], p[2]], [bad, 0.0, 0.0]).filter(|f| !f.c.is_finite()), None);
        let mut q = q;
        q[which].z = bad;
        if let Some(f) = interpolant_3d(q, [1.0, 2.0, 3.0, 4.0]) {
            prop_assert!([f.a, f.b, f.c, f.d].iter().all(|x| x.is_finite()));
        }
        prop_assert_eq!(interpolant_on_triangle([q[0], q[1], q[2]], [0.0, 0.0, 0.0]).filter(|f| !f.d.is_finite()), None);
    }
}

/// The edge function is zero on its edge, positive on the left, and
/// reversing the edge negates it exactly.
#[test]
fn edge_function_vanishes_on_its_edge_and_flips_sign_exactly() {
    let (p, q) = (DVec2::new(108.25, 30.5), DVec2::new(401.75, 300.0));
    let e = AffineFunction2::edge(p, q);
    assert_eq!(e.eval(p), 0.0);
    assert_eq!(e.eval(q), 0.0);
    let left = DVec2::new(0.0, 500.0);
    assert!(e.eval(left) > 0.0);
    let back = AffineFunction2::edge(q, p);
    for x in [0.5, 17.5, 333.5] {
        let c = DVec2::new(x, x * 0.7 + 0.5);
        assert_eq!(back.eval(c), -e.eval(c));
    }
}
