//! The `mirror` scene's correct panel held against a ray traced here:
//! the ray through each pixel centre meets the quad at `q`, and the
//! environment is looked up in the direction SCENES.md names.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use canvas::BACKGROUND;
use cubemap::CubeMap;
use glam::DVec3;
use reflection::demo::LiveMirror;
use scenes::Interpolation;
use scenes::Material;
use scenes::Quad;

/// The `mirror` scene of `quad` in `env`, made of `material`.
fn mirror<'a>(quad: &'a Quad, env: &'a CubeMap, material: Material, eta: f64) -> LiveMirror<'a> {
    LiveMirror {
        quad,
        env,
        material,
        eta,
    }
}

fn traced(
    quad: &Quad,
    env: &CubeMap,
    material: Material,
    eta: f64,
    i: u32,
    j: u32,
) -> Option<[u8; 3]> {
    let (w, h) = (quad.width as f64, quad.height as f64);
    let t = ((quad.fov_deg as f64).to_radians() / 2.0).tan();
    let d = DVec3::new(
        (2.0 * (i as f64 + 0.5) / w - 1.0) * t * w / h,
        (2.0 * (j as f64 + 0.5) / h - 1.0) * t,
        -1.0,
    );
    let (s, c) = (quad.tilt_deg as f64).to_radians().sin_cos();
    let (centre, n) = (
        DVec3::new(0.0, 0.0, -(quad.distance as f64)),
        DVec3::new(0.0, s, c),
    );
    let k = n.dot(centre) / n.dot(d);
    let q = k * d;
    let local = q - centre;
    let (x, y) = (local.x, local.dot(DVec3::new(0.0, c, -s)));
    if k <= 0.0 || x.abs() > 1.0 || y.abs() > 1.0 {
        return None;
    }
    let w = (-q).normalize();
    let b = 2.0 * w.dot(n) * n - w;
    let dir = match material {
        Material::Mirror => b,
        Material::Glass => {
            let i = -w;
            let cos = n.dot(i);
            let kk = 1.0 - eta * eta * (1.0 - cos * cos);
            if kk < 0.0 {
                b
            } else {
                eta * i - (eta * cos + kk.sqrt()) * n
            }
        }
    };
    env.sample_nearest(dir)
}

/// A cube map this crate did not draw: six 37 x 37 faces of scrambled texels.
fn scrambled() -> CubeMap {
    let face = |f: u32| {
        image::RgbImage::from_fn(37, 37, |i, j| {
            let h = (i.wrapping_mul(2654435761) ^ j.wrapping_mul(40503) ^ f.wrapping_mul(97))
                .rotate_left(11);
            image::Rgb([h as u8, (h >> 8) as u8, (h >> 16) as u8])
        })
    };
    CubeMap::new([face(0), face(1), face(2), face(3), face(4), face(5)]).unwrap()
}

#[test]
fn the_correct_panel_is_the_traced_ray_in_a_map_not_made_here() {
    let env = scrambled();
    for (quad, material, eta) in [
        (
            Quad {
                width: 300,
                height: 200,
                tilt_deg: 40.0,
                ..Quad::default()
            },
            Material::Mirror,
            1.0,
        ),
        (
            Quad {
                width: 200,
                height: 300,
                tilt_deg: -60.0,
                fov_deg: 90.0,
                ..Quad::default()
            },
            Material::Glass,
            0.8,
        ),
    ] {
        let panel =
            reflection::demo::render(&mirror(&quad, &env, material, eta), Interpolation::Smooth)
                .unwrap();
        let (mut differ, mut covered) = (0, 0);
        for j in 0..quad.height {
            for i in 0..quad.width {
                if let Some(want) = traced(&quad, &env, material, eta, i, j) {
                    covered += 1;
                    differ += usize::from(panel.get(i, j) != want);
                }
            }
        }
        assert!(
            covered > 1000 && differ * 200 <= covered,
            "{quad:?}: {differ} of {covered} differ"
        );
    }
}

#[test]
fn the_correct_panel_is_the_traced_ray() {
    let env = CubeMap::procedural(64);
    for (quad, material, eta) in [
        (Quad::default(), Material::Mirror, 0.6667),
        (
            Quad {
                width: 333,
                height: 217,
                tilt_deg: -35.0,
                fov_deg: 75.0,
                ..Quad::default()
            },
            Material::Glass,
            0.6667,
        ),
        (
            Quad {
                width: 200,
                height: 300,
                tilt_deg: 70.0,
                fov_deg: 40.0,
                distance: 2.5,
                checks: 8,
            },
            Material::Glass,
            1.5,
        ),
        (
            Quad {
                width: 256,
                height: 256,
                tilt_deg: 20.0,
                ..Quad::default()
            },
            Material::Mirror,
            1.0,
        ),
    ] {
        let panel =
            reflection::demo::render(&mirror(&quad, &env, material, eta), Interpolation::Smooth)
                .unwrap();
        let (mut differ, mut covered) = (0, 0);
        for j in 0..quad.height {
            for i in 0..quad.width {
                let got = panel.get(i, j);
                match traced(&quad, &env, material, eta, i, j) {
                    Some(want) => {
                        covered += 1;
                        if got != want {
                            differ += 1;
                        }
                    }
                    None if got == BACKGROUND => {}
                    None => differ += 1,
                }
            }
        }
        assert!(covered > 1000, "{quad:?}");
        // Only where a ray grazes a texel boundary or the quad's outline.
        assert!(
            differ * 200 <= covered,
            "{quad:?} {material:?}: {differ} of {covered} pixels differ from the traced ray"
        );
    }
}

/// The affine panel is canonical too: `q` blended with the window
/// barycentric weights of whichever triangle covers the pixel.
#[test]
fn the_affine_panel_blends_q_in_window_coordinates() {
    let env = CubeMap::procedural(64);
    let quad = Quad {
        width: 300,
        height: 240,
        tilt_deg: 50.0,
        fov_deg: 70.0,
        ..Quad::default()
    };
    let scene = quad.scene();
    let m = scene.model_view.as_dmat4();
    let (s, c) = (quad.tilt_deg as f64).to_radians().sin_cos();
    let n = DVec3::new(0.0, s, c);
    let panel = reflection::demo::render(
        &mirror(&quad, &env, Material::Mirror, 1.0),
        Interpolation::NoPerspective,
    )
    .unwrap();
    let (mut differ, mut covered) = (0, 0);
    for j in 0..quad.height {
        for i in 0..quad.width {
            let p = glam::DVec2::new(i as f64 + 0.5, j as f64 + 0.5);
            let mut want = None;
            for &tri in &scene.triangles {
                let window = scene
                    .project_unclipped(tri)
                    .unwrap()
                    .map(|v| v.window.truncate());
                let l = barycentric::barycentric_2d(window, p).unwrap();
                if l.iter().all(|&x| x >= 0.0) {
                    let q: DVec3 = (0..3)
                        .map(|k| l[k] * m.transform_point3(scene.positions[tri[k]].as_dvec3()))
                        .sum();
                    let w = (-q).normalize();
                    want = env.sample_nearest(2.0 * w.dot(n) * n - w);
                }
            }
            match want {
                Some(want) => {
                    covered += 1;
                    if panel.get(i, j) != want {
                        differ += 1;
                    }
                }
                None if panel.get(i, j) == BACKGROUND => {}
                None => differ += 1,
            }
        }
    }
    assert!(covered > 1000);
    assert!(
        differ * 200 <= covered,
        "{differ} of {covered} pixels differ"
    );
}

/// Slide 42 with a camera that is not the world's: the camera turned by
/// `V` (world to eye) sees the quad where the `mirror` scene has it in eye
/// space, in a world that is turned. Traced here in *world* space (the
/// ray, the quad, its normal and the bounce all taken through `V⁻¹`
/// first, so no shader's frame change is involved), the mirror must show
/// what the pipeline draws with the direction turned back by `V⁻¹`.
#[test]
fn a_turned_camera_sees_the_world_in_the_mirror() {
    use glam::DMat3;
    let env = scrambled();
    let quad = Quad {
        width: 240,
        height: 200,
        tilt_deg: 35.0,
        ..Quad::default()
    };
    for view in [
        DMat3::from_rotation_y(0.7),
        DMat3::from_rotation_x(-0.4) * DMat3::from_rotation_y(-1.1),
    ] {
        let eye_to_world = view.transpose();
        let panel =
            reflection::demo::render_viewed(&mirror(&quad, &env, Material::Mirror, 1.0), view)
                .unwrap();
        let unturned = reflection::demo::render(
            &mirror(&quad, &env, Material::Mirror, 1.0),
            Interpolation::Smooth,
        )
        .unwrap();
        let (w, h) = (quad.width as f64, quad.height as f64);
        let t = ((quad.fov_deg as f64).to_radians() / 2.0).tan();
        let (s, c) = (quad.tilt_deg as f64).to_radians().sin_cos();
        let centre = eye_to_world * DVec3::new(0.0, 0.0, -(quad.distance as f64));
        let n = eye_to_world * DVec3::new(0.0, s, c);
        let up = eye_to_world * DVec3::new(0.0, c, -s);
        let across = eye_to_world * DVec3::X;
        let (mut covered, mut differ, mut turned) = (0, 0, 0);
        for j in 0..quad.height {
            for i in 0..quad.width {
                let d = eye_to_world
                    * DVec3::new(
                        (2.0 * (i as f64 + 0.5) / w - 1.0) * t * w / h,
                        (2.0 * (j as f64 + 0.5) / h - 1.0) * t,
                        -1.0,
                    );
                let k = n.dot(centre) / n.dot(d);
                let q = k * d;
                let local = q - centre;
                if k <= 0.0 || local.dot(across).abs() > 1.0 || local.dot(up).abs() > 1.0 {
                    continue;
                }
                let to_eye = (-q).normalize();
                let want = env.sample_nearest(2.0 * to_eye.dot(n) * n - to_eye);
                covered += 1;
                differ += usize::from(Some(panel.get(i, j)) != want);
                turned += usize::from(panel.get(i, j) != unturned.get(i, j));
            }
        }
        assert!(covered > 1000);
        assert!(
            differ * 200 <= covered,
            "{differ} of {covered} pixels differ from the world-space trace"
        );
        assert!(
            turned * 2 > covered,
            "turning the camera changed only {turned} of {covered} pixels"
        );
    }
}

/// The viewer's bilinear frame of the mirror and the glass (the lookups
/// deferred, four neighbouring pixels a step where they are on one face)
/// is the fragment shader's `sample_bilinear` at every pixel.
#[test]
fn the_deferred_bilinear_frame_is_the_fragment_shaders_lookup() {
    use pipeline::live::{Live, Pass};
    let env = CubeMap::procedural(32);
    let quad = Quad {
        width: 101,
        height: 67,
        ..Quad::default()
    };
    for (material, eta) in [(Material::Mirror, 0.0), (Material::Glass, 0.6667)] {
        let live = mirror(&quad, &env, material, eta);
        let want =
            reflection::demo::render_with(&live, Interpolation::Smooth, CubeMap::sample_bilinear)
                .expect("in front of the eye");
        let passes = [Pass::whole(live.viewport(), Interpolation::Smooth)];
        let frame = live
            .frame(&passes, scenes::Filter::Bilinear)
            .expect("drawn");
        assert!(frame == want, "{material:?}");
    }
}
