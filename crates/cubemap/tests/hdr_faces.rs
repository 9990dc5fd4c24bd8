//! A cube map folder whose faces are high dynamic range: `px.exr`
//! (OpenEXR) or `px.hdr` (Radiance) where there is no `px.png`, each
//! tone-mapped at the exposure asked for.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use cubemap::{CubeMap, Face};

#[test]
fn openexr_and_radiance_faces_make_a_cube_map() {
    let dir = std::env::temp_dir().join(format!("cubemap-hdr-faces-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let light = |k: usize| [0.25 * (k + 1) as f32, 2.0, 0.1 * k as f32];
    for (k, face) in Face::ALL.into_iter().enumerate() {
        let image = image::Rgb32FImage::from_pixel(4, 4, image::Rgb(light(k)));
        // Three faces in each format.
        let (ext, format) = if k % 2 == 0 {
            ("exr", image::ImageFormat::OpenExr)
        } else {
            ("hdr", image::ImageFormat::Hdr)
        };
        let path = dir.join(face.file_name()).with_extension(ext);
        image::DynamicImage::ImageRgb32F(image)
            .save_with_format(&path, format)
            .unwrap();
    }
    for ev in [0.0f32, 1.5] {
        let map = CubeMap::read_folder_exposed(&dir, ev).expect("six HDR faces");
        for (k, face) in Face::ALL.into_iter().enumerate() {
            let got = map.face_image(face).get_pixel(1, 2).0;
            // The value the file holds: OpenEXR's f32 exactly; Radiance's
            // shared exponent keeps 8 bits of mantissa a channel.
            let ext = if k % 2 == 0 { "exr" } else { "hdr" };
            let stored = image::open(dir.join(face.file_name()).with_extension(ext))
                .unwrap()
                .into_rgb32f()
                .get_pixel(1, 2)
                .0;
            if k % 2 == 0 {
                assert_eq!(stored, light(k), "OpenEXR keeps the values");
            }
            assert_eq!(
                got,
                canvas::tone_map(stored, ev),
                "{face:?} ({ext}), ev {ev}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}
