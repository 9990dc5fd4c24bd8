//! Slide 24's facts about clipping, as properties of the reference
//! solution (the exercises are judged in `exercises.rs`).

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use clipping::{
    ClipVertex, Plane, Polygon, clip_against, clip_triangle, intersect, signed_distance,
};
use glam::{DMat4, DVec3, DVec4, EulerRot, Mat4, Vec3};
use proptest::prelude::*;
use scenes::perspective;

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 256,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A random camera and a random triangle anywhere around the eye (often
/// behind it), whose two varyings are affine functions of object
/// coordinates.
#[derive(Debug, Clone)]
struct Setup {
    pm: DMat4,
    object: [DVec3; 3],
    functions: [[f64; 4]; 2],
}

fn setup() -> impl Strategy<Value = Setup> {
    let point = (-20.0..20.0f32, -20.0..20.0f32, -20.0..20.0f32);
    (
        [point.clone(), point.clone(), point],
        (20.0..120.0f32, 0.5..2.0f32),
        (-3.2..3.2f32, -3.2..3.2f32, -3.2..3.2f32),
        [
            [-1.0..1.0f64, -1.0..1.0, -1.0..1.0, -1.0..1.0],
            [-1.0..1.0f64, -1.0..1.0, -1.0..1.0, -1.0..1.0],
        ],
    )
        .prop_map(|(corners, (fov, aspect), (rx, ry, rz), functions)| {
            let m = Mat4::from_euler(EulerRot::XYZ, rx, ry, rz);
            Setup {
                pm: (perspective(fov, aspect) * m).as_dmat4(),
                object: corners.map(|(x, y, z)| Vec3::new(x, y, z).as_dvec3()),
                functions,
            }
        })
}

impl Setup {
    fn varying(&self, p: DVec3) -> [f64; 2] {
        self.functions
            .map(|[a, b, c, d]| a * p.x + b * p.y + c * p.z + d)
    }
    fn triangle(&self) -> [ClipVertex<2>; 3] {
        self.object.map(|p| ClipVertex {
            clip: self.pm * p.extend(1.0),
            varyings: self.varying(p),
        })
    }
}

/// The signed distances written out here, so that exercise 2's test
/// judges `intersect` alone.
fn by_hand(plane: Plane, c: DVec4) -> f64 {
    let (coordinate, sign) = match plane {
        Plane::Left => (c.x, 1.0),
        Plane::Right => (c.x, -1.0),
        Plane::Bottom => (c.y, 1.0),
        Plane::Top => (c.y, -1.0),
        Plane::Near => (c.z, 1.0),
        Plane::Far => (c.z, -1.0),
    };
    c.w + sign * coordinate
}

fn distance_to_segment(x: DVec4, a: DVec4, b: DVec4) -> f64 {
    let t = ((x - a).dot(b - a) / (b - a).length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
    (x - (a + t * (b - a))).length()
}

/// Inside all six planes, within `eps` of `scale`, the size of the input
/// triangle's coordinates. (Relative to the new vertex's own size the error
/// can be far larger: a vertex made near the eye from far-away ends keeps
/// their rounding; the fuzz target found one.)
fn inside_all(v: &ClipVertex<2>, eps: f64, scale: f64) -> bool {
    Plane::ALL
        .iter()
        .all(|&p| signed_distance(p, v.clip) >= -eps * scale)
}

proptest! {
    #![proptest_config(config())]

    /// The six planes: positive inside the view volume, zero on its faces.
    #[test]
    fn signed_distances_bound_the_view_volume(x in -2.0..2.0f64, y in -2.0..2.0f64, z in -2.0..2.0f64, w in 0.1..10.0f64) {
        let c = DVec4::new(x * w, y * w, z * w, w);
        let inside = x.abs() <= 1.0 && y.abs() <= 1.0 && z.abs() <= 1.0;
        prop_assert_eq!(Plane::ALL.iter().all(|&p| signed_distance(p, c) >= 0.0), inside);
        prop_assert_eq!(signed_distance(Plane::Right, DVec4::new(w, y, z, w)), 0.0);
        prop_assert_eq!(signed_distance(Plane::Near, DVec4::new(x, y, -w, w)), 0.0);
        prop_assert!((signed_distance(Plane::Top, c) - (w - y * w)).abs() < 1e-12);
    }

    /// Slide 24: a vertex made where an edge crosses a plane lies on the
    /// plane, and its varyings are the object-space affine functions at its
    /// object-space position (clip space is linear in object space, so
    /// linear interpolation there is exact).
    #[test]
    fn new_vertices_carry_the_right_varyings(s in setup()) {
        let t = s.triangle();
        let mut crossings = 0;
        for plane in Plane::ALL {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let (da, db) = (by_hand(plane, a.clip), by_hand(plane, b.clip));
                if !(da > 1e-3 && db < -1e-3) {
                    continue;
                }
                crossings += 1;
                let v = intersect(&a, &b, da, db);
                let scale = a.clip.abs().max_element().max(b.clip.abs().max_element());
                prop_assert!(by_hand(plane, v.clip).abs() <= 1e-12 * scale);
                let h = s.pm.inverse() * v.clip;
                let want = s.varying(h.truncate() / h.w);
                for (got, want) in v.varyings.iter().zip(want) {
                    prop_assert!((got - want).abs() <= 1e-9 * (1.0 + want.abs()), "{got} vs {want}");
                }
            }
        }
        prop_assume!(crossings > 0);
    }

    /// One pass keeps the inside part: every vertex out is inside the plane,
    /// and a pass adds at most one vertex.
    #[test]
    fn one_pass_keeps_the_inside(s in setup(), plane in prop::sample::select(Plane::ALL.to_vec())) {
        let p = Polygon::triangle(s.triangle());
        let out = clip_against(&p, plane);
        prop_assert!(out.len() <= p.len() + 1);
        for v in out.vertices() {
            let scale = v.clip.abs().max_element();
            prop_assert!(signed_distance(plane, v.clip) >= -1e-12 * scale);
        }
        let all_in = p.vertices().iter().all(|v| signed_distance(plane, v.clip) >= 0.0);
        let all_out = p.vertices().iter().all(|v| signed_distance(plane, v.clip) < 0.0);
        if all_in { prop_assert_eq!(out, p); }
        if all_out { prop_assert!(out.is_empty()); }
    }

    /// Clipping the six planes: at most 3 + 6 vertices, all inside the view
    /// volume (within 1e-9 of the input's size), varyings right, w never
    /// negative, no NaN.
    #[test]
    fn clipped_triangles_lie_in_the_view_volume(s in setup()) {
        let scale = s.triangle().iter().map(|v| v.clip.abs().max_element()).fold(0.0, f64::max);
        let out = clip_triangle(s.triangle());
        prop_assert!(out.len() <= 9 && !out.overflowed());
        prop_assert!(out.is_empty() || out.len() >= 3);
        for v in out.vertices() {
            prop_assert!(inside_all(v, 1e-9, scale), "{v:?} is outside");
            prop_assert!(v.clip.w >= 0.0 && v.clip.is_finite() && v.varyings.iter().all(|x| x.is_finite()));
            let h = s.pm.inverse() * v.clip;
            let want = s.varying(h.truncate() / h.w);
            for (got, want) in v.varyings.iter().zip(want) {
                prop_assert!((got - want).abs() <= 1e-8 * (1.0 + want.abs()));
            }
        }
        // The fan covers the polygon with len - 2 triangles.
        prop_assert_eq!(out.fan().count(), out.len().saturating_sub(2));
    }

    /// A triangle wholly inside comes back exactly; one wholly outside a
    /// plane gives nothing.
    #[test]
    fn inside_is_kept_and_outside_is_dropped(x in prop::array::uniform3(-0.9..0.9f64), y in prop::array::uniform3(-0.9..0.9f64), z in prop::array::uniform3(-0.9..0.9f64), w in prop::array::uniform3(0.2..20.0f64), shift in 2.0..5.0f64) {
        let t: [ClipVertex<2>; 3] = std::array::from_fn(|k| ClipVertex {
            clip: DVec4::new(x[k] * w[k], y[k] * w[k], z[k] * w[k], w[k]),
            varyings: [k as f64, 1.0],
        });
        let kept = clip_triangle(t);
        prop_assert_eq!(kept.vertices(), &t[..]);
        let outside = t.map(|v| ClipVertex { clip: v.clip + DVec4::new(shift * v.clip.w, 0.0, 0.0, 0.0), ..v });
        prop_assert!(clip_triangle(outside).is_empty());
    }

    /// Clipping again changes nothing: the polygon is already inside, so a
    /// second pass keeps the same region (up to rounding, it may only add
    /// points on the edges it already has, never move a corner, and it
    /// never runs out of room).
    #[test]
    fn clipping_twice_changes_nothing(s in setup()) {
        let once = clip_triangle(s.triangle());
        let twice = clipping::clip_polygon(&once);
        prop_assert!(!twice.overflowed(), "{} vertices clipped again ran out of room", once.len());
        let scale = once.vertices().iter().map(|v| v.clip.abs().max_element()).fold(1.0, f64::max);
        let on_outline = |p: &Polygon<2>, x: DVec4| {
            let v = p.vertices();
            (0..v.len()).any(|k| distance_to_segment(x, v[k].clip, v[(k + 1) % v.len()].clip) <= 1e-9 * scale)
        };
        for v in twice.vertices() {
            prop_assert!(on_outline(&once, v.clip), "{v:?} is not on the first outline");
        }
        for u in once.vertices() {
            prop_assert!(on_outline(&twice, u.clip), "{u:?} was cut off");
        }
    }

    /// `noperspective` varyings stay linear in window coordinates through
    /// clipping ("Clipping Shader Outputs", GL 4.5 core section 13.5.1): for a triangle wholly in front of the
    /// eye, every vertex of the clipped polygon carries the value that the
    /// triangle's window-linear interpolant has at its window position.
    #[test]
    fn noperspective_varyings_stay_linear_in_window_coordinates(
        corners in prop::array::uniform3((-30.0..30.0f64, -30.0..30.0f64, 0.5..20.0f64)),
        values in prop::array::uniform3((-1.0..1.0f64, -1.0..1.0f64)),
    ) {
        // Clip coordinates of points in front of the eye (w > 0), often
        // outside the sides of the view volume.
        let t: [ClipVertex<2>; 3] = std::array::from_fn(|k| {
            let (x, y, w) = corners[k];
            ClipVertex { clip: DVec4::new(x, y, 0.0, w), varyings: [values[k].0, values[k].1] }
        });
        let ndc = t.map(|v| v.clip.truncate().truncate() / v.clip.w);
        let area = (ndc[1] - ndc[0]).perp_dot(ndc[2] - ndc[0]);
        prop_assume!(area.abs() > 1e-3);
        let out = clipping::clip_triangle_for(t, rational::Interpolation::NoPerspective);
        for v in out.vertices() {
            let p = v.clip.truncate().truncate() / v.clip.w;
            let l = [
                (ndc[2] - ndc[1]).perp_dot(p - ndc[1]) / area,
                (ndc[0] - ndc[2]).perp_dot(p - ndc[2]) / area,
                (ndc[1] - ndc[0]).perp_dot(p - ndc[0]) / area,
            ];
            for j in 0..2 {
                let want = l[0] * t[0].varyings[j] + l[1] * t[1].varyings[j] + l[2] * t[2].varyings[j];
                let size = t.iter().map(|u| u.varyings[j].abs()).fold(1.0, f64::max);
                prop_assert!((v.varyings[j] - want).abs() <= 1e-7 * size, "{v:?}: varying {j} is {} , window-linear {want}", v.varyings[j]);
            }
        }
        prop_assert_eq!(out.len(), clip_triangle(t).len());
    }

    /// Input that is not finite gives nothing, never NaN.
    #[test]
    fn non_finite_input_gives_nothing(s in setup(), bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)], k in 0usize..3, axis in 0usize..4) {
        let mut t = s.triangle();
        t[k].clip[axis] = bad;
        prop_assert!(clip_triangle(t).is_empty());
    }
}

/// A vertex exactly on the plane is its own crossing: kept once, not
/// doubled by a crossing point at `t = 0` (doubled vertices use up the
/// polygon's room and give the rasterizer empty triangles).
#[test]
fn a_vertex_on_the_plane_is_kept_once() {
    let v = |x: f64, y: f64| ClipVertex {
        clip: DVec4::new(x, y, 0.0, 1.0),
        varyings: [x, y],
    };
    let triangle = Polygon::triangle([v(-1.0, 0.0), v(-3.0, 0.0), v(0.0, 1.0)]);
    let out = clip_against(&triangle, Plane::Left);
    let clips: Vec<DVec4> = out.vertices().iter().map(|u| u.clip).collect();
    let crossing = DVec4::new(-1.0, 2.0 / 3.0, 0.0, 1.0);
    assert_eq!(clips.len(), 3, "{clips:?}");
    assert_eq!(clips[0], DVec4::new(-1.0, 0.0, 0.0, 1.0));
    assert!((clips[1] - crossing).length() < 1e-15, "{clips:?}");
    assert_eq!(clips[2], DVec4::new(0.0, 1.0, 0.0, 1.0));
}
