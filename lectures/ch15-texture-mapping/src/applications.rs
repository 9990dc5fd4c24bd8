//! Slides 31-43, the lecture's applications as pictures: a normal map
//! (32-33), a light probe and the cube map made from it (37-39), the
//! cube map's cross, the mirror and glass spheres and the turned camera
//! (40-43).

use canvas::{Picture, Raster, figure};

/// Slides 32-33: the procedural normal map of the `bumps` scene as the
/// image it is, beside the eye-space normals of the tilted quad.
pub fn normal_map() -> Result<Picture, String> {
    let quad = scenes::Quad::default();
    let map = normals::bevelled_tiles(quad.checks, normals::demo::TILE_TEXELS);
    let eye = eye_normals(&quad, &map).map_err(|e| e.to_string())?;
    // Each texel as 2 x 2 pixels: the map as tall as the quad's panel, and
    // the labels drawn at the larger scale.
    let shown = Raster::new(2 * map.width(), 2 * map.height(), [0u8; 3])
        .par_map(|i, j, _| map.get(i / 2, j / 2));
    let title = "slides 32-33: a texture of directions, rgb = n / 2 + 0.5";
    Ok(Picture::Rgb8(figure(
        title,
        &[
            (
                "the normal map (tangent space, OpenGL convention), a texel 2 x 2 pixels",
                &shown,
            ),
            ("the quad's eye-space normals, --shade normal", &eye),
        ],
    )))
}

/// The quad's eye-space normals from `map`, each encoded as a colour
/// (`--shade normal`).
fn eye_normals(
    quad: &scenes::Quad,
    map: &Raster<[u8; 3]>,
) -> Result<Raster<[u8; 3]>, scenes::NeedsClipping> {
    let (gl, right) = (scenes::Convention::Gl, normals::demo::Decoding::Right);
    let normals = normals::demo::render(quad, map, gl, right, scenes::Interpolation::Smooth)?;
    Ok(normals.map(|p| p.map_or(canvas::BACKGROUND, |(n, _)| normals::demo::normal_colour(n))))
}

/// Figure 21's data: the probe photographed from the front, the cross of
/// the cube map made from it, and the cross of the one made from it and a
/// second probe 90° away.
fn probe_pictures() -> [image::RgbImage; 3] {
    use glam::DMat3;
    use reflection::probe::{combine, cube_from_probe, photograph};
    let env = cubemap::CubeMap::procedural(128);
    let (front, side) = (
        DMat3::IDENTITY,
        DMat3::from_rotation_y(std::f64::consts::FRAC_PI_2),
    );
    // Photographed at 1024 px: several probe pixels to each cube texel near
    // the face borders (at 384 px, a probe pixel there straddles two faces
    // and a seventh of the border texels come out the neighbour's colour).
    let a = photograph(&env, front, 1024, 10.0);
    let b = photograph(&env, side, 1024, 10.0);
    let single = cube_from_probe(&a, front, 96).to_cross([255; 3]);
    let both = combine((&a, front), (&b, side), 96).to_cross([255; 3]);
    let shown = image::imageops::resize(&a, 384, 384, image::imageops::FilterType::Triangle);
    [shown, single, both]
}

/// Slides 34-36: a probe photographed from the procedural environment
/// (with the camera showing at its centre), the cube map made from it,
/// and the cube map made from two probes 90° apart.
pub fn light_probe() -> Result<Picture, String> {
    use reflection::probe::as_raster;
    let [a, single, both] = probe_pictures();
    let raster = |img: &image::RgbImage| as_raster(img);
    Ok(Picture::Rgb8(figure(
        "slides 34-36: a light probe, and removing the camera from it",
        &[
            (
                "the probe: a mirrored ball seen from afar (the camera, black, at its centre)",
                &raster(&a),
            ),
            (
                "the cube map from this probe: the camera shows on +Z",
                &raster(&single),
            ),
            ("from two probes 90 deg apart: no camera", &raster(&both)),
        ],
    )))
}

/// Slides 37-39: the procedural cube map, unfolded.
pub fn cube_cross() -> Result<Picture, String> {
    let cross = cubemap::CubeMap::procedural(128).to_cross([255; 3]);
    Ok(Picture::Rgb8(figure(
        "slides 37-39: six square faces, one per direction of the axes",
        &[(
            "the procedural cube map as a horizontal cross",
            &reflection::probe::as_raster(&cross),
        )],
    )))
}

/// Slides 40-43: a sphere as mirror and as glass.
pub fn spheres() -> Result<Picture, String> {
    spheres_sized(384)
}

/// Slide 42: the mirror seen by a camera turned 50 degrees right (`V =`
/// `rotation_y(50°)`, as `SCENES.md`'s yaw),
/// its direction not turned back (wrong, left) or turned back by `V⁻¹`
/// (correct, right), as every figure puts the wrong panel first.
pub fn camera_turned() -> Result<Picture, String> {
    use glam::DMat3;
    use scenes::Material;
    let env = cubemap::CubeMap::procedural(256);
    let quad = scenes::Quad {
        tilt_deg: 35.0,
        ..scenes::Quad::default()
    };
    let view = DMat3::from_rotation_y(50f64.to_radians());
    let mirror = reflection::demo::LiveMirror {
        quad: &quad,
        env: &env,
        material: Material::Mirror,
        eta: 1.0,
    };
    let draw = |v| reflection::demo::render_viewed(&mirror, v).map_err(|e| e.to_string());
    let (right, forgot) = (draw(view)?, draw(DMat3::IDENTITY)?);
    Ok(Picture::Rgb8(figure(
        "slide 42: the camera turned 50 deg right (V = rotation_y(50 deg), as the skybox's yaw), the mirror in front of it",
        &[
            ("V^-1 forgotten: textureCube(env, B(w)) (wrong)", &forgot),
            ("textureCube(env, V^-1 B(w)) (correct)", &right),
        ],
    )))
}

/// [`spheres`] with panels of `size` pixels.
pub fn spheres_sized(size: u32) -> Result<Picture, String> {
    use scenes::Material;
    let env = cubemap::CubeMap::procedural(256);
    let mirror = reflection::demo::sphere(&env, Material::Mirror, 1.0, size, size);
    let glass = reflection::demo::sphere(&env, Material::Glass, 1.0 / 1.5, size, size);
    Ok(Picture::Rgb8(figure(
        "slides 40-43: a sphere in the cube map",
        &[
            ("mirror: 2 (w . n) n - w", &mirror),
            ("glass ball: refracted in, then out", &glass),
        ],
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Figure 19's claim, from its data: the map's most common texel is
    /// the flat top, `(128, 128, 255)`, and the quad's most common eye-space
    /// colour is its own normal `R (0, 0, 1)` encoded.
    #[test]
    fn flat_texels_are_lilac_and_the_quad_shows_its_normal() {
        let quad = scenes::Quad::default();
        let map = normals::bevelled_tiles(quad.checks, normals::demo::TILE_TEXELS);
        let commonest = |pixels: &[[u8; 3]]| {
            let mut counts = std::collections::HashMap::new();
            for p in pixels.iter().filter(|p| **p != canvas::BACKGROUND) {
                *counts.entry(*p).or_insert(0usize) += 1;
            }
            counts.into_iter().max_by_key(|(_, n)| *n).map(|(p, _)| p)
        };
        assert_eq!(commonest(map.pixels()), Some([128, 128, 255]));
        let Picture::Rgb8(_) = normal_map().unwrap() else {
            panic!("an 8-bit figure")
        };
        let eye = eye_normals(&quad, &map).unwrap();
        let (s, c) = 60f64.to_radians().sin_cos();
        let own = normals::demo::normal_colour(glam::DVec3::new(0.0, s, c));
        assert_eq!(commonest(eye.pixels()), Some(own));
    }

    /// Figure 22's claim, from its data: the cross holds -X +Z +X -Z
    /// across the middle, +Y above +Z and -Y below it.
    #[test]
    fn the_cross_lays_the_faces_out_as_labelled() {
        use glam::DVec3;
        let map = cubemap::CubeMap::procedural(128);
        let cross = map.to_cross([255; 3]);
        let s = 128;
        for (dir, (col, row)) in [
            (-DVec3::X, (0, 1)),
            (DVec3::Z, (1, 1)),
            (DVec3::X, (2, 1)),
            (-DVec3::Z, (3, 1)),
            (DVec3::Y, (1, 0)),
            (-DVec3::Y, (1, 2)),
        ] {
            let centre = cross.get_pixel(col * s + s / 2, row * s + s / 2).0;
            assert_eq!(
                Some(centre),
                map.sample_nearest(dir),
                "{dir} at slot ({col}, {row})"
            );
        }
    }

    /// Figure 21's cube maps have clean face borders: hardly a border texel
    /// differs from the texel two inside it (a map resampled straight from
    /// the environment has none; from a 384-px probe, one in seven did).
    #[test]
    fn probe_cube_maps_have_clean_face_borders() {
        let [_, single, both] = probe_pictures();
        for img in [&single, &both] {
            let s = 96u32;
            let (mut odd, mut total) = (0, 0);
            for (c, r) in [(0, 1), (1, 1), (2, 1), (3, 1), (1, 0), (1, 2)] {
                for k in 1..s - 1 {
                    for (x, y, ix, iy) in [
                        (c * s + k, r * s, c * s + k, r * s + 2),
                        (c * s + k, r * s + s - 1, c * s + k, r * s + s - 3),
                        (c * s, r * s + k, c * s + 2, r * s + k),
                        (c * s + s - 1, r * s + k, c * s + s - 3, r * s + k),
                    ] {
                        total += 1;
                        let (a, b) = (img.get_pixel(x, y).0, img.get_pixel(ix, iy).0);
                        let d: u32 = a.iter().zip(b).map(|(p, q)| p.abs_diff(q) as u32).sum();
                        odd += usize::from(d > 120);
                    }
                }
            }
            assert!(odd * 100 <= total, "{odd} of {total} border texels stray");
        }
    }

    /// Figure 21's claim, from its data: the camera (black) shows in the
    /// cube map made from one probe, and nowhere in the one made from two.
    #[test]
    fn two_probes_remove_the_camera() {
        let [_, single, both] = probe_pictures();
        let black = |img: &image::RgbImage| img.pixels().filter(|p| p.0 == [0, 0, 0]).count();
        assert!(
            black(&single) > 50,
            "{} black texels from one probe",
            black(&single)
        );
        assert_eq!(black(&both), 0);
    }
}
