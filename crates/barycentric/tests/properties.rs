//! The facts of slides 12-17 and of `SCENES.md`'s coverage rule, as
//! properties of the reference solution and its rasterizer (the exercises
//! are judged in `exercises.rs`).

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use affine::interpolant_2d;
use barycentric::{
    Fragment, Lane, Lanes, Scissor, barycentric_2d, barycentric_3d, barycentric_functions,
    is_top_left, rasterize, rasterize_lanes, rasterize_scissored,
};
use canvas::Raster;
use glam::{DVec2, DVec3};
use proptest::prelude::*;
use scenes::Viewport;

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 256,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// The watertight properties' cases: 256, or 10⁴ meshes each when the
/// environment variable `TEXTURE_MAPPING_SOAK` is set (the soak run).
fn soak_config() -> ProptestConfig {
    let cases = if std::env::var_os("TEXTURE_MAPPING_SOAK").is_some() {
        10_000
    } else {
        256
    };
    ProptestConfig { cases, ..config() }
}

fn point2(range: f64) -> impl Strategy<Value = DVec2> {
    (-range..range, -range..range).prop_map(|(x, y)| DVec2::new(x, y))
}

fn sine_of_smallest_angle(p: [DVec2; 3]) -> f64 {
    (0..3)
        .map(|k| {
            let (a, b) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
            a.perp_dot(b).abs() / (a.length() * b.length())
        })
        .fold(f64::INFINITY, f64::min)
}

fn triangle2(range: f64) -> impl Strategy<Value = [DVec2; 3]> {
    [point2(range), point2(range), point2(range)]
        .prop_filter("not a sliver", |p| sine_of_smallest_angle(*p) > 0.01)
}

/// Every pixel `rasterize` visits, counted.
fn visits(triangles: &[[DVec2; 3]], vp: Viewport) -> Raster<u32> {
    let mut count = Raster::new(vp.width, vp.height, 0u32);
    for t in triangles {
        rasterize(t.map(|p| p.extend(0.5)), vp, |f: Fragment| {
            count.set(f.i, f.j, count.get(f.i, f.j) + 1);
        });
    }
    count
}

fn centre(i: u32, j: u32) -> DVec2 {
    DVec2::new(i as f64 + 0.5, j as f64 + 0.5)
}

/// SCENES.md's rule, written from its words and independent of the
/// crate's: is the centre `c` inside triangle `t`, a centre exactly on an
/// edge going to the triangle when the edge is a top edge (horizontal,
/// the triangle below it) or a left edge (the triangle on its right)?
/// Exact for vertices on a coarse grid, where `f64` products are exact.
fn owns(t: [DVec2; 3], c: DVec2) -> bool {
    (0..3).all(|k| {
        let (p, q, r) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
        let side = |x: DVec2| (q - p).perp_dot(x - p);
        let (s_c, s_r) = (side(c), side(r));
        if s_c != 0.0 {
            return s_c.signum() == s_r.signum();
        }
        if p.y == q.y {
            r.y < p.y // top edge: the triangle lies below it
        } else {
            let x_on_edge = p.x + (r.y - p.y) * (q.x - p.x) / (q.y - p.y);
            x_on_edge < r.x // left edge: the triangle lies to its right
        }
    })
}

proptest! {
    #![proptest_config(config())]

    /// Slide 13: `λ_k` is 1 at `p_k` and 0 at the other vertices, the
    /// weights sum to 1 everywhere, and each `λ_k` is `affine`'s linear
    /// interpolant of the values `(1, 0, 0)` (rotated).
    #[test]
    fn weights_are_the_interpolants_of_unit_values(t in triangle2(100.0), p in point2(200.0)) {
        let l = barycentric_functions(t).expect("not degenerate");
        for k in 0..3 {
            for (m, &vertex) in t.iter().enumerate() {
                let want = if k == m { 1.0 } else { 0.0 };
                prop_assert!((l[k].eval(vertex) - want).abs() < 1e-9, "λ{k}(p{m})");
            }
            let mut unit = [0.0; 3];
            unit[k] = 1.0;
            let f = interpolant_2d(t, unit).unwrap();
            prop_assert!((f.eval(p) - l[k].eval(p)).abs() < 1e-9, "λ{k} is not the interpolant");
        }
        let w = barycentric_2d(t, p).unwrap();
        prop_assert!((w[0] + w[1] + w[2] - 1.0).abs() < 1e-9);
        let back = w[0] * t[0] + w[1] * t[1] + w[2] * t[2];
        prop_assert!((back - p).length() < 1e-9 * p.length().max(1.0), "Σ λ_k p_k = {back} for {p}");
    }

    #[test]
    fn degenerate_triangles_have_no_weights(
        p in point2(100.0), q in point2(100.0),
        // Not near 0 or 1: there the third point, rounded, is a tiny but honest triangle.
        s in prop_oneof![-2.0..-0.1f64, 0.1..0.9f64, 1.1..2.0f64],
    ) {
        prop_assert_eq!(barycentric_functions([p, q, p + s * (q - p)]), None);
        prop_assert_eq!(barycentric_functions([p, q, DVec2::new(f64::NAN, 0.0)]), None);
    }

    /// Slides 14-17: on a 3D triangle's plane, `p = Σ λ_k p_k`, `Σ λ_k = 1`.
    #[test]
    fn weights_in_3d_rebuild_the_point(
        t in [(-50.0..50.0, -50.0..50.0, -50.0..50.0f64), (-50.0..50.0, -50.0..50.0, -50.0..50.0f64), (-50.0..50.0, -50.0..50.0, -50.0..50.0f64)],
        s in -1.0..2.0f64, r in -1.0..2.0f64,
    ) {
        let t = t.map(|(x, y, z)| DVec3::new(x, y, z));
        let n = (t[1] - t[0]).cross(t[2] - t[0]);
        prop_assume!(n.length() > 1e-2 * (t[1] - t[0]).length() * (t[2] - t[0]).length());
        let p = t[0] + s * (t[1] - t[0]) + r * (t[2] - t[0]);
        let w = barycentric_3d(t, p).expect("not degenerate");
        prop_assert!((w[0] + w[1] + w[2] - 1.0).abs() < 1e-9);
        prop_assert!((w[1] - s).abs() < 1e-9 && (w[2] - r).abs() < 1e-9, "{w:?} vs s = {s}, r = {r}");
        prop_assert_eq!(barycentric_3d([t[0], t[1], t[0] + 2.0 * (t[1] - t[0])], p), None);
    }

    /// The rasterizer visits a centre exactly when all three weights are
    /// non-negative, up to the `2⁻¹⁶` px snapping of the vertices.
    #[test]
    fn visited_iff_all_weights_are_nonnegative(t in triangle2(40.0), shift in point2(8.0)) {
        let t = t.map(|p| p + DVec2::splat(40.0) + shift);
        let vp = Viewport { width: 96, height: 96 };
        let count = visits(&[t], vp);
        let l = barycentric_functions(t).unwrap();
        for j in 0..vp.height {
            for i in 0..vp.width {
                let c = centre(i, j);
                // λ_k / |∇λ_k| is the distance to the edge; snapping moves an edge by < 2⁻¹⁶ px.
                let slack = |k: usize| 2f64.powi(-16) * DVec2::new(l[k].a, l[k].b).length();
                let surely_in = (0..3).all(|k| l[k].eval(c) > slack(k));
                let surely_out = (0..3).any(|k| l[k].eval(c) < -slack(k));
                let n = count.get(i, j);
                prop_assert!(n <= 1, "({i}, {j}) visited {n} times");
                if surely_in { prop_assert_eq!(n, 1, "({}, {}) inside but not visited", i, j); }
                if surely_out { prop_assert_eq!(n, 0, "({}, {}) outside but visited", i, j); }
            }
        }
    }

    /// The scissor test (`glScissor`) keeps exactly the fragments inside
    /// its rectangle, bit for bit as the whole triangle gives them: a
    /// picture drawn in pieces is the picture drawn whole.
    #[test]
    fn scissored_fragments_are_the_whole_triangles_bit_for_bit(
        t in triangle2(60.0),
        (x, y, width, height) in (0u32..100, 0u32..100, 0u32..100, 0u32..100),
    ) {
        let t = t.map(|p| (p + DVec2::splat(48.0)).extend(p.x * 0.003 + 0.5));
        let vp = Viewport { width: 96, height: 96 };
        let mut whole = Vec::new();
        rasterize(t, vp, |f: Fragment| whole.push(f));
        let scissor = Scissor { x, y, width, height };
        let inside = |f: &Fragment| {
            (x..x.saturating_add(width)).contains(&f.i) && (y..y.saturating_add(height)).contains(&f.j)
        };
        let want: Vec<Fragment> = whole.into_iter().filter(inside).collect();
        let mut got = Vec::new();
        rasterize_scissored(t, vp, scissor, |f: Fragment| got.push(f));
        prop_assert_eq!(got, want);
    }

    /// On a coarse grid the edge functions are exact, centres fall on
    /// edges, and ownership is decided by the top-left rule alone.
    #[test]
    fn centres_on_edges_follow_the_top_left_rule(
        t in [(0u32..64, 0u32..64), (0u32..64, 0u32..64), (0u32..64, 0u32..64)],
    ) {
        let t = t.map(|(x, y)| DVec2::new(x as f64 / 2.0, y as f64 / 2.0));
        prop_assume!((t[1] - t[0]).perp_dot(t[2] - t[0]) != 0.0);
        let vp = Viewport { width: 34, height: 34 };
        let count = visits(&[t], vp);
        for j in 0..vp.height {
            for i in 0..vp.width {
                prop_assert_eq!(count.get(i, j) == 1, owns(t, centre(i, j)), "pixel ({}, {}) of {:?}", i, j, t);
            }
        }
    }

    /// No panic and no visit outside the viewport, whatever the input.
    #[test]
    fn hostile_input_never_panics_or_escapes(
        raw in prop::collection::vec(prop_oneof![
            -1e4..1e4f64, Just(f64::NAN), Just(f64::INFINITY), Just(-f64::INFINITY),
            Just(1e30), Just(-1e30), Just(0.0), Just(2f64.powi(40)), Just(-3e12),
        ], 9),
        size in (1u32..40, 1u32..40),
    ) {
        let t = [0, 1, 2].map(|k| DVec3::new(raw[3 * k], raw[3 * k + 1], raw[3 * k + 2]));
        let vp = Viewport { width: size.0, height: size.1 };
        let mut seen = 0usize;
        rasterize(t, vp, |f: Fragment| {
            assert!(f.i < vp.width && f.j < vp.height, "visit outside the viewport: {f:?}");
            seen += 1;
        });
        prop_assert!(seen <= (vp.width * vp.height) as usize);
        let degenerate = [DVec3::new(raw[0], raw[1], 0.0); 3];
        rasterize(degenerate, vp, |f: Fragment| panic!("a point covers {f:?}"));
    }
}

proptest! {
    #![proptest_config(soak_config())]

    /// Watertight: a fan of triangles around a point inside a star-shaped
    /// polygon visits every centre inside the polygon exactly once, and
    /// none outside. Vertices on a half-pixel grid make many spokes pass
    /// exactly through pixel centres. (At least four spokes, each within a
    /// quarter step of its even angle, keep every gap below 180°.)
    #[test]
    fn watertight_fan(
        middle in (20.0..44.0f64, 20.0..44.0f64), n in 4usize..12,
        radii in prop::collection::vec(6.0..19.0f64, 12), jitter in prop::collection::vec(-0.25..0.25f64, 12),
        on_grid in any::<bool>(), flips in prop::collection::vec(any::<bool>(), 12),
    ) {
        let snap = |p: DVec2| if on_grid { (p * 2.0).round() / 2.0 } else { p };
        let c = snap(DVec2::new(middle.0, middle.1));
        let ring: Vec<DVec2> = (0..n)
            .map(|k| {
                let angle = std::f64::consts::TAU * (k as f64 + jitter[k]) / n as f64;
                snap(c + radii[k] * DVec2::from_angle(angle))
            })
            .collect();
        let triangles: Vec<[DVec2; 3]> = (0..n)
            .map(|k| if flips[k] { [c, ring[(k + 1) % n], ring[k]] } else { [c, ring[k], ring[(k + 1) % n]] })
            .collect();
        let vp = Viewport { width: 64, height: 64 };
        let count = visits(&triangles, vp);
        check_region(&count, |p| crossing_number(&ring, p))?;
    }

    /// Watertight: a jittered grid over a rectangle, each cell split along
    /// a random diagonal, visits every centre inside the rectangle exactly
    /// once and none outside.
    #[test]
    fn watertight_grid(
        cells in (1usize..8, 1usize..8), size in 2.0..9.0f64, origin in (0.0..4.0f64, 0.0..4.0f64),
        jitter in prop::collection::vec((-0.25..0.25f64, -0.25..0.25f64), 81),
        diagonals in prop::collection::vec(any::<bool>(), 64), on_grid in any::<bool>(),
    ) {
        let (nx, ny) = cells;
        let snap = |p: DVec2| if on_grid { (p * 2.0).round() / 2.0 } else { p };
        let corner = |a: usize, b: usize| {
            let (jx, jy) = jitter[a * 9 + b];
            let jx = if a == 0 || a == nx { 0.0 } else { jx };
            let jy = if b == 0 || b == ny { 0.0 } else { jy };
            snap(DVec2::new(origin.0 + size * (a as f64 + jx), origin.1 + size * (b as f64 + jy)))
        };
        let mut triangles = Vec::new();
        for a in 0..nx {
            for b in 0..ny {
                let (p00, p10, p11, p01) = (corner(a, b), corner(a + 1, b), corner(a + 1, b + 1), corner(a, b + 1));
                if diagonals[a * 8 + b] {
                    triangles.push([p00, p10, p11]);
                    triangles.push([p11, p01, p00]);
                } else {
                    triangles.push([p00, p10, p01]);
                    triangles.push([p10, p11, p01]);
                }
            }
        }
        let (lo, hi) = (corner(0, 0), corner(nx, ny));
        let vp = Viewport { width: 80, height: 80 };
        let count = visits(&triangles, vp);
        check_region(&count, |p| {
            let d = (p - lo).min(hi - p).min_element();
            if d > SNAP_SLACK { Some(true) } else if d < -SNAP_SLACK { Some(false) } else { None }
        })?;
    }
}

/// Inside a region (`Some(true)`) a centre is visited once, outside
/// (`Some(false)`) never, on its boundary (`None`) at most once.
fn check_region(
    count: &Raster<u32>,
    inside: impl Fn(DVec2) -> Option<bool>,
) -> Result<(), TestCaseError> {
    for j in 0..count.height() {
        for i in 0..count.width() {
            let n = count.get(i, j);
            let expected = match inside(centre(i, j)) {
                Some(true) => n == 1,
                Some(false) => n == 0,
                None => n <= 1,
            };
            prop_assert!(expected, "pixel ({}, {}) visited {} times", i, j, n);
        }
    }
    Ok(())
}

/// Centres closer than this to a region's outline may go either way: the
/// rasterizer snaps vertices to `2⁻¹⁶` px, which moves an edge by up to
/// `2⁻¹⁶·√2 / 2` px. (Inside the region, shared edges are exact: no slack.)
const SNAP_SLACK: f64 = 1.0 / 32768.0;

/// Point in polygon by the crossing number; `None` within [`SNAP_SLACK`] of an edge.
fn crossing_number(ring: &[DVec2], p: DVec2) -> Option<bool> {
    let mut inside = false;
    for k in 0..ring.len() {
        let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
        let along = (b - a).dot(p - a) / (b - a).length_squared();
        let closest = a + along.clamp(0.0, 1.0) * (b - a);
        if (p - closest).length() < SNAP_SLACK {
            return None;
        }
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            inside = !inside;
        }
    }
    Some(inside)
}

#[test]
fn top_and_left_edges_by_hand() {
    let v = |x: f64, y: f64| DVec2::new(x, y);
    // Counter-clockwise (0,0) (4,0) (0,4): bottom, hypotenuse (right), left.
    assert!(!is_top_left(v(0.0, 0.0), v(4.0, 0.0)), "bottom edge");
    assert!(!is_top_left(v(4.0, 0.0), v(0.0, 4.0)), "right edge");
    assert!(is_top_left(v(0.0, 4.0), v(0.0, 0.0)), "left edge");
    // Counter-clockwise (0,0) (4,4) (0,4): its top edge runs right to left.
    assert!(is_top_left(v(4.0, 4.0), v(0.0, 4.0)), "top edge");
}

/// The rasterizer's lanes are its pixels a pixel at a time, in the same
/// order, with the same weights and depths to the bit, scissor included.
#[test]
fn lanes_are_the_scalar_pixels_in_order() {
    let vp = Viewport {
        width: 37,
        height: 23,
    };
    let window = [
        DVec3::new(-3.2, 1.7, 0.1),
        DVec3::new(41.9, 5.3, 0.9),
        DVec3::new(13.6, 30.1, 0.4),
    ];
    let scissor = Scissor {
        x: 5,
        y: 2,
        width: 21,
        height: 15,
    };
    let mut scalar = Vec::new();
    rasterize_scissored(window, vp, scissor, |f: Fragment| scalar.push(f));
    // In every build the processor runs, and the baseline.
    for level in [
        fearless_simd::Level::new(),
        fearless_simd::Level::baseline(),
    ] {
        let mut laned = Vec::new();
        fearless_simd::dispatch!(level, simd => rasterize_lanes(simd, window, vp, scissor, |q: &Lanes<_>| {
            let [l0, l1, l2] = q.weights.map(|w: Lane<_>| *w);
            let pixels = (0..q.count).map(|n| Fragment {
                i: q.i + n as u32,
                j: q.j,
                weights: [l0[n], l1[n], l2[n]],
                z_w: q.z_w[n],
            });
            laned.extend(pixels);
        }));
        assert!(!scalar.is_empty());
        assert_eq!(scalar, laned, "{level:?}");
    }
}
