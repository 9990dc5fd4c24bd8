//! The `bumps` scene: `--shade normal` as SCENES.md defines it, for both
//! conventions, held against a computation that takes the texture
//! coordinates from `rational` and the frame from the tilt alone.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use canvas::Raster;
use glam::{DVec3, Vec2};
use normals::demo::{Decoding, normal_colour, render};
use normals::{bevelled_tiles, decode, sample_nearest};
use scenes::Convention;
use scenes::Interpolation;
use scenes::Quad;

/// SCENES.md's normal at texture coordinates `uv` for a quad tilted by
/// `tilt`: `n_t = 2 c - 1` (green negated for DirectX maps), then
/// `normalize(n_t.x T + n_t.y B + n_t.z N)` with `T = (1, 0, 0)`,
/// `B = (0, cos, -sin)`, `N = (0, sin, cos)` (`rotation_x(-tilt)`).
fn reference(map: &Raster<[u8; 3]>, uv: Vec2, tilt_deg: f32, dx: bool) -> [u8; 3] {
    let c = sample_nearest(map, uv).map(|c| 2.0 * c as f64 / 255.0 - 1.0);
    let (x, y, z) = (c[0], if dx { -c[1] } else { c[1] }, c[2]);
    let (s, co) = (tilt_deg as f64).to_radians().sin_cos();
    let n = DVec3::new(x, y * co + z * s, -y * s + z * co).normalize();
    normal_colour(n)
}

#[test]
fn the_normal_panel_is_scenes_mds_for_either_convention() {
    let gl_map = bevelled_tiles(8, 16);
    // The same map as a DirectX map: green stores -y.
    let dx_map = gl_map.map(|[r, g, b]| [r, 255 - g, b]);
    for (w, h, tilt_deg, fov_deg) in [
        (512, 512, 60.0, 60.0),
        (333, 217, -35.0, 75.0),
        (200, 300, 80.0, 30.0),
    ] {
        let quad = Quad {
            width: w,
            height: h,
            tilt_deg,
            fov_deg,
            ..Quad::default()
        };
        let uv = rational::demo::render(&quad.scene(), Interpolation::Smooth).unwrap();
        for (map, convention) in [(&gl_map, Convention::Gl), (&dx_map, Convention::Dx)] {
            let panel = render(
                &quad,
                map,
                convention,
                Decoding::Right,
                Interpolation::Smooth,
            )
            .unwrap();
            let mut covered = 0;
            for j in 0..h {
                for i in 0..w {
                    match (panel.get(i, j), uv.get(i, j)) {
                        (Some((n, _)), Some(t)) => {
                            covered += 1;
                            let want = reference(map, t, tilt_deg, convention == Convention::Dx);
                            assert_eq!(
                                normal_colour(n),
                                want,
                                "{quad:?} {convention:?} at ({i}, {j})"
                            );
                        }
                        (None, None) => {}
                        _ => panic!("{quad:?}: coverage differs from rational's at ({i}, {j})"),
                    }
                }
            }
            assert!(covered > 1000);
        }
        // The two maps are the same relief: the same normal image.
        let image = |map, convention| {
            render(
                &quad,
                map,
                convention,
                Decoding::Right,
                Interpolation::Smooth,
            )
            .unwrap()
            .map(|p| p.map(|(n, _)| normal_colour(n)))
        };
        let (a, b) = (
            image(&gl_map, Convention::Gl),
            image(&dx_map, Convention::Dx),
        );
        let differ = a
            .pixels()
            .iter()
            .zip(b.pixels())
            .filter(|(x, y)| x != y)
            .count();
        assert_eq!(
            differ, 0,
            "{quad:?}: the DirectX copy of the map gives {differ} other pixels"
        );
    }
}

/// The two mistakes change the picture, and a flat map lights the quad evenly.
#[test]
fn the_mistakes_show() {
    let quad = Quad {
        width: 160,
        height: 160,
        ..Quad::default()
    };
    let map = bevelled_tiles(quad.checks, 16);
    let normal =
        |d: Decoding| render(&quad, &map, Convention::Gl, d, Interpolation::Smooth).unwrap();
    let right = normal(Decoding::Right);
    for mistake in [Decoding::Without2cMinus1, Decoding::GreenFlipped] {
        let wrong = normal(mistake);
        let differ = right
            .pixels()
            .iter()
            .zip(wrong.pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert!(differ > 500, "{mistake:?} changed only {differ} pixels");
    }
    let flat = Raster::new(4, 4, [128u8, 128, 255]);
    let panel = render(
        &quad,
        &flat,
        Convention::Gl,
        Decoding::Right,
        Interpolation::Smooth,
    )
    .unwrap();
    let n0 = decode([128, 128, 255], 255).unwrap();
    let frame = normals::demo::quad_frame(&quad);
    let expected = frame.to_frame(n0).unwrap();
    for (n, _) in panel.pixels().iter().flatten() {
        assert!((*n - expected).length() < 1e-12);
    }
}

/// Figure 20's claim: read in the wrong convention, the bevels that face
/// up or down the quad (`|n_t · y| > 0.3`, the ones flipping green
/// inverts) are lit plainly differently: by 40/255 or more on at least
/// three quarters of their pixels, as the figure shows them (`--tilt 40
/// --distance 1.9 --checks 4`, 512 px).
#[test]
fn flipping_green_relights_the_bevels_that_face_up_or_down() {
    let quad = Quad {
        tilt_deg: 40.0,
        distance: 1.9,
        checks: 4,
        ..Quad::default()
    };
    let map = normals::demo::map_for(&quad, None).unwrap();
    let frame = normals::demo::quad_frame(&quad);
    let lit = |d: Decoding| {
        let normals = render(&quad, &map, Convention::Gl, d, Interpolation::Smooth).unwrap();
        normals::demo::colour(&normals, scenes::Shade::Lit, quad.checks)
    };
    let (right, flipped) = (lit(Decoding::Right), lit(Decoding::GreenFlipped));
    let normals = render(
        &quad,
        &map,
        Convention::Gl,
        Decoding::Right,
        Interpolation::Smooth,
    )
    .unwrap();
    let mut apart: Vec<u8> = Vec::new();
    for (k, p) in normals.pixels().iter().enumerate() {
        let Some((n, _)) = p else { continue };
        if n.dot(frame.b).abs() > 0.3 {
            let (a, b) = (right.pixels()[k], flipped.pixels()[k]);
            apart.push((0..3).map(|c| a[c].abs_diff(b[c])).max().unwrap());
        }
    }
    apart.sort_unstable();
    let quarter = apart[apart.len() / 4];
    eprintln!(
        "{} bevel pixels; 25th percentile {quarter}, median {}",
        apart.len(),
        apart[apart.len() / 2]
    );
    assert!(apart.len() > 10_000, "{} bevel pixels", apart.len());
    assert!(
        quarter >= 40,
        "a quarter of the inverted bevels differ by less than {quarter}/255"
    );
}
