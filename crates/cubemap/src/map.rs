//! A cube map: six square faces, looked up with a direction.

use crate::{Face, face, face_coordinates};
use canvas::tiny_skia::{Color, Pixmap};
use glam::DVec3;
use image::RgbImage;
use std::fmt;
use std::path::Path;
use wide::f64x4;

/// The largest face side read from files, in pixels.
pub const MAX_FACE: u32 = 4096;

/// Six square faces of one size, in [`Face::ALL`]'s order. Texel `(i, j)`
/// of a face is column `i` and row `j` *from the top* of its file (faces
/// are uploaded unflipped, as OpenGL cube-map programs do).
#[derive(Clone, Debug, PartialEq)]
pub struct CubeMap {
    size: u32,
    faces: [RgbImage; 6],
}

/// Why a cube map could not be read.
#[derive(Clone, Debug, PartialEq)]
pub struct CubeMapError(pub String);

impl fmt::Display for CubeMapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CubeMapError {}

/// The direction through the point `(s, t)` of `face` (the inverse of
/// [`face_coordinates`]): with `sc = 2 s - 1` and `tc = 2 t - 1`, the
/// table solved for `r` with `|ma| = 1`. Works for `(s, t)` outside
/// `[0, 1]²` too, pointing past the face's edge.
pub fn direction(face: Face, s: f64, t: f64) -> DVec3 {
    let (sc, tc) = (2.0 * s - 1.0, 2.0 * t - 1.0);
    match face {
        Face::PosX => DVec3::new(1.0, -tc, -sc),
        Face::NegX => DVec3::new(-1.0, -tc, sc),
        Face::PosY => DVec3::new(sc, 1.0, tc),
        Face::NegY => DVec3::new(sc, -1.0, -tc),
        Face::PosZ => DVec3::new(sc, -tc, 1.0),
        Face::NegZ => DVec3::new(-sc, -tc, -1.0),
    }
}

/// `[f(0), f(1), f(2), f(3)]`, written out (an array's `map` is not
/// always inlined).
#[inline(always)]
pub(crate) fn four<T>(f: impl Fn(usize) -> T) -> [T; 4] {
    [f(0), f(1), f(2), f(3)]
}

/// `k as f64` for each byte `k`: [`blend`] reads its twelve channels with
/// a load each, where a conversion each was a fifth of the blend's
/// instructions.
static CHANNEL: [f64; 256] = {
    let mut table = [0.0; 256];
    let mut k = 0;
    while k < 256 {
        table[k] = k as f64;
        k += 1;
    }
    table
};

/// The bilinear blend of texels `[a, b, c, d]` (`a`, `b` along a row,
/// `c`, `d` the next row) at `(fx, fy)` in `[0, 1)²`: `top + fy (bottom -
/// top)`, rounded to a byte, with `top = a + fx (b - a)` and `bottom = c +
/// fx (d - c)`. The three channels are three lanes of one vector, each
/// lane doing a channel's arithmetic in `f64` in that order, so the bytes
/// are those of blending a channel at a time.
#[inline(always)]
fn blend([a, b, c, d]: [[u8; 3]; 4], fx: f64, fy: f64) -> [u8; 3] {
    let lanes = |[r, g, b]: [u8; 3]| f64x4::from_array([r, g, b, 0].map(|k| CHANNEL[k as usize]));
    let (a, b, c, d) = (lanes(a), lanes(b), lanes(c), lanes(d));
    let (fx, fy) = (f64x4::splat(fx), f64x4::splat(fy));
    let top = a + fx * (b - a);
    let bottom = c + fx * (d - c);
    // >= 0: truncating is rounding the half added (no libm call).
    let [r, g, b, _] = (top + fy * (bottom - top) + f64x4::splat(0.5)).to_array();
    [r as u8, g as u8, b as u8]
}

impl CubeMap {
    /// A cube map from six square faces of one size, in [`Face::ALL`]'s order.
    pub fn new(faces: [RgbImage; 6]) -> Result<Self, CubeMapError> {
        let size = faces[0].width();
        for (f, img) in Face::ALL.iter().zip(&faces) {
            if img.width() != img.height() || img.width() != size || size == 0 {
                return Err(CubeMapError(format!(
                    "face {} is {}x{}; all six must be square and {size}x{size}",
                    f.file_name(),
                    img.width(),
                    img.height()
                )));
            }
        }
        Ok(CubeMap { size, faces })
    }

    /// The side of a face, in texels.
    pub fn size(&self) -> u32 {
        self.size
    }

    /// One face's image.
    pub fn face_image(&self, f: Face) -> &RgbImage {
        &self.faces[f.index()]
    }

    /// The texel `(i, j)` of a face (`j` from the top), clamped to the face.
    #[inline]
    pub fn texel(&self, f: Face, i: i64, j: i64) -> [u8; 3] {
        let last = i64::from(self.size) - 1;
        let clamp = |k: i64| k.clamp(0, last) as u32;
        self.texel_on(f, clamp(i), clamp(j))
    }

    /// The texel `(i, j)` of a face, `i` and `j` below its size: the
    /// face's bytes directly (`get_pixel` checks and converts far more
    /// than an index on the face needs; the same texel).
    #[inline(always)]
    fn texel_on(&self, f: Face, i: u32, j: u32) -> [u8; 3] {
        let at = 3 * (j as usize * self.size as usize + i as usize);
        let texel = &self.faces[f.index()].as_raw()[at..at + 3];
        [texel[0], texel[1], texel[2]]
    }

    /// The bytes of face `f`, three a texel, row after row from the top.
    #[inline(always)]
    pub(crate) fn face_bytes(&self, f: Face) -> &[u8] {
        self.faces[f.index()].as_raw()
    }

    /// `floor(x)` clamped to the face's texels, for `x >= 0` (so
    /// truncating is flooring); NaN and below 0 give 0, as clamping
    /// would. One conversion and one comparison a coordinate, no libm
    /// call (`as u32` saturates).
    #[inline(always)]
    fn texel_index(&self, x: f64) -> u32 {
        (x as u32).min(self.size - 1)
    }

    /// `textureCube` with nearest sampling (`SCENES.md`): the face of `r`,
    /// its `(s, t)`, texel `i = floor(s size)`, `j = floor(t size)`,
    /// clamped. `None` for a zero or non-finite direction.
    #[inline]
    pub fn sample_nearest(&self, r: DVec3) -> Option<[u8; 3]> {
        Some(self.nearest_on(face(r)?, r))
    }

    /// [`CubeMap::sample_nearest`] of `r` on `f`, the face of `r`
    /// ([`face`]) already found: a deferred lookup finds it in the pass,
    /// where it decides whether the fragment is kept.
    #[inline]
    pub fn nearest_on(&self, f: Face, r: DVec3) -> [u8; 3] {
        let (s, t) = face_coordinates(f, r);
        let n = self.size as f64;
        self.texel_on(f, self.texel_index(s * n), self.texel_index(t * n))
    }

    /// `textureCube` with bilinear filtering, seamless across face edges
    /// (as `GL_TEXTURE_CUBE_MAP_SEAMLESS`): the four texel centres around
    /// `(s, t)` are blended by their distances, and a centre that falls
    /// off the face is fetched from the face its direction points at.
    pub fn sample_bilinear(&self, r: DVec3) -> Option<[u8; 3]> {
        Some(self.bilinear_on(face(r)?, r))
    }

    /// [`CubeMap::sample_bilinear`] of `r` on `f`, the face of `r`
    /// ([`face`]) already found (as [`CubeMap::nearest_on`]).
    #[inline]
    pub fn bilinear_on(&self, f: Face, r: DVec3) -> [u8; 3] {
        let (s, t) = face_coordinates(f, r);
        let n = self.size as f64;
        let (x, y) = (s * n - 0.5, t * n - 0.5);
        // x, y >= -0.5: floor(x) + 1 is x + 1 truncated (no libm call a pixel).
        let (i1, j1) = ((x + 1.0) as u32, (y + 1.0) as u32);
        let (i0, j0) = (f64::from(i1) - 1.0, f64::from(j1) - 1.0);
        let (fx, fy) = (x - i0, y - j0);
        // 0 <= floor(x) < size - 1, in one unsigned comparison each.
        let inner = self.size - 1;
        if i1.wrapping_sub(1) < inner && j1.wrapping_sub(1) < inner {
            // All four centres on the face: two texels of each of two rows.
            let (i, j, side) = ((i1 - 1) as usize, (j1 - 1) as usize, self.size as usize);
            let bytes = self.faces[f.index()].as_raw();
            let (low, high) = (3 * (j * side + i), 3 * ((j + 1) * side + i));
            let (p, q) = (&bytes[low..low + 6], &bytes[high..high + 6]);
            let texel = |t: &[u8]| [t[0], t[1], t[2]];
            let texels = [texel(p), texel(&p[3..]), texel(q), texel(&q[3..])];
            return blend(texels, fx, fy);
        }
        let fetch = |i: f64, j: f64| -> [u8; 3] {
            if (0.0..n).contains(&i) && (0.0..n).contains(&j) {
                self.texel(f, i as i64, j as i64)
            } else {
                // Off the face: the neighbour face's texel in that direction.
                let d = direction(f, (i + 0.5) / n, (j + 0.5) / n);
                self.sample_nearest(d).unwrap_or([0; 3])
            }
        };
        let texels = [
            fetch(i0, j0),
            fetch(i0 + 1.0, j0),
            fetch(i0, j0 + 1.0),
            fetch(i0 + 1.0, j0 + 1.0),
        ];
        blend(texels, fx, fy)
    }

    /// The procedural cube map: each face tinted its own colour, checkered
    /// 8 x 8, and labelled `+X` ... `-Z` upright, so orientation shows.
    pub fn procedural(size: u32) -> Self {
        let tints: [[u8; 3]; 6] = [
            [220, 90, 80],
            [90, 200, 200],
            [110, 200, 90],
            [200, 110, 200],
            [90, 120, 220],
            [220, 200, 90],
        ];
        let faces = Face::ALL.map(|f| {
            let tint = tints[f.index()];
            let mut img = RgbImage::from_fn(size, size, |i, j| {
                let k = (i * 8 / size.max(1)) + (j * 8 / size.max(1));
                let shade = if k.is_multiple_of(2) { 1.0 } else { 0.7 };
                image::Rgb(tint.map(|c| (c as f64 * shade) as u8))
            });
            let scale = (size / 64).max(1);
            let mut pix = Pixmap::new(size, size).expect("face size");
            pix.fill(Color::TRANSPARENT);
            let w = canvas::text_width(f.label(), scale);
            canvas::draw_text(
                &mut pix,
                (size.saturating_sub(w)) / 2,
                (size.saturating_sub(8 * scale)) / 2,
                scale,
                f.label(),
                [20, 20, 20],
            );
            for (k, p) in pix.pixels().iter().enumerate() {
                if p.alpha() > 0 {
                    img.put_pixel(k as u32 % size, k as u32 / size, image::Rgb([20, 20, 20]));
                }
            }
            img
        });
        CubeMap { size, faces }
    }

    /// The six faces `px.png nx.png py.png ny.png pz.png nz.png` of a folder.
    pub fn read_folder(dir: &Path) -> Result<Self, CubeMapError> {
        Self::read_folder_exposed(dir, 0.0)
    }

    /// [`read_folder`](Self::read_folder), each face `px.png` or, where
    /// there is none, `px.hdr` (Radiance) or `px.exr` (OpenEXR), exposed by `2^ev` and tone-mapped.
    pub fn read_folder_exposed(dir: &Path, ev: f32) -> Result<Self, CubeMapError> {
        let name = canvas::quoted(dir);
        match std::fs::metadata(dir) {
            Ok(m) if m.is_dir() => {}
            Ok(_) => {
                return Err(CubeMapError(format!(
                    "cube map {name} is neither a folder of faces nor a regular file (a cross image)"
                )));
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(CubeMapError(format!(
                    "cube map folder {name} does not exist"
                )));
            }
            Err(e) => return Err(CubeMapError(format!("cannot read cube map {name}: {e}"))),
        }
        let mut faces = Vec::with_capacity(6);
        for f in Face::ALL {
            let png = dir.join(f.file_name());
            // No PNG: the face in high dynamic range, Radiance or OpenEXR.
            let hdr = ["hdr", "exr"].map(|e| png.with_extension(e));
            let file = match hdr.into_iter().find(|f| f.exists()) {
                Some(f) if !png.exists() => f,
                _ => png,
            };
            // A face alone: at most MAX_FACE a side, refused before decoding.
            faces.push(read_limited(&file, ev, MAX_FACE, MAX_FACE)?);
        }
        let faces: [RgbImage; 6] = faces.try_into().expect("six faces");
        CubeMap::new(faces)
            .map_err(|e| CubeMapError(format!("cube map {}: {}", canvas::quoted(dir), e.0)))
    }

    /// A horizontal cross image, 4 x 3 faces: `-x +z +x -z` in the middle
    /// row, `+y` above `+z`, `-y` below it.
    pub fn from_cross(cross: &RgbImage) -> Result<Self, CubeMapError> {
        let (w, h) = cross.dimensions();
        if w == 0 || !w.is_multiple_of(4) || !h.is_multiple_of(3) || w / 4 != h / 3 {
            return Err(CubeMapError(format!(
                "a horizontal cross is 4 x 3 square faces; this image is {w}x{h}"
            )));
        }
        let size = w / 4;
        let cell = |cx: u32, cy: u32| {
            image::imageops::crop_imm(cross, cx * size, cy * size, size, size).to_image()
        };
        CubeMap::new([
            cell(2, 1),
            cell(0, 1),
            cell(1, 0),
            cell(1, 2),
            cell(1, 1),
            cell(3, 1),
        ])
    }

    /// The faces laid out as a horizontal cross (the inverse of
    /// [`CubeMap::from_cross`]), the rest of the image `background`.
    pub fn to_cross(&self, background: [u8; 3]) -> RgbImage {
        let n = self.size;
        let mut out = RgbImage::from_pixel(4 * n, 3 * n, image::Rgb(background));
        let places = [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)];
        for (f, (cx, cy)) in Face::ALL.iter().zip(places) {
            image::imageops::replace(
                &mut out,
                self.face_image(*f),
                (cx * n) as i64,
                (cy * n) as i64,
            );
        }
        out
    }

    /// The cube map the function `colour(direction)` describes, sampled at
    /// every texel centre.
    pub fn from_directions(size: u32, colour: impl Fn(DVec3) -> [u8; 3]) -> Self {
        let faces = Face::ALL.map(|f| {
            RgbImage::from_fn(size, size, |i, j| {
                let d = direction(
                    f,
                    (i as f64 + 0.5) / size as f64,
                    (j as f64 + 0.5) / size as f64,
                );
                image::Rgb(colour(d.normalize()))
            })
        });
        CubeMap { size, faces }
    }
}

/// An 8-bit image from a file, refused before decoding when its header
/// claims more than [`MAX_FACE`] pixels a side; an HDR one (Radiance
/// `.hdr`, OpenEXR `.exr`) tone-mapped at exposure 0 ([`read_image_exposed`]).
pub fn read_image(path: &Path) -> Result<RgbImage, CubeMapError> {
    read_image_exposed(path, 0.0)
}

/// [`read_image`], an HDR image exposed by `2^ev` before the tone map
/// ([`canvas::tone_map`]); `ev` other than 0 for an 8-bit image is an
/// error. Only a regular file is opened (a FIFO would block forever).
pub fn read_image_exposed(path: &Path, ev: f32) -> Result<RgbImage, CubeMapError> {
    read_limited(path, ev, MAX_FACE * 4, MAX_FACE * 3)
}

/// [`read_image_exposed`], refusing a header that claims more than
/// `max_w x max_h` pixels.
fn read_limited(path: &Path, ev: f32, max_w: u32, max_h: u32) -> Result<RgbImage, CubeMapError> {
    let fail = |why: String| CubeMapError(format!("cannot read {}: {why}", canvas::quoted(path)));
    let bytes = canvas::read_file(path).map_err(fail)?;
    let decoded = canvas::decode_image(&bytes, max_w, max_h).map_err(fail)?;
    canvas::rgb8(decoded, ev).map_err(fail)
}

/// [`read_image`] from a file's bytes (`name` is for messages).
pub fn decode_image(bytes: &[u8], name: &str) -> Result<RgbImage, CubeMapError> {
    decode_image_exposed(bytes, name, 0.0)
}

/// [`read_image_exposed`] from a file's bytes.
pub fn decode_image_exposed(bytes: &[u8], name: &str, ev: f32) -> Result<RgbImage, CubeMapError> {
    let fail = |why: String| CubeMapError(format!("cannot read {name}: {why}"));
    let decoded = canvas::decode_image(bytes, MAX_FACE * 4, MAX_FACE * 3).map_err(fail)?;
    canvas::rgb8(decoded, ev).map_err(fail)
}
