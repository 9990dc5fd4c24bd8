//! Textures that are not 8-bit RGB are converted as the notes of
//! `canvas::read` say: grey to three channels, palettes looked up, alpha
//! dropped, 16 bits to 8 by `round(c / 257)`.

use image::{ImageBuffer, Luma, LumaA, Rgba};

fn decoded(png: &[u8]) -> [u8; 3] {
    let t = canvas::decode_texture(png, "test", "texture").expect("a texture");
    assert_eq!((t.width(), t.height()), (1, 1));
    t.get(0, 0)
}

fn png_of<P: image::PixelWithColorType<Subpixel = S>, S: image::Primitive>(
    image: ImageBuffer<P, Vec<S>>,
) -> Vec<u8>
where
    [S]: image::EncodableLayout,
{
    let mut bytes = Vec::new();
    image
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .expect("encoded");
    bytes
}

/// A 1 x 1 paletted PNG whose one pixel is entry 1 of a 2-colour palette.
fn paletted(colour: [u8; 3]) -> Vec<u8> {
    let crc = |bytes: &[u8]| {
        let mut c = 0xffff_ffffu32;
        for &b in bytes {
            c ^= b as u32;
            for _ in 0..8 {
                c = if c & 1 == 1 {
                    (c >> 1) ^ 0xedb8_8320
                } else {
                    c >> 1
                };
            }
        }
        !c
    };
    let chunk = |kind: &[u8], data: &[u8]| {
        let mut body = kind.to_vec();
        body.extend(data);
        let mut out = (data.len() as u32).to_be_bytes().to_vec();
        out.extend(&body);
        out.extend(crc(&body).to_be_bytes());
        out
    };
    // One row: filter 0, index 1; stored (uncompressed) deflate in zlib.
    let raw = [0u8, 1];
    let adler = {
        let (mut a, mut b) = (1u32, 0u32);
        for &x in &raw {
            a = (a + x as u32) % 65521;
            b = (b + a) % 65521;
        }
        (b << 16) | a
    };
    let mut zlib = vec![0x78, 0x01, 0x01, 2, 0, 0xfd, 0xff];
    zlib.extend(raw);
    zlib.extend(adler.to_be_bytes());
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    png.extend(chunk(b"IHDR", &[0, 0, 0, 1, 0, 0, 0, 1, 8, 3, 0, 0, 0]));
    let mut palette = vec![0, 0, 0];
    palette.extend(colour);
    png.extend(chunk(b"PLTE", &palette));
    png.extend(chunk(b"IDAT", &zlib));
    png.extend(chunk(b"IEND", &[]));
    png
}

#[test]
fn other_layouts_are_converted_to_8_bit_rgb() {
    assert_eq!(
        decoded(&png_of(ImageBuffer::from_pixel(1, 1, Luma([77u8])))),
        [77; 3]
    );
    assert_eq!(
        decoded(&png_of(ImageBuffer::from_pixel(1, 1, LumaA([200u8, 3])))),
        [200; 3]
    );
    assert_eq!(
        decoded(&png_of(ImageBuffer::from_pixel(1, 1, Rgba([1u8, 2, 3, 0])))),
        [1, 2, 3]
    );
    // 16 bits: 32896 / 257 = 128 exactly; 65535 -> 255; 385 / 257 = 1.498 -> 1.
    for (c16, c8) in [(32896u16, 128u8), (65535, 255), (385, 1), (0, 0)] {
        let grey = png_of(ImageBuffer::from_pixel(1, 1, Luma([c16])));
        assert_eq!(decoded(&grey), [c8; 3], "{c16}");
    }
    assert_eq!(decoded(&paletted([9, 150, 240])), [9, 150, 240]);
}

fn exr_of(pixels: &[[f32; 3]]) -> Vec<u8> {
    let image = image::Rgb32FImage::from_fn(pixels.len() as u32, 1, |x, _| {
        image::Rgb(pixels[x as usize])
    });
    let mut bytes = Vec::new();
    image::DynamicImage::ImageRgb32F(image)
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::OpenExr,
        )
        .expect("encoded");
    bytes
}

/// OpenEXR is high dynamic range as Radiance `.hdr` is: its linear values
/// go through `canvas::tone_map` at the exposure asked for, exactly.
#[test]
fn openexr_is_tone_mapped() {
    let light = [[0.5f32, 1.0, 4.0], [0.0, 0.25, 2.0], [16.0, 0.01, 1.0]];
    let file = exr_of(&light);
    for ev in [0.0f32, 1.0, -2.0] {
        let t =
            canvas::decode_texture_exposed(&file, "t", "texture", ev).expect("an OpenEXR texture");
        for (i, l) in light.iter().enumerate() {
            assert_eq!(
                t.get(i as u32, 0),
                canvas::tone_map(*l, ev),
                "ev {ev}, texel {i}"
            );
        }
    }
}

/// A cut OpenEXR file, or one wider than `MAX_TEXTURE_SIDE`, is an error
/// (one line), not a panic.
#[test]
fn a_bad_openexr_file_is_an_error() {
    let file = exr_of(&[[1.0, 2.0, 3.0]; 4]);
    for cut in [8, file.len() / 2, file.len() - 3] {
        let e = canvas::decode_texture(&file[..cut], "t", "texture").expect_err("a cut file");
        assert!(!e.contains('\n'), "{e}");
    }
    let wide = exr_of(&vec![[0.5; 3]; canvas::MAX_TEXTURE_SIDE as usize + 1]);
    let e = canvas::decode_texture(&wide, "t", "texture").expect_err("too wide");
    assert!(!e.contains('\n'), "{e}");
}
