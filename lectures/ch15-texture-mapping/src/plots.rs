//! Figures that are plots rather than renders of a scene.

use affine::{AffineFunction2, interpolant_2d};
use canvas::tiny_skia::{Color, Paint, PathBuilder, Pixmap, Stroke, Transform};
use canvas::{Picture, Raster, draw_label, figure, from_pixmap, to_pixmap};
use glam::DVec2;

const SIZE: u32 = 384;
const TRIANGLE: [DVec2; 3] = [
    DVec2::new(60.0, 70.0),
    DVec2::new(330.0, 120.0),
    DVec2::new(170.0, 330.0),
];
const VALUES: [f64; 3] = [0.0, 1.0, 0.5];

/// Slides 11-13: the interpolant of three values over the whole window,
/// with its level lines (straight, parallel, evenly spaced: it is affine),
/// beside the three edge functions whose signs make the triangle.
pub fn affine_function() -> Result<Picture, String> {
    let v = interpolant_2d(TRIANGLE, VALUES).ok_or("the triangle is degenerate")?;
    let edges =
        [(0, 1), (1, 2), (2, 0)].map(|(p, q)| AffineFunction2::edge(TRIANGLE[p], TRIANGLE[q]));
    let inside = |p: DVec2| edges.iter().all(|e| e.eval(p) >= 0.0);
    let slope = DVec2::new(v.a, v.b).length();

    let field = Raster::new(SIZE, SIZE, [0u8; 3]);
    let mut left = field.clone();
    let mut right = field;
    for j in 0..SIZE {
        for i in 0..SIZE {
            let p = DVec2::new(i as f64 + 0.5, j as f64 + 0.5);
            // Distance in pixels to the nearest level v = k / 8.
            let steps = v.eval(p) * 8.0;
            let on_level_line = (steps - steps.round()).abs() / (8.0 * slope) < 1.1;
            let mut c = ramp(v.eval(p));
            if !inside(p) {
                c = mix(c, [255; 3], 0.55);
            }
            if on_level_line {
                c = mix(c, [0; 3], 0.7);
            }
            left.set(i, j, c);
            let positive = edges.iter().filter(|e| e.eval(p) >= 0.0).count();
            right.set(
                i,
                j,
                [
                    [250, 250, 250],
                    [225, 225, 225],
                    [195, 195, 195],
                    [150, 210, 150],
                ][positive],
            );
        }
    }

    let mut a = to_pixmap(&left).ok_or("empty panel")?;
    outline(&mut a);
    for (k, label) in ["v0 = 0", "v1 = 1", "v2 = 0.5"].iter().enumerate() {
        let p = TRIANGLE[k];
        let x = (p.x as u32).saturating_sub(20).min(SIZE - 80);
        let y = if k == 2 {
            SIZE - p.y as u32 - 22
        } else {
            SIZE - p.y as u32 + 8
        };
        draw_label(&mut a, x, y, 1, label, [0, 0, 0], [255, 255, 255]);
    }
    // Incremental evaluation along one row (slide 12): plug in once at the
    // row's first covered centre, then add a per pixel; a dot every 12 steps.
    let row_y = 160.5;
    let first = (0..SIZE)
        .map(|i| i as f64 + 0.5)
        .find(|&x| inside(DVec2::new(x, row_y)))
        .unwrap_or(0.5);
    let last = (0..SIZE)
        .rev()
        .map(|i| i as f64 + 0.5)
        .find(|&x| inside(DVec2::new(x, row_y)))
        .unwrap_or(first);
    let mut row = vec![0.0; (last - first) as usize + 1];
    affine::eval_row(&v, DVec2::new(first, row_y), &mut row);
    line(
        &mut a,
        DVec2::new(first, row_y),
        DVec2::new(last, row_y),
        [255, 255, 255],
        1.0,
    );
    for (k, value) in row.iter().enumerate().step_by(48) {
        let dot = DVec2::new(first + k as f64, row_y);
        line(
            &mut a,
            dot - DVec2::new(0.0, 3.0),
            dot + DVec2::new(0.0, 3.0),
            [255, 255, 255],
            3.0,
        );
        let label = format!("{value:.2}");
        let half = canvas::text_width(&label, 1) / 2;
        draw_label(
            &mut a,
            (dot.x as u32).saturating_sub(half),
            SIZE - row_y as u32 + 8,
            1,
            &label,
            [255, 255, 255],
            [60, 60, 60],
        );
    }
    draw_label(
        &mut a,
        8,
        8,
        1,
        &format!("white row: v(x+1, y) = v(x, y) + a, a = {:.4}", v.a),
        [0, 0, 0],
        [255, 255, 255],
    );
    let mut b = to_pixmap(&right).ok_or("empty panel")?;
    // E_k is the edge opposite p_k (barycentric's naming): 0 on the line
    // through p_{k+1} and p_{k+2}, positive towards p_k.
    for k in 0..3 {
        let (p, q) = (TRIANGLE[(k + 1) % 3], TRIANGLE[(k + 2) % 3]);
        let d = (q - p) * 4.0;
        line(&mut b, p - d, q + d, [200, 60, 60], 1.0);
        // The label outside the triangle, beside the edge's midpoint.
        let mid = (p + q) / 2.0;
        let away = (mid - TRIANGLE[k]).normalize() * 34.0;
        let label = format!("E{k} = 0");
        let at = mid + away;
        let x = (at.x as i64 - canvas::text_width(&label, 1) as i64 / 2).clamp(2, SIZE as i64 - 60);
        draw_label(
            &mut b,
            x as u32,
            SIZE - at.y as u32 - 4,
            1,
            &label,
            [160, 40, 40],
            [255, 255, 255],
        );
    }
    outline(&mut b);
    draw_label(
        &mut b,
        8,
        8,
        1,
        "green: E0, E1, E2 >= 0",
        [0, 0, 0],
        [255, 255, 255],
    );
    draw_label(
        &mut b,
        8,
        22,
        1,
        "E_k = 0 on the edge opposite v_k",
        [0, 0, 0],
        [255, 255, 255],
    );

    let title = "slides 11-13: v = a x + b y + c through three values; edge functions";
    Ok(Picture::Rgb8(figure(
        title,
        &[
            (
                "v over the whole plane, level lines every 1/8",
                &from_pixmap(&a),
            ),
            ("the three edge functions (affine too)", &from_pixmap(&b)),
        ],
    )))
}

/// A blue-to-yellow ramp over `[0, 1]`.
fn ramp(t: f64) -> [u8; 3] {
    let t = t.clamp(0.0, 1.0);
    mix([40, 70, 170], [250, 210, 60], t)
}

/// `a + (b - a) t`, per channel.
pub fn mix(a: [u8; 3], b: [u8; 3], t: f64) -> [u8; 3] {
    [0, 1, 2].map(|k| (a[k] as f64 + (b[k] as f64 - a[k] as f64) * t).round() as u8)
}

/// A line between two window points (y up) on a pixmap (y down).
pub fn line(pixmap: &mut Pixmap, p: DVec2, q: DVec2, rgb: [u8; 3], width: f32) {
    let h = pixmap.height() as f64;
    let mut path = PathBuilder::new();
    path.move_to(p.x as f32, (h - p.y) as f32);
    path.line_to(q.x as f32, (h - q.y) as f32);
    let Some(path) = path.finish() else { return };
    let mut paint = Paint::default();
    paint.set_color(Color::from_rgba8(rgb[0], rgb[1], rgb[2], 255));
    paint.anti_alias = true;
    let stroke = Stroke {
        width,
        ..Stroke::default()
    };
    pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
}

fn outline(pixmap: &mut Pixmap) {
    for k in 0..3 {
        line(pixmap, TRIANGLE[k], TRIANGLE[(k + 1) % 3], [0, 0, 0], 2.0);
    }
}

/// Slides 32-33: the procedural normal map of the `bumps` scene as the
/// image it is, beside the eye-space normals of the tilted quad.
pub fn normal_map() -> Result<Picture, String> {
    let quad = scenes::Quad::default();
    let map = normals::bevelled_tiles(quad.checks, normals::demo::TILE_TEXELS);
    let eye = normals::demo::render(
        &quad,
        &map,
        scenes::Convention::Gl,
        normals::demo::Decoding::Right,
        scenes::Interpolation::Smooth,
    )
    .map_err(|e| e.to_string())?
    .map(|p| p.map_or(canvas::BACKGROUND, |(n, _)| normals::demo::normal_colour(n)));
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
    let draw = |v| {
        reflection::demo::render_viewed(&quad, &env, Material::Mirror, 1.0, v)
            .map_err(|e| e.to_string())
    };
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

    /// Figure 05's claims, from its data: the white row's values, stepped
    /// by `a` from one plug-in, are the function's values there; and `E_k`
    /// vanishes on the edge opposite `v_k` and is positive at `v_k`.
    #[test]
    fn the_row_and_the_edge_functions_are_what_the_labels_say() {
        let v = interpolant_2d(TRIANGLE, VALUES).unwrap();
        let start = DVec2::new(100.5, 160.5);
        let mut row = vec![0.0; 150];
        affine::eval_row(&v, start, &mut row);
        for (k, x) in row.iter().enumerate() {
            assert!((x - v.eval(start + DVec2::new(k as f64, 0.0))).abs() < 1e-12);
        }
        for k in 0..3 {
            let e = AffineFunction2::edge(TRIANGLE[(k + 1) % 3], TRIANGLE[(k + 2) % 3]);
            assert!(e.eval(TRIANGLE[k]) > 0.0);
            assert!(
                e.eval(TRIANGLE[(k + 1) % 3]).abs() < 1e-9
                    && e.eval(TRIANGLE[(k + 2) % 3]).abs() < 1e-9
            );
        }
    }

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
        let eye = normals::demo::render(
            &quad,
            &map,
            scenes::Convention::Gl,
            normals::demo::Decoding::Right,
            scenes::Interpolation::Smooth,
        )
        .unwrap()
        .map(|p| p.map_or(canvas::BACKGROUND, |(n, _)| normals::demo::normal_colour(n)));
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
