//! 2D textures read from files (`SCENES.md`, "Textures read from files"):
//! PNG or JPEG, RGB or RGBA (alpha ignored), rows flipped so that row 0 is
//! the file's bottom row, as OpenGL programs upload them.
//!
//! `SCENES.md` says textures are 8-bit RGB. Every other layout a PNG can
//! hold is converted, not refused, as `glTexImage2D` converts on upload:
//! grey is copied to the three channels, a palette is looked up, alpha is
//! dropped, and 16 bits a channel become 8 by `round(c / 257)`. Radiance
//! `.hdr` and OpenEXR `.exr` are tone-mapped ([`rgb8`]).

use crate::Raster;
use std::path::Path;

/// Largest side of a texture read from a file, in pixels.
pub const MAX_TEXTURE_SIDE: u32 = 8192;
/// The most a decoder may allocate for one texture.
pub const MAX_TEXTURE_BYTES: u64 = 512 * 1024 * 1024;

/// The texture in the file at `path`; `what` names it in the one-line
/// error ("texture", "normal map"). Only a regular file is opened (a FIFO
/// would block forever); a header claiming more than
/// [`MAX_TEXTURE_SIDE`] pixels a side is refused before anything large is
/// allocated.
pub fn read_texture(path: &Path, what: &str) -> Result<Raster<[u8; 3]>, String> {
    read_texture_exposed(path, what, 0.0)
}

/// [`read_texture`], an HDR file's light times `2^ev` before the
/// [`tone_map`] (`ev` other than 0 for an 8-bit file is an error).
pub fn read_texture_exposed(path: &Path, what: &str, ev: f32) -> Result<Raster<[u8; 3]>, String> {
    let name = crate::quoted(path);
    let bytes = read_file(path).map_err(|why| format!("cannot read {what} {name}: {why}"))?;
    decode_texture_exposed(&bytes, &name, what, ev)
}

/// [`read_texture`] from a file's bytes (`name` is for messages).
pub fn decode_texture(bytes: &[u8], name: &str, what: &str) -> Result<Raster<[u8; 3]>, String> {
    decode_texture_exposed(bytes, name, what, 0.0)
}

/// [`read_texture_exposed`] from a file's bytes (`name` is for messages).
pub fn decode_texture_exposed(
    bytes: &[u8],
    name: &str,
    what: &str,
    ev: f32,
) -> Result<Raster<[u8; 3]>, String> {
    let fail = |why: String| format!("cannot read {what} {name}: {why}");
    let decoded = decode_image(bytes, MAX_TEXTURE_SIDE, MAX_TEXTURE_SIDE).map_err(fail)?;
    let image = rgb8(decoded, ev).map_err(fail)?;
    let (w, h) = image.dimensions();
    let mut out = Raster::new(w, h, [0u8; 3]);
    for (x, y, p) in image.enumerate_pixels() {
        out.set(x, h - 1 - y, p.0);
    }
    Ok(out)
}

/// The bytes of the file at `path`, read whole, or why not (to follow
/// "cannot read NAME: "): only a regular file (a FIFO would block
/// forever), of at most [`MAX_TEXTURE_BYTES`]. Every image here is read
/// this way and decoded by [`decode_image`].
pub fn read_file(path: &Path) -> Result<Vec<u8>, String> {
    use std::io::Read;
    let meta = std::fs::metadata(path).map_err(|e| e.to_string())?;
    if !meta.is_file() {
        return Err("not a regular file".into());
    }
    let too_large = || format!("larger than {} MiB", MAX_TEXTURE_BYTES >> 20);
    if meta.len() > MAX_TEXTURE_BYTES {
        return Err(too_large());
    }
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    // `take`: the file may have grown since `metadata`.
    file.take(MAX_TEXTURE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > MAX_TEXTURE_BYTES {
        return Err(too_large());
    }
    Ok(bytes)
}

/// The image a file's `bytes` hold, its format told by the bytes
/// themselves: refused when its header claims more than `max_w x max_h`
/// pixels, and decoded with at most [`max_alloc`] bytes less the file's
/// own, so that reading and decoding together stay within the limit.
///
/// The one place images are decoded, from a byte slice, as
/// `image::load_from_memory` does: a clean build compiles image's decoders
/// once, in image, not again in every crate that reads a file.
pub fn decode_image(bytes: &[u8], max_w: u32, max_h: u32) -> Result<image::DynamicImage, String> {
    // A decoder's message may end in a newline or hold several lines: one
    // line, and a limit reached says what the limit is.
    let why = |e: image::ImageError, alloc: u64| {
        let limit = match &e {
            image::ImageError::Limits(_) => format!(
                " (the limits: {max_w}x{max_h} pixels, {} MiB to decode into)",
                alloc >> 20
            ),
            _ => String::new(),
        };
        let text = e.to_string();
        text.split_whitespace().collect::<Vec<_>>().join(" ") + &limit
    };
    let mut reader = image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| why(e.into(), 0))?;
    if reader.format() == Some(image::ImageFormat::Jpeg) && !jpeg_is_whole(bytes) {
        // The decoder would fill the missing part grey and say nothing.
        return Err(
            "the JPEG ends before its image does (cut short: no end-of-image marker)".into(),
        );
    }
    let alloc = max_alloc(reader.format()).saturating_sub(bytes.len() as u64);
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(max_w);
    limits.max_image_height = Some(max_h);
    limits.max_alloc = Some(alloc);
    reader.limits(limits);
    let decoder = reader.into_decoder().map_err(|e| why(e, alloc))?;
    // The decoded image and the 8-bit RGB copy every reader here makes of
    // it ([`rgb8`]) are alive together: both count against the limit.
    let (w, h) = image::ImageDecoder::dimensions(&decoder);
    let colour = image::ImageDecoder::color_type(&decoder);
    let decoded = image::ImageDecoder::total_bytes(&decoder);
    let copy = match colour {
        image::ColorType::Rgb8 => 0,
        _ => u64::from(w) * u64::from(h) * 3,
    };
    if decoded.saturating_add(copy) > alloc {
        return Err(format!(
            "{w}x{h} pixels of {colour:?} take {} MiB decoded and {} MiB more in 8-bit RGB: over the {} MiB an image may take",
            decoded >> 20,
            copy >> 20,
            alloc >> 20
        ));
    }
    let image = image::DynamicImage::from_decoder(decoder).map_err(|e| why(e, alloc))?;
    if image.width() == 0 || image.height() == 0 {
        return Err(format!(
            "its header says {}x{} pixels: an image needs at least one pixel each way",
            image.width(),
            image.height()
        ));
    }
    Ok(image)
}

/// Whether a JPEG is whole: its markers run from its start to its
/// end-of-image marker (`FF D9`), each segment skipped by its length,
/// each scan's coded data by its markers (`FF 00` is a byte of data,
/// `FF D0`-`FF D7` a restart), through every scan of a progressive file;
/// and its coded data can hold the blocks its frame header promises: every
/// 8 x 8 block of every component takes at least one bit (its DC code; a
/// baseline block two, with its end of block), so a header that claims
/// 8192² pixels over the data of 256² is cut short too.
pub fn jpeg_is_whole(bytes: &[u8]) -> bool {
    let mut k = 2; // past the start-of-image marker
    let at = |k: usize| bytes.get(k).copied();
    let mut coded = 0u64;
    let mut blocks = 0u64;
    while let (Some(0xFF), Some(marker)) = (at(k), at(k + 1)) {
        match marker {
            0xD9 => return coded.saturating_mul(8) >= blocks,
            0xFF => k += 1, // fill byte
            0x01 | 0xD0..=0xD7 => k += 2,
            _ => {
                let (Some(hi), Some(lo)) = (at(k + 2), at(k + 3)) else {
                    return false;
                };
                let length = usize::from(u16::from_be_bytes([hi, lo]));
                if matches!(marker, 0xC0..=0xC2) {
                    blocks = frame_blocks(bytes.get(k + 4..k + 2 + length).unwrap_or(&[]));
                }
                k += 2 + length;
                if marker == 0xDA {
                    // The scan's coded data: up to the next marker that is
                    // not a stuffed byte or a restart.
                    let start = k;
                    loop {
                        match (at(k), at(k + 1)) {
                            (Some(0xFF), Some(0x00 | 0xD0..=0xD7)) => k += 2,
                            (Some(0xFF), Some(_)) => break,
                            (Some(_), _) => k += 1,
                            (None, _) => return false,
                        }
                    }
                    coded += (k - start) as u64;
                }
            }
        }
    }
    false
}

/// The 8 x 8 blocks a JPEG frame header (the segment after its length:
/// precision, height, width, then each component's id, sampling factors
/// and table) promises: for each component, its share of the image
/// (by its sampling factors against the largest) in blocks.
fn frame_blocks(header: &[u8]) -> u64 {
    let field = |k: usize| header.get(k).copied().map_or(0, u64::from);
    let (h, w) = (field(1) << 8 | field(2), field(3) << 8 | field(4));
    let factors: Vec<(u64, u64)> = (0..field(5) as usize)
        .map(|c| (field(7 + 3 * c) >> 4, field(7 + 3 * c) & 15))
        .collect();
    let (hmax, vmax) = factors
        .iter()
        .fold((1, 1), |(a, b), &(x, y)| (a.max(x), b.max(y)));
    factors
        .iter()
        .map(|&(x, y)| (w * x).div_ceil(hmax).div_ceil(8) * (h * y).div_ceil(vmax).div_ceil(8))
        .sum()
}

/// What a decoder may allocate for an image of `format`: for OpenEXR half
/// of [`MAX_TEXTURE_BYTES`], since its decoder holds a second buffer of
/// the image's size while it fills the first.
pub fn max_alloc(format: Option<image::ImageFormat>) -> u64 {
    match format {
        Some(image::ImageFormat::OpenExr) => MAX_TEXTURE_BYTES / 2,
        _ => MAX_TEXTURE_BYTES,
    }
}

/// An image in 8 bits a channel: as it is if it has 8 or 16 bits, or, for
/// high dynamic range (Radiance `.hdr`, OpenEXR `.exr`: linear floats), exposed by `2^ev`
/// and [`tone_map`]ped. `ev` other than 0 for an image that is not HDR is
/// an error: there is no linear light to expose.
pub fn rgb8(image: image::DynamicImage, ev: f32) -> Result<image::RgbImage, String> {
    let hdr = matches!(
        image,
        image::DynamicImage::ImageRgb32F(_) | image::DynamicImage::ImageRgba32F(_)
    );
    if !hdr {
        if ev != 0.0 {
            return Err(format!(
                "--exposure {ev}: this image has no high dynamic range to expose"
            ));
        }
        return Ok(image.into_rgb8());
    }
    let linear = image.into_rgb32f();
    Ok(image::RgbImage::from_fn(
        linear.width(),
        linear.height(),
        |x, y| image::Rgb(tone_map(linear.get_pixel(x, y).0, ev)),
    ))
}

/// The tone map of every HDR environment here: linear light times `2^ev`,
/// then Reinhard's global operator `x / (1 + x)` per channel (Reinhard,
/// Stark, Shirley and Ferwerda, "Photographic Tone Reproduction for
/// Digital Images", SIGGRAPH 2002), then the sRGB transfer function
/// (IEC 61966-2-1), rounded to 8 bits. Negative light and NaN are black,
/// infinite light white.
pub fn tone_map(linear: [f32; 3], ev: f32) -> [u8; 3] {
    let scale = 2f32.powf(ev);
    linear.map(|v| {
        let x = (v * scale).max(0.0);
        let y = match x {
            x if x.is_nan() => 0.0,
            x if x.is_infinite() => 1.0,
            x => x / (1.0 + x),
        };
        let s = if y <= 0.003_130_8 {
            12.92 * y
        } else {
            1.055 * y.powf(1.0 / 2.4) - 0.055
        };
        (s * 255.0).round().clamp(0.0, 255.0) as u8
    })
}

/// The linear value [`tone_map`] takes (at `ev = 0`) to the 8-bit `code`,
/// as a test or a converter needs it: sRGB decoded, Reinhard inverted.
/// `None` for 255, which only infinite light reaches.
pub fn untone(code: u8) -> Option<f32> {
    let s = code as f32 / 255.0;
    let y = if s <= 0.040_45 {
        s / 12.92
    } else {
        ((s + 0.055) / 1.055).powf(2.4)
    };
    (y < 1.0).then(|| y / (1.0 - y))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A file over the limit is refused from its size, before a byte is
    /// read (a sparse file: nothing of its size is written to disk); a
    /// folder is refused; a file within it is read whole; a decoder's
    /// error comes out on one line.
    #[test]
    fn read_file_refuses_what_it_should_not_read() {
        let dir = std::env::temp_dir().join(format!("canvas-read-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let big = dir.join("big.png");
        let file = std::fs::File::create(&big).unwrap();
        file.set_len(MAX_TEXTURE_BYTES + 1).unwrap();
        assert_eq!(read_file(&big).unwrap_err(), "larger than 512 MiB");
        assert_eq!(read_file(&dir).unwrap_err(), "not a regular file");
        // A truncated JPEG: the decoder's message, on one line.
        let cut = decode_image(b"\xff\xd8\xff\xe0garbage", 8, 8).unwrap_err();
        assert!(!cut.is_empty() && !cut.contains('\n'), "{cut:?}");
        let small = dir.join("small.png");
        std::fs::write(&small, b"abc").unwrap();
        assert_eq!(read_file(&small).unwrap(), b"abc");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A whole JPEG passes; the same file cut anywhere in its coded data,
    /// or with its end marker cut off, is refused; an image of no pixels
    /// (a Radiance file whose header says 0 wide) is refused.
    #[test]
    fn a_cut_jpeg_and_an_empty_image_are_refused() {
        let img =
            image::RgbImage::from_fn(64, 48, |x, y| image::Rgb([x as u8 * 4, y as u8 * 5, 90]));
        let mut jpeg = Vec::new();
        img.write_with_encoder(image::codecs::jpeg::JpegEncoder::new(&mut jpeg))
            .unwrap();
        assert!(jpeg_is_whole(&jpeg));
        assert!(decode_image(&jpeg, 64, 64).is_ok());
        for cut in [jpeg.len() - 2, jpeg.len() / 2, jpeg.len() - 40] {
            assert!(!jpeg_is_whole(&jpeg[..cut]), "cut at {cut}");
            let why = decode_image(&jpeg[..cut], 64, 64).unwrap_err();
            assert!(why.contains("cut short"), "{why}");
        }
        // The same data under a header that claims 8192 x 8192 pixels.
        let sof = jpeg.windows(2).position(|w| w == [0xFF, 0xC0]).unwrap();
        let mut claimed = jpeg.clone();
        claimed[sof + 5..sof + 9].copy_from_slice(&[0x20, 0x00, 0x20, 0x00]);
        assert!(!jpeg_is_whole(&claimed));
        assert!(
            decode_image(&claimed, 8192, 8192)
                .unwrap_err()
                .contains("cut short")
        );
        let hdr = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 0 +X 0\n";
        let why = decode_image(hdr, 64, 64).map(|_| ()).unwrap_err();
        assert!(!why.is_empty(), "{why}");
        let hdr = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 5 +X 0\n";
        assert!(decode_image(hdr, 64, 64).is_err());
    }

    /// A PNG of `w x h` pixels of colour type `ct` and bit depth `depth`
    /// whose pixel data is a token: what a header check reads.
    fn header_only_png(w: u32, h: u32, ct: u8, depth: u8) -> Vec<u8> {
        let crc = |bytes: &[u8]| {
            !bytes.iter().fold(!0u32, |c, &b| {
                (0..8).fold(c ^ u32::from(b), |c, _| {
                    (c >> 1) ^ (0xEDB8_8320 & (c & 1).wrapping_neg())
                })
            })
        };
        let chunk = |kind: &[u8], data: &[u8]| {
            let body = [kind, data].concat();
            [
                &(data.len() as u32).to_be_bytes()[..],
                &body,
                &crc(&body).to_be_bytes(),
            ]
            .concat()
        };
        let ihdr = [
            &w.to_be_bytes()[..],
            &h.to_be_bytes(),
            &[depth, ct, 0, 0, 0],
        ]
        .concat();
        let idat = [0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01];
        [
            &b"\x89PNG\r\n\x1a\n"[..],
            &chunk(b"IHDR", &ihdr),
            &chunk(b"IDAT", &idat),
            &chunk(b"IEND", b""),
        ]
        .concat()
    }

    /// An image whose decoded pixels and their 8-bit RGB copy together
    /// outgrow the limit is refused from its header, before a pixel is
    /// decoded: a grey 16384 x 12288 cross (192 MiB, then 576 MiB in RGB),
    /// a 16-bit 8192 x 8192 photograph; an 8-bit RGB one of that size is
    /// within it (no copy).
    #[test]
    fn the_8_bit_copy_counts_against_the_limit() {
        let grey = decode_image(&header_only_png(16384, 12288, 0, 8), 16384, 12288).unwrap_err();
        assert!(grey.contains("576 MiB more in 8-bit RGB"), "{grey}");
        let deep = decode_image(&header_only_png(8192, 8192, 2, 16), 8192, 8192).unwrap_err();
        assert!(deep.contains("over the 511 MiB"), "{deep}");
        let rgb = decode_image(&header_only_png(8192, 8192, 2, 8), 8192, 8192).unwrap_err();
        assert!(!rgb.contains("over the"), "{rgb}");
    }

    #[test]
    fn untone_inverts_the_tone_map() {
        for code in 0..255u8 {
            let x = untone(code).unwrap();
            assert_eq!(tone_map([x; 3], 0.0), [code; 3], "{code}");
        }
        assert_eq!(untone(255), None);
        // One stop brighter, brighter; infinite light white, negative and NaN black.
        assert!(tone_map([0.2; 3], 1.0)[0] > tone_map([0.2; 3], 0.0)[0]);
        assert_eq!(tone_map([f32::INFINITY, -1.0, f32::NAN], 0.0), [255, 0, 0]);
    }
}
