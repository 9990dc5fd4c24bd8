//! The four-lane fill ([`rational::lanes`]) against the lecture's scalar
//! path ([`rational::demo::fill`] with [`canvas::checker`]): the same
//! pixels covered, and the same texel everywhere except within `1e-5` of
//! a texel boundary (where `f32` lanes and `f64` may round to either
//! side), on the scenes and on random triangles, in both modes.

#![cfg(not(feature = "exercise"))]

use canvas::{BACKGROUND, Raster, checker};
use glam::{Vec2, Vec3, Vec4};
use proptest::prelude::*;
use scenes::{Interpolation, Quad, Scene};

/// Pixels where the two fills differ, other than at a texel-boundary tie.
fn differences(scene: &Scene, checks: u32, mode: Interpolation) -> (usize, usize) {
    let vp = scene.viewport;
    let mut scalar = Raster::new(vp.width, vp.height, BACKGROUND);
    let mut uvs = Raster::new(vp.width, vp.height, None);
    rational::demo::fill(scene, mode, |i, j, uv| {
        scalar.set(i, j, checker(uv, checks));
        uvs.set(i, j, Some(uv));
    })
    .unwrap();
    let mut lanes = Raster::new(vp.width, vp.height, BACKGROUND);
    rational::lanes::fill_checker(scene, mode, checks, &mut lanes).unwrap();
    let (mut covered, mut wrong) = (0, 0);
    let near_boundary = |x: f32| (x * checks as f32 - (x * checks as f32).round()).abs() < 1e-5;
    for j in 0..vp.height {
        for i in 0..vp.width {
            let (a, b) = (scalar.get(i, j), lanes.get(i, j));
            match uvs.get(i, j) {
                None => assert_eq!(b, BACKGROUND, "({i}, {j}) covered by the lanes only"),
                Some(uv) => {
                    covered += 1;
                    assert_ne!(b, BACKGROUND, "({i}, {j}) not covered by the lanes");
                    if a != b && !(near_boundary(uv.x) || near_boundary(uv.y)) {
                        wrong += 1;
                    }
                }
            }
        }
    }
    (covered, wrong)
}

#[test]
fn the_lanes_draw_the_scalar_paths_checkerboard() {
    // The last two: windows 2400 pixels wide, whose spans run over a
    // thousand pixels (1.5 million pixels in 1400 rows), the lanes that far
    // from the span's first pixel, where the functions were plugged in.
    for (tilt, fov, distance, width, height) in [
        (60.0, 60.0, 3.0, 301, 203),
        (0.0, 60.0, 3.0, 301, 203),
        (80.0, 100.0, 1.6, 301, 203),
        (-45.0, 30.0, 6.0, 301, 203),
        (60.0, 60.0, 1.8, 2400, 1400),
        (-20.0, 90.0, 1.2, 2400, 900),
    ] {
        let quad = Quad {
            width,
            height,
            tilt_deg: tilt,
            fov_deg: fov,
            distance,
            ..Quad::default()
        };
        for mode in Interpolation::BOTH {
            let (covered, wrong) = differences(&quad.scene(), quad.checks, mode);
            assert!(covered > 1000, "tilt {tilt}: {covered}");
            assert_eq!(
                wrong, 0,
                "tilt {tilt} {mode:?}: {wrong} of {covered} pixels differ"
            );
        }
    }
}

/// A scene of one triangle in front of the eye.
fn one_triangle(p: [Vec3; 3], t: [Vec2; 3]) -> Scene {
    let mut scene = Quad {
        width: 67,
        height: 53,
        ..Quad::default()
    }
    .scene();
    scene.positions = p.to_vec();
    scene.tex_coords = t.to_vec();
    scene.triangles = vec![[0, 1, 2]];
    scene
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn on_random_triangles_too(
        p in proptest::array::uniform3((-1.5f32..1.5, -1.5f32..1.5, -1.5f32..1.5)),
        t in proptest::array::uniform3((0.0f32..1.0, 0.0f32..1.0)),
        checks in 1u32..20,
    ) {
        let scene = one_triangle(
            p.map(|(x, y, z)| Vec3::new(x, y, z)),
            t.map(|(u, v)| Vec2::new(u, v)),
        );
        for mode in Interpolation::BOTH {
            let (_, wrong) = differences(&scene, checks, mode);
            prop_assert_eq!(wrong, 0);
        }
    }
}

/// [`rational::lanes::checker4`]'s parity, taken in the lanes, is
/// [`canvas::checker`]'s rule in each lane: on every 1/128 of `[-4, 4]`
/// (each texel boundary exactly among them), on both sides of large
/// whole numbers of checks up to `2^23`, its stated limit, and with a
/// different pattern in each lane.
#[test]
fn checker4_is_the_checker_rule_in_each_lane() {
    let mut values: Vec<f32> = (-512..=512).map(|n| n as f32 / 128.0).collect();
    for big in [1e3f32, 65_535.0, 1_048_575.0, 4_194_303.0, 8_388_607.0] {
        values.extend([big, big + 0.5, -big, -big - 0.5]);
    }
    for checks in [1, 3, 8, 20] {
        let n = checks as f32;
        for &v in &values {
            for u in values.chunks(4).filter(|c| c.len() == 4) {
                let v = v / n;
                let u = Vec4::from_slice(u) / n;
                let lanes = rational::lanes::checker4(u, Vec4::splat(v), n);
                for k in 0..4 {
                    let uv = Vec2::new(u[k], v);
                    assert_eq!(lanes[k], checker(uv, checks), "{uv} x {checks}");
                }
            }
        }
    }
}
