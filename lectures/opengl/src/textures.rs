//! The textures a view reads, uploaded as `SCENES.md` says: 2D textures
//! row 0 first (the bottom), cube-map faces top row first, nearest and
//! clamped unless a filter is asked for.

use canvas::Raster;
use glow::HasContext;
use scenes::Filter;

/// `texture`, row 0 first (the bottom row, as `SCENES.md` uploads 2D
/// textures), nearest, clamped to the edge, on unit 0.
///
/// # Safety
/// GL must be current on this thread.
pub(crate) unsafe fn texture_2d(
    gl: &glow::Context,
    texture: &Raster<[u8; 3]>,
) -> Result<glow::Texture, String> {
    // SAFETY: the caller's context; one level, read nearest.
    unsafe { mipmapped(gl, std::slice::from_ref(texture), Filter::Nearest) }
}

/// `levels` as one texture's mipmap, read through `filter`: `GL_NEAREST`,
/// `GL_LINEAR`, or `GL_LINEAR_MIPMAP_LINEAR` (magnified: `GL_LINEAR`).
///
/// # Safety
/// GL must be current on this thread.
pub(crate) unsafe fn mipmapped(
    gl: &glow::Context,
    levels: &[Raster<[u8; 3]>],
    filter: Filter,
) -> Result<glow::Texture, String> {
    // SAFETY: the caller's context; each level outlives its upload.
    unsafe {
        let t = gl.create_texture()?;
        gl.active_texture(glow::TEXTURE0);
        gl.bind_texture(glow::TEXTURE_2D, Some(t));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
        for (k, level) in levels.iter().enumerate() {
            let data: Vec<u8> = level.pixels().iter().flatten().copied().collect();
            gl.tex_image_2d(
                glow::TEXTURE_2D,
                k as i32,
                glow::RGB8 as i32,
                level.width() as i32,
                level.height() as i32,
                0,
                glow::RGB,
                glow::UNSIGNED_BYTE,
                glow::PixelUnpackData::Slice(Some(&data)),
            );
        }
        nearest_clamped(gl, glow::TEXTURE_2D);
        let (min, mag) = match filter {
            Filter::Nearest => (glow::NEAREST, glow::NEAREST),
            Filter::Bilinear => (glow::LINEAR, glow::LINEAR),
            Filter::Mipmapped => (glow::LINEAR_MIPMAP_LINEAR, glow::LINEAR),
        };
        gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MIN_FILTER, min as i32);
        gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MAG_FILTER, mag as i32);
        gl.tex_parameter_i32(
            glow::TEXTURE_2D,
            glow::TEXTURE_MAX_LEVEL,
            levels.len() as i32 - 1,
        );
        Ok(t)
    }
}

/// The six faces, each uploaded top row first (`SCENES.md`), nearest.
///
/// # Safety
/// GL must be current on this thread.
pub(crate) unsafe fn cube_map(
    gl: &glow::Context,
    faces: &[image::RgbImage],
    filter: Filter,
) -> Result<glow::Texture, String> {
    // SAFETY: the caller's context; each face outlives its upload.
    unsafe {
        let t = gl.create_texture()?;
        gl.active_texture(glow::TEXTURE0);
        gl.bind_texture(glow::TEXTURE_CUBE_MAP, Some(t));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
        for (k, face) in faces.iter().enumerate() {
            gl.tex_image_2d(
                glow::TEXTURE_CUBE_MAP_POSITIVE_X + k as u32,
                0,
                glow::RGB8 as i32,
                face.width() as i32,
                face.height() as i32,
                0,
                glow::RGB,
                glow::UNSIGNED_BYTE,
                glow::PixelUnpackData::Slice(Some(face.as_raw())),
            );
        }
        nearest_clamped(gl, glow::TEXTURE_CUBE_MAP);
        if filter != Filter::Nearest {
            // Bilinear across the faces' edges too, as the CPU's is.
            gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS);
            gl.tex_parameter_i32(
                glow::TEXTURE_CUBE_MAP,
                glow::TEXTURE_MIN_FILTER,
                glow::LINEAR as i32,
            );
            gl.tex_parameter_i32(
                glow::TEXTURE_CUBE_MAP,
                glow::TEXTURE_MAG_FILTER,
                glow::LINEAR as i32,
            );
        }
        Ok(t)
    }
}

/// # Safety
/// GL must be current on this thread, `target` bound.
unsafe fn nearest_clamped(gl: &glow::Context, target: u32) {
    // SAFETY: the caller's context and binding.
    unsafe {
        gl.tex_parameter_i32(target, glow::TEXTURE_MIN_FILTER, glow::NEAREST as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_MAG_FILTER, glow::NEAREST as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_S, glow::CLAMP_TO_EDGE as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_T, glow::CLAMP_TO_EDGE as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_R, glow::CLAMP_TO_EDGE as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_MAX_LEVEL, 0);
    }
}
