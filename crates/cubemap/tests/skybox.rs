//! The skybox's correct panel is the lookup with the ray through each
//! pixel centre; a horizontal cross loads into the same faces.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use canvas::BACKGROUND;
use cubemap::demo::render;
use cubemap::{CubeMap, Face};
use glam::{DMat3, DVec3};
use scenes::Interpolation;
use scenes::Skybox;

/// The ray through pixel `(i, j)`, in world space: eye ray `(x_n tan a, y_n
/// tan, -1)`, turned by `V⁻¹`.
fn ray(sky: &Skybox, i: u32, j: u32) -> DVec3 {
    let (w, h) = (sky.width as f64, sky.height as f64);
    let t = ((sky.fov_deg as f64).to_radians() / 2.0).tan();
    let eye = DVec3::new(
        (2.0 * (i as f64 + 0.5) / w - 1.0) * t * w / h,
        (2.0 * (j as f64 + 0.5) / h - 1.0) * t,
        -1.0,
    );
    let v = DMat3::from_mat4(sky.view().as_dmat4());
    v.transpose() * eye
}

#[test]
fn the_correct_panel_is_the_ray_lookup() {
    let map = CubeMap::procedural(64);
    for sky in [
        Skybox::default(),
        Skybox {
            width: 333,
            height: 217,
            fov_deg: 120.0,
            yaw_deg: -75.0,
            pitch_deg: -40.0,
        },
        Skybox {
            width: 200,
            height: 300,
            fov_deg: 40.0,
            yaw_deg: 200.0,
            pitch_deg: 85.0,
        },
    ] {
        let panel = render(&sky, &map, Interpolation::Smooth);
        let (mut differ, mut total) = (0, 0);
        for j in 0..sky.height {
            for i in 0..sky.width {
                total += 1;
                let got = panel.get(i, j);
                assert_ne!(
                    got, BACKGROUND,
                    "{sky:?}: ({i}, {j}) shows nothing: the cube surrounds the eye"
                );
                if got != map.sample_nearest(ray(&sky, i, j)).unwrap() {
                    differ += 1;
                }
            }
        }
        // Only where a ray grazes a texel boundary (f32 against f64 rounding).
        assert!(
            differ * 1000 <= total,
            "{sky:?}: {differ} of {total} pixels differ from the ray lookup"
        );
        let affine = render(&sky, &map, Interpolation::NoPerspective);
        let bent = panel
            .pixels()
            .iter()
            .zip(affine.pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert!(
            bent * 100 > total,
            "{sky:?}: noperspective should bend the cube ({bent} pixels differ)"
        );
    }
}

#[test]
fn a_horizontal_cross_gives_the_same_faces() {
    let map = CubeMap::procedural(32);
    let cross = map.to_cross([0, 0, 0]);
    assert_eq!((cross.width(), cross.height()), (128, 96));
    let back = CubeMap::from_cross(&cross).unwrap();
    for f in Face::ALL {
        assert_eq!(back.face_image(f), map.face_image(f), "{f:?}");
    }
    assert!(CubeMap::from_cross(&image::RgbImage::new(100, 96)).is_err());
}

/// The viewer's frames (the lookups deferred, four neighbouring pixels a
/// step where they are on one face: nearest in a vector's lanes, bilinear
/// each step for the four at once) are the fragment shader's
/// `sample_nearest` or `sample_bilinear` at every pixel, bit for bit, at
/// sizes whose rows end in a part of a four, across the faces' edges, on
/// 1, 2 and 7 threads, and in the baseline build on one.
#[test]
fn the_deferred_frames_are_the_fragment_shaders_lookup() {
    use cubemap::demo::{LiveSkybox, render_with};
    use pipeline::live::{Live, Pass};
    use scenes::Filter;
    let map = CubeMap::procedural(32);
    for sky in [
        Skybox {
            width: 97,
            height: 61,
            ..Skybox::default()
        },
        Skybox {
            width: 130,
            height: 75,
            fov_deg: 120.0,
            yaw_deg: 45.0,
            pitch_deg: -35.0,
        },
    ] {
        let live = LiveSkybox {
            sky: &sky,
            map: &map,
        };
        for mode in [Interpolation::Smooth, Interpolation::NoPerspective] {
            let passes = [Pass::whole(live.viewport(), mode)];
            for filter in [Filter::Nearest, Filter::Mipmapped, Filter::Bilinear] {
                let want = match filter {
                    Filter::Bilinear => render_with(&sky, &map, mode, CubeMap::sample_bilinear),
                    _ => render_with(&sky, &map, mode, CubeMap::sample_nearest),
                };
                for threads in [1, 2, 7] {
                    let frame =
                        canvas::parallel::with_threads(threads, || live.frame(&passes, filter));
                    assert!(
                        frame.expect("drawn") == want,
                        "{filter:?} {mode:?} on {threads} threads"
                    );
                }
                let baseline = canvas::parallel::with_threads(1, || {
                    canvas::widest::baseline(|| live.frame(&passes, filter))
                });
                assert!(
                    baseline.expect("drawn") == want,
                    "{filter:?} {mode:?} in the baseline build"
                );
            }
        }
    }
}
