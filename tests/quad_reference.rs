//! The quad's correct panel held against a reference written here, from
//! nothing but SCENES.md: a ray from the eye through each pixel centre,
//! met with the quad's plane in eye space, in f64.

use affine::demo::render;
use canvas::uv_rgb16;
use glam::Vec2;
use scenes::Interpolation;
use scenes::Quad;

#[path = "reference/sweep.rs"]
mod sweep;

/// What SCENES.md says pixel `(i, j)` of the quad's correct panel shows:
/// `Some(uv)` where the ray through its centre meets the quad.
fn ray_plane(q: &Quad, i: u32, j: u32) -> Option<(f64, f64)> {
    let (w, h) = (q.width as f64, q.height as f64);
    let half = (q.fov_deg as f64).to_radians() / 2.0;
    let t = half.tan();
    // The ray through the pixel centre, in eye coordinates.
    let xn = 2.0 * (i as f64 + 0.5) / w - 1.0;
    let yn = 2.0 * (j as f64 + 0.5) / h - 1.0;
    let d = [xn * t * w / h, yn * t, -1.0];
    // The quad: centre (0, 0, -distance), axes R (1,0,0) and R (0,1,0),
    // normal R (0,0,1), with R the rotation by -tilt about x.
    let (s, c) = (q.tilt_deg as f64).to_radians().sin_cos();
    let centre = [0.0, 0.0, -(q.distance as f64)];
    let x_axis = [1.0, 0.0, 0.0];
    let y_axis = [0.0, c, -s];
    let normal = [0.0, s, c];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let along = dot(normal, d);
    if along == 0.0 {
        return None;
    }
    let k = dot(normal, centre) / along;
    let hit = [
        k * d[0] - centre[0],
        k * d[1] - centre[1],
        k * d[2] - centre[2],
    ];
    let (x, y) = (dot(hit, x_axis), dot(hit, y_axis));
    (k > 0.0 && x.abs() <= 1.0 && y.abs() <= 1.0).then(|| ((x + 1.0) / 2.0, (y + 1.0) / 2.0))
}

#[test]
fn the_correct_panel_is_the_ray_plane_intersection() {
    let sweep = sweep::quads();
    for q in sweep {
        let uv = render(&q.scene(), Interpolation::Smooth).unwrap();
        let (mut max_units, mut coverage_mismatch, mut covered) = (0i32, 0, 0);
        for j in 0..q.height {
            for i in 0..q.width {
                match (uv.get(i, j), ray_plane(&q, i, j)) {
                    (Some(got), Some((u, v))) => {
                        covered += 1;
                        let want = uv_rgb16(Vec2::new(u as f32, v as f32));
                        let got = uv_rgb16(got);
                        for c in 0..2 {
                            max_units = max_units.max((got[c] as i32 - want[c] as i32).abs());
                        }
                    }
                    (None, None) => {}
                    _ => coverage_mismatch += 1,
                }
            }
        }
        eprintln!(
            "{q:?}: {covered} covered, max {max_units}/65535, {coverage_mismatch} coverage mismatches"
        );
        assert!(covered > 500, "{q:?}: only {covered} pixels");
        assert!(
            max_units <= 1,
            "{q:?}: uv differs by {max_units}/65535 (bound 1)"
        );
        // Coverage may differ only where a pixel centre grazes the quad's
        // outline, far fewer than one pixel in a thousand.
        assert!(
            coverage_mismatch * 1000 <= covered,
            "{q:?}: {coverage_mismatch} coverage mismatches"
        );
    }
}

#[test]
fn at_tilt_zero_the_affine_panel_equals_the_correct_panel() {
    for q in [
        Quad {
            tilt_deg: 0.0,
            ..Quad::default()
        },
        Quad {
            width: 333,
            height: 217,
            tilt_deg: 0.0,
            fov_deg: 90.0,
            distance: 2.0,
            checks: 3,
        },
    ] {
        let scene = q.scene();
        assert_eq!(
            render(&scene, Interpolation::NoPerspective).unwrap(),
            render(&scene, Interpolation::Smooth).unwrap(),
            "{q:?}"
        );
    }
}
