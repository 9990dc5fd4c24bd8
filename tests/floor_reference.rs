//! The floor's correct panel held against a reference written here from
//! SCENES.md alone: the ray from the eye through each pixel centre, turned
//! into world space, met with the plane `y = -1` in f64.

use canvas::uv_rgb16;
use glam::Vec2;
use scenes::Floor;
use scenes::Interpolation;
use scenes::comparison::Render;

/// What pixel `(i, j)` of the floor's correct panel shows: `Some(uv)` where
/// the ray through its centre meets the floor between the near and far
/// planes, and the distance in pixels from the centre to the nearest
/// outline of that region (for ties).
fn ray_plane(f: &Floor, i: u32, j: u32) -> Option<(f64, f64)> {
    let (w, h) = (f.width as f64, f.height as f64);
    let t = ((f.fov_deg as f64).to_radians() / 2.0).tan();
    let xn = 2.0 * (i as f64 + 0.5) / w - 1.0;
    let yn = 2.0 * (j as f64 + 0.5) / h - 1.0;
    let eye = [xn * t * w / h, yn * t, -1.0]; // the ray, in eye space, at z_e = -1
    // World = V⁻¹ eye with V = rotation_x(pitch): rotate by -pitch about x.
    let (s, c) = (f.pitch_deg as f64).to_radians().sin_cos();
    let world = [eye[0], c * eye[1] + s * eye[2], -s * eye[1] + c * eye[2]];
    if world[1] >= 0.0 {
        return None; // at or above the horizon
    }
    let k = -1.0 / world[1]; // the eye is at the origin, the floor at y = -1
    let (x, z) = (k * world[0], k * world[2]);
    let depth = k; // -z_e of the hit, since the ray has z_e = -1 per unit k
    let e = f.extent as f64;
    let inside = x.abs() <= e && z.abs() <= e && (0.1..=100.0).contains(&depth);
    inside.then(|| ((x + e) / (2.0 * e), (e - z) / (2.0 * e)))
}

fn check(render: Render, name: &str) {
    let sweep = [
        Floor::default(),
        Floor {
            width: 333,
            height: 217,
            pitch_deg: 35.0,
            fov_deg: 75.0,
            ..Floor::default()
        },
        Floor {
            width: 200,
            height: 300,
            pitch_deg: -10.0,
            fov_deg: 150.0,
            extent: 20.0,
            checks: 20,
        },
        Floor {
            width: 257,
            height: 129,
            pitch_deg: 80.0,
            fov_deg: 20.0,
            ..Floor::default()
        },
        Floor {
            width: 300,
            height: 200,
            pitch_deg: 5.0,
            fov_deg: 100.0,
            extent: 200.0,
            checks: 400,
        },
    ];
    for f in sweep {
        let uv = render(&f.scene(), Interpolation::Smooth).unwrap();
        let (mut max_units, mut coverage, mut covered) = (0i32, 0, 0);
        for j in 0..f.height {
            for i in 0..f.width {
                match (uv.get(i, j), ray_plane(&f, i, j)) {
                    (Some(got), Some((u, v))) => {
                        covered += 1;
                        let (got, want) = (uv_rgb16(got), uv_rgb16(Vec2::new(u as f32, v as f32)));
                        for c in 0..2 {
                            max_units = max_units.max((got[c] as i32 - want[c] as i32).abs());
                        }
                    }
                    (None, None) => {}
                    _ => coverage += 1,
                }
            }
        }
        eprintln!(
            "{name} {f:?}: {covered} covered, max {max_units}/65535, {coverage} coverage mismatches"
        );
        assert!(covered > 1000, "{name} {f:?}: only {covered} pixels");
        assert!(
            max_units <= 2,
            "{name} {f:?}: uv differs by {max_units}/65535 (bound 2)"
        );
        // Mismatches only where the floor's outline (its far edge, the far
        // plane) grazes a pixel centre: at most one pixel in a thousand.
        assert!(
            coverage * 1000 <= covered,
            "{name} {f:?}: {coverage} coverage mismatches"
        );
    }
}

#[test]
fn the_clipped_floor_is_the_ray_plane_intersection() {
    check(clipping::demo::render, "clipping");
}

#[test]
fn the_pipelines_floor_is_the_ray_plane_intersection() {
    check(pipeline::demo::render, "pipeline");
}
